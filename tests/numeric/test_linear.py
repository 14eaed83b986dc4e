"""Characteristic roots, the Hopf point and the stability switches of the linearisation, on
every shipped model (neutral included) and on the paper's own formulas (8), (17), (18).

The numeric route shares nothing with the symbolic one beyond the full right-hand side: the
linearisation is the exact CasADi Jacobian, the Hopf point comes from the spectral roots and
Newton on that characteristic function; the symbolic route (``derive.analysis.analyze``)
gives tau_c from the frequency polynomial and the crossings from the crossing walk.
"""

from __future__ import annotations

import cmath
import math

import numpy as np
import pytest

from derive.backends import get_backend
from derive.charts import unstable_root_counts as chart_counts
from derive.models import load
from derive.numeric.linear import (
    SpectralOptions,
    characteristic_function,
    generator_matrix,
    rightmost_roots,
    stability_crossings,
    unstable_root_count,
)
from derive.numeric.rhs import model_functions


def _paper_char(params, lam: complex, tau: float) -> complex:
    """D(lambda) of (8), typed from the paper as the independent expected formula."""
    p = params
    a = (p.mg * p.l - p.kt) / p.JA
    b = p.kt**2 / (p.JA * (p.kf + p.kt))
    r0 = p.kt / (p.kf + p.kt)
    return (lam**2 - a - b + p.P * cmath.exp(-2 * lam * tau) + p.D * lam * cmath.exp(-2 * lam * tau)
            + p.F * p.kf * r0 * cmath.exp(-lam * tau))


def _paper_crossings(params, kmax: int = 3) -> list[tuple[float, float]]:
    """(tau_k, omega) from the octic (17) and (15), (16), (18): the paper's crossing list."""
    p = params
    a = (p.mg * p.l - p.kt) / p.JA
    b = p.kt**2 / (p.JA * (p.kf + p.kt))
    r0 = p.kt / (p.kf + p.kt)
    fr = p.F * r0 * p.kf
    ab = a + b
    a1 = -2 * p.D**2 + 4 * ab
    a2 = p.D**4 - 4 * ab * p.D**2 - fr**2 - 2 * p.P**2 + 6 * ab**2
    a3 = (2 * (6 * b**2 - fr**2 - 2 * p.D**2 * b - 2 * p.P**2) * a + 2 * (6 * b - p.D**2) * a**2
          + 4 * a**3 - 2 * (fr**2 + 2 * p.P**2) * b - 2 * p.D**2 * b**2 + 4 * b**3
          + (2 * p.P**2 - fr**2) * p.D**2 - 2 * p.P * fr**2)
    a4 = -((p.P + ab) ** 2) * (fr**2 - (p.P - ab) ** 2)
    out = []
    for s in np.roots([1.0, a1, a2, a3, a4]):
        if abs(s.imag) > 1e-9 or s.real <= 0:
            continue
        w = math.sqrt(s.real)
        den = w**4 - (p.D**2 - 2 * ab) * w**2 - p.P**2 + ab**2
        cos_t = (w**2 + p.P + ab) * fr / den
        sin_t = p.D * fr * w / den
        if abs(cos_t) > 1 + 1e-12:
            continue
        base = math.atan2(sin_t, cos_t) % (2 * math.pi)
        out += [((base + 2 * math.pi * k) / w, w) for k in range(kmax)]
    return sorted(out)


# --- the paper's model against its own formulas and DDE-BIFTOOL ------------------------------


def test_hopf_point_against_ddebiftool(hopf, reference):
    """DDE-BIFTOOL's finite-difference Jacobians: ~1e-7 (measured 6.1e-8 in tau_c, 7.7e-8 in
    omega_c)."""
    ref = reference["hopf"]
    assert abs(hopf.tau_c / ref["tau_c"] - 1) <= 1e-6
    assert abs(hopf.omega_c / ref["omega_c"] - 1) <= 1e-6


def test_hopf_point_is_exact_on_equation_8(params, hopf):
    """Residual of the paper's (8) at (i omega_c, tau_c): exact to rounding (measured 4.2e-16
    and, Newton's own, 2.9e-16 of omega_c^2)."""
    scale = hopf.omega_c**2
    assert abs(_paper_char(params, 1j * hopf.omega_c, hopf.tau_c)) <= 5e-15 * scale
    assert hopf.residual <= 5e-15 * scale
    # and Newton really converged: a relative shift of 1e-10 in tau_c is seen clearly
    shifted = _paper_char(params, 1j * hopf.omega_c, hopf.tau_c * (1 + 1e-10))
    assert abs(shifted) > 10 * hopf.residual


