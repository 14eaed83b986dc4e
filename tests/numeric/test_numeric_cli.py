"""The ``continue`` and ``roots`` subcommands, in-process through derive.numeric.cli.main (one
test runs ``python -m derive`` in a subprocess for the process boundary)."""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from derive.numeric import cli
from derive.numeric.linear import SpectralOptions, rightmost_roots


def _run(capsys, argv):
    code = cli.main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


def _unstable_at(case, tau: float) -> int:
    r = case.analysis
    return r.unstable_roots_at_zero_delay + 2 * sum(c.direction for c in r.crossings
                                                    if c.tau < tau)


def test_roots_json(capsys, case):
    """Just above tau_c: the JSON holds the library's rightmost roots and the unstable count of
    the analysis' crossing walk."""
    tau = round(case.hopf.tau_c * 1.05, 6)
    code, out, err = _run(capsys, ["roots", "--model", case.name, "--tau", str(tau), "--json"])
    assert code == 0 and err == ""
    data = json.loads(out)
    assert data["model"] == case.name and data["tau"] == tau
    assert data["unstable"] == _unstable_at(case, tau) == 2
    got = np.array([complex(z["re"], z["im"]) for z in data["roots"]])
    assert np.array_equal(got, rightmost_roots(case.model, tau, SpectralOptions(count=8)))


def test_roots_text_below_tau_c(capsys, hopf):
    code, out, _ = _run(capsys, ["roots", "--tau", f"{0.9 * hopf.tau_c:.6f}"])
    assert code == 0 and "0 root(s) with Re > 0" in out
    assert len(out.splitlines()) == 1 + 8  # the header and --count 8 roots


