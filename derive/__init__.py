"""Symbolic stability and Hopf-bifurcation analysis of a delayed human-balance model.

Stages (one module each, pure SymPy functions, equation numbers of the paper in docstrings):
model (1), (2), (5) -> reduction (3), (4) -> linear (6)-(14) -> frequency (15)-(19) ->
nonlinear (21)-(23) -> multiple_scales (24)-(36); normal_form is the independent route to
gamma and Delta; paper holds the printed formulas; comparison sets them side by side;
analysis evaluates the numbers (``derive.analyze(params)``).
"""

from __future__ import annotations

from typing import Any

__all__ = ["analyze", "PhysicalParameters", "POINT_M"]


def __getattr__(name: str) -> Any:  # lazy: importing a stage module does not load numpy code
    if name == "analyze":
        from derive.analysis import analyze

        return analyze
    if name in ("PhysicalParameters", "POINT_M"):
        from derive import parameters

        return getattr(parameters, name)
    raise AttributeError(name)
