"""Stability charts of the paper (Figs. 2-5): data only, no plotting.

* (P, D) plane at a fixed delay (Figs. 2, 3): the static boundary (12), the D-subdivision
  curves (13), (14) as functions of omega, and the number of unstable roots on a grid.
* Critical delay and frequency against k_f (Fig. 4) and against F (Fig. 5).

Both also for any model description (``model=``, :mod:`derive.description`): the analogues
of (12)-(14) from :func:`derive.generalised.d_subdivision_curves`, the counts from the
crossings of the model's generated C library (n(tau) = n(0+) + 2 sum of the directions of the
crossings below tau), tau_c from :func:`derive.model_analysis.analyze_model`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from derive.analysis import analyze, evaluate, unstable_root_counts
from derive.parameters import PhysicalParameters


@dataclass(frozen=True)
class PDChart:
    """(P, D) chart at delay tau: grid counts and boundary curves."""

    params: PhysicalParameters
    tau: float
    P: np.ndarray  #: grid axis (s^-2)
    D: np.ndarray  #: grid axis (s^-1)
    counts: np.ndarray  #: unstable roots, shape (len(D), len(P))
    static_P: float  #: (12): the vertical line P = a + b - F_r
    curve_omega: np.ndarray  #: omega along (13), (14)
    curve_P: np.ndarray
    curve_D: np.ndarray


def d_subdivision(params: PhysicalParameters, tau: float, omega_max: float,
                  points: int = 2000, model=None, accel: float = 0.0,  # noqa: ANN001
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(13), (14): (P(omega), D(omega)) for 0 < omega <= omega_max (of a description's
    characteristic function with ``model``; empty without position and velocity channels)."""
    w = np.linspace(omega_max / points, omega_max, points)
    if model is None:
        return (w, np.asarray(evaluate("d_subdivision_P", params, w, tau), dtype=float),
                np.asarray(evaluate("d_subdivision_D", params, w, tau), dtype=float))
    from derive.model_analysis import _ev, evaluators

    if "d_subdivision_P" not in evaluators(model):
        return np.array([]), np.array([]), np.array([])
    with np.errstate(all="ignore"):
        cp, cd = (np.broadcast_to(np.asarray(_ev(model, f"d_subdivision_{n}", params, accel, w,
                                                 tau), dtype=float), w.shape).copy()
                  for n in ("P", "D"))
    return w, cp, cd


def model_unstable_root_counts(model, params: PhysicalParameters, accel: float,  # noqa: ANN001
                               tau: float, P: np.ndarray, D: np.ndarray) -> np.ndarray:
    """Unstable roots of a described model at delay tau on a (P, D) grid (-1 where the
    generated C reports a failure), by the crossing walk through the model's C library."""
    from derive.codegen.loader import BalanceError, load_model

    lib = load_model(model)
    out = np.empty(P.shape, dtype=int)
    for idx in np.ndindex(P.shape):
        p = params.replace(P=float(P[idx]), D=float(D[idx]))
        try:
            n = lib.unstable_roots_at_zero_delay(p, accel)
        except BalanceError:
            out[idx] = -1
            continue
        status, rows = lib.crossings(p, tau, accel)
        if status not in (0, 5):  # OK, NO_CROSSING
            out[idx] = -1
            continue
        out[idx] = n + 2 * sum(int(r["direction"]) for r in rows)
    return out


def pd_chart(params: PhysicalParameters, tau: float, p_range: tuple[float, float] = (0, 40),
             d_range: tuple[float, float] = (0, 15), resolution: int = 200,
             omega_max: float = 40.0, backend: str = "python", model=None,  # noqa: ANN001
             accel: float = 0.0) -> PDChart:
    """The (P, D) stability chart of Figs. 2, 3 at delay tau (s); the counts through the
    vectorised numpy path (``backend="python"``) or the generated C (``"c"``).  With a model
    description ``model`` (acceleration gain ``accel``) the counts always come from its
    generated C."""
    if not (np.isfinite(tau) and tau > 0):
        raise ValueError(f"tau must be a finite number > 0, got {tau}")
    if resolution < 2:
        raise ValueError("resolution must be at least 2")
    P = np.linspace(*p_range, resolution)
    D = np.linspace(*d_range, resolution)
    PP, DD = np.meshgrid(P, D)
    if model is not None:
        counts = model_unstable_root_counts(model, params, accel, tau, PP, DD)
        w, cp, cd = d_subdivision(params, tau, omega_max, model=model, accel=accel)
        static = float("nan")
        if model.delay_of("position") is not None:
            from derive.model_analysis import _ev

            static = float(_ev(model, "static_boundary_P", params, accel))
        return PDChart(params, tau, P, D, counts, static, w, cp, cd)
    if backend == "c":
        from derive.codegen.loader import load

        p = params
        arr = np.tile([p.kt, p.mg, p.l, p.JA, p.kf, p.F, 0.0, 0.0, p.alpha], (PP.size, 1))
        arr[:, 6], arr[:, 7] = PP.ravel(), DD.ravel()
        status, flat = load().unstable_root_counts(arr, tau)
        counts = np.where(status == 0, flat, -1).reshape(PP.shape)
    elif backend == "python":
        counts = unstable_root_counts(tau, base=params, P=PP, D=DD)
    else:
        raise ValueError(f"backend must be python or c, got {backend!r}")
    w, cp, cd = d_subdivision(params, tau, omega_max)
    static = float(evaluate("static_boundary_P", params))
    return PDChart(params, tau, P, D, counts, static, w, cp, cd)


@dataclass(frozen=True)
class DelaySweep:
    """tau_c and omega_c against one parameter (Figs. 4, 5)."""

    name: str  #: "kf" or "F"
    values: np.ndarray
    tau_c: np.ndarray  #: s (NaN where there is no loss of stability up to tau_max)
    omega_c: np.ndarray  #: rad/s
    freq_hz: np.ndarray


def delay_sweep(params: PhysicalParameters, name: str, values: np.ndarray,
                tau_max: float = 1.0,
                progress: Callable[[Iterable[float]], Iterable[float]] | None = None,
                model=None, accel: float = 0.0,  # noqa: ANN001
                ) -> DelaySweep:
    """Critical delay and frequency for each value of parameter ``name`` (kf or F), of the
    paper's model or of a description ``model``."""
    if name not in ("kf", "F"):
        raise ValueError(f"sweep parameter must be kf or F, got {name!r}")
    if model is not None:
        from derive.model_analysis import analyze_model
    tc, wc = [], []
    vals = [float(v) for v in np.asarray(values, dtype=float)]
    for v in (progress(vals) if progress else vals):
        p = params.replace(**{name: float(v)})
        r = analyze(p, tau_max=tau_max) if model is None else \
            analyze_model(model, p, accel, tau_max)
        tc.append(np.nan if r.tau_c is None else r.tau_c)
        wc.append(np.nan if r.omega_c is None else r.omega_c)
    tc_a, wc_a = np.array(tc), np.array(wc)
    return DelaySweep(name, np.asarray(values, dtype=float), tc_a, wc_a, wc_a / (2 * np.pi))
