"""Benchmark of the generated C: ``python -m derive.bench.bench_codegen``.

ns per point for "tau_c + gamma + Delta" (the first loss of stability with its Hopf
coefficients, both routes) over random physical parameter points near the paper's point M:
  * the generated C of a model (<name>_hopf_point over a batch, one call through ctypes, one
    core: the runtime's root isolation and crossing walk on the generated closed forms);
  * per-point Python (derive.analysis.analyze, the python backend of ``analyze``).
Goal (issue 12, goal 3): <= 200 ns per point in C.  Then where the C's time goes, over the
same points (derive/bench/hopf_point_parts.c, compiled with the model's generated C): the
roots of the frequency polynomial, the zero-delay count, and the floor, what no root finder
removes (the parameter check, the generated bodies, one atan2 per crossing frequency).
Prints a table (``--json`` for JSON).
"""

from __future__ import annotations

import argparse
import ctypes
import json
import math
import subprocess
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

#: parameter ranges of the benchmark points (k_t, mg, l, J_A, k_f, F, P, D, alpha)
RANGES = ((300.0, 650.0), (400.0, 900.0), (0.8, 1.2), (40.0, 90.0), (100.0, 6000.0),
          (0.002, 0.02), (5.0, 25.0), (1.0, 6.0), (5.0, 50.0))
TAU_MAX = 1.0
#: the goal of issue 12 (goal 3) for the generated C, ns per point
GOAL_NS = 200.0


def points(n: int, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(lo, hi, n) for lo, hi in RANGES])


def best_of(repeats: int, fn: Callable[[], Any]) -> tuple[float, Any]:
    best, out = math.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


#: room for crossing frequencies per point in the parts' arrays (every shipped model has fewer)
PARTS_CAPACITY = 16


def parts_driver(desc: Any) -> ctypes.CDLL:
    """derive/bench/hopf_point_parts.c compiled with the model's generated C and the runtime
    (the strict flags of every build; in a temporary folder, loaded before it is removed)."""
    from derive.backends.build import STRICT_FLAGS, compiler, model_folder, sources
    from derive.codegen import c_prefix

    prefix = c_prefix(desc)
    # the library's own sources: the model's C (included by the driver) and the runtime
    (model_c, runtime), includes = sources(model_folder(desc), prefix)
    driver = Path(__file__).with_name("hopf_point_parts.c")
    with tempfile.TemporaryDirectory() as tmp:
        so = Path(tmp) / "libparts.so"
        cmd = [compiler(), *STRICT_FLAGS, "-fPIC", "-shared", f'-DMODEL_C="{model_c.name}"',
               f"-DPFX(x)={prefix}_##x", *(f"-I{d}" for d in includes), str(driver),
               str(runtime), "-o", str(so), "-lm"]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if res.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}\n{res.stdout}{res.stderr}")
        lib = ctypes.CDLL(str(so))
    ptr = ctypes.c_void_p
    signatures = {"part_frequency_roots": [ptr, ctypes.c_int, ptr, ctypes.c_int, ptr],
                  "part_zero_delay": [ptr, ctypes.c_int],
                  "part_phases": [ptr, ctypes.c_int, ptr, ctypes.c_int, ptr, ptr, ptr],
                  "part_floor": [ptr, ctypes.c_int, ptr, ctypes.c_int, ptr, ptr, ptr, ptr,
                                 ptr]}
    for name, argtypes in signatures.items():
        fn = lib[f"{prefix}_{name}"]
        fn.argtypes = argtypes
        fn.restype = ctypes.c_int if name == "part_phases" else ctypes.c_double
        setattr(lib, name, fn)
    return lib


