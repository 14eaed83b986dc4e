"""Step control of the continuation: the default branch of point M keeps the orbits that main's
code computed before the rework (tests/numeric/data/branch_point_M_9cf6e71.json), and the
subcritical branch at alpha = 2500 Nm strides to its fold of cycles and past it, as
DDE-BIFTOOL finds it."""

from __future__ import annotations

import json
import pathlib

import numpy as np
import pytest

from derive.numeric.collocation import CollocationSystem, Orbit
from derive.numeric.continuation import (
    ContinuationOptions,
    _weights,
    continue_branch,
    newton_correct,
    orbit_at_tau,
)
from derive.numeric.linear import hopf_point
from derive.numeric.rhs import model_functions
from derive.parameters import POINT_M

#: main's default branch of point M (40 x 4), recorded with the code of commit 9cf6e71
MAIN = json.loads((pathlib.Path(__file__).parent / "data" / "branch_point_M_9cf6e71.json")
                  .read_text())
#: DDE-BIFTOOL (same mesh, 40 x 4) at alpha = 2500 Nm, issue 12: its fold of cycles after 46
#: points, at tau = 0.104429 s with amplitude 4.46 rad (its branch point next to the turn)
DDEBIFTOOL_FOLD_TAU = 0.104429
DDEBIFTOOL_FOLD_AMPLITUDE = 4.46


def _at_period(system, guess, period):
    """The orbit of the given period near ``guess`` (tau free)."""
    row = np.zeros(guess.size)
    row[-2] = 1.0
    g = guess.copy()
    g[-2] = period
    w = _weights(system.mesh, 2 * np.pi / period, 1e-3)
    return newton_correct(system, g, guess, row, period, w, 1e-11, 20)[0]


def test_default_branch_keeps_mains_orbits(model, branch):
    """Where the branch is a graph over tau (uniform mesh, period < 6.1 s) every orbit main
    recorded is found again at main's tau, from the nearest point of today's branch: amplitude
    within 1e-6 rad (measured 2.2e-13).  Beyond, on adapted meshes, tau hardly moves while the
    period grows 6 -> 30 s, so the orbits are compared at main's period: amplitude within
    1e-6 rad (measured 6.6e-9), tau within 1e-6 s (measured 2.9e-7; main's own points jitter
    by ~1e-7 there)."""
    pts = branch.points[1:]
    taus = np.array([p.tau for p in pts])
    periods = np.array([p.period for p in pts])
    uniform = np.array([p.period <= 3 * branch.hopf.period for p in pts])
    worst_uniform = worst_adapted = worst_tau = 0.0
    for r in MAIN["points"][1:]:
        if r["uniform_mesh"]:
            p = pts[int(np.argmin(np.where(uniform, np.abs(taus - r["tau"]), np.inf)))]
            u, _ = orbit_at_tau(CollocationSystem(model, p.orbit.mesh), p.orbit.vector(),
                                r["tau"])
            o = Orbit.from_vector(p.orbit.mesh, u)
            worst_uniform = max(worst_uniform, abs(o.amplitude - r["amplitude"]))
        else:
            p = pts[int(np.argmin(np.abs(np.log(periods / r["period"]))))]
            u = _at_period(CollocationSystem(model, p.orbit.mesh), p.orbit.vector(),
                           r["period"])
            o = Orbit.from_vector(p.orbit.mesh, u)
            worst_adapted = max(worst_adapted, abs(o.amplitude - r["amplitude"]))
            worst_tau = max(worst_tau, abs(o.tau - r["tau"]))
    assert sum(r["uniform_mesh"] for r in MAIN["points"]) >= 30
    assert worst_uniform <= 1e-6, worst_uniform
    assert worst_adapted <= 1e-6, worst_adapted
    assert worst_tau <= 1e-6, worst_tau


def test_default_branch_keeps_its_blowup_delay(branch):
    """The period passes 30 s at main's delay to within the jitter of that delay on a 40 x 4
    mesh (DDE-BIFTOOL's tail spreads over 4e-7 s; measured difference 5e-8 s)."""
    assert branch.end.reason == MAIN["end_reason"] == "period diverging"
    assert abs(branch.end.tau_blowup - MAIN["tau_blowup"]) <= 4e-7
    assert not branch.folds  # the tau jitter near the saddles is no fold of cycles


@pytest.fixture(scope="module")
def subcritical():
    model = model_functions("paper", POINT_M.replace(alpha=2500.0))
    hopf = hopf_point(model)
    return model, continue_branch(model, ContinuationOptions(max_points=60), hopf=hopf)


