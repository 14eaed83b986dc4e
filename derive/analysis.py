"""Numbers: crossings, the critical delay, the Hopf coefficients and the amplitude law.

The derived expressions of :mod:`derive.expressions` are lambdified once per process (cached)
and evaluated with numpy; ``analyze`` does no SymPy work per call.
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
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
    on_static_boundary: bool = False  #: lambda = 0 is a root for every delay (12)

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
            "on_static_boundary": self.on_static_boundary,
            "message": self.message,
        }


def _dummy() -> PhysicalParameters:
    return PhysicalParameters()


def delay_free_unstable_count(a2: float, c1: float, c0: float,
                              re_sensitivity: Callable[[float], float]) -> int:
    """Roots with Re > 0 of a2 lambda^2 + c1 lambda + c0 (the characteristic equation at
    tau = 0), as they are just above tau = 0: with c1 = 0 and c0 > 0 the pair
    +-i sqrt(c0/a2) sits on the imaginary axis and is counted as unstable when
    ``re_sensitivity(omega)`` (Re d lambda/d tau there, (19) at tau = 0) is positive."""
    n = int(np.sum(np.roots([a2, c1, c0]).real > 0))
    if c1 == 0 and c0 > 0 and a2 > 0:
        n += 2 if re_sensitivity(math.sqrt(c0 / a2)) > 0 else 0
    return n


def unstable_roots_at_zero_delay(params: PhysicalParameters) -> int:
    """Roots with Re > 0 of (8) just above tau = 0: lambda^2 + D lambda + P + F_r - a - b."""
    c0 = params.P + evaluate("F_r", params) - evaluate("a", params) - evaluate("b", params)
    return delay_free_unstable_count(
        1.0, params.D, c0,
        lambda w: complex(evaluate("root_sensitivity", params, 1j * w, 0.0)).real)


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
        if abs(r.imag) <= 1e-6 * scale and r.real > 1e-12 * scale:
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


def newton_on_axis(d: Callable[[complex, float], complex], omega: float, tau: float,
                   iterations: int = 6, tol: float = 1e-15,
                   stay_positive: bool = False) -> tuple[float, float]:
    """Newton on Re, Im of d(i omega, tau) = 0 in the unknowns (omega, tau) (forward-difference
    Jacobian); stops when |d| < tol (1 + omega^2) or the Jacobian is singular.  With
    ``stay_positive`` an iterate with omega <= 0 or tau <= 0 ends the search with (nan, nan)
    (it would otherwise wander to an unrelated root)."""
    for _ in range(iterations):
        val = d(1j * omega, tau)
        if abs(val) < tol * (1 + omega**2):
            break
        h = 1e-7
        d_w = (d(1j * (omega + h), tau) - val) / h
        d_t = (d(1j * omega, tau + h) - val) / h
        jac = np.array([[d_w.real, d_t.real], [d_w.imag, d_t.imag]])
        if abs(np.linalg.det(jac)) < 1e-300:
            break
        dw, dt = np.linalg.solve(jac, [-val.real, -val.imag])
        omega, tau = omega + dw, tau + dt
        if stay_positive and not (omega > 0 and tau > 0):
            return math.nan, math.nan
    return omega, tau


def _polish_hopf(params: PhysicalParameters, omega: float, tau: float) -> tuple[float, float]:
    """Newton on D(i omega, tau) = 0 (8) in (omega, tau)."""
    return newton_on_axis(
        lambda lam, t: complex(evaluate("characteristic", params, lam, t)), omega, tau)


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


def stability_walk(n0: int, xs: list[Crossing]
                   ) -> tuple[list[tuple[float, float | None]], Crossing | None]:
    """Stable delay intervals and the first loss of stability, from the number of unstable
    roots at zero delay and the crossings (each changes the count by 2 x direction)."""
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
    return intervals, first_loss


def _no_loss_message(n0: int, intervals: list, tau_max: float) -> str:
    if n0 == 0 or intervals:
        return f"no loss of stability for 0 < tau <= {tau_max} s"
    return (f"unstable at zero delay ({n0} unstable roots) and no stable interval up to "
            f"{tau_max} s")


def analyze(params: PhysicalParameters, tau_max: float = DEFAULT_TAU_MAX) -> HopfAnalysis:
    """Crossings up to tau_max, the first loss of stability tau_c, gamma, Delta, criticality."""
    if not (math.isfinite(tau_max) and tau_max > 0):
        raise ValueError(f"tau_max must be a finite number > 0, got {tau_max}")
    n0 = unstable_roots_at_zero_delay(params)
    c0 = params.P + evaluate("F_r", params) - evaluate("a", params) - evaluate("b", params)
    if abs(c0) <= 1e-12 * (abs(params.P) + abs(evaluate("a", params) + evaluate("b", params))):
        return HopfAnalysis(
            params=params.as_dict(), tau_max=tau_max, stable_at_zero_delay=False,
            unstable_roots_at_zero_delay=n0, crossings=[], stable_intervals=[],
            on_static_boundary=True,
            message="on the static boundary (12), P = a + b - F_r: lambda = 0 is a root for "
            "every delay (no Hopf point)",
        )
    xs = crossings(params, tau_max)
    intervals, first_loss = stability_walk(n0, xs)
    base = dict(
        params=params.as_dict(), tau_max=tau_max, stable_at_zero_delay=n0 == 0,
        unstable_roots_at_zero_delay=n0, crossings=xs, stable_intervals=intervals,
    )
    if first_loss is None:
        return HopfAnalysis(**base, message=_no_loss_message(n0, intervals, tau_max))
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


# --- vectorised path: root counts on parameter grids ------------------------------------------
_PARAM_NAMES = ("kt", "mg", "l", "JA", "kf", "F", "P", "D", "alpha")


def _evaluate_arrays(name: str, values: list[np.ndarray], *args: Any) -> np.ndarray:
    with np.errstate(all="ignore"):
        return np.asarray(evaluators()[name](*values, *args))


def unstable_root_counts(tau: float | np.ndarray, base: PhysicalParameters | None = None,
                         **arrays: Any) -> np.ndarray:
    """Number of characteristic roots of (8) with Re > 0 at delay ``tau``, on whole arrays.

    ``arrays`` holds broadcastable arrays for any of kt, mg, l, JA, kf, F, P, D, alpha; the
    others come from ``base`` (point M by default).  The count is N(0) (the delay-free
    quadratic) plus 2 x (direction) for every crossing (18) below tau; the direction of a
    frequency's crossings does not depend on the branch k, because e^{i omega tau_k} is the
    same for all k and Re(i omega tau |G|^2) = 0 in (19).  Parameter sets whose frequency
    equation is degenerate (F_r = 0) give -1 (use :func:`analyze`).
    """
    base = base or PhysicalParameters()
    unknown = set(arrays) - set(_PARAM_NAMES)
    if unknown:
        raise ValueError(f"unknown parameter names: {sorted(unknown)}")
    shape = np.broadcast_shapes(np.shape(tau), *(np.shape(v) for v in arrays.values()))
    vals = [np.broadcast_to(np.asarray(arrays.get(n, getattr(base, n)), dtype=float), shape)
            .ravel() for n in _PARAM_NAMES]
    taus = np.broadcast_to(np.asarray(tau, dtype=float), shape).ravel()
    n = taus.size
    # delay-free count: lambda^2 + D lambda + c0
    c0 = vals[6] + _evaluate_arrays("F_r", vals) - _evaluate_arrays("a", vals) \
        - _evaluate_arrays("b", vals)
    d = vals[7]
    count = np.where(c0 < 0, 1, np.where(d < 0, 2, 0)).astype(int)
    marginal = (d == 0) & (c0 > 0)  # +-i sqrt(c0) on the axis at tau = 0: see (19) at 0+
    if np.any(marginal):
        sens = _evaluate_arrays("root_sensitivity", vals, 1j * np.sqrt(np.where(marginal, c0, 1)),
                                np.zeros(n))
        count = count + np.where(marginal & (np.real(sens) > 0), 2, 0)
    # frequencies: eigenvalues of the companion matrices of the quartic in s = omega^2
    coeffs = np.stack([np.broadcast_to(_evaluate_arrays(f"alpha_{i}", vals), (n,))
                       for i in range(1, 5)], axis=1)
    comp = np.zeros((n, 4, 4))
    comp[:, 0, :] = -coeffs
    comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
    finite = np.all(np.isfinite(coeffs), axis=1)
    comp[~finite] = 0.0
    s_roots = np.linalg.eigvals(comp)
    scale = np.maximum(1.0, np.max(np.abs(s_roots), axis=1, keepdims=True))
    real_pos = (np.abs(s_roots.imag) <= 1e-6 * scale) & (s_roots.real > 0)
    degenerate = ~finite | (np.abs(_evaluate_arrays("F_r", vals)) <= 1e-300)
    for j in range(4):
        ok = real_pos[:, j]
        if not np.any(ok):
            continue
        w = np.sqrt(np.where(ok, s_roots[:, j].real, 1.0))
        c = _evaluate_arrays("cos_omega_tau", vals, w)
        s = _evaluate_arrays("sin_omega_tau", vals, w)
        theta = np.mod(np.arctan2(s, c), 2 * np.pi)
        # a phase of 0 is the tau = 0 crossing, counted with the delay-free roots above
        first = np.where(theta <= 1e-12, 1, 0)
        branches = np.where(w * taus >= theta, np.floor((w * taus - theta) / (2 * np.pi)) + 1, 0)
        branches = np.maximum(branches - first, 0)
        sens = _evaluate_arrays("root_sensitivity", vals, 1j * w, theta / np.where(w > 0, w, 1))
        direction = np.sign(np.real(sens)).astype(int)
        count = count + np.where(ok, 2 * direction * branches.astype(int), 0)
    count = np.where(degenerate, -1, count)
    return count.reshape(shape)


def random_hopf_points(n: int, seed: int = 7,
                       tau_max: float = 2.0) -> list[tuple[PhysicalParameters, Crossing]]:
    """n random physical parameter sets around point M that have a crossing below tau_max,
    each with its first crossing (for checks at many points: two routes, C vs Python, ...)."""
    rng = np.random.default_rng(seed)
    out: list[tuple[PhysicalParameters, Crossing]] = []
    while len(out) < n:
        p = PhysicalParameters(
            kt=rng.uniform(300, 700), mg=rng.uniform(400, 900), l=rng.uniform(0.8, 1.2),
            JA=rng.uniform(40, 90), kf=float(np.exp(rng.uniform(np.log(50), np.log(5000)))),
            F=rng.uniform(0.001, 0.02), P=rng.uniform(5, 25), D=rng.uniform(1, 6),
            alpha=rng.uniform(5, 50),
        )
        xs = crossings(p, tau_max=tau_max)
        if xs:
            out.append((p, xs[0]))
    return out
