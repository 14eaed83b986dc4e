"""Benchmark of the numerical continuation (issue 4): ``python -m derive.bench.bench_continuation``.

Times, for point M at the DDE-BIFTOOL resolution (40 intervals x degree 4):
  * the Hopf point (spectral scan + Newton on (8)), goal <= 0.1 s;
  * the periodic-orbit branch from tau_c to the period blow-up, with Floquet multipliers of
    every point, goal <= 3 s for the 75-point branch DDE-BIFTOOL took 67 s for.
The one-off construction of the CasADi functions is timed separately (it is shared by
everything and is not part of either computation).  Then the same two timings for every
shipped model description (its generated CasADi right-hand side).
"""

from __future__ import annotations

import time

from derive.numeric.collocation import CollocationOptions
from derive.numeric.continuation import ContinuationOptions, continue_branch
from derive.numeric.linear import hopf_point
from derive.numeric.rhs import model_functions
from derive.parameters import POINT_M

#: DDE-BIFTOOL on Octave, same machine kind (derive/paper/reference/ddebiftool_point_M.json)
DDEBIFTOOL_BRANCH_S = 67.1141
DDEBIFTOOL_HOPF_S = 3.16398
DDEBIFTOOL_POINTS = 75


def _best_of(repeats: int, fn):  # noqa: ANN001, ANN202
    best, out = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main() -> int:
    t0 = time.perf_counter()
    model = model_functions("paper", POINT_M)
    t_setup = time.perf_counter() - t0
    hopf_point(model)  # warm-up (caches the CasADi linearisation)
    t_hopf, hopf = _best_of(5, lambda: hopf_point(model))
    options = ContinuationOptions(collocation=CollocationOptions(intervals=40, degree=4))
    continue_branch(model, options, hopf=hopf)  # warm-up (CasADi maps)
    t_branch, branch = _best_of(3, lambda: continue_branch(model, options, hopf=hopf))
    n = len(branch.points)
    per_point = t_branch / n
    print("point M, 40 intervals x degree 4")
    print(f"  CasADi functions (generated, once):{t_setup:8.3f} s")
    print(f"  Hopf point:                         {t_hopf * 1e3:8.2f} ms  "
          f"(goal <= 100 ms; DDE-BIFTOOL {DDEBIFTOOL_HOPF_S:.2f} s)  "
          f"tau_c={hopf.tau_c:.12f} s omega_c={hopf.omega_c:.12f} rad/s")
    print(f"  branch to the period blow-up:       {t_branch:8.3f} s  "
          f"({n} points, {per_point * 1e3:.1f} ms/point incl. Floquet; "
          f"75-point equivalent {per_point * DDEBIFTOOL_POINTS:.3f} s; goal <= 3 s; "
          f"DDE-BIFTOOL {DDEBIFTOOL_BRANCH_S:.1f} s)")
    print(f"  end: {branch.end.reason}, period passes {options.period_max:g} s at "
          f"tau={branch.end.tau_blowup}, saddles phi*=+-{branch.end.saddles}")
    print(f"  speed-up vs DDE-BIFTOOL: branch x{DDEBIFTOOL_BRANCH_S / (per_point * 75):.0f}, "
          f"Hopf x{DDEBIFTOOL_HOPF_S / t_hopf:.0f}")
    _models(options)
    return 0


def _models(options: ContinuationOptions) -> None:
    from derive.models import shipped_models

    print("shipped model descriptions at point M (generated CasADi rhs), 40 x 4:")
    for name in shipped_models():
        model = model_functions(name)
        hopf_point(model)
        t_hopf, hopf = _best_of(3, lambda m=model: hopf_point(m))
        t_branch, branch = _best_of(1, lambda m=model, h=hopf: continue_branch(m, options,
                                                                               hopf=h))
        far = max(p.period for p in branch.points)
        print(f"  {name:20s} Hopf {t_hopf * 1e3:6.2f} ms (tau_c={hopf.tau_c:.9f} s)  branch "
              f"{t_branch:6.2f} s, {len(branch.points)} points, longest period {far:5.1f} s, "
              f"end: {branch.end.reason}")


if __name__ == "__main__":
    raise SystemExit(main())
