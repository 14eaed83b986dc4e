"""Every shipped model's generated C library (generated/<model>/) fuzzed under ASan + UBSan.

One driver, ``fuzz_model_driver.c``, serves every model: this test compiles it once per model
with the strict flags and the sanitizers (``-fno-sanitize-recover=all``: any report aborts),
naming the model by -D macros read from the model's ABI module (the C prefix, the number of
state arguments of ``<prefix>_scaled_rhs``, whether the parameters have the acceleration gain
A).  Per model: N_CLOSED fuzzed input sets (NaN, +-Inf, zeros, negative, tiny and huge values
mixed with plausible ones) for every closed form, ``frequency_roots`` and
``unstable_roots_at_zero_delay``; N_ROOTS of them also for the crossing walk (``crossings`` with a
large and a tiny or NULL buffer, ``critical_delay``, ``hopf_point``); NULL pointers for every
function.  The driver checks each status against the header's documented set and the
expected class (INVALID_ARGUMENT, INVALID_PARAMETER, OK for plausible input), finite outputs
on OK and untouched outputs otherwise, and the consistency of the root solvers (see its head
comment); the five builds and runs go in parallel.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest

from derive import description
from derive.codegen.loader import (
    GENERATED_DIR,
    SANITIZE_FLAGS,
    STRICT_FLAGS,
    abi,
    compiler,
    model_files,
)

HERE = Path(__file__).resolve().parent
DRIVER = HERE / "fuzz_model_driver.c"

pytestmark = pytest.mark.skipif(shutil.which(compiler()) is None, reason="no C compiler")

MODELS = description.shipped_models()
#: fuzzed input sets per model: closed forms (every set) and root solvers (a subset)
N_CLOSED, N_ROOTS = 100_000, 20_000
SEED = 20261212
#: seconds one model's run may take (it takes about 3 s)
TIMEOUT = 300
#: tau_c (s) at each model's default point (point M, A = 0.1): the README's table
TAU_C = {
    "paper": 0.112786,
    "delays_1_1_1": 0.214100,
    "delays_1_3_3": 0.076747,
    "delays_2_3_3": 0.073783,
    "paper_acceleration": 0.121241,
}
#: the fields of <prefix>_params the driver fills (then A for a model with acceleration)
PAPER_FIELDS = ("k_t", "mg", "l", "J_A", "k_f", "F", "P", "D", "alpha")
#: the crossing walk, called on the N_ROOTS subset only
ROOT_SOLVERS = ("crossings", "critical_delay", "hopf_point")
SANITIZER_MARKS = ("runtime error", "AddressSanitizer", "LeakSanitizer", "UndefinedBehavior")


@dataclass(frozen=True)
class Run:
    """One model's build and fuzz run."""

    command: list[str]
    build: subprocess.CompletedProcess
    run: subprocess.CompletedProcess | None
    seconds: float


def _abi(model: str):
    return abi(GENERATED_DIR / model, model_files(model)[3])


def _defines(model: str) -> list[str]:
    m = _abi(model)
    prefix = m.PREFIX
    return [f"-DFUZZ_MODEL={prefix}", f"-DFUZZ_MODEL_UPPER={prefix.upper()}",
            f'-DFUZZ_MODEL_HEADER="{prefix}.h"', f"-DFUZZ_STATES={len(m.STATES)}",
            f"-DFUZZ_HAS_A={int('A' in m.PARAMETER_FIELDS)}", f"-DFUZZ_TAU_C={TAU_C[model]!r}"]


def _build_and_run(model: str, out_dir: Path) -> Run:
    folder = GENERATED_DIR / model
    sources, _, _, _ = model_files(model)
    exe = out_dir / f"fuzz_{model}"
    cmd = [compiler(), *STRICT_FLAGS, "-g", *SANITIZE_FLAGS, "-I", str(folder),
           *_defines(model), *[str(folder / s) for s in sources], str(DRIVER), "-o", str(exe),
           "-lm"]
    start = time.perf_counter()
    build = subprocess.run(cmd, cwd=out_dir, capture_output=True, text=True, check=False)
    run = None
    if build.returncode == 0:
        args = [str(exe), str(N_CLOSED), str(N_ROOTS), str(SEED)]
        try:
            run = subprocess.run(args, cwd=out_dir, capture_output=True, text=True,
                                 check=False, timeout=TIMEOUT)
        except subprocess.TimeoutExpired as e:
            out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else ""
            run = subprocess.CompletedProcess(args, -9, out, f"timed out after {TIMEOUT} s")
    return Run(cmd, build, run, time.perf_counter() - start)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, Run]:
    """Build and run the driver for every model, one process per core."""
    out_dir = tmp_path_factory.mktemp("model_fuzz")
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        futures = {m: pool.submit(_build_and_run, m, out_dir) for m in MODELS}
        return {m: f.result() for m, f in futures.items()}


