"""MISRA-related checks of the generated C and its runtime in both precisions (issue 11, item
6): not one -Wfloat-equal site (exact comparisons are written as fabs(x) <= 0, the same truth
table), clang-tidy clean, the runtime also built with -DHB_FLOAT=1.  cppcheck's MISRA addon
and the deviations file are checked once, by tests/embedded/test_misra_tooling.py
(derive.bench.misra, both configurations)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from codegen_helpers import GENERATED, HAVE_CC, MODELS

from derive.backends.build import STRICT_FLAGS, compiler

ROOT = GENERATED.parent
RUNTIME = GENERATED / "runtime"
def _sources() -> list[Path]:
    return sorted([*RUNTIME.glob("*.c"), *(p for m in MODELS for p in (GENERATED / m).glob("*.c"))])


@pytest.mark.skipif(not HAVE_CC, reason="no C compiler")
@pytest.mark.parametrize("precision", ["double", "float"])
def test_no_float_equal_comparison(precision, tmp_path):
    flags = [*STRICT_FLAGS, "-Wfloat-equal", *(["-DHB_FLOAT=1"] if precision == "float" else [])]
    for src in _sources():
        if (precision == "float") != ("_float" in src.stem) and src.parent != RUNTIME:
            continue
        cmd = [compiler(), *flags, f"-I{RUNTIME}", f"-I{src.parent}", "-c", str(src), "-o",
               str(tmp_path / "x.o")]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        assert res.returncode == 0 and res.stderr == "", " ".join(cmd) + "\n" + res.stderr


@pytest.mark.skipif(shutil.which("clang-tidy") is None, reason="clang-tidy not installed")
@pytest.mark.parametrize("precision", ["double", "float"])
def test_clang_tidy_bugprone_and_cert_clean(precision, tmp_path):
    """clang-tidy with the repository's .clang-tidy (bugprone-*, cert-*) over the runtime and
    the paper's generated C: not one warning."""
    suffix = "_float" if precision == "float" else ""
    sources = [RUNTIME / "hb_runtime.c", RUNTIME / "hb_delay.c",
               GENERATED / "paper" / f"paper{suffix}.c",
               GENERATED / "paper" / f"paper_control{suffix}.c"]
    defines = ["-DHB_FLOAT=1"] if precision == "float" else []
    res = subprocess.run(["clang-tidy", "--quiet", *map(str, sources), "--", "-std=c99",
                          *defines, f"-I{RUNTIME}", f"-I{GENERATED / 'paper'}"],
                         capture_output=True, text=True, check=False, timeout=600, cwd=ROOT)
    warnings = [ln for ln in res.stdout.splitlines() if "warning:" in ln or "error:" in ln]
    assert not warnings, "\n".join(warnings[:30])
