"""The branch measured against DDE-BIFTOOL and against (36): shared by the tests and the audit.

* :func:`reference_deviations`: the branch against DDE-BIFTOOL at equal tau - tau_c from each
  tool's own Hopf point (our orbit solved exactly at the reference's distance).
* :func:`small_orbits`: 40 x 4 orbits near tau_c, for the ratio continuation / (36).
* :func:`orbit_fitted_re_delta`: Re Delta from collocation orbits alone (no normal form).
"""

from __future__ import annotations

import math

import numpy as np

from derive.numeric.collocation import CollocationOptions, CollocationSystem, Mesh, Orbit
from derive.numeric.continuation import Branch, orbit_at_amplitude, orbit_at_tau
from derive.numeric.linear import HopfPoint
from derive.numeric.rhs import ModelFunctions

#: target distances tau - tau_c (s) for the amplitude-law check, decreasing towards tau_c
AMPLITUDE_LAW_DTAUS = (1e-4, 3e-5, 1e-5, 3e-6)


def reference_deviations(model: ModelFunctions, hopf: HopfPoint, branch: Branch,
                         reference: dict, period_below: float = 5.0,
                         tau_c_ref: float | None = None) -> np.ndarray:
    """Rows (tau - tau_c_ref, amplitude ratio - 1, period ratio - 1) for every reference point
    with period < ``period_below`` (s)."""
    tau_c_ref = reference["hopf"]["tau_c"] if tau_c_ref is None else tau_c_ref
    taus = np.array([p.tau for p in branch.points])
    rows = []
    for r in reference["psol_branch"]:
        if r["amplitude_rad"] == 0.0:
            continue
        if r["period_s"] >= period_below:
            break
        target = hopf.tau_c + (r["tau"] - tau_c_ref)
        p = branch.points[int(np.argmin(np.abs(taus - target)))]
        u, _ = orbit_at_tau(CollocationSystem(model, p.orbit.mesh), p.orbit.vector(), target)
        o = Orbit.from_vector(p.orbit.mesh, u)
        rows.append((r["tau"] - tau_c_ref, o.amplitude / r["amplitude_rad"] - 1,
                     o.period / r["period_s"] - 1))
    return np.array(rows)


def small_orbits(model: ModelFunctions, hopf: HopfPoint, aim_coefficient: float,
                 dtaus: tuple[float, ...] = AMPLITUDE_LAW_DTAUS) -> np.ndarray:
    """Rows (tau - tau_c, amplitude) of 40 x 4 orbits at roughly the distances ``dtaus``;
    ``aim_coefficient`` c (amplitude^2 ~ c (tau - tau_c)) only aims, the rows hold the real
    tau of each orbit."""
    system = CollocationSystem(model, Mesh.uniform(CollocationOptions()))
    out = []
    for dt in dtaus:
        u, _ = orbit_at_amplitude(system, hopf, math.sqrt(aim_coefficient * dt))
        o = Orbit.from_vector(system.mesh, u)
        out.append((o.tau - hopf.tau_c, o.amplitude))
    return np.array(out)


#: orbit amplitudes (rad) of the fit in :func:`orbit_fitted_re_delta`
FIT_AMPLITUDES = (2e-3, 1.5e-3, 1e-3, 7e-4, 5e-4, 3e-4, 2e-4)


def orbit_fitted_re_delta(model: ModelFunctions, hopf: HopfPoint) -> tuple[float, float]:
    """(Re Delta, tau-intercept) from 40 x 4 orbits alone: tau - tau_c = A^2 / c + O(A^4)
    fitted on orbits of amplitude ``FIT_AMPLITUDES``; Re Delta = -4 Re gamma / c with
    Re gamma = tau_c Re dlambda/dtau, the numeric crossing speed (the intercept is the
    branch's start, 0 at the Hopf point)."""
    system = CollocationSystem(model, Mesh.uniform(CollocationOptions()))
    amps, dts = [], []
    for a in FIT_AMPLITUDES:
        u, _ = orbit_at_amplitude(system, hopf, a)
        o = Orbit.from_vector(system.mesh, u)
        amps.append(o.amplitude)
        dts.append(o.tau - hopf.tau_c)
    fit = np.polyfit(np.array(amps) ** 2, np.array(dts), 3)
    return -4 * hopf.tau_c * hopf.crossing_speed * fit[-2], float(fit[-1])
