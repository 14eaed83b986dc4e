"""One analysis, three backends: ``analyze`` through the lambdified SymPy (python), the
generated CasADi functions and the generated C with the runtime gives the same crossings,
tau_c, omega_c, gamma and Delta (both routes) and the same JSON keys for every model, at the
model's defaults, at random points, without a loss of stability, unstable at zero delay and on
the static boundary; ``python -m derive analyze --model NAME --backend c|casadi --json`` prints
the python backend's numbers; Table 2 of the paper through the generated backends; one-line
errors; the ModelLibrary's buffer growth and batch calls."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from codegen_helpers import (
    AGREEMENT,
    MODELS,
    assert_same_analysis,
    default_point,
    pvec,
    random_points,
    references,
)

from derive.analysis import analyze
from derive.models import load

BACKENDS = ("python", "casadi", "c")
TAU_MAX = 1.5
N_RANDOM = 8
#: the one (model, backend) pair per backend run in a subprocess (the others run in-process)
SUBPROCESS = {"c": "delays_2_3_3", "casadi": "paper_acceleration"}


def cases(name: str) -> list[tuple[str, object, float, float]]:
    """(label, parameters, A, tau_max) of the checks of one model."""
    desc = load(name)
    p0, a0 = default_point(desc)
    out = [("defaults", p0, a0, TAU_MAX), ("no loss below tau_max", p0, a0, 0.02),
           ("unstable at zero delay", p0.replace(P=0.5), a0, TAU_MAX)]
    out += [(f"random {i}", p, a, TAU_MAX)
            for i, (p, a) in enumerate(random_points(desc, N_RANDOM, seed=31))]
    # the static boundary (12), P = a + b - F_r, from the lambdified derivation
    ref = references(name)
    P = np.array([pvec(p0) + [a0]])
    a, b, fr = (float(ref.ev(k, P)[0]) for k in ("a", "b", "F_r"))
    out.append(("static boundary", p0.replace(P=a + b - fr), a0, TAU_MAX))
    return out


@pytest.fixture(scope="module")
def cli_subprocesses():
    """``python -m derive analyze --model NAME --backend B --json`` for one model per
    generated backend, started first (they run while the in-process checks do)."""
    procs = {}
    for backend, name in SUBPROCESS.items():
        procs[backend] = subprocess.Popen(
            [sys.executable, "-m", "derive", "analyze", "--model", name, "--backend", backend,
             "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            env={**os.environ, "PYTHONHASHSEED": "0"})
    yield procs
    for p in procs.values():
        if p.poll() is None:
            p.kill()
            p.wait()


@pytest.mark.parametrize("name", MODELS)
def test_the_three_backends_agree(name, cli_subprocesses):
    keys = None
    found = {"hopf": 0, "static": 0, "none": 0, "unstable": 0}
    for label, p, A, tau_max in cases(name):
        results = {b: analyze(p, tau_max, model=name, accel=A, backend=b).to_json()
                   for b in BACKENDS}
        for b, r in results.items():
            json.dumps(r)  # plain JSON types
            assert r["backend"] == b and r["model"] == name
            keys = keys or set(r)
            assert set(r) == keys
            if b != "python":
                assert_same_analysis(f"{name} {label} ({b})", r, results["python"])
        py = results["python"]
        found["hopf"] += py["tau_c"] is not None
        found["static"] += py["on_static_boundary"]
        found["none"] += py["tau_c"] is None and py["stable_at_zero_delay"] is True
        found["unstable"] += not py["stable_at_zero_delay"] and not py["on_static_boundary"]
    assert found["hopf"] >= N_RANDOM - 2 and found["static"] == 1, found
    assert found["none"] >= 1 and found["unstable"] >= 1, found


def test_the_json_keys_are_the_same_for_every_model_and_backend():
    keys = {(name, b): tuple(sorted(analyze(model=name, backend=b).to_json()))
            for name in MODELS for b in BACKENDS}
    assert len(set(keys.values())) == 1, keys


def _cli_json(argv: list[str], capsys) -> dict:  # noqa: ANN001 - pytest's capsys
    from derive.cli import main

    capsys.readouterr()
    assert main(argv) == 0
    out = capsys.readouterr()
    return json.loads(out.out)


@pytest.mark.parametrize("backend", ["c", "casadi"])
@pytest.mark.parametrize("name", MODELS)
def test_cli_backend_prints_the_python_numbers(name, backend, cli_subprocesses, capsys):
    py = _cli_json(["analyze", "--model", name, "--json"], capsys)
    assert py["backend"] == "python"
    if SUBPROCESS[backend] == name:
        proc = cli_subprocesses[backend]
        stdout, stderr = proc.communicate(timeout=300)
        assert proc.returncode == 0, stderr
        got = json.loads(stdout)
    else:
        got = _cli_json(["analyze", "--model", name, "--backend", backend, "--json"], capsys)
    assert got["backend"] == backend and got["model"] == name
    assert_same_analysis(f"cli {name} {backend}", got, py)
    assert got["tau_c"] is not None


def test_report_measured_maxima():
    """Not a check: the measured maxima behind the tolerances (run with -s)."""
    for what, err in sorted(AGREEMENT.items()):
        print(f"backends vs python: {what:24s} {err:.1e}")


@pytest.mark.parametrize("backend", ["c", "casadi"])
def test_table_2_through_the_generated_backends(backend):
    """The paper's printed Table 2 (derive.paper.printed, typed from the paper), by the same
    criteria as the python backend's test (tests/test_table2.py)."""
    from derive.paper import printed
    from derive.parameters import POINT_M

    for row in printed.TABLE_2:
        r = analyze(POINT_M.replace(kf=row.k_f), model="paper", backend=backend)
        assert math.floor(r.tau_c * 1e4) / 1e4 == pytest.approx(row.tau_c, abs=1e-12), row
        assert abs(r.freq_hz - row.freq_hz) <= 0.001, row
        assert abs(r.gamma.real - row.re_gamma) <= 0.001, row
        assert r.criticality == row.kind


