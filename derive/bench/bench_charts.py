"""Benchmark: a 500 x 500 (P, D) chart with unstable-root counts (issue 5 goal: < 1 s through
the generated C), through the vectorised numpy path and through the generated C."""

from __future__ import annotations

import sys
import time


def main() -> int:
    from derive.charts import pd_chart
    from derive.parameters import POINT_M

    for backend, label in (("python", "vectorised numpy"), ("c", "the generated C")):
        pd_chart(POINT_M, 0.1, resolution=500, backend=backend)  # warm-up (lambdify, build)
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            pd_chart(POINT_M, 0.1, resolution=500, backend=backend)
            best = min(best, time.perf_counter() - t0)
        print(f"500 x 500 (P, D) chart with unstable-root counts through {label}: "
              f"{best:.2f} s (best of 3; goal < 1 s through the C)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