def parts(desc: Any, lib: Any, pts: np.ndarray, accel: float, status: np.ndarray,
          critical: np.ndarray) -> dict[str, float]:
    """ns per point of the parts of hopf_point (module docstring), best of 5, and the crossing
    frequencies per point; ``lib`` the model's C library, ``status``, ``critical``:
    hopf_point_batch's result on ``pts``."""
    c = parts_driver(desc)
    arr, _ = lib.params_array(pts, accel)
    n = arr.shape[0]
    omega = np.zeros(n * PARTS_CAPACITY)
    count = np.zeros(n, dtype=np.intc)
    status = np.ascontiguousarray(status, dtype=np.intc)
    critical = np.ascontiguousarray(critical)
    sine, cosine = np.zeros(n * PARTS_CAPACITY), np.ones(n * PARTS_CAPACITY)
    p, w, k, sn, cs, cr, st = (a.ctypes.data_as(ctypes.c_void_p) for a in (
        arr, omega, count, sine, cosine, critical, status))
    t_roots, _ = best_of(5, lambda: c.part_frequency_roots(p, n, w, PARTS_CAPACITY, k))
    missing = c.part_phases(p, n, w, PARTS_CAPACITY, k, sn, cs)
    t_zero, _ = best_of(5, lambda: c.part_zero_delay(p, n))
    t_floor, _ = best_of(5, lambda: c.part_floor(p, n, w, PARTS_CAPACITY, k, sn, cs, cr, st))
    return {"frequency_roots": t_roots / n * 1e9, "zero_delay_count": t_zero / n * 1e9,
            "floor": t_floor / n * 1e9, "crossing_frequencies_per_point": float(count.mean()),
            "phases_not_found": int(missing)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.bench.bench_codegen")
    ap.add_argument("--points", type=int, default=20000)
    ap.add_argument("--python-points", type=int, default=100)
    ap.add_argument("--model", default="paper")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)

    from derive.analysis import analyze
    from derive.backends import get_backend
    from derive.models import load
    from derive.parameters import PhysicalParameters

    desc = load(args.model)
    accel = desc.default_values().get("A", 0.0)
    pts = points(args.points)
    t0 = time.perf_counter()
    lib = get_backend("c", desc).lib
    t_build = time.perf_counter() - t0
    t_c, (st, res) = best_of(5, lambda: lib.hopf_point_batch(pts, TAU_MAX, accel))
    ok = st == 0

    names = ("kt", "mg", "l", "JA", "kf", "F", "P", "D", "alpha")
    sub = [PhysicalParameters(**dict(zip(names, map(float, row), strict=True)))
           for row in pts[: args.python_points]]
    analyze(sub[0], TAU_MAX, model=desc)  # warm-up: lambdify once
    t_py, out = best_of(1, lambda: [analyze(p, TAU_MAX, model=desc) for p in sub])
    agree = max(abs(r.tau_c / res["tau_c"][i] - 1) for i, r in enumerate(out)
                if ok[i] and r.tau_c is not None)

    ns = {"c": t_c / len(pts) * 1e9, "python": t_py / len(sub) * 1e9}
    split = parts(desc, lib, pts, accel, st, res)
    report = {
        "model": desc.name, "points": len(pts), "points_with_hopf": int(ok.sum()),
        "python_points": len(sub), "ns_per_point": ns, "python_over_c": ns["python"] / ns["c"],
        "goal_ns": GOAL_NS, "goal_met": ns["c"] <= GOAL_NS, "python_vs_c_max_rel_tau_c": agree,
        "setup_s": {"c_render_build_and_load": t_build}, "c_parts_ns_per_point": split,
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"{desc.name}: tau_c + gamma + Delta over {len(pts)} random points ({int(ok.sum())} "
          f"with a Hopf point below tau_max = {TAU_MAX} s)")
    print(f"  generated C (batch, 1 core) {ns['c']:12.0f} ns/point  (issue 12 goal <= "
          f"{GOAL_NS:.0f}: {'met' if report['goal_met'] else 'NOT met'})")
    print(f"  per-point Python (analyze)  {ns['python']:12.0f} ns/point  "
          f"({ns['python'] / ns['c']:.0f}x C, {len(sub)} points)")
    print(f"  Python vs C: max rel. difference of tau_c {agree:.1e}")
    print("  of the C (derive/bench/hopf_point_parts.c, the same points, best of 5):")
    print(f"    frequency_roots              {split['frequency_roots']:8.0f} ns/point  (the "
          "roots of the frequency polynomial, with the parameter check)")
    print(f"    zero-delay count             {split['zero_delay_count']:8.0f} ns/point")
    print(f"    floor                        {split['floor']:8.0f} ns/point  (parameter check, "
          "generated bodies, one atan2 per crossing frequency: "
          f"{split['crossing_frequencies_per_point']:.2f} a point, phases of "
          f"{split['phases_not_found']} not found; no root finding, no phase logic, no walk)")
    left = GOAL_NS - split["floor"] - split["zero_delay_count"]
    print(f"    the goal leaves {left:.0f} ns/point beside the floor and the zero-delay count for "
          f"the root finding, the phases and the walk (the root finding alone: "
          f"{split['frequency_roots']:.0f})")
    print(f"  setup: C render + build + load {t_build:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
