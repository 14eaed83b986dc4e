"""Benchmark: the full derivation cold (fresh interpreter) and one ``analyze`` call.

Goal (issue 2): full derivation <= 30 s cold on the 2-core machine; analyze does no SymPy work
per call.  Run with ``make bench``.
"""

from __future__ import annotations

import subprocess
import sys
import time

COLD = (
    "from derive.expressions import quantities; from derive.comparison import compare_all; "
    "from derive.analysis import evaluators; quantities(); evaluators()"
)


def main() -> int:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", COLD], check=True)
    cold = time.perf_counter() - t0
    print(f"full derivation + lambdify, cold (fresh interpreter): {cold:.1f} s (goal <= 30 s)")

    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "from derive.comparison import compare_all; "
                    "compare_all()"], check=True)
    print(f"derived-vs-printed comparison of every printed formula, cold: "
          f"{time.perf_counter() - t0:.1f} s")

    from derive.analysis import analyze
    from derive.parameters import POINT_M, TABLE_2_KF

    analyze(POINT_M)  # warm the caches
    n = 200
    t0 = time.perf_counter()
    for i in range(n):
        analyze(POINT_M.replace(kf=TABLE_2_KF[i % len(TABLE_2_KF)]))
    per = (time.perf_counter() - t0) / n
    print(f"analyze(params) per call, warm: {per * 1e3:.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
