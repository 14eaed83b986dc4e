"""Numbers for any model: crossings, the first loss of stability, gamma, Delta, the amplitude.

One analysis for every model description (the paper's model is ``paper``, the default) and
every backend (:mod:`derive.backends`: lambdified SymPy, the generated CasADi functions, the
generated C).  The steps, in the paper's terms:

* the number of unstable roots just above tau = 0, from D at tau = 0 (a quadratic) and, for
  a pair on the imaginary axis, the sign of d lambda/d tau there ((19) at tau -> 0+);
* the crossings of the imaginary axis up to tau_max: the positive roots omega of the
  frequency polynomial (the analogue of (17)); for each, cos(omega tau) from the real roots of
  E1 in [-1, 1] and the sign of sin(omega tau) from D itself, theta = atan2 in [0, 2 pi),
  tau_k = (theta + 2 k pi)/omega (18), polished by Newton on D(i omega; tau) = 0 and verified;
  the direction is the sign of Re d lambda/d tau (19) -- :func:`crossing_walk`, the one walk
  of the Python side (the C side has its own in the hand-written runtime);
* the stable intervals and the first loss of stability (:func:`stability_walk`): the count
  starts from that at zero delay and changes by 2 x direction at every crossing;
* gamma and Delta at the first loss, by multiple scales (33) and by the independent route.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from derive.models import DescriptionError, ModelDescription, check_acceleration_gain
from derive.models import load as load_model
from derive.parameters import PhysicalParameters

DEFAULT_TAU_MAX = 1.0  #: s
#: |D(i omega; tau)| after polishing is at most this times (1 + omega^2) at a crossing
RESIDUAL = 1e-9
#: the crossing walk stops with an error after this many candidates (as the C runtime)
MAX_CROSSINGS = 100000
#: |x^2 + y^2 - 1| of a phase from E1 and the root x's margin beyond [-1, 1] (as the runtime)
COSINE_SLACK = 1e-6
#: a candidate branch is polished only if |D| <= CANDIDATE (|D_omega| omega + |D_tau| tau)
CANDIDATE = 1e-5
#: a crossing below this delay (s), the smallest normal double (below it a delay has lost
#: precision or underflows to 0), is taken as at tau = 0+: the zero-delay count holds it (a pair
#: within rounding of the imaginary axis at tau = 0, e.g. D = 5e-324)
TAU_ZERO = sys.float_info.min
#: a critical point c of the frequency polynomial p with |p(c)| <= TOUCH sum |p_i c^i| is a
#: candidate double root (the C runtime takes it only without a root within 1e-6, relative)
TOUCH = 1e-10


@dataclass(frozen=True)
class Crossing:
    """A pair of roots +-i omega at delay tau; direction = sign Re dlambda/dtau."""

    tau: float
    omega: float
    direction: int
    branch: int  #: k of (18)
    re_dlambda_dtau: float


@dataclass(frozen=True)
class HopfAnalysis:
    """The result of :func:`analyze`, the same for every model and backend."""

    model: str
    backend: str
    params: dict[str, float]
    tau_max: float
    stable_at_zero_delay: bool | None  #: None on the static boundary (lambda = 0 a root)
    unstable_roots_at_zero_delay: int
    crossings: list[Crossing]
    stable_intervals: list[tuple[float, float | None]]
    tau_c: float | None = None
    omega_c: float | None = None
    freq_hz: float | None = None
    gamma: complex | None = None  #: multiple scales (33), scaled time
    delta: complex | None = None
    gamma_direct: complex | None = None  #: the independent route
    delta_direct: complex | None = None
    criticality: str | None = None
    amplitude_coefficient: float | None = None  #: rho = coefficient * sqrt(tau - tau_c)
    #: Delta = Delta_g + Delta_s/alpha^2 (multiple scales): the geometric part Delta_g and
    #: the saturation's coefficient Delta_s (Nm^2); Re Delta = A + B/alpha^2, A = Re Delta_g
    delta_geometric: complex | None = None
    delta_saturation: complex | None = None
    #: the torque limit (Nm) at which Re Delta = 0 (a Bautin point), None where A B >= 0
    alpha_bautin: float | None = None
    nonlinearities: tuple[str, ...] = ()  #: those of the description (delta_split's order)
    message: str = ""
    on_static_boundary: bool = False  #: lambda = 0 is a root for every delay (12)

    def amplitude(self, tau: float) -> float:
        """(36) at delay tau (0 below tau_c); raises if there is no Hopf point."""
        if self.tau_c is None or self.amplitude_coefficient is None:
            raise ValueError("no supercritical Hopf point: the amplitude law (36) is undefined")
        return self.amplitude_coefficient * math.sqrt(max(0.0, tau - self.tau_c))

    def to_json(self) -> dict[str, Any]:
        def part(z: complex | None, name: str) -> float | None:
            return None if z is None else float(getattr(z, name))

        return {
            "model": self.model,
            "backend": self.backend,
            "params": self.params,
            "tau_max": self.tau_max,
            "stable_at_zero_delay": self.stable_at_zero_delay,
            "unstable_roots_at_zero_delay": self.unstable_roots_at_zero_delay,
            "tau_c": self.tau_c,
            "omega_c": self.omega_c,
            "freq_hz": self.freq_hz,
            "re_gamma": part(self.gamma, "real"),
            "im_gamma": part(self.gamma, "imag"),
            "re_delta": part(self.delta, "real"),
            "im_delta": part(self.delta, "imag"),
            "re_gamma_direct": part(self.gamma_direct, "real"),
            "im_gamma_direct": part(self.gamma_direct, "imag"),
            "re_delta_direct": part(self.delta_direct, "real"),
            "im_delta_direct": part(self.delta_direct, "imag"),
            "criticality": self.criticality,
            "amplitude_coefficient": self.amplitude_coefficient,
            "alpha_bautin": self.alpha_bautin,
            **self._split_json(),
            "crossings": [
                {"tau": x.tau, "omega": x.omega, "direction": x.direction, "branch": x.branch}
                for x in self.crossings
            ],
            "stable_intervals": [list(iv) for iv in self.stable_intervals],
            "on_static_boundary": self.on_static_boundary,
            "message": self.message,
        }


    def _split_json(self) -> dict[str, float | None]:
        """Where the description has more than one nonlinearity, the split of Re Delta at
        this alpha: re_delta = re_delta_geometric (A) + re_delta_saturation (B/alpha^2), and
        B itself (re_delta_saturation_coefficient, Nm^2); null otherwise (one JSON shape)."""
        g, s = self.delta_geometric, self.delta_saturation
        if len(self.nonlinearities) < 2:
            g = s = None
        alpha = self.params["alpha"]
        return {"re_delta_geometric": None if g is None else g.real,
                "re_delta_saturation": None if s is None else s.real / alpha**2,
                "re_delta_saturation_coefficient": None if s is None else s.real}


@dataclass(frozen=True)
class HopfCoefficients:
    """gamma and Delta at a crossing by both routes (scaled time T = t/tau)."""

    gamma: complex
    delta: complex
    gamma_direct: complex
    delta_direct: complex


class Backend(Protocol):
    """What :func:`analyze` needs of a backend (:mod:`derive.backends`)."""

    name: str
    model: ModelDescription

    def derived_parameters(self, p: PhysicalParameters, A: float
                           ) -> tuple[float, float, float, float]:
        """(a, b, r_0, F_r)."""

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters, A: float) -> int: ...

    def crossings(self, p: PhysicalParameters, A: float, tau_max: float) -> list[Crossing]: ...

    def hopf_coefficients(self, p: PhysicalParameters, A: float, omega_c: float,
                          tau_c: float) -> HopfCoefficients: ...

    def delta_split(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                    ) -> tuple[complex, complex]:
        """(Delta_g, Delta_s): Delta = Delta_g + Delta_s/alpha^2."""

    def alpha_bautin(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                     ) -> float | None:
        """sqrt(-B/A) (Nm), None where A B >= 0."""


def delay_free_unstable_count(c2: float, c1: float, c0: float,
                              re_sensitivity: Callable[[float], float]) -> int:
    """Roots with Re > 0 of c2 lambda^2 + c1 lambda + c0 (D at tau = 0, c2 > 0), as they are
    just above tau = 0: with c0 > 0 the pair -c1/(2 c2) +- i omega, omega = sqrt(c0/c2), moves
    at Re d lambda/d tau = ``re_sensitivity(omega)`` ((19) at tau = 0); when it reaches the
    imaginary axis below TAU_ZERO (c1 = 0: at once; a tiny c1, e.g. D = 5e-324: at a delay
    that rounds to zero), it is counted as it is after that crossing, which the crossing walk
    leaves out (it starts such a branch at k = 1)."""
    if not (c2 > 0 and math.isfinite(c2) and math.isfinite(c1) and math.isfinite(c0)):
        raise ArithmeticError(f"D at tau = 0 has coefficients {c2}, {c1}, {c0}: not a "
                              "quadratic with a positive leading coefficient")
    if c0 < 0:
        return 1
    if c0 == 0:
        return int(c1 < 0)
    if c1 == 0:
        return 2 if re_sensitivity(math.sqrt(c0 / c2)) > 0 else 0
    s = re_sensitivity(math.sqrt(c0 / c2))
    if math.isfinite(s) and (c1 > 0) == (s > 0) and s != 0 \
            and abs(c1) < TAU_ZERO * 2 * c2 * abs(s):
        return 2 if s > 0 else 0  # crosses (c1 and s of one sign) within rounding of tau = 0
    return 2 if c1 < 0 else 0


def polish_on_axis(on_axis: Callable[[float, float], Sequence[float]], w: float, t: float
                   ) -> tuple[float, float, float]:
    """Newton on Re, Im of D(i omega; tau) = 0 in (omega, tau), as the C runtime: ``on_axis``
    gives (Re D, Im D, d Re/d omega, d Im/d omega, d Re/d tau, d Im/d tau); only small
    corrections are accepted, and only while |D| decreases.  Returns (omega, tau, |D| at the
    last point evaluated): an upper bound of |D| at the point returned (a last step below 1e-8
    relative is taken without evaluating D again)."""
    vr, vi, wr, wi, tr, ti = on_axis(w, t)
    best = math.hypot(vr, vi)
    for _ in range(8):
        det = wr * ti - tr * wi
        if not (det != 0 and math.isfinite(det)) or best == 0:
            break
        dw = (-vr * ti + vi * tr) / det
        dt = (-vi * wr + vr * wi) / det
        if not (abs(dw) <= 1e-3 * w and abs(dt) <= 1e-3 * t and w + dw > 0 and t + dt > 0):
            break
        if abs(dw) <= 1e-8 * w and abs(dt) <= 1e-8 * t:
            return w + dw, t + dt, best  # quadratic convergence: the rest is of order step^2
        nvr, nvi, nwr, nwi, ntr, nti = on_axis(w + dw, t + dt)
        r = math.hypot(nvr, nvi)
        if not r < best:
            break
        w, t, best = w + dw, t + dt, r
        vr, vi, wr, wi, tr, ti = nvr, nvi, nwr, nwi, ntr, nti
    return w, t, best


def _horner(c: Sequence[float], x: float) -> tuple[float, float]:
    """(c(x), c'(x)) of a polynomial, highest power first (Horner's rule, plain floats)."""
    v, d = c[0], 0.0
    for ci in c[1:]:
        d = d * x + v
        v = v * x + ci
    return v, d


def real_roots(coeffs: Sequence[float], lo: float, hi: float) -> list[float]:
    """Real roots in [lo, hi] of a polynomial (highest power first), Newton-polished."""
    c = np.trim_zeros(np.asarray(coeffs, dtype=float), "f")
    if len(c) < 2 or not np.all(np.isfinite(c)):
        return []
    c = c / np.max(np.abs(c))
    roots = np.roots(c)
    scale = max(1.0, float(np.max(np.abs(roots)))) if len(roots) else 1.0
    cl = [float(x) for x in c]
    out = []
    for r in roots:
        if abs(r.imag) > 1e-7 * scale:
            continue
        x = float(r.real)
        for _ in range(4):
            v, d = _horner(cl, x)
            if d == 0:
                break
            x -= v / d
        if lo <= x <= hi:
            out.append(x)
    return sorted(out)


@dataclass
class Branch:
    """One crossing frequency and phase: theta = omega tau mod 2 pi in [0, 2 pi), next k."""

    omega: float
    theta: float
    k: int

    @property
    def tau(self) -> float:
        return (self.theta + 2 * math.pi * self.k) / self.omega


@dataclass
class PolynomialCrossings:
    """The crossings of a model from its frequency polynomial, E1 and D on the axis (the
    Python side of every backend but C, which has the same walk in its runtime).

    ``frequency_coefficients()`` (in omega, highest first), ``elimination_coefficients(w)``
    (in x = cos(omega tau)), ``axis_polynomials(w, x)`` (R0, R1, I0, I1 of D(i omega) =
    R0 + y R1 + i (I0 + y I1)), ``on_axis(w, t)`` (Re D, Im D, d/d omega, d/d tau of both)
    and ``sensitivity(w, t)`` (Re d lambda/d tau at i omega) bind one parameter set.
    """

    frequency_coefficients: Callable[[], Sequence[float]]
    elimination_coefficients: Callable[[float], Sequence[float]]
    axis_polynomials: Callable[[float, float], Sequence[float]]
    on_axis: Callable[[float, float], Sequence[float]]
    sensitivity: Callable[[float, float], float]

    def polished(self, w: float, t: float) -> tuple[float, float] | None:
        """Polished (omega, tau), or None unless it is a root of D."""
        w, t, residual = polish_on_axis(self.on_axis, w, t)
        limit = RESIDUAL * (1 + w * w)
        if residual > limit:  # the polish's bound is not enough: D at the polished point
            vr, vi, *_ = self.on_axis(w, t)
            residual = math.hypot(vr, vi)
        return (w, t) if residual <= limit and w > 0 and t > 0 else None

    def near_root(self, w: float, t: float) -> bool:
        """Is (omega, tau) within about CANDIDATE (relative) of a root of D, before any
        polish (as the C runtime)?"""
        vr, vi, wr, wi, tr, ti = self.on_axis(w, t)
        change = math.hypot(wr, wi) * w + math.hypot(tr, ti) * t
        return math.hypot(vr, vi) <= CANDIDATE * change + RESIDUAL * (1 + w * w)

    def frequencies(self) -> list[float]:
        """Positive roots omega of the frequency polynomial, with its double roots: a double
        root (a perfect square, as without foot-pressure feedback) has no sign change, and
        rounding decides whether it shows as two close real roots or as none, so critical
        points where the polynomial nearly vanishes are candidates too (the walk keeps only
        roots of D)."""
        c = list(self.frequency_coefficients())
        if not all(math.isfinite(x) for x in c):
            raise ArithmeticError("the frequency polynomial has non-finite coefficients")
        s_poly = np.trim_zeros(np.asarray(c[::2], dtype=float), "f")
        roots = real_roots(s_poly, 0.0, math.inf)
        if len(s_poly) > 2:
            cl, size = [float(v) for v in s_poly], [abs(float(v)) for v in s_poly]
            for x in real_roots(np.polyder(s_poly), 0.0, math.inf):
                # also when rounding split the double root into two close real roots: those
                # are only sqrt(eps)-accurate (k_t = 1e4, F = 0: 1e-7 relative), too far off
                # for the phase test, the critical point is accurate (the walk merges both)
                if abs(_horner(cl, x)[0]) <= TOUCH * _horner(size, x)[0]:
                    roots.append(x)
        return sorted({math.sqrt(s) for s in roots if s > 0})

    def find_branches(self) -> list[Branch]:
        """Every crossing phase (as the C runtime's branches): for each frequency omega and
        each real root x of E1 in [-1, 1], y = sin(omega tau) = -R0/R1 (or -I0/I1, the larger
        denominator; both signs of sqrt(1 - x^2) where D does not depend on y), kept if
        x^2 + y^2 = 1 and D vanishes at the polished first branch."""
        out: list[Branch] = []
        for w in self.frequencies():
            e = list(self.elimination_coefficients(w))
            for x in real_roots(e, -1.0 - COSINE_SLACK, 1.0 + COSINE_SLACK):
                xc = min(1.0, max(-1.0, x))
                r0, r1, i0, i1 = self.axis_polynomials(w, xc)
                if abs(r1) >= abs(i1) and r1 != 0:
                    ys, check = [-r0 / r1], False
                elif i1 != 0:
                    ys, check = [-i0 / i1], False
                else:
                    y = math.sqrt(1.0 - xc * xc)
                    ys, check = ([y, -y] if y > 0 else [y]), True
                if not (abs(ys[0]) <= 1 + COSINE_SLACK
                        and abs(xc * xc + ys[0] * ys[0] - 1) <= COSINE_SLACK):
                    continue  # a root of the elimination only: no phase on the unit circle
                for sy in ys:
                    theta = math.atan2(sy, xc) % (2 * math.pi)
                    if theta >= 2 * math.pi - 1e-12:
                        theta = 0.0  # a phase just below zero (rounding), not a full turn
                    # the k = 0 root of a phase below TAU_ZERO omega is at tau -> 0+: it is
                    # the zero-delay count's (delay_free_unstable_count), the walk starts at 1
                    k = 0 if theta >= TAU_ZERO * w else 1
                    tau = (theta + 2 * math.pi * k) / w
                    if check and not self.near_root(w, tau):
                        continue
                    res = self.polished(w, tau)
                    if res is None:
                        continue
                    wp, tp = res
                    theta = wp * tp - 2 * math.pi * k
                    if k == 1 and -1e-9 < theta < 0:
                        theta = 0.0  # the zero phase, polished at k = 1
                    if not 0 <= theta < 2 * math.pi:
                        continue
                    if all(abs(b.omega - wp) > 1e-9 * wp or abs(b.theta - theta) > 1e-9
                           for b in out):
                        out.append(Branch(wp, theta, k))
        return out

    def walk(self, tau_max: float) -> list[Crossing]:
        """:func:`crossing_walk` over :meth:`find_branches`."""
        return crossing_walk(self.find_branches(), tau_max, self.sensitivity)


def crossing_walk(branches: list[Branch], tau_max: float,
                  sensitivity: Callable[[float, float], float]) -> list[Crossing]:
    """The crossings up to tau_max in increasing tau: each (polished) branch gives the roots
    tau_k = (theta + 2 k pi)/omega (D depends on tau only through lambda tau, so they are as
    exact as the first); the direction is the sign of Re d lambda/d tau = ``sensitivity``."""
    expected = 0.0  # the walk's length, from each branch's k range: refused before walking
    for b in branches:
        if b.tau <= tau_max:
            expected += max(1.0, (tau_max * b.omega - b.theta) / (2 * math.pi) - b.k + 1)
    if not expected <= MAX_CROSSINGS:
        raise ArithmeticError(f"more than {MAX_CROSSINGS} crossings below tau_max = "
                              f"{tau_max:g} s")
    out: list[Crossing] = []
    for _ in range(MAX_CROSSINGS):
        cand = [(b.tau, i) for i, b in enumerate(branches) if b.tau <= tau_max]
        if not cand:
            return out
        tau, i = min(cand)
        b = branches[i]
        re = sensitivity(b.omega, tau)
        out.append(Crossing(tau, b.omega, int(np.sign(re)), b.k, re))
        b.k += 1
    raise ArithmeticError(f"more than {MAX_CROSSINGS} crossings below tau_max = {tau_max:g} s")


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


def no_loss_message(n0: int, intervals: list, tau_max: float) -> str:
    if n0 == 0 or intervals:
        return f"no loss of stability for 0 < tau <= {tau_max:g} s"
    return (f"unstable at zero delay ({n0} unstable roots) and no stable interval up to "
            f"{tau_max:g} s")


def model_parameters(desc: ModelDescription, params: PhysicalParameters | None,
                     accel: float | None) -> tuple[PhysicalParameters, float]:
    """(parameters, acceleration gain): the description's defaults where not given."""
    defaults = desc.default_values()
    if params is None:
        params = PhysicalParameters().replace(**{k: v for k, v in defaults.items() if k != "A"})
    if accel is None:
        accel = defaults.get("A", 0.0)
    elif accel != 0 and not desc.neutral:
        raise DescriptionError(f"model {desc.name} has no acceleration channel: no gain A")
    check_acceleration_gain(desc, accel)
    return params, float(accel) if desc.neutral else 0.0


def analyze(params: PhysicalParameters | None = None, tau_max: float = DEFAULT_TAU_MAX, *,
            model: str | ModelDescription = "paper", accel: float | None = None,
            backend: str = "python") -> HopfAnalysis:
    """Crossings up to tau_max, the first loss of stability tau_c, gamma, Delta, criticality.

    ``model`` is a shipped description's name, a TOML path or a :class:`ModelDescription`;
    ``params`` default to the description's defaults (point M for ``paper``), ``accel`` is
    the acceleration gain A of a neutral description; ``backend`` is python, casadi or c.
    """
    from derive.backends import get_backend

    if not (math.isfinite(tau_max) and tau_max > 0):
        raise ValueError(f"tau_max must be a finite number > 0, got {tau_max}")
    desc = load_model(model) if isinstance(model, str) else model
    params, accel = model_parameters(desc, params, accel)
    be = get_backend(backend, desc)
    shown = {**params.as_dict(), **({"A": accel} if desc.neutral else {})}
    n0 = be.unstable_roots_at_zero_delay(params, accel)
    base: dict[str, Any] = dict(model=desc.name, backend=be.name, params=shown,
                                tau_max=tau_max, unstable_roots_at_zero_delay=n0)
    a, b, _, f_r = be.derived_parameters(params, accel)
    fr = f_r if desc.delay_of("foot") is not None else 0.0
    p_gain = params.P if desc.delay_of("position") is not None else 0.0
    if not all(math.isfinite(v) for v in (a, b, f_r)):
        raise ArithmeticError("the derived parameters a, b, F_r are not finite for these "
                              "parameters")
    if abs(p_gain + fr - a - b) <= 1e-12 * (abs(p_gain) + abs(fr) + abs(a + b)):
        return HopfAnalysis(
            **base, stable_at_zero_delay=None, crossings=[], stable_intervals=[],
            on_static_boundary=True,
            message=f"on the static boundary (12), P = a + b - F_r: lambda = 0 is a root for "
            f"every delay, so the equilibrium is not asymptotically stable at any delay "
            f"(stability at zero delay undefined: {n0} roots with Re > 0 besides lambda = 0; "
            f"no Hopf point)")
    xs = be.crossings(params, accel, tau_max)
    intervals, first = stability_walk(n0, xs)
    base.update(stable_at_zero_delay=n0 == 0, crossings=xs, stable_intervals=intervals)
    if first is None:
        return HopfAnalysis(**base, message=no_loss_message(n0, intervals, tau_max))
    where = dict(tau_c=first.tau, omega_c=first.omega, freq_hz=first.omega / (2 * math.pi))
    lost = f"first loss of stability at tau_c = {first.tau:.6g} s"
    try:
        h = be.hopf_coefficients(params, accel, first.omega, first.tau)
        values = (h.gamma, h.delta, h.gamma_direct, h.delta_direct)
        finite_h = all(math.isfinite(z.real) and math.isfinite(z.imag) for z in values)
    except ArithmeticError:  # overflow, or a C status: gamma, Delta undefined here
        finite_h = False
    if not finite_h:
        return HopfAnalysis(**base, **where, message=f"{lost}; gamma and Delta are not finite "
                            "at this point (overflow or division by zero): criticality "
                            "undefined")
    g_re, d_re = h.gamma.real, h.delta.real
    coefficients = dict(gamma=h.gamma, delta=h.delta, gamma_direct=h.gamma_direct,
                        delta_direct=h.delta_direct, **_boundary(be, params, accel, first))
    if d_re == 0 or g_re == 0:
        zero = "Re Delta" if d_re == 0 else "Re gamma"
        return HopfAnalysis(**base, **where, **coefficients,
                            message=f"{lost}; {zero} = 0: a degenerate Hopf point, criticality "
                            "and the amplitude law (36) undefined")
    kind = "supercritical" if d_re < 0 else "subcritical"
    coeff = 2 * math.sqrt(-g_re / d_re) if (g_re > 0) != (d_re > 0) else None
    return HopfAnalysis(
        **base, **where, **coefficients, criticality=kind,
        amplitude_coefficient=coeff if coeff is not None and math.isfinite(coeff) else None,
        message=f"{lost} ({kind} Hopf)")


def _boundary(be: Backend, params: PhysicalParameters, accel: float, first: Crossing
              ) -> dict[str, Any]:
    """The split of Delta and alpha_B at the first loss of stability (empty parts where they
    are not finite)."""
    out: dict[str, Any] = {"nonlinearities": be.model.nonlinearities}
    try:
        g, s = be.delta_split(params, accel, first.omega, first.tau)
        alpha_b = be.alpha_bautin(params, accel, first.omega, first.tau)
    except ArithmeticError:
        return out
    if all(math.isfinite(v) for v in (g.real, g.imag, s.real, s.imag)):
        out.update(delta_geometric=g, delta_saturation=s, alpha_bautin=alpha_b)
    return out


@dataclass(frozen=True)
class BautinPoint:
    """The Bautin (generalised Hopf) point of a parameter set on the torque-limit axis: alpha_B
    where Re Delta = A + B/alpha^2 vanishes, and the fifth-order normal form there.

    On the centre manifold, in scaled time, with mu = tau - tau_c and rho the amplitude of phi
    (phi ~ rho cos, rho = 2 |z|):

        rho' = rho (Re gamma mu + Re Delta(alpha) rho^2/4 + Re c_2 rho^4/16),

    Re Delta(alpha) = A + B/alpha^2, c_2 the coefficient of z^3 conj(z)^2 at alpha_B (its real
    part is normalisation-free there; l2 = Re c_2/Omega, Omega = omega_c tau_c, Kuznetsov's
    normalisation as l1 = Re Delta/Omega).  The cycles satisfy Re gamma mu = -Re Delta rho^2/4 -
    Re c_2 rho^4/16; d mu / d(rho^2) = 0 gives a fold of cycles at

        rho_f^2 = -2 Re Delta(alpha)/Re c_2,  tau_f - tau_c = Re Delta^2/(4 Re gamma Re c_2),

    which exists where Re Delta(alpha) Re c_2 < 0: on the side of alpha_B where Re Delta has the
    sign opposite to Re c_2; since Re Delta(alpha) ~ -2 B (alpha - alpha_B)/alpha_B^3, rho_f grows
    as |alpha - alpha_B|^(1/2) and tau_f - tau_c as (alpha - alpha_B)^2 (leading order).
    """

    model: str
    params: dict[str, float]  #: the parameters at alpha = alpha_B
    alpha_bautin: float
    tau_c: float
    omega_c: float
    gamma: complex
    re_delta_geometric: float  #: A
    re_delta_saturation: float  #: B (Nm^2)
    c1: complex  #: c_1 = Delta at alpha_B (Re c_1 = 0 up to rounding)
    c2: complex  #: the fifth-order coefficient at alpha_B (scaled time)

    @property
    def l2(self) -> float:
        return self.c2.real / (self.omega_c * self.tau_c)

    def re_delta(self, alpha: float) -> float:
        return self.re_delta_geometric + self.re_delta_saturation / alpha**2

    @property
    def fold_side(self) -> str:
        """On which side of alpha_B a small fold of cycles appears: 'below' or 'above'."""
        below = self.re_delta(0.5 * self.alpha_bautin)  # the sign of Re Delta below alpha_B
        return "below" if below * self.c2.real < 0 else "above"

    def fold(self, alpha: float) -> tuple[float, float] | None:
        """(tau_f, rho_f) of the predicted fold of cycles at torque limit alpha (leading order
        near alpha_B), None on the side without one."""
        d = self.re_delta(alpha)
        if not d * self.c2.real < 0:
            return None
        return (self.tau_c + d * d / (4 * self.gamma.real * self.c2.real),
                math.sqrt(-2 * d / self.c2.real))

    def to_json(self) -> dict[str, Any]:
        return {"alpha_bautin": self.alpha_bautin, "tau_c": self.tau_c,
                "omega_c": self.omega_c, "re_gamma": self.gamma.real,
                "re_delta_geometric": self.re_delta_geometric,
                "re_delta_saturation_coefficient": self.re_delta_saturation,
                "re_c1": self.c1.real, "im_c1": self.c1.imag,
                "re_c2": self.c2.real, "im_c2": self.c2.imag, "l2": self.l2,
                "fold_side": self.fold_side}


def bautin_point(params: PhysicalParameters | None = None, tau_max: float = DEFAULT_TAU_MAX,
                 *, model: str | ModelDescription = "paper", accel: float | None = None
                 ) -> BautinPoint | None:
    """The Bautin point on the alpha axis of these parameters (their alpha is not used but to
    find the Hopf point, which does not depend on it), with the fifth-order normal form there
    (python backend: it is derived on demand); None without a Hopf point up to tau_max or
    without alpha_B."""
    from derive.backends import get_backend

    desc = load_model(model) if isinstance(model, str) else model
    params, accel = model_parameters(desc, params, accel)
    first = analyze(params, tau_max, model=desc, accel=accel)
    if first.alpha_bautin is None or first.tau_c is None or first.omega_c is None:
        return None
    assert first.delta_geometric is not None and first.delta_saturation is not None
    at_b = params.replace(alpha=first.alpha_bautin)
    be = get_backend("python", desc)
    h = be.hopf_coefficients(at_b, accel, first.omega_c, first.tau_c)
    c1, c2 = be.normal_form_fifth_order(at_b, accel, first.omega_c, first.tau_c)
    shown = {**at_b.as_dict(), **({"A": accel} if desc.neutral else {})}
    return BautinPoint(desc.name, shown, first.alpha_bautin, first.tau_c, first.omega_c,
                       h.gamma, first.delta_geometric.real, first.delta_saturation.real, c1, c2)


def random_hopf_points(n: int, seed: int = 7, tau_max: float = 2.0, model: str = "paper",
                       backend: str = "python") -> list[tuple[PhysicalParameters, Crossing]]:
    """n random physical parameter sets around point M that have a crossing below tau_max,
    each with its first crossing (for checks at many points: two routes, C vs Python, ...)."""
    from derive.backends import get_backend

    be = get_backend(backend, load_model(model))
    rng = np.random.default_rng(seed)
    out: list[tuple[PhysicalParameters, Crossing]] = []
    while len(out) < n:
        p = PhysicalParameters(
            kt=rng.uniform(300, 700), mg=rng.uniform(400, 900), l=rng.uniform(0.8, 1.2),
            JA=rng.uniform(40, 90), kf=float(np.exp(rng.uniform(np.log(50), np.log(5000)))),
            F=rng.uniform(0.001, 0.02), P=rng.uniform(5, 25), D=rng.uniform(1, 6),
            alpha=rng.uniform(5, 50),
        )
        xs = be.crossings(p, 0.0, tau_max)
        if xs:
            out.append((p, xs[0]))
    return out
