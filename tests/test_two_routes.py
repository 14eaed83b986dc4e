"""gamma and Delta by the paper's multiple scales (24)-(33) vs its independent route
(derive/paper/normal_form.py), and the conventions tying them to (8), (19)."""

import sympy as sp

from derive import symbols as S
from derive.analysis import random_hopf_points
from derive.paper import linear as L
from derive.paper import multiple_scales as MS
from derive.paper import normal_form as NF
from derive.paper.audit import two_route_agreement
from derive.paper.expressions import evaluate


def test_two_routes_agree_at_200_random_points():
    r = two_route_agreement(200)
    assert r.points == 200
    # measured: gamma 7.0e-15, Delta 1.7e-15 (docs/audit.md buckets them: < 1e-13)
    assert r.max_rel_gamma <= 1e-13, r
    assert r.max_rel_delta <= 2e-14, r


def test_re_gamma_is_tau_c_times_the_crossing_direction():
    """Convention: Re gamma (scaled time) = tau_c Re dlambda/dtau of (19), with the crossing
    speed of the computing path and gamma of the paper's multiple scales."""
    worst = 0.0
    for p, x in random_hopf_points(20, seed=3):
        g = complex(evaluate("gamma", p, x.omega, x.tau))
        worst = max(worst, abs(g.real - x.tau * x.re_dlambda_dtau) / abs(g.real))
    assert worst <= 7e-15, worst  # measured 6.7e-16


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
