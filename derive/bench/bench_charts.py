"""Benchmark: a 500 x 500 (P, D) chart with unstable-root counts (issue 5 goal: < 1 s through
the generated C; this measures the vectorised numpy path)."""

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
    return 0


if __name__ == "__main__":
    sys.exit(main())
