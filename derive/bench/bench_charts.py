"""Benchmark: a 500 x 500 (P, D) chart with unstable-root counts (issue 5 goal: < 1 s through
the generated C), through the vectorised numpy path and through the generated C."""

from __future__ import annotations

import sys
import time

import numpy as np


def main() -> int:
    from derive.analysis import unstable_root_counts

    P, D = np.meshgrid(np.linspace(0, 40, 500), np.linspace(0, 15, 500))
    unstable_root_counts(0.1, P=P, D=D)  # warm-up (lambdify, caches)
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        unstable_root_counts(0.1, P=P, D=D)
        best = min(best, time.perf_counter() - t0)
    print(f"500 x 500 (P, D) chart, unstable-root counts, vectorised numpy: {best:.2f} s "
          "(best of 3)")

    from derive.codegen.loader import load
    from derive.parameters import POINT_M

    lib = load()
    base = np.array([POINT_M.kt, POINT_M.mg, POINT_M.l, POINT_M.JA, POINT_M.kf, POINT_M.F,
                     0.0, 0.0, POINT_M.alpha])
    best_c = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        arr = np.tile(base, (P.size, 1))
        arr[:, 6], arr[:, 7] = P.ravel(), D.ravel()
        lib.unstable_root_counts(arr, 0.1)
        best_c = min(best_c, time.perf_counter() - t0)
    print(f"500 x 500 (P, D) chart through the generated C (one call): {best_c:.2f} s "
          "(best of 3; goal < 1 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
