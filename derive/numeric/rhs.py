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


#: One input of the right-hand side: (kind, n) with kind "x" (phi), "v" (phi') or "w" (phi'')
#: at t - n tau; the names follow :func:`derive.generalised.state` (x_n, v_n, w_n).
Input = tuple[str, int]
#: the inputs of the paper's model (3) + (5): phi, phi(t - tau), phi(t - 2 tau), phi'(t - 2 tau)
PAPER_LAYOUT: tuple[Input, ...] = (("x", 0), ("x", 1), ("x", 2), ("v", 2))
#: power of d/dt of each kind, and the factor tau^power from original to scaled time
KIND_ORDER = {"x": 0, "v": 1, "w": 2}


def layout_of(names: tuple[str, ...]) -> tuple[Input, ...]:
    """("x_0", "v_2", ...) -> (("x", 0), ("v", 2), ...)."""
    out = []
    for name in names:
        kind, _, n = name.partition("_")
        if kind not in KIND_ORDER or not n.isdigit():
            raise ValueError(f"not a state name: {name!r}")
        out.append((kind, int(n)))
    return tuple(out)


@dataclass(frozen=True)
class ModelFunctions:
    """CasADi functions of the original-time acceleration g and its exact derivatives.

    Attributes:
        accel: ``g(y_1, ..., y_k, tau)`` (rad/s^2), the inputs y_j in the order of ``layout``
            (phi, phi' or phi'' at t - n tau; for the paper phi0, phi1, phi2, psi2).
        accel_jac: same inputs -> ``[g, dg/dy_1, ..., dg/dy_k, dg/dtau]`` as a (k+2) x 1
            column.
        accel_hess: same inputs -> the (k+1) x (k+1) Hessian of g in (y_1, ..., y_k, tau).
        scaled: the source function f in scaled time.
        layout: the inputs, (kind, n) each (:data:`PAPER_LAYOUT` for the paper's model).
        name: which model (for messages).
    """

    accel: ca.Function
    accel_jac: ca.Function
    accel_hess: ca.Function
    scaled: ca.Function
    layout: tuple[Input, ...] = PAPER_LAYOUT
    name: str = "paper"

    @property
    def neutral(self) -> bool:
        """An input phi''(t - n tau) makes the DDE neutral."""
        return any(kind == "w" for kind, _ in self.layout)

    @property
    def max_delay(self) -> int:
        return max(n for _, n in self.layout)

    @functools.cached_property
    def _maps(self) -> dict[int, ca.Function]:
        return {}

    def jac_map(self, n: int) -> ca.Function:
        """``accel_jac`` mapped over ``n`` points (inputs 1 x n rows, output (k+2) x n)."""
        maps = self._maps
        if n not in maps:
            maps[n] = self.accel_jac.map(n)
        return maps[n]

    def eval_with_derivatives(self, *args: np.ndarray | float) -> np.ndarray:
        """g and its k + 1 first derivatives at many points: a (k+2, n) array.

        Arguments: the k input arrays in layout order, then tau (a float).
        """
        *inputs, tau = args
        n = np.asarray(inputs[0]).size
        rows = [np.asarray(y, dtype=float).reshape(1, n) for y in inputs]
        return np.asarray(self.jac_map(n)(*rows, np.full((1, n), float(tau))))

    def at_equilibrium(self, phi: float) -> list[float]:
        """The inputs at a constant solution phi(t) = phi* (derivatives zero)."""
        return [float(phi) if kind == "x" else 0.0 for kind, _ in self.layout]


def model_functions(params: PhysicalParameters,
                    source: RhsSource = generated_source) -> ModelFunctions:
    """Build g(phi0, phi1, phi2, psi2; tau) = f(phi0, phi1, phi2, tau psi2; tau)/tau^2 in CasADi."""
    return _model_functions_cached(params, source)


@functools.lru_cache(maxsize=32)
def _model_functions_cached(params: PhysicalParameters, source: RhsSource) -> ModelFunctions:
    return functions_from_scaled(source(params), PAPER_LAYOUT, "paper")


def functions_from_scaled(f: ca.Function, layout: tuple[Input, ...],
                          name: str) -> ModelFunctions:
    """g(y; tau) = f(tau^p y; tau)/tau^2 (p = 0, 1, 2 for phi, phi', phi'': x_n = phi, v_n =
    tau phi', w_n = tau^2 phi'') with its exact gradient and Hessian, from a scaled-time
    function ``f(x..., tau)`` whose inputs follow ``layout``."""
    names = [f"{'phi' if k == 'x' else 'psi' if k == 'v' else 'acc'}{n}" for k, n in layout]
    ys = [ca.SX.sym(nm) for nm in names]
    tau = ca.SX.sym("tau")
    g = f(*[y * tau ** KIND_ORDER[k] for y, (k, _) in zip(ys, layout, strict=True)], tau) / tau**2
    z = ca.vertcat(*ys, tau)
    grad = ca.jacobian(g, z)
    args = [*ys, tau]
    names = [*names, "tau"]
    accel = ca.Function("accel", args, [g], names, ["g"])
    jac = ca.Function("accel_jac", args, [ca.vertcat(g, grad.T)], names, ["g_and_grad"])
    hess = ca.Function("accel_hess", args, [ca.hessian(g, z)[0]], names, ["hess"])
    return ModelFunctions(accel=accel, accel_jac=jac, accel_hess=hess, scaled=f,
                          layout=tuple(layout), name=name)


def as_functions(model: PhysicalParameters | ModelFunctions,
                 source: RhsSource = generated_source) -> ModelFunctions:
    """The paper's model at these parameters, or an already built (described) model."""
    if isinstance(model, ModelFunctions):
        return model
    return model_functions(model, source)


def linear_coefficients(params: PhysicalParameters | ModelFunctions, tau: float,
                        source: RhsSource = generated_source,
                        equilibrium: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Exact Jacobian of g at an equilibrium (default the upright phi = 0) and its tau-derivative.

    Returns ``(c, dc_dtau)`` with c_j = dg/dy_j there (layout order), so that the
    linearisation reads phi'' = sum_j c_j y_j; for the paper's model c = (dg/dphi0, dg/dphi1,
    dg/dphi2, dg/dpsi2), the linearisation (7).
    """
    mf = as_functions(params, source)
    k = len(mf.layout)
    pt = mf.at_equilibrium(equilibrium)
    c = np.asarray(mf.accel_jac(*pt, tau)).ravel()[1:k + 1]
    h = np.asarray(mf.accel_hess(*pt, tau))
    return c, h[k, :k].copy()


def equilibrium_residual(params: PhysicalParameters | ModelFunctions, phi: float,
                         source: RhsSource = generated_source, tau: float = 0.1) -> float:
    """g(phi*, phi*, phi*, 0): zero at an equilibrium phi(t) = phi* (for any tau)."""
    mf = as_functions(params, source)
    return float(mf.accel(*mf.at_equilibrium(phi), tau))


def saddle_equilibria(params: PhysicalParameters | ModelFunctions,
                      source: RhsSource = generated_source,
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
