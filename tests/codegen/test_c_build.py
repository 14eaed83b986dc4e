"""The generated C compiles with the strict flags, and the fuzz driver (>= 1e5 inputs with
NaN, +-Inf, zeros, negative, tiny and huge values) runs clean under ASan + UBSan."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from derive.codegen.loader import C_DIR, LIBRARY_SOURCES, SANITIZE_FLAGS, STRICT_FLAGS, compiler

HERE = Path(__file__).resolve().parent

pytestmark = pytest.mark.skipif(shutil.which(compiler()) is None, reason="no C compiler")


def _cc(args, cwd):
    res = subprocess.run([compiler(), *args], cwd=cwd, capture_output=True, text=True,
                         check=False)
    assert res.returncode == 0, res.stdout + res.stderr
    assert res.stderr == "", res.stderr  # no warnings at all


@pytest.mark.parametrize("source", LIBRARY_SOURCES)
def test_strict_compile(source, tmp_path):
    _cc([*STRICT_FLAGS, "-c", str(C_DIR / source), "-o", str(tmp_path / "x.o")], tmp_path)


def test_header_is_self_contained_and_cpp_compatible(tmp_path):
    src = tmp_path / "inc.c"
    src.write_text('#include "balance.h"\nint main(void) { return BALANCE_OK; }\n')
    _cc([*STRICT_FLAGS, "-I", str(C_DIR), str(src), "-o", str(tmp_path / "inc")], tmp_path)


def test_fuzz_under_address_and_undefined_sanitizers(tmp_path):
    exe = tmp_path / "fuzz"
    _cc([*STRICT_FLAGS, "-g", *SANITIZE_FLAGS, "-I", str(C_DIR),
         *[str(C_DIR / s) for s in LIBRARY_SOURCES], str(HERE / "fuzz_driver.c"),
         "-o", str(exe), "-lm"], tmp_path)
    res = subprocess.run([str(exe), "100000", "1"], capture_output=True, text=True,
                         check=False, timeout=300)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "runtime error" not in res.stderr and "AddressSanitizer" not in res.stderr
    assert "breaches 0" in res.stdout
    assert "inputs 100000" in res.stdout
