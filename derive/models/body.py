"""The body every model shares: the pendulum on a compliant foot, (1)-(4) of the paper.

A model description (:mod:`derive.models.description`) adds only its control torque Q; the
mechanics are the same for every model:

* (1), (2): the equations of motion of the body and the foot;
* (3): the reduced equation, the foot inertia neglected (J_1 = 0) and theta eliminated;
* (4): the foot spring moment M_f = k_f r_0 phi, the signal of foot-pressure feedback;
* the derived parameters a, b (after (7)), r_0 (after (3)): with them the linear part of (3)
  without Q reads phi'' = (a + b) phi.

Pure SymPy; the paper's own stage modules (:mod:`derive.paper`) take these from here.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S

# --- state symbols at time t ----------------------------------------------------------------
phi = sp.Symbol("varphi", real=True)  # body sway angle from the vertical
phi_dot = sp.Symbol("dvarphi", real=True)
phi_ddot = sp.Symbol("ddvarphi", real=True)
theta = sp.Symbol("theta", real=True)  # foot angle from the horizontal
theta_ddot = sp.Symbol("ddtheta", real=True)
Q = sp.Symbol("Q", real=True)  # active control torque
M_f = sp.Symbol("M_f", real=True)  # moment of the foot contact force about the ankle


@cache
def equations_of_motion() -> tuple[sp.Expr, sp.Expr]:
    """Equations (1) and (2), each as ``lhs - rhs`` (= 0).

    (1)  J_A phi'' + k_t (phi - theta) - m g l sin(phi) = -Q
    (2)  J_1 theta'' - k_t (phi - theta) + k_f theta = 0
    """
    eq1 = S.J_A * phi_ddot + S.k_t * (phi - theta) - S.mg * S.l * sp.sin(phi) + Q
    eq2 = S.J_1 * theta_ddot - S.k_t * (phi - theta) + S.k_f * theta
    return eq1, eq2


@cache
def foot_spring_moment() -> sp.Expr:
    """Moment of the foot contact force about the ankle: the torsional spring k_f theta."""
    return S.k_f * theta


@cache
def foot_angle() -> sp.Expr:
    """theta as a function of phi from (2) with the foot inertia neglected (J_1 = 0)."""
    _, eq2 = equations_of_motion()
    (sol,) = sp.solve(eq2.subs(S.J_1, 0), theta)
    return sp.simplify(sol)


@cache
def stiffness_ratio() -> sp.Expr:
    """r_0 = theta/phi = k_t/(k_f + k_t), defined after (3)."""
    return sp.simplify(foot_angle() / phi)


@cache
def foot_moment() -> sp.Expr:
    """(4): M_f(t) = k_f r_0 phi(t), the foot spring moment with theta eliminated."""
    return sp.factor(foot_spring_moment().subs(theta, foot_angle()))


@cache
def reduced_equation() -> sp.Expr:
    """(3): J_A phi'' + k_t (1 - r_0) phi - m g l sin(phi) + Q = 0 (r_0 written out)."""
    eq1, _ = equations_of_motion()
    return eq1.subs(theta, foot_angle())


@cache
def plant_acceleration() -> sp.Expr:
    """phi'' of (3) for a given active torque Q: the plant alone."""
    (acc,) = sp.solve(reduced_equation(), phi_ddot)
    return acc


@cache
def derived_parameters() -> dict[sp.Symbol, sp.Expr]:
    """a, b (after (7)), r_0 (after (3)) and F_r = F k_f r_0 (after (23)).

    a + b is the coefficient of phi in the linearisation of (3) at Q = 0, divided by J_A
    (phi'' = (a + b) phi); the split follows the paper: a is the part that does not depend on
    the foot, a = lim_{k_f -> oo} (a + b), and b is the rest.  F_r is the foot-pressure gain
    F times the coefficient k_f r_0 of the foot moment (4).
    """
    lin = sp.diff(plant_acceleration().subs(Q, 0), phi).subs(phi, 0)
    a_plus_b = sp.simplify(lin)
    a_expr = sp.simplify(sp.limit(a_plus_b, S.k_f, sp.oo))
    b_expr = sp.factor(sp.simplify(a_plus_b - a_expr))
    return {
        S.a: a_expr,
        S.b: b_expr,
        S.r_0: stiffness_ratio(),
        S.F_r: sp.factor(S.F * foot_moment() / phi),
    }
