"""``analyze`` through the generated backends: the same JSON keys and numbers as the python
backend (derive.analysis), one-line errors, the CLI wiring, and the build cache location."""

from __future__ import annotations

import argparse
import json

import pytest
from codegen_helpers import random_parameters

from derive.codegen.cli import BACKENDS, add_backend_option, analyze_with_backend, register
from derive.codegen.generate import GENERATED_DIR
from derive.parameters import POINT_M

KEYS = {"tau_c", "omega_c", "freq_hz", "re_gamma", "im_gamma", "re_delta", "im_delta",
        "criticality", "crossings", "stable_at_zero_delay"}


@pytest.mark.parametrize("backend", ["c", "casadi"])
def test_json_keys_and_point_m(backend):
    r = analyze_with_backend(POINT_M, backend, tau_max=1.0)
    assert KEYS <= set(r)
    json.dumps(r)  # plain JSON types
    assert r["tau_c"] == pytest.approx(0.1127864, abs=5e-8)
    assert r["omega_c"] == pytest.approx(3.09107, abs=1e-5)
    assert r["re_gamma"] == pytest.approx(2.31546, abs=1e-5)
    assert r["re_delta"] == pytest.approx(-360.365, abs=1e-3)
    assert r["criticality"] == "supercritical" and r["stable_at_zero_delay"] is True
    assert set(r["crossings"][0]) >= {"tau", "omega", "direction"}


def test_same_numbers_as_the_python_backend():
    analysis = pytest.importorskip("derive.analysis")
    for p in [POINT_M, *random_parameters(15, seed=123)]:
        ref = analysis.analyze(p, 2.0).to_json()
        got = analyze_with_backend(p, "c", tau_max=2.0)
        assert KEYS <= set(ref) and KEYS <= set(got)
        assert len(got["crossings"]) == len(ref["crossings"])
        for a, b in zip(got["crossings"], ref["crossings"], strict=True):
            assert a["tau"] == pytest.approx(float(b["tau"]), rel=1e-9)
            assert a["direction"] == b["direction"]
        assert got["stable_at_zero_delay"] == ref["stable_at_zero_delay"]
        if ref["tau_c"] is None:
            assert got["tau_c"] is None
            continue
        for k in ("tau_c", "omega_c", "freq_hz"):
            assert got[k] == pytest.approx(ref[k], rel=1e-9), k
        for k in ("re_gamma", "im_gamma", "re_delta", "im_delta"):
            assert got[k] == pytest.approx(ref[k], rel=1e-8), k
        assert got["criticality"] == ref["criticality"]


def test_no_crossing_and_unstable_at_zero_delay():
    r = analyze_with_backend(POINT_M, "c", tau_max=0.05)
    assert r["tau_c"] is None and r["stable_at_zero_delay"] and "no loss" in r["message"]
    r = analyze_with_backend(POINT_M.replace(P=1.0), "c", tau_max=1.0)  # P + F_r < a + b
    assert r["stable_at_zero_delay"] is False and r["unstable_roots_at_zero_delay"] == 1


@pytest.mark.parametrize("backend", ["c", "casadi"])
def test_static_boundary(lib, backend):
    d = lib.call("balance_derived_parameters", POINT_M).values
    p = POINT_M.replace(P=d["a"] + d["b"] - d["F_r"])
    r = analyze_with_backend(p, backend, tau_max=1.0)
    assert r["on_static_boundary"] is True and r["tau_c"] is None


def test_bad_arguments_are_one_line_errors():
    with pytest.raises(ValueError, match="tau_max"):
        analyze_with_backend(POINT_M, "c", tau_max=float("nan"))
    with pytest.raises(ValueError, match="backend"):
        analyze_with_backend(POINT_M, "fortran")


def test_cli_wiring():
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command")
    register(sub)
    args = parser.parse_args(["derive", "--output", "x", "--check"])
    assert args.check and str(args.output) == "x" and callable(args.func)
    a = argparse.ArgumentParser()
    add_backend_option(a)
    assert a.parse_args([]).backend == "python"
    assert tuple(BACKENDS) == ("python", "c", "casadi")


def test_the_build_cache_is_outside_the_source_tree(lib):
    root = GENERATED_DIR.parent.resolve()
    assert root not in lib.path.resolve().parents
