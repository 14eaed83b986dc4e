"""The right-hand side of the full nonlinear DDE of a model as CasADi functions.

The model is never typed in here: the scaled-time acceleration f (d^2 phi/dT^2, T = t/tau,
the states x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n) of the model's
channels) is the model's generated CasADi function ``scaled_rhs`` (the ``casadi`` backend,
:mod:`derive.backends.casadi`), or the same expression of the derivation lambdified into
CasADi (``source="python"``).  :func:`model_functions` turns it into the original-time
acceleration the numerics use, with its exact gradient and Hessian:

    phi'' = g(y_1, ..., y_k; tau) = f(x_n = phi_n, v_n = tau psi_n, w_n = tau^2 psi'_n; tau)
            / tau^2,

psi = phi', since phi' = (dphi/dT)/tau and phi'' = (d^2phi/dT^2)/tau^2.  For the paper's model
the inputs are phi(t), phi(t - tau), phi(t - 2 tau), psi(t - 2 tau).
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np

from derive.analysis import model_parameters
from derive.models import ModelDescription
from derive.models import load as load_model
from derive.parameters import PhysicalParameters

_CASADI_MODULE = {"sin": ca.sin, "cos": ca.cos, "tanh": ca.tanh, "exp": ca.exp,
                  "sqrt": ca.sqrt, "cosh": ca.cosh, "sinh": ca.sinh, "log": ca.log}
SOURCES = ("casadi", "python")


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
        description, params, accel_gain: the model description and the parameters the
            functions were built for (None for functions built from a bare ``f``).
    """

    accel: ca.Function
    accel_jac: ca.Function
    accel_hess: ca.Function
    scaled: ca.Function
    layout: tuple[Input, ...] = PAPER_LAYOUT
    name: str = "paper"
    description: ModelDescription | None = None
    params: PhysicalParameters | None = None
    accel_gain: float = 0.0

    @property
    def neutral(self) -> bool:
        """An input phi''(t - n tau) makes the DDE neutral."""
        return any(kind == "w" for kind, _ in self.layout)

    @property
    def max_delay(self) -> int:
        return max(n for _, n in self.layout)

    @functools.cached_property
    def _maps(self) -> dict[object, object]:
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


def scaled_source(desc: ModelDescription, params: PhysicalParameters, accel: float,
                  source: str = "casadi") -> ca.Function:
    """f(states..., tau) of a model with the parameters fixed: the generated CasADi
    ``scaled_rhs`` (``casadi``), or the derivation's expression lambdified into CasADi
    (``python``)."""
    from derive.backends import get_backend

    if source == "casadi":
        from derive.backends.casadi import pvec

        f = get_backend("casadi", desc).function("scaled_rhs")
        names = list(f.name_in())[2:]  # after p and A: the states, then tau
        sx = [ca.SX.sym(n) for n in names]
        return ca.Function("scaled_acceleration", sx, [f(ca.DM(pvec(params)), accel, *sx)],
                           names, ["acc"])
    if source == "python":
        from derive.backends.python import ARGS, values

        q = get_backend("python", desc).quantities["scaled_rhs"]
        expr = q.expr.subs(dict(zip(ARGS, map(float, values(params, accel)), strict=True)))
        import sympy as sp

        fn = sp.lambdify(q.args, expr, modules=[_CASADI_MODULE])
        sx = [ca.SX.sym(str(a)) for a in q.args]
        return ca.Function("scaled_acceleration", sx, [fn(*sx)], [str(a) for a in q.args],
                           ["acc"])
    raise ValueError(f"source must be one of {', '.join(SOURCES)}, got {source!r}")


def model_functions(model: str | ModelDescription = "paper",
                    params: PhysicalParameters | None = None, accel: float | None = None,
                    source: str = "casadi") -> ModelFunctions:
    """The numeric model of a description (default the paper's at point M): the original-time
    acceleration and its derivatives.  ``params`` and ``accel`` (the acceleration gain A of a
    neutral model, refused for |A| >= 1) default to the description's defaults."""
    desc = load_model(model) if isinstance(model, str) else model
    params, accel = model_parameters(desc, params, accel)
    return _model_functions(desc, params, accel, source)


