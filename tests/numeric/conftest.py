"""Shared fixtures of the numeric tests: point M, its Hopf point and the branch (computed once,
shared with the audit report: derive.paper.audit.point_m_branch), and for every shipped model
its numeric functions, numeric Hopf point, symbolic analysis and default branch."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import pytest

from derive.analysis import HopfAnalysis, analyze
from derive.models import shipped_models
from derive.numeric.continuation import Branch, continue_branch
from derive.numeric.linear import HopfPoint, hopf_point
from derive.numeric.rhs import ModelFunctions, model_functions
from derive.paper.audit import point_m_branch
from derive.parameters import POINT_M, PhysicalParameters

#: every shipped model description (as tests/conftest.py)
MODELS = shipped_models()
#: the symbolic crossing walk of :class:`Case` runs up to this delay (s)
CROSSINGS_TAU_MAX = 2.0


@pytest.fixture(scope="session")
def params() -> PhysicalParameters:
    return POINT_M


@pytest.fixture(scope="session")
def model() -> ModelFunctions:
    return point_m_branch()[0]


@pytest.fixture(scope="session")
def hopf() -> HopfPoint:
    return point_m_branch()[1]


@pytest.fixture(scope="session")
def branch() -> Branch:
    """The default branch of point M (40 x 4) to the period blow-up."""
    return point_m_branch()[2]


@pytest.fixture(scope="session")
def reference(ddebiftool_reference) -> dict:
    return ddebiftool_reference


@dataclass(frozen=True)
class Case:
    """One shipped model at its default parameters (point M, A = 0.1 for the neutral one).

    Attributes:
        name: the description's name.
        model: its numeric functions (the generated CasADi right-hand side).
        hopf: the numeric Hopf point (spectral roots + Newton on chi).
        analysis: the symbolic analysis (frequency polynomial, multiple scales) with the
            crossings up to :data:`CROSSINGS_TAU_MAX`.
    """

    name: str
    model: ModelFunctions
    hopf: HopfPoint
    analysis: HopfAnalysis


@pytest.fixture(scope="session", params=MODELS)
def case(request) -> Case:
    """Every shipped model; fails (never skips) when the analysis finds no Hopf point."""
    name = request.param
    if name == "paper":
        mf, h, _ = point_m_branch()
    else:
        mf = model_functions(name)
        h = hopf_point(mf)
    r = analyze(tau_max=CROSSINGS_TAU_MAX, model=name)
    assert r.tau_c is not None and r.gamma is not None and r.delta is not None, (
        f"{name}: the analysis gives no Hopf point at its defaults ({r.message})")
    return Case(name, mf, h, r)


@pytest.fixture(scope="session")
def model_branch() -> Callable[[Case], Branch]:
    """The default branch (40 x 4, to the period blow-up) of a case, computed once per model
    (point M's is the shared one)."""
    built: dict[str, Branch] = {}

    def get(c: Case) -> Branch:
        if c.name not in built:
            built[c.name] = (point_m_branch()[2] if c.name == "paper"
                             else continue_branch(c.model, hopf=c.hopf))
        return built[c.name]

    return get
