"""Characteristic roots, the Hopf point and the stability switches of the linearisation."""

from __future__ import annotations

import cmath
import math

import numpy as np
import pytest

from derive.numeric.linear import (
    SpectralOptions,
    characteristic_function,
    rightmost_roots,
    stability_crossings,
    unstable_root_count,
)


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


def test_hopf_point_against_ddebiftool(hopf, reference):
    ref = reference["hopf"]
    assert abs(hopf.tau_c / ref["tau_c"] - 1) <= 1e-6
    assert abs(hopf.omega_c / ref["omega_c"] - 1) <= 1e-6


def test_hopf_point_is_exact_on_equation_8(params, hopf):
    """Residual of the paper's (8) at (i omega_c, tau_c): ours must be exact to 1e-10."""
    scale = hopf.omega_c**2
    assert abs(_paper_char(params, 1j * hopf.omega_c, hopf.tau_c)) <= 1e-12 * scale
    assert hopf.residual <= 1e-12 * scale
    # and Newton really converged: a relative shift of 1e-10 in tau_c is seen clearly
    shifted = _paper_char(params, 1j * hopf.omega_c, hopf.tau_c * (1 + 1e-10))
    assert abs(shifted) > 10 * hopf.residual


def test_hopf_point_matches_the_crossing_formula(params, hopf):
    tau0, w0 = _paper_crossings(params)[0]
    assert abs(hopf.tau_c / tau0 - 1) <= 1e-12
    assert abs(hopf.omega_c / w0 - 1) <= 1e-12


def test_crossing_direction_is_re_gamma(params, hopf):
    """(19) in scaled time: Re gamma = tau_c Re dlambda/dtau (the paper's 2.315 at point M),
    numeric crossing speed vs the symbolic multiple-scales gamma."""
    from derive.analysis import analyze

    assert hopf.crossing_speed > 0
    assert abs(hopf.tau_c * hopf.crossing_speed / analyze(params).gamma.real - 1) <= 1e-8
    assert abs(hopf.tau_c * hopf.crossing_speed - 2.315) <= 0.001  # Table 2, printed


def test_polished_roots_are_roots(params):
    chi = characteristic_function(params, 0.15)
    roots = rightmost_roots(params, 0.15, SpectralOptions(count=10))
    assert roots.size == 10
    for lam in roots:
        assert abs(_paper_char(params, lam, 0.15)) <= 1e-10 * max(1.0, abs(lam) ** 2)
        assert abs(chi.value(lam)) <= 1e-10 * max(1.0, abs(lam) ** 2)
    assert np.all(np.diff(roots.real) <= 1e-12)


def test_spectral_estimates_converge(params):
    """Unpolished generator eigenvalues approach the rightmost roots spectrally."""
    from derive.numeric.linear import generator_matrix

    chi = characteristic_function(params, 0.15)
    exact = rightmost_roots(params, 0.15)[0]
    errs = []
    for n in (6, 10, 16):
        eig = np.linalg.eigvals(generator_matrix(chi, n))
        errs.append(np.min(np.abs(eig - exact)))
    assert errs[2] < 1e-9 < errs[0]
    assert errs[0] > errs[1] > errs[2]


@pytest.mark.parametrize("rel", [1e-9, 1e-6])
def test_unstable_count_switches_exactly_at_the_predicted_delays(params, rel):
    """The count changes by 2 exactly at each tau_k of (18) and nowhere in between."""
    crossings = [c for c in _paper_crossings(params) if c[0] < 0.7]
    assert crossings, "no predicted crossing"
    expected = 0
    for tau_k, _ in crossings:
        before = unstable_root_count(params, tau_k * (1 - rel))
        after = unstable_root_count(params, tau_k * (1 + rel))
        assert before == expected
        expected += 2  # gamma > 0 for every crossing of point M: roots only enter
        assert after == expected


def test_unstable_counts_on_a_grid(params, hopf):
    from derive.numeric.linear import unstable_root_counts

    taus = np.linspace(0.01, 0.6, 60)
    counts = unstable_root_counts(params, taus)
    assert np.array_equal(counts, np.where(taus < hopf.tau_c, 0, 2))


def test_stability_crossings_scan(params):
    predicted = [c for c in _paper_crossings(params) if c[0] < 0.7]
    found = stability_crossings(params, 0.005, 0.7, scan_points=140)
    assert len(found) == len(predicted)
    for h, (tau_k, w) in zip(found, predicted, strict=True):
        assert abs(h.tau_c / tau_k - 1) < 1e-12 and abs(h.omega_c / w - 1) < 1e-12
        assert h.crossing_speed > 0


def _lead_analysis(params, tau_max):
    """The lead's symbolic/C analysis (derive.analysis.analyze), or skip if not available."""
    try:
        from derive.analysis import analyze
    except ImportError as exc:
        pytest.skip(f"derive.analysis.analyze is not available: {exc}")
    result = analyze(params, tau_max=tau_max)
    if getattr(result, "tau_c", None) is None or not hasattr(result, "crossings"):
        pytest.skip("derive.analysis.analyze gave no tau_c / crossings")
    if not all(hasattr(x, "tau") and hasattr(x, "direction") for x in result.crossings):
        pytest.skip("derive.analysis crossings have no tau/direction fields")
    return result


def test_hopf_point_agrees_with_the_symbolic_result(params, hopf):
    lead = _lead_analysis(params, 0.7)
    assert abs(lead.tau_c / hopf.tau_c - 1) <= 1e-10
    assert abs(lead.omega_c / hopf.omega_c - 1) <= 1e-10


def test_unstable_count_switches_at_the_lead_crossings(params):
    """Spectral count vs the symbolic crossing list (18)-(19), including the k = 1 crossing."""
    lead = _lead_analysis(params, 2.5)
    assert len(lead.crossings) >= 2
    count = 0
    for x in lead.crossings:
        assert unstable_root_count(params, x.tau * (1 - 1e-9)) == count
        count += 2 * x.direction
        assert unstable_root_count(params, x.tau * (1 + 1e-9)) == count
        found = stability_crossings(params, x.tau * (1 - 1e-3), x.tau * (1 + 1e-3), scan_points=3)
        assert len(found) == 1 and abs(found[0].tau_c / x.tau - 1) <= 1e-10
        assert np.sign(found[0].crossing_speed) == x.direction
