"""Stage 8 -- an independent route to gamma and Delta (no multiple scales, no p_ijk).

gamma: implicit differentiation of the characteristic function (8) in original time,
expressed in the scaled time T = t/tau of (22).  A root lambda(tau) of (8) is the root
lambda_T = lambda tau of the scaled problem, so d lambda_T / d tau = lambda + tau d lambda/d tau,
and at the Hopf point gamma = i omega_c + tau_c (d lambda / d tau).

Delta: centre-manifold / harmonic-balance reduction of the scalar DDE x'' = f(x_t) in scaled
time (:mod:`derive.models.centre_manifold`, the route every model uses), applied to the
paper's (22) with the critical eigenfunction q = (x(T), x(T-1), x(T-2), x'(T-2)) =
(1, e^{-i Omega}, e^{-2 i Omega}, i Omega e^{-2 i Omega}), Omega = omega_c tau_c:
Delta = C(q, q, conj q) / (2 chi'(i Omega)).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S
from derive.models import centre_manifold as CM
from derive.paper import frequency as Fq
from derive.paper import reduction as R

s_T = CM.s_T
_STATES = (R.x_0, R.x_1, R.x_2, R.v_2)  # the states of (22)


@cache
def scaled_characteristic_function() -> sp.Expr:
    """chi(s) = s^2 - sum_i (df/dx_i)(0) q_i(s), the characteristic function of the scaled DDE
    from the linearisation of the full right-hand side f (physical parameters, delay tau)."""
    return CM.characteristic_from_linearisation(R.scaled_acceleration(), _STATES)


@cache
def resonant_cubic() -> sp.Expr:
    """C(q, q, conj q) of the full right-hand side (22) (:func:`CM.resonant_cubic`)."""
    return sp.simplify(CM.resonant_cubic(R.scaled_acceleration(), _STATES))


@cache
def hopf_coefficients_direct() -> tuple[sp.Expr, sp.Expr]:
    """(gamma, Delta) by the independent route, as functions of omega_c, tau_c and the
    physical parameters (k_t, mg, l, J_A, k_f, F, P, D, alpha)."""
    from derive.paper import linear as L

    par = L.derived_parameters()
    dl_dtau = Fq.root_sensitivity().subs(par).subs({S.lam: sp.I * S.omega_c, S.tau: S.tau_c})
    gamma = sp.I * S.omega_c + S.tau_c * dl_dtau
    return gamma, CM.cubic_coefficient(resonant_cubic(), scaled_characteristic_function())