def test_continue_json_to_tau_max(capsys, case):
    """continue --model: the Hopf point is the analysis' tau_c (frequency polynomial), and the
    branch of stable orbits grows from it to exactly tau_max."""
    tau_max = round(case.hopf.tau_c + 8e-4, 7)
    code, out, _ = _run(capsys, ["continue", "--model", case.name, "--tau-max", str(tau_max),
                                 "--intervals", "20", "--degree", "4", "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["model"] == case.name
    assert abs(data["hopf"]["tau_c"] / case.analysis.tau_c - 1) <= 2e-14
    assert abs(data["hopf"]["omega_c"] / case.analysis.omega_c - 1) <= 2e-14
    pts = data["branch"]
    assert len(pts) >= 3 and set(pts[1]) >= {"tau", "amplitude", "period", "floquet_max",
                                             "stable"}
    assert data["end"]["reason"] == "tau_max reached"
    assert abs(pts[-1]["tau"] - tau_max) < 1e-12
    assert all(p["stable"] for p in pts[1:])
    assert np.all(np.diff([p["amplitude"] for p in pts]) > 0)
    assert data["options"] == {"intervals": 20, "degree": 4, "tau_max": tau_max,
                               "period_max": 30.0, "amplitude_max": None, "max_points": 400}
    assert data["folds"] == []
    assert data["stability_changes"] == [] and data["end"]["fall"] is False


def test_continue_to_an_amplitude_bound(capsys):
    """continue --alpha 2500 --amplitude-max 6: no saddles, the branch passes its fold and ends
    where the amplitude passes 6 rad; no fall."""
    from derive.numeric.cli import main

    code = main(["continue", "--alpha", "2500", "--amplitude-max", "6", "--json"])
    data = json.loads(capsys.readouterr().out)
    assert code == 0
    end = data["end"]
    assert end["reason"] == "amplitude bound" and end["fall"] is False
    assert end["saddle_equilibria"] == [] and end["amplitude"] > 6.0
    assert data["branch"][-2]["amplitude"] <= 6.0
    assert len(data["folds"]) == 1 and data["options"]["amplitude_max"] == 6.0


def test_continue_to_the_period_blowup(capsys, branch):
    """continue --period-max 5: the same orbits as the library's default branch (the shared one)
    until the period passes 5 s, and the saddle it heads for."""
    code, out, _ = _run(capsys, ["continue", "--period-max", "5", "--json"])
    assert code == 0
    data = json.loads(out)
    end, pts = data["end"], data["branch"]
    assert end["reason"] == "period diverging"
    for got, p in zip(pts, branch.points, strict=False):
        assert (got["tau"], got["amplitude"], got["period"]) == (p.tau, p.amplitude, p.period)
    assert pts[-2]["period"] <= 5.0 < pts[-1]["period"]
    assert pts[-2]["tau"] <= end["tau_blowup"] <= pts[-1]["tau"]
    assert end["saddle_equilibria"] == list(branch.end.saddles)


@pytest.mark.parametrize("argv, fragment", [
    (["roots", "--tau", "-1"], "must be > 0"),
    (["roots"], "--tau"),
    (["roots", "--tau", "nan"], "finite"),
    (["continue", "--JA", "-3"], "J_A must be > 0"),
    (["continue", "--intervals", "1"], "intervals"),
    (["continue", "--tau-max", "0.05"], "not above tau_c"),
    (["continue", "--P", "1"], "unstable"),
    (["continue", "--model", "nosuch"], "no shipped model"),
    (["continue", "--period-max", "1e-300"], "not above the period at the Hopf point"),
    (["continue", "--period-max", "2"], "not above the period at the Hopf point"),
    (["continue", "--intervals", "2", "--degree", "1"], "too coarse"),
    (["continue", "--intervals", "2000", "--degree", "10"], "at most 500"),
    (["continue", "--intervals", "126", "--degree", "4"], "at most 500"),
    (["continue", "--max-points", "1"], "max-points"),
    (["roots", "--tau", "0.1", "--model", "paper_acceleration", "--A", "1"], "essential"),
    (["roots", "--tau", "0.1", "--model", "delays_1_3_3", "--A", "0.2"], "no acceleration"),
    (["roots", "--tau", "0.1", "--A", "0.2"], "model paper has no acceleration"),
])
def test_bad_input_is_one_line_exit_2(capsys, argv, fragment):
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error:") and fragment in err, err


def test_register_on_a_foreign_parser(capsys, hopf):
    parser = argparse.ArgumentParser(prog="derive")
    sub = parser.add_subparsers(dest="cmd", required=True)
    sub.add_parser("other")
    cli.register(sub)
    args = parser.parse_args(["roots", "--tau", f"{0.95 * hopf.tau_c:.6f}", "--json"])
    assert args.func(args) == 0
    assert json.loads(capsys.readouterr().out)["unstable"] == 0


def test_roots_of_the_neutral_model_with_flag_override(capsys):
    """--A and a parameter flag override the description's defaults; the deep roots sit on
    the essential spectrum Re lambda = ln|A| / (2 tau)."""
    code, out, _ = _run(capsys, ["roots", "--model", "paper_acceleration", "--A", "0.2",
                                 "--P", "12", "--tau", "0.1", "--count", "12", "--json"])
    assert code == 0
    roots = json.loads(out)["roots"]
    deep = [z for z in roots if abs(z["im"]) > 100]
    assert deep and all(abs(z["re"] - math.log(0.2) / 0.2) < 0.05 for z in deep)


def test_the_command_line_process(hopf):
    """``python -m derive roots``: JSON on stdout and exit 0; bad input: one line on stderr,
    exit 2, no traceback."""
    tau = f"{1.05 * hopf.tau_c:.6f}"
    ok = subprocess.run([sys.executable, "-m", "derive", "roots", "--tau", tau, "--json"],
                        capture_output=True, text=True, timeout=300)
    assert ok.returncode == 0, ok.stderr
    data = json.loads(ok.stdout)
    assert data["model"] == "paper" and data["unstable"] == 2
    bad = subprocess.run([sys.executable, "-m", "derive", "roots", "--tau", "0"],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and bad.stdout == ""
    assert bad.stderr.count("\n") == 1 and bad.stderr.startswith("error:"), bad.stderr


def test_continue_reports_the_fold_of_cycles(capsys):
    """alpha = 2500 Nm: the JSON lists the fold of cycles (a turning point in tau where the
    critical Floquet multiplier passes +1) and the branch goes on past it; the text marks it."""
    code, out, _ = _run(capsys, ["continue", "--alpha", "2500", "--max-points", "45",
                                 "--json"])
    assert code == 0
    data = json.loads(out)
    (fold,) = data["folds"]
    assert abs(fold["tau"] - 0.104429) <= 1e-4 and fold["multiplier_crosses_one"]
    assert fold["multiplier_before"] > 1 > fold["multiplier_after"]
    pts = data["branch"]
    assert pts[fold["index"]]["tau"] == fold["tau"] == min(p["tau"] for p in pts)
    assert len(pts) == 45 and pts[-1]["tau"] > fold["tau"]
    assert data["end"]["reason"] == "max_points" and data["end"]["saddle_equilibria"] == []
    code, out, _ = _run(capsys, ["continue", "--alpha", "2500", "--max-points", "40"])
    assert code == 0
    assert out.count("<- fold of cycles") == 1
    assert "fold of cycles at tau = 0.10442" in out and "(passes +1)" in out


def test_continue_says_when_the_mesh_under_resolves(capsys):
    """10 x 4 continues to a period blow-up at the wrong delay (0.1312 s instead of 0.1249 s);
    halving its intervals moves the orbit by ~6e-2 in amplitude: one warning line on stderr,
    and the JSON's resolution says so.  The default 40 x 4 passes (measured 1.2e-6)."""
    code, out, err = _run(capsys, ["continue", "--intervals", "10", "--degree", "4",
                                   "--json"])
    assert code == 0
    assert err.count("\n") == 1 and err.startswith("warning:") and "under-resolves" in err
    res = json.loads(out)["resolution"]
    assert res["resolved"] is False and res["amplitude_change"] > 1e-3
    code, out, err = _run(capsys, ["continue", "--period-max", "8", "--json"])
    assert code == 0 and err == ""
    res = json.loads(out)["resolution"]
    assert res["resolved"] is True and res["amplitude_change"] <= 1e-5
