"""Stage 6 -- the cubic equation (23) in scaled time T = t/tau (22), with rho_g and the ten
p_ijk obtained by Taylor expansion of sin and tanh of the actual control law (5), and the
linear coefficients expanded in tau = tau_c + mu as in (20), (21)."""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S
from derive.paper import linear as L
from derive.paper import reduction as R

#: the states of the scaled equation, as in (23): x(T), x(T-1), x(T-2), x'(T-2)
SCALED_STATE = (R.x_0, R.x_1, R.x_2, R.v_2)
#: x''(T)
x_ddot = sp.Symbol("ddx_0", real=True)
_h = sp.Symbol("h", positive=True)  # amplitude bookkeeping for the Taylor expansion


def _taylor_term(expr: sp.Expr, order: int) -> sp.Expr:
    """Homogeneous part of degree ``order`` of ``expr`` in the scaled states."""
    scaled = expr.subs({x: _h * x for x in SCALED_STATE}, simultaneous=True)
    term = sp.diff(scaled, _h, order).subs(_h, 0) / sp.factorial(order)
    return sp.expand(sp.simplify(term))


@cache
def linear_part() -> sp.Expr:
    """Linear part of x'' = f(x) in scaled time, physical parameters, delay tau."""
    return _taylor_term(R.scaled_acceleration(), 1)


@cache
def quadratic_part() -> sp.Expr:
    """Quadratic part (zero: sin and tanh are odd)."""
    return _taylor_term(R.scaled_acceleration(), 2)


@cache
def cubic_part() -> sp.Expr:
    """Cubic part of x'' = f(x): the right-hand side of (23) before it is named."""
    return _taylor_term(R.scaled_acceleration(), 3)


@cache
def geometric_coefficient() -> sp.Expr:
    """rho_g of (23): coefficient of x^3(T), from sin(phi) ~ phi - phi^3/6 (21), at tau_c."""
    return sp.factor(sp.Poly(cubic_part(), *SCALED_STATE).coeff_monomial(R.x_0**3)).subs(
        S.tau, S.tau_c
    )


@cache
def saturation_coefficients() -> dict[tuple[int, int, int], sp.Expr]:
    """p_ijk of (23): coefficient of x^i(T-2) x'^j(T-2) x^k(T-1), from tanh (21), at tau_c.

    Written with F_r = F k_f r_0 where k_f, k_t appear only through it.
    """
    poly = sp.Poly(cubic_part(), *SCALED_STATE)
    fr = L.derived_parameters()[S.F_r]
    out = {}
    for (i, j, kk) in S.P_IJK_INDICES:
        c = sp.factor(poly.coeff_monomial(R.x_2**i * R.v_2**j * R.x_1**kk))
        c = sp.factor(c.subs(S.F, S.F_r / (fr / S.F)))
        out[(i, j, kk)] = c.subs(S.tau, S.tau_c)
    return out


@cache
def cubic_structure_check() -> None:
    """The cubic part has exactly the monomials of (23) and no quadratic part; raises if not."""
    if quadratic_part() != 0:
        raise ArithmeticError("(23): unexpected quadratic terms")
    poly = sp.Poly(cubic_part(), *SCALED_STATE)
    allowed = {(3, 0, 0, 0)} | {(0, kk, i, j) for (i, j, kk) in S.P_IJK_INDICES}
    extra = set(poly.monoms()) - allowed
    if extra:
        raise ArithmeticError(f"(23): unexpected cubic monomials {extra}")


@cache
def named_linear_part() -> sp.Expr:
    """Linear part of (23) in the paper's names, at delay tau (before tau = tau_c + mu):
    tau D x'(T-2) + tau^2 [P x(T-2) - (a + b) x(T) + F_r x(T-1)]  (the left-hand side, so
    minus the linear part of f).  Checked against the derived linear part."""
    named = S.tau * S.D * R.v_2 + S.tau**2 * (
        S.P * R.x_2 - (S.a + S.b) * R.x_0 + S.F_r * R.x_1
    )
    par = L.derived_parameters()
    diff = sp.simplify(named.subs(par) + linear_part())
    if diff != 0:
        raise ArithmeticError(f"(23) linear part disagrees with (7): {diff}")
    return named


@cache
def linear_coefficients_23() -> tuple[sp.Expr, sp.Expr]:
    """(23): the factors (tau_c + mu) of D x'(T-2) and (tau_c^2 + 2 mu tau_c) of the bracket,
    as first-order expansions in mu of tau and tau^2 with tau = tau_c + mu (20), (21)."""
    named_linear_part()  # raises if the named form is wrong
    first = lambda e: sp.series(e.subs(S.tau, S.tau_c + S.mu), S.mu, 0, 2).removeO()  # noqa: E731
    return sp.expand(first(S.tau)), sp.expand(first(S.tau**2))


@cache
def cubic_equation_23() -> tuple[sp.Expr, sp.Expr]:
    """(23) as (left-hand side, right-hand side) with the coefficient *symbols* rho_g, p_ijk.

    lhs = x'' + (tau_c + mu) D x'(T-2) + (tau_c^2 + 2 mu tau_c)[P x(T-2) - (a+b) x + F_r x(T-1)]
    rhs = rho_g x^3 + sum p_ijk x^i(T-2) x'^j(T-2) x^k(T-1)
    """
    cubic_structure_check()
    c_vel, c_stiff = linear_coefficients_23()
    lhs = x_ddot + c_vel * S.D * R.v_2 + c_stiff * (
        S.P * R.x_2 - (S.a + S.b) * R.x_0 + S.F_r * R.x_1
    )
    rhs = S.rho_g * R.x_0**3 + sp.Add(
        *[S.p_ijk[(i, j, kk)] * R.x_2**i * R.v_2**j * R.x_1**kk for (i, j, kk) in S.P_IJK_INDICES]
    )
    return lhs, rhs
