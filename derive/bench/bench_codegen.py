"""Benchmark of the code generation (issue 3): ``python -m derive.bench.bench_codegen``.

ns per point for "tau_c + gamma + Delta" (the first loss of stability with its Hopf
coefficients) over random physical parameter points near the paper's point M:
  * the generated C (balance_hopf_point over a batch, one call through ctypes, one core);
  * vectorised numpy (lambdified SymPy: batched companion-matrix eigenvalues of (17), atan2
    branch of (15), (16), sign of (19), then (33) on arrays);
  * per-point Python (derive.analysis.analyze, the python backend of ``analyze``).
Goal: <= 1 us per point in C and >= 50x the numpy path.  Prints a table (``--json`` for JSON).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np

#: parameter ranges of the benchmark points (k_t, mg, l, J_A, k_f, F, P, D, alpha)
RANGES = ((300.0, 650.0), (400.0, 900.0), (0.8, 1.2), (40.0, 90.0), (100.0, 6000.0),
          (0.002, 0.02), (5.0, 25.0), (1.0, 6.0), (5.0, 50.0))
TAU_MAX = 1.0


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


class NumpyPath:
    """tau_c, omega_c, gamma, Delta for arrays of points, lambdified from the stage modules."""

    def __init__(self) -> None:
        import sympy as sp

        from derive import frequency as Fq
        from derive import linear as L
        from derive import multiple_scales as MS
        from derive import nonlinear as N
        from derive import symbols as S

        par = L.derived_parameters()
        nl = {S.rho_g: N.geometric_coefficient()}
        nl.update({S.p_ijk[i]: e for i, e in N.saturation_coefficients().items()})
        phys = S.PHYSICAL

        def f(expr: Any, *args: Any) -> Callable[..., Any]:
            return sp.lambdify((*phys, *args), sp.sympify(expr).subs(nl).subs(par), "numpy",
                               cse=True)

        self.alphas = [f(a) for a in Fq.octic_coefficients()]
        c15, s16 = Fq.harmonic_terms()
        self.cos, self.sin = f(c15, S.omega), f(s16, S.omega)
        self.direction = f(Fq.crossing_direction(), S.omega, S.tau)
        gamma, delta = MS.hopf_coefficients()
        self.gamma = f(gamma, S.omega_c, S.tau_c)
        self.delta = f(delta, S.omega_c, S.tau_c)

    def __call__(self, pts: np.ndarray) -> dict[str, np.ndarray]:
        n = pts.shape[0]
        cols = [pts[:, i] for i in range(9)]
        comp = np.zeros((n, 4, 4))
        comp[:, 0, :] = -np.column_stack([np.broadcast_to(a(*cols), (n,)) for a in self.alphas])
        comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
        s = np.linalg.eigvals(comp)
        real = (np.abs(s.imag) <= 1e-9 * np.maximum(1.0, np.abs(s))) & (s.real > 0)
        w = np.sqrt(np.where(real, s.real, 1.0))
        c2 = [c[:, None] for c in cols]
        theta = np.mod(np.arctan2(self.sin(*c2, w), self.cos(*c2, w)), 2 * np.pi)
        tau = np.where(theta > 0, theta, 2 * np.pi) / w
        up = self.direction(*c2, w, tau) > 0
        tau = np.where(real & up & (tau <= TAU_MAX), tau, np.inf)
        k = np.argmin(tau, axis=1)
        tau_c = tau[np.arange(n), k]
        omega_c = w[np.arange(n), k]
        ok = np.isfinite(tau_c)
        tc, wc = np.where(ok, tau_c, 1.0), np.where(ok, omega_c, 1.0)
        return {"tau_c": np.where(ok, tau_c, np.nan), "omega_c": np.where(ok, omega_c, np.nan),
                "gamma": self.gamma(*cols, wc, tc), "delta": self.delta(*cols, wc, tc)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m derive.bench.bench_codegen")
    ap.add_argument("--points", type=int, default=20000)
    ap.add_argument("--python-points", type=int, default=100)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)

    from derive.codegen.loader import load

    pts = points(args.points)
    t0 = time.perf_counter()
    lib = load()
    t_build = time.perf_counter() - t0
    t_c, (st, res) = best_of(5, lambda: lib.hopf_point_batch(pts, TAU_MAX))
    t0 = time.perf_counter()
    npath = NumpyPath()
    t_np_setup = time.perf_counter() - t0
    t_np, out = best_of(3, lambda: npath(pts))
    ok = st == 0
    agree = float(np.nanmax(np.abs(out["tau_c"][ok] / res["tau_c"][ok] - 1)))
    agree_d = float(np.nanmax(np.abs(out["delta"].real[ok] / res["re_delta"][ok] - 1)))

    from derive.analysis import analyze
    from derive.parameters import PhysicalParameters

    names = ("kt", "mg", "l", "JA", "kf", "F", "P", "D", "alpha")
    sub = [PhysicalParameters(**dict(zip(names, map(float, row), strict=True)))
           for row in pts[: args.python_points]]
    analyze(sub[0], TAU_MAX)  # warm-up: lambdify once
    t_py, _ = best_of(1, lambda: [analyze(p, TAU_MAX) for p in sub])

    ns = {"c": t_c / len(pts) * 1e9, "numpy": t_np / len(pts) * 1e9,
          "python": t_py / len(sub) * 1e9}
    report = {
        "points": len(pts), "points_with_hopf": int(ok.sum()), "python_points": len(sub),
        "ns_per_point": ns, "numpy_over_c": ns["numpy"] / ns["c"],
        "python_over_c": ns["python"] / ns["c"],
        "goal_c_le_1us": ns["c"] <= 1000.0, "goal_50x_numpy": ns["numpy"] / ns["c"] >= 50,
        "numpy_vs_c_max_rel_tau_c": agree, "numpy_vs_c_max_rel_re_delta": agree_d,
        "setup_s": {"c_build_and_load": t_build, "numpy_lambdify": t_np_setup},
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"tau_c + gamma + Delta over {len(pts)} random points ({int(ok.sum())} with a Hopf "
          f"point below tau_max = {TAU_MAX} s)")
    print(f"  generated C (batch, 1 core) {ns['c']:12.0f} ns/point")
    print(f"  vectorised numpy            {ns['numpy']:12.0f} ns/point  "
          f"({ns['numpy'] / ns['c']:.0f}x C)")
    print(f"  per-point Python (analyze)  {ns['python']:12.0f} ns/point  "
          f"({ns['python'] / ns['c']:.0f}x C, {len(sub)} points)")
    print(f"  goals: C <= 1 us: {'met' if report['goal_c_le_1us'] else 'NOT met'}; "
          f">= 50x numpy: {'met' if report['goal_50x_numpy'] else 'NOT met'}")
    print(f"  numpy vs C: max rel. difference tau_c {agree:.1e}, Re Delta {agree_d:.1e}")
    print(f"  setup: C build+load {t_build:.2f} s, numpy lambdify {t_np_setup:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
