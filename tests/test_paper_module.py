"""Sanity checks of the hand transcription in :mod:`derive.paper`.

The transcription is well formed (symbols, finiteness, keys, tables), and on its own, with
nothing of the derivation, it reproduces the paper's Table 2; comparing the printed formulas
with the derivation is the audit's job.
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


# Table 2's caption and Table 1: alpha = 15 Nm, F = 0.0083 kg^-1 m^-2, point M (P = 10, D = 3)
TABLE_2_CAPTION = {"alpha": 15.0, "F": 0.0083, "P": 10.0, "D": 3.0}


def _printed_hopf_point(k_f: float) -> tuple[float, float, complex, complex]:
    """tau_c, omega_c, gamma, Delta from the printed formulas alone: the smallest tau of (18)
    over the positive roots of the octic (17) (branch by the sign of (16)), gamma and Delta of
    (33) with rho_g and p_ijk of (23), the normalised parameters after (7)."""
    import numpy as np

    sym = {s.name: s for e in paper.PRINTED.values() for s in e.expr.free_symbols}
    table_1 = paper.TABLE_1
    phys = {sym["k_t"]: table_1["k_t"], sym["mg"]: table_1["mg"], sym["l"]: table_1["l"],
            sym["J_A"]: table_1["J_A"], sym["k_f"]: k_f,
            **{sym[n]: v for n, v in TABLE_2_CAPTION.items()}}
    r_0 = paper.printed("r_0").subs(phys)
    phys[sym["r_0"]] = r_0
    phys[sym["a"]] = paper.printed("a").subs(phys)
    phys[sym["b"]] = paper.printed("b").subs(phys)
    phys[sym["F_r"]] = paper.printed("F_r").subs(phys)
    w = sym["omega_c"]
    octic = sp.Poly(paper.printed("octic_17").subs(phys), w)
    roots = [r.real for r in np.roots([float(c) for c in octic.all_coeffs()])
             if abs(r.imag) <= 1e-9 * abs(r) and r.real > 0]
    best = None
    for omega in roots:
        at = {**phys, w: omega, sym["k"]: 0}
        key = "tau_c_18_sin_nonneg" if float(paper.printed("sin_16").subs(at)) >= 0 \
            else "tau_c_18_sin_neg"
        tau = float(paper.printed(key).subs(at))
        if tau > 0 and (best is None or tau < best[0]):
            best = (tau, omega)
    assert best is not None, f"no crossing from (17), (18) at k_f = {k_f}"
    tau_c, omega_c = best
    at = {**phys, w: omega_c, sym["tau_c"]: tau_c}
    coeffs = {sym[n]: paper.printed(n).subs(at)
              for n in ("rho_g", "p_030", "p_003", "p_102", "p_012", "p_201", "p_111", "p_021",
                        "p_300", "p_210", "p_120")}
    gamma = complex(sp.N(paper.printed("gamma_33").subs(at), 30))
    delta = complex(sp.N(paper.printed("Delta_33").subs(coeffs).subs(at), 30))
    return tau_c, omega_c, gamma, delta


@pytest.mark.parametrize("row", paper.TABLE_2, ids=lambda r: f"kf={r.k_f:g}")
def test_transcription_reproduces_the_papers_table_2(row) -> None:
    """The transcribed formulas, evaluated with nothing of the derivation, give the paper's
    own Table 2: a typing slip in (15)-(18), (23) or (33) shows here.  Limits as for the
    derivation (test_table2): tau_c truncated to the printed four decimals, f and Re gamma
    within 0.001; Re Delta one-sided within 1e-2 (printed larger in magnitude by
    4.4e-4 ... 9.0e-4 relative, docs/audit.md)."""
    import math

    tau_c, omega_c, gamma, delta = _printed_hopf_point(row.k_f)
    assert math.floor(tau_c * 1e4) / 1e4 == pytest.approx(row.tau_c, abs=1e-12)
    assert abs(omega_c / (2 * math.pi) - row.freq_hz) <= 0.001
    assert abs(gamma.real - row.re_gamma) <= 0.001
    dev = (delta.real - row.re_delta) / abs(row.re_delta)
    assert 0 < dev < 1e-2
