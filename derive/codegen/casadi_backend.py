"""The ``casadi`` backend of ``analyze``: the generated CasADi functions, evaluated numerically.

The generated module (generated/casadi/balance_casadi.py) is loaded by path; its functions are
built once per process.  The root solving mirrors the C library: positive roots of the quartic
(17) (numpy companion matrix, then Newton on the quartic), the atan2 branch of (15), (16),
Newton on (8) in (omega, tau) with the AD derivatives, the direction from (19).

:class:`ModelFunctions` does the same for a model description through its generated
``generated/<model>/<model>_casadi.py`` (the numerics of ``<model>_roots.c``, with numpy's
companion-matrix roots of the frequency polynomial in omega^2 and of E1 in x).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from pathlib import Path
from types import ModuleType

import casadi as ca
import numpy as np

from derive.codegen.loader import module_from_path
from derive.parameters import PhysicalParameters

MODULE_PATH = Path(__file__).resolve().parents[2] / "generated" / "casadi" / "balance_casadi.py"
MAX_CROSSINGS = 100000


@cache
def module(path: Path = MODULE_PATH) -> ModuleType:
    """A generated CasADi module, by default generated/casadi/balance_casadi.py (a model's is
    generated/<model>/<model>_casadi.py); no __pycache__ is written."""
    return module_from_path(path, path.stem)


@cache
def function(name: str, path: Path = MODULE_PATH) -> ca.Function:
    """The casadi.Function built by the generated builder ``name`` of ``path`` (cached)."""
    return module(path).BUILDERS[name]()


def pvec(p: PhysicalParameters) -> list[float]:
    return [p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha]


def _floats(out: object) -> list[float]:
    if isinstance(out, (list, tuple)):
        return [float(x) for x in out]
    return [float(out)]


def call(name: str, *args: object) -> list[float]:
    return _floats(function(name)(*args))


def unstable_roots_at_zero_delay(p: PhysicalParameters) -> int:
    a, b, _, fr = call("derived_parameters", pvec(p))
    c0 = p.P + fr - (a + b)
    if c0 < 0:
        return 1
    if c0 == 0:
        return int(p.D < 0)
    return 2 if p.D < 0 else 0


def frequency_roots(p: PhysicalParameters) -> list[float]:
    al = call("octic_coefficients", pvec(p))
    coeffs = [1.0, *al]
    out = []
    for r in np.roots(coeffs):
        scale = max(1.0, abs(r))
        if abs(r.imag) > 1e-7 * scale or r.real <= 0:
            continue
        s = float(r.real)
        for _ in range(4):
            f = np.polyval(coeffs, s)
            df = np.polyval(np.polyder(coeffs), s)
            if df == 0:
                break
            s -= f / df
        if s > 0:
            out.append(math.sqrt(s))
    return sorted(set(out))


def _polish(pv: list[float], w: float, t: float) -> tuple[float, float]:
    f = function("characteristic_function")

    def on_axis(w: float, t: float) -> list[float]:
        vr, vi, lr, li, tr, ti = _floats(f(pv, t, 0.0, w))
        return [vr, vi, -li, tr, lr, ti]  # d/d omega of D(i omega) is i dD/d lambda

    return polish_on_axis(on_axis, w, t)


def polish_on_axis(on_axis: Callable[[float, float], list[float]], w: float, t: float
                   ) -> tuple[float, float]:
    """Newton on Re, Im of D(i omega; tau) = 0 in (omega, tau), as the C polish: ``on_axis``
    gives (Re D, Im D, d Re/d omega, d Re/d tau, d Im/d omega, d Im/d tau); only small
    corrections are accepted, and only while |D| decreases."""
    vr, vi, j11, j12, j21, j22 = on_axis(w, t)
    best = math.hypot(vr, vi)
    for _ in range(8):
        det = j11 * j22 - j12 * j21
        if not (det != 0 and math.isfinite(det)) or best == 0:
            break
        dw = (-vr * j22 + vi * j12) / det
        dt = (-vi * j11 + vr * j21) / det
        if not (abs(dw) <= 1e-3 * w and abs(dt) <= 1e-3 * t):
            break
        nvr, nvi, n11, n12, n21, n22 = on_axis(w + dw, t + dt)
        r = math.hypot(nvr, nvi)
        if not r < best:
            break
        w, t, best = w + dw, t + dt, r
        vr, vi, j11, j12, j21, j22 = nvr, nvi, n11, n12, n21, n22
    return w, t


def crossings(p: PhysicalParameters, tau_max: float) -> list[dict]:
    pv = pvec(p)
    branches = []
    for w in frequency_roots(p):
        c, s = call("harmonic_terms", pv, w)
        if not (math.isfinite(c) and math.isfinite(s)):
            continue
        theta = math.atan2(s, c) % (2 * math.pi)
        branches.append([w, theta, 0 if theta > 0 else 1])
    return crossing_walk(branches, tau_max, lambda w, t: _polish(pv, w, t),
                         lambda w, t: call("crossing_direction", pv, w, t)[0])


def crossing_walk(branches: list[list], tau_max: float,
                  polish: Callable[[float, float], tuple[float, float] | None],
                  sensitivity: Callable[[float, float], float]) -> list[dict]:
    """The crossings up to tau_max in increasing tau, as the C libraries' scan: each branch
    [omega, theta, next k] gives tau_k = (theta + 2 k pi)/omega; (omega, tau) is polished
    (None: skipped) and the direction is the sign of Re d lambda/d tau = ``sensitivity``."""
    out: list[dict] = []
    while True:
        cand = [((th + 2 * math.pi * k) / w, i) for i, (w, th, k) in enumerate(branches)]
        cand = [c for c in cand if c[0] <= tau_max]
        if not cand:
            return out
        if len(out) >= MAX_CROSSINGS:
            raise ArithmeticError(f"more than {MAX_CROSSINGS} crossings below tau_max")
        tau, i = min(cand)
        k = branches[i][2]
        branches[i][2] += 1
        res = polish(branches[i][0], tau)
        if res is None:
            continue
        w, t = res
        re = sensitivity(w, t)
        out.append({"tau": t, "omega": w, "re_dlambda_dtau": re,
                    "direction": int(np.sign(re)), "branch": k})


def first_loss(n0: int, xs: list[dict]) -> dict | None:
    """The first crossing at which the unstable-root count goes from 0 to positive."""
    n = n0
    for x in xs:
        n_new = n + 2 * x["direction"]
        if n == 0 and n_new > 0:
            return x
        n = n_new
    return None


def hopf_analysis(p: PhysicalParameters, tau_max: float) -> tuple[int, list[dict], dict | None]:
    """(unstable roots at tau = 0, all crossings, Hopf point dict or None)."""
    n0 = unstable_roots_at_zero_delay(p)
    xs = crossings(p, tau_max)
    x = first_loss(n0, xs)
    if x is None:
        return n0, xs, None
    g_re, g_im, d_re, d_im = call("hopf_coefficients", pvec(p), x["omega"], x["tau"])
    return n0, xs, {"tau_c": x["tau"], "omega_c": x["omega"], "re_gamma": g_re,
                    "im_gamma": g_im, "re_delta": d_re, "im_delta": d_im}


# --- per-model CasADi functions (generated/<model>/<model>_casadi.py) --------------------------
#: |D(i omega; tau)| after polishing is at most this times (1 + omega^2) at a crossing (as C)
RESIDUAL = 1e-9


def _real_roots(coeffs: list[float], lo: float, hi: float) -> list[float]:
    """Real roots in [lo, hi] of a polynomial (highest power first), Newton-polished."""
    c = np.trim_zeros(np.asarray(coeffs, dtype=float), "f")
    if len(c) < 2 or not np.all(np.isfinite(c)):
        return []
    c = c / np.max(np.abs(c))
    roots = np.roots(c)
    scale = max(1.0, float(np.max(np.abs(roots)))) if len(roots) else 1.0
    out = []
    dc = np.polyder(c)
    for r in roots:
        if abs(r.imag) > 1e-7 * scale:
            continue
        x = float(r.real)
        for _ in range(4):
            d = np.polyval(dc, x)
            if d == 0:
                break
            x -= np.polyval(c, x) / d
        if lo <= x <= hi:
            out.append(x)
    return sorted(out)


class ModelFunctions:
    """The generated CasADi functions of one model and the root solving on them.

    Every function takes (p, A, arguments...): p the nine parameters of :func:`pvec`, A the
    acceleration gain (ignored without an acceleration channel)."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def function(self, name: str) -> ca.Function:
        return function(name, self.path)

    def call(self, name: str, p: PhysicalParameters, A: float, *args: float) -> list[float]:
        return _floats(self.function(name)(pvec(p), A, *args))

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters, A: float) -> int:
        c2, c1, c0 = self.call("zero_delay_polynomial", p, A)
        if c0 < 0:
            return 1
        if c0 == 0:
            return int(c1 < 0)
        if c1 == 0:
            re, _ = self.call("root_sensitivity", p, A, 0.0, 0.0, math.sqrt(c0 / c2))
            return 2 if re > 0 else 0
        return 2 if c1 < 0 else 0

    def frequency_roots(self, p: PhysicalParameters, A: float) -> list[float]:
        c = self.call("frequency_coefficients", p, A)
        s = _real_roots(c[::2], 0.0, math.inf)
        return sorted({math.sqrt(x) for x in s if x > 0})

    def _polished(self, p: PhysicalParameters, A: float, w: float, t: float
                  ) -> tuple[float, float] | None:
        f = self.function("characteristic_on_axis")
        pv = pvec(p)

        def on_axis(w: float, t: float) -> list[float]:
            vr, vi, wr, wi, tr, ti = _floats(f(pv, A, w, t))
            return [vr, vi, wr, tr, wi, ti]

        w, t = polish_on_axis(on_axis, w, t)
        vr, vi, *_ = on_axis(w, t)
        return (w, t) if math.hypot(vr, vi) <= RESIDUAL * (1 + w * w) else None

    def branches(self, p: PhysicalParameters, A: float) -> list[list]:
        """[omega, theta, next k] of every crossing phase (as the C library's branches)."""
        out: list[list] = []
        for w in self.frequency_roots(p, A):
            e = self.call("elimination_coefficients", p, A, w)
            for x in _real_roots(e, -1.0 - 1e-6, 1.0 + 1e-6):
                xc = min(1.0, max(-1.0, x))
                y = math.sqrt(1.0 - xc * xc)
                for sy in ((y, -y) if y > 0 else (y,)):
                    theta = math.atan2(sy, xc) % (2 * math.pi)
                    k = 0 if theta > 0 else 1
                    res = self._polished(p, A, w, (theta + 2 * math.pi * k) / w)
                    if res is None:
                        continue
                    wp, tp = res
                    theta = wp * tp - 2 * math.pi * k
                    if not 0 <= theta < 2 * math.pi:
                        continue
                    if all(abs(b[0] - wp) > 1e-9 * wp or abs(b[1] - theta) > 1e-9 for b in out):
                        out.append([wp, theta, k])
        return out

    def crossings(self, p: PhysicalParameters, A: float, tau_max: float) -> list[dict]:
        def polish(w: float, t: float) -> tuple[float, float] | None:
            res = self._polished(p, A, w, t)
            return res if res is not None and res[1] <= tau_max else None

        return crossing_walk(self.branches(p, A), tau_max, polish,
                             lambda w, t: self.call("root_sensitivity", p, A, t, 0.0, w)[0])

    def hopf_analysis(self, p: PhysicalParameters, A: float, tau_max: float
                      ) -> tuple[int, list[dict], dict | None]:
        """(unstable roots at tau -> 0+, all crossings, Hopf point dict or None)."""
        n0 = self.unstable_roots_at_zero_delay(p, A)
        xs = self.crossings(p, A, tau_max)
        x = first_loss(n0, xs)
        if x is None:
            return n0, xs, None
        out = {"tau_c": x["tau"], "omega_c": x["omega"], "branch": x["branch"]}
        for name, suffix in (("hopf_coefficients", ""), ("hopf_coefficients_direct", "_direct")):
            g_re, g_im, d_re, d_im = self.call(name, p, A, x["omega"], x["tau"])
            out.update({f"re_gamma{suffix}": g_re, f"im_gamma{suffix}": g_im,
                        f"re_delta{suffix}": d_re, f"im_delta{suffix}": d_im})
        return n0, xs, out


@cache
def model_functions(desc: object) -> ModelFunctions:
    """The generated CasADi functions of a model description (rendered into the cache first
    if it is not a shipped one, see :func:`derive.codegen.loader.model_source_dir`)."""
    from derive.codegen.loader import model_source_dir

    src = model_source_dir(desc)
    return ModelFunctions(src / f"{src.name}_casadi.py")
