"""Numbers: crossings, the critical delay, the Hopf coefficients and the amplitude law.

The derived expressions of :mod:`derive.expressions` are lambdified once per process (cached)
and evaluated with numpy; ``analyze`` does no SymPy work per call.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from derive import symbols as S
from derive.cache import cached_quantities
from derive.parameters import PhysicalParameters

DEFAULT_TAU_MAX = 1.0  #: s


@cache
def evaluators() -> dict[str, Callable[..., Any]]:
    """name -> numpy function f(k_t, mg, l, J_A, k_f, F, P, D, alpha, *args)."""
    out = {}
    for name, q in cached_quantities().items():
        out[name] = sp.lambdify((*S.PHYSICAL, *q.args), q.expr, modules="numpy", cse=True)
    return out


def evaluate(name: str, params: PhysicalParameters, *args: Any) -> Any:
    """Evaluate a derived quantity with numpy semantics (division by zero gives inf/nan,
    which the callers check, instead of raising)."""
    p = params
    values = [np.float64(v) for v in (p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha)]
    extra = [np.complex128(a) if isinstance(a, complex) else np.float64(a) for a in args]
    with np.errstate(all="ignore"):
        return evaluators()[name](*values, *extra)


@dataclass(frozen=True)
class Crossing:
    """A pair of characteristic roots +-i omega at delay tau; direction = sign Re dlambda/dtau."""

    tau: float
    omega: float
    direction: int
    branch: int  #: k of (18)
    re_dlambda_dtau: float


@dataclass(frozen=True)
class HopfAnalysis:
    params: dict[str, float]
    tau_max: float
    stable_at_zero_delay: bool
    unstable_roots_at_zero_delay: int
    crossings: list[Crossing]
    stable_intervals: list[tuple[float, float | None]]
    tau_c: float | None = None
    omega_c: float | None = None
    freq_hz: float | None = None
    gamma: complex | None = None
    delta: complex | None = None
    gamma_direct: complex | None = None
    delta_direct: complex | None = None
    criticality: str | None = None
    amplitude_coefficient: float | None = None  #: rho = coefficient * sqrt(tau - tau_c)
    message: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    def amplitude(self, tau: float) -> float:
        """(36) at delay tau (0 below tau_c); NaN-free: raises if there is no Hopf point."""
        if self.tau_c is None or self.gamma is None or self.delta is None:
            raise ValueError("no Hopf point: the amplitude law (36) is undefined")
        value = evaluate("amplitude", _dummy(), self.gamma.real, self.delta.real, tau, self.tau_c)
        return float(value)

    def to_json(self) -> dict[str, Any]:
        def c(z: complex | None, part: str) -> float | None:
            return None if z is None else float(getattr(z, part))

        return {
            "params": self.params,
            "tau_max": self.tau_max,
            "stable_at_zero_delay": self.stable_at_zero_delay,
            "unstable_roots_at_zero_delay": self.unstable_roots_at_zero_delay,
            "tau_c": self.tau_c,
            "omega_c": self.omega_c,
            "freq_hz": self.freq_hz,
            "re_gamma": c(self.gamma, "real"),
            "im_gamma": c(self.gamma, "imag"),
            "re_delta": c(self.delta, "real"),
            "im_delta": c(self.delta, "imag"),
            "criticality": self.criticality,
            "amplitude_coefficient": self.amplitude_coefficient,
            "crossings": [
                {"tau": x.tau, "omega": x.omega, "direction": x.direction, "branch": x.branch}
                for x in self.crossings
            ],
            "stable_intervals": [list(iv) for iv in self.stable_intervals],
            "message": self.message,
        }


def _dummy() -> PhysicalParameters:
    return PhysicalParameters()


def unstable_roots_at_zero_delay(params: PhysicalParameters) -> int:
    """Roots with Re > 0 of (8) at tau = 0: lambda^2 + D lambda + P + F_r - a - b."""
    c0 = params.P + evaluate("F_r", params) - evaluate("a", params) - evaluate("b", params)
    roots = np.roots([1.0, params.D, c0])
    return int(np.sum(roots.real > 0))


def frequency_roots(params: PhysicalParameters) -> list[float]:
    """Positive omega with F(omega) = 0 (17): positive real roots s of the quartic in omega^2.

    Nearly real roots are accepted (a double root, as when F_r = 0, comes out of the companion
    matrix with an imaginary part of order sqrt(eps)); each is polished by Newton on the
    quartic, and every crossing built from it is verified on (8) after polishing.
    """
    coeffs = [1.0] + [float(evaluate(f"alpha_{i}", params)) for i in range(1, 5)]
    if not all(math.isfinite(c) for c in coeffs):
        raise ArithmeticError("the frequency polynomial (17) has non-finite coefficients")
    s_roots = np.roots(coeffs)
    scale = max(1.0, float(np.max(np.abs(s_roots)))) if len(s_roots) else 1.0
    out: list[float] = []
    for r in s_roots:
        if abs(r.imag) <= 1e-6 * scale and r.real > 0:
            w = math.sqrt(_polish_quartic(coeffs, r.real))
            if all(abs(w - u) > 1e-9 * max(1.0, w) for u in out):
                out.append(w)
    return sorted(out)


def _phases(params: PhysicalParameters, w: float) -> list[float]:
    """omega tau mod 2 pi at which +-i omega is a root: from (15), (16), or, where their common
    denominator vanishes (then F_r = 0 and (10), (11) are homogeneous), from the null vector of
    (10), (11) -- two phases pi apart."""
    c = float(evaluate("cos_omega_tau", params, w))
    s = float(evaluate("sin_omega_tau", params, w))
    if math.isfinite(c) and math.isfinite(s) and abs(math.hypot(c, s) - 1) < 1e-6:
        return [math.atan2(s, c) % (2 * math.pi)]
    ab = float(evaluate("a", params) + evaluate("b", params))
    m = np.array([[-(w**2 - params.P + ab), params.D * w], [params.D * w, -(w**2 + params.P + ab)]])
    _, _, vh = np.linalg.svd(m)
    th = math.atan2(vh[-1, 1], vh[-1, 0]) % (2 * math.pi)
    return [th, (th + math.pi) % (2 * math.pi)]


def _polish_quartic(coeffs: list[float], s0: float) -> float:
    """Newton on the quartic, each step kept only if it lowers |F| (safe at double roots)."""
    s, p = s0, abs(np.polyval(coeffs, s0))
    dcoeffs = np.polyder(coeffs)
    for _ in range(8):
        dp = np.polyval(dcoeffs, s)
        if dp == 0:
            break
        trial = s - np.polyval(coeffs, s) / dp
        p_trial = abs(np.polyval(coeffs, trial))
        if not p_trial < p:
            break
        s, p = trial, p_trial
    return float(s)


def _polish_hopf(params: PhysicalParameters, omega: float, tau: float) -> tuple[float, float]:
    """Newton on D(i omega, tau) = 0 (8) in (omega, tau)."""
    for _ in range(6):
        d = complex(evaluate("characteristic", params, 1j * omega, tau))
        if abs(d) < 1e-15 * (1 + omega**2):
            break
        h = 1e-7
        d_w = (complex(evaluate("characteristic", params, 1j * (omega + h), tau)) - d) / h
        d_t = (complex(evaluate("characteristic", params, 1j * omega, tau + h)) - d) / h
        jac = np.array([[d_w.real, d_t.real], [d_w.imag, d_t.imag]])
        if abs(np.linalg.det(jac)) < 1e-300:
            break
        dw, dt = np.linalg.solve(jac, [-d.real, -d.imag])
        omega, tau = omega + dw, tau + dt
    return omega, tau


def crossings(params: PhysicalParameters, tau_max: float = DEFAULT_TAU_MAX) -> list[Crossing]:
    """All (tau, omega, direction) with 0 < tau <= tau_max at which +-i omega is a root (18)."""
    out: list[Crossing] = []
    for w in frequency_roots(params):
        for theta in _phases(params, w):
            k = 0
            while (tau := (theta + 2 * k * math.pi) / w) <= tau_max:
                if tau > 0:
                    w_p, tau_p = _polish_hopf(params, w, tau)
                    residual = abs(complex(evaluate("characteristic", params, 1j * w_p, tau_p)))
                    if residual <= 1e-8 * (1 + w_p**2):
                        sens = complex(evaluate("root_sensitivity", params, 1j * w_p, tau_p))
                        direction = int(np.sign(sens.real))
                        out.append(Crossing(tau_p, w_p, direction, k, sens.real))
                k += 1
    return sorted(out, key=lambda x: x.tau)


def analyze(params: PhysicalParameters, tau_max: float = DEFAULT_TAU_MAX) -> HopfAnalysis:
    """Crossings up to tau_max, the first loss of stability tau_c, gamma, Delta, criticality."""
    if not (math.isfinite(tau_max) and tau_max > 0):
        raise ValueError(f"tau_max must be a finite number > 0, got {tau_max}")
    n0 = unstable_roots_at_zero_delay(params)
    xs = crossings(params, tau_max)
    n, start = n0, (0.0 if n0 == 0 else None)
    intervals: list[tuple[float, float | None]] = []
    first_loss: Crossing | None = None
    for x in xs:
        n_new = n + 2 * x.direction
        if n == 0 and n_new > 0:
            intervals.append((start if start is not None else 0.0, x.tau))
            if first_loss is None:
                first_loss = x
        if n > 0 and n_new == 0:
            start = x.tau
        n = n_new
    if n == 0:
        intervals.append((start if start is not None else 0.0, None))
    base = dict(
        params=params.as_dict(), tau_max=tau_max, stable_at_zero_delay=n0 == 0,
        unstable_roots_at_zero_delay=n0, crossings=xs, stable_intervals=intervals,
    )
    if first_loss is None:
        msg = (
            f"no loss of stability for 0 < tau <= {tau_max} s"
            if n0 == 0 or intervals
            else f"unstable at zero delay ({n0} unstable roots) and no stable interval up to "
            f"{tau_max} s"
        )
        return HopfAnalysis(**base, message=msg)
    tc, wc = first_loss.tau, first_loss.omega
    gamma = complex(evaluate("gamma", params, wc, tc))
    delta = complex(evaluate("Delta", params, wc, tc))
    gamma_d = complex(evaluate("gamma_direct", params, wc, tc))
    delta_d = complex(evaluate("Delta_direct", params, wc, tc))
    kind = "supercritical" if delta.real < 0 else "subcritical"
    coeff = 2 * math.sqrt(-gamma.real / delta.real) if gamma.real * delta.real < 0 else None
    return HopfAnalysis(
        **base, tau_c=tc, omega_c=wc, freq_hz=wc / (2 * math.pi), gamma=gamma, delta=delta,
        gamma_direct=gamma_d, delta_direct=delta_d, criticality=kind,
        amplitude_coefficient=coeff,
        message=f"first loss of stability at tau_c = {tc:.6f} s ({kind} Hopf)",
    )


__all__ = ["Crossing", "HopfAnalysis", "analyze", "crossings", "evaluate", "frequency_roots",
           "unstable_roots_at_zero_delay", "asdict", "cmath"]
