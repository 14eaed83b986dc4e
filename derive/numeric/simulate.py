"""Direct time simulation of the full nonlinear DDE (method of steps, RK4, Hermite dense output).

A sanity check of the continuation: just above tau_c the simulated motion must settle on the
attracting cycle with the continuation's amplitude.  The step is h = tau / K, so the delays
tau and 2 tau are multiples of h; every RK4 stage needs the history at a past grid point or at
the midpoint of a past step, and the midpoint comes from the cubic Hermite interpolant of that
step (values and slopes at both ends) -- the dense output, of the same order as RK4.
The acceleration is the plain-float lambdified form of the model's derived right-hand side
(the expression its CasADi functions come from); any retarded model (no delayed acceleration
feedback), the paper's by default.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from derive.numeric.rhs import ModelFunctions, plain_scaled_function


@dataclass(frozen=True)
class SimulationOptions:
    """Options of the simulation.

    Attributes:
        steps_per_delay: K, the step is h = tau / K.
        duration: simulated time (s).
        initial_amplitude: the initial function is phi(t) = A cos(omega t) on [-2 tau, 0].
        initial_omega: its angular frequency (rad/s).
    """

    steps_per_delay: int = 16
    duration: float = 300.0
    initial_amplitude: float = 0.005
    initial_omega: float = 3.0


@dataclass(frozen=True)
class Trajectory:
    """Grid solution: t (s), phi (rad), psi = phi' (rad/s), and the step h."""

    t: np.ndarray
    phi: np.ndarray
    psi: np.ndarray
    accel: np.ndarray
    h: float


def simulate(model: ModelFunctions, tau: float,
             options: SimulationOptions = SimulationOptions()) -> Trajectory:
    """Integrate the DDE from a harmonic initial function by the method of steps (RK4)."""
    if model.neutral or model.description is None or model.params is None:
        raise ValueError("simulate needs a retarded model built by model_functions (no "
                         "delayed acceleration feedback)")
    f = plain_scaled_function(model.description, model.params, model.accel_gain)
    layout = model.layout  # ("x", 0) first: phi(t) itself
    k = int(options.steps_per_delay)
    h = tau / k
    n_hist = model.max_delay * k  # grid points on [-N tau, 0) before t = 0
    n_steps = int(math.ceil(options.duration / h))
    total = n_hist + n_steps + 1
    phi = np.empty(total)
    psi = np.empty(total)
    acc = np.empty(total)
    phim = np.empty(total)  # Hermite midpoint values of step j -> j+1
    psim = np.empty(total)
    a0, w0 = options.initial_amplitude, options.initial_omega
    tt = (np.arange(total) - n_hist) * h
    th = tt[: n_hist + 1]
    phi[: n_hist + 1] = a0 * np.cos(w0 * th)
    psi[: n_hist + 1] = -a0 * w0 * np.sin(w0 * th)
    acc[: n_hist + 1] = -a0 * w0 * w0 * np.cos(w0 * th)
    tm = th[:-1] + 0.5 * h
    phim[:n_hist] = a0 * np.cos(w0 * tm)
    psim[:n_hist] = -a0 * w0 * np.sin(w0 * tm)
    delayed = [(kind == "v", n * k) for kind, n in layout[1:]]

    def g(p0: float, hist: list[float]) -> float:
        return f(p0, *hist, tau) / (tau * tau)

    def at_grid(j: int) -> list[float]:
        return [tau * psi[j - lag] if vel else phi[j - lag] for vel, lag in delayed]

    def at_mid(j: int) -> list[float]:
        return [tau * psim[j - lag] if vel else phim[j - lag] for vel, lag in delayed]

    hh = 0.5 * h
    h8 = h / 8.0
    for n in range(n_hist, total - 1):
        p, q = phi[n], psi[n]
        # stage 1 (t_n): history at grid points; phi'' there is stored once accepted
        k1p, k1q = q, g(p, at_grid(n))
        acc[n] = k1q
        if n - 1 >= n_hist:
            j = n - 1  # midpoint of the step just completed (needs acc[n])
            phim[j] = 0.5 * (phi[j] + phi[n]) + h8 * (psi[j] - psi[n])
            psim[j] = 0.5 * (psi[j] + psi[n]) + h8 * (acc[j] - acc[n])
        mid = at_mid(n)
        k2p, k2q = q + hh * k1q, g(p + hh * k1p, mid)
        k3p, k3q = q + hh * k2q, g(p + hh * k2p, mid)
        pe, qe = p + h * k3p, q + h * k3q
        k4p, k4q = qe, g(pe, at_grid(n + 1))
        phi[n + 1] = p + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p)
        psi[n + 1] = q + h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q)
    n = total - 1
    acc[n] = g(phi[n], at_grid(n))
    return Trajectory(t=tt, phi=phi, psi=psi, accel=acc, h=h)


def peak_values(traj: Trajectory, t_min: float = 0.0) -> np.ndarray:
    """Local maxima of phi (rad) for t > t_min, located on the cubic Hermite interpolant."""
    t, phi, psi, h = traj.t, traj.phi, traj.psi, traj.h
    idx = np.nonzero((psi[:-1] > 0) & (psi[1:] <= 0) & (t[:-1] >= t_min))[0]
    out = []
    for j in idx:
        # psi on the step is the derivative of the Hermite cubic of phi; find its zero
        p0, p1, d0, d1 = phi[j], phi[j + 1], psi[j] * h, psi[j + 1] * h
        a = 2 * p0 - 2 * p1 + d0 + d1
        b = -3 * p0 + 3 * p1 - 2 * d0 - d1
        roots = np.roots([3 * a, 2 * b, d0])
        roots = roots[np.isreal(roots)].real
        roots = roots[(roots >= -1e-12) & (roots <= 1 + 1e-12)]
        if roots.size == 0:
            out.append(max(p0, p1))
            continue
        s = roots
        vals = ((a * s + b) * s + d0) * s + p0
        out.append(float(np.max(vals)))
    return np.array(out)


def limit_amplitude(peaks: np.ndarray) -> float:
    """The limit of a geometrically converging peak sequence (Aitken's delta-squared)."""
    if peaks.size < 3:
        return float(peaks[-1])
    x0, x1, x2 = peaks[-3:]
    den = x2 - 2 * x1 + x0
    if den == 0 or not np.isfinite(den):
        return float(x2)
    return float(x2 - (x2 - x1) ** 2 / den)


def simulated_amplitude(model: ModelFunctions, tau: float,
                        options: SimulationOptions = SimulationOptions()) -> tuple[float, float]:
    """(amplitude, raw last peak) of the attracting cycle from a simulation.

    The amplitude is max phi over a cycle (max |phi| for the odd model), extrapolated from the
    last three peaks by Aitken's process to remove the remaining slow transient.
    """
    traj = simulate(model, tau, options)
    peaks = peak_values(traj, 0.5 * options.duration)
    return limit_amplitude(peaks), float(peaks[-1])