def test_hopf_point_matches_the_crossing_formula(params, hopf):
    """(17), (18) typed from the paper: measured 0 and 4.4e-16 relative."""
    tau0, w0 = _paper_crossings(params)[0]
    assert abs(hopf.tau_c / tau0 - 1) <= 5e-15
    assert abs(hopf.omega_c / w0 - 1) <= 5e-15


def test_crossing_speed_is_table_2(hopf):
    """(19) in scaled time: Re gamma = tau_c Re dlambda/dtau, the paper's printed 2.315."""
    assert hopf.crossing_speed > 0
    assert abs(hopf.tau_c * hopf.crossing_speed - 2.315) <= 0.001  # Table 2, printed


def test_polished_roots_are_roots_of_equation_8(params, model):
    roots = rightmost_roots(model, 0.15, SpectralOptions(count=10))
    assert roots.size == 10
    for lam in roots:
        assert abs(_paper_char(params, lam, 0.15)) <= 2e-14 * max(1.0, abs(lam) ** 2)  # 1.7e-15


@pytest.mark.parametrize("rel", [1e-9, 1e-6])
def test_unstable_count_switches_exactly_at_the_delays_of_18(params, model, rel):
    """The count changes by 2 exactly at each tau_k of (18) below 2 s (gamma > 0 at every
    crossing of point M: roots only enter)."""
    crossings = [c for c in _paper_crossings(params, kmax=5) if c[0] < 2.0]
    assert len(crossings) >= 2, crossings
    expected = 0
    for tau_k, _ in crossings:
        assert unstable_root_count(model, tau_k * (1 - rel)) == expected
        expected += 2
        assert unstable_root_count(model, tau_k * (1 + rel)) == expected


# --- every shipped model: numeric route vs the symbolic analysis ----------------------------


def test_hopf_point_equals_the_analysis(case):
    """tau_c, omega_c from spectral roots + Newton on the numeric characteristic function vs the
    analytic frequency polynomial (measured <= 2.2e-16 here, <= 2e-15 in the tests issue);
    Re gamma = tau_c Re dlambda/dtau vs multiple scales (measured <= 1.0e-15)."""
    h, r = case.hopf, case.analysis
    assert abs(h.tau_c / r.tau_c - 1) <= 2e-14
    assert abs(h.omega_c / r.omega_c - 1) <= 2e-14
    assert h.residual <= 3e-14  # measured <= 2.8e-15 (|chi| ~ omega^2 ~ 10 there)
    assert h.crossing_speed > 0
    assert abs(h.tau_c * h.crossing_speed / r.gamma.real - 1) <= 1e-14


def test_characteristic_function_is_the_derived_one(case):
    """chi of the numeric linearisation (exact CasADi Jacobian) vs the derivation's
    characteristic D and its lambda- and tau-derivatives (python backend), off the axis."""
    mf = case.model
    py = get_backend("python", load(case.name))
    worst = 0.0
    rng = np.random.default_rng(2)
    for tau in (0.05, 0.15, 0.7, 1.9):
        chi = characteristic_function(mf, tau)
        for lam in rng.uniform(-3, 3, 6) + 1j * rng.uniform(-15, 15, 6):
            want = py.characteristic(mf.params, mf.accel_gain, lam, tau)
            got = (chi.value(lam), chi.d_lambda(lam), chi.d_tau(lam))
            for g, w in zip(got, want, strict=True):
                worst = max(worst, abs(g - w) / max(1.0, abs(w)))
    assert worst <= 1e-13, worst  # measured <= 8.7e-15


def test_polished_roots_are_roots(case):
    """Rightmost roots at tau = 0.15 s: roots of the derivation's D (python backend), sorted by
    decreasing real part, distinct."""
    mf = case.model
    py = get_backend("python", load(case.name))
    roots = rightmost_roots(mf, 0.15, SpectralOptions(count=10))
    assert roots.size == 10
    assert np.all(np.diff(roots.real) <= 1e-12)
    assert min(abs(a - b) for i, a in enumerate(roots) for b in roots[i + 1:]) > 1e-6
    worst = max(abs(py.characteristic(mf.params, mf.accel_gain, lam, 0.15)[0])
                / max(1.0, abs(lam) ** 2) for lam in roots)
    assert worst <= 6e-14, worst  # measured <= 5.7e-15


