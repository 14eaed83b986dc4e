"""Stage 8 -- an independent route to gamma and Delta (no multiple scales, no p_ijk).

gamma: implicit differentiation of the characteristic function (8) in original time,
expressed in the scaled time T = t/tau of (22).  A root lambda(tau) of (8) is the root
lambda_T = lambda tau of the scaled problem, so d lambda_T / d tau = lambda + tau d lambda/d tau,
and at the Hopf point gamma = i omega_c + tau_c (d lambda / d tau).

Delta: centre-manifold / harmonic-balance reduction of the scalar DDE x'' = f(x_t) in scaled
time.  With the critical eigenfunction q = (x(T), x(T-1), x(T-2), x'(T-2)) =
(1, e^{-i Omega}, e^{-2 i Omega}, i Omega e^{-2 i Omega}), Omega = omega_c tau_c, the resonant
(e^{i Omega T}) part of the cubic nonlinearity is C(q, q, conj q) / 2, C the third derivative of
the *full* right-hand side f (sin and tanh, not their truncations) at the equilibrium; it is
projected by the derivative of the characteristic function chi(s) = s^2 - f_lin(q(s)), built
here directly from the linearisation of f:  Delta = C(q, q, conj q) / (2 chi'(i Omega)).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import frequency as Fq
from derive import reduction as R
from derive import symbols as S

s_T = sp.Symbol("s_T")  # characteristic exponent in scaled time
_h1, _h3 = sp.symbols("h_1 h_3")


def eigenfunction(states: tuple[sp.Symbol, ...], sv: sp.Expr) -> dict[sp.Symbol, sp.Expr]:
    """x(T) = e^{s T}: each state x_n, v_n, w_n (x, dx/dT, d^2x/dT^2 at T - n) as a multiple
    of e^{s T}: s^p e^{-n s} (p = 0, 1, 2).  Any model description's states, not only (22)'s."""
    out = {}
    for st in states:
        kind, _, n = st.name.partition("_")
        out[st] = sv ** {"x": 0, "v": 1, "w": 2}[kind] * sp.exp(-int(n) * sv)
    return out


def characteristic_from_linearisation(f: sp.Expr, states: tuple[sp.Symbol, ...]) -> sp.Expr:
    """chi(s) = s^2 - sum_i (df/dx_i)(0) q_i(s) for the scaled DDE x'' = f(states)."""
    zero = {x: 0 for x in states}
    lin = sum(sp.diff(f, x).subs(zero) * qx for x, qx in eigenfunction(states, s_T).items())
    return sp.simplify(s_T**2 - lin)


def resonant_cubic_of(f: sp.Expr, states: tuple[sp.Symbol, ...]) -> sp.Expr:
    """C(q, q, conj q) = d^3 f(h1 q + h3 conj q) / dh1^2 dh3 at 0, s = i omega_c tau_c, for the
    scaled right-hand side f (with tau) of any model.

    The conjugate eigenfunction is taken as the same expression at s -> -s (all parameters
    are real), so no complex conjugation of symbols is needed.
    """
    f = f.subs(S.tau, S.tau_c)
    sv = sp.I * S.omega_c * S.tau_c
    q, qb = eigenfunction(states, sv), eigenfunction(states, -sv)
    g = f.subs({x: _h1 * q[x] + _h3 * qb[x] for x in q}, simultaneous=True)
    return sp.diff(g, _h1, 2, _h3, 1).subs({_h1: 0, _h3: 0})


def cubic_coefficient(cubic: sp.Expr, chi: sp.Expr) -> sp.Expr:
    """Delta = C(q, q, conj q) / (2 chi'(i Omega)), Omega = omega_c tau_c."""
    chi_prime = sp.diff(chi, s_T).subs({S.tau: S.tau_c, s_T: sp.I * S.omega_c * S.tau_c})
    return cubic / (2 * chi_prime)


_STATES = (R.x_0, R.x_1, R.x_2, R.v_2)  # the states of (22)


@cache
def scaled_characteristic_function() -> sp.Expr:
    """chi(s) = s^2 - sum_i (df/dx_i)(0) q_i(s), the characteristic function of the scaled DDE
    from the linearisation of the full right-hand side f (physical parameters, delay tau)."""
    return characteristic_from_linearisation(R.scaled_acceleration(), _STATES)


@cache
def resonant_cubic() -> sp.Expr:
    """C(q, q, conj q) of the full right-hand side (22) (:func:`resonant_cubic_of`)."""
    return sp.simplify(resonant_cubic_of(R.scaled_acceleration(), _STATES))


@cache
def hopf_coefficients_direct() -> tuple[sp.Expr, sp.Expr]:
    """(gamma, Delta) by the independent route, as functions of omega_c, tau_c and the
    physical parameters (k_t, mg, l, J_A, k_f, F, P, D, alpha)."""
    from derive import linear as L

    par = L.derived_parameters()
    dl_dtau = Fq.root_sensitivity().subs(par).subs({S.lam: sp.I * S.omega_c, S.tau: S.tau_c})
    gamma = sp.I * S.omega_c + S.tau_c * dl_dtau
    return gamma, cubic_coefficient(resonant_cubic(), scaled_characteristic_function())
