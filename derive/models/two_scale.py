"""The method of multiple scales for any model, (24)-(36) of the paper in general form.

The machinery of the paper's section on the method of multiple scales, for a small-amplitude
equation of any delays: the two-scale expansion (26) at shifted arguments (28), the operator
d/dT = D_0 + epsilon D_1 (27), the orders in epsilon (29), the zeroth-order solution (30) and
the secular (e^{i Omega T_0}) part of the first order (31), solved for R'(T_1) in (32).
The amplitude equation (35) and the steady amplitude (36) depend only on Re gamma, Re Delta.

:func:`derive.models.derivation.hopf_coefficients_multiple_scales` applies it to a model
description; :mod:`derive.paper.multiple_scales` applies it to the paper's cubic equation (23).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from functools import cache

import sympy as sp

from derive import symbols as S

T0, T1 = sp.symbols("T_0 T_1", real=True)
X1 = sp.Function("x_1")  # x_1(T_0, T_1) of (26)
Ramp = sp.Function("R")  # complex amplitude R(T_1) of (30)
Rbar = sp.Function("Rbar")  # its conjugate
#: Omega = omega_c tau_c: the frequency in scaled time of the zeroth-order solution (30)
Omega = S.omega_c * S.tau_c
#: stands for e^{i Omega T_0} while the secular part is extracted
z = sp.Symbol("z")
#: placeholders for R'(T_1), R(T_1), Rbar(T_1) in the secular terms
Rdot, R, Rb = sp.symbols("Rdot R_ Rbar_")


def zeroth_order_solution() -> sp.Lambda:
    """(30): x_0 = R(T_1) e^{i Omega T_0} + conj, Omega = omega_c tau_c."""
    u, v = sp.symbols("u v", real=True)
    return sp.Lambda(
        (u, v), Ramp(v) * sp.exp(sp.I * Omega * u) + Rbar(v) * sp.exp(-sp.I * Omega * u)
    )


def two_scale(delay: int) -> sp.Expr:
    """x(T - delay) with the two-scale expansion (26), x_0 + epsilon x_1, at the shifted
    arguments (T_0 - delay, T_1 - epsilon delay) of (28).  x_0 is the zeroth-order solution
    (30), inserted before differentiating so that SymPy differentiates a concrete function of
    the shifted slow time."""
    x0 = zeroth_order_solution()
    return x0(T0 - delay, T1 - S.epsilon * delay) + S.epsilon * X1(
        T0 - delay, T1 - S.epsilon * delay
    )


def d_dT(expr: sp.Expr) -> sp.Expr:
    """(27): d/dT = D_0 + epsilon D_1."""
    return sp.diff(expr, T0) + S.epsilon * sp.diff(expr, T1)


def order(expr: sp.Expr, n: int) -> sp.Expr:
    """Coefficient of epsilon^n (Taylor, which is how (28) is obtained)."""
    return sp.expand((sp.diff(expr, S.epsilon, n).subs(S.epsilon, 0) / sp.factorial(n)).doit())


def _split_exponentials(expr: sp.Expr) -> sp.Expr:
    expr = expr.replace(sp.exp, lambda arg: sp.exp(sp.expand(arg)))
    expr = sp.expand(expr, power_exp=True)
    return expr.subs({sp.exp(sp.I * Omega * T0): z, sp.exp(-sp.I * Omega * T0): 1 / z})


def placeholders(expr: sp.Expr) -> sp.Expr:
    """R'(T_1), R(T_1), Rbar(T_1) replaced by the plain symbols :data:`Rdot`, :data:`R`,
    :data:`Rb`."""
    return expr.subs({sp.Derivative(Ramp(T1), T1): Rdot, Ramp(T1): R, Rbar(T1): Rb})


def resonant_part(expr: sp.Expr) -> sp.Expr:
    """The coefficient of e^{i Omega T_0} of an expression in the two-scale variables, with
    the placeholders of :func:`placeholders`."""
    return sp.expand(placeholders(_split_exponentials(expr))).coeff(z, 1)


def secular_terms(small_amplitude: sp.Expr) -> sp.Expr:
    """(31): the e^{i Omega T_0} part of the O(epsilon) equation of ``small_amplitude`` (an
    ``expr = 0`` in which the states are already two-scale expansions), with x_1 dropped: the
    operator acting on it is the zeroth-order one, and the secular condition is that the
    right-hand side has no e^{i Omega T_0} component."""
    u, v = sp.symbols("u v", real=True)
    first = order(small_amplitude, 1).subs(X1, sp.Lambda((u, v), 0)).doit()
    return resonant_part(first)


def state_expansion(kind: str, delay: int) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The two-scale expansion of one state of a small-amplitude equation to first order,
    by hand: (up, down, first) with x = up e^{i Omega T_0} + down e^{-i Omega T_0} +
    epsilon (first e^{i Omega T_0} + non-resonant terms) + O(epsilon^2), x_1 dropped.

    ``kind`` is "x" (x(T - n)), "v" (its d/dT) or "w" (its d^2/dT^2), ``delay`` = n.  With
    x_0(T_0 - n, T_1 - epsilon n) of (28), (30) and d/dT = D_0 + epsilon D_1 of (27), the
    first order is -n R' (x), (1 - i n Omega) R' (v), (2 i Omega + n Omega^2) R' (w), times
    e^{-i n Omega}; written in the placeholders of :func:`placeholders`."""
    p = {"x": 0, "v": 1, "w": 2}[kind]
    n = delay
    io = sp.I * Omega
    shift, back = (sp.exp(-sp.I * n * Omega), sp.exp(sp.I * n * Omega)) if n else (1, 1)
    up = R * shift * io**p
    down = Rb * back * (-io) ** p
    first = {0: -n, 1: 1 - n * io, 2: 2 * io - n * io**2}[p] * Rdot * shift
    return up, down, first


