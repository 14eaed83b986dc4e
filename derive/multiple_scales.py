"""Stage 7 -- the method of multiple scales (24)-(36), carried out by SymPy.

Starting from the cubic equation (23) (coefficient symbols rho_g, p_ijk), this module
substitutes the small-amplitude scaling (24), the two-scale expansion (26) with the operators
(27) and the delayed terms (28), collects the orders epsilon^0 and epsilon^1 (29), inserts the
solution (30) of the zeroth order, and sets the secular (e^{i Omega T_0}) part of the first
order to zero (31).  Solving that for R'(T_1) gives gamma and Delta of (32), (33); the
amplitude equation (35) and the steady amplitude (36) follow.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import nonlinear as N
from derive import reduction as R
from derive import symbols as S

T0, T1 = sp.symbols("T_0 T_1", real=True)
X1 = sp.Function("x_1")  # x_1(T_0, T_1) of (26)
Ramp = sp.Function("R")  # complex amplitude R(T_1) of (30)
Rbar = sp.Function("Rbar")  # its conjugate
#: Omega = omega_c tau_c: the frequency in scaled time of the zeroth-order solution (30)
Omega = S.omega_c * S.tau_c
_z = sp.Symbol("z")  # stands for e^{i Omega T_0} while the secular part is extracted
_Rd, _R, _Rb = sp.symbols("Rdot R_ Rbar_")  # placeholders for R'(T_1), R(T_1), Rbar(T_1)


@cache
def small_amplitude_equation() -> sp.Expr:
    """(25): (23) with phi = sqrt(epsilon) x and mu = epsilon mu_1 (24), divided by sqrt(eps),
    up to O(epsilon).  Returned as ``expr = 0`` in the states of :mod:`derive.nonlinear`."""
    lhs, rhs = N.cubic_equation_23()
    h = sp.Symbol("h", positive=True)  # h = sqrt(epsilon)
    states = (*N.SCALED_STATE, N.x_ddot)
    expr = (lhs - rhs).subs({x: h * x for x in states}, simultaneous=True)
    expr = sp.expand(expr.subs(S.mu, h**2 * S.mu_1) / h)
    expr = sp.series(expr, h, 0, 3).removeO()
    return sp.expand(expr.subs(h, sp.sqrt(S.epsilon)))


def zeroth_order_solution() -> sp.Lambda:
    """(30): x_0 = R(T_1) e^{i Omega T_0} + conj, Omega = omega_c tau_c."""
    u, v = sp.symbols("u v", real=True)
    return sp.Lambda(
        (u, v), Ramp(v) * sp.exp(sp.I * Omega * u) + Rbar(v) * sp.exp(-sp.I * Omega * u)
    )


def _two_scale(delay: int) -> sp.Expr:
    """x(T - delay) with the two-scale expansion (26), x_0 + epsilon x_1, at the shifted
    arguments (T_0 - delay, T_1 - epsilon delay) of (28).  x_0 is the zeroth-order solution
    (30), inserted before differentiating so that SymPy differentiates a concrete function of
    the shifted slow time."""
    x0 = zeroth_order_solution()
    return x0(T0 - delay, T1 - S.epsilon * delay) + S.epsilon * X1(
        T0 - delay, T1 - S.epsilon * delay
    )


def _d_dt(expr: sp.Expr) -> sp.Expr:
    """(27): d/dT = D_0 + epsilon D_1."""
    return sp.diff(expr, T0) + S.epsilon * sp.diff(expr, T1)


def _order(expr: sp.Expr, n: int) -> sp.Expr:
    """Coefficient of epsilon^n (Taylor, which is how (28) is obtained)."""
    return sp.expand((sp.diff(expr, S.epsilon, n).subs(S.epsilon, 0) / sp.factorial(n)).doit())


@cache
def perturbation_equations() -> tuple[sp.Expr, sp.Expr]:
    """(29) with (30) inserted: the O(epsilon^0) and O(epsilon^1) equations, ``expr = 0``.

    The zeroth order is R chi(i Omega) e^{i Omega T_0} + conj, chi being the characteristic
    function of (23) in scaled time; the first order holds x_1 (at shifted arguments), R(T_1)
    and R'(T_1).
    """
    ansatz = {
        R.x_0: _two_scale(0),
        R.x_1: _two_scale(1),
        R.x_2: _two_scale(2),
        R.v_2: _d_dt(_two_scale(2)),
        N.x_ddot: _d_dt(_d_dt(_two_scale(0))),
    }
    expr = small_amplitude_equation().subs(ansatz, simultaneous=True)
    return _order(expr, 0), _order(expr, 1)


def _split_exponentials(expr: sp.Expr) -> sp.Expr:
    expr = expr.replace(sp.exp, lambda arg: sp.exp(sp.expand(arg)))
    expr = sp.expand(expr, power_exp=True)
    return expr.subs({sp.exp(sp.I * Omega * T0): _z, sp.exp(-sp.I * Omega * T0): 1 / _z})


def _placeholders(expr: sp.Expr) -> sp.Expr:
    return expr.subs({sp.Derivative(Ramp(T1), T1): _Rd, Ramp(T1): _R, Rbar(T1): _Rb})


@cache
def zeroth_order_resonance() -> sp.Expr:
    """Coefficient of R e^{i Omega T_0} at O(epsilon^0): chi(i Omega), zero at the Hopf
    point (the scaled-time form of (8), chi(s) = tau_c^2 D(s / tau_c))."""
    zeroth, _ = perturbation_equations()
    return sp.expand(_placeholders(_split_exponentials(zeroth)).coeff(_z, 1).coeff(_R))


@cache
def secular_terms() -> sp.Expr:
    """(31): the coefficient of e^{i Omega T_0} in the O(epsilon) equation after (30).

    Linear in R'(T_1), mu_1 R(T_1) and R^2 Rbar; written with the placeholders Rdot, R_, Rbar_.
    x_1 drops out: the operator acting on it is the zeroth-order one, and the secular condition
    is that the right-hand side has no e^{i Omega T_0} component.
    """
    _, first = perturbation_equations()
    u, v = sp.symbols("u v", real=True)
    expr = first.subs(X1, sp.Lambda((u, v), 0)).doit()
    expr = _placeholders(_split_exponentials(expr))
    return sp.expand(expr).coeff(_z, 1)


@cache
def hopf_coefficients() -> tuple[sp.Expr, sp.Expr]:
    """(32), (33): gamma and Delta in R'(T_1) = gamma R mu_1 + Delta R^2 Rbar.

    Functions of omega_c, tau_c, a, b, P, D, F_r and the coefficient symbols rho_g, p_ijk.
    Both are in the scaled time T = t/tau of (22); gamma is per unit of mu (s).
    """
    sec = sp.expand(secular_terms())
    rdot_coeff = sec.coeff(_Rd)
    mu_coeff = sec.coeff(S.mu_1).coeff(_R)
    cubic_coeff = sec.coeff(_R, 2).coeff(_Rb)
    rest = sp.expand(sec - rdot_coeff * _Rd - mu_coeff * S.mu_1 * _R - cubic_coeff * _R**2 * _Rb)
    if rest != 0:
        raise ArithmeticError(f"(31) has terms beyond R', mu_1 R and R^2 Rbar: {rest}")
    gamma = -mu_coeff / rdot_coeff
    delta = -cubic_coeff / rdot_coeff
    return gamma, delta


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
