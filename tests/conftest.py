"""Fixtures shared by every test: the shipped models and the DDE-BIFTOOL reference (data of
another tool, shipped with the audit: derive/paper/reference/, nothing outside the clone)."""

import json

import pytest

from derive.models import shipped_models
from derive.paper.audit import REFERENCE

#: every shipped model description (derive/models/*.toml)
MODELS = shipped_models()


@pytest.fixture(scope="session")
def ddebiftool_reference() -> dict:
    return json.loads(REFERENCE.read_text())


@pytest.fixture
def cli(capsys):
    """Run the command line in-process: cli(*args) -> (exit status, stdout, stderr)."""
    from derive.cli import main

    def run(*args: str) -> tuple[int, str, str]:
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = exc.code
        out = capsys.readouterr()
        return code, out.out, out.err

    return run
