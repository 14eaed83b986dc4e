"""The golden check: generated/ is exactly what the generator renders now (compared both ways:
missing, extra and changed files, with a unified diff and the command that updates it); every
generated file carries the banner naming its template, and nothing that changes between runs
(dates, versions, paths); the runtime copies are the package's hand-written files; rendering is
byte-reproducible in a fresh process with another hash seed; ``derive --check`` reports a
stale tree and a stale model folder."""

from __future__ import annotations

import difflib
import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from codegen_helpers import GENERATED, MODELS

from derive.codegen.cli import main as codegen_main
from derive.codegen.generate import RUNTIME_DIR, rendered_files, write_files
from derive.codegen.render import TEMPLATE_DIR

UPDATE = "make derive  (or: python -m derive derive)"
#: the files of one model's folder: the double library, the float library, the control fast
#: path in both precisions, the ABI and the CasADi builders
SUFFIXES = (".h", ".c", "_float.h", "_float.c", "_control.h", "_control.c",
            "_control_float.h", "_control_float.c", "_abi.py", "_casadi.py")
#: the hand-written runtime: its header, the per-precision declarations, the root solving and
#: the delay line
RUNTIME_FILES = {"hb_runtime.h", "hb_runtime_api.h", "hb_runtime.c", "hb_delay.c"}
BANNER = re.compile(r"(/\* |# )generated from derive/codegen/templates/(\S+\.jinja) "
                    r"\u2014 do not edit( \*/)?")


def tree(root: Path) -> dict[str, bytes]:
    """Relative path -> bytes of every file under root (__pycache__, ignored by git, aside)."""
    return {f.relative_to(root).as_posix(): f.read_bytes() for f in sorted(root.rglob("*"))
            if f.is_file() and "__pycache__" not in f.parts}


def differences(expected: dict[str, bytes], actual: dict[str, bytes], name: str) -> list[str]:
    """Missing, extra and changed files of ``actual`` (called ``name``), with unified diffs."""
    out = []
    for rel in sorted(set(expected) | set(actual)):
        if rel not in actual:
            out.append(f"missing in {name}: {rel}")
        elif rel not in expected:
            out.append(f"extra in {name} (not generated): {rel}")
        elif expected[rel] != actual[rel]:
            out.append("".join(difflib.unified_diff(
                actual[rel].decode("utf-8", "replace").splitlines(keepends=True),
                expected[rel].decode("utf-8", "replace").splitlines(keepends=True),
                fromfile=f"{name}/{rel}", tofile=f"rendered/{rel}", n=2))[:20000])
    return out


@pytest.fixture(scope="module")
def rendered() -> dict[str, bytes]:
    """Every file rendered in this process (one rendering for the module)."""
    return {rel: text.encode("utf-8") for rel, text in rendered_files().items()}


