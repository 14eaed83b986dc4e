"""The branch of point M against DDE-BIFTOOL (derive/paper/reference/ddebiftool_point_M.json).

Both tools discretise with 40 intervals x degree 4 Gauss-Legendre collocation; points are
compared at equal distance tau - tau_c from each tool's own Hopf point, on the part of the
branch with period < 5 s.  Our orbit is solved exactly at the reference's tau - tau_c
(no interpolation on our side).
"""

from __future__ import annotations

import numpy as np
import pytest

from derive.numeric.branch_measures import reference_deviations

#: DDE-BIFTOOL's amplitude is the largest |phi| on its mesh points, below the profile's maximum
#: by up to 1 - cos(pi h) for a harmonic profile sampled with a step h (in periods):
#: 1 - cos(pi/160) = 1.93e-4 on 160 uniform points per period (our profiles have a flatter peak
#: than a harmonic one, at most 1 and down to 0.57 times its curvature).  DDE-BIFTOOL adapts its
#: mesh, which leaves fewer points at the flat peaks: measured max 2.233e-4, 3.05e-5 above the
#: uniform bound (a local step ~8 % above 1/160); the slack allows 5e-5.
SAMPLING_BOUND = 1 - np.cos(np.pi / 160)
SAMPLING_SLACK = 5e-5


@pytest.fixture(scope="module")
def deviations(model, hopf, branch, reference):
    return reference_deviations(model, hopf, branch, reference)


def test_compared_part_of_the_reference(deviations, reference):
    """Every reference orbit of period < 5 s (all but the Hopf point) is compared."""
    ref = [r for r in reference["psol_branch"] if r["amplitude_rad"] > 0 and r["period_s"] < 5.0]
    assert deviations.shape == (len(ref), 3) and len(ref) >= 30
    assert np.allclose(deviations[:, 0], [r["tau"] - reference["hopf"]["tau_c"] for r in ref])


def test_branch_reaches_past_the_compared_part(branch):
    assert max(p.period for p in branch.points) > 5.0


def test_period_against_ddebiftool(deviations):
    worst = np.max(np.abs(deviations[:, 2]))
    assert worst <= 3e-5, f"period deviation {worst:.2e}"  # measured 2.6e-6


def test_amplitude_against_ddebiftool_is_its_sampling(deviations):
    """On every compared point: 0 <= ours / DDE-BIFTOOL - 1 <= 1 - cos(pi/160) + slack, the
    reference being a sampled maximum of the profile (measured min 9.8e-7, max 2.233e-4)."""
    dev = deviations[:, 1]
    assert np.all(dev >= 0.0), dev.min()
    assert np.all(dev <= SAMPLING_BOUND + SAMPLING_SLACK), dev.max()


def test_branch_ends_at_the_saddles_like_ddebiftool(branch, reference):
    """Period blow-up: the orbit reaches the saddle equilibria +-phi* near the same tau."""
    end = branch.end
    assert end.reason == "period diverging"
    phi_star = end.saddles[0]
    last = branch.points[-1]
    assert abs(last.amplitude / phi_star - 1) < 1e-7  # measured 1.2e-8
    tail = [r for r in reference["psol_branch"] if r["period_s"] > 20.0]
    assert len(tail) >= 2
    ref_tau = np.mean([r["tau"] for r in tail])
    ref_spread = np.ptp([r["tau"] for r in tail])
    assert abs(end.tau_blowup - ref_tau) <= max(ref_spread, 1e-7)
    # the amplitude DDE-BIFTOOL converges to is the same saddle
    assert abs(tail[-1]["amplitude_rad"] / phi_star - 1) < 1e-6
