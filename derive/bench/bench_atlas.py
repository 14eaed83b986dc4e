"""Benchmark of the fall atlas (issue 13 item 6): ``python -m derive.bench.bench_atlas``.

* the (P, D) fall-window map at the paper's parameters, 40 x 4 cells (P = 5 ... 40 s^-2,
  D = 1, 3, 5, 7 s^-1), in this process (no Dask) and on a LocalCluster of 1 and of 2 worker
  processes: wall time, cells per second per core, and the scaling from 1 to 2 workers
  (cluster start-up included in the wall time, and shown apart);
* what the atlas's end at a period of 20 s costs in accuracy: tau_fall and tau_fold of a few
  cells against ``continue``'s default end at 30 s (both on ``continue``'s 40 x 4 mesh), and
  what the coarser 20 x 4 mesh (the atlas's before 2026-12-24) would cost and save there.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
import sys
import tempfile
import time
from pathlib import Path

from derive.atlas import AtlasSpec, Axis, Numerics, compute_cell, run_atlas
from derive.models import load
from derive.parameters import POINT_M

X = Axis("P", 5.0, 40.0, 40)
Y = Axis("D", 1.0, 7.0, 4)


ATLAS_MESH = Numerics()


def _spec(numerics: Numerics = ATLAS_MESH, x: Axis = X, y: Axis = Y, **params: float
          ) -> AtlasSpec:
    return AtlasSpec(model=load("paper"), params=POINT_M.replace(**params).as_dict(),
                     accel=0.0, tau_max=1.0, x=x, y=y, numerics=numerics)


def _timed_run(workers: int) -> tuple[float, float]:
    """(wall time of the whole run, wall time of a LocalCluster's start and stop alone)."""
    tmp = Path(tempfile.mkdtemp(prefix="bench-atlas-"))
    try:
        t0 = time.perf_counter()
        run_atlas(_spec(), tmp / "a.zarr", workers=workers)
        wall = time.perf_counter() - t0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    overhead = 0.0
    if workers:
        import logging

        from distributed import Client, LocalCluster

        t0 = time.perf_counter()
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=None, host="127.0.0.1",
                          silence_logs=logging.ERROR) as cluster, Client(cluster):
            pass
        overhead = time.perf_counter() - t0
    return wall, overhead


def _accuracy() -> None:
    default = dataclasses.replace(ATLAS_MESH, period_max=30.0)
    # the atlas's mesh before 2026-12-24: 20 x 4, a branch that stopped short again on 40
    coarse = dataclasses.replace(ATLAS_MESH, intervals=20, retry_intervals=40)
    cells = [("point M", {}, 10.0, 3.0), ("P=5, D=1", {}, 5.0, 1.0),
             ("P=40, D=7", {}, 40.0, 7.0), ("P=20, D=5", {}, 20.0, 5.0),
             # a cell of the map where the 20 x 4 branch crawls near the saddles to max_points
             ("P=15.77, D=5", {}, float(X.values[12]), 5.0),
             ("alpha=2500 Nm (fold)", {"alpha": 2500.0}, 10.0, 3.0)]
    print(f"accuracy of the atlas's cells ({ATLAS_MESH.intervals} x {ATLAS_MESH.degree}, period "
          f"{ATLAS_MESH.period_max:g} s) against the end at a period of 30 s, and of a coarser "
          f"{coarse.intervals} x {coarse.degree} mesh:")
    for label, params, p, d in cells:
        out = []
        for numerics in (ATLAS_MESH, default, coarse):
            spec = _spec(numerics, Axis("P", p, p, 1), Axis("D", d, d, 1), **params)
            t0 = time.perf_counter()
            _, _, cell = compute_cell(spec, 0, 0)
            out.append((cell, time.perf_counter() - t0))
        (a, ta), (b, tb), (c, tc) = out

        def diff(name: str, a: dict = a, b: dict = b, c: dict = c) -> str:
            if math.isnan(a[name]) and math.isnan(b[name]) and math.isnan(c[name]):
                return f"{name} none"
            return (f"{name} {b[name]:.9f} s, atlas {a[name] - b[name]:+.1e} s, "
                    f"{coarse.intervals} x {coarse.degree} {c[name] - b[name]:+.1e} s")

        print(f"  {label:22s} {diff('tau_fall')}; {diff('tau_fold')}  (cell {ta:.3f} s; "
              f"30 s end {tb:.3f} s; {coarse.intervals} x {coarse.degree} {tc:.3f} s)")


def main() -> int:
    cells = X.count * Y.count
    print(f"(P, D) fall-window map at the paper's parameters, {X.count} x {Y.count} = {cells} "
          f"cells (P {X.start:g}..{X.stop:g}, D {Y.start:g}..{Y.stop:g}):")
    compute_cell(_spec(), 0, 0)  # warm-up: the C library and the CasADi functions
    results = {}
    for workers in (0, 1, 2):
        wall, overhead = _timed_run(workers)
        results[workers] = wall
        cores = max(workers, 1)
        where = "in this process (no Dask)" if workers == 0 else f"LocalCluster, {workers} " \
            f"worker{'s' if workers > 1 else ''}"
        extra = f"; cluster start + stop alone {overhead:.2f} s" if workers else ""
        print(f"  {where:30s} {wall:7.2f} s  {cells / wall / cores:6.2f} cells/s/core{extra}")
    print(f"  1 -> 2 workers: wall time x{results[2] / results[1]:.2f} (speed-up "
          f"{results[1] / results[2]:.2f}, ideal 2 on 2 idle cores)")
    _accuracy()
    return 0


if __name__ == "__main__":
    sys.exit(main())
