"""The generator's pieces below the templates (layer 1 of the tests): the complex lowering
against SymPy, the line wrapping of printed statements, the model-name rule for C prefixes."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sympy as sp

from derive.codegen.functions import c_prefix
from derive.codegen.specs import C_TARGET, CASADI_TARGET, LINE_WIDTH, ComplexLowering
from derive.models import DescriptionError, load


def test_complex_lowering_matches_sympy():
    x, y = sp.symbols("x y", real=True)
    e = (x + sp.I * y) ** 3 * sp.exp(sp.I * x * y) / (2 + sp.I * x) ** 2 - sp.I * x / (y - sp.I)
    low = ComplexLowering("z")
    re, im = low.split(e)
    f = sp.lambdify((x, y), e)
    g = sp.lambdify((x, y), (low.resolve(re), low.resolve(im)))
    for xv, yv in ((0.3, -1.2), (2.0, 0.7), (-1.1, 3.3)):
        a, b = g(xv, yv)
        assert abs(complex(a, b) - f(xv, yv)) <= 1e-14 * abs(f(xv, yv))
    assert all(not v.has(sp.I) for _, v in low.values)


@pytest.mark.parametrize("target", [C_TARGET, CASADI_TARGET], ids=["c", "casadi"])
def test_long_statements_are_wrapped_to_the_line_width(target):
    terms = [f"alpha_{i}*beta_{i}*gamma_{i}" for i in range(40)]
    rhs = " + ".join(terms) + " - " + "*".join(f"long_factor_{i}" for i in range(30))
    text = target.head.format(lhs="r_value") + target.statement_rhs("r_value", rhs) \
        + target.tail
    lines = text.splitlines()
    assert len(lines) > 5 and max(map(len, lines)) <= LINE_WIDTH
    joined = "".join(ln.strip() for ln in lines)
    assert joined.replace(" ", "").replace("(", "").replace(")", "") == \
        (target.head.format(lhs="r_value") + rhs + target.tail).replace(" ", "")


def test_model_names_must_be_c_identifiers():
    base = load("paper")
    for bad in ("1abc", "has-dash", "a b", "int", "while", "runtime", "hb", "hb_model",
                "x" * 41, ""):
        with pytest.raises(DescriptionError, match="C identifier"):
            c_prefix(replace(base, name=bad))
    for good in ("My_model2", "_m", "paper", "x" * 40):
        assert c_prefix(replace(base, name=good)) == good
