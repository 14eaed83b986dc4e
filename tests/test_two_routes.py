"""gamma and Delta by multiple scales (24)-(33) vs the independent route of derive.normal_form."""

import sympy as sp

from derive import analysis as A
from derive import linear as L
from derive import multiple_scales as MS
from derive import normal_form as NF
from derive import symbols as S
from derive.audit import two_route_agreement


def test_two_routes_agree_at_200_random_points():
    r = two_route_agreement(200)
    assert r.points == 200
    assert r.max_rel_gamma <= 1e-12, r
    assert r.max_rel_delta <= 1e-12, r


def test_re_gamma_is_tau_c_times_the_crossing_direction():
    """Convention: Re gamma (scaled time) = tau_c Re dlambda/dtau of (19)."""
    for p, x in A.random_hopf_points(20, seed=3):
        g = complex(A.evaluate("gamma", p, x.omega, x.tau))
        assert abs(g.real - x.tau * x.re_dlambda_dtau) <= 1e-12 * abs(g.real)


def test_zeroth_order_operator_is_scaled_characteristic_function():
    """O(eps^0) of the multiple scales is tau_c^2 D(i omega_c) of (8)."""
    d = L.characteristic_function().subs({S.lam: sp.I * S.omega_c, S.tau: S.tau_c})
    diff = sp.expand(MS.zeroth_order_resonance() - S.tau_c**2 * d.subs(S.F * S.k_f * S.r_0, S.F_r))
    assert sp.simplify(diff) == 0


def test_normal_form_characteristic_function_matches_8():
    """chi(s) built from the full right-hand side = tau^2 D(s/tau) with D from (8)."""
    s = NF.s_T
    d = L.characteristic_function_physical().subs(S.lam, s / S.tau)
    assert sp.simplify(NF.scaled_characteristic_function() - S.tau**2 * d) == 0
