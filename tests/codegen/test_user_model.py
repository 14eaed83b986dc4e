"""A model description that is not shipped (a TOML file written here: delays 1 : 1 : 2): its
C library renders, builds and agrees with the python backend (and the CasADi one);
``python -m derive derive --model FILE.toml --output DIR`` writes DIR/<name>/ and DIR/runtime/
only, the rendering of this process, and they compile with the strict flags alone; a model
name that is not a C identifier gives one line on stderr and exit status 2, and writes
nothing."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from codegen_helpers import (
    HAVE_CC,
    PUBLIC_API,
    assert_same_analysis,
    compile_c,
    default_point,
    random_points,
)

from derive.analysis import analyze
from derive.cache import model_quantities
from derive.codegen.generate import model_files, runtime_files
from derive.models import load, shipped_models

NAME = "user_delays_1_1_2"
DESCRIPTION = """\
# a description that is not shipped: foot pressure at tau, position at tau, velocity at 2 tau
[model]
name = "{name}"
saturation = "tanh"
summary = "test model of tests/codegen/test_user_model.py"

[[channels]]
signal = "foot"
delay = 1

[[channels]]
signal = "position"
delay = 1

[[channels]]
signal = "velocity"
delay = 2

[parameters]
kt = 471.0
mg = 600.0
l = 1.0
JA = 60.0
kf = 500.0
alpha = 15.0
F = 0.0083
P = 10.0
D = 3.0
"""

needs_cc = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")


def derive_command(model: Path, output: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "derive", "derive", "--model", str(model),
                             "--output", str(output)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=output,
                            env={**os.environ, "PYTHONHASHSEED": "7"})


@pytest.fixture(scope="module")
def user_model(tmp_path_factory):
    """(description, its TOML, the derive subprocesses (good and bad name), their outputs)."""
    tmp = tmp_path_factory.mktemp("user_model")
    toml = tmp / f"{NAME}.toml"
    toml.write_text(DESCRIPTION.format(name=NAME))
    bad = tmp / "bad_name.toml"
    bad.write_text(DESCRIPTION.format(name="bad-name"))
    desc = load(str(toml))
    model_quantities(desc)  # derived once here (and cached) before the subprocess reads it
    out, out_bad = tmp / "out", tmp / "out_bad"
    out.mkdir()
    out_bad.mkdir()
    procs = {"good": derive_command(toml, out), "bad": derive_command(bad, out_bad)}
    yield desc, toml, procs, out, out_bad
    for p in procs.values():
        if p.poll() is None:
            p.kill()
            p.wait()


@needs_cc
def test_its_library_builds_and_agrees_with_the_python_backend(user_model):
    from derive.backends import get_backend

    desc, _, _, _, _ = user_model
    assert desc.name == NAME and NAME not in shipped_models()
    lib = get_backend("c", desc).lib
    assert lib.prefix == NAME
    assert {f.removeprefix(f"{NAME}_") for f in lib.abi.FUNCTIONS} <= set(PUBLIC_API)
    p0, a0 = default_point(desc)
    hopf = 0
    for label, (p, a) in [("defaults", (p0, a0)),
                          *((f"random {i}", pa) for i, pa in
                            enumerate(random_points(desc, 5, seed=77)))]:
        ref = analyze(p, 1.5, model=desc, accel=a).to_json()
        for backend in ("c", "casadi"):
            got = analyze(p, 1.5, model=desc, accel=a, backend=backend).to_json()
            assert got["model"] == NAME and got["backend"] == backend
            assert_same_analysis(f"{NAME} {label} ({backend})", got, ref)
        hopf += ref["tau_c"] is not None
        st, h = lib.hopf_point(p, 1.5, A=a)
        assert (st == 0) == (ref["tau_c"] is not None)
    assert hopf >= 4


@needs_cc
def test_derive_model_file_writes_its_folder_and_the_runtime_which_compile(user_model,
                                                                           tmp_path):
    desc, _, procs, out, _ = user_model
    stdout, stderr = procs["good"].communicate(timeout=300)
    assert procs["good"].returncode == 0, stderr
    files = sorted(f.relative_to(out).as_posix() for f in out.rglob("*") if f.is_file())
    want = {**runtime_files(), **model_files(desc)}
    assert files == sorted(want)
    assert {f.split("/")[0] for f in files} == {NAME, "runtime"}
    for rel, text in want.items():
        assert (out / rel).read_text("utf-8") == text, rel
    main = tmp_path / "main.c"
    main.write_text(f'#include "{NAME}.h"\n\nint main(void)\n{{\n    {NAME}_params p = {{0}};\n'
                    f"    hb_crossing c[4];\n    int n = 0;\n"
                    f"    return {NAME}_crossings(&p, 1.0, c, 4, &n) == HB_OK;\n}}\n")
    res = compile_c([out / NAME / f"{NAME}.c", out / "runtime" / "hb_runtime.c", main],
                    [out / NAME, out / "runtime"], tmp_path / "main")
    assert res.returncode == 0 and res.stderr == "", f"{' '.join(res.args)}\n{res.stderr}"
    run = subprocess.run([str(tmp_path / "main")], check=False, timeout=30)
    assert run.returncode == 0  # J_A = 0: HB_INVALID_PARAMETER, not HB_OK


def test_a_model_name_that_is_not_a_c_identifier_is_one_line_and_exit_2(user_model):
    _, _, procs, _, out_bad = user_model
    stdout, stderr = procs["bad"].communicate(timeout=300)
    assert procs["bad"].returncode == 2, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and "bad-name" in lines[0] \
        and "C identifier" in lines[0], stderr
    assert "Traceback" not in stderr and stdout == ""
    assert not any(out_bad.iterdir())
