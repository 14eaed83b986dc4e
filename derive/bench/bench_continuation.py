"""Benchmark of the numerical continuation (issues 4 and 12):
``python -m derive.bench.bench_continuation``.

Each figure is printed with its goal and its ratio to DDE-BIFTOOL (run on Octave in the same
benchmark when ``octave`` and a DDE-BIFTOOL script are there -- this repository ships none --
else the timings stored with the reference data, derive/paper/reference/ddebiftool_point_M.json):

  * the Hopf point of point M (spectral scan + Newton on (8)), goal <= 0.1 s;
  * the branch of point M at 40 intervals x degree 4 from tau_c to the period blow-up with the
    Floquet multipliers of every point, in-process, goal <= 0.25 s (>= 250x DDE-BIFTOOL);
  * the same through the command line, ``python -m derive continue`` in a fresh interpreter
    (start-up, imports and the one-off CasADi construction included), goal >= 100x
    DDE-BIFTOOL;
  * the subcritical branch at alpha = 2500 Nm: points to its fold of cycles, goal <= 150
    (DDE-BIFTOOL: 46), and the fold's tau against DDE-BIFTOOL's 0.104429 s, goal 1e-4 s.

Times are the best of several runs (the machine may be shared).  The one-off construction of
the CasADi functions is timed separately in-process.  Then the Hopf point and branch of every
shipped model description.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time

# one OpenBLAS thread unless set, as the command line runs (derive/__main__.py), before NumPy
# loads: the in-process figures are then those of the command line's configuration
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from derive.bench import children_cpu  # noqa: E402
from derive.numeric.collocation import CollocationOptions  # noqa: E402
from derive.numeric.continuation import ContinuationOptions, continue_branch  # noqa: E402
from derive.numeric.linear import hopf_point  # noqa: E402
from derive.numeric.rhs import model_functions  # noqa: E402
from derive.parameters import POINT_M  # noqa: E402

#: DDE-BIFTOOL on Octave, same machine kind (derive/paper/reference/ddebiftool_point_M.json)
DDEBIFTOOL_BRANCH_S = 67.1141
DDEBIFTOOL_HOPF_S = 3.16398
DDEBIFTOOL_POINTS = 75
#: DDE-BIFTOOL at alpha = 2500 Nm, same mesh (issue 12): the fold of cycles after 46 points
DDEBIFTOOL_FOLD_TAU = 0.104429
DDEBIFTOOL_FOLD_POINTS = 46

GOAL_HOPF_S = 0.1
GOAL_BRANCH_S = 0.25
GOAL_CLI_RATIO = 100.0
GOAL_FOLD_POINTS = 150
GOAL_FOLD_TAU = 1e-4


def _best_of(repeats: int, fn):  # noqa: ANN001, ANN202
    best, out = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def _met(ok: bool) -> str:
    return "met" if ok else "NOT met"


def _cli_seconds(repeats: int = 5, bytecode: bool = True) -> tuple[float, float]:
    """Best wall time and best CPU time (user + system of the child) of ``python -m derive
    continue`` (default: point M, 40 x 4); the CPU time is the steadier figure on a shared
    machine.  ``bytecode``: as Python runs by default, the compiled modules cached
    (PYTHONDONTWRITEBYTECODE removed from the environment; a first run, not timed, writes
    them); else with this process's environment as it is."""
    env = dict(os.environ)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
    if bytecode:
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        subprocess.run([sys.executable, "-m", "derive", "continue"], check=True, env=env,
                       stdout=subprocess.DEVNULL)
    best, best_cpu = float("inf"), float("inf")
    for _ in range(repeats):
        cpu0 = children_cpu()
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "derive", "continue"], check=True, env=env,
                       stdout=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - t0)
        best_cpu = min(best_cpu, children_cpu() - cpu0)
    return best, best_cpu


def _ddebiftool_branch_seconds() -> tuple[float, str]:
    """DDE-BIFTOOL's time for the branch: stored (no DDE-BIFTOOL script ships here)."""
    if shutil.which("octave") is None:
        return DDEBIFTOOL_BRANCH_S, "stored (no octave on this machine)"
    return DDEBIFTOOL_BRANCH_S, "stored (octave found, but no DDE-BIFTOOL script ships here)"


