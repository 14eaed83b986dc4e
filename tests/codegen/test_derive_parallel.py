"""``python -m derive derive`` derives the models in worker processes: from an empty cache the
workers' derivation and code are byte for byte those of one process deriving the models one
after the other, with one progress line per model; a model that fails in a worker is one line
on stderr, exit status 2, and nothing is written.  (The shipped models in parallel against
this process's rendering: tests/codegen/test_golden.py.)"""

from __future__ import annotations

import re
import sys

import pytest

from derive.codegen import cli as codegen_cli
from derive.models.description import from_toml_text

#: two small descriptions that nothing else derives (two channels, no saturation: the
#: quickest derivations, about a second each)
TOML = """\
[model]
name = "{name}"
saturation = "none"
[[channels]]
signal = "foot"
delay = 1
[[channels]]
signal = "position"
delay = {p}
[parameters]
kt = 471.0
mg = 600.0
l = 1.0
JA = 60.0
kf = 500.0
alpha = 15.0
F = 0.0083
P = 10.0
"""
DESCS = [from_toml_text(TOML.format(name=n, p=p), n)
         for n, p in (("parallel_a", 1), ("parallel_b", 2))]
LINE = re.compile(r"\[(\d)/2\] (parallel_[ab]): derived \(.*\) in \d+\.\d s, "
                  r"code in \d+\.\d s \(10 files\)")


@pytest.mark.slow
def test_workers_derive_from_cold_the_bytes_of_one_process(tmp_path, monkeypatch):
    monkeypatch.delenv("DERIVE_NO_CACHE", raising=False)
    runs = {}
    for jobs in (2, 1):  # the workers first: this process has derived nothing of these yet
        monkeypatch.setenv("HOPF_BALANCE_CACHE", str(tmp_path / f"cache-{jobs}"))
        lines: list[str] = []
        runs[jobs] = codegen_cli.rendered_models(DESCS, jobs=jobs, progress=lines.append)
        found = [LINE.fullmatch(ln) for ln in lines]
        assert all(found) and len(found) == 2, lines
        assert sorted(m.group(2) for m in found) == ["parallel_a", "parallel_b"]
        assert [m.group(1) for m in found] == ["1", "2"]
        # each run derived into its own (empty) cache: one entry per model
        assert len(list((tmp_path / f"cache-{jobs}" / "derivation").glob("*.json"))) == 2
    assert sorted(runs[2]) == sorted(runs[1]) == sorted(
        [f"{d.name}/{d.name}{s}" for d in DESCS
         for s in (".h", ".c", "_float.h", "_float.c", "_control.h", "_control.c",
                   "_control_float.h", "_control_float.c", "_abi.py", "_casadi.py")]
        + ["runtime/hb_runtime.c", "runtime/hb_runtime.h", "runtime/hb_runtime_api.h",
           "runtime/hb_delay.c"])
    assert runs[2] == runs[1]


@pytest.mark.skipif(sys.platform != "linux", reason="the workers see the patch only when forked")
@pytest.mark.parametrize("jobs", ["2", "1"])
def test_a_model_that_fails_is_one_line_and_nothing_is_written(jobs, tmp_path, monkeypatch,
                                                               cli):
    def derivation(desc):
        if desc.name == "paper":
            raise ArithmeticError("model paper: no Hopf point\nsecond line")
        return {}, 0.0, "pretended"

    def code(desc):
        return {f"{desc.name}/{desc.name}.c": "int x;\n"}, "code pretended"

    monkeypatch.setattr(codegen_cli, "_derivation", derivation)
    monkeypatch.setattr(codegen_cli, "_code", code)
    code, out, err = cli("derive", "--output", str(tmp_path), "--jobs", jobs)
    assert code == 2 and out == ""
    lines = err.splitlines()
    assert lines[-1].startswith("error: ") and "no Hopf point" in lines[-1], err
    assert "second line" not in err and "Traceback" not in err
    assert all(re.fullmatch(r"\[\d/5\] \w+: pretended, code pretended", ln)
               for ln in lines[:-1]), err
    if jobs == "2":
        assert lines[-1] == ("error: deriving model paper: ArithmeticError: model paper: no "
                             "Hopf point (run with --jobs 1 for the traceback)")
    assert list(tmp_path.iterdir()) == []


def test_jobs_must_be_positive(cli, tmp_path):
    code, out, err = cli("derive", "--output", str(tmp_path), "--jobs", "0")
    assert code == 2 and err.strip() == "error: --jobs must be at least 1, got 0"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(sys.platform != "linux", reason="the workers see the patch only when forked")
def test_a_worker_that_dies_is_one_line_and_nothing_is_written(tmp_path, monkeypatch, cli):
    import os

    def derivation(desc):
        if desc.name == "paper":
            os._exit(3)  # as if killed
        return {}, 0.0, "pretended"

    monkeypatch.setattr(codegen_cli, "_derivation", derivation)
    monkeypatch.setattr(codegen_cli, "_code", lambda desc: ({}, "code pretended"))
    code, out, err = cli("derive", "--output", str(tmp_path), "--jobs", "2")
    assert code == 2 and out == ""
    assert err.splitlines()[-1].startswith("error: deriving the models: BrokenProcessPool"), err
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == []
