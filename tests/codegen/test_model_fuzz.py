"""Every shipped model's generated C library (generated/<model>/ with generated/runtime/)
fuzzed under ASan + UBSan.

One driver, ``fuzz_model_driver.c``, serves every model: this test compiles it once per model
with the strict flags and the sanitizers (``-fno-sanitize-recover=all``: any report aborts),
naming the model by -D macros read from the model's ABI module (the C prefix, the numbers of
arguments of ``<prefix>_scaled_rhs``, ``_rhs`` and ``_control_torque``, the acceleration gain
A, the saturation).  Per model: N_CLOSED fuzzed input sets (NaN, +-Inf, zeros, negative, tiny
and huge values mixed with plausible ones) for every closed form, ``<prefix>_model``,
``frequency_roots`` and ``unstable_roots_at_zero_delay``; N_ROOTS of them also for the
crossing walk (``crossings`` with a large and a tiny or NULL buffer, ``critical_delay``,
``hopf_point``), ``unstable_root_count`` and both batch calls; NULL pointers for every
function.  The driver checks each status against the header's documented set and the expected
class, finite outputs on HB_OK and untouched outputs otherwise, and the consistency of the root
solvers (see its head comment).  The models build and run in parallel threads, each in both
precisions: the double library and the float one (``<name>_float.c`` with the runtime built
with -DHB_FLOAT=1, the driver with -DFUZZ_FLOAT=1: the same inputs, float special values).

Size and time (issue 14: >= 10^6 calls per library in CI-sized time): 10^6 input sets per
library, each through every closed form (the test checks >= 10^6 fuzzed calls of each), the
root solvers on 10^5 of them; the long crossing walks of huge gains (LONG_WALK in the
driver, 20 ms each, 3000 plausible walks) walked to their end on a counted sample, the others
on a shortened tau_max.  Built with -O1 (the sanitizers' usual level: the build at -O2 took
longer than the run), the runtime compiled once per precision for all models.
"""

from __future__ import annotations

import os
import re
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest
from codegen_helpers import GENERATED, HAVE_CC, MODELS, PUBLIC_API, SOLVERS, compile_c, library

from derive.backends.build import SANITIZE_FLAGS, STRICT_FLAGS, compiler, generated_module
from derive.codegen.functions import STATUSES
from derive.models import load

HERE = Path(__file__).resolve().parent
DRIVER = HERE / "fuzz_model_driver.c"

pytestmark = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")

#: fuzzed input sets per model: closed forms (every set) and root solvers (a subset)
N_CLOSED, N_ROOTS = 1_000_000, 100_000
#: the build: the strict flags with -O1 after their -O2 (the last -O counts), and the sanitizers
FLAGS = [*STRICT_FLAGS, "-O1", "-g", *SANITIZE_FLAGS]
SEED = 20261212
#: issue 14: at least 10^6 fuzzed calls of every closed form per library (independent of
#: N_CLOSED: lowering N_CLOSED below it fails the test)
CALLS_PER_LIBRARY = 10**6
#: seconds one model's run may take (it takes 8 to 15 s)
TIMEOUT = 300
#: point M of the driver (Table 1, A = 0.1) against the python backend: relative difference
#: of tau_c and omega_c (measured 2.2e-16 over the five models)
RTOL_POINT_M = 2e-15
SANITIZER_MARKS = ("runtime error", "AddressSanitizer", "LeakSanitizer", "UndefinedBehavior")
#: point M in float: the float runtime's acceptance of a crossing, 1000 FLT_EPSILON (see
#: test_precision.RTOL_ROOT)
RTOL_POINT_M_FLOAT = 1000 * 1.1920929e-07
#: (model, precision) of every run
CASES = [(m, p) for m in MODELS for p in ("double", "float")]
CASE_IDS = [f"{m}-{p}" for m, p in CASES]
#: the functions called on the root-solver subset only
ROOT_SET_FUNCTIONS = {"crossings", "critical_delay", "hopf_point", "unstable_root_count",
                      "unstable_root_count_batch", "hopf_point_batch"}


@dataclass(frozen=True)
class Run:
    """One model's build and fuzz run."""

    command: list[str]
    build: subprocess.CompletedProcess
    run: subprocess.CompletedProcess | None
    seconds: float


