"""Symbolic stability and Hopf-bifurcation analysis of delayed human-balance models.

One path for every model: a description (:mod:`derive.models`, the paper's is ``paper``) ->
its SymPy derivation (:mod:`derive.models.derivation`) -> function specifications and
templates (:mod:`derive.codegen`) -> generated C (with the hand-written runtime) and CasADi
-> one backend interface (:mod:`derive.backends`: python, casadi, c) -> the analysis
(:func:`derive.analyze`), the numerics (:mod:`derive.numeric`), charts, figures and the
command line.  The paper's own stage-by-stage derivation, its printed formulas and the audit
live beside that path in :mod:`derive.paper`.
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
