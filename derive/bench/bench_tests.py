"""Benchmark of the test suite (issue 12, goal 5): ``python -m derive.bench.bench_tests``.

Times ``make test`` as the Makefile runs it (``pytest -n <CPUs> --dist loadfile -m "not
slow"``, in this repository, the installed tree) and, with ``--slow``, ``make test-slow``
(the long reference runs marked ``slow``, which CI runs as well).  Goal: ``make test`` <= 3
min on the 2-core machine.  Prints the wall time, the CPU time of every process of the run
(the steadier figure on a shared machine: the wall time can be no less than the CPU time over
the workers) and the test counts pytest reported.  A failing test suite is reported as such,
with no time.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import time
from pathlib import Path

from derive.bench import children_cpu

ROOT = Path(__file__).resolve().parents[2]
#: issue 12, goal 5: make test on the 2-core machine
GOAL_S = 180.0


def run(marker: str, jobs: int) -> tuple[float, float, str, int]:
    """(wall s, CPU s, pytest's summary line, exit status) of the tests selected by
    ``-m marker`` on ``jobs`` workers."""
    cmd = [sys.executable, "-m", "pytest", "-n", str(jobs), "--dist", "loadfile", "-m", marker,
           "-p", "no:cacheprovider"]
    cpu0, t0 = children_cpu(), time.perf_counter()
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    wall, cpu = time.perf_counter() - t0, children_cpu() - cpu0
    lines = [ln for ln in res.stdout.splitlines() if re.search(r"\d+ (passed|failed)", ln)]
    return wall, cpu, (lines[-1].strip("= ") if lines else res.stdout[-300:]), res.returncode


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.bench.bench_tests")
    ap.add_argument("--jobs", type=int, default=len(os.sched_getaffinity(0)),
                    help="pytest-xdist workers (default: the CPUs this process may use, as "
                         "make test's nproc)")
    ap.add_argument("--slow", action="store_true", help="also time make test-slow")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        print("error: --jobs must be at least 1", file=sys.stderr)
        return 2
    runs = [("make test", "not slow")] + ([("make test-slow", "slow")] if args.slow else [])
    failed = False
    for name, marker in runs:
        wall, cpu, summary, code = run(marker, args.jobs)
        if code != 0:
            print(f"{name}: FAILED (exit {code}): {summary}")
            failed = True
            continue
        goal = (f"  (goal <= {GOAL_S:.0f} s: {'met' if wall <= GOAL_S else 'NOT met'})"
                if marker == "not slow" else "")
        print(f"{name} on {args.jobs} workers: {wall:.1f} s wall, {cpu:.1f} s CPU; "
              f"{summary}{goal}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
