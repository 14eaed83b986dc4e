"""The right-hand side of the full nonlinear DDE (3) + (5) as CasADi functions.

The model is never typed in here: the acceleration comes from the SymPy expression
:func:`derive.reduction.scaled_acceleration` (scaled time T = t/tau, delays 1 and 2), turned
into a CasADi SX expression by :func:`sympy.lambdify` with ``sin``/``tanh`` mapped onto CasADi.
A *source* is any callable ``params -> casadi.Function`` with scalar inputs
``(x_0, x_1, x_2, v_2, tau)`` and one scalar output, d^2 phi/dT^2; a later code-generation stage
can pass a generated function instead of :func:`sympy_source`.

In original time t the numeric code uses the first-order state y = (phi, psi), psi = phi', and

    phi'' = g(phi(t), phi(t - tau), phi(t - 2 tau), psi(t - 2 tau); tau)
          = f(x_0, x_1, x_2, v_2 = tau psi(t - 2 tau); tau) / tau^2,

since phi' = (dphi/dT)/tau and phi'' = (d^2phi/dT^2)/tau^2.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np
import sympy as sp

from derive import reduction as R
from derive import symbols as S
from derive.parameters import PhysicalParameters

#: A source of the scaled acceleration f(x_0, x_1, x_2, v_2, tau) for one parameter set.
RhsSource = Callable[[PhysicalParameters], ca.Function]

_CASADI_MODULE = {"sin": ca.sin, "cos": ca.cos, "tanh": ca.tanh, "exp": ca.exp,
                  "sqrt": ca.sqrt, "cosh": ca.cosh, "sinh": ca.sinh, "log": ca.log}


@functools.lru_cache(maxsize=1)
def _scaled_acceleration_expr() -> sp.Expr:
    """The SymPy expression of d^2phi/dT^2 (22), computed once per process."""
    return R.scaled_acceleration()


@functools.lru_cache(maxsize=32)
def sympy_source(params: PhysicalParameters) -> ca.Function:
    """CasADi function ``f(x_0, x_1, x_2, v_2, tau)`` lambdified from the SymPy expression (22).

    The physical parameters are substituted numerically; ``tau`` stays an input.
    """
    expr = _scaled_acceleration_expr().subs(params.subs())
    args = (R.x_0, R.x_1, R.x_2, R.v_2, S.tau)
    fn = sp.lambdify(args, expr, modules=[_CASADI_MODULE])
    sx = [ca.SX.sym(str(a)) for a in args]
    return ca.Function("scaled_acceleration", sx, [fn(*sx)],
                       ["x_0", "x_1", "x_2", "v_2", "tau"], ["acc"])


@functools.lru_cache(maxsize=32)
def generated_source(params: PhysicalParameters) -> ca.Function:
    """CasADi function ``f(x_0, x_1, x_2, v_2, tau)`` from the generated CasADi module
    (``generated/casadi/balance_casadi.py``, function ``scaled_rhs``), parameters fixed.

    The default source: the code generated from the derivation, with no SymPy work at run time.
    """
    from derive.codegen.casadi_backend import function, pvec

    f = function("scaled_rhs")
    names = ("x_0", "x_1", "x_2", "v_2", "tau")
    sx = [ca.SX.sym(n) for n in names]
    return ca.Function("scaled_acceleration", sx, [f(ca.DM(pvec(params)), *sx)],
                       list(names), ["acc"])


@functools.lru_cache(maxsize=32)
def sympy_math_function(params: PhysicalParameters) -> Callable[..., float]:
    """Plain-float ``f(x_0, x_1, x_2, v_2, tau)`` from the same SymPy expression (for stepping)."""
    expr = _scaled_acceleration_expr().subs(params.subs())
    return sp.lambdify((R.x_0, R.x_1, R.x_2, R.v_2, S.tau), expr, modules="math")


@dataclass(frozen=True)
class ModelFunctions:
    """CasADi functions of the original-time acceleration g and its exact derivatives.

    Attributes:
        accel: ``g(phi0, phi1, phi2, psi2, tau)`` (rad/s^2), phi1 = phi(t - tau),
            phi2 = phi(t - 2 tau), psi2 = phi'(t - 2 tau).
        accel_jac: same inputs -> ``[g, dg/dphi0, dg/dphi1, dg/dphi2, dg/dpsi2, dg/dtau]``
            stacked as a 6 x 1 column.
        accel_hess: same inputs -> the 5 x 5 Hessian of g in (phi0, phi1, phi2, psi2, tau).
        scaled: the source function f in scaled time.
    """

    accel: ca.Function
    accel_jac: ca.Function
    accel_hess: ca.Function
    scaled: ca.Function

    @functools.cached_property
    def _maps(self) -> dict[int, ca.Function]:
        return {}

    def jac_map(self, n: int) -> ca.Function:
        """``accel_jac`` mapped over ``n`` points (inputs 1 x n rows, output 6 x n)."""
        maps = self._maps
        if n not in maps:
            maps[n] = self.accel_jac.map(n)
        return maps[n]

    def eval_with_derivatives(self, phi0: np.ndarray, phi1: np.ndarray, phi2: np.ndarray,
                              psi2: np.ndarray, tau: float) -> np.ndarray:
        """g and its five first derivatives at many points: a (6, n) array."""
        n = phi0.size
        out = self.jac_map(n)(phi0[None, :], phi1[None, :], phi2[None, :], psi2[None, :],
                              np.full((1, n), tau))
        return np.asarray(out)


def model_functions(params: PhysicalParameters,
                    source: RhsSource = generated_source) -> ModelFunctions:
    """Build g(phi0, phi1, phi2, psi2; tau) = f(phi0, phi1, phi2, tau psi2; tau)/tau^2 in CasADi."""
    return _model_functions_cached(params, source)


@functools.lru_cache(maxsize=32)
def _model_functions_cached(params: PhysicalParameters, source: RhsSource) -> ModelFunctions:
    f = source(params)
    p0, p1, p2, q2, tau = (ca.SX.sym(n) for n in ("phi0", "phi1", "phi2", "psi2", "tau"))
    g = f(p0, p1, p2, tau * q2, tau) / tau**2
    z = ca.vertcat(p0, p1, p2, q2, tau)
    grad = ca.jacobian(g, z)
    names = ["phi0", "phi1", "phi2", "psi2", "tau"]
    accel = ca.Function("accel", [p0, p1, p2, q2, tau], [g], names, ["g"])
    jac = ca.Function("accel_jac", [p0, p1, p2, q2, tau], [ca.vertcat(g, grad.T)], names,
                      ["g_and_grad"])
    hess = ca.Function("accel_hess", [p0, p1, p2, q2, tau], [ca.hessian(g, z)[0]], names,
                       ["hess"])
    return ModelFunctions(accel=accel, accel_jac=jac, accel_hess=hess, scaled=f)


def linear_coefficients(params: PhysicalParameters, tau: float,
                        source: RhsSource = generated_source,
                        equilibrium: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Exact Jacobian of g at an equilibrium (default the upright phi = 0) and its tau-derivative.

    Returns ``(c, dc_dtau)`` with c = (dg/dphi0, dg/dphi1, dg/dphi2, dg/dpsi2) there, so that
    the linearisation (7) reads phi'' = c0 phi + c1 phi(t-tau) + c2 phi(t-2tau) + c3 phi'(t-2tau).
    """
    mf = model_functions(params, source)
    e = float(equilibrium)
    c = np.asarray(mf.accel_jac(e, e, e, 0.0, tau)).ravel()[1:5]
    h = np.asarray(mf.accel_hess(e, e, e, 0.0, tau))
    return c, h[4, :4].copy()


