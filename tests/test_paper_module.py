"""Sanity checks of the hand transcription in :mod:`derive.paper`.

These only check that the transcription is well formed (symbols, finiteness, keys, tables);
comparing the printed formulas with the derivation is the audit's job.
"""

from __future__ import annotations

import cmath
import random

import pytest
import sympy as sp

from derive import symbols as S
from derive.paper import printed as paper

ALLOWED_SYMBOLS: frozenset[sp.Symbol] = frozenset(
    {v for v in vars(S).values() if isinstance(v, sp.Symbol)}
    | set(S.p_ijk.values())
    | set(paper.PAPER_SYMBOLS)
)

REQUIRED_KEYS = (
    "r_0",
    "a",
    "b",
    "P_norm",
    "D_norm",
    "F_norm",
    "characteristic_8",
    "characteristic_9",
    "real_part_10",
    "imag_part_11",
    "static_boundary_12",
    "P_13",
    "D_14",
    "cos_15",
    "sin_16",
    "octic_17",
    "alpha_1",
    "alpha_2",
    "alpha_3",
    "alpha_4",
    "tau_c_18_sin_nonneg",
    "tau_c_18_sin_neg",
    "rho_g",
    "p_030",
    "p_003",
    "p_102",
    "p_012",
    "p_201",
    "p_111",
    "p_021",
    "p_300",
    "p_210",
    "p_120",
    "F_r",
    "secular_31_mu",
    "secular_31_Rdot",
    "secular_31_cubic",
    "gamma_33",
    "Delta_33",
    "Delta_1_33",
    "amplitude_36",
    "amplitude_equation_35",
    "lin_23_velocity",
    "lin_23_stiffness",
)

KEYS = list(paper.PRINTED)


def _random_values(rng: random.Random, symbols: set[sp.Symbol]) -> dict[sp.Symbol, sp.Expr]:
    """Arbitrary positive values; integer symbols get positive integers."""
    values: dict[sp.Symbol, sp.Expr] = {}
    for sym in symbols:
        if sym.is_integer:
            values[sym] = sp.Integer(rng.randint(1, 4))
        else:
            values[sym] = sp.Float(rng.uniform(0.1, 3.0), 30)
    return values


def test_required_keys_present() -> None:
    missing = [key for key in REQUIRED_KEYS if key not in paper.PRINTED]
    assert not missing


def test_keys_unique_and_consistent() -> None:
    entries = list(paper.PRINTED.values())
    assert len({e.key for e in entries}) == len(entries)
    for key, entry in paper.PRINTED.items():
        assert entry.key == key
        assert paper.printed(key) is entry.expr


@pytest.mark.parametrize("key", KEYS)
def test_entry_fields(key: str) -> None:
    entry = paper.PRINTED[key]
    assert isinstance(entry, paper.PrintedFormula)
    assert entry.equation.strip()
    assert entry.quantity.strip()
    assert entry.latex.strip()
    assert isinstance(entry.note, str)
    with pytest.raises(AttributeError):
        entry.key = "other"  # type: ignore[misc]


@pytest.mark.parametrize("key", KEYS)
def test_expr_is_sympy_over_known_symbols(key: str) -> None:
    expr = paper.printed(key)
    assert isinstance(expr, sp.Expr)
    assert expr.free_symbols, key
    unknown = expr.free_symbols - ALLOWED_SYMBOLS
    assert not unknown, f"{key}: symbols not from derive.symbols / derive.paper: {unknown}"


@pytest.mark.parametrize("key", KEYS)
def test_expr_exact(key: str) -> None:
    """Printed fractions are exact rationals, no floats typed in."""
    assert not paper.printed(key).atoms(sp.Float)


@pytest.mark.parametrize("key", KEYS)
def test_expr_finite_at_random_positive_values(key: str) -> None:
    expr = paper.printed(key)
    rng = random.Random(f"paper-{key}")
    for _ in range(5):
        values = _random_values(rng, expr.free_symbols)
        value = complex(sp.N(expr.subs(values), 20))
        assert cmath.isfinite(value), f"{key} not finite at {values}"


def test_Delta_has_Delta_1_substituted() -> None:
    names = {sym.name for sym in paper.printed("Delta_33").free_symbols}
    assert not any(name.startswith("Delta") for name in names)


def test_table_2() -> None:
    assert len(paper.TABLE_2) == 5
    assert [row.k_f for row in paper.TABLE_2] == [250, 500, 1000, 2500, 5000]
    for row in paper.TABLE_2:
        assert isinstance(row, paper.Table2Row)
        assert row.kind == "supercritical"
        assert row.re_delta < 0 < row.re_gamma
        assert 0 < row.tau_c < 1 and 0 < row.freq_hz < 1


def test_table_1() -> None:
    assert paper.TABLE_1 == {
        "tau": 0.1,
        "k_t": 471,
        "mg": 600,
        "l": 1,
        "J_A": 60,
        "a": 2.15,
    }
