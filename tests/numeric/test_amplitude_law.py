"""Continuation amplitude vs the multiple-scales amplitude law (36) near tau_c.

(36): rho = 2 sqrt(-Re gamma / Re Delta (tau - tau_c)), with gamma and Delta from the symbolic
derivation (``derive.analysis.analyze``) -- the continuation is the independent check.
"""

from __future__ import annotations

import numpy as np
import pytest

from derive.analysis import analyze
from derive.numeric import checks


@pytest.fixture(scope="module")
def derived(params):
    r = analyze(params)
    return r.gamma.real, r.delta.real


@pytest.fixture(scope="module")
def small_orbits(model, hopf, derived):
    """(tau - tau_c, amplitude) of 40 x 4 orbits at roughly AMPLITUDE_LAW_DTAUS."""
    return checks.small_orbits(model, hopf, 4 * derived[0] / -derived[1])


def _ratio_errors(small_orbits, re_gamma, re_delta):
    rho = 2 * np.sqrt(-re_gamma / re_delta * small_orbits[:, 0])
    return np.abs(small_orbits[:, 1] / rho - 1)


def test_amplitude_law_36(small_orbits, derived):
    """Ratio continuation/(36) -> 1: <= 1% for tau - tau_c <= 1e-4 s, decreasing to tau_c."""
    errors = _ratio_errors(small_orbits, *derived)
    assert np.all(errors <= 0.01), errors
    assert np.all(np.diff(errors) < 0), f"not decreasing towards tau_c: {errors}"


def test_small_amplitude_slope_without_normal_form(model, hopf, derived):
    """tau - tau_c = A^2 / c + O(A^4) fitted on collocation orbits alone, vs (36).

    Re gamma is our own crossing speed tau_c Re dlambda/dtau; the fitted c gives
    Re Delta = -4 Re gamma / c, compared with the derivation's value.
    """
    re_delta, start = checks.orbit_fitted_re_delta(model, hopf)
    assert abs(start) < 1e-9  # the branch starts at our Hopf point
    assert abs(re_delta / derived[1] - 1) <= 2e-6, re_delta  # measured 4.6e-8
