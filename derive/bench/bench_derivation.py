"""Benchmark: the derivation cold (fresh interpreter, no cache) and one ``analyze`` call.

Goal: the paper's derivation <= 30 s cold on the 2-core machine; analyze does no SymPy work
per call.  Run with ``make bench``.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

COLD = ("from derive.models import load; from derive.models.derivation import quantities; "
        "quantities(load('paper'))")


def main() -> int:
    env = {**os.environ, "DERIVE_NO_CACHE": "1"}
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", COLD], check=True, env=env)
    cold = time.perf_counter() - t0
    print(f"derivation of the paper's description, cold (fresh interpreter): {cold:.1f} s "
          "(goal <= 30 s)")

    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "from derive.paper.comparison import compare_all; "
                    "compare_all()"], check=True)
    print(f"derived-vs-printed comparison of every printed formula (the audit), cold: "
          f"{time.perf_counter() - t0:.1f} s")

    from derive.analysis import analyze
    from derive.parameters import POINT_M, TABLE_2_KF

    analyze(POINT_M)  # warm the caches
    n = 200
    t0 = time.perf_counter()
    for i in range(n):
        analyze(POINT_M.replace(kf=TABLE_2_KF[i % len(TABLE_2_KF)]))
    per = (time.perf_counter() - t0) / n
    print(f"analyze(params) per call, warm (python backend): {per * 1e3:.3f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