def test_subcritical_branch_turns_back_to_its_fold(subcritical):
    """alpha = 2500 Nm (above the Bautin value 1639 Nm): the orbits born at tau_c exist below
    it and are unstable, until the branch turns at its fold of cycles, found within 150 points
    (measured: point 35) at DDE-BIFTOOL's tau to 1e-4 s (measured 1.6e-6 s)."""
    _, branch = subcritical
    assert len(branch.folds) == 1
    fold = branch.folds[0]
    assert fold.index < 150
    assert abs(fold.tau - DDEBIFTOOL_FOLD_TAU) <= 1e-4, fold.tau
    before = branch.points[1:fold.index]
    assert all(p.tau < branch.hopf.tau_c for p in before)
    assert all(not p.stable and p.floquet_reliable for p in before)
    assert np.all(np.diff([p.tau for p in before]) < 0)
    # the turning point: no orbit of the branch has a smaller tau (the located fold is the
    # minimum to rounding)
    assert min(p.tau for p in branch.points) >= fold.tau - 1e-12
    assert branch.points[fold.index].tau == fold.tau


def test_fold_has_a_multiplier_passing_one(subcritical):
    """At the fold a real Floquet multiplier passes +1 (measured 1.0012 before, 1.0000011 at
    the fold, 0.98696 after): the large orbits beyond it are stable."""
    _, branch = subcritical
    fold = branch.folds[0]
    assert fold.multiplier_crosses_one
    assert fold.multiplier_before.real > 1 > fold.multiplier_after.real
    assert abs(fold.multiplier_at - 1) <= 1e-4
    assert branch.points[fold.index + 1].stable


def test_branch_goes_on_beyond_the_fold(subcritical):
    """Past the fold tau grows again with the amplitude; at DDE-BIFTOOL's tau the orbit just
    beyond the turn has its amplitude 4.46 rad (measured 4.4633)."""
    model, branch = subcritical
    fold = branch.folds[0]
    after = branch.points[fold.index + 1:]
    assert len(after) >= 20 and branch.end.reason == "max_points"
    assert np.all(np.diff([p.tau for p in after]) > 0)
    assert np.all(np.diff([p.amplitude for p in after]) > 0)
    assert all(p.stable for p in after if p.floquet_reliable)
    p = after[0]
    u, _ = orbit_at_tau(CollocationSystem(model, p.orbit.mesh), p.orbit.vector(),
                        DDEBIFTOOL_FOLD_TAU)
    amp = Orbit.from_vector(p.orbit.mesh, u).amplitude
    assert abs(amp - DDEBIFTOOL_FOLD_AMPLITUDE) <= 0.005, amp


def _synthetic(multipliers, reliable=True, taus=None):
    """Branch points at tau = 0.1, 0.2, ... (or ``taus``) with the given multipliers (trivial
    one first)."""
    from derive.numeric.continuation import BranchPoint

    taus = taus or [0.1 * (k + 1) for k in range(len(multipliers))]
    return [BranchPoint(tau=taus[k], amplitude=0.01 * (k + 1), period=2.0 + k,
                        floquet_max=float(np.max(np.abs(m[1:]))), stable=True,
                        trivial_error=0.0, newton_iterations=0, orbit=None,
                        floquet_reliable=reliable, multipliers=np.array(m, dtype=complex))
            for k, m in enumerate(multipliers)]


def test_period_doubling_and_torus_detected():
    """A real multiplier through -1 is a period doubling, a complex pair through |mu| = 1 a
    torus bifurcation, each at the linear interpolation of |mu| - 1 between the two points
    (here |mu| 0.9 -> 1.1: half-way; 0.95 -> 1.05 at argument 0.5 rad: half-way)."""
    from derive.numeric.continuation import stability_changes

    pair = [0.95 * np.exp(0.5j), 0.95 * np.exp(-0.5j)]
    out = [1.05 * np.exp(0.5j), 1.05 * np.exp(-0.5j)]
    pts = _synthetic([[1, 0.5, 0.1], [1, -0.9, 0.1], [1, -1.1, 0.1], [1, -1.2, *pair],
                      [1, -1.3, *out]])
    changes = stability_changes(pts)
    assert [c.kind for c in changes] == ["period doubling", "torus"]
    pd, tor = changes
    assert pd.index == 2 and abs(pd.tau - 0.25) <= 1e-12 and pd.destabilising
    assert pd.multiplier_before == -0.9 and pd.multiplier_after == -1.1
    assert tor.index == 4 and abs(tor.tau - 0.45) <= 1e-12 and tor.destabilising
    assert abs(tor.amplitude - 0.045) <= 1e-12 and abs(tor.period - 5.5) <= 1e-12


