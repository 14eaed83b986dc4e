"""MISRA C:2012 evidence for the generated C and its runtime (issue 11, item 6).

(a) cppcheck's MISRA addon over the runtime and every model's generated C (double, float,
control fast path in both): no finding of a required (or mandatory) rule except those listed in
docs/misra-deviations.txt, each with its rationale; (b) not one -Wfloat-equal site, in either
precision (exact comparisons are written as fabs(x) <= 0, the same truth table).
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest
from codegen_helpers import GENERATED, HAVE_CC, MODELS

from derive.backends.build import STRICT_FLAGS, compiler

ROOT = GENERATED.parent
DEVIATIONS = ROOT / "docs" / "misra-deviations.txt"
RUNTIME = GENERATED / "runtime"
#: the advisory rules of MISRA C:2012 (with amendments 1 and 2); every other rule the addon
#: reports is required or mandatory
ADVISORY = {"1.2", "2.3", "2.4", "2.5", "2.6", "2.7", "4.2", "5.9", "8.7", "8.9", "8.11",
            "8.13", "10.5", "11.4", "11.5", "12.1", "12.3", "12.4", "13.3", "13.4", "15.1",
            "15.4", "15.5", "17.5", "17.8", "18.5", "19.2", "20.1", "20.5", "20.10", "21.12"}


def _sources() -> list[Path]:
    return sorted([*RUNTIME.glob("*.c"), *(p for m in MODELS for p in (GENERATED / m).glob("*.c"))])


def test_deviations_file_has_a_rationale_on_every_line():
    lines = [ln for ln in DEVIATIONS.read_text().splitlines() if ln and not ln.startswith("#")]
    assert lines, "no deviation listed"
    for line in lines:
        m = re.fullmatch(r"misra-c2012-(\d+\.\d+):(\S+) // (.{20,})", line)
        assert m, f"not '<id>:<file> // <rationale>': {line}"
        assert m.group(1) not in ADVISORY, f"an advisory rule needs no deviation: {line}"


@pytest.mark.skipif(shutil.which("cppcheck") is None, reason="cppcheck not installed")
def test_no_required_misra_finding_outside_the_deviations(tmp_path):
    includes = [f"-I{RUNTIME}", *(f"-I{GENERATED / m}" for m in MODELS)]
    cmd = ["cppcheck", "--std=c99", "--language=c", "--addon=misra", "--quiet",
           f"--suppressions-list={DEVIATIONS}", "--template={file}:{line}:{id}", *includes,
           *map(str, _sources())]
    res = subprocess.run(cmd, capture_output=True, text=True, check=False, timeout=600,
                         cwd=tmp_path)
    if "misra" not in res.stderr and "Failed to load" in res.stderr + res.stdout:
        pytest.skip("cppcheck has no MISRA addon")
    findings = re.findall(r"^(\S+):(\d+):misra-c2012-(\d+\.\d+)$", res.stderr, re.M)
    assert findings, "the MISRA addon reported nothing at all: did it run?\n" + res.stderr[:2000]
    required = [f"{Path(f).relative_to(ROOT)}:{line}: rule {rule}"
                for f, line, rule in findings if rule not in ADVISORY]
    assert not required, "\n".join(required[:40])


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
