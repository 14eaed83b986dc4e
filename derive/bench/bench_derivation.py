"""Benchmark: ``make derive`` from cold, the derivation cold (fresh interpreter, no cache) and
one ``analyze`` call.

Goals: ``make derive`` from cold (every shipped model derived and rendered with an empty
cache, then ``analyze``) <= 30 s on the 2-core machine; the paper's derivation <= 30 s cold;
analyze does no SymPy work per call.  Run with ``make bench``;
``python -m derive.bench.bench_derivation --before REV [--repeat N]`` also times the tree at
git revision REV (its ``derive/`` extracted with ``git archive``), interleaved with this one.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from derive.bench import children_cpu

COLD = ("from derive.models import load; from derive.models.derivation import quantities; "
        "quantities(load('paper'))")
#: ``make derive`` from cold before issue 12 (the tree at 9cf6e71), measured on this machine
BEFORE = ("9cf6e71", 118.7)
GOAL = 30.0
#: the repository (the trees of --before come from its git history)
ROOT = Path(__file__).resolve().parents[2]


def cold_make_derive(pythonpath: Path | None = None, ground_types: str | None = None
                     ) -> tuple[float, float]:
    """(wall, CPU) seconds of ``python -m derive derive`` (into a temporary folder, not
    generated/) and ``python -m derive analyze`` with an empty cache, the two commands of
    ``make derive``; ``pythonpath``: the tree to import ``derive`` from (default: this one);
    ``ground_types``: SymPy's SYMPY_GROUND_TYPES (default: SymPy's choice).  The CPU seconds
    (every process, workers included) say how much of the wall time a shared machine took
    away."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "HOPF_BALANCE_CACHE": str(Path(tmp) / "cache")}
        env.pop("DERIVE_NO_CACHE", None)
        if pythonpath is not None:
            env["PYTHONPATH"] = str(pythonpath)
        if ground_types is not None:
            env["SYMPY_GROUND_TYPES"] = ground_types
        out = Path(tmp) / "generated"
        out.mkdir()
        t0, c0 = time.perf_counter(), children_cpu()
        for command in (["derive", "--output", str(out)], ["analyze"]):
            subprocess.run([sys.executable, "-m", "derive", *command], check=True, env=env,
                           cwd=tmp, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return time.perf_counter() - t0, children_cpu() - c0


def _ground_types_at(revision: str) -> str | None:
    """"python" for a revision that did not depend on python-flint (SymPy's own integers then,
    as in that tree's environment: with python-flint installed SymPy uses FLINT's)."""
    pyproject = subprocess.run(["git", "-C", str(ROOT), "show", f"{revision}:pyproject.toml"],
                               check=True, capture_output=True, text=True).stdout
    return None if "python-flint" in pyproject else "python"


def _tree_at(revision: str, into: Path) -> Path:
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", revision, "derive"],
                             check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derive.bench.bench_derivation")
    parser.add_argument("--before", metavar="REV", default=None,
                        help="also time make derive from cold on the tree at git revision REV")
    parser.add_argument("--repeat", type=int, default=1, metavar="N",
                        help="time make derive from cold N times (interleaved with --before)")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        before_tree = _tree_at(args.before, Path(tmp)) if args.before else None
        before_types = _ground_types_at(args.before) if args.before else None
        now, before = [], []
        for _ in range(args.repeat):
            if before_tree is not None:
                before.append(cold_make_derive(before_tree, before_types))
            now.append(cold_make_derive())
    best = min(t for t, _ in now)
    print(f"make derive from cold (every shipped model, empty cache, then analyze): {best:.1f} s "
          f"(goal <= {GOAL:.0f} s: {'met' if best <= GOAL else 'NOT met'}); runs "
          + ", ".join(f"{t:.1f} s (CPU {c:.1f} s)" for t, c in now))
    if before:
        print(f"  before ({args.before}), interleaved in this run: "
              f"{min(t for t, _ in before):.1f} s; runs "
              + ", ".join(f"{t:.1f} s (CPU {c:.1f} s)" for t, c in before))
    else:
        print(f"  before ({BEFORE[0]}, stored, measured on this machine): {BEFORE[1]:.1f} s "
              "(--before REV measures it in this run)")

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