def test_no_false_stability_changes():
    """Not a stability change of these kinds: a real multiplier through +1 where tau turns
    (a fold's), a pair that has just split off the real axis near +1 (argument below 1e-2
    rad), the Hopf point (index 0), points whose multipliers are not resolved, and a
    multiplier inside the circle replaced by another inside (0.9 -> 0.01 as the closest to
    +1 while the one outside stays outside)."""
    from derive.numeric.continuation import stability_changes

    near_one = [[1, 0.99, 0.1], [1, 1.01, 0.1], [1, 0.995 * np.exp(0.005j),
                                                 0.995 * np.exp(-0.005j)],
                [1, 1.005 * np.exp(0.005j), 1.005 * np.exp(-0.005j)]]
    assert stability_changes(_synthetic(near_one, taus=[0.1, 0.2, 0.15, 0.1])) == ()
    assert stability_changes(_synthetic([[1, 0.5], [1, 1.9, 0.3], [1, 5.7, 0.01]])) == ()
    assert stability_changes(_synthetic([[1, -0.9], [1, -1.1]])) == ()  # from the Hopf point
    assert stability_changes(_synthetic([[1, 0.5], [1, -0.9], [1, -1.1]], reliable=False)) == ()


def test_branch_point_where_tau_does_not_turn():
    """A real multiplier through +1 while tau keeps growing is a branch point (the
    symmetry-breaking pitchfork of an odd model), interpolated at |mu| = 1."""
    from derive.numeric.continuation import stability_changes

    (c,) = stability_changes(_synthetic([[1, 0.5], [1, 0.9, 0.2], [1, 1.1, 0.1],
                                         [1, 1.3, 0.1]]))
    assert c.kind == "branch point" and c.index == 2 and abs(c.tau - 0.25) <= 1e-12
    assert c.destabilising


def test_point_m_branch_ends_in_a_fall(branch):
    """Point M's branch ends at the saddles (the fall) with no multiplier leaving the unit
    circle on the way (every orbit stable)."""
    assert branch.end.fall and branch.end.reason == "period diverging"
    assert abs(branch.end.amplitude - branch.end.saddles[0]) <= 1e-5
    assert branch.changes == ()


def test_branch_without_saddles_ends_at_the_amplitude_bound(subcritical):
    """alpha = 2500 Nm has no saddle equilibria: with amplitude_max the branch ends there, past
    its fold, where the amplitude passes the bound (interpolated between the last two
    points); it is no fall."""
    model, _ = subcritical
    hopf = hopf_point(model)
    branch = continue_branch(model, ContinuationOptions(max_points=200, amplitude_max=6.0),
                             hopf=hopf)
    end = branch.end
    assert end.reason == "amplitude bound" and not end.fall and end.saddles == ()
    a, b = branch.points[-2], branch.points[-1]
    assert a.amplitude <= 6.0 < b.amplitude == end.amplitude
    assert min(a.tau, b.tau) <= end.tau_amplitude <= max(a.tau, b.tau)
    assert len(branch.folds) == 1 and branch.folds[0].index < len(branch.points) - 1


def test_refined_mesh_checks_run_only_where_a_result_depends_on_them(model, branch,
                                                                   monkeypatch):
    """The cross-check of the multipliers on the mesh with twice the intervals (adapted part,
    periods above 3 Hopf periods) runs only beside a candidate fold or change of stability,
    or where a point's stability differs from the last resolved point (issue 12: it ran on
    every such point, ~15 % of the branch): on point M's branch at most 2 checks (measured 1,
    at T = 29.8 s, where huge multipliers happen to include one at 1; main ran 9), and
    checking every adapted point eagerly gives the flags the branch reports."""
    from derive.numeric import continuation as C
    from derive.numeric.collocation import FloquetSummary

    calls = []
    checked = C._floquet_confirmed

    def counting(*args, **kwargs):
        calls.append(args[1][-2])
        return checked(*args, **kwargs)

    monkeypatch.setattr(C, "_floquet_confirmed", counting)
    again = continue_branch(model, ContinuationOptions(), hopf=branch.hopf)
    assert len(calls) <= 2, calls
    limit = 3 * branch.hopf.period
    eager = []
    for p in again.points:
        ok = bool(p.trivial_error <= ContinuationOptions().floquet_trust)
        if ok and p.period > limit:
            summ = FloquetSummary(p.trivial_error, p.floquet_max, p.stable)
            ok = checked(CollocationSystem(model, p.orbit.mesh), p.orbit.vector(), summ,
                         ContinuationOptions().floquet_trust)
        eager.append(ok)
    assert sum(1 for p in again.points if p.period > limit and p.floquet_reliable) >= 5
    assert [p.floquet_reliable for p in again.points] == eager