def prefix_of(name: str, precision: str) -> str:
    return name + ("_float" if precision == "float" else "")


def defines(name: str, precision: str = "double") -> list[str]:
    desc = load(name)
    abi = generated_module(desc, "_abi")
    prefix = prefix_of(abi.PREFIX, precision)
    fl = ["-DFUZZ_FLOAT=1", "-DHB_FLOAT=1"] if precision == "float" else []
    return [*fl, f"-DFUZZ_MODEL={prefix}", f"-DFUZZ_MODEL_UPPER={prefix.upper()}",
            f'-DFUZZ_MODEL_HEADER="{prefix}.h"', f"-DFUZZ_STATES={len(abi.STATES)}",
            f"-DFUZZ_RHS_INPUTS={len(abi.RHS_INPUTS)}",
            f"-DFUZZ_CONTROL_INPUTS={len(abi.CONTROL_INPUTS)}",
            f"-DFUZZ_HAS_A={int('A' in abi.PARAMETER_FIELDS)}",
            f"-DFUZZ_SATURATED={int(desc.saturation == 'tanh')}"]


def build_runtime(precision: str, out_dir: Path) -> tuple[Path, subprocess.CompletedProcess]:
    """generated/runtime/hb_runtime.c compiled once for every model of ``precision``."""
    obj = out_dir / f"hb_runtime_{precision}.o"
    runtime = GENERATED / "runtime"
    cmd = [compiler(), *FLAGS, *(["-DHB_FLOAT=1"] if precision == "float" else []),
           f"-I{runtime}", "-c", str(runtime / "hb_runtime.c"), "-o", str(obj)]
    return obj, subprocess.run(cmd, capture_output=True, text=True, check=False)


def build_and_run(name: str, precision: str, out_dir: Path,
                  runtime_obj: tuple[Path, subprocess.CompletedProcess]) -> Run:
    folder, runtime = GENERATED / name, GENERATED / "runtime"
    exe = out_dir / f"fuzz_{name}_{precision}"
    start = time.perf_counter()
    obj, rt_build = runtime_obj
    if rt_build.returncode != 0:
        return Run(list(rt_build.args), rt_build, None, time.perf_counter() - start)
    build = compile_c([folder / f"{prefix_of(name, precision)}.c", obj, DRIVER],
                      [folder, runtime], exe, flags=FLAGS, extra=defines(name, precision))
    run = None
    if build.returncode == 0:
        args = [str(exe), str(N_CLOSED), str(N_ROOTS), str(SEED)]
        env = {**os.environ, "ASAN_OPTIONS": "detect_leaks=1:abort_on_error=0",
               "UBSAN_OPTIONS": "print_stacktrace=1"}
        try:
            run = subprocess.run(args, cwd=out_dir, capture_output=True, text=True,
                                 check=False, timeout=TIMEOUT, env=env)
        except subprocess.TimeoutExpired as e:
            out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else ""
            run = subprocess.CompletedProcess(args, -9, out, f"timed out after {TIMEOUT} s")
    return Run(list(build.args), build, run, time.perf_counter() - start)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[tuple[str, str], Run]:
    """Build and run the driver for every model and precision, one thread (and process) per
    core."""
    out_dir = tmp_path_factory.mktemp("model_fuzz")
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        objs = {pr: pool.submit(build_runtime, pr, out_dir) for pr in ("double", "float")}
        objs = {pr: f.result() for pr, f in objs.items()}
        futures = {c: pool.submit(build_and_run, *c, out_dir, objs[c[1]]) for c in CASES}
        return {c: f.result() for c, f in futures.items()}


def ran(runs: dict[tuple[str, str], Run], name: str, precision: str = "double"
        ) -> subprocess.CompletedProcess:
    r = runs[(name, precision)]
    assert r.build.returncode == 0 and r.run is not None, (
        f"{name}: the fuzz driver does not build:\n{' '.join(r.command)}\n"
        f"{r.build.stdout}{r.build.stderr}")
    return r.run


def calls(run: subprocess.CompletedProcess, name: str) -> dict[str, tuple[int, list[int]]]:
    """name without the prefix -> (calls, fuzzed calls per status 0 .. LIMIT_REACHED, other)"""
    rows = re.findall(r"^calls (\w+) (\d+) statuses([ \d]*)$", run.stdout, re.M)
    return {fn.removeprefix(f"{name}_"): (int(n), [int(c) for c in counts.split()])
            for fn, n, counts in rows}


