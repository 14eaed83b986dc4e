"""Numerical check of the analytic results on the full nonlinear model (issue 4).

Stages, one module each:

* :mod:`~derive.numeric.rhs` -- the DDE right-hand side of a model as CasADi functions, from
  its generated CasADi code (or its derivation), with exact derivatives; the saddle
  equilibria phi* != 0 created by the torque saturation.
* :mod:`~derive.numeric.linear` -- characteristic function (8) of the linearisation, rightmost
  roots by spectral discretisation of the infinitesimal generator + Newton, unstable-root
  count, the Hopf point by Newton in (omega, tau), all stability crossings in a tau range.
* :mod:`~derive.numeric.collocation` -- periodic orbits by Gauss-Legendre orthogonal
  collocation, exact sparse Jacobian, Floquet multipliers, mesh adaptation.
* :mod:`~derive.numeric.continuation` -- pseudo-arclength continuation in tau from the Hopf
  point to the period blow-up near the saddles.
* :mod:`~derive.numeric.simulate` -- method-of-steps RK4 simulation with Hermite dense output.
* :mod:`~derive.numeric.branch_measures` -- the branch against DDE-BIFTOOL and against (36).
* :mod:`~derive.numeric.cli` -- the ``continue`` and ``roots`` subcommands.
"""

from __future__ import annotations

import importlib
from typing import Any

#: public name -> defining module (imported lazily, so ``import derive.numeric.cli`` in the
#: main command line does not pull in CasADi and SciPy for unrelated subcommands)
_EXPORTS = {
    "CollocationOptions": "collocation",
    "Branch": "continuation",
    "ContinuationOptions": "continuation",
    "continue_branch": "continuation",
    "Fold": "continuation",
    "StabilityChange": "continuation",
    "resolution_check": "continuation",
    "HopfOptions": "linear",
    "HopfPoint": "linear",
    "NoHopfError": "linear",
    "SpectralOptions": "linear",
    "hopf_point": "linear",
    "rightmost_roots": "linear",
    "unstable_root_count": "linear",
    "unstable_root_counts": "linear",
    "ModelFunctions": "rhs",
    "model_functions": "rhs",
    "saddle_equilibria": "rhs",
    "SimulationOptions": "simulate",
    "simulate": "simulate",
    "simulated_amplitude": "simulate",
}


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        module = importlib.import_module(f"derive.numeric.{_EXPORTS[name]}")
        return getattr(module, name)
    raise AttributeError(f"module 'derive.numeric' has no attribute {name!r}")


__all__ = [
    "Branch",
    "CollocationOptions",
    "ContinuationOptions",
    "Fold",
    "HopfOptions",
    "HopfPoint",
    "NoHopfError",
    "ModelFunctions",
    "SimulationOptions",
    "SpectralOptions",
    "StabilityChange",
    "continue_branch",
    "hopf_point",
    "model_functions",
    "resolution_check",
    "rightmost_roots",
    "saddle_equilibria",
    "simulate",
    "simulated_amplitude",
    "unstable_root_count",
    "unstable_root_counts",
]