def _resonant_product(parts: list[tuple[sp.Expr, sp.Expr]]) -> sp.Expr:
    """The e^{i Omega T_0} coefficient of prod (up_i e^{i Omega T_0} + down_i e^{-i Omega T_0})."""
    k = len(parts)
    if k % 2 == 0:
        return sp.Integer(0)
    terms = []
    for downs in itertools.combinations(range(k), (k - 1) // 2):
        terms.append(sp.Mul(*[parts[i][1] if i in downs else parts[i][0] for i in range(k)]))
    return sp.Add(*terms)


def secular_terms_of_polynomial(small_amplitude: sp.Expr, states: Sequence[sp.Symbol]
                                ) -> sp.Expr | None:
    """(31) as :func:`secular_terms` gives it, for a small-amplitude equation that is a
    polynomial in ``states`` (symbols x_n, v_n, w_n) and epsilon, linear in the states at
    O(1), expanded: each state's expansion from :func:`state_expansion`, the O(epsilon) part of each
    term (the O(1) factors of an epsilon term; the first order of the one state of an O(1)
    term) and its resonant part, summed.  Expanded (:func:`secular_coefficients` does it), the
    same expression as substituting the two-scale expansions into the whole equation and
    differentiating (3-9 s for a model), in about a second.  None if the equation is not of
    that form (then use :func:`secular_terms`)."""
    parts = {s: state_expansion(s.name[0], int(s.name[2:])) for s in states}
    out = []
    for term in sp.Add.make_args(small_amplitude):
        powers = term.as_powers_dict()
        order_eps = sp.sympify(powers.get(S.epsilon, 0))
        factors = [b for b, e in powers.items() if b in parts for _ in range(int(e))]
        coeff = term / (sp.Mul(*factors) * S.epsilon**order_eps)
        if not (order_eps.is_Integer and order_eps >= 0) or coeff.has(S.epsilon, *parts):
            return None
        if order_eps == 1:
            out.append(coeff * _resonant_product([parts[f][:2] for f in factors]))
        elif order_eps == 0 and factors:
            if len(factors) != 1:
                return None
            out.append(coeff * parts[factors[0]][2])
    return sp.Add(*out)


def secular_coefficients(secular: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(coefficient of R'(T_1), of mu_1 R, of R^2 Rbar) of the secular terms (31); raises if
    anything else is left."""
    sec = sp.expand(secular)
    rdot = sec.coeff(Rdot)
    mu = sec.coeff(S.mu_1).coeff(R)
    cubic = sec.coeff(R, 2).coeff(Rb)
    # every term of the expanded sum is one of the three monomials times a factor free of
    # R', mu_1, R and Rbar (term by term: expanding sec minus the three products again took
    # as long as the expansion itself)
    rest = [t for t in sp.Add.make_args(sec) if _secular_monomial(t) not in _SECULAR_MONOMIALS]
    if rest:
        raise ArithmeticError(f"(31) has terms beyond R', mu_1 R and R^2 Rbar: {sp.Add(*rest)}")
    return rdot, mu, cubic


#: the powers of (R', mu_1, R, Rbar) of the terms of (31): R', mu_1 R, R^2 Rbar
_SECULAR_MONOMIALS = {(1, 0, 0, 0), (0, 1, 1, 0), (0, 0, 2, 1)}


def _secular_monomial(term: sp.Expr) -> tuple[object, ...] | None:
    """The powers of (R', mu_1, R, Rbar) in one term of an expanded sum; None if they also
    occur in another factor (inside a function, say)."""
    syms = (Rdot, S.mu_1, R, Rb)
    powers = term.as_powers_dict()
    mono = tuple(powers.get(x, 0) for x in syms)
    if (term / sp.Mul(*[x**p for x, p in zip(syms, mono, strict=True)])).has(*syms):
        return None
    return mono


# --- (34)-(36) ------------------------------------------------------------------------------
rho = sp.Symbol("rho", nonnegative=True)  # amplitude of phi, (34)
re_gamma, re_delta = sp.symbols("Re_gamma Re_Delta", real=True)


@cache
def amplitude_equation() -> sp.Expr:
    """(35): d rho / dT = (Re gamma mu + Re Delta rho^2 / 4) rho, in the scaled time T.

    From (32) with R = rho e^{i psi} / (2 sqrt(epsilon)) (34), mu = epsilon mu_1 and
    d/dT = epsilon d/dT_1; returned as the right-hand side for d rho/dT.
    """
    psi = sp.Symbol("psi", real=True)
    g_re, g_im, d_re, d_im = sp.symbols("g_re g_im d_re d_im", real=True)
    Rv = rho * sp.exp(sp.I * psi) / (2 * sp.sqrt(S.epsilon))
    Rbv = rho * sp.exp(-sp.I * psi) / (2 * sp.sqrt(S.epsilon))
    rhs = (g_re + sp.I * g_im) * Rv * S.mu_1 + (d_re + sp.I * d_im) * Rv**2 * Rbv
    # d/dT_1 of R = (rho' + i rho psi') e^{i psi} / (2 sqrt eps): real part gives rho'
    drho_dT1 = sp.expand(sp.re(sp.expand(rhs * sp.exp(-sp.I * psi) * 2 * sp.sqrt(S.epsilon))))
    drho_dT = sp.expand(S.epsilon * drho_dT1).subs(S.mu_1, S.mu / S.epsilon)
    return sp.expand(drho_dT.subs({g_re: re_gamma, d_re: re_delta}))


@cache
def steady_amplitude() -> sp.Expr:
    """(36): the non-trivial equilibrium of (35), rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta)."""
    sols = [r for r in sp.solve(sp.expand(amplitude_equation() / rho), rho) if r != 0]
    positive = [r for r in sols if sp.simplify(r.subs({re_gamma: 1, re_delta: -1, S.mu: 1})) > 0]
    (sol,) = positive
    return sol.subs(S.mu, S.tau - S.tau_c)


# --- the criticality boundary: Re Delta = A + B / alpha^2 -----------------------------------
#: A and B of Re Delta = A + B/alpha^2 (geometric and saturation parts, scaled time)
re_delta_geometric, re_delta_saturation = sp.symbols("Re_Delta_geometric Re_Delta_saturation",
                                                     real=True)


@cache
def bautin_limit() -> sp.Expr:
    """The torque limit alpha_B > 0 at which Re Delta = A + B/alpha^2 vanishes (a Bautin
    point): sqrt(-B/A), a real number only where A B < 0 (supercritical below alpha_B for
    A > 0 > B, above it for A < 0 < B)."""
    a = sp.Symbol("alpha_", positive=True)
    sols = sp.solve(re_delta_geometric + re_delta_saturation / a**2, a)
    (sol,) = [r for r in sols
              if r.subs({re_delta_geometric: 1, re_delta_saturation: -1}) > 0]
    return sol
