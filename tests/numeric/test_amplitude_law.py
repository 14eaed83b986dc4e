"""Continuation amplitude vs the multiple-scales amplitude law (36) near tau_c, every model.

(36): rho = 2 sqrt(-Re gamma / Re Delta (tau - tau_c)), with gamma and Delta from the symbolic
derivation (``derive.analysis.analyze``) -- the collocation orbits of the full nonlinear DDE
are the independent check.
"""

from __future__ import annotations

import numpy as np
import pytest

from derive.numeric import branch_measures

#: |continuation / (36) - 1| measured at tau - tau_c ~ AMPLITUDE_LAW_DTAUS = (1e-4, 3e-5, 1e-5,
#: 3e-6) s; the limit is 10 times these (and never above the 1 % of the paper's check).  The
#: error is the O(tau - tau_c) correction to (36): it shrinks with the distance.
RATIO_MEASURED = {
    "delays_1_1_1": (2.0e-3, 6.0e-4, 2.0e-4, 4.9e-5),
    "delays_1_3_3": (4.2e-3, 1.3e-3, 4.2e-4, 1.4e-4),
    "delays_2_3_3": (5.0e-3, 1.5e-3, 5.0e-4, 1.5e-4),
    "paper": (3.1e-3, 9.1e-4, 3.0e-4, 7.9e-5),
    "paper_acceleration": (4.8e-3, 1.4e-3, 4.6e-4, 7.5e-5),
}
#: |orbit-fitted Re Delta / multiple-scales Re Delta - 1| measured; the limit is 10 times
RE_DELTA_MEASURED = {"delays_1_1_1": 9.2e-8, "delays_1_3_3": 5.0e-8, "delays_2_3_3": 3.9e-7,
                     "paper": 4.6e-8, "paper_acceleration": 4.3e-7}
#: |tau-intercept of that fit| (s) measured (the branch starts at the numeric Hopf point)
INTERCEPT_MEASURED = {"delays_1_1_1": 6.6e-11, "delays_1_3_3": 5.4e-11,
                      "delays_2_3_3": 1.0e-12, "paper": 7.4e-11, "paper_acceleration": 4.2e-10}


@pytest.fixture(scope="module")
def small_orbits(case):
    """(tau - tau_c, amplitude) of 40 x 4 orbits at roughly AMPLITUDE_LAW_DTAUS."""
    r = case.analysis
    return branch_measures.small_orbits(case.model, case.hopf,
                                        4 * r.gamma.real / -r.delta.real)


def test_every_model_has_an_amplitude_law(case):
    r = case.analysis
    assert r.criticality == "supercritical" and r.delta.real < 0 < r.gamma.real
    assert set(RATIO_MEASURED) == set(RE_DELTA_MEASURED) == set(INTERCEPT_MEASURED)
    assert case.name in RATIO_MEASURED, "a new model needs its measured figures here"


def test_amplitude_law_36(case, small_orbits):
    """Ratio continuation/(36) -> 1 as tau -> tau_c: one limit per distance, decreasing."""
    r = case.analysis
    dt, amp = small_orbits[:, 0], small_orbits[:, 1]
    assert np.allclose(dt, branch_measures.AMPLITUDE_LAW_DTAUS, rtol=0.01)  # aimed right
    rho = 2 * np.sqrt(-r.gamma.real / r.delta.real * dt)  # (36)
    assert np.allclose([r.amplitude(case.hopf.tau_c + x) for x in dt], rho, rtol=1e-12)
    errors = np.abs(amp / rho - 1)
    limits = np.minimum(10 * np.array(RATIO_MEASURED[case.name]), 0.01)
    assert np.all(errors <= limits), (errors, limits)
    assert np.all(np.diff(errors) < 0), f"not decreasing towards tau_c: {errors}"


def test_cubic_coefficient_from_orbits_alone(case):
    """tau - tau_c = A^2 / c + O(A^4) fitted on collocation orbits alone; Re Delta =
    -4 Re gamma / c with Re gamma = tau_c Re dlambda/dtau, the numeric crossing speed (no
    normal form), vs multiple scales."""
    re_delta, start = branch_measures.orbit_fitted_re_delta(case.model, case.hopf)
    assert abs(start) <= 10 * INTERCEPT_MEASURED[case.name], start
    err = abs(re_delta / case.analysis.delta.real - 1)
    assert err <= 10 * RE_DELTA_MEASURED[case.name], (re_delta, case.analysis.delta.real)
