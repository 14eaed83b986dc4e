"""Direct simulation of the full DDE vs the continuation just above tau_c."""

from __future__ import annotations

import numpy as np
import pytest

from derive.numeric.collocation import CollocationSystem, Orbit
from derive.numeric.continuation import orbit_at_tau
from derive.numeric.simulate import SimulationOptions, peak_values, simulate, simulated_amplitude


def _continuation(model, branch, tau):
    p = min(branch.points[1:], key=lambda q: abs(q.tau - tau))
    u, _ = orbit_at_tau(CollocationSystem(model, p.orbit.mesh), p.orbit.vector(), tau)
    return Orbit.from_vector(p.orbit.mesh, u)


@pytest.mark.parametrize("start", [0.004, 0.011])
def test_attracting_cycle_amplitude(model, params, hopf, branch, start):
    """From below and from above, the motion settles on the continuation's cycle."""
    tau = hopf.tau_c + 2e-3
    orbit = _continuation(model, branch, tau)
    amp, raw = simulated_amplitude(params, tau, SimulationOptions(initial_amplitude=start))
    assert abs(amp / orbit.amplitude - 1) <= 1e-6, (amp, orbit.amplitude)
    assert abs(raw / orbit.amplitude - 1) <= 1e-4


def test_simulated_period(params, model, hopf, branch):
    tau = hopf.tau_c + 2e-3
    orbit = _continuation(model, branch, tau)
    traj = simulate(params, tau, SimulationOptions(duration=200.0))
    # peak times from the sign changes of phi' in the last half
    psi, t = traj.psi, traj.t
    idx = np.nonzero((psi[:-1] > 0) & (psi[1:] <= 0) & (t[:-1] > 100.0))[0]
    tz = t[idx] + traj.h * psi[idx] / (psi[idx] - psi[idx + 1])
    period = np.mean(np.diff(tz))
    assert abs(period / orbit.period - 1) <= 1e-4


def test_below_tau_c_the_sway_decays(params, hopf):
    traj = simulate(params, hopf.tau_c - 5e-3, SimulationOptions(duration=120.0))
    peaks = peak_values(traj)
    assert peaks[-1] < 1e-2 * peaks[0]


def test_contraction_rate_is_the_floquet_multiplier(params, hopf):
    """Peak deviations from the cycle shrink by the leading non-trivial multiplier per period."""
    from derive.numeric.continuation import ContinuationOptions, continue_branch

    tau = hopf.tau_c + 5e-3
    point = continue_branch(params, ContinuationOptions(tau_max=tau), hopf=hopf).points[-1]
    assert abs(point.tau - tau) < 1e-12 and point.floquet_reliable
    traj = simulate(params, tau, SimulationOptions(duration=100.0, initial_amplitude=0.02))
    dev = peak_values(traj) - point.amplitude
    usable = np.nonzero((np.abs(dev) < 1e-3 * point.amplitude)
                        & (np.abs(dev) > 1e-8 * point.amplitude))[0]
    ratios = dev[usable[1:]] / dev[usable[1:] - 1]
    assert ratios.size >= 5
    assert abs(np.median(ratios[-5:]) / point.floquet_max - 1) <= 1e-3
