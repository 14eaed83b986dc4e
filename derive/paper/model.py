"""Stage 1 -- the model: equations of motion (1), (2), foot moment, control law (5), delays.

(1), (2) and the foot spring are the body every model shares (:mod:`derive.models.body`);
the control law (5) and the delay ratio are the paper's.

The pendulum state and its delayed copies are plain symbols; which signal and which delay
each delayed symbol stands for is data (:func:`delayed_signals`).  This is how the paper writes
(5): phi_tau1, dphi_tau2, M_tau3 are short for phi(t - tau_1), phi'(t - tau_2), M_f(t - tau_3).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S
from derive.models import body as B

# --- state symbols at time t, and (1), (2): the body every model shares -----------------
phi, phi_dot, phi_ddot = B.phi, B.phi_dot, B.phi_ddot
theta, theta_ddot, Q, M_f = B.theta, B.theta_ddot, B.Q, B.M_f
equations_of_motion = B.equations_of_motion
foot_spring_moment = B.foot_spring_moment

# --- delayed shorthand of (5) ---------------------------------------------------------------
phi_tau1 = sp.Symbol("varphi_tau1", real=True)  # phi(t - tau_1)
phi_dot_tau2 = sp.Symbol("dvarphi_tau2", real=True)  # phi'(t - tau_2)
M_tau3 = sp.Symbol("M_tau3", real=True)  # M_f(t - tau_3)

tau_1, tau_2, tau_3 = sp.symbols("tau_1 tau_2 tau_3", positive=True)


@cache
def control_torque() -> sp.Expr:
    """Saturated delayed control torque (5).

    Q = alpha tanh[(K_p phi_tau1 + K_d phi'_tau2 + K_f M_tau3) / alpha]
    """
    u = S.K_p * phi_tau1 + S.K_d * phi_dot_tau2 + S.K_f * M_tau3
    return S.alpha * sp.tanh(u / S.alpha)


@cache
def delays() -> dict[sp.Symbol, sp.Expr]:
    """The delay ratio of the paper, tau_1 = tau_2 = 2 tau_3 = 2 tau (after (5))."""
    return {tau_1: 2 * S.tau, tau_2: 2 * S.tau, tau_3: S.tau}


@cache
def delayed_signals() -> dict[sp.Symbol, tuple[sp.Symbol, sp.Symbol]]:
    """What each delayed shorthand symbol of (5) stands for: (signal at t, delay symbol)."""
    return {phi_tau1: (phi, tau_1), phi_dot_tau2: (phi_dot, tau_2), M_tau3: (M_f, tau_3)}


@cache
def gain_normalisation() -> dict[sp.Symbol, sp.Expr]:
    """Gains in terms of the normalised ones defined after (7): K = J_A * (P, D, F)."""
    return {S.K_p: S.J_A * S.P, S.K_d: S.J_A * S.D, S.K_f: S.J_A * S.F}