@functools.lru_cache(maxsize=64)
def _model_functions(desc: ModelDescription, params: PhysicalParameters, accel: float,
                     source: str) -> ModelFunctions:
    f = scaled_source(desc, params, accel, source)
    mf = functions_from_scaled(f, layout_of(tuple(f.name_in())[:-1]), desc.name)
    return dataclasses.replace(mf, description=desc, params=params, accel_gain=accel)


@functools.lru_cache(maxsize=32)
def plain_scaled_function(desc: ModelDescription, params: PhysicalParameters,
                          accel: float) -> Callable[..., float]:
    """Plain-float f(states..., tau) from the derivation (for time stepping)."""
    import sympy as sp

    from derive.backends import get_backend
    from derive.backends.python import ARGS, values

    q = get_backend("python", desc).quantities["scaled_rhs"]
    expr = q.expr.subs(dict(zip(ARGS, map(float, values(params, accel)), strict=True)))
    return sp.lambdify(q.args, expr, modules="math")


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


def linear_coefficients(mf: ModelFunctions, tau: float,
                        equilibrium: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Exact Jacobian of g at an equilibrium (default the upright phi = 0) and its tau-derivative.

    Returns ``(c, dc_dtau)`` with c_j = dg/dy_j there (layout order), so that the
    linearisation reads phi'' = sum_j c_j y_j; for the paper's model c = (dg/dphi0, dg/dphi1,
    dg/dphi2, dg/dpsi2), the linearisation (7).
    """
    k = len(mf.layout)
    pt = mf.at_equilibrium(equilibrium)
    c = np.asarray(mf.accel_jac(*pt, tau)).ravel()[1:k + 1]
    h = np.asarray(mf.accel_hess(*pt, tau))
    return c, h[k, :k].copy()


def equilibrium_residual(mf: ModelFunctions, phi: float, tau: float = 0.1) -> float:
    """g(phi*, phi*, phi*, 0): zero at an equilibrium phi(t) = phi* (for any tau)."""
    return float(mf.accel(*mf.at_equilibrium(phi), tau))


def saddle_equilibria(mf: ModelFunctions, phi_max: float = 1.5,
                      samples: int = 3000) -> tuple[float, ...]:
    """Non-zero equilibria phi* of the full model: roots of g(phi*, phi*, phi*, 0) = 0.

    They exist because the torque saturation alpha tanh caps the restoring moment while the
    gravity moment mgl sin(phi) keeps growing; found by sign changes on (0, phi_max] (the
    residual on the whole grid in one mapped CasADi call) and bisection to the last bit,
    returned with their mirror images -phi* (the model is odd).  Cached on the model (its
    ``_maps``).
    """
    key = ("saddles", phi_max, samples)
    if key not in mf._maps:
        mf._maps[key] = _saddle_equilibria(mf, phi_max, samples)
    return mf._maps[key]


def _saddle_equilibria(mf: ModelFunctions, phi_max: float, samples: int
                       ) -> tuple[float, ...]:
    def res(x: float) -> float:
        return equilibrium_residual(mf, x)

    grid = np.linspace(phi_max / samples, phi_max, samples)
    maps = mf._maps
    if ("equilibrium", samples) not in maps:
        maps[("equilibrium", samples)] = mf.accel.map(samples)
    rows = [grid if kind == "x" else np.zeros(samples) for kind, _ in mf.layout]
    vals = np.asarray(maps[("equilibrium", samples)](*[r.reshape(1, -1) for r in rows],
                                                      np.full((1, samples), 0.1))).ravel()
    roots = []
    for k in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0)[0]:
        a, b = float(grid[k]), float(grid[k + 1])
        fa = res(a)
        while True:
            mid = 0.5 * (a + b)
            if mid <= a or mid >= b:
                break
            fm = res(mid)
            if fm == 0.0:
                a = b = mid
                break
            if (fm > 0) == (fa > 0):
                a, fa = mid, fm
            else:
                b = mid
        roots.append(a if abs(res(a)) <= abs(res(b)) else b)
    roots = sorted(roots)
    return tuple(sorted([-r for r in roots] + roots, key=lambda r: (abs(r), r)))