def _ran(runs: dict[str, Run], model: str) -> subprocess.CompletedProcess:
    r = runs[model]
    assert r.build.returncode == 0 and r.run is not None, (
        f"{model}: the fuzz driver does not build:\n{' '.join(r.command)}\n"
        f"{r.build.stdout}{r.build.stderr}")
    return r.run


def test_every_shipped_model_is_fuzzed_with_its_parameters():
    assert set(TAU_C) == set(MODELS), "add the new model's tau_c at point M to TAU_C"
    for model in MODELS:
        m = _abi(model)
        assert m.PREFIX == model
        has_a = "A" in m.PARAMETER_FIELDS
        assert tuple(m.PARAMETER_FIELDS) == PAPER_FIELDS + (("A",) if has_a else ()), model


@pytest.mark.parametrize("model", MODELS)
def test_driver_builds_without_warnings(runs, model):
    r = runs[model]
    assert r.build.returncode == 0, r.build.stdout + r.build.stderr
    assert r.build.stderr == "", r.build.stderr  # no warnings at all


@pytest.mark.parametrize("model", MODELS)
def test_fuzz_model_under_address_and_undefined_sanitizers(runs, model):
    run = _ran(runs, model)
    report = run.stderr[:6000]
    assert not any(s in run.stderr for s in SANITIZER_MARKS), (
        f"{model}: sanitizer report (rerun: {' '.join(runs[model].command)}; "
        f"then the executable {N_CLOSED} {N_ROOTS} {SEED}):\n{report}")
    summary = re.search(r"^inputs (\d+) root-solver inputs (\d+) .* breaches (\d+)$",
                        run.stdout, re.M)
    assert summary is not None, f"{model}: no summary (exit {run.returncode}):\n{report}"
    closed, roots, breaches = map(int, summary.groups())
    assert breaches == 0 and run.returncode == 0, (
        f"{model}: {breaches} breaches of the documented contract (exit {run.returncode}); "
        f"the first ones with their inputs:\n{report}")
    assert closed >= N_CLOSED and roots == N_ROOTS, summary.group(0)


def _calls(run: subprocess.CompletedProcess, model: str) -> dict[str, tuple[int, list[int]]]:
    """name without the prefix -> (calls, fuzzed calls per status 0 .. LIMIT_REACHED, other)"""
    rows = re.findall(r"^calls (\w+) (\d+) statuses([ \d]*)$", run.stdout, re.M)
    return {name.removeprefix(f"{model}_"): (int(n), [int(c) for c in counts.split()])
            for name, n, counts in rows}


@pytest.mark.parametrize("model", MODELS)
def test_every_public_function_is_fuzzed(runs, model):
    run = _ran(runs, model)
    header = (GENERATED_DIR / model / f"{model}.h").read_text()
    public = set(re.findall(rf"^(?:const char \*|{model}_status ){model}_(\w+)\(", header, re.M))
    calls = {name: n for name, (n, _) in _calls(run, model).items()}
    assert {f.removeprefix(f"{model}_") for f in _abi(model).FUNCTIONS} <= public
    assert set(calls) == public, (f"not fuzzed: {sorted(public - set(calls))}; "
                                  f"not in the header: {sorted(set(calls) - public)}")
    for name, n in calls.items():
        least = (len(_abi(model).STATUSES) if name == "status_message"
                 else N_ROOTS if name in ROOT_SOLVERS else N_CLOSED)
        assert n >= least, f"{model}_{name} called {n} times, fewer than {least}"


@pytest.mark.parametrize("model", MODELS)
def test_status_messages_are_those_of_the_abi(runs, model):
    run = _ran(runs, model)
    messages = {int(k): text for k, text in re.findall(r"^status (\d+) (.*)$", run.stdout, re.M)}
    assert messages == {k: meaning for k, (_, meaning) in _abi(model).STATUSES.items()}


@pytest.mark.parametrize("model", MODELS)
def test_the_fuzzed_calls_reach_every_outcome(runs, model):
    """Every function succeeds and fails on the fuzzed sets; the crossing walk also meets a
    full buffer, the crossing limit and input without a loss of stability."""
    run = _ran(runs, model)
    names = {code: name for code, (name, _) in _abi(model).STATUSES.items()}
    want = {"INVALID_PARAMETER", "NONFINITE"}
    for name, (_, counts) in _calls(run, model).items():
        got = {names.get(code) for code, c in enumerate(counts) if c > 0}
        if name == "status_message":
            continue
        expect = ({"OK", "INVALID_PARAMETER"} if name == "check_parameters"
                  else {"OK", *want, "BUFFER_TOO_SMALL", "LIMIT_REACHED"} if name == "crossings"
                  else {"OK", *want, "NO_CROSSING", "LIMIT_REACHED"} if name in ROOT_SOLVERS
                  else {"OK", *want})
        assert expect <= got, f"{model}_{name}: never {sorted(expect - got)}"
        assert counts[-1] == 0, f"{model}_{name}: returned a value outside the enum"
