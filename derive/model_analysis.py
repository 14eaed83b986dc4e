"""Numbers for a described model (:mod:`derive.description`): crossings from the frequency
polynomial of :mod:`derive.generalised`, the first loss of stability, gamma, Delta.

Same conventions and result type as :func:`derive.analysis.analyze` (the paper's own
pipeline): gamma and Delta by multiple scales, gamma_direct and delta_direct by the
independent route; both hold for any delays and for the neutral (acceleration) case.
"""

from __future__ import annotations

import hashlib
import math
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from derive import generalised as G
from derive import symbols as S
from derive.analysis import (
    Crossing,
    HopfAnalysis,
    _no_loss_message,
    delay_free_unstable_count,
    newton_on_axis,
    stability_walk,
)
from derive.cache import cached
from derive.description import A_gain, ModelDescription, check_acceleration_gain
from derive.parameters import PhysicalParameters

ARGS = (*S.PHYSICAL, A_gain)


@cache
def model_quantities(desc: ModelDescription) -> dict[str, Any]:
    """:func:`derive.generalised.quantities` of a description, cached on disk (key: the
    description itself, stable across processes, and the derive sources)."""
    key = hashlib.sha256(repr(desc).encode()).hexdigest()[:16]
    return cached(f"model-{desc.name}-{key}", lambda: G.quantities(desc))


@cache
def evaluators(desc: ModelDescription) -> dict[str, Any]:
    return {name: sp.lambdify((*ARGS, *v.args), v.expr, modules="numpy", cse=True)
            for name, v in model_quantities(desc).items()}


def _values(params: PhysicalParameters, accel: float) -> list[np.float64]:
    p = params
    return [np.float64(v) for v in (p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha, accel)]


def _ev(desc: ModelDescription, name: str, params: PhysicalParameters, accel: float,
        *args: Any) -> Any:
    with np.errstate(all="ignore"):
        return evaluators(desc)[name](*_values(params, accel), *args)


def _zero_delay_count(desc: ModelDescription, params: PhysicalParameters, accel: float,
                      c0: float) -> int:
    """Unstable roots just above tau = 0 of (1 + A) lambda^2 + D lambda + c0."""
    a2 = 1.0 + (accel if desc.neutral else 0.0)
    d = params.D if desc.delay_of("velocity") else 0.0
    return delay_free_unstable_count(
        a2, d, c0,
        lambda w: complex(_ev(desc, "root_sensitivity", params, accel, 1j * w, 0.0)).real)


def crossings(desc: ModelDescription, params: PhysicalParameters, accel: float,
              tau_max: float) -> list[Crossing]:
    deg = int(_ev(desc, "frequency_degree", params, accel))
    cab = float(_ev(desc, "a", params, accel) + _ev(desc, "b", params, accel))
    fr = float(_ev(desc, "F_r", params, accel))
    coeffs = [float(_ev(desc, f"frequency_coefficient_{i}", params, accel, cab, fr))
              for i in range(deg + 1)]
    out: list[Crossing] = []
    w_roots = np.roots(coeffs)
    scale = max(1.0, float(np.max(np.abs(w_roots)))) if len(w_roots) else 1.0
    for r in w_roots:
        if abs(r.imag) > 1e-7 * scale or r.real <= 1e-9:
            continue
        w = float(r.real)
        # cos(omega tau) from E1(x) = 0 in [-1, 1]; the sign of sin from D(i omega) itself
        xs = np.linspace(-1, 1, 4001)
        vals = np.asarray(_ev(desc, "E1", params, accel, xs, w, cab, fr), dtype=float)
        cands = list(xs[np.where(np.diff(np.sign(vals)) != 0)[0]]) + [-1.0, 1.0]
        for x0 in cands:
            for ysign in (1.0, -1.0):
                theta = math.atan2(ysign * math.sqrt(max(0.0, 1 - x0 * x0)), x0) % (2 * math.pi)
                k = 0
                while (tau := (theta + 2 * k * math.pi) / w) <= tau_max:
                    if tau > 0:
                        res = _newton(desc, params, accel, w, tau)
                        if res is not None and res[1] <= tau_max and all(
                            abs(res[1] - c.tau) > 1e-9 or abs(res[0] - c.omega) > 1e-7
                            for c in out
                        ):
                            sens = complex(_ev(desc, "root_sensitivity", params, accel,
                                               1j * res[0], res[1]))
                            out.append(Crossing(res[1], res[0], int(np.sign(sens.real)), k,
                                                sens.real))
                    k += 1
    return sorted(out, key=lambda c: c.tau)


def _newton(desc, params, accel, w, tau):
    """Newton on D(i omega, tau) of the description; None unless it converges to a root."""
    def d(lam: complex, t: float) -> complex:
        return complex(_ev(desc, "characteristic", params, accel, lam, t))

    w, tau = newton_on_axis(d, w, tau, iterations=30, tol=1e-13, stay_positive=True)
    if not (w > 0 and tau > 0):  # also false for nan
        return None
    return (w, tau) if abs(d(1j * w, tau)) < 1e-9 * (1 + w * w) else None


def analyze_model(desc: ModelDescription, params: PhysicalParameters, accel: float = 0.0,
                  tau_max: float = 1.0) -> HopfAnalysis:
    """Crossings up to tau_max, tau_c, omega_c, gamma and Delta for a described model."""
    if not (math.isfinite(tau_max) and tau_max > 0):
        raise ValueError(f"tau_max must be a finite number > 0, got {tau_max}")
    check_acceleration_gain(desc, accel)
    a = float(_ev(desc, "a", params, accel))
    b = float(_ev(desc, "b", params, accel))
    fr = float(_ev(desc, "F_r", params, accel)) if desc.delay_of("foot") else 0.0
    c0 = (params.P if desc.delay_of("position") else 0.0) + fr - a - b
    n0 = _zero_delay_count(desc, params, accel, c0)
    xs = crossings(desc, params, accel, tau_max)
    intervals, first = stability_walk(n0, xs)
    base = dict(params={**params.as_dict(), **({"A": accel} if desc.neutral else {})},
                tau_max=tau_max, stable_at_zero_delay=n0 == 0,
                unstable_roots_at_zero_delay=n0, crossings=xs, stable_intervals=intervals)
    if first is None:
        return HopfAnalysis(**base, message=_no_loss_message(n0, intervals, tau_max))
    g = complex(_ev(desc, "gamma", params, accel, first.omega, first.tau))
    d = complex(_ev(desc, "Delta", params, accel, first.omega, first.tau))
    gd = complex(_ev(desc, "gamma_direct", params, accel, first.omega, first.tau))
    dd = complex(_ev(desc, "Delta_direct", params, accel, first.omega, first.tau))
    kind = "supercritical" if d.real < 0 else "subcritical"
    coeff = 2 * math.sqrt(-g.real / d.real) if g.real * d.real < 0 else None
    return HopfAnalysis(**base, tau_c=first.tau, omega_c=first.omega,
                        freq_hz=first.omega / (2 * math.pi), gamma=g, delta=d,
                        gamma_direct=gd, delta_direct=dd, criticality=kind,
                        amplitude_coefficient=coeff,
                        message=f"model {desc.name}: first loss of stability at tau_c = "
                        f"{first.tau:.6f} s ({kind} Hopf)")