@pytest.fixture(scope="module")
def fresh_process(tmp_path_factory) -> tuple[subprocess.Popen, Path]:
    """``python -m derive derive --output DIR --jobs 2`` (two worker processes, whatever the
    CPUs) in a fresh process with another hash seed, run from an empty folder; started first
    so that it runs beside this process's rendering (one model after the other)."""
    out = tmp_path_factory.mktemp("fresh")
    seed = "12345" if os.environ.get("PYTHONHASHSEED") != "12345" else "54321"
    env = {**os.environ, "PYTHONHASHSEED": seed}
    proc = subprocess.Popen([sys.executable, "-m", "derive", "derive", "--output", str(out),
                             "--jobs", "2"],
                            cwd=out, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    yield proc, out
    if proc.poll() is None:
        proc.kill()
        proc.wait()


@pytest.fixture(scope="module")
def fresh_run(fresh_process) -> tuple[int, str, str, Path]:
    """(exit status, stdout, stderr, output folder) of the fresh process, once it is done."""
    proc, out = fresh_process
    stdout, stderr = proc.communicate(timeout=300)
    return proc.returncode, stdout, stderr, out


@pytest.mark.slow
def test_generated_equals_a_fresh_rendering(rendered):
    problems = differences(rendered, tree(GENERATED), "generated")
    assert not problems, "\n".join(problems) + f"\n\ngenerated/ is stale; run: {UPDATE}"


def test_generated_holds_only_the_model_folders_and_the_runtime():
    tops = {p.name for p in GENERATED.iterdir() if p.name != "__pycache__"}
    assert tops == {*MODELS, "runtime"}
    for name in MODELS:
        files = {p.name for p in (GENERATED / name).iterdir() if p.name != "__pycache__"}
        assert files == {f"{name}{s}" for s in SUFFIXES}, name


def test_runtime_copies_are_the_hand_written_runtime():
    hand_written = {p.name: p.read_bytes() for p in RUNTIME_DIR.iterdir()
                    if p.suffix in (".c", ".h")}
    assert set(hand_written) == RUNTIME_FILES
    assert tree(GENERATED / "runtime") == hand_written


def test_every_generated_file_has_the_banner_and_nothing_that_changes():
    """On the committed generated/ (the slow test above shows it is a fresh rendering)."""
    rendered = tree(GENERATED)
    versions = [importlib.metadata.version(d) for d in ("sympy", "jinja2", "casadi")]
    models = [rel for rel in rendered if not rel.startswith("runtime/")]
    assert len(models) == len(MODELS) * len(SUFFIXES)
    for rel in models:
        text = rendered[rel].decode("utf-8")
        first = text.split("\n", 1)[0]
        m = BANNER.fullmatch(first)
        assert m, (rel, first)
        assert (m.group(1) == "# ") == rel.endswith(".py") and bool(m.group(3)) != \
            rel.endswith(".py"), (rel, first)
        template = m.group(2)
        assert (TEMPLATE_DIR / template).is_file(), (rel, template)
        prefix = rel.split("/")[0]
        # one template per file kind: the float files are the same template in float
        single = Path(rel).name.replace(prefix, "MODEL", 1).replace("_float.", ".")
        assert Path(template).name == single + ".jinja"
        assert not re.search(r"\b(19|20)\d\d-[01]\d-[0-3]\d\b", text), f"{rel}: a date"
        assert not re.search(r"\b\d\d:\d\d:\d\d\b", text), f"{rel}: a time of day"
        for v in versions:
            assert not re.search(rf"(?<![\d.]){re.escape(v)}(?![\d.])", text), \
                f"{rel}: a tool version {v}"
        for path in {str(Path.home()), str(GENERATED.parent), sys.prefix}:
            assert path not in text, f"{rel}: a local path {path}"


@pytest.mark.slow
def test_reproducible_in_a_fresh_process_with_another_hash_seed(fresh_process, rendered,
                                                               fresh_run):
    """The fresh process derives in two worker processes: the same bytes as this process,
    which renders the models one after the other."""
    code, _, stderr, out = fresh_run
    assert code == 0, stderr
    assert not differences(rendered, tree(out), "fresh")


@pytest.mark.slow
def test_derive_says_what_each_model_took_in_one_line(fresh_run):
    """One progress line per shipped model on stderr, counted as they finish: the model,
    whether it was derived or read from the cache, what was derived, the seconds of the
    derivation and of the code; stdout keeps the one summary line."""
    code, stdout, stderr, out = fresh_run
    assert code == 0, stderr
    line = re.compile(r"\[(\d+)/(\d+)\] (\w+): (derived|derivation read from the cache) "
                      r"\(D\(lambda\), frequency polynomial of degree (\d+), E1 of degree \d+, "
                      r"gamma and Delta by both routes: \d+ quantities\) in \d+\.\d s, "
                      r"code in \d+\.\d s \(10 files\)")
    lines = stderr.splitlines()
    found = [line.fullmatch(ln) for ln in lines]
    assert all(found), stderr
    assert sorted(int(m.group(1)) for m in found) == list(range(1, len(MODELS) + 1))
    assert {m.group(2) for m in found} == {str(len(MODELS))}
    assert sorted(m.group(3) for m in found) == sorted(MODELS)
    assert {m.group(3): m.group(5) for m in found}["paper"] == "8"  # the octic (17)
    assert stdout.splitlines() == [f"wrote {len(MODELS) * len(SUFFIXES) + len(RUNTIME_FILES)} "
                                   f"files under "
                                   f"{out}/ ({', '.join(sorted([*MODELS, 'runtime']))})"]


@pytest.mark.slow
def test_check_reports_a_stale_tree_and_a_stale_model_folder(tmp_path, rendered, capsys):
    write_files({rel: data.decode("utf-8") for rel, data in rendered.items()}, tmp_path)
    out = str(tmp_path)
    assert codegen_main(["derive", "--check", "--output", out]) == 0
    for name in MODELS:
        assert codegen_main(["derive", "--check", "--model", name, "--output", out]) == 0
    capsys.readouterr()

    stale = tmp_path / "paper" / "paper.c"
    stale.write_text(stale.read_text().replace("return HB_OK;", "return HB_NONFINITE;", 1))
    assert codegen_main(["derive", "--check", "--model", "paper", "--output", out]) == 1
    report = capsys.readouterr()
    assert "+++ " in report.out and "-    return HB_NONFINITE;" in report.out
    assert f"run: python -m derive derive --model paper --output {out}" in report.err
    other = next(n for n in MODELS if n != "paper")
    assert codegen_main(["derive", "--check", "--model", other, "--output", out]) == 0
    assert codegen_main(["derive", "--check", "--output", out]) == 1
    assert "is stale" in capsys.readouterr().err

    # a missing and an extra file are stale too, also when the changed file is restored
    stale.write_bytes(rendered["paper/paper.c"])
    (tmp_path / other / f"{other}_abi.py").unlink()
    assert codegen_main(["derive", "--check", "--output", out]) == 1
    assert f"missing in {out}: {other}/{other}_abi.py" in capsys.readouterr().out
    assert codegen_main(["derive", "--check", "--model", other, "--output", out]) == 1
    write_files({f"{other}/{other}_abi.py": rendered[f"{other}/{other}_abi.py"].decode()},
                tmp_path)
    (tmp_path / "runtime" / "extra.c").write_text("int extra;\n")
    assert codegen_main(["derive", "--check", "--output", out]) == 1
    assert "runtime/extra.c" in capsys.readouterr().out
    (tmp_path / "runtime" / "extra.c").unlink()
    shutil.rmtree(tmp_path / "paper")
    assert codegen_main(["derive", "--check", "--model", "paper", "--output", out]) == 1
    assert codegen_main(["derive", "--check", "--output", out]) == 1
