"""Fixtures shared by every test: the shipped models and the DDE-BIFTOOL reference (data of
another tool, shipped with the audit: derive/paper/reference/, nothing outside the clone)."""

import json
import os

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


def prefill_cache(jobs: int) -> tuple[int, float]:
    """Derive and render every shipped model into the user's cache, up to ``jobs`` models at
    once (``make derive``'s pool, :func:`derive.codegen.cli.rendered_models`: the longest
    first), so that the test workers find them there instead of each doing the same
    derivations and renderings at the same time (a cold run, as on a fresh machine); with the
    cache filled it only finds them.  A model that fails is left to its tests to report.
    Returns (models, seconds)."""
    import time

    from derive.codegen.cli import rendered_models
    from derive.models import load

    t0 = time.perf_counter()
    try:
        rendered_models([load(n) for n in MODELS], jobs)
    except ValueError:  # a model that fails: its own tests say so
        pass
    return len(MODELS), time.perf_counter() - t0


def pytest_sessionstart(session: pytest.Session) -> None:
    """Before the pytest-xdist workers start (``make test``: ``-n 2`` or more), the
    controller prefills the cache with the shipped models (:func:`prefill_cache`)."""
    config = session.config
    if hasattr(config, "workerinput"):  # an xdist worker: the controller did it
        return
    jobs = getattr(config.option, "numprocesses", None)
    if not isinstance(jobs, int) or jobs < 2 or os.environ.get("DERIVE_NO_CACHE") == "1":
        return
    n, seconds = prefill_cache(jobs)
    reporter = config.pluginmanager.get_plugin("terminalreporter")
    if reporter is not None:
        reporter.write_line(f"cache prefilled: {n} shipped models derived and rendered, "
                            f"or found, in {seconds:.1f} s")
