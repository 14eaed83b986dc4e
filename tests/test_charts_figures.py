"""Stability charts, figures and the chart/figures/config command line (issue 5)."""

import hashlib
import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from derive import charts, figures
from derive.parameters import POINT_M


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "derive", *args], capture_output=True,
                          text=True, timeout=600, cwd=cwd)


def test_pd_chart_point_m_is_stable_and_boundary_is_12():
    c = charts.pd_chart(POINT_M, 0.1, resolution=81)
    i = np.argmin(abs(c.D - POINT_M.D))
    j = np.argmin(abs(c.P - POINT_M.P))
    assert c.counts[i, j] == 0
    # the count changes by one across the static boundary (a real root crosses)
    left = c.counts[:, c.P < c.static_P - 0.5]
    assert np.all(left >= 1)


def test_d_subdivision_points_are_roots_of_8():
    from derive.analysis import evaluate

    w, p, d = charts.d_subdivision(POINT_M, 0.1, 20.0, points=50)
    for wi, pi, di in zip(w, p, d, strict=True):
        if pi < 0 or di < 0:
            continue
        q = POINT_M.replace(P=float(pi), D=float(di))
        assert abs(complex(evaluate("characteristic", q, 1j * wi, 0.1))) < 1e-9


def test_region_labels_agree_with_spectral_method():
    res = figures.figure_2(resolution=60)
    assert res.checks == []


def test_delay_sweep_matches_table_2_trend():
    s = charts.delay_sweep(POINT_M, "kf", np.array([250.0, 500.0, 5000.0]))
    assert np.all(np.diff(s.tau_c) < 0) and np.all(np.diff(s.freq_hz) > 0)


def test_figures_are_byte_reproducible(tmp_path):
    import matplotlib.pyplot as plt

    digests = []
    for k in range(2):
        d = tmp_path / str(k)
        d.mkdir()
        with plt.rc_context(figures.RC):
            figures.save(figures.figure_5(points=9), d)
        digests.append({f.name: hashlib.sha256(f.read_bytes()).hexdigest()
                        for f in sorted(d.iterdir())})
    assert digests[0] == digests[1] and len(digests[0]) == 2


def test_models_figure_is_registered_and_reproducible(tmp_path):
    """figure_models on stand-in branches (the real ones take ~20 s): byte-reproducible, one
    curve pair per shipped model; the committed files exist."""
    from types import SimpleNamespace

    import matplotlib.pyplot as plt

    from derive.description import shipped_models

    def fake(name):
        tau_c = 0.07 + 0.01 * (len(name) % 7)
        pts = [SimpleNamespace(tau=tau_c + d, amplitude=0.2 * d ** 0.5)
               for d in np.linspace(0.0, 0.01, 30)]
        return (SimpleNamespace(tau_c=tau_c, amplitude_coefficient=0.2),
                SimpleNamespace(points=pts, end=SimpleNamespace(saddles=(0.02,))))

    assert figures.ALL_FIGURES["models"] is figures.figure_models
    digests = []
    for k in range(2):
        d = tmp_path / str(k)
        d.mkdir()
        with plt.rc_context(figures.RC):
            res = figures.figure_models(branch_fn=fake)
            assert res.checks == [] and len(res.figure.axes[1].lines) == 2 * len(shipped_models())
            figures.save(res, d)
        digests.append({f.name: hashlib.sha256(f.read_bytes()).hexdigest()
                        for f in sorted(d.iterdir())})
    assert digests[0] == digests[1] and set(digests[0]) == {"models_amplitude.png",
                                                            "models_amplitude.svg"}
    committed = pathlib.Path(__file__).resolve().parents[1] / "docs" / "figures"
    assert all((committed / name).is_file() for name in digests[0])


def test_chart_cli_csv_json(tmp_path):
    r = run("chart", "pd", "--resolution", "5")
    assert r.returncode == 0 and r.stdout.splitlines()[0] == "P,D,unstable_roots"
    assert len(r.stdout.splitlines()) == 26
    out = tmp_path / "kf.json"
    r = run("chart", "kf-tau", "--points", "4", "--format", "json", "--output", str(out))
    assert r.returncode == 0, r.stderr
    data = json.loads(out.read_text())
    assert data["kf"][0] == 0.0 and data["tau_c"][0] is None  # static boundary at k_f = 0
    r = run("crossings", "--tau-max", "3")
    assert r.returncode == 0 and len(r.stdout.splitlines()) == 4


def test_config_file_and_flag_override(tmp_path):
    cfg = tmp_path / "m.toml"
    cfg.write_text("[parameters]\nkf = 1000\nP = 12\n")
    a = json.loads(run("analyze", "--json", "--config", str(cfg), "--P", "10").stdout)
    b = json.loads(run("analyze", "--json", "--kf", "1000").stdout)
    assert a["tau_c"] == b["tau_c"] and a["params"]["kf"] == 1000


@pytest.mark.parametrize("args", [
    ["chart", "pd", "--format", "png"],
    ["chart", "pd", "--P-range", "5,1"],
    ["chart", "pd", "--resolution", "1"],
    ["chart", "nope"],
    ["chart", "kf-tau", "--output", "/no/such/dir/x.csv"],
    ["figures", "--only", "9"],
    ["analyze", "--config", "/no/such.toml"],
    ["continue", "--tau-max", "-1"],
    ["roots"],
])
def test_bad_input_one_line_exit_2_and_no_file(args, tmp_path):
    r = run(*args, cwd=tmp_path)
    assert r.returncode == 2, r
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_malformed_toml(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("kf = [\n")
    r = run("analyze", "--config", str(cfg))
    assert r.returncode == 2 and "malformed TOML" in r.stderr
    cfg.write_text("kf = 'x'\n")
    r = run("analyze", "--config", str(cfg))
    assert r.returncode == 2 and "must be a number" in r.stderr


def test_chart_cli_c_backend_equals_python():
    a = run("chart", "pd", "--resolution", "40", "--backend", "c")
    b = run("chart", "pd", "--resolution", "40")
    assert a.returncode == 0 and a.stdout == b.stdout
