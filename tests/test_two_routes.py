"""gamma and Delta by multiple scales (24)-(33) vs the independent route of derive.normal_form."""

import numpy as np
import sympy as sp

from derive import analysis as A
from derive import linear as L
from derive import multiple_scales as MS
from derive import normal_form as NF
from derive import symbols as S
from derive.parameters import PhysicalParameters


def random_points(n, seed=7):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        p = PhysicalParameters(
            kt=rng.uniform(300, 700), mg=rng.uniform(400, 900), l=rng.uniform(0.8, 1.2),
            JA=rng.uniform(40, 90), kf=float(np.exp(rng.uniform(np.log(50), np.log(5000)))),
            F=rng.uniform(0.001, 0.02), P=rng.uniform(5, 25), D=rng.uniform(1, 6),
            alpha=rng.uniform(5, 50),
        )
        xs = A.crossings(p, tau_max=2.0)
        if xs:
            out.append((p, xs[0]))
    return out


def test_two_routes_agree_at_200_random_points():
    worst_g = worst_d = 0.0
    for p, x in random_points(200):
        g = complex(A.evaluate("gamma", p, x.omega, x.tau))
        gd = complex(A.evaluate("gamma_direct", p, x.omega, x.tau))
        d = complex(A.evaluate("Delta", p, x.omega, x.tau))
        dd = complex(A.evaluate("Delta_direct", p, x.omega, x.tau))
        worst_g = max(worst_g, abs(g - gd) / abs(g))
        worst_d = max(worst_d, abs(d - dd) / abs(d))
    assert worst_g <= 1e-12, worst_g
    assert worst_d <= 1e-12, worst_d


def test_re_gamma_is_tau_c_times_the_crossing_direction():
    """Convention: Re gamma (scaled time) = tau_c Re dlambda/dtau of (19)."""
    for p, x in random_points(20, seed=3):
        g = complex(A.evaluate("gamma", p, x.omega, x.tau))
        assert abs(g.real - x.tau * x.re_dlambda_dtau) <= 1e-12 * abs(g.real)


def test_zeroth_order_operator_is_scaled_characteristic_function():
    """O(eps^0) of the multiple scales is tau_c^2 D(i omega_c) of (8)."""
    d = L.characteristic_function().subs({S.lam: sp.I * S.omega_c, S.tau: S.tau_c})
    diff = sp.expand(MS.zeroth_order_resonance() - S.tau_c**2 * d.subs(S.F * S.k_f * S.r_0, S.F_r))
    assert sp.simplify(diff) == 0


def test_normal_form_characteristic_function_matches_8():
    """chi(s) built from the full right-hand side = tau^2 D(s/tau) with D from (8)."""
    s = NF._s
    d = L.characteristic_function_physical().subs(S.lam, s / S.tau)
    assert sp.simplify(NF.scaled_characteristic_function() - S.tau**2 * d) == 0
