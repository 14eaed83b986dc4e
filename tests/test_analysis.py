"""The one analysis: crossings, their directions, the first loss of stability, for every
model, checked against the characteristic function itself (Newton on D, no frequency
polynomial) and against the paper's own (8) and (36)."""

import math

import numpy as np
import pytest
import sympy as sp

from derive import analysis as A
from derive.backends import get_backend
from derive.models import load, shipped_models
from derive.paper import printed
from derive.paper.expressions import evaluate as paper_evaluate
from derive.parameters import POINT_M, PhysicalParameters

MODELS = shipped_models()


def _root_near(desc, params, accel, lam, tau):
    """Newton on D(lambda) = 0 at fixed tau, complex lambda (the model's characteristic
    function and its lambda-derivative)."""
    be = get_backend("python", desc)
    for _ in range(50):
        d, d_lam, _ = be.characteristic(params, accel, complex(lam), tau)
        lam = lam - d / d_lam
    return lam


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("kf", [250.0, 5000.0])
def test_direction_matches_root_motion(name, kf):
    desc = load(name)
    accel = desc.default_values().get("A", 0.0)
    p = POINT_M.replace(kf=kf)
    xs = A.analyze(p, 3.0, model=desc).crossings
    assert xs
    for x in xs:
        dt = 1e-5
        before = _root_near(desc, p, accel, 1j * x.omega, x.tau - dt)
        after = _root_near(desc, p, accel, 1j * x.omega, x.tau + dt)
        assert np.sign(after.real - before.real) == x.direction
        assert np.sign(after.real) == x.direction


def test_first_loss_is_chosen_from_all_crossings():
    r = A.analyze(POINT_M, tau_max=5.0)
    assert len(r.crossings) >= 3
    assert r.tau_c == min(x.tau for x in r.crossings if x.direction > 0)
    assert r.stable_intervals[0] == (0.0, r.tau_c)


def _x(tau, direction):
    return A.Crossing(tau, 1.0, direction, 0, float(direction))


def test_stability_walk_rule():
    """The count starts at N(0) and changes by 2 x direction; the first loss is the first
    crossing from 0 to a positive count -- not the first destabilising crossing."""
    # unstable at zero delay (2 roots), stabilised at 0.1, destabilised at 0.3
    intervals, first = A.stability_walk(2, [_x(0.1, -1), _x(0.3, 1), _x(0.5, 1)])
    assert intervals == [(0.1, 0.3)] and first.tau == 0.3
    # 4 unstable roots: a stabilising crossing to 2 does not make it stable
    intervals, first = A.stability_walk(4, [_x(0.1, -1), _x(0.2, 1)])
    assert intervals == [] and first is None
    # stability switches: stable, unstable, stable again, unstable for good
    intervals, first = A.stability_walk(0, [_x(0.1, 1), _x(0.2, -1), _x(0.4, 1)])
    assert intervals == [(0.0, 0.1), (0.2, 0.4)] and first.tau == 0.1
    intervals, first = A.stability_walk(0, [])
    assert intervals == [(0.0, None)] and first is None


def test_unstable_at_zero_delay():
    r = A.analyze(POINT_M.replace(P=1.0))
    assert not r.stable_at_zero_delay and r.unstable_roots_at_zero_delay == 1
    assert r.tau_c is None and r.message.startswith("unstable at zero delay (1 unstable")


def test_no_crossing():
    r = A.analyze(PhysicalParameters(kf=0.0, F=0.0, P=12.0), tau_max=0.05)
    assert r.stable_at_zero_delay and r.tau_c is None and r.crossings == []


def test_pure_pd_case_without_foot_feedback():
    """F_r = 0: the crossings are still found (E1 has a double root structure there) and are
    roots of the paper's own (8)."""
    p = PhysicalParameters(kf=0.0, F=0.0, P=12.0)
    r = A.analyze(p)
    assert r.tau_c is not None
    d = complex(paper_evaluate("characteristic", p, 1j * r.omega_c, r.tau_c))
    assert abs(d) < 3e-15 * (1 + r.omega_c**2)  # measured 2.4e-16


def test_amplitude_law_is_the_printed_36():
    r = A.analyze(POINT_M)
    dtau = 3.4627225e-05
    rho = printed.PRINTED["amplitude_36"].expr.subs({
        printed.re_gamma: r.gamma.real, printed.re_delta: r.delta.real,
        printed.tau: r.tau_c + dtau, printed.tau_c: r.tau_c})
    assert r.amplitude(r.tau_c + dtau) == pytest.approx(float(sp.N(rho)), rel=1e-13)
    assert r.amplitude(r.tau_c - dtau) == 0.0


def test_bad_tau_max():
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(ValueError):
            A.analyze(POINT_M, tau_max=bad)


def test_on_static_boundary_is_reported_not_crossed():
    """k_f = 0 puts point M exactly on (12) (P = a + b): lambda = 0 for every delay."""
    r = A.analyze(POINT_M.replace(kf=0.0))
    assert r.on_static_boundary and r.tau_c is None and r.crossings == []


@pytest.mark.parametrize("name", MODELS)
def test_c_counts_match_the_crossing_walk(name):
    """The C runtime's unstable-root count at a delay (the batch the charts use) equals
    N(0+) + 2 x the directions of the crossings below it, walked in Python."""
    desc = load(name)
    accel = desc.default_values().get("A", 0.0)
    rng = np.random.default_rng(11)
    P, D = rng.uniform(0, 40, 40), rng.uniform(0, 15, 40)
    tau = rng.uniform(0.02, 0.6, 40)
    lib = get_backend("c", desc).lib
    rows = np.tile([*POINT_M.as_dict().values()], (40, 1))
    rows[:, 6], rows[:, 7] = P, D
    status, counts = lib.unstable_root_counts(rows, tau, accel)
    assert np.all(status == 0)
    for i in range(40):
        p = POINT_M.replace(P=float(P[i]), D=float(D[i]))
        r = A.analyze(p, float(tau[i]), model=desc)
        walk = r.unstable_roots_at_zero_delay + 2 * sum(x.direction for x in r.crossings)
        assert counts[i] == walk, (p, tau[i])
