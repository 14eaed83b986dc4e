"""tau_c and omega_c of the paper's model from the generated C (the runtime's crossing walk on
the closed forms) against an independent reference at random points: the root of
D(i omega; tau) = 0 solved by mpmath.findroot at 40 digits on the derived characteristic
function lambdified with mpmath, which must be a crossing into the right half-plane
(Re d lambda/d tau > 0 at 40 digits); and, at every third point, the spectral root count of
derive.numeric.linear (Chebyshev collocation of the linearised CasADi right-hand side): no
unstable root just below tau_c, a pair just above it."""

from __future__ import annotations

import mpmath as mp
import sympy as sp
from codegen_helpers import ARGS, library, pvec, random_parameters

from derive import symbols as S
from derive.cache import model_quantities
from derive.models import load

N_POINTS = 300
TAU_MAX = 3.0
#: max relative difference of tau_c and omega_c from the 40-digit root (measured 2.0e-15 at
#: the 295 of 300 points that lose stability below TAU_MAX)
RTOL = 6e-15


def test_tau_c_and_omega_c_against_a_40_digit_reference():
    lib = library("paper")
    q = model_quantities(load("paper"))
    f = {k: sp.lambdify((*ARGS, S.lam, S.tau), q[k].expr, modules="mpmath")
         for k in ("characteristic", "characteristic_d_lambda", "characteristic_d_tau")}
    from derive.numeric.linear import unstable_root_count
    from derive.numeric.rhs import model_functions

    worst, found, spectral = 0.0, 0, 0
    for i, p in enumerate(random_parameters(N_POINTS, seed=2027)):
        st, h = lib.hopf_point(p, TAU_MAX)
        if lib.status_name(st) == "NO_CROSSING":
            continue
        assert st == 0, (p, lib.status_name(st))
        found += 1
        with mp.workdps(40):
            v = [mp.mpf(x) for x in pvec(p)] + [mp.mpf(0)]

            def terms(w, t, v=v):  # noqa: ANN001, ANN202 - mpmath numbers
                lam = mp.mpc(0, w)
                return [g(*v, lam, t) for g in f.values()]

            def residual(w, t):  # noqa: ANN001, ANN202
                d = terms(w, t)[0]
                return [mp.re(d), mp.im(d)]

            def jacobian(w, t):  # noqa: ANN001, ANN202
                _, d_lam, d_tau = terms(w, t)
                d_w = 1j * d_lam  # d/d omega of D(i omega)
                return [[mp.re(d_w), mp.re(d_tau)], [mp.im(d_w), mp.im(d_tau)]]

            start = (mp.mpf(h["omega_c"]) * (1 + mp.mpf("1e-3")),
                     mp.mpf(h["tau_c"]) * (1 - mp.mpf("1e-3")))
            w, t = mp.findroot(residual, start, J=jacobian, tol=mp.mpf(10) ** -60,
                               maxsteps=50)
            d, d_lam, d_tau = terms(w, t)
            assert abs(d) < mp.mpf(10) ** -30 * (1 + w * w), p
            assert mp.re(-d_tau / d_lam) > 0, f"not a crossing into the right half-plane: {p}"
            err = max(abs(mp.mpf(h["tau_c"]) / t - 1), abs(mp.mpf(h["omega_c"]) / w - 1))
        worst = max(worst, float(err))
        if i % 3 == 0:
            mf = model_functions("paper", p)
            below = unstable_root_count(mf, h["tau_c"] * (1 - 5e-3))
            above = unstable_root_count(mf, h["tau_c"] * (1 + 5e-3))
            assert (below, above) == (0, 2), (p, h["tau_c"], below, above)
            spectral += 1
    print(f"tau_c, omega_c vs the 40-digit root: max relative difference {worst:.1e} "
          f"({found} of {N_POINTS} points, {spectral} with spectral counts)")
    assert found >= 0.9 * N_POINTS and spectral >= 0.25 * N_POINTS
    assert worst <= RTOL, worst