def test_spectral_estimates_converge(case):
    """Unpolished generator eigenvalues approach the rightmost root geometrically in the
    Chebyshev degree N (error ratio per step >= 18 measured for N = 3..8), down to rounding."""
    chi = characteristic_function(case.model, 0.15)
    exact = rightmost_roots(case.model, 0.15)[0]

    def error(n: int) -> float:
        return float(np.min(np.abs(np.linalg.eigvals(generator_matrix(chi, n)) - exact)))

    errs = np.array([error(n) for n in range(3, 9)])
    assert np.all(errs[:-1] / errs[1:] >= 5), errs
    assert error(16) <= 6e-13  # measured <= 6.1e-14


def test_spectral_counts_change_exactly_at_the_crossings(case):
    """Unstable roots of the spectral method (neutral too) = the count of the analysis' crossing
    walk: just before and just after every crossing below 2 s, and on a grid in between."""
    mf, r = case.model, case.analysis
    assert r.crossings and r.crossings[0].tau == r.tau_c
    n = r.unstable_roots_at_zero_delay
    assert unstable_root_count(mf, 0.005) == n
    for c in r.crossings:
        assert unstable_root_count(mf, c.tau * (1 - 1e-9)) == n, c
        n += 2 * c.direction
        assert unstable_root_count(mf, c.tau * (1 + 1e-9)) == n, c
    taus = np.linspace(0.01, 2.0, 40)
    want = [r.unstable_roots_at_zero_delay + 2 * sum(c.direction for c in r.crossings if c.tau < t)
            for t in taus]
    assert [unstable_root_count(mf, float(t)) for t in taus] == want


def test_stability_crossings_scan_finds_the_crossings(case):
    """The numeric scan over (0, 2] s finds exactly the analysis' crossings (tau, omega and
    direction; measured <= 8.9e-16 relative)."""
    r = case.analysis
    found = stability_crossings(case.model, 0.005, 2.0, scan_points=200)
    assert len(found) == len(r.crossings), (found, r.crossings)
    for h, c in zip(found, r.crossings, strict=True):
        assert abs(h.tau_c / c.tau - 1) <= 1e-14 and abs(h.omega_c / c.omega - 1) <= 1e-14
        assert np.sign(h.crossing_speed) == c.direction


@pytest.mark.parametrize("tau", [0.1, 0.4])
def test_chart_counts_of_the_c_backend_equal_spectral_counts(case, tau):
    """The C runtime's n(tau) = n(0+) + 2 sum of directions on a small (P, D) grid (the
    stability charts) vs the spectral count of the full model at each grid point."""
    mf = case.model
    P, D = np.meshgrid(np.linspace(2, 38, 7), np.linspace(0.5, 14.5, 6))
    got = chart_counts(mf.params, tau, P, D, model=case.name, accel=mf.accel_gain)
    want = np.array([unstable_root_count(model_functions(case.name,
                                                         mf.params.replace(P=float(p), D=float(d)),
                                                         mf.accel_gain), tau)
                     for p, d in zip(P.ravel(), D.ravel(), strict=True)]).reshape(P.shape)
    assert np.array_equal(got, want), (got, want)
    assert len(np.unique(want)) >= 2  # the grid crosses a stability boundary


# --- the neutral model ---------------------------------------------------------------------


def test_neutral_chain_sits_at_the_essential_spectrum():
    """phi''(t - 2 tau) with gain A: the linearisation holds -A phi''(t - 2 tau), and the
    characteristic roots of large modulus approach Re lambda = ln|A| / (2 tau) ([12])."""
    tau = 0.1
    for accel in (0.1, 0.5, -0.3):
        mf = model_functions("paper_acceleration", accel=accel)
        chi = characteristic_function(mf, tau)
        assert chi.neutral and math.isclose(chi.neutral_coefficient, -accel, rel_tol=1e-12)
        roots = rightmost_roots(mf, tau)
        chain = roots[np.abs(roots.imag) > 100]
        assert chain.size, roots
        assert np.all(np.abs(chain.real - math.log(abs(accel)) / (2 * tau)) <= 0.05)
