"""Stage 2 -- J_1 = 0, eliminate theta: the reduced equation (3), r_0 and the foot moment (4)."""

from __future__ import annotations

import pathlib
from functools import cache

import sympy as sp

from derive import symbols as S
from derive.cache import cached, derivation_sources
from derive.models import body as B
from derive.paper import model as M

#: (3), (4) and r_0: the body every model shares
foot_angle = B.foot_angle
stiffness_ratio = B.stiffness_ratio
foot_moment = B.foot_moment
reduced_equation = B.reduced_equation


@cache
def reduced_stiffness() -> sp.Expr:
    """Coefficient of phi in (3) from the ankle spring: k_t (1 - r_0)."""
    return sp.factor(sp.expand(reduced_equation()).coeff(M.phi))


@cache
def angular_acceleration() -> sp.Expr:
    """phi'' of the full nonlinear DDE (3) + (5) with the delays of the paper.

    A function of phi, phi_tau1 = phi(t - 2 tau), phi'_tau2 = phi'(t - 2 tau) and
    M_tau3 = M_f(t - tau) = k_f r_0 phi(t - tau) (the last written through phi_tau3 below).
    """
    eq = reduced_equation().subs(M.Q, M.control_torque())
    (acc,) = sp.solve(eq, M.phi_ddot)
    return acc


# a plain symbol for phi(t - tau): M_tau3 = k_f r_0 phi(t - tau) by (4)
phi_tau3 = sp.Symbol("varphi_tau3", real=True)


@cache
def angular_acceleration_in_phi() -> sp.Expr:
    """:func:`angular_acceleration` with M_tau3 replaced by (4) evaluated at t - tau."""
    M_delayed = foot_moment().subs(M.phi, phi_tau3)
    return angular_acceleration().subs(M.M_tau3, M_delayed)


# --- scaled time T = t/tau, (22): states x(T), x(T-1), x(T-2), x'(T-2) ----------------------
x_0 = sp.Symbol("x_0", real=True)  # phi(T)
x_1 = sp.Symbol("x_1", real=True)  # phi(T - 1)
x_2 = sp.Symbol("x_2", real=True)  # phi(T - 2)
v_0 = sp.Symbol("v_0", real=True)  # dphi/dT (T)
v_2 = sp.Symbol("v_2", real=True)  # dphi/dT (T - 2)


def _scaled_acceleration() -> sp.Expr:
    acc = angular_acceleration_in_phi().subs(M.gain_normalisation())
    acc = acc.subs(
        {M.phi: x_0, phi_tau3: x_1, M.phi_tau1: x_2, M.phi_dot_tau2: v_2 / S.tau},
        simultaneous=True,
    )
    return sp.simplify(S.tau**2 * acc)


@cache
def scaled_acceleration() -> sp.Expr:
    """d^2 phi / dT^2 of the full model (3) + (5) in scaled time T = t/tau (22).

    With phi' = (dphi/dT)/tau and phi'' = (d^2phi/dT^2)/tau^2 the delays become 1 (foot
    pressure) and 2 (position and velocity); gains are the normalised P, D, F of (7).
    Expressed in x_0, x_1, x_2, v_2 and the physical parameters (exact: sin and tanh kept).
    The one costly stage of the audit (sp.solve of (3) + (5), then one simplify: seconds),
    so kept in the derivation cache like a model's derivation (:func:`derive.cache.cached`,
    keyed by the sources of the derivation and of this package, and SymPy's version).
    """
    from derive.models.derivation import Quantity

    def build() -> dict:
        return {"scaled_acceleration": Quantity(_scaled_acceleration(), (), "(22)",
                                                "d^2 phi/dT^2 of (3) + (5)")}

    sources = [*derivation_sources(), *sorted(pathlib.Path(__file__).parent.glob("*.py"))]
    return cached("paper-scaled-acceleration", build, sources, Quantity)[
        "scaled_acceleration"].expr
