"""Derived vs printed: one comparison per printed formula of :mod:`derive.paper`.

For each printed formula, the derived expression of the same quantity (from the stage
modules) is brought to the same variables, and compared twice: symbolically (the difference,
with the exponentials e^{i omega_c tau_c} written as powers of one symbol, cancels to 0) and
numerically (relative difference at random points).  Pure functions; the tests and the audit
report read the results.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

from derive import symbols as S
from derive.paper import frequency as Fq
from derive.paper import linear as L
from derive.paper import model as M
from derive.paper import multiple_scales as MS
from derive.paper import nonlinear as N
from derive.paper import printed as paper
from derive.paper import reduction as R

NUMERIC_POINTS = 200
NUMERIC_RTOL = 1e-10
_E = sp.Symbol("E_c")  # e^{i omega_c tau_c}


@dataclass(frozen=True)
class Comparison:
    key: str
    equation: str
    quantity: str
    printed: sp.Expr
    derived: sp.Expr
    symbolic_difference: sp.Expr  #: simplified derived - printed
    max_relative_difference: float  #: over the random points
    points: int
    note: str = ""

    @property
    def agrees(self) -> bool:
        return self.symbolic_difference == 0 or self.max_relative_difference <= NUMERIC_RTOL


def _exp_to_power(expr: sp.Expr) -> sp.Expr:
    """Write e^{n i omega_c tau_c} as E_c^n so rational functions of it can be cancelled."""
    omega_T = S.omega_c * S.tau_c

    def rewrite(arg: sp.Expr) -> sp.Expr:
        n = sp.simplify(arg / (sp.I * omega_T))
        return _E**n if n.is_integer else sp.exp(arg)

    return expr.replace(sp.exp, rewrite)


def _symbolic_difference(derived: sp.Expr, printed: sp.Expr) -> sp.Expr:
    diff = _exp_to_power(sp.expand(derived) - sp.expand(printed))
    diff = sp.cancel(sp.together(sp.expand(diff)))
    if diff != 0:
        diff = sp.simplify(diff)
    return diff


def _numeric_difference(derived: sp.Expr, printed: sp.Expr, seed: int) -> tuple[float, int]:
    syms = sorted(derived.free_symbols | printed.free_symbols, key=lambda x: x.name)
    if not syms:
        d, p = complex(derived), complex(printed)
        return abs(d - p) / max(abs(p), 1e-300), 1
    rng = np.random.default_rng(seed)
    f_d = sp.lambdify(syms, derived, modules="numpy")
    f_p = sp.lambdify(syms, printed, modules="numpy")
    worst = 0.0
    for _ in range(NUMERIC_POINTS):
        vals = []
        for x in syms:
            v = rng.uniform(0.3, 3.0)
            vals.append(float(rng.integers(0, 4)) if x.is_integer else v)
        with np.errstate(all="ignore"):
            d = complex(f_d(*[complex(v) if not s.is_integer else int(v)
                              for s, v in zip(syms, vals, strict=True)]))
            p = complex(f_p(*[complex(v) if not s.is_integer else int(v)
                              for s, v in zip(syms, vals, strict=True)]))
        scale = max(abs(d), abs(p), 1e-300)
        worst = max(worst, abs(d - p) / scale)
    return worst, NUMERIC_POINTS


def _in_printed_variables() -> dict[str, tuple[Callable[[], sp.Expr], dict, str]]:
    """key -> (derived expression builder, substitution applied to the printed form, note)."""
    w_c = {S.omega_c: S.omega}
    par = L.derived_parameters()
    gains = M.gain_normalisation()

    def secular(part: str) -> sp.Expr:
        sec = sp.expand(-MS.secular_terms())  # as the right-hand side of (29)
        if part == "Rdot":
            return sec.coeff(MS._Rd)
        if part == "mu":
            return sec.coeff(S.mu_1).coeff(MS._R)
        return sec.coeff(MS._R, 2).coeff(MS._Rb)

    def delta_1() -> sp.Expr:
        # Delta_1 of (33) is Delta times tau_c times the denominator of gamma in (33)
        den = sp.expand(secular("Rdot") * sp.exp(2 * sp.I * MS.Omega) / S.tau_c)
        return sp.expand(MS.hopf_coefficients()[1] * S.tau_c * den)

    phi = M.phi
    return {
        "r_0": (R.stiffness_ratio, {}, ""),
        "M_f": (R.foot_moment, {S.r_0: par[S.r_0]}, ""),
        "a": (lambda: par[S.a], {}, ""),
        "b": (lambda: par[S.b], {}, ""),
        "P_norm": (lambda: sp.solve(sp.Eq(S.K_p, gains[S.K_p]), S.P)[0], {}, ""),
        "D_norm": (lambda: sp.solve(sp.Eq(S.K_d, gains[S.K_d]), S.D)[0], {}, ""),
        "F_norm": (lambda: sp.solve(sp.Eq(S.K_f, gains[S.K_f]), S.F)[0], {}, ""),
        "characteristic_8": (L.characteristic_function, {}, ""),
        "characteristic_9": (L.shifted_characteristic_function, {}, ""),
        "real_part_10": (lambda: L.imaginary_axis_parts()[0], w_c, ""),
        "imag_part_11": (lambda: L.imaginary_axis_parts()[1], w_c, ""),
        "static_boundary_12": (L.static_boundary, {}, ""),
        "P_13": (lambda: L.d_subdivision_curves()[0], {}, ""),
        "D_14": (lambda: L.d_subdivision_curves()[1], {}, ""),
        "cos_15": (lambda: Fq.harmonic_terms()[0], w_c, ""),
        "sin_16": (lambda: Fq.harmonic_terms()[1], w_c, ""),
        "octic_17": (Fq.frequency_polynomial, w_c, ""),
        "alpha_1": (lambda: Fq.octic_coefficients()[0], {}, ""),
        "alpha_2": (lambda: Fq.octic_coefficients()[1], {}, ""),
        "alpha_3": (lambda: Fq.octic_coefficients()[2], {}, ""),
        "alpha_4": (lambda: Fq.octic_coefficients()[3], {}, ""),
        "tau_c_18_sin_nonneg": (lambda: Fq.critical_delay_branches()[0], w_c, ""),
        "tau_c_18_sin_neg": (lambda: Fq.critical_delay_branches()[1], w_c, ""),
        "sin_21": (lambda: sp.series(sp.sin(phi), phi, 0, 4).removeO(), {}, ""),
        "tanh_21": (lambda: sp.series(sp.tanh(phi), phi, 0, 4).removeO(), {}, ""),
        "inv_power_21": (
            lambda: sp.series((S.tau_c + S.mu) ** -paper.n, S.mu, 0, 2).removeO(), {}, ""),
        "lin_23_velocity": (lambda: N.linear_coefficients_23()[0] * S.D, {}, ""),
        "lin_23_stiffness": (lambda: N.linear_coefficients_23()[1], {}, ""),
        "rho_g": (N.geometric_coefficient, {}, ""),
        **{
            f"p_{i}{j}{kk}": ((lambda idx=(i, j, kk): N.saturation_coefficients()[idx]), {}, "")
            for (i, j, kk) in S.P_IJK_INDICES
        },
        "F_r": (lambda: par[S.F_r], {S.r_0: par[S.r_0]}, ""),
        "secular_31_mu": (lambda: secular("mu"), {},
                          "coefficient of R mu_1 in the secular terms of the right side of (29)"),
        "secular_31_Rdot": (lambda: secular("Rdot"), {}, "coefficient of R'(T_1)"),
        "secular_31_cubic": (lambda: secular("cubic"), {}, "coefficient of R^2 Rbar"),
        "gamma_33": (lambda: MS.hopf_coefficients()[0], {}, ""),
        "Delta_33": (lambda: MS.hopf_coefficients()[1], {}, ""),
        "Delta_1_33": (delta_1, {}, ""),
        "amplitude_equation_35": (
            lambda: MS.amplitude_equation().subs({MS.re_gamma: paper.re_gamma,
                                                  MS.re_delta: paper.re_delta}), {},
            "derived for d rho/dT in the scaled time T = t/tau; the paper labels it d rho/dt"),
        "amplitude_36": (
            lambda: MS.steady_amplitude().subs({MS.re_gamma: paper.re_gamma,
                                                MS.re_delta: paper.re_delta}), {}, ""),
    }


#: printed entries that are definitions or notation, not results: nothing to derive
NOT_DERIVED = ("tau_20", "T_22", "mu_24")


@cache
def compare(key: str) -> Comparison:
    """Derived vs printed for one key of :data:`derive.paper.PRINTED`."""
    builder, subs, note = _in_printed_variables()[key]
    pf = paper.PRINTED[key]
    printed = pf.expr.subs(subs) if subs else pf.expr
    derived = builder()
    sym = _symbolic_difference(derived, printed)
    worst, n = _numeric_difference(derived, printed, seed=sum(map(ord, key)))
    return Comparison(key, pf.equation, pf.quantity, printed, derived, sym, worst, n, note)


def compared_keys() -> tuple[str, ...]:
    return tuple(k for k in paper.PRINTED if k in _in_printed_variables())


def compare_all() -> list[Comparison]:
    return [compare(k) for k in compared_keys()]
