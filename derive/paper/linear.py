"""Stages 3 and 4 -- linearisation (6), normalisation (7), characteristic function (8)-(14).

Everything is obtained from the reduced equation (3) with the control law (5): the linear part
by a first-order Taylor expansion in the state, the characteristic function by the exponential
ansatz phi(t) = exp(lambda t) applied through the table of delayed signals of the model.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S
from derive.models import body as B
from derive.paper import model as M
from derive.paper import reduction as R

#: state symbols of the DDE (3)+(5) after M_f has been eliminated by (4)
STATE = (M.phi_ddot, M.phi, M.phi_tau1, M.phi_dot_tau2, R.phi_tau3)


@cache
def _full_equation() -> sp.Expr:
    """(3) with Q from (5) and M_tau3 = k_f r_0 phi(t - tau) from (4), as ``expr = 0``."""
    eq = R.reduced_equation().subs(M.Q, M.control_torque())
    return eq.subs(M.M_tau3, R.foot_moment().subs(M.phi, R.phi_tau3))


def _linear_part(expr: sp.Expr, states: tuple[sp.Symbol, ...]) -> sp.Expr:
    zero = {x: 0 for x in states}
    return sp.Add(*[sp.simplify(sp.diff(expr, x).subs(zero)) * x for x in states])


@cache
def linearised_equation() -> sp.Expr:
    """(6): J_A phi'' + (k_t - k_t r_0 - m g l) phi + K_p phi(t-2tau) + K_d phi'(t-2tau)
    + K_f M_f(t-tau) = 0, with sin(phi) ~ phi and tanh(u) ~ u (expressed in phi(t - tau))."""
    return _linear_part(_full_equation(), STATE)


@cache
def normalised_equation() -> sp.Expr:
    """(7) in the physical parameters: (6) divided by J_A, gains through P, D, F."""
    eq = sp.expand(linearised_equation() / S.J_A).subs(M.gain_normalisation())
    return sp.expand(eq)


@cache
def derived_parameters() -> dict[sp.Symbol, sp.Expr]:
    """a, b (after (7)), r_0 (after (3)) and F_r = F k_f r_0 (after (23)).

    The body's (:func:`derive.models.body.derived_parameters`), checked against (7): -(a + b)
    must be the coefficient of phi in (7) and F_r that of phi(t - tau).
    """
    eq = normalised_equation()
    par = B.derived_parameters()
    if sp.simplify(-eq.coeff(M.phi) - (par[S.a] + par[S.b])) != 0:
        raise ArithmeticError("the coefficient of phi in (7) is not -(a + b)")
    if sp.simplify(eq.coeff(R.phi_tau3) - par[S.F_r]) != 0:
        raise ArithmeticError("the coefficient of phi(t - tau) in (7) is not F k_f r_0")
    return par


@cache
def named_normalised_equation() -> sp.Expr:
    """(7) written with the paper's names: phi'' - (a + b) phi + P phi_tau1 + D phi'_tau2
    + F M_tau3 = 0, M_tau3 = k_f r_0 phi(t - tau).

    Each coefficient of the derived (7) is checked against its name before it is renamed, so
    a wrong split would raise here rather than silently change the equation.
    """
    eq = normalised_equation()
    par = derived_parameters()
    names = {
        M.phi_ddot: sp.Integer(1),
        M.phi: -(S.a + S.b),
        M.phi_tau1: S.P,
        M.phi_dot_tau2: S.D,
        R.phi_tau3: S.F * S.k_f * S.r_0,
    }
    out = sp.Integer(0)
    for state, name in names.items():
        if sp.simplify(eq.coeff(state) - name.subs(par)) != 0:
            raise ArithmeticError(f"coefficient of {state} in (7) is not {name}")
        out += name * state
    if sp.simplify(eq - sp.Add(*[eq.coeff(x) * x for x in names])) != 0:
        raise ArithmeticError("(7) has terms beyond the five states")
    return out


@cache
def exponential_ansatz() -> dict[sp.Symbol, sp.Expr]:
    """phi(t) = exp(lambda t), divided by exp(lambda t): what each state becomes.

    Delayed signals come from the model's delay table: phi_tau1 = phi(t - tau_1) etc.
    """
    at_t = {M.phi: sp.Integer(1), M.phi_dot: S.lam, M.phi_ddot: S.lam**2}
    delays = M.delays()
    table = dict(M.delayed_signals())
    table[R.phi_tau3] = (M.phi, M.tau_3)
    return {
        **{k: v for k, v in at_t.items() if k in STATE},
        **{
            sym: at_t[signal] * sp.exp(-S.lam * delays[delay])
            for sym, (signal, delay) in table.items()
            if sym in STATE
        },
    }


@cache
def characteristic_function() -> sp.Expr:
    """(8): D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}
    + F k_f r_0 e^{-lambda tau}."""
    return sp.expand(named_normalised_equation().subs(exponential_ansatz()))


@cache
def characteristic_function_physical() -> sp.Expr:
    """(8) with a, b, r_0 written out in the physical parameters."""
    return characteristic_function().subs(derived_parameters())


@cache
def shifted_characteristic_function() -> sp.Expr:
    """(9): e^{lambda tau} D(lambda), whose exponentials are only e^{+-lambda tau}."""
    return sp.expand(sp.powsimp(sp.expand(sp.exp(S.lam * S.tau) * characteristic_function())))


@cache
def imaginary_axis_parts() -> tuple[sp.Expr, sp.Expr]:
    """(10) and (11): real and imaginary parts of (9) at lambda = i omega."""
    expr = shifted_characteristic_function().subs(S.lam, sp.I * S.omega)
    re, im = sp.expand_complex(expr).as_real_imag()
    return sp.collect(sp.expand(re), [sp.cos(S.omega * S.tau), sp.sin(S.omega * S.tau)]), \
        sp.collect(sp.expand(im), [sp.cos(S.omega * S.tau), sp.sin(S.omega * S.tau)])


@cache
def static_boundary() -> sp.Expr:
    """(12): the value of P at which lambda = 0 is a root (any D)."""
    (sol,) = sp.solve(characteristic_function().subs(S.lam, 0), S.P)
    return sol


@cache
def d_subdivision_curves() -> tuple[sp.Expr, sp.Expr]:
    """(13), (14): (P, D) on the boundary where lambda = i omega, omega != 0, is a root.

    (8) is linear in P and D; its real and imaginary parts at lambda = i omega are solved for
    them.
    """
    expr = sp.expand_complex(characteristic_function().subs(S.lam, sp.I * S.omega))
    re, im = expr.as_real_imag()
    sol = sp.solve([re, im], [S.P, S.D], dict=True)[0]
    return sp.simplify(sol[S.P]), sp.simplify(sol[S.D])
