"""An independent route to gamma and Delta for any model (no multiple scales, no p_ijk).

For the scalar DDE x'' = f(states) in scaled time T = t/tau, with states x_n = x(T - n),
v_n = x'(T - n), w_n = x''(T - n):

* the characteristic function chi(s) = s^2 - sum_i (df/dx_i)(0) q_i(s) from the
  linearisation of f, q the exponential eigenfunction e^{sT} (:func:`eigenfunction`);
* Delta = C(q, q, conj q) / (2 chi'(i Omega)), Omega = omega_c tau_c: the resonant
  (e^{i Omega T}) part of the cubic nonlinearity, C the third derivative of the *full*
  right-hand side f (sin and tanh, not their truncations) at the equilibrium, projected by
  the derivative of chi (centre-manifold / harmonic-balance reduction).

:func:`derive.models.derivation.hopf_coefficients_direct` applies it to a model description;
:mod:`derive.paper.normal_form` applies it to the paper's (22).
"""

from __future__ import annotations

import sympy as sp

from derive import symbols as S

s_T = sp.Symbol("s_T")  # characteristic exponent in scaled time
_h1, _h3 = sp.symbols("h_1 h_3")


def eigenfunction(states: tuple[sp.Symbol, ...], sv: sp.Expr) -> dict[sp.Symbol, sp.Expr]:
    """x(T) = e^{s T}: each state x_n, v_n, w_n (x, dx/dT, d^2x/dT^2 at T - n) as a multiple
    of e^{s T}: s^p e^{-n s} (p = 0, 1, 2)."""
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


def resonant_cubic(f: sp.Expr, states: tuple[sp.Symbol, ...]) -> sp.Expr:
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


def projection_denominator(chi: sp.Expr) -> sp.Expr:
    """2 chi'(i Omega), Omega = omega_c tau_c: the denominator of Delta."""
    return 2 * sp.diff(chi, s_T).subs({S.tau: S.tau_c, s_T: sp.I * S.omega_c * S.tau_c})


def cubic_coefficient(cubic: sp.Expr, chi: sp.Expr) -> sp.Expr:
    """Delta = C(q, q, conj q) / (2 chi'(i Omega)), Omega = omega_c tau_c."""
    return cubic / projection_denominator(chi)
