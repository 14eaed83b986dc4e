import json
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
REFERENCE = ROOT.parent / "shared" / "reference" / "ddebiftool_point_M.json"


@pytest.fixture(scope="session")
def ddebiftool_reference() -> dict:
    if not REFERENCE.exists():
        pytest.skip(f"reference data not found at {REFERENCE}")
    return json.loads(REFERENCE.read_text())
