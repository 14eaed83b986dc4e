"""The paper's own derived quantities, evaluated numerically for the audit.

Every expression of the paper's stage-by-stage derivation that the audit evaluates (and the
tests set against the derivation of ``paper.toml``), with a, b, r_0, F_r, rho_g and p_ijk
substituted, so each is a function of the physical parameters (k_t, mg, l, J_A, k_f, F, P,
D, alpha) and the named extra arguments.  :func:`quantities` is pure SymPy; :func:`evaluate`
lambdifies them (kept in the derivation cache, :func:`derive.cache.cached`).  Nothing of the
computing path uses this module.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from types import MappingProxyType
from typing import Any

import numpy as np
import sympy as sp

from derive import cache as disk
from derive import symbols as S
from derive.models.derivation import Quantity
from derive.paper import frequency as Fq
from derive.paper import linear as L
from derive.paper import multiple_scales as MS
from derive.paper import nonlinear as N
from derive.paper import normal_form as NF
from derive.parameters import PhysicalParameters


def _physical(expr: sp.Expr) -> sp.Expr:
    return expr.subs(dict(L.derived_parameters()))


@cache
def nonlinear_coefficients() -> MappingProxyType:
    """rho_g and p_ijk of (23) as functions of the physical parameters and tau_c."""
    fr = L.derived_parameters()[S.F_r]
    out = {S.rho_g: N.geometric_coefficient()}
    for idx, expr in N.saturation_coefficients().items():
        out[S.p_ijk[idx]] = expr.subs(S.F_r, fr)
    return MappingProxyType(out)


@cache
def quantities() -> MappingProxyType:
    """name -> Quantity: every evaluated expression, physical parameters substituted."""
    par = L.derived_parameters()
    c15, s16 = Fq.harmonic_terms()
    p13, d14 = L.d_subdivision_curves()
    alphas = Fq.octic_coefficients()
    gamma_ms, delta_ms = MS.hopf_coefficients()
    gamma_nf, delta_nf = NF.hopf_coefficients_direct()
    nl = nonlinear_coefficients()
    hopf_args = (S.omega_c, S.tau_c)
    q: dict[str, Quantity] = {
        "a": Quantity(par[S.a], (), "after (7)", "a = (mgl - k_t)/J_A"),
        "b": Quantity(par[S.b], (), "after (7)", "b = k_t^2/(J_A (k_f + k_t))"),
        "r_0": Quantity(par[S.r_0], (), "after (3)", "r_0 = k_t/(k_f + k_t)"),
        "F_r": Quantity(par[S.F_r], (), "after (23)", "F_r = F k_f r_0"),
        "characteristic": Quantity(
            _physical(L.characteristic_function()), (S.lam, S.tau), "(8)",
            "characteristic function D(lambda) at complex lambda"),
        "static_boundary_P": Quantity(
            _physical(L.static_boundary()), (), "(12)", "P on the static boundary"),
        "d_subdivision_P": Quantity(_physical(p13), (S.omega, S.tau), "(13)", "P(omega)"),
        "d_subdivision_D": Quantity(_physical(d14), (S.omega, S.tau), "(14)", "D(omega)"),
        "cos_omega_tau": Quantity(_physical(c15), (S.omega,), "(15)", "cos(omega tau)"),
        "sin_omega_tau": Quantity(_physical(s16), (S.omega,), "(16)", "sin(omega tau)"),
        **{
            f"alpha_{i + 1}": Quantity(_physical(al), (), "(17)", f"alpha_{i + 1} of the octic")
            for i, al in enumerate(alphas)
        },
        "root_sensitivity": Quantity(
            _physical(Fq.root_sensitivity()), (S.lam, S.tau), "(19)", "d lambda / d tau"),
        "rho_g": Quantity(nl[S.rho_g], (S.tau_c,), "(23)", "geometric cubic coefficient"),
        **{
            f"p_{i}{j}{kk}": Quantity(nl[S.p_ijk[(i, j, kk)]], (S.tau_c,), "(23)",
                                      f"saturation coefficient p_{i}{j}{kk}")
            for (i, j, kk) in S.P_IJK_INDICES
        },
        "gamma": Quantity(_physical(gamma_ms.subs(dict(nl))), hopf_args, "(33)",
                          "gamma (multiple scales, scaled time)"),
        "Delta": Quantity(_physical(delta_ms.subs(dict(nl))), hopf_args, "(33)",
                          "Delta (multiple scales, scaled time)"),
        "gamma_direct": Quantity(gamma_nf, hopf_args, "(19)",
                                 "gamma = i omega_c + tau_c d lambda/d tau (implicit derivative)"),
        "Delta_direct": Quantity(delta_nf, hopf_args, "(8)",
                                 "Delta = C(q,q,conj q)/(2 chi'(i Omega)) (centre-manifold)"),
        "amplitude": Quantity(MS.steady_amplitude(), (MS.re_gamma, MS.re_delta, S.tau, S.tau_c),
                              "(36)", "steady amplitude rho of phi (rad)"),
    }
    return MappingProxyType(q)


@cache
def cached_quantities() -> MappingProxyType:
    """:func:`quantities`, from the derivation cache when it is current."""
    sources = [*disk.derivation_sources(), *sorted((disk.PACKAGE / "paper").glob("*.py"))]
    return MappingProxyType(dict(disk.cached("paper-stages", quantities, sources, Quantity)))


@cache
def _function(name: str) -> Callable[..., Any]:
    q = cached_quantities()[name]
    return sp.lambdify((*S.PHYSICAL, *q.args), q.expr, modules="numpy", cse=True)


def evaluate(name: str, params: PhysicalParameters, *args: Any) -> Any:
    """A quantity of the paper's derivation at a parameter set (numpy semantics)."""
    p = params
    values = [np.float64(v) for v in (p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha)]
    extra = [np.complex128(a) if isinstance(a, complex) else np.float64(a) for a in args]
    with np.errstate(all="ignore"):
        return _function(name)(*values, *extra)
