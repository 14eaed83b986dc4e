"""The golden check: generated/ is exactly what the templates produce now (both ways), every
file carries the banner, and regeneration is byte-reproducible across processes."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from derive.codegen.cli import REGENERATE_COMMAND, compare_trees
from derive.codegen.generate import GENERATED_DIR, generate

ROOT = GENERATED_DIR.parent


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("generated")
    generate(out)
    return out


def test_generated_is_up_to_date(regenerated):
    problems = compare_trees(regenerated, GENERATED_DIR)
    assert not problems, "\n".join(problems) + f"\n\ngenerated/ is stale; run: {REGENERATE_COMMAND}"


def test_every_file_has_the_banner_and_no_dates(regenerated):
    files = [f for f in regenerated.rglob("*") if f.is_file()]
    assert files
    for f in files:
        text = f.read_text("utf-8")
        first = text.splitlines()[0]
        assert re.fullmatch(r"(/\* |# )generated from templates/\S+\.jinja \u2014 do not edit"
                            r"( \*/)?", first), (f, first)
        assert (ROOT / "templates" / first.split()[3].removeprefix("templates/")).exists()
        assert not re.search(r"\b20\d\d-\d\d-\d\d\b", text), f
        assert "sympy 1." not in text.lower() and "version" not in first.lower()


def test_reproducible_in_a_fresh_process_with_another_hash_seed(regenerated, tmp_path):
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    res = subprocess.run([sys.executable, "-m", "derive.codegen", "derive", "--output",
                          str(tmp_path)], cwd=ROOT, env=env, capture_output=True, text=True,
                         check=False)
    assert res.returncode == 0, res.stderr
    assert compare_trees(regenerated, tmp_path) == []


def test_check_mode_reports_a_stale_tree(tmp_path):
    from derive.codegen.cli import main

    generate(tmp_path)
    assert main(["derive", "--check", "--output", str(tmp_path)]) == 0
    (tmp_path / "c" / "balance.c").write_text("stale\n")
    (tmp_path / "c" / "extra.c").write_text("extra\n")
    assert main(["derive", "--check", "--output", str(tmp_path)]) == 1


def test_every_shipped_model_has_a_folder_and_stale_ones_are_reported(tmp_path):
    from derive import description
    from derive.codegen.cli import main

    generate(tmp_path)
    suffixes = (".h", ".c", "_roots.c", "_abi.py", "_casadi.py")
    for name in description.shipped_models():
        assert sorted(f.name for f in (tmp_path / name).iterdir()) == \
            sorted(f"{name}{s}" for s in suffixes)
        assert main(["derive", "--check", "--model", name, "--output", str(tmp_path)]) == 0
    (tmp_path / "paper" / "paper_roots.c").write_text("stale\n")
    assert main(["derive", "--check", "--model", "paper", "--output", str(tmp_path)]) == 1
    assert main(["derive", "--check", "--output", str(tmp_path)]) == 1
