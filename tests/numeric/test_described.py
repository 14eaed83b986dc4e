"""The numerical checks on every shipped model description (issue 6), neutral one included.

The numeric route shares nothing with the symbolic one beyond the full right-hand side: the
linearisation is the exact CasADi Jacobian, the Hopf point comes from the spectral roots and
Newton on that characteristic function, the orbits from collocation of the full nonlinear
DDE.  The symbolic route (``analyze_model``) gives tau_c from the frequency polynomial and
gamma, Delta from multiple scales.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from derive import description as Dm
from derive.model_analysis import analyze_model
from derive.numeric import checks
from derive.numeric.continuation import continue_branch
from derive.numeric.described import described_functions, sympy_source
from derive.numeric.linear import characteristic_function, hopf_point, rightmost_roots
from derive.parameters import POINT_M

MODELS = Dm.shipped_models()


def _accel(desc: Dm.ModelDescription) -> float:
    return desc.default_values().get("A", 0.0)


@pytest.fixture(scope="module", params=MODELS)
def case(request):
    desc = Dm.load(request.param)
    accel = _accel(desc)
    model = described_functions(desc, POINT_M, accel)
    return desc, model, hopf_point(model), analyze_model(desc, POINT_M, accel, 2.0)


def test_the_paper_description_is_the_paper_model():
    """Same inputs, same numbers: the description ``paper`` through the generic numeric code
    equals the paper's own right-hand side (3) + (5)."""
    from derive.numeric.rhs import PAPER_LAYOUT, model_functions

    mf = described_functions(Dm.load("paper"), POINT_M)
    ref = model_functions(POINT_M)
    assert mf.layout == PAPER_LAYOUT
    rng = np.random.default_rng(3)
    for _ in range(20):
        pt = [*rng.normal(0, 0.05, 3), rng.normal(0, 0.2), rng.uniform(0.05, 0.3)]
        a = np.asarray(mf.accel_jac(*pt)).ravel()
        b = np.asarray(ref.accel_jac(*pt)).ravel()
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12)


def test_hopf_point_equals_the_frequency_polynomial_route(case):
    """tau_c, omega_c from spectral roots + Newton on the numeric characteristic function vs
    the analytic frequency polynomial; Re gamma = tau_c Re dlambda/dtau."""
    desc, _, hopf, r = case
    assert r.tau_c is not None
    assert abs(hopf.tau_c / r.tau_c - 1) <= 1e-12
    assert abs(hopf.omega_c / r.omega_c - 1) <= 1e-12
    assert hopf.residual <= 1e-12
    assert abs(hopf.tau_c * hopf.crossing_speed / r.gamma.real - 1) <= 1e-9


def test_spectral_counts_change_exactly_at_the_crossings(case):
    """Unstable roots of the spectral method (neutral too) = the crossing walk of the analysis,
    just before and just after every crossing below 2 s."""
    desc, model, _, r = case
    n = r.unstable_roots_at_zero_delay

    def count(tau: float) -> int:
        return int(np.count_nonzero(rightmost_roots(model, tau).real > 0))

    assert count(0.01) == n
    for c in r.crossings:
        assert count(c.tau * (1 - 1e-6)) == n
        n += 2 * c.direction
        assert count(c.tau * (1 + 1e-6)) == n


def test_amplitude_law_36_for_each_model(case):
    """Collocation amplitude / (36) -> 1 near tau_c: <= 1 % for tau - tau_c <= 1e-4 s and
    decreasing towards tau_c (the paper's check, on every description)."""
    desc, model, hopf, r = case
    g, d = r.gamma.real, r.delta.real
    assert g * d < 0, "every shipped model has a supercritical or subcritical amplitude law"
    orbits = checks.small_orbits(model, hopf, 4 * g / -d)
    rho = 2 * np.sqrt(-g / d * orbits[:, 0])
    errors = np.abs(orbits[:, 1] / rho - 1)
    assert np.all(errors <= 0.01), errors
    assert np.all(np.diff(errors) < 0), f"not decreasing towards tau_c: {errors}"


def test_cubic_coefficient_from_orbits_alone(case):
    """tau - tau_c = A^2 / c + O(A^4) fitted on collocation orbits; Re Delta = -4 Re gamma / c
    (Re gamma from the numeric crossing speed) vs multiple scales."""
    desc, model, hopf, r = case
    re_delta, start = checks.orbit_fitted_re_delta(model, hopf)
    assert abs(start) < 1e-9  # the branch starts at the numeric Hopf point
    assert abs(re_delta / r.delta.real - 1) <= 2e-6, (re_delta, r.delta.real)  # measured <= 4.3e-7


def test_branch_ends_at_the_saddles(case):
    """Supercritical: the orbits born at tau_c are stable and grow until they reach the saddle
    equilibria of the saturated torque, where the period diverges."""
    desc, model, hopf, r = case
    branch = continue_branch(model, hopf=hopf)
    pts = branch.points
    assert r.criticality == "supercritical"
    assert all(p.tau >= hopf.tau_c - 1e-12 for p in pts)
    assert all(p.stable for p in pts[1:6] if p.floquet_reliable)
    saddle = branch.end.saddles[0]
    far = max(pts, key=lambda p: p.period)  # (at 40 x 4 the longest orbits are under-resolved
    assert far.period > 10 * hopf.period   # and may wander in period at constant tau)
    assert abs(far.amplitude / saddle - 1) <= 1e-3


def test_generated_and_sympy_sources_agree():
    """The default source (generated CasADi, when present) vs the lambdified derivation."""
    rng = np.random.default_rng(5)
    for name in MODELS:
        desc = Dm.load(name)
        a = described_functions(desc, POINT_M, _accel(desc))
        b = sympy_source(desc, POINT_M, _accel(desc))
        for _ in range(10):
            pt = [*rng.normal(0, 0.05, len(a.layout)), rng.uniform(0.05, 0.3)]
            assert abs(float(a.scaled(*pt)) - float(b(*pt))) <= 1e-12 * (1 + abs(float(b(*pt))))


def test_neutral_chain_sits_at_the_essential_spectrum():
    """phi''(t - 2 tau) with gain A: the linearisation holds -A phi''(t - 2 tau), and the
    characteristic roots of large modulus approach Re lambda = ln|A| / (2 tau) ([12])."""
    desc = Dm.load("paper_acceleration")
    tau = 0.1
    for accel in (0.1, 0.5, -0.3):
        model = described_functions(desc, POINT_M, accel)
        chi = characteristic_function(model, tau)
        assert chi.neutral and math.isclose(chi.neutral_coefficient, -accel, rel_tol=1e-12)
        roots = rightmost_roots(model, tau)
        chain = roots[np.abs(roots.imag) > 100]
        assert chain.size, roots
        assert np.all(np.abs(chain.real - math.log(abs(accel)) / (2 * tau)) <= 0.05)


def test_unstable_essential_spectrum_is_refused():
    desc = Dm.load("paper_acceleration")
    for accel in (1.0, -1.5, math.nan):
        with pytest.raises(Dm.DescriptionError, match="acceleration gain"):
            described_functions(desc, POINT_M, accel)
