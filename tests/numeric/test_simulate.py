"""Direct simulation of the full DDE vs the continuation just above tau_c (retarded models)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from derive.models import load, shipped_models
from derive.numeric.collocation import CollocationOptions, CollocationSystem, Mesh, Orbit
from derive.numeric.continuation import orbit_at_amplitude, orbit_at_tau
from derive.numeric.rhs import model_functions
from derive.numeric.simulate import SimulationOptions, peak_values, simulate, simulated_amplitude

RETARDED = [name for name in shipped_models() if not load(name).neutral]
#: the simulated cycle is compared at tau_c (1 + ABOVE) (2e-3 s above point M's tau_c; relative,
#: so that the transients of the models with a larger tau_c decay as fast)
ABOVE = 0.0177
#: the simulation step (s) aimed at: the default tau / 16 of point M
STEP = 0.0072


def _options(tau: float, **kw) -> SimulationOptions:
    return SimulationOptions(steps_per_delay=max(16, math.ceil(tau / STEP)), **kw)


#: the tests of the retarded models (the neutral one is refused, tested below)
on_retarded = pytest.mark.parametrize("case", RETARDED, indirect=True)


@pytest.fixture(scope="module")
def cycle(case) -> Orbit:
    """The 40 x 4 orbit at tau_c (1 + ABOVE): aimed by (36), then solved at that tau."""
    r, hopf = case.analysis, case.hopf
    tau = hopf.tau_c * (1 + ABOVE)
    system = CollocationSystem(case.model, Mesh.uniform(CollocationOptions()))
    u, _ = orbit_at_amplitude(system, hopf, r.amplitude(tau))
    u, _ = orbit_at_tau(system, u, tau)
    return Orbit.from_vector(system.mesh, u)


@on_retarded
@pytest.mark.parametrize("start", [0.5, 1.4])
def test_attracting_cycle_amplitude(case, cycle, start):
    """From below and from above, the motion settles on the continuation's cycle (Aitken
    extrapolated and raw last peak; measured <= 3.1e-8 for both over the models)."""
    amp, raw = simulated_amplitude(case.model, cycle.tau,
                                   _options(cycle.tau, initial_amplitude=start * cycle.amplitude))
    assert abs(amp / cycle.amplitude - 1) <= 3e-7, (amp, cycle.amplitude)
    assert abs(raw / cycle.amplitude - 1) <= 3e-7, (raw, cycle.amplitude)


@on_retarded
def test_simulated_period(case, cycle):
    """Started near the cycle (its amplitude and frequency), the motion keeps its period."""
    traj = simulate(case.model, cycle.tau, _options(
        cycle.tau, duration=200.0, initial_amplitude=cycle.amplitude,
        initial_omega=2 * math.pi / cycle.period))
    # peak times from the sign changes of phi' in the last half
    psi, t = traj.psi, traj.t
    idx = np.nonzero((psi[:-1] > 0) & (psi[1:] <= 0) & (t[:-1] > 100.0))[0]
    tz = t[idx] + traj.h * psi[idx] / (psi[idx] - psi[idx + 1])
    period = np.mean(np.diff(tz))
    assert abs(period / cycle.period - 1) <= 4e-7  # measured <= 4.3e-8 over the models


@on_retarded
def test_below_tau_c_the_sway_decays(case):
    tau = case.hopf.tau_c * (1 - 2.5 * ABOVE)
    traj = simulate(case.model, tau, _options(tau, duration=120.0))
    peaks = peak_values(traj)
    assert peaks[-1] < 1e-4 * peaks[0]  # measured <= 8.3e-6


def test_contraction_rate_is_the_floquet_multiplier(model, hopf):
    """Peak deviations from the cycle shrink by the leading non-trivial multiplier per period."""
    from derive.numeric.continuation import ContinuationOptions, continue_branch

    tau = hopf.tau_c + 5e-3
    point = continue_branch(model, ContinuationOptions(tau_max=tau), hopf=hopf).points[-1]
    assert abs(point.tau - tau) < 1e-12 and point.floquet_reliable
    traj = simulate(model, tau, SimulationOptions(duration=100.0, initial_amplitude=0.02))
    dev = peak_values(traj) - point.amplitude
    # linear regime, and well above the ~2e-8 by which the simulated cycle's amplitude differs
    # from the collocation's
    usable = np.nonzero((np.abs(dev) < 1e-3 * point.amplitude)
                        & (np.abs(dev) > 1e-6 * point.amplitude))[0]
    ratios = dev[usable[1:]] / dev[usable[1:] - 1]
    assert ratios.size >= 10
    assert abs(np.median(ratios) / point.floquet_max - 1) <= 1e-3  # measured 9.2e-5


def test_neutral_models_are_refused():
    with pytest.raises(ValueError, match="retarded"):
        simulate(model_functions("paper_acceleration"), 0.1)


def test_simulation_order_four(model, hopf):
    """RK4 with Hermite dense output: doubling the steps per delay divides the error at a fixed
    time by ~16 (measured orders 4.02, 4.01)."""
    tau = hopf.tau_c * (1 + ABOVE)
    delays = 100  # compare phi(100 tau), a grid point for every K

    def phi_at_end(k: int) -> float:
        traj = simulate(model, tau, SimulationOptions(steps_per_delay=k, duration=delays * tau))
        i = (model.max_delay + delays) * k
        assert abs(traj.t[i] - delays * tau) <= 1e-12
        return float(traj.phi[i])

    ref = phi_at_end(128)
    e8, e16, e32 = (abs(phi_at_end(k) - ref) for k in (8, 16, 32))
    assert math.log2(e8 / e16) >= 3.5 and math.log2(e16 / e32) >= 3.5, (e8, e16, e32)
