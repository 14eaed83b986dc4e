"""The ``continue`` and ``roots`` subcommands (run through derive.numeric.cli.main)."""

from __future__ import annotations

import argparse
import json

import pytest

from derive.numeric import cli


def _run(capsys, argv):
    code = cli.main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_roots_json(capsys, hopf):
    code, out, _ = _run(capsys, ["roots", "--tau", "0.12", "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["unstable"] == 2 and data["tau"] == 0.12
    re0 = data["roots"][0]["re"]
    assert re0 > 0 and all(r["re"] <= re0 + 1e-12 for r in data["roots"])


def test_roots_text_below_tau_c(capsys):
    code, out, _ = _run(capsys, ["roots", "--tau", "0.1"])
    assert code == 0 and "0 root(s) with Re > 0" in out


def test_continue_json_to_tau_max(capsys, hopf):
    code, out, _ = _run(capsys, ["continue", "--tau-max", "0.1135", "--intervals", "20",
                                 "--degree", "4", "--json"])
    assert code == 0
    data = json.loads(out)
    assert abs(data["hopf"]["tau_c"] - hopf.tau_c) < 1e-13
    assert abs(data["hopf"]["omega_c"] - hopf.omega_c) < 1e-11
    pts = data["branch"]
    assert set(pts[1]) >= {"tau", "amplitude", "period", "floquet_max", "stable"}
    assert data["end"]["reason"] == "tau_max reached"
    assert abs(pts[-1]["tau"] - 0.1135) < 1e-12
    assert all(p["stable"] for p in pts[1:])
    assert pts[-1]["amplitude"] > pts[1]["amplitude"] > 0


def test_continue_to_the_period_blowup(capsys, params):
    code, out, _ = _run(capsys, ["continue", "--json"])
    assert code == 0
    end = json.loads(out)["end"]
    assert end["reason"] == "period diverging"
    assert 0.1248 < end["tau_blowup"] < 0.1250
    assert abs(end["saddle_equilibria"][0] - 0.0402648456) < 1e-9


@pytest.mark.parametrize("argv, fragment", [
    (["roots", "--tau", "-1"], "must be > 0"),
    (["roots"], "--tau"),
    (["roots", "--tau", "nan"], "finite"),
    (["continue", "--JA", "-3"], "J_A must be > 0"),
    (["continue", "--intervals", "1"], "intervals"),
    (["continue", "--tau-max", "0.05"], "not above tau_c"),
    (["continue", "--P", "1"], "unstable"),
    (["continue", "--model", "nosuch"], "no shipped model"),
    (["roots", "--tau", "0.1", "--model", "paper_acceleration", "--A", "1"], "essential"),
    (["roots", "--tau", "0.1", "--model", "delays_1_3_3", "--A", "0.2"], "no acceleration"),
    (["roots", "--tau", "0.1", "--A", "0.2"], "needs a --model"),
])
def test_bad_input_is_one_line_exit_2(capsys, argv, fragment):
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error:") and fragment in err, err


def test_register_on_a_foreign_parser(capsys):
    parser = argparse.ArgumentParser(prog="derive")
    sub = parser.add_subparsers(dest="cmd", required=True)
    register_target = sub.add_parser("other")
    del register_target
    cli.register(sub)
    args = parser.parse_args(["roots", "--tau", "0.11", "--json"])
    assert args.func(args) == 0
    assert json.loads(capsys.readouterr().out)["unstable"] == 0


def test_continue_on_a_model_description(capsys):
    """continue --model: the Hopf point is the description's analytic tau_c (frequency
    polynomial), and the branch starts there."""
    from derive import description as Dm
    from derive.model_analysis import analyze_model
    from derive.parameters import POINT_M

    r = analyze_model(Dm.load("delays_1_3_3"), POINT_M, 0.0, 1.0)
    code, out, _ = _run(capsys, ["continue", "--model", "delays_1_3_3", "--tau-max", "0.0768",
                                 "--intervals", "20", "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["model"] == "delays_1_3_3"
    assert abs(data["hopf"]["tau_c"] / r.tau_c - 1) < 1e-12
    assert data["end"]["reason"] == "tau_max reached"


def test_roots_of_the_neutral_model_with_flag_override(capsys):
    """--A and a parameter flag override the description's defaults; the deep roots sit on
    the essential spectrum Re lambda = ln|A| / (2 tau)."""
    import math

    code, out, _ = _run(capsys, ["roots", "--model", "paper_acceleration", "--A", "0.2",
                                 "--P", "12", "--tau", "0.1", "--count", "12", "--json"])
    assert code == 0
    roots = json.loads(out)["roots"]
    deep = [z for z in roots if abs(z["im"]) > 100]
    assert deep and all(abs(z["re"] - math.log(0.2) / 0.2) < 0.05 for z in deep)
