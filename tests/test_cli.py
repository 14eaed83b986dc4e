"""The command line: JSON keys (the same for every model and backend), readable summary,
one-line errors with exit status 2, the console script."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from derive.models import shipped_models

MODELS = shipped_models()

KEYS = {"model", "backend", "params", "tau_max", "tau_c", "omega_c", "freq_hz", "re_gamma",
        "im_gamma", "re_delta", "im_delta", "re_gamma_direct", "im_gamma_direct",
        "re_delta_direct", "im_delta_direct", "criticality", "amplitude_coefficient",
        "crossings", "stable_at_zero_delay", "unstable_roots_at_zero_delay",
        "stable_intervals", "on_static_boundary", "message", "alpha_bautin",
        "re_delta_geometric", "re_delta_saturation", "re_delta_saturation_coefficient"}




def test_analyze_json_point_m(cli, ddebiftool_reference):
    code, out, err = cli("analyze", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert set(data) == KEYS
    assert data["model"] == "paper" and data["criticality"] == "supercritical"
    # DDE-BIFTOOL's Hopf point (another tool, finite-difference Jacobians): measured 6.1e-8
    assert abs(data["tau_c"] / ddebiftool_reference["hopf"]["tau_c"] - 1) < 6e-7
    assert all(set(x) == {"tau", "omega", "direction", "branch"} for x in data["crossings"])
    assert data["stable_intervals"] == [[0.0, data["tau_c"]]]
    assert data["on_static_boundary"] is False
    assert data["amplitude_coefficient"] == pytest.approx(
        2 * (-data["re_gamma"] / data["re_delta"]) ** 0.5, rel=1e-15)


@pytest.mark.parametrize("name", MODELS)
def test_json_keys_are_the_same_for_every_model(cli, name):
    code, out, err = cli("analyze", "--model", name, "--json")
    assert code == 0, err
    data = json.loads(out)
    assert set(data) == KEYS and data["model"] == name
    assert ("A" in data["params"]) == (name == "paper_acceleration")


def test_analyze_summary(cli):
    code, out, _ = cli("analyze", "--kf", "1000")
    assert code == 0 and "critical delay" in out and "supercritical" in out
    assert out.startswith("model paper: feedback of foot at tau, position at 2 tau")


@pytest.mark.parametrize("args", [
    ["analyze", "--kf", "nan"], ["analyze", "--JA", "-1"], ["analyze", "--alpha", "0"],
    ["analyze", "--kt", "0", "--kf", "0"], ["analyze", "--P", "abc"], ["analyze", "--bogus"],
    ["analyze", "--tau-max", "0"], ["analyze", "--F", "inf"], ["analyze", "--D", "-3"], [],
    ["analyze", "--model", "no_such_model"], ["analyze", "--backend", "fortran"],
    ["crossings", "--A", "0.3"], ["analyze", "--model", "paper_acceleration", "--A", "1.5"],
    ["analyze", "--config", "/nonexistent/parameters.toml"],
])
def test_bad_input_one_line_exit_2(cli, args):
    code, out, err = cli(*args)
    assert code == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_no_crossing_and_unstable_at_zero_exit_0(cli):
    code, out, _ = cli("analyze", "--json", "--kf", "0", "--F", "0", "--P", "12",
                       "--tau-max", "0.05")
    data = json.loads(out)
    assert code == 0 and data["tau_c"] is None and data["crossings"] == []
    assert data["message"] == "no loss of stability for 0 < tau <= 0.05 s"
    code, out, _ = cli("analyze", "--json", "--P", "1")
    data = json.loads(out)
    assert code == 0 and data["stable_at_zero_delay"] is False and data["tau_c"] is None


def test_static_boundary_is_reported(cli):
    """k_f = 0 puts point M on (12), P = a + b: lambda = 0 is a root for every delay."""
    code, out, _ = cli("analyze", "--json", "--kf", "0")
    data = json.loads(out)
    assert code == 0 and data["on_static_boundary"] is True and data["tau_c"] is None


def test_crossings_of_a_model_description(cli):
    """crossings --model: the same crossings as the model's analysis; --A and the parameter
    flags override the description's defaults."""
    from derive.analysis import analyze
    from derive.parameters import POINT_M

    code, out, err = cli("crossings", "--model", "paper_acceleration", "--A", "0.3",
                         "--P", "12", "--tau-max", "1", "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["model"] == "paper_acceleration" and data["params"]["A"] == 0.3
    ref = analyze(POINT_M.replace(P=12.0), 1.0, model="paper_acceleration", accel=0.3)
    assert [x["tau"] for x in data["crossings"]] == [c.tau for c in ref.crossings]
    code, _, err = cli("crossings", "--A", "0.3")
    assert code == 2 and "model paper has no acceleration channel" in err


@pytest.mark.parametrize("layout", ["top", "table"])
def test_config_file_with_and_without_model(cli, tmp_path, layout):
    """--config: keys at the top level or under [parameters]; flags override the file and the
    file overrides the description's defaults."""
    f = tmp_path / "p.toml"
    body = "kf = 1000.0\nP = 12.0\n"
    f.write_text(body if layout == "top" else "[parameters]\n" + body)
    code, out, _ = cli("analyze", "--json", "--config", str(f), "--P", "11")
    params = json.loads(out)["params"]
    assert code == 0 and params["kf"] == 1000.0 and params["P"] == 11.0
    code, out, _ = cli("analyze", "--json", "--config", str(f),
                       "--model", "paper_acceleration")
    params = json.loads(out)["params"]
    assert code == 0 and params["kf"] == 1000.0 and params["P"] == 12.0 and params["A"] == 0.1


def test_help_and_the_console_script():
    """``--help`` of the package and the installed console scripts (one process each)."""
    res = subprocess.run([sys.executable, "-m", "derive", "--help"], capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0 and "analyze" in res.stdout and res.stderr == ""
    for script in ("hopf-balance", "hopfbal"):
        exe = Path(sys.executable).parent / script
        assert exe.is_file(), f"console script {script} not installed"
    res = subprocess.run([str(Path(sys.executable).parent / "hopf-balance"), "analyze",
                          "--json"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0 and json.loads(res.stdout)["model"] == "paper", res.stderr
