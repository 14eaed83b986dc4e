"""Stability charts of the paper (Figs. 2-5) for any model: data only, no plotting.

* (P, D) plane at a fixed delay (Figs. 2, 3): the static boundary (12), the D-subdivision
  curves (13), (14) as functions of omega (the model's analogues, from its derivation), and the
  number of unstable roots on a grid, counted by the model's generated C (the runtime's
  n(tau) = n(0+) + 2 sum of the directions of the crossings below tau) in batch calls, one
  per CPU.
* Critical delay and frequency against k_f (Fig. 4) and against F (Fig. 5).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from derive.analysis import analyze
from derive.backends import get_backend
from derive.codegen.cli import default_jobs
from derive.models import ModelDescription
from derive.models import load as load_model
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


def _model(model: str | ModelDescription) -> ModelDescription:
    return load_model(model) if isinstance(model, str) else model


def d_subdivision(params: PhysicalParameters, tau: float, omega_max: float,
                  points: int = 2000, model: str | ModelDescription = "paper",
                  accel: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(13), (14): (P(omega), D(omega)) for 0 < omega <= omega_max (empty without position
    and velocity channels)."""
    be = get_backend("python", _model(model))
    if "d_subdivision_P" not in be.quantities:
        return np.array([]), np.array([]), np.array([])
    w = np.linspace(omega_max / points, omega_max, points)
    cp, cd = (np.broadcast_to(np.asarray(be.evaluate(f"d_subdivision_{n}", params, accel, w,
                                                     tau), dtype=float), w.shape).copy()
              for n in ("P", "D"))
    return w, cp, cd


#: grid points per thread below which the batch runs in the calling thread alone
MIN_POINTS_PER_THREAD = 20_000


def unstable_root_counts(params: PhysicalParameters, tau: float, P: np.ndarray,
                         D: np.ndarray, model: str | ModelDescription = "paper",
                         accel: float = 0.0, threads: int | None = None) -> np.ndarray:
    """Unstable roots at delay tau on a (P, D) grid through the model's generated C (-1 where
    it reports a failure): batch calls on consecutive slices of the grid, one per thread
    (``threads``, default: the CPUs, at least MIN_POINTS_PER_THREAD points each).  The C
    library is reentrant and ctypes releases the GIL during the call; every point is computed
    alone, so the counts do not depend on the slicing."""
    lib = get_backend("c", _model(model)).lib
    p = params
    arr = np.tile([p.kt, p.mg, p.l, p.JA, p.kf, p.F, 0.0, 0.0, p.alpha], (P.size, 1))
    arr[:, 6], arr[:, 7] = np.ravel(P), np.ravel(D)
    n = max(1, min(threads or default_jobs(), arr.shape[0] // MIN_POINTS_PER_THREAD))
    if n == 1:
        status, flat = lib.unstable_root_counts(arr, tau, accel)
    else:
        with ThreadPoolExecutor(max_workers=n) as pool:
            parts = list(pool.map(lambda a: lib.unstable_root_counts(a, tau, accel),
                                  np.array_split(arr, n)))
        status = np.concatenate([s for s, _ in parts])
        flat = np.concatenate([c for _, c in parts])
    return np.where(status == 0, flat, -1).reshape(np.shape(P))


def pd_chart(params: PhysicalParameters, tau: float, p_range: tuple[float, float] = (0, 40),
             d_range: tuple[float, float] = (0, 15), resolution: int = 200,
             omega_max: float = 40.0, model: str | ModelDescription = "paper",
             accel: float = 0.0, threads: int | None = None) -> PDChart:
    """The (P, D) stability chart of Figs. 2, 3 at delay tau (s) of a model (acceleration gain
    ``accel`` for a neutral one; ``threads``: see unstable_root_counts)."""
    desc = _model(model)
    if desc.delay_of("position") is None or desc.delay_of("velocity") is None:
        raise ValueError(f"model {desc.name} lacks a position or velocity channel: no (P, D) "
                         "chart")
    if not (np.isfinite(tau) and tau > 0):
        raise ValueError(f"tau must be a finite number > 0, got {tau}")
    if resolution < 2:
        raise ValueError("resolution must be at least 2")
    P = np.linspace(*p_range, resolution)
    D = np.linspace(*d_range, resolution)
    PP, DD = np.meshgrid(P, D)
    counts = unstable_root_counts(params, tau, PP, DD, desc, accel, threads)
    w, cp, cd = d_subdivision(params, tau, omega_max, model=desc, accel=accel)
    static = float(get_backend("python", desc).evaluate("static_boundary_P", params, accel))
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
                model: str | ModelDescription = "paper", accel: float = 0.0,
                ) -> DelaySweep:
    """Critical delay and frequency for each value of parameter ``name`` (kf or F)."""
    if name not in ("kf", "F"):
        raise ValueError(f"sweep parameter must be kf or F, got {name!r}")
    desc = _model(model)
    tc, wc = [], []
    vals = [float(v) for v in np.asarray(values, dtype=float)]
    for v in (progress(vals) if progress else vals):
        r = analyze(params.replace(**{name: float(v)}), tau_max, model=desc, accel=accel)
        tc.append(np.nan if r.tau_c is None else r.tau_c)
        wc.append(np.nan if r.omega_c is None else r.omega_c)
    tc_a, wc_a = np.array(tc), np.array(wc)
    return DelaySweep(name, np.asarray(values, dtype=float), tc_a, wc_a, wc_a / (2 * np.pi))