def equilibrium_residual(params: PhysicalParameters, phi: float,
                         source: RhsSource = generated_source, tau: float = 0.1) -> float:
    """g(phi*, phi*, phi*, 0): zero at an equilibrium phi(t) = phi* (for any tau)."""
    mf = model_functions(params, source)
    return float(mf.accel(phi, phi, phi, 0.0, tau))


def saddle_equilibria(params: PhysicalParameters, source: RhsSource = generated_source,
                      phi_max: float = 1.5, samples: int = 3000) -> tuple[float, ...]:
    """Non-zero equilibria phi* of the full model: roots of g(phi*, phi*, phi*, 0) = 0.

    They exist because the torque saturation alpha tanh caps the restoring moment while the
    gravity moment mgl sin(phi) keeps growing; found by sign changes on (0, phi_max] and
    bisection (Brent), returned with their mirror images -phi* (the model is odd).
    """
    from scipy.optimize import brentq

    def res(x: float) -> float:
        return equilibrium_residual(params, x, source)

    grid = np.linspace(phi_max / samples, phi_max, samples)
    vals = np.array([res(x) for x in grid])
    roots = []
    for k in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0)[0]:
        roots.append(brentq(res, grid[k], grid[k + 1], xtol=1e-15, rtol=4 * np.finfo(float).eps))
    roots = sorted(roots)
    return tuple(sorted([-r for r in roots] + roots, key=lambda r: (abs(r), r)))
