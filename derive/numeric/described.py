"""The numerical checks for a described model (:mod:`derive.description`), any delays.

:func:`described_functions` builds the :class:`~derive.numeric.rhs.ModelFunctions` of a
description from its derived full right-hand side (``scaled_rhs`` of
:func:`derive.generalised.quantities`, d^2 phi/dT^2 in scaled time with the description's own
inputs x_n, v_n, w_n); everything in :mod:`~derive.numeric.linear`,
:mod:`~derive.numeric.collocation` and :mod:`~derive.numeric.continuation` then runs on it
unchanged: spectral roots, the Hopf point, collocation, Floquet multipliers, continuation.

Delayed acceleration feedback A phi''(t - n tau) makes the equation neutral.  Its essential
spectrum is the chain Re lambda -> ln|A| / (n tau) (reference [12] of the paper): stable only
for |A| < 1, which :func:`described_functions` demands.  The spectral discretisation then
holds phi''(-n tau) through the derivative of the interpolant, and the collocation uses the
derivative of the piecewise polynomial at s - d_n.
"""

from __future__ import annotations

import functools

import casadi as ca
import sympy as sp

from derive.description import A_gain, ModelDescription, check_acceleration_gain
from derive.numeric.rhs import _CASADI_MODULE, ModelFunctions, functions_from_scaled, layout_of
from derive.parameters import PhysicalParameters


def _parameter_subs(params: PhysicalParameters, accel: float) -> dict[sp.Symbol, float]:
    return {**params.subs(), A_gain: float(accel)}


@functools.lru_cache(maxsize=64)
def sympy_source(desc: ModelDescription, params: PhysicalParameters,
                 accel: float) -> ca.Function:
    """CasADi ``f(x..., tau)`` lambdified from the description's derived ``scaled_rhs``
    (cached on disk by :func:`derive.model_analysis.model_quantities`)."""
    from derive.model_analysis import model_quantities

    q = model_quantities(desc)["scaled_rhs"]
    expr = q.expr.subs(_parameter_subs(params, accel))
    fn = sp.lambdify(q.args, expr, modules=[_CASADI_MODULE])
    sx = [ca.SX.sym(str(a)) for a in q.args]
    return ca.Function("scaled_acceleration", sx, [fn(*sx)], [str(a) for a in q.args], ["acc"])


def described_functions(desc: ModelDescription, params: PhysicalParameters,
                        accel: float = 0.0, source: str = "generated") -> ModelFunctions:
    """The numeric model of a description: original-time acceleration and its derivatives.

    ``source`` is ``generated`` (the generated CasADi module generated/<model>/, for a
    shipped model; other descriptions fall back to SymPy) or ``sympy`` (lambdified from the
    derivation).
    """
    check_acceleration_gain(desc, accel)
    if source not in ("generated", "sympy"):
        raise ValueError(f"source must be 'generated' or 'sympy', got {source!r}")
    return _functions(desc, params, float(accel) if desc.neutral else 0.0, source)


@functools.lru_cache(maxsize=64)
def _functions(desc: ModelDescription, params: PhysicalParameters, accel: float,
               source: str) -> ModelFunctions:
    f = None
    if source == "generated":
        f = _generated_source(desc, params, accel)
    if f is None:
        f = sympy_source(desc, params, accel)
    return functions_from_scaled(f, layout_of(tuple(f.name_in())[:-1]), desc.name)


def _generated_source(desc: ModelDescription, params: PhysicalParameters,
                      accel: float) -> ca.Function | None:
    """``scaled_rhs`` of generated/<model>/ (shipped models only) with p and A fixed."""
    from derive import description

    if desc.name not in description.shipped_models() or description.load(desc.name) != desc:
        return None
    from derive.codegen.casadi_backend import model_functions, pvec
    from derive.codegen.loader import model_source_dir

    if not (model_source_dir(desc) / f"{desc.name}_casadi.py").exists():
        return None
    mod = model_functions(desc)
    f = mod.function("scaled_rhs")
    names = list(f.name_in())[2:]  # after p and A: the states, then tau
    sx = [ca.SX.sym(n) for n in names]
    return ca.Function("scaled_acceleration", sx, [f(ca.DM(pvec(params)), accel, *sx)],
                       names, ["acc"])
