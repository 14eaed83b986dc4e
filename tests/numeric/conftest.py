"""Shared fixtures of the numeric tests: point M, its Hopf point and the branch (computed once)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from derive.numeric.continuation import Branch, ContinuationOptions, continue_branch
from derive.numeric.linear import HopfPoint, hopf_point
from derive.numeric.rhs import ModelFunctions, model_functions
from derive.parameters import POINT_M, PhysicalParameters

REFERENCE = Path(__file__).resolve().parents[3] / "shared" / "reference" / "ddebiftool_point_M.json"


@pytest.fixture(scope="session")
def params() -> PhysicalParameters:
    return POINT_M


@pytest.fixture(scope="session")
def model(params: PhysicalParameters) -> ModelFunctions:
    return model_functions(params)


@pytest.fixture(scope="session")
def hopf(params: PhysicalParameters, model: ModelFunctions) -> HopfPoint:
    return hopf_point(params)


@pytest.fixture(scope="session")
def branch(params: PhysicalParameters, hopf: HopfPoint) -> Branch:
    """The default branch of point M (40 x 4) to the period blow-up."""
    return continue_branch(params, ContinuationOptions(), hopf=hopf)


@pytest.fixture(scope="session")
def reference() -> dict:
    if not REFERENCE.exists():
        pytest.skip(f"reference data not found: {REFERENCE}")
    return json.loads(REFERENCE.read_text())
