"""Crossings, their directions and the choice of the first loss of stability."""

import numpy as np
import pytest

from derive import analysis as A
from derive.parameters import POINT_M, PhysicalParameters


def _root_near(params, lam, tau):
    """Newton on D(lambda) = 0 (8) at fixed tau, complex lambda."""
    for _ in range(50):
        d = complex(A.evaluate("characteristic", params, complex(lam), tau))
        h = 1e-7
        dd = (complex(A.evaluate("characteristic", params, complex(lam + h), tau)) - d) / h
        lam = lam - d / dd
    return lam


@pytest.mark.parametrize("kf", [250.0, 500.0, 5000.0])
def test_direction_matches_root_motion(kf):
    p = POINT_M.replace(kf=kf)
    for x in A.crossings(p, tau_max=3.0):
        dt = 1e-5
        before = _root_near(p, 1j * x.omega, x.tau - dt)
        after = _root_near(p, 1j * x.omega, x.tau + dt)
        assert np.sign(after.real - before.real) == x.direction
        assert np.sign(after.real) == x.direction


def test_first_loss_is_chosen_from_all_crossings():
    r = A.analyze(POINT_M, tau_max=5.0)
    assert len(r.crossings) >= 3
    assert r.tau_c == min(x.tau for x in r.crossings if x.direction > 0)
    assert r.stable_intervals[0] == (0.0, r.tau_c)


def test_unstable_at_zero_delay():
    r = A.analyze(POINT_M.replace(P=1.0))
    assert not r.stable_at_zero_delay
    assert r.tau_c is None and r.message


def test_no_crossing():
    r = A.analyze(PhysicalParameters(kf=0.0, F=0.0, P=12.0), tau_max=0.05)
    assert r.stable_at_zero_delay and r.tau_c is None and r.crossings == []


def test_pure_pd_case_without_foot_feedback():
    """F_r = 0 makes (15), (16) 0/0; the crossings then come from the null vector of
    (10), (11).  Checked against the direct Newton root of (8)."""
    p = PhysicalParameters(kf=0.0, F=0.0, P=12.0)
    r = A.analyze(p)
    assert r.tau_c is not None
    assert abs(complex(A.evaluate("characteristic", p, 1j * r.omega_c, r.tau_c))) < 1e-10


def test_amplitude_law_point_m():
    r = A.analyze(POINT_M)
    dtau = 3.4627225e-05
    expected = 2 * np.sqrt(-r.gamma.real / r.delta.real * dtau)
    assert r.amplitude(r.tau_c + dtau) == pytest.approx(expected, rel=1e-14)


def test_bad_tau_max():
    with pytest.raises(ValueError):
        A.analyze(POINT_M, tau_max=0.0)


def test_on_static_boundary_is_reported_not_crossed():
    """k_f = 0 puts point M exactly on (12) (P = a + b): lambda = 0 for every delay."""
    r = A.analyze(POINT_M.replace(kf=0.0))
    assert r.on_static_boundary and r.tau_c is None and r.crossings == []


def test_vectorised_counts_match_crossing_walk_and_spectral():
    from derive.numeric.linear import unstable_root_count

    rng = np.random.default_rng(11)
    P = rng.uniform(0, 40, 60)
    D = rng.uniform(0, 15, 60)
    tau = rng.uniform(0.02, 0.6, 60)
    counts = A.unstable_root_counts(tau, P=P, D=D)
    for i in range(60):
        p = POINT_M.replace(P=float(P[i]), D=float(D[i]))
        r = A.analyze(p, tau_max=float(tau[i]))
        walk = r.unstable_roots_at_zero_delay + 2 * sum(x.direction for x in r.crossings)
        assert counts[i] == walk
        if i < 25:
            assert counts[i] == unstable_root_count(p, float(tau[i])), (p, tau[i])
