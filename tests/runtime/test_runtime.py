"""The hand-written root-finding runtime (derive/codegen/runtime/hb_runtime.[ch]).

(a) hb_runtime.c compiles without a single warning under the strict flags (and under a wider
set of warnings, and with clang when installed); (b) the header compiles as C++ and links
against the C object (extern "C"); (c) tests/runtime/test_runtime.c (synthetic models with
closed-form crossings, hb_real_roots on known polynomials, buffers, NaN/Inf, the limits) runs
clean under ASan + UBSan, with the default HB_MAX_CROSSINGS and with a huge one; (d) cppcheck
finds no error-class defect (when installed); plus the source rules: no recursion and no
dynamic stack (gcc's call graph), no heap or I/O, no mutable file-scope state, lines <= 100.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from derive.codegen.generate import RUNTIME_DIR as RUNTIME

SOURCE = RUNTIME / "hb_runtime.c"
HEADER = RUNTIME / "hb_runtime.h"
API_HEADER = RUNTIME / "hb_runtime_api.h"
DELAY = RUNTIME / "hb_delay.c"
TEST_SOURCE = Path(__file__).resolve().parent / "test_runtime.c"

CC = os.environ.get("CC", "cc")
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"]
# everything the runtime is written to pass ("where feasible" in its brief: all of them are)
EXTRA_WARNINGS = ["-Wconversion", "-Wshadow", "-Wfloat-equal", "-Wcast-qual",
                  "-Wstrict-prototypes", "-Wmissing-prototypes", "-Wundef",
                  "-Wdouble-promotion", "-Wvla", "-Wswitch-default", "-Wswitch-enum",
                  "-Wredundant-decls", "-Wold-style-definition"]
SANITIZE = ["-fsanitize=address,undefined", "-fno-omit-frame-pointer",
            "-fno-sanitize-recover=all"]
#: the test program's polynomials go up to degree 32 and its models to 2 * 32^2 branches
TEST_LIMITS = ["-DHB_MAX_DEGREE=32", "-DHB_MAX_BRANCHES=2048"]
#: stack of the deepest call chain at the default HB_MAX_DEGREE = 16, HB_MAX_BRANCHES = 256
#: (measured with gcc 12 on x86-64: 8432 bytes at -O0, 11616 at -O2, 2026-12-24)
STACK_BUDGET = 12 * 1024

pytestmark = pytest.mark.skipif(shutil.which(CC) is None, reason=f"no C compiler ({CC!r})")


def _run(cmd: list[str], cwd: Path, timeout: float = 60) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=False,
                          timeout=timeout, stdin=subprocess.DEVNULL)


def _compile(cmd: list[str], cwd: Path) -> None:
    res = _run(cmd, cwd)
    assert res.returncode == 0, " ".join(cmd) + "\n" + res.stdout + res.stderr
    assert res.stderr == "", res.stderr  # not a single warning


@pytest.mark.parametrize("flags", [STRICT, STRICT + EXTRA_WARNINGS, [*STRICT[:-1], "-O0"],
                                   [*STRICT[:-1], "-O3"]],
                         ids=["strict", "extra-warnings", "O0", "O3"])
def test_runtime_compiles_without_warnings(flags, tmp_path):
    for precision in ([], ["-DHB_FLOAT=1"]):
        for src in (SOURCE, DELAY):
            _compile([CC, *flags, *precision, "-c", str(src), "-o", str(tmp_path / "hb.o")],
                     tmp_path)


def test_clang_if_installed(tmp_path):
    if shutil.which("clang") is None:
        pytest.skip("clang not installed (the runtime is compiled with cc only)")
    _compile(["clang", *STRICT, *EXTRA_WARNINGS, "-c", str(SOURCE), "-o",
              str(tmp_path / "hb.o")], tmp_path)


def test_header_compiles_and_links_as_cpp(tmp_path):
    cxx = next((c for c in ("g++", "c++", "clang++") if shutil.which(c)), None)
    if cxx is None:
        pytest.skip("no C++ compiler (g++, c++, clang++) installed")
    obj = tmp_path / "hb.o"
    _compile([CC, *STRICT, "-c", str(SOURCE), "-o", str(obj)], tmp_path)
    main = tmp_path / "main.cpp"
    main.write_text(
        '#include "hb_runtime.h"\n'
        "int main() {\n"
        "    hb_model m = hb_model();\n"
        "    int n = -1;\n"
        "    const double c[3] = {1.0, 0.0, -1.0};\n"
        "    double r[2];\n"
        "    if (hb_unstable_roots_at_zero_delay(&m, &n) != HB_INVALID_ARGUMENT) return 1;\n"
        "    if (hb_real_roots(c, 2, -2.0, 2.0, r, &n) != HB_OK || n != 2) return 2;\n"
        "    return hb_status_message(HB_OK)[0] == '\\0' ? 3 : 0;\n"
        "}\n")
    exe = tmp_path / "main"
    for std in ("c++98", "c++17"):
        _compile([cxx, f"-std={std}", "-Wall", "-Wextra", "-Werror", "-pedantic", "-I",
                  str(RUNTIME), str(main), str(obj), "-o", str(exe), "-lm"], tmp_path)
        res = _run([str(exe)], tmp_path)
        assert res.returncode == 0, (std, res.returncode, res.stderr)


@pytest.mark.parametrize("defines", [[], ["-DHB_MAX_CROSSINGS=1000000000"]],
                         ids=["default-limit", "huge-limit"])
def test_runtime_tests_under_sanitizers(defines, tmp_path):
    exe = tmp_path / "test_runtime"
    _compile([CC, *STRICT, "-g", *SANITIZE, *TEST_LIMITS, *defines, "-I", str(RUNTIME),
              str(TEST_SOURCE),
              str(SOURCE), "-o", str(exe), "-lm"], tmp_path)
    res = _run([str(exe)], tmp_path, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "runtime error" not in res.stderr, res.stderr
    assert "Sanitizer" not in res.stderr, res.stderr
    summary = re.search(r"^runtime: (\d+) passed, (\d+) failed$", res.stdout, re.M)
    assert summary is not None, res.stdout
    assert int(summary.group(2)) == 0 and int(summary.group(1)) > 1500, res.stdout


@pytest.mark.parametrize("precision", ["-UHB_FLOAT", "-DHB_FLOAT=1"], ids=["double", "float"])
def test_cppcheck_finds_no_error(precision, tmp_path):
    """Each precision on its own (cppcheck's default mixes the configurations of the
    HB_FLOAT branches: a double array read as a float one)."""
    cppcheck = shutil.which("cppcheck")
    if cppcheck is None:
        pytest.skip("cppcheck not installed")
    res = _run([cppcheck, "--std=c99", "--language=c", "--enable=warning,portability",
                "--inline-suppr", "--quiet", "--template={severity}:{id}:{line}:{message}",
                precision, f"-I{RUNTIME}", str(SOURCE)], tmp_path, timeout=120)
    findings = [line for line in res.stderr.splitlines() if line.strip()]
    errors = [line for line in findings if line.startswith("error:")]
    assert not errors, "\n".join(findings)


@pytest.mark.parametrize("optimisation", ["-O0", "-O2"])
def test_no_recursion_and_bounded_stack(optimisation, tmp_path):
    """gcc's call graph of the runtime has no cycle (MISRA C:2012 rule 17.2; the callbacks
    are indirect calls, outside the graph; -O0 keeps every call of the source, -O2 is what
    runs), every frame is static and the deepest chain of frames stays within the budget."""
    probe = _run([CC, "-fcallgraph-info=su", "-x", "c", "-c", "-", "-o",
                  str(tmp_path / "probe.o")], tmp_path)
    if probe.returncode != 0:
        pytest.skip(f"{CC} has no -fcallgraph-info (gcc >= 10 has)")
    _compile([CC, *STRICT[:-1], optimisation, "-fcallgraph-info=su", "-c", str(SOURCE),
              "-o", str(tmp_path / "hb.o")], tmp_path)
    text = (tmp_path / "hb.ci").read_text()
    frames = {}
    for title, label in re.findall(r'node: \{ title: "([^"]+)" label: "([^"]+)"', text):
        stack = re.search(r"(\d+) bytes \((\w+)\)", label)
        if stack is not None:  # external functions (libm) have no frame here
            assert stack.group(2) == "static", f"{title}: {stack.group(0)}"
            frames[title] = int(stack.group(1))
    edges: dict[str, set[str]] = {}
    for src, dst in re.findall(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', text):
        edges.setdefault(src, set()).add(dst)
    assert frames, "no function in the call graph"
    depth: dict[str, int] = {}
    for start in frames:  # iterative depth-first search: a back edge is a cycle
        stack = [(start, iter(sorted(edges.get(start, ()))))]
        on_path = {start}
        while stack:
            node, children = stack[-1]
            child = next(children, None)
            if child is None:
                stack.pop()
                on_path.discard(node)
                below = max((depth[c] for c in edges.get(node, ()) if c in depth), default=0)
                depth[node] = frames.get(node, 0) + below
            elif child in on_path:
                pytest.fail(f"recursion: {node} -> {child}")
            elif child not in depth:
                on_path.add(child)
                stack.append((child, iter(sorted(edges.get(child, ())))))
    deepest = max(depth.values())
    print(f"deepest chain of frames ({optimisation}): {deepest} bytes")
    assert deepest <= STACK_BUDGET, f"deepest chain of frames {deepest} bytes"


def test_source_rules():
    """No heap, no I/O, no mutable file-scope state, lines of at most 100 characters."""
    for path in (SOURCE, HEADER, API_HEADER, DELAY, TEST_SOURCE, Path(__file__)):
        for number, line in enumerate(path.read_text().splitlines(), 1):
            assert len(line) <= 100, f"{path.name}:{number}: {len(line)} characters"
    code = re.sub(r"/\*.*?\*/", "", SOURCE.read_text() + DELAY.read_text(), flags=re.S)
    for banned in ("malloc", "calloc", "realloc", "free(", "alloca", "printf", "fopen",
                   "stdio.h", "stdlib.h", "goto", "setjmp"):
        assert banned not in code, banned
    # file-scope declarations starting with "static" are functions (a "(" before any "=")
    for line in code.splitlines():
        if line.startswith("static") and not re.match(r"static [^=;]*\(", line):
            pytest.fail(f"file-scope static data: {line}")
        assert not re.match(r"(const )?(double|int|hb_\w+) \w+( =|;|\[)", line), line


#: (define, model, precision): a cap of one step, and a library in which it bites -- a bracket
#: of one Newton/bisection step converges for no root of the frequency polynomial; a polish of
#: one Newton step leaves some of the float library's poor candidates of the degree-12 models
#: (found to about 1e-3 only) unconverged
CAPS = [("-DHB_BRACKET_ITERATIONS=1", "paper", "double"),
        ("-DHB_BRACKET_ITERATIONS=1", "paper", "float"),
        ("-DHB_POLISH_ITERATIONS=1", "delays_1_3_3", "float")]


@pytest.mark.parametrize(("define", "name", "precision"), CAPS,
                         ids=[f"{d[2:].split('=')[0]}-{n}-{p}" for d, n, p in CAPS])
def test_iteration_caps_give_a_status(define, name, precision):
    """Reaching HB_BRACKET_ITERATIONS or HB_POLISH_ITERATIONS without convergence is
    HB_LIMIT_REACHED (the old runtime bounded the error silently and returned HB_OK, or
    rejected the crossing and returned a later tau_c): over 2000 random parameter sets the
    capped library returns LIMIT_REACHED for some, and where it returns OK its tau_c is the
    default library's (to the precision's root tolerance)."""
    import numpy as np

    from derive.backends.build import STRICT_FLAGS, shared_library
    from derive.backends.c import ModelLibrary
    from derive.models import load

    desc = load(name)
    rng = np.random.default_rng(13)
    low = np.array([300.0, 500.0, 0.8, 40.0, 200.0, 0.0, 5.0, 1.0, 5.0])
    high = np.array([600.0, 900.0, 1.2, 90.0, 800.0, 0.02, 30.0, 10.0, 50.0])
    rows = (low + (high - low) * rng.random((2000, 9))).astype(np.float32).astype(np.float64)
    default = ModelLibrary(desc, shared_library(desc, precision=precision), precision)
    capped = ModelLibrary(desc, shared_library(desc, flags=(*STRICT_FLAGS, define),
                                               precision=precision), precision)
    s0, h0 = default.hopf_point_batch(rows, 10.0, A=0.1)
    s1, h1 = capped.hopf_point_batch(rows, 10.0, A=0.1)
    limit = 7  # HB_LIMIT_REACHED
    assert (s0 != limit).all()
    assert (s1 == limit).sum() > 0, (name, precision, define)
    both = (s0 == 0) & (s1 == 0)
    rtol = 1.2e-4 if precision == "float" else 1e-12
    rel = np.abs(h1["tau_c"][both].astype(np.float64) / h0["tau_c"][both] - 1)
    assert (rel <= rtol).all(), (name, float(rel.max()))
    print(f"{name} {precision} {define}: LIMIT_REACHED for {(s1 == limit).sum()} of "
          f"{len(rows)} sets, OK for {(s1 == 0).sum()} (default OK {(s0 == 0).sum()})")


#: (model, precision) of the step-count test below
STEP_MODELS = [(n, p) for n in ("paper", "paper_acceleration", "delays_1_3_3",
                                "delays_2_3_3") for p in ("double", "float")]


@pytest.mark.parametrize(("name", "precision"), STEP_MODELS,
                         ids=[f"{n}-{p}" for n, p in STEP_MODELS])
def test_root_isolation_converges_in_few_steps(name, precision):
    """The root isolation's bracketed iteration (Halley near the root, Newton and bisection
    elsewhere) converges in at most 16 steps on every root of the frequency polynomial and its
    derivatives over 2000 random parameter sets of the benchmark's ranges: the library capped
    at HB_BRACKET_ITERATIONS=16 returns what the default one returns, status for status and
    bit for bit (measured over 200000 sets in double: at most 9 steps for the paper, 15 for
    delays_1_3_3; Newton from the same starts took up to 37 and 38)."""
    import numpy as np

    from derive.backends.build import STRICT_FLAGS, shared_library
    from derive.backends.c import ModelLibrary
    from derive.bench.bench_codegen import points
    from derive.models import load

    desc = load(name)
    rows = points(2000, seed=3)
    if precision == "float":
        rows = rows.astype(np.float32).astype(np.float64)
    default = ModelLibrary(desc, shared_library(desc, precision=precision), precision)
    capped = ModelLibrary(desc, shared_library(
        desc, flags=(*STRICT_FLAGS, "-DHB_BRACKET_ITERATIONS=16"), precision=precision),
        precision)
    s0, h0 = default.hopf_point_batch(rows, 1.0, A=0.1)
    s1, h1 = capped.hopf_point_batch(rows, 1.0, A=0.1)
    assert (s0 == 0).sum() > 1000, (name, precision)
    limit = 7  # HB_LIMIT_REACHED
    assert (s1 != limit).all(), (name, precision, int((s1 == limit).sum()))
    assert (s1 == s0).all()
    ok = s0 == 0
    for field in ("tau_c", "omega_c", "re_delta"):
        assert np.array_equal(h1[field][ok], h0[field][ok]), (name, precision, field)
