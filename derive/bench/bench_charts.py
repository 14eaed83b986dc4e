"""Benchmark: a 500 x 500 (P, D) chart with unstable-root counts through the generated C of
every shipped model with position and velocity feedback (goal: < 1 s)."""

from __future__ import annotations

import sys
import time


def main() -> int:
    from derive.charts import pd_chart
    from derive.models import load, shipped_models
    from derive.parameters import POINT_M

    for name in shipped_models():
        desc = load(name)
        accel = desc.default_values().get("A", 0.0)
        pd_chart(POINT_M, 0.1, resolution=20, model=desc, accel=accel)  # warm-up: build
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            pd_chart(POINT_M, 0.1, resolution=500, model=desc, accel=accel)
            best = min(best, time.perf_counter() - t0)
        print(f"{name:20s} 500 x 500 (P, D) chart with unstable-root counts through the "
              f"generated C: {best:.2f} s (best of 3; goal < 1 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
