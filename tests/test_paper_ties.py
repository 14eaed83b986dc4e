"""The paper's own derivation (derive/paper/, the audit) against the derivation of the paper's
description (derive/models/derivation.py, the computing path): the same model, two routes.

Symbolically where SymPy can show it (characteristic function (8), frequency polynomial (17),
crossing direction (19), the full model (22), the D-subdivision (12)-(14)), numerically at
200 random parameter points for gamma and Delta of both routes (the expressions are too large
to cancel symbolically in test time).
"""

import numpy as np
import pytest
import sympy as sp

from derive import symbols as S
from derive.analysis import random_hopf_points
from derive.backends import get_backend
from derive.models import body, load
from derive.models import derivation as G
from derive.paper import expressions as PE
from derive.paper import frequency as Fq
from derive.paper import linear as L
from derive.paper import reduction as R

PAPER = load("paper")


def test_derived_parameters_are_the_body_s():
    """(7) of the paper's route has -(a + b) and F_r where the body puts them (the paper's
    linear.derived_parameters raises otherwise) and a, b, r_0 are the printed ones."""
    par = L.derived_parameters()
    assert par == body.derived_parameters()
    assert sp.simplify(par[S.a] - (S.mg * S.l - S.k_t) / S.J_A) == 0
    assert sp.simplify(par[S.b] - S.k_t**2 / (S.J_A * (S.k_f + S.k_t))) == 0


def test_full_model_22():
    assert sp.simplify(G.scaled_acceleration(PAPER) - R.scaled_acceleration()) == 0


def test_characteristic_function_8():
    d = G.characteristic_function(PAPER).subs(body.derived_parameters())
    assert sp.simplify(sp.expand(d - L.characteristic_function_physical())) == 0


def test_frequency_polynomial_17():
    assert sp.expand(G.frequency_polynomial(PAPER) - Fq.frequency_polynomial()) == 0


def test_crossing_direction_19():
    assert sp.simplify(G.root_sensitivity(PAPER) - Fq.root_sensitivity()) == 0


def test_d_subdivision_12_to_14():
    p, q = G.d_subdivision_curves(PAPER)
    p0, q0 = L.d_subdivision_curves()
    assert sp.simplify(p - p0) == 0 and sp.simplify(q - q0) == 0
    assert sp.simplify(G.static_boundary(PAPER) - L.static_boundary()) == 0


@pytest.fixture(scope="module")
def hopf_points():
    return random_hopf_points(200, seed=11)


def test_gamma_and_delta_of_both_routes_agree_at_200_points(hopf_points):
    """gamma, Delta of the paper's multiple scales (33) and normal-form route against those of
    the description's multiple scales and independent route (the computing path)."""
    be = get_backend("python", PAPER)
    worst = {"gamma": 0.0, "Delta": 0.0, "gamma_direct": 0.0, "Delta_direct": 0.0}
    for p, x in hopf_points:
        h = be.hopf_coefficients(p, 0.0, x.omega, x.tau)
        for key, ours in (("gamma", h.gamma), ("Delta", h.delta),
                          ("gamma_direct", h.gamma_direct), ("Delta_direct", h.delta_direct)):
            paper = complex(PE.evaluate(key, p, x.omega, x.tau))
            worst[key] = max(worst[key], abs(ours - paper) / abs(paper))
    # measured: gamma 1.3e-14, Delta 1.6e-15, gamma_direct 4.4e-16, Delta_direct 1.1e-15
    limits = {"gamma": 1e-13, "Delta": 2e-14, "gamma_direct": 5e-15, "Delta_direct": 1e-14}
    assert all(worst[k] <= limits[k] for k in limits), worst
    assert len(hopf_points) == 200


def test_crossings_are_roots_of_the_papers_8(hopf_points):
    """Every first crossing of the computing path is a root of the paper's own (8)."""
    worst = 0.0
    for p, x in hopf_points:
        d = complex(PE.evaluate("characteristic", p, 1j * x.omega, x.tau))
        worst = max(worst, abs(d) / (1 + x.omega**2))
    # measured 1.0e-15
    assert worst <= 1e-14, worst
    assert np.isfinite(worst)
