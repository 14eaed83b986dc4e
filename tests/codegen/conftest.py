"""Fixtures of the code-generation tests: the compiled library, random points and the
lambdified SymPy references (built once per session)."""

from __future__ import annotations

import pytest
from codegen_helpers import N_POINTS, References, random_parameters

from derive.parameters import PhysicalParameters


@pytest.fixture(scope="session")
def lib():
    from derive.codegen.loader import load

    return load()


@pytest.fixture(scope="session")
def points() -> list[PhysicalParameters]:
    return random_parameters(N_POINTS, seed=20261212)


@pytest.fixture(scope="session")
def refs() -> References:
    return References()
