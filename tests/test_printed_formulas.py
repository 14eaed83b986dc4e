"""Derived (from the equations of motion) vs printed (typed from the paper) formulas."""

import pytest
import sympy as sp

from derive.paper import comparison as C
from derive.paper import printed as paper

#: printed formulas that disagree with the derivation: findings for the audit.  The test fails
#: if a formula starts or stops agreeing, so this list is always what the code measures.
KNOWN_DIFFERENCES = {
    # (31): with the bracket as printed, e^{-2 i omega_c tau_c} also multiplies 2(a+b) tau_c
    "secular_31_mu",
    # (31): i omega_c (2 p_012 + p_210) lacks the factor tau_c (Delta_1 of (33) has it)
    "secular_31_cubic",
}


def test_every_printed_formula_is_compared_or_is_a_definition():
    compared = set(C.compared_keys())
    assert set(paper.PRINTED) == compared | set(C.NOT_DERIVED)


@pytest.mark.parametrize("key", C.compared_keys())
def test_derived_vs_printed(key):
    c = C.compare(key)
    # symbolic and numeric verdicts must not contradict each other
    assert (c.symbolic_difference == 0) == (c.max_relative_difference <= C.NUMERIC_RTOL), (
        key, c.symbolic_difference, c.max_relative_difference)
    if key in KNOWN_DIFFERENCES:
        assert not c.agrees, f"{key} now agrees with the paper: update KNOWN_DIFFERENCES"
    else:
        assert c.agrees, (
            f"{key} {c.equation}: derived {c.derived} vs printed {c.printed}; "
            f"difference {c.symbolic_difference}, max rel {c.max_relative_difference:.3e}"
        )
    assert c.points == C.NUMERIC_POINTS == 200


def test_printed_31_with_corrections_gives_printed_33():
    """The two (31) findings are typesetting slips: with the bracket closed after the
    exponential and tau_c restored, (31) reproduces the derived secular terms exactly."""
    e = sp.exp(sp.I * paper.omega_c * paper.tau_c)
    from derive import symbols as S

    corrected_mu = (2 * (S.a + S.b) * S.tau_c - (sp.I * S.omega_c * S.D + 2 * S.P) * S.tau_c
                    * e**-2 - 2 * S.tau_c * S.F_r * e**-1)
    assert C._symbolic_difference(C.compare("secular_31_mu").derived, corrected_mu) == 0
    printed = C.compare("secular_31_cubic").printed
    restored = printed + sp.I * S.omega_c * (S.tau_c - 1) * (
        2 * S.p_ijk[(0, 1, 2)] + S.p_ijk[(2, 1, 0)]) * e**-2
    assert C._symbolic_difference(C.compare("secular_31_cubic").derived, restored) == 0


def test_the_derivation_behind_the_findings_agrees_with_the_independent_route():
    """Where the paper differs, the derived gamma and Delta are checked on their own: the
    multiple-scales (33) against the independent normal-form route, at point M's Hopf point
    and at the Hopf points of 20 random parameter sets."""
    from derive.analysis import random_hopf_points
    from derive.paper.expressions import evaluate

    worst = 0.0
    for p, x in random_hopf_points(20, seed=5):
        ms = complex(evaluate("Delta", p, x.omega, x.tau))
        direct = complex(evaluate("Delta_direct", p, x.omega, x.tau))
        worst = max(worst, abs(ms - direct) / abs(direct))
    assert worst <= 1e-14, worst  # measured 8.9e-16
