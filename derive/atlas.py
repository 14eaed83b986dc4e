"""The fall atlas: where sway turns into a fall, over a plane of two parameters (issue 13).

Per cell of a grid over two of P, D, kf, F, alpha and the acceleration gain A (of a model
with acceleration feedback), the other parameters fixed:

* ``tau_c``, ``omega_c``, ``re_gamma``, ``re_delta`` -- the first loss of stability and the
  Hopf coefficients (:func:`derive.analysis.analyze`, through the generated C);
* ``alpha_bautin`` -- the torque limit above which the Hopf point is subcritical (the
  closed form alpha_B = sqrt(-B/A) of the derivation, ``HopfAnalysis.alpha_bautin``);
* ``tau_fold``, ``tau_fall`` -- from the one continuation of the periodic orbits
  (:func:`derive.numeric.continuation.continue_branch`, started at the analytic Hopf point):
  the first fold of cycles, and the delay where the period diverges as the orbit reaches the
  saddle equilibria (the fall); ``fall_window`` = tau_fall - tau_c;
* ``region`` -- stable up to tau_max / supercritical sway / bistable / fall (CF-style
  ``flag_values`` and ``flag_meanings`` attributes).

NaN where a quantity does not exist.  The cells are computed by dask.distributed (a
LocalCluster on this machine's cores, or the cluster at ``scheduler``) and written into an
xarray Dataset in a Zarr store as they arrive; the store remembers which run wrote each cell
(``computed``), so a stopped run started again computes only the cells not yet written.

dask, distributed, xarray and zarr are imported only here, inside the functions that need
them (the other commands start without them).
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: the parameters an axis can name: field of PhysicalParameters (or "A") -> (unit, meaning)
AXES: dict[str, tuple[str, str]] = {
    "P": ("s^-2", "position gain P = K_p/J_A"),
    "D": ("s^-1", "velocity gain D = K_d/J_A"),
    "kf": ("Nm", "foot torsional stiffness k_f"),
    "F": ("kg^-1 m^-2", "foot-pressure gain F = K_f/J_A"),
    "alpha": ("Nm", "active torque limit alpha"),
    "A": ("1", "acceleration gain A = K_a/J_A"),
}

#: the cells one run may hold (beyond, the per-cell bookkeeping would dominate)
MAX_CELLS = 1_000_000

#: region codes and their meanings (the ``region`` variable's flag_values / flag_meanings)
REGIONS: dict[int, tuple[str, str]] = {
    -1: ("undefined", "not computed, or the analysis is undefined here (on the static "
         "boundary, gamma or Delta not finite, continuation failed)"),
    0: ("stable", "the upright stance is stable for every delay up to tau_max"),
    1: ("sway", "supercritical Hopf: past tau_c a small stable sway, which turns into a fall "
        "at tau_fall"),
    2: ("bistable", "subcritical Hopf with a fold of cycles at tau_fold < tau_c: between "
        "tau_fold and tau_c the upright stance and a large sway coexist, a push decides"),
    3: ("fall", "subcritical Hopf without a stable cycle (the unstable orbits reach the "
        "saddles or the amplitude bound): past tau_c a fall with no warning oscillation"),
    4: ("unstable", "the upright stance is unstable already at zero delay"),
}

#: the float variables of a cell: name -> (units, description)
VARIABLES: dict[str, tuple[str, str]] = {
    "tau_c": ("s", "critical delay: the first loss of stability of the upright stance"),
    "omega_c": ("rad/s", "frequency of the critical root pair at tau_c"),
    "re_gamma": ("1", "Re gamma (scaled time T = t/tau): the crossing speed tau_c Re "
                 "dlambda/dtau"),
    "re_delta": ("1", "Re Delta (scaled time, multiple scales): < 0 supercritical, > 0 "
                 "subcritical"),
    "alpha_bautin": ("Nm", "torque limit alpha_B = sqrt(-B/A) above which the Hopf point is "
                     "subcritical (Re Delta = A + B/alpha^2, closed form of the derivation); "
                     "NaN where A B >= 0 or without a Hopf point"),
    "tau_fold": ("s", "delay of the first fold of cycles on the branch (a Floquet multiplier "
                 "through +1); NaN without one"),
    "tau_fall": ("s", "delay where the period of the branch diverges at the saddle equilibria "
                 "(the fall); NaN where the branch ends otherwise"),
    "fall_window": ("s", "tau_fall - tau_c: the delay margin between the onset of sway and "
                    "the fall"),
    "tau_sway_unstable": ("s", "delay where the stable sway born at a supercritical tau_c "
                          "first loses stability before the branch ends (a fold of cycles, "
                          "a branch point, a period doubling or a torus); NaN where it stays "
                          "stable to the end, or where there is no supercritical sway"),
}


class AtlasError(ValueError):
    """Bad atlas input (one line for the command line)."""


@dataclass(frozen=True)
class Axis:
    """One axis of the grid: ``count`` values from ``start`` to ``stop`` (both included)."""

    name: str
    start: float
    stop: float
    count: int

    @property
    def values(self) -> np.ndarray:
        return np.linspace(self.start, self.stop, self.count)

    def as_dict(self) -> dict[str, object]:
        return {"name": self.name, "start": self.start, "stop": self.stop, "count": self.count}


def parse_axis(text: str) -> Axis:
    """``NAME=START:STOP:COUNT`` -> :class:`Axis`; raises :class:`AtlasError`."""
    import argparse

    from derive.cli_common import finite_float

    name, sep, rest = text.partition("=")
    name = name.strip()
    if not sep:
        raise AtlasError(f"expected NAME=START:STOP:COUNT, got {text!r}")
    if name not in AXES:
        raise AtlasError(f"unknown parameter {name!r}; an axis is one of {', '.join(AXES)}")
    parts = rest.split(":")
    if len(parts) != 3:
        raise AtlasError(f"{name}: expected START:STOP:COUNT, got {rest!r}")
    a, b, n = (p.strip() for p in parts)
    try:  # the command line's one number parser (ASCII decimal, finite)
        start, stop = finite_float(a), finite_float(b)
    except argparse.ArgumentTypeError as exc:
        raise AtlasError(f"{name}: {exc}") from None
    if not (n.isascii() and n.isdigit()):
        raise AtlasError(f"{name}: COUNT must be a whole number, got {n!r}")
    count = int(n)
    if count < 1:
        raise AtlasError(f"{name}: COUNT must be at least 1, got {count}")
    if count == 1 and start != stop:
        raise AtlasError(f"{name}: COUNT 1 needs START = STOP")
    if count > 1 and not start < stop:
        raise AtlasError(f"{name}: needs START < STOP, got {start:g}:{stop:g}")
    return Axis(name, start, stop, count)


@dataclass(frozen=True)
class Numerics:
    """The continuation of every cell (:class:`derive.numeric.continuation.ContinuationOptions`).

    ``continue``'s mesh (40 x 4), ended at a period of 20 s instead of 30 s.  A coarser mesh
    (20 x 4, the earlier default) is cheaper on an easy cell but resolves the long-period
    orbits near the saddles poorly: there its branch crawls (100-200 points, some stopping at
    max_points and continued again on 40 intervals) and it missed 4 of the 4 folds of cycles
    of the 160-cell (P, D) map of ``make figures`` and reported one that 40 x 4 does not;
    on 40 x 4 that map takes 12-14 % less time, and tau_fall moves by a median 7e-8 s from
    the 30-s end (measured, see the README).  ``amplitude_max``: one full turn; a branch
    without saddles is followed that far (past a fold of cycles at large alpha, e.g. 4.4 rad
    at alpha = 2500 Nm).
    """

    intervals: int = 40
    degree: int = 4
    period_max: float = 20.0
    amplitude_max: float = 2 * math.pi
    max_points: int = 200
    #: a branch that stops short (the corrector fails near the saddles, or max_points) is
    #: continued again on this many intervals, if more than ``intervals``
    retry_intervals: int = 80

    def options(self, tau_max: float, retry: bool = False):  # noqa: ANN201
        """The ContinuationOptions of a cell (``retry``: on ``retry_intervals``)."""
        from derive.numeric.collocation import CollocationOptions
        from derive.numeric.continuation import ContinuationOptions

        n = self.retry_intervals if retry else self.intervals
        return ContinuationOptions(
            collocation=CollocationOptions(intervals=n, degree=self.degree),
            tau_max=tau_max, period_max=self.period_max, amplitude_max=self.amplitude_max,
            max_points=self.max_points)


@dataclass(frozen=True)
class AtlasSpec:
    """Everything a cell needs besides its two coordinates (plain data: sent to the workers).

    Attributes:
        model: the model description (:class:`derive.models.ModelDescription`).
        params: the fixed parameters (PhysicalParameters fields), the axes' ones overridden.
        accel: the acceleration gain A (0 for a retarded model).
        tau_max: largest delay searched (s).
        x, y: the two axes.
        numerics: the continuation per cell.
        backend: where tau_c, omega_c, gamma, Delta come from ("c": the generated C).
    """

    model: object
    params: dict[str, float]
    accel: float
    tau_max: float
    x: Axis
    y: Axis
    numerics: Numerics = Numerics()
    backend: str = "c"

    @property
    def shape(self) -> tuple[int, int]:
        return (self.y.count, self.x.count)

    def cell_parameters(self, xv: float, yv: float):  # noqa: ANN201 - (params, accel)
        from derive.parameters import PhysicalParameters

        values = dict(self.params)
        accel = self.accel
        for name, v in ((self.x.name, xv), (self.y.name, yv)):
            if name == "A":
                accel = float(v)
            else:
                values[name] = float(v)
        return PhysicalParameters(**values), accel

    def config(self) -> dict[str, object]:
        """What identifies the run in the store (compared when a run is resumed)."""
        return {"model": self.model.name, "params": dict(sorted(self.params.items())),
                "A": self.accel, "tau_max": self.tau_max, "x": self.x.as_dict(),
                "y": self.y.as_dict(), "numerics": dataclasses.asdict(self.numerics),
                "backend": self.backend}


def _nan_cell() -> dict[str, float]:
    return {name: math.nan for name in VARIABLES} | {"region": -1}


def compute_cell(spec: AtlasSpec, i: int, j: int) -> tuple[int, int, dict[str, float]]:
    """The cell at row i (y) and column j (x): (i, j, values); never raises for a cell whose
    quantities are undefined (NaN, region -1)."""
    from derive.analysis import analyze
    from derive.numeric.continuation import NoConvergence, continue_branch
    from derive.numeric.linear import newton_hopf
    from derive.numeric.rhs import model_functions

    out = _nan_cell()
    params, accel = spec.cell_parameters(float(spec.x.values[j]), float(spec.y.values[i]))
    try:
        result = analyze(params, spec.tau_max, model=spec.model, accel=accel,
                         backend=spec.backend)
    except (ArithmeticError, ValueError):
        return i, j, out
    if result.alpha_bautin is not None:
        out["alpha_bautin"] = result.alpha_bautin
    if result.on_static_boundary:
        return i, j, out
    if result.tau_c is None:
        out["region"] = 0 if result.stable_at_zero_delay else 4
        return i, j, out
    out["tau_c"], out["omega_c"] = result.tau_c, result.omega_c
    if result.gamma is None or result.delta is None:
        return i, j, out
    out["re_gamma"], out["re_delta"] = result.gamma.real, result.delta.real
    if result.delta.real == 0:
        return i, j, out
    try:
        model = model_functions(spec.model, params, accel)
        hopf = newton_hopf(model, result.omega_c, result.tau_c)
        branch = continue_branch(model, spec.numerics.options(spec.tau_max), hopf=hopf)
        if (branch.end.reason in ("no convergence", "max_points")
                and spec.numerics.retry_intervals > spec.numerics.intervals):
            branch = continue_branch(model, spec.numerics.options(spec.tau_max, retry=True),
                                     hopf=hopf)
    except (NoConvergence, ArithmeticError, ValueError, RuntimeError, np.linalg.LinAlgError):
        return i, j, out
    if len(branch.points) < 2:
        return i, j, out
    if branch.folds:
        out["tau_fold"] = branch.folds[0].tau
    if branch.end.fall and branch.end.tau_blowup is not None:
        out["tau_fall"] = branch.end.tau_blowup
        out["fall_window"] = branch.end.tau_blowup - result.tau_c
    if result.delta.real < 0:
        out["region"] = 1
        out["tau_sway_unstable"] = _first_loss(branch)
    elif any(f.tau < result.tau_c and f.multiplier_crosses_one for f in branch.folds):
        out["region"] = 2
    elif branch.end.reason in ("amplitude bound", "period diverging"):
        out["region"] = 3  # unstable orbits all the way to the saddles or the amplitude bound
    return i, j, out


def _first_loss(branch) -> float:  # noqa: ANN001 - a continuation Branch
    """tau of the first event along the branch after which its orbit is unstable: a fold
    whose multiplier leaves the unit circle, or a destabilising stability change."""
    events = [(f.index, f.tau) for f in branch.folds
              if f.multiplier_crosses_one and f.multiplier_after.real > 1]
    events += [(c.index, c.tau) for c in branch.changes if c.destabilising]
    return min(events)[1] if events else math.nan


# -- the store --------------------------------------------------------------------------

def _is_zarr(path: Path) -> bool:
    return path.is_dir() and ((path / "zarr.json").is_file() or (path / ".zgroup").is_file())


def check_output(path: Path, spec: AtlasSpec) -> bool:
    """Refuse an output that is not (or not this run's) atlas store; True if it exists."""
    if path.suffix != ".zarr":
        raise AtlasError(f"--output must name a .zarr store, got {str(path)!r}")
    if not path.exists() and not path.is_symlink():
        if not path.parent.is_dir():
            raise AtlasError(f"output directory does not exist: {path.parent}")
        return False
    if not _is_zarr(path):
        raise AtlasError(f"{path} exists and is not a Zarr store (remove it or choose another "
                         "--output)")
    import zarr

    try:
        attrs = dict(zarr.open_group(str(path), mode="r").attrs)
    except Exception as exc:  # noqa: BLE001 - zarr's errors have no common base
        raise AtlasError(f"{path}: cannot read the Zarr store ({type(exc).__name__})") from None
    stored = attrs.get("atlas")
    if stored is None:
        raise AtlasError(f"{path} is a Zarr store but no atlas (remove it or choose another "
                         "--output)")
    if json.loads(stored) != spec.config():
        raise AtlasError(f"{path} holds an atlas of another grid, model or parameters "
                         "(remove it or choose another --output to start a new one)")
    return True


def create_store(path: Path, spec: AtlasSpec) -> None:
    """An empty atlas store (NaN everywhere, nothing computed), written into a temporary
    folder beside ``path`` and renamed into place."""
    import shutil
    import tempfile

    import xarray as xr

    ny, nx = spec.shape
    xa, ya = spec.x, spec.y
    coords = {}
    for ax in (ya, xa):
        unit, meaning = AXES[ax.name]
        coords[ax.name] = (ax.name, ax.values, {"units": unit, "long_name": meaning})
    dims = (ya.name, xa.name)
    data = {}
    for name, (unit, text) in VARIABLES.items():
        data[name] = (dims, np.full((ny, nx), np.nan), {"units": unit, "description": text})
    codes = sorted(REGIONS)
    data["region"] = (dims, np.full((ny, nx), -1, dtype=np.int8), {
        "description": "; ".join(f"{c} {REGIONS[c][0]}: {REGIONS[c][1]}" for c in codes),
        "flag_values": codes, "flag_meanings": " ".join(REGIONS[c][0] for c in codes)})
    data["computed"] = (dims, np.zeros((ny, nx), dtype=np.uint16), {
        "description": "0: not computed yet; k: computed by the k-th run on this store"})
    ds = xr.Dataset(data, coords=coords, attrs={
        "title": f"fall atlas of model {spec.model.name} over ({xa.name}, {ya.name})",
        "atlas": json.dumps(spec.config(), sort_keys=True), "runs": 0,
        "description": "python -m derive atlas: per cell the Hopf point, criticality, the "
        "Bautin torque limit, the fold of cycles and the fall delay (NaN where a quantity "
        "does not exist)"})
    chunk = (min(ny, 256), min(nx, 256))
    encoding = {name: {"chunks": chunk} for name in ds.data_vars}
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.tmp-"))
    try:
        store = tmp / path.name
        ds.to_zarr(str(store), mode="w-", encoding=encoding, consolidated=False)
        os.replace(store, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


class _Writer:
    """Writes finished cells into the store in batches (at most every ``every`` seconds)."""

    def __init__(self, path: Path, run: int, every: float = 0.5) -> None:
        import zarr

        self.group = zarr.open_group(str(path), mode="r+")
        self.run = run
        self.every = every
        self.pending: list[tuple[int, int, dict[str, float]]] = []
        self.last = time.monotonic()
        self.written = 0

    def add(self, cell: tuple[int, int, dict[str, float]]) -> None:
        self.pending.append(cell)
        if time.monotonic() - self.last >= self.every:
            self.flush()

    def flush(self) -> None:
        if not self.pending:
            return
        rows = np.array([c[0] for c in self.pending])
        cols = np.array([c[1] for c in self.pending])
        for name in (*VARIABLES, "region"):
            vals = np.array([c[2][name] for c in self.pending])
            self.group[name].set_coordinate_selection((rows, cols), vals)
        # last: a cell counts as written only once all its values are
        self.group["computed"].set_coordinate_selection(
            (rows, cols), np.full(rows.size, self.run, dtype=np.uint16))
        self.written += rows.size
        self.pending.clear()
        self.last = time.monotonic()


def pending_cells(path: Path) -> list[tuple[int, int]]:
    import zarr

    done = np.asarray(zarr.open_group(str(path), mode="r")["computed"][...])
    return [(int(i), int(j)) for i, j in zip(*np.nonzero(done == 0), strict=True)]


# -- the engine --------------------------------------------------------------------------

def _in_process(spec: AtlasSpec, cells: list[tuple[int, int]]
                ) -> Iterator[tuple[int, int, dict[str, float]]]:
    for i, j in cells:
        yield compute_cell(spec, i, j)


def _refused(scheduler: str) -> str | None:
    """Why a TCP scheduler address refuses connections at once (nothing listens there), or
    None: Dask's Client retries a refused connection until its timeout (5 s), so a wrong port
    would only be reported after it.  The address is read by Dask's own parser; any other
    outcome (a listener, a slow or filtered network, another scheme, no port) is left to the
    Client."""
    import socket

    from distributed.comm.addressing import parse_address, parse_host_port

    try:
        scheme, location = parse_address(scheduler)
        if scheme != "tcp":
            return None
        host, port = parse_host_port(location)
    except ValueError:
        return None
    try:
        with socket.create_connection((host, port), timeout=1.0):
            return None
    except ConnectionRefusedError as exc:
        return exc.strerror or "connection refused"
    except OSError:
        return None


def _connect(scheduler: str | None, workers: int | None):  # noqa: ANN202
    """(client, cluster or None): the cluster at ``scheduler``, else a LocalCluster of
    ``workers`` processes (default: the CPUs) with one thread each (the cells hold the GIL).
    A scheduler that cannot be reached is an :class:`AtlasError`."""
    import logging

    from distributed import Client, LocalCluster

    logging.getLogger("distributed").setLevel(logging.ERROR)
    if scheduler is not None:
        refused = _refused(scheduler)
        if refused is not None:
            raise AtlasError(f"--scheduler {scheduler}: cannot connect ({refused})")
        try:
            return Client(scheduler, timeout=5), None
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise AtlasError(f"--scheduler {scheduler}: cannot connect ({reason})") from None
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None, host="127.0.0.1",
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _distributed(spec: AtlasSpec, cells: list[tuple[int, int]], client, cluster  # noqa: ANN001
                 ) -> Iterator[tuple[int, int, dict[str, float]]]:
    """The cells as dask.distributed computes them (in the order they finish); closes the
    client (and the LocalCluster) at the end."""
    from distributed import as_completed

    try:
        spec_future = client.scatter(spec, broadcast=True)
        futures = [client.submit(compute_cell, spec_future, i, j, pure=False,
                                 key=f"atlas-cell-{i}-{j}-{os.getpid()}-{time.time_ns()}")
                   for i, j in cells]
        for fut in as_completed(futures):
            yield fut.result()
            fut.release()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


@dataclass(frozen=True)
class RunSummary:
    path: Path
    cells: int
    already: int
    computed: int
    seconds: float
    run: int


def run_atlas(spec: AtlasSpec, path: Path, *, scheduler: str | None = None,
              workers: int | None = None,
              progress: Callable[[Iterable, int], Iterable] | None = None) -> RunSummary:
    """Compute every cell of ``spec`` not yet in the store at ``path`` (created if missing)
    and write it there.  ``workers`` = 0 computes in this process (no dask)."""
    import zarr

    exists = check_output(path, spec)
    total = spec.shape[0] * spec.shape[1]
    cells = pending_cells(path) if exists else [
        (i, j) for i in range(spec.shape[0]) for j in range(spec.shape[1])]
    in_process = workers == 0 and scheduler is None
    # the engine first: a scheduler that cannot be reached leaves no store behind
    engine = _connect(scheduler, workers) if cells and not in_process else None
    try:
        if not exists:
            create_store(path, spec)
        group = zarr.open_group(str(path), mode="r+")
        run = int(group.attrs.get("runs", 0)) + 1
        group.attrs["runs"] = run
    except BaseException:
        if engine is not None:
            engine[0].close()
            if engine[1] is not None:
                engine[1].close()
        raise
    t0 = time.perf_counter()
    writer = _Writer(path, run)
    if cells:
        stream = (_in_process(spec, cells) if engine is None
                  else _distributed(spec, cells, *engine))
        if progress is not None:
            stream = progress(stream, len(cells))
        try:
            for cell in stream:
                writer.add(cell)
        finally:
            writer.flush()
    return RunSummary(path, total, total - len(cells), writer.written,
                      time.perf_counter() - t0, run)


def open_atlas(path: str | os.PathLike):  # noqa: ANN201 - xarray.Dataset
    """The atlas as an xarray Dataset (lazily read)."""
    import xarray as xr

    return xr.open_zarr(str(path), consolidated=False)


# -- the figure --------------------------------------------------------------------------

_TEX_NAMES = {"kf": "$k_f$", "alpha": "$\\alpha$"}
_TEX_UNITS = {"s^-2": "s$^{-2}$", "s^-1": "s$^{-1}$", "kg^-1 m^-2": "kg$^{-1}$m$^{-2}$"}

#: the panels of the figure: variable, scale, label
PANELS = (("region", 1.0, "region"), ("tau_c", 1e3, "$\\tau_c$ (ms)"),
          ("fall_window", 1e3, "fall window $\\tau_{fall} - \\tau_c$ (ms)"),
          ("tau_fall", 1e3, "fall $\\tau_{fall}$ (ms)"),
          ("tau_sway_unstable", 1e3, "sway unstable from (ms)"),
          ("tau_fold", 1e3, "fold of cycles $\\tau_{fold}$ (ms)"),
          ("re_delta", 1.0, "Re $\\Delta$"), ("alpha_bautin", 1.0, "$\\alpha_B$ (Nm)"))


def _edges(v: np.ndarray) -> tuple[float, float]:
    """The outer cell edges of a coordinate (as pcolormesh's shading="auto" draws them)."""
    if v.size == 1:
        return float(v[0]) - 0.5, float(v[0]) + 0.5
    return float(v[0] - (v[1] - v[0]) / 2), float(v[-1] + (v[-1] - v[-2]) / 2)


def atlas_png(path: str | os.PathLike, out: Path) -> None:
    """One figure of an atlas store: a map of each variable (region, tau_c, fall window,
    tau_fall, tau_sway_unstable, tau_fold, Re Delta, alpha_B)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap

    from derive.figures import RC

    ds = open_atlas(path).load()
    cfg = json.loads(ds.attrs["atlas"])
    xname, yname = cfg["x"]["name"], cfg["y"]["name"]
    x, y = ds[xname].values, ds[yname].values

    def label(name: str) -> str:
        return f"{_TEX_NAMES.get(name, name)} ({_TEX_UNITS.get(AXES[name][0], AXES[name][0])})"

    codes = sorted(REGIONS)
    colors = ["#dddddd", "#b9d7ea", "#7fbf7b", "#f1a340", "#d7301f", "#555555"]
    with plt.rc_context(RC):
        fig, axes = plt.subplots(2, 4, figsize=(16, 6.4), layout="constrained")
        for ax, (name, scale, text) in zip(axes.ravel(), PANELS, strict=True):
            vals = ds[name].values.astype(float)
            if name == "region":
                cmap = ListedColormap(colors)
                norm = BoundaryNorm([c - 0.5 for c in codes] + [codes[-1] + 0.5], cmap.N)
                m = ax.pcolormesh(x, y, vals, cmap=cmap, norm=norm, shading="auto")
                bar = fig.colorbar(m, ax=ax, ticks=codes)
                bar.ax.set_yticklabels([REGIONS[c][0] for c in codes])
            elif not np.any(np.isfinite(vals)):
                ax.set_xlim(*_edges(x))
                ax.set_ylim(*_edges(y))
                ax.text(0.5, 0.5, "does not exist here", transform=ax.transAxes,
                        ha="center", va="center", color="#777777")
            else:
                shown = np.where(np.isfinite(vals), vals * scale, np.nan)
                m = ax.pcolormesh(x, y, shown, cmap="viridis", shading="auto")
                fig.colorbar(m, ax=ax)
            ax.set_title(text)
            ax.set_xlabel(label(xname))
            ax.set_ylabel(label(yname))
        fixed = ", ".join(f"{k}={v:g}" for k, v in cfg["params"].items()
                          if k not in (xname, yname))
        fig.suptitle(f"fall atlas, model {cfg['model']} ({fixed}); blank: does not exist")
        fig.savefig(out, format="png", dpi=100, metadata={"Software": None})
        plt.close(fig)
