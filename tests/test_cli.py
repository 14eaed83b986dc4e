"""The command line: JSON keys, readable summary, one-line errors with exit status 2."""

import json
import subprocess
import sys

import pytest

KEYS = {"tau_c", "omega_c", "freq_hz", "re_gamma", "im_gamma", "re_delta", "im_delta",
        "criticality", "crossings", "stable_at_zero_delay"}


def run(*args):
    return subprocess.run([sys.executable, "-m", "derive", *args], capture_output=True,
                          text=True, timeout=300)


def test_analyze_json_point_m():
    r = run("analyze", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert KEYS <= set(out)
    assert out["criticality"] == "supercritical"
    assert abs(out["tau_c"] - 0.1127863905) < 1e-9
    assert all({"tau", "omega", "direction"} <= set(x) for x in out["crossings"])


def test_analyze_summary():
    r = run("analyze", "--kf", "1000")
    assert r.returncode == 0 and "critical delay" in r.stdout and "supercritical" in r.stdout


@pytest.mark.parametrize("args", [
    ["analyze", "--kf", "nan"], ["analyze", "--JA", "-1"], ["analyze", "--alpha", "0"],
    ["analyze", "--kt", "0", "--kf", "0"], ["analyze", "--P", "abc"], ["analyze", "--bogus"],
    ["analyze", "--tau-max", "0"], ["analyze", "--F", "inf"], ["analyze", "--D", "-3"], [],
])
def test_bad_input_one_line_exit_2(args):
    r = run(*args)
    assert r.returncode == 2
    assert r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr


def test_no_crossing_and_unstable_at_zero_exit_0():
    r = run("analyze", "--json", "--kf", "0", "--F", "0", "--P", "12", "--tau-max", "0.05")
    assert r.returncode == 0 and json.loads(r.stdout)["tau_c"] is None
    r = run("analyze", "--json", "--P", "1")
    out = json.loads(r.stdout)
    assert r.returncode == 0 and out["stable_at_zero_delay"] is False and out["tau_c"] is None


def test_crossings_of_a_model_description():
    """crossings --model: the same crossings as the model's analysis; --A and the parameter
    flags override the description's defaults."""
    from derive import description as Dm
    from derive.model_analysis import analyze_model
    from derive.parameters import POINT_M

    r = run("crossings", "--model", "paper_acceleration", "--A", "0.3", "--P", "12",
            "--tau-max", "1", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["model"] == "paper_acceleration" and out["params"]["A"] == 0.3
    ref = analyze_model(Dm.load("paper_acceleration"), POINT_M.replace(P=12.0), 0.3, 1.0)
    assert [x["tau"] for x in out["crossings"]] == pytest.approx(
        [c.tau for c in ref.crossings], rel=1e-12)
    r = run("crossings", "--A", "0.3")
    assert r.returncode == 2 and "needs a --model" in r.stderr
