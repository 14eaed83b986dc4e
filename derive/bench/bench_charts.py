"""Benchmark: a 500 x 500 (P, D) chart with unstable-root counts through the generated C of
every shipped model with position and velocity feedback (goal: < 1 s), on one thread and on
every CPU (derive.charts.unstable_root_counts slices the grid, one batch call per thread)."""

from __future__ import annotations

import sys
import time


def main() -> int:
    from derive import charts
    from derive.codegen.cli import default_jobs
    from derive.models import load, shipped_models
    from derive.parameters import POINT_M

    cores = default_jobs()
    for name in shipped_models():
        desc = load(name)
        accel = desc.default_values().get("A", 0.0)
        charts.pd_chart(POINT_M, 0.1, resolution=20, model=desc, accel=accel)  # warm-up: build
        best = {1: float("inf"), cores: float("inf")}
        for _ in range(3):
            for threads in best:  # interleaved
                t0 = time.perf_counter()
                charts.pd_chart(POINT_M, 0.1, resolution=500, model=desc, accel=accel,
                                threads=threads)
                best[threads] = min(best[threads], time.perf_counter() - t0)
        print(f"{name:20s} 500 x 500 (P, D) chart with unstable-root counts through the "
              f"generated C: {best[1]:.2f} s on 1 thread, {best[cores]:.2f} s on {cores} "
              f"(best of 3; goal < 1 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