@pytest.mark.parametrize("backend", ["c", "casadi"])
def test_bad_arguments_are_one_line_errors(backend):
    from derive.backends import get_backend

    for tau_max in (math.nan, 0.0, -1.0, math.inf):
        with pytest.raises(ValueError, match="tau_max"):
            analyze(tau_max=tau_max, backend=backend)
    with pytest.raises(ValueError, match="backend"):
        get_backend("fortran", load("paper"))
    with pytest.raises(ValueError, match="acceleration gain"):
        analyze(model="paper_acceleration", accel=1.0, backend=backend)


def test_the_model_library_api():
    """derive.backends.c.ModelLibrary: the crossing buffer grows, the batch calls equal the
    single ones, the compiled library lives in the cache, not in the source tree."""
    from codegen_helpers import ROOT, library, random_parameters

    lib = library("paper")
    assert ROOT.resolve() not in lib.path.resolve().parents
    p = random_parameters(1, seed=3)[0]
    st, grown = lib.crossings(p, 30.0, capacity=1)  # grows on BUFFER_TOO_SMALL
    st_big, big = lib.crossings(p, 30.0, capacity=4096)
    assert st == st_big == 0 and grown == big and len(big) > 20
    assert [x["tau"] for x in big] == sorted(x["tau"] for x in big)
    assert lib.status_name(lib.crossings(p, 1e300)[0]) == "LIMIT_REACHED"
    points = random_parameters(40, seed=4)
    rows = np.array([pvec(q) for q in points])
    status, res = lib.hopf_point_batch(rows, 2.0)
    taus = np.linspace(0.02, 0.4, len(points))
    c_status, counts = lib.unstable_root_counts(rows, taus)
    for i, q in enumerate(points):
        st, h = lib.hopf_point(q, 2.0)
        assert st == status[i]
        if st == 0:
            assert all(res[k][i] == v for k, v in h.items()), i
        assert (c_status[i], counts[i]) == lib.unstable_root_count(q, taus[i]), i


def test_the_backends_agree_without_foot_pressure_feedback():
    """F = 0 (no foot-pressure feedback, the start of the F-tau chart): the frequency
    polynomial is a perfect square, whose double roots show as no sign change; every backend
    finds them (and each tau_c is where the spectral count of the full model's linearisation
    goes from 0 to 2, an independent route)."""
    from codegen_helpers import random_parameters

    from derive.numeric.linear import unstable_root_count
    from derive.numeric.rhs import model_functions

    found = 0
    from derive.parameters import POINT_M

    for p in [POINT_M, *random_parameters(20, seed=9)]:
        p = p.replace(F=0.0)
        ref = analyze(p, TAU_MAX, backend="python").to_json()
        for backend in ("casadi", "c"):
            got = analyze(p, TAU_MAX, backend=backend).to_json()
            assert_same_analysis(f"F = 0 ({backend})", got, ref)
        if ref["tau_c"] is not None and ref["stable_at_zero_delay"]:
            mf = model_functions("paper", p)
            assert unstable_root_count(mf, 0.999 * ref["tau_c"]) == 0, p
            assert unstable_root_count(mf, 1.001 * ref["tau_c"]) == 2, p
            found += 1
    assert found >= 10
