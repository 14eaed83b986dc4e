"""The ``casadi`` backend of ``analyze``: the generated CasADi functions, evaluated numerically.

The generated module (generated/casadi/balance_casadi.py) is loaded by path; its functions are
built once per process.  The root solving mirrors the C library: positive roots of the quartic
(17) (numpy companion matrix, then Newton on the quartic), the atan2 branch of (15), (16),
Newton on (8) in (omega, tau) with the AD derivatives, the direction from (19).
"""

from __future__ import annotations

import math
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
def module() -> ModuleType:
    """The generated module generated/casadi/balance_casadi.py (no __pycache__ written)."""
    return module_from_path(MODULE_PATH, "balance_casadi")


@cache
def function(name: str) -> ca.Function:
    """The casadi.Function built by the generated builder ``name`` (cached)."""
    return module().BUILDERS[name]()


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
    vr, vi, lr, li, tr, ti = _floats(f(pv, t, 0.0, w))
    best = math.hypot(vr, vi)
    for _ in range(8):
        j11, j12, j21, j22 = -li, tr, lr, ti
        det = j11 * j22 - j12 * j21
        if not (det != 0 and math.isfinite(det)) or best == 0:
            break
        dw = (-vr * j22 + vi * j12) / det
        dt = (-vi * j11 + vr * j21) / det
        if not (abs(dw) <= 1e-3 * w and abs(dt) <= 1e-3 * t):
            break
        nvr, nvi, nlr, nli, ntr, nti = _floats(f(pv, t + dt, 0.0, w + dw))
        r = math.hypot(nvr, nvi)
        if not r < best:
            break
        w, t, best = w + dw, t + dt, r
        vr, vi, lr, li, tr, ti = nvr, nvi, nlr, nli, ntr, nti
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
    out: list[dict] = []
    while True:
        cand = [((th + 2 * math.pi * k) / w, i) for i, (w, th, k) in enumerate(branches)]
        cand = [c for c in cand if c[0] <= tau_max]
        if not cand:
            return out
        if len(out) >= MAX_CROSSINGS:
            raise ArithmeticError(f"more than {MAX_CROSSINGS} crossings below tau_max")
        tau, i = min(cand)
        w, t = _polish(pv, branches[i][0], tau)
        re, _ = call("crossing_direction", pv, w, t)
        out.append({"tau": t, "omega": w, "re_dlambda_dtau": re,
                    "direction": int(np.sign(re)), "branch": branches[i][2]})
        branches[i][2] += 1


def hopf_analysis(p: PhysicalParameters, tau_max: float) -> tuple[int, list[dict], dict | None]:
    """(unstable roots at tau = 0, all crossings, Hopf point dict or None)."""
    n0 = unstable_roots_at_zero_delay(p)
    xs = crossings(p, tau_max)
    n = n0
    for x in xs:
        n_new = n + 2 * x["direction"]
        if n == 0 and n_new > 0:
            g_re, g_im, d_re, d_im = call("hopf_coefficients", pvec(p), x["omega"], x["tau"])
            return n0, xs, {"tau_c": x["tau"], "omega_c": x["omega"], "re_gamma": g_re,
                            "im_gamma": g_im, "re_delta": d_re, "im_delta": d_im}
        n = n_new
    return n0, xs, None