def main() -> int:
    t0 = time.perf_counter()
    model = model_functions("paper", POINT_M)
    t_setup = time.perf_counter() - t0
    hopf_point(model)  # warm-up (caches the CasADi linearisation)
    t_hopf, hopf = _best_of(5, lambda: hopf_point(model))
    options = ContinuationOptions(collocation=CollocationOptions(intervals=40, degree=4))
    continue_branch(model, options, hopf=hopf)  # warm-up (CasADi maps)
    t_branch, branch = _best_of(5, lambda: continue_branch(model, options, hopf=hopf))
    ref_s, ref_how = _ddebiftool_branch_seconds()
    n = len(branch.points)
    print("point M, 40 intervals x degree 4 "
          f"(DDE-BIFTOOL: {ref_s:.1f} s for its {DDEBIFTOOL_POINTS} points, {ref_how}; "
          f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']})")
    print(f"  CasADi functions (generated, once):  {t_setup:8.3f} s")
    print(f"  Hopf point:                          {t_hopf * 1e3:8.2f} ms  goal <= "
          f"{GOAL_HOPF_S * 1e3:.0f} ms {_met(t_hopf <= GOAL_HOPF_S)}; DDE-BIFTOOL "
          f"{DDEBIFTOOL_HOPF_S:.2f} s: x{DDEBIFTOOL_HOPF_S / t_hopf:.0f}  "
          f"(tau_c={hopf.tau_c:.12f} s, omega_c={hopf.omega_c:.12f} rad/s)")
    print(f"  branch to the period blow-up:        {t_branch:8.3f} s  goal <= {GOAL_BRANCH_S} s "
          f"{_met(t_branch <= GOAL_BRANCH_S)}; DDE-BIFTOOL x{ref_s / t_branch:.0f} (goal "
          f"x{ref_s / GOAL_BRANCH_S:.0f})  [{n} points with Floquet multipliers, "
          f"{t_branch / n * 1e3:.2f} ms/point]")
    print(f"    end: {branch.end.reason}, period passes {options.period_max:g} s at "
          f"tau={branch.end.tau_blowup:.9f} s, saddles phi*=+-{branch.end.saddles[0]:.10f} rad")
    t_cli, cpu_cli = _cli_seconds()
    print(f"  command line `python -m derive continue`: {t_cli:6.3f} s  goal DDE-BIFTOOL "
          f"x{GOAL_CLI_RATIO:.0f} (<= {ref_s / GOAL_CLI_RATIO:.3f} s) "
          f"{_met(ref_s / t_cli >= GOAL_CLI_RATIO)}; DDE-BIFTOOL x{ref_s / t_cli:.0f}  "
          "[fresh interpreter: start-up, imports, CasADi construction, Hopf point, branch]")
    print(f"    CPU time of that process (best): {cpu_cli:6.3f} s (x{ref_s / cpu_cli:.0f}); "
          "bytecode cached, as Python runs by default")
    if os.environ.get("PYTHONDONTWRITEBYTECODE"):
        t_nb, cpu_nb = _cli_seconds(bytecode=False)
        print(f"    with PYTHONDONTWRITEBYTECODE, set here (a module without a cached .pyc is "
              f"compiled on every start): {t_nb:6.3f} s wall, {cpu_nb:6.3f} s CPU "
              f"(x{ref_s / t_nb:.0f})")
    _fold()
    _models(options)
    return 0


def _fold() -> None:
    model = model_functions("paper", POINT_M.replace(alpha=2500.0))
    hopf = hopf_point(model)
    options = ContinuationOptions(max_points=60)
    continue_branch(model, options, hopf=hopf)
    t, branch = _best_of(3, lambda: continue_branch(model, options, hopf=hopf))
    print("alpha = 2500 Nm (subcritical Hopf), 40 x 4:")
    if not branch.folds:
        print(f"  no fold of cycles in {len(branch.points)} points: goal NOT met")
        return
    f = branch.folds[0]
    dtau = abs(f.tau - DDEBIFTOOL_FOLD_TAU)
    print(f"  fold of cycles at point {f.index}: goal <= {GOAL_FOLD_POINTS} "
          f"{_met(f.index <= GOAL_FOLD_POINTS)} (DDE-BIFTOOL {DDEBIFTOOL_FOLD_POINTS}); "
          f"tau={f.tau:.9f} s, |tau - DDE-BIFTOOL| = {dtau:.1e} s: goal <= {GOAL_FOLD_TAU:g} "
          f"{_met(dtau <= GOAL_FOLD_TAU)}; amplitude {f.amplitude:.5f} rad, period "
          f"{f.period:.5f} s; critical Floquet multiplier {f.multiplier_before.real:.6f} -> "
          f"{f.multiplier_after.real:.6f}")
    print(f"  {len(branch.points)} points (past the fold to tau={branch.points[-1].tau:.6f} s) "
          f"in {t:.3f} s")


def _models(options: ContinuationOptions) -> None:
    from derive.models import shipped_models

    print("shipped model descriptions at point M (generated CasADi rhs), 40 x 4:")
    for name in shipped_models():
        model = model_functions(name)
        hopf_point(model)
        t_hopf, hopf = _best_of(3, lambda m=model: hopf_point(m))
        continue_branch(model, options, hopf=hopf)
        t_branch, branch = _best_of(2, lambda m=model, h=hopf: continue_branch(m, options,
                                                                               hopf=h))
        far = max(p.period for p in branch.points)
        print(f"  {name:20s} Hopf {t_hopf * 1e3:6.2f} ms (tau_c={hopf.tau_c:.9f} s)  branch "
              f"{t_branch:6.3f} s, {len(branch.points)} points, longest period {far:5.1f} s, "
              f"end: {branch.end.reason}")


if __name__ == "__main__":
    raise SystemExit(main())