def header_functions(name: str, precision: str = "double") -> set[str]:
    """Every ``hb_status <prefix>_...(`` (and ``void <prefix>_...(``) prototype of the header
    of the library in ``precision``."""
    prefix = prefix_of(name, precision)
    header = (GENERATED / name / f"{prefix}.h").read_text()
    return set(re.findall(rf"^(?:hb_status|void) {prefix}_(\w+)\(", header, re.M))


def test_the_driver_names_every_public_function():
    source = DRIVER.read_text()
    for name, precision in CASES:
        public = header_functions(name, precision)
        assert public == set(PUBLIC_API), (name, sorted(public ^ set(PUBLIC_API)))
        missing = [f for f in public if not re.search(rf"\bFN\({f}\)\(", source)]
        assert not missing, f"the driver never calls {missing}"


def test_the_status_codes_are_the_runtime_codes_everywhere():
    header = (GENERATED / "runtime" / "hb_runtime.h").read_text()
    enum = {name: int(v) for name, v in
            re.findall(r"^#define HB_(\w+) \(\(hb_status\)(\d+)\)", header, re.M)}
    assert enum == {n: v for n, v, _ in STATUSES}
    for name in MODELS:
        abi = library(name).abi
        assert {n: v for v, (n, _) in abi.STATUSES.items()} == enum, name


@pytest.mark.slow
@pytest.mark.parametrize(("name", "precision"), CASES, ids=CASE_IDS)
def test_driver_builds_without_warnings(runs, name, precision):
    r = runs[(name, precision)]
    assert r.build.returncode == 0, r.build.stdout + r.build.stderr
    assert r.build.stderr == "", r.build.stderr  # no warnings at all


@pytest.mark.slow
@pytest.mark.parametrize(("name", "precision"), CASES, ids=CASE_IDS)
def test_fuzz_under_address_and_undefined_sanitizers(runs, name, precision):
    run = ran(runs, name, precision)
    report = run.stderr[:8000]
    assert not any(s in run.stderr for s in SANITIZER_MARKS), (
        f"{name}: sanitizer report (rerun: {' '.join(runs[(name, precision)].command)}; "
        f"then the executable {N_CLOSED} {N_ROOTS} {SEED}):\n{report}")
    summary = re.search(r"^inputs (\d+) root-solver inputs (\d+) \(long walks (\d+) of "
                        r"(\d+)\) .* breaches (\d+)$", run.stdout, re.M)
    assert summary is not None, f"{name}: no summary (exit {run.returncode}):\n{report}"
    closed, roots, long_walks, long_sets, breaches = map(int, summary.groups())
    assert breaches == 0 and run.returncode == 0, (
        f"{name}: {breaches} breaches of the documented contract (exit {run.returncode}); "
        f"the first ones with their inputs:\n{report}")
    assert closed >= max(N_CLOSED, CALLS_PER_LIBRARY) and roots == N_ROOTS, summary.group(0)
    # the long walks of huge gains: some walked to their end, the rest shortened
    assert 0 < long_walks < long_sets, summary.group(0)
    fuzzed = re.search(r"^fuzzed calls (\d+)$", run.stdout, re.M)
    assert fuzzed and int(fuzzed.group(1)) >= CALLS_PER_LIBRARY, run.stdout[-2000:]


@pytest.mark.slow
@pytest.mark.parametrize(("name", "precision"), CASES, ids=CASE_IDS)
def test_every_public_function_is_fuzzed(runs, name, precision):
    run = ran(runs, name, precision)
    public = header_functions(name, precision)
    # fuzzed calls (the statuses tallied; NULL-pointer calls not included); <prefix>_model
    # returns no status: all its calls
    n_calls = {fn: (n if fn == "model" else sum(counts))
               for fn, (n, counts) in calls(run, prefix_of(name, precision)).items()
               if fn != "hb_status_message"}
    assert set(n_calls) == public, (f"not fuzzed: {sorted(public - set(n_calls))}; "
                                    f"not in the header: {sorted(set(n_calls) - public)}")
    for fn, n in n_calls.items():
        least = (N_ROOTS // 2 if fn == "hopf_point_batch"  # on every other root set
                 else N_ROOTS if fn in ROOT_SET_FUNCTIONS else max(N_CLOSED, CALLS_PER_LIBRARY))
        assert n >= least, f"{name}_{fn} called {n} times, fewer than {least}"
    assert set(SOLVERS) <= public


