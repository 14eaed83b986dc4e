"""Stage 7 -- the method of multiple scales (24)-(36), carried out by SymPy.

Starting from the cubic equation (23) (coefficient symbols rho_g, p_ijk), this module
substitutes the small-amplitude scaling (24), the two-scale expansion (26) with the operators
(27) and the delayed terms (28), collects the orders epsilon^0 and epsilon^1 (29), inserts the
solution (30) of the zeroth order, and sets the secular (e^{i Omega T_0}) part of the first
order to zero (31).  Solving that for R'(T_1) gives gamma and Delta of (32), (33); the
amplitude equation (35) and the steady amplitude (36) follow.

The machinery of the method (the expansion, the operators, the secular projection, (35),
(36)) is the one every model uses, :mod:`derive.models.two_scale`; this module applies it to
the paper's own cubic equation (23).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S
from derive.models import two_scale as TS
from derive.paper import nonlinear as N
from derive.paper import reduction as R

Omega = TS.Omega
_Rd, _R, _Rb = TS.Rdot, TS.R, TS.Rb
#: (35), (36): the same for every model
rho, re_gamma, re_delta = TS.rho, TS.re_gamma, TS.re_delta
amplitude_equation = TS.amplitude_equation
steady_amplitude = TS.steady_amplitude


@cache
def small_amplitude_equation() -> sp.Expr:
    """(25): (23) with phi = sqrt(epsilon) x and mu = epsilon mu_1 (24), divided by sqrt(eps),
    up to O(epsilon).  Returned as ``expr = 0`` in the states of :mod:`derive.paper.nonlinear`."""
    lhs, rhs = N.cubic_equation_23()
    h = sp.Symbol("h", positive=True)  # h = sqrt(epsilon)
    states = (*N.SCALED_STATE, N.x_ddot)
    expr = (lhs - rhs).subs({x: h * x for x in states}, simultaneous=True)
    expr = sp.expand(expr.subs(S.mu, h**2 * S.mu_1) / h)
    expr = sp.series(expr, h, 0, 3).removeO()
    return sp.expand(expr.subs(h, sp.sqrt(S.epsilon)))


@cache
def _two_scale_equation() -> sp.Expr:
    """(25) with (26)-(28) and (30) inserted."""
    ansatz = {
        R.x_0: TS.two_scale(0),
        R.x_1: TS.two_scale(1),
        R.x_2: TS.two_scale(2),
        R.v_2: TS.d_dT(TS.two_scale(2)),
        N.x_ddot: TS.d_dT(TS.d_dT(TS.two_scale(0))),
    }
    return small_amplitude_equation().subs(ansatz, simultaneous=True)


@cache
def perturbation_equations() -> tuple[sp.Expr, sp.Expr]:
    """(29) with (30) inserted: the O(epsilon^0) and O(epsilon^1) equations, ``expr = 0``.

    The zeroth order is R chi(i Omega) e^{i Omega T_0} + conj, chi being the characteristic
    function of (23) in scaled time; the first order holds x_1 (at shifted arguments), R(T_1)
    and R'(T_1).
    """
    expr = _two_scale_equation()
    return TS.order(expr, 0), TS.order(expr, 1)


@cache
def zeroth_order_resonance() -> sp.Expr:
    """Coefficient of R e^{i Omega T_0} at O(epsilon^0): chi(i Omega), zero at the Hopf
    point (the scaled-time form of (8), chi(s) = tau_c^2 D(s / tau_c))."""
    zeroth, _ = perturbation_equations()
    return TS.resonant_part(zeroth).coeff(_R)


@cache
def secular_terms() -> sp.Expr:
    """(31): the coefficient of e^{i Omega T_0} in the O(epsilon) equation after (30).

    Linear in R'(T_1), mu_1 R(T_1) and R^2 Rbar; written with the placeholders Rdot, R_, Rbar_.
    x_1 drops out: the operator acting on it is the zeroth-order one, and the secular condition
    is that the right-hand side has no e^{i Omega T_0} component.
    """
    return TS.secular_terms(_two_scale_equation())


@cache
def hopf_coefficients() -> tuple[sp.Expr, sp.Expr]:
    """(32), (33): gamma and Delta in R'(T_1) = gamma R mu_1 + Delta R^2 Rbar.

    Functions of omega_c, tau_c, a, b, P, D, F_r and the coefficient symbols rho_g, p_ijk.
    Both are in the scaled time T = t/tau of (22); gamma is per unit of mu (s).
    """
    rdot_coeff, mu_coeff, cubic_coeff = TS.secular_coefficients(secular_terms())
    return -mu_coeff / rdot_coeff, -cubic_coeff / rdot_coeff