@pytest.mark.slow
@pytest.mark.parametrize(("name", "precision"), CASES, ids=CASE_IDS)
def test_the_fuzzed_calls_reach_every_outcome(runs, name, precision):
    """Every function succeeds and fails on the fuzzed sets in the documented ways; the
    crossing walk also meets a full buffer, the crossing limit and input without a loss of
    stability."""
    run = ran(runs, name, precision)
    names = {v: n for n, v, _ in STATUSES}
    fail = {"INVALID_PARAMETER", "NONFINITE"}
    for fn, (_, counts) in calls(run, prefix_of(name, precision)).items():
        got = {names.get(code) for code, c in enumerate(counts) if c > 0}
        if fn in ("hb_status_message", "model"):
            continue
        expect = (
            {"OK", "INVALID_PARAMETER"} if fn in ("check_parameters", "unstable_root_count_batch")
            else {"OK", "NO_CROSSING"} if fn == "hopf_point_batch"
            else {"OK", "INVALID_ARGUMENT", "NONFINITE", "NO_SOLUTION"}
            if fn == "steady_amplitude"
            else {"OK", "INVALID_ARGUMENT", "NO_SOLUTION"} if fn == "alpha_bautin"
            else {"OK", *fail, "BUFFER_TOO_SMALL", "LIMIT_REACHED"} if fn == "crossings"
            # no LIMIT_REACHED required: the walk ends once the system is unstable with no
            # stabilising crossing left, where it used to run into HB_MAX_CROSSINGS
            else {"OK", *fail, "NO_CROSSING"} if fn in ("critical_delay", "hopf_point")
            else {"OK", *fail, "LIMIT_REACHED"} if fn == "unstable_root_count"
            else {"OK", *fail})
        if precision == "float":
            # the float range ends at 3.4e38: the huge gains that make long walks in double
            # overflow (HB_NONFINITE) in float, so the crossing limit may not be met
            expect = expect - {"LIMIT_REACHED"}
        assert expect <= got, f"{name}_{fn}: never {sorted(expect - got)}"
        assert counts[-1] == 0, f"{name}_{fn}: returned a value outside the enumeration"


@pytest.mark.slow
@pytest.mark.parametrize(("name", "precision"), CASES, ids=CASE_IDS)
def test_status_messages(runs, name, precision):
    run = ran(runs, name, precision)
    messages = {int(k): text for k, text in re.findall(r"^status (-?\d+) (.*)$", run.stdout,
                                                         re.M)}
    known = [messages[v] for _, v, _ in STATUSES]
    assert len(set(known)) == len(STATUSES) and "unknown status" not in known
    assert messages[-1] == messages[len(STATUSES)] == "unknown status"


@pytest.mark.slow
@pytest.mark.parametrize(("name", "precision"), CASES, ids=CASE_IDS)
def test_point_m_hopf_point_is_the_python_backends(runs, name, precision):
    from derive.analysis import analyze
    from derive.parameters import POINT_M

    run = ran(runs, name, precision)
    rtol = RTOL_POINT_M_FLOAT if precision == "float" else RTOL_POINT_M
    m = re.search(r"^point M tau_c (\S+) omega_c (\S+) re_gamma (\S+) re_delta (\S+) "
                  r"supercritical (\d)$", run.stdout, re.M)
    assert m, run.stdout[-2000:]
    tau_c, omega_c = float(m.group(1)), float(m.group(2))
    ref = analyze(POINT_M, 1.0, model=name, accel=0.1 if load(name).neutral else None)
    assert abs(tau_c / ref.tau_c - 1) <= rtol
    assert abs(omega_c / ref.omega_c - 1) <= rtol
    assert int(m.group(5)) == (ref.criticality == "supercritical")


@pytest.mark.slow
def test_the_unstable_root_count_is_never_negative(runs):
    negative = {}
    for name, precision in CASES:
        m = re.search(r"^negative unstable-root counts (\d+)$",
                      ran(runs, name, precision).stdout, re.M)
        assert m, name
        negative[(name, precision)] = int(m.group(1))
    assert not any(negative.values()), negative
