"""Stability charts, figures and the chart/figures command line, for every model."""

import hashlib
import json
import pathlib
import re

import numpy as np
import pytest

from derive import charts, figures
from derive.backends import get_backend
from derive.models import load, shipped_models
from derive.parameters import POINT_M

MODELS = shipped_models()

DOCS = pathlib.Path(__file__).resolve().parents[1] / "docs" / "figures"




def test_the_counts_do_not_depend_on_the_threads():
    """The grid cut into slices, one batch call per thread: the same counts, in grid order,
    as one call (a slice out of place or dropped changes them: the grid's rows differ)."""
    P, D = np.meshgrid(np.linspace(0, 40, 230), np.linspace(0, 15, 260))
    one = charts.unstable_root_counts(POINT_M, 0.1, P, D, threads=1)
    assert one.shape == P.shape and len(np.unique(one)) >= 3
    for threads in (2, 3):
        assert np.array_equal(charts.unstable_root_counts(POINT_M, 0.1, P, D, threads=threads),
                              one), threads


def test_pd_chart_point_m_is_stable_and_one_real_root_crosses_the_static_boundary():
    c = charts.pd_chart(POINT_M, 0.1, resolution=81)
    i = np.argmin(abs(c.D - POINT_M.D))
    j = np.argmin(abs(c.P - POINT_M.P))
    assert c.counts[i, j] == 0
    # across the static boundary (12) one real root crosses: the count changes by one, in
    # every row (down where it is the only boundary crossed, up where a pair crosses too)
    left = int(np.searchsorted(c.P, c.static_P)) - 1
    assert 0 < left < len(c.P) - 1
    assert np.all(np.abs(c.counts[:, left] - c.counts[:, left + 1]) == 1)
    assert c.counts[i, left] == 1 and c.counts[i, left + 1] == 0


@pytest.mark.parametrize("name", MODELS)
def test_boundary_points_are_roots_on_the_imaginary_axis(name):
    """On (P(omega), D(omega)) the characteristic function vanishes at lambda = i omega; on the
    static boundary at lambda = 0 (the model's D from its derivation)."""
    desc = load(name)
    a = desc.default_values().get("A", 0.0)
    be = get_backend("python", desc)
    tau = 0.1
    w, cp, cd = charts.d_subdivision(POINT_M, tau, 20.0, points=40, model=desc, accel=a)
    assert w.size == 40 and np.all(np.isfinite(cp)) and np.all(np.isfinite(cd))
    checked = 0
    for wk, pk, dk in zip(w, cp, cd, strict=True):
        if pk <= 0 or dk <= 0:
            continue  # the gains must be positive for a parameter set
        d, _, _ = be.characteristic(POINT_M.replace(P=float(pk), D=float(dk)), a, 1j * wk, tau)
        assert abs(d) <= 1e-12 * (1 + wk**2), (wk, d)
        checked += 1
    assert checked >= 5
    ps = float(be.evaluate("static_boundary_P", POINT_M, a))
    d, _, _ = be.characteristic(POINT_M.replace(P=ps), a, 0.0, tau)
    assert abs(d) <= 1e-13


def test_region_labels_agree_with_spectral_method():
    res = figures.figure_2(resolution=60)
    assert res.checks == []


def test_delay_sweep_matches_table_2_trend():
    s = charts.delay_sweep(POINT_M, "kf", np.array([250.0, 500.0, 5000.0]))
    assert np.all(np.diff(s.tau_c) < 0) and np.all(np.diff(s.freq_hz) > 0)


def _digests(folder: pathlib.Path) -> dict[str, str]:
    return {f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in sorted(folder.iterdir())}


def _drawn(path: pathlib.Path) -> bytes:
    """The file's bytes; in an SVG the clip-path ids are numbered in order of appearance:
    matplotlib hashes them from the clip box, whose last bits follow round-off in the data
    (Figs. 6, 7 once changed in those ids only), while every drawn coordinate is compared."""
    data = path.read_bytes()
    if path.suffix != ".svg":
        return data
    ids: dict[bytes, bytes] = {}
    return re.sub(rb'(?<=id=")p[0-9a-f]+|(?<=url\(#)p[0-9a-f]+',
                  lambda m: ids.setdefault(m.group(0), b"clip%d" % len(ids)), data)


@pytest.mark.slow
@pytest.mark.parametrize("number", ["2", "3", "4", "5", "6", "7", "8"])
def test_committed_figures_are_what_the_code_draws(number, tmp_path):
    """Every figure of the paper redrawn equals the committed docs/figures (PNG byte for byte,
    SVG up to the numbering of its clip paths); Figs. 6-8 continue their branches (~40 s)."""
    import matplotlib.pyplot as plt

    with plt.rc_context(figures.RC):
        res = figures.ALL_FIGURES[number]()
        assert res.checks == []
        figures.save(res, tmp_path)
    fresh = sorted(tmp_path.iterdir())
    assert len(fresh) == 2
    stale = [f.name for f in fresh if _drawn(f) != _drawn(DOCS / f.name)]
    assert stale == [], f"docs/figures is stale ({stale}): run `make figures`"


def test_models_figure_is_registered_and_reproducible(tmp_path):
    """figure_models on stand-in branches (the real ones take ~20 s): byte-reproducible, one
    curve pair per shipped model; the committed files exist."""
    from types import SimpleNamespace

    import matplotlib.pyplot as plt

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
            assert res.checks == [] and len(res.figure.axes[1].lines) == 2 * len(MODELS)
            figures.save(res, d)
        digests.append(_digests(d))
    assert digests[0] == digests[1] and set(digests[0]) == {"models_amplitude.png",
                                                            "models_amplitude.svg"}
    assert all((DOCS / name).is_file() for name in digests[0])


def test_chart_cli_csv_json_png(cli, tmp_path):
    code, out, _ = cli("chart", "pd", "--resolution", "5")
    assert code == 0 and out.splitlines()[0] == "P,D,unstable_roots"
    assert len(out.splitlines()) == 26
    f = tmp_path / "kf.json"
    code, _, err = cli("chart", "kf-tau", "--points", "4", "--format", "json",
                       "--output", str(f))
    assert code == 0, err
    data = json.loads(f.read_text())
    assert data["kf"][0] == 0.0 and data["tau_c"][0] is None  # static boundary at k_f = 0
    png = tmp_path / "pd.png"
    code, out, err = cli("chart", "pd", "--resolution", "8", "--format", "png",
                         "--output", str(png))
    assert code == 0 and out == "" and err.strip() == f"wrote {png}"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kf.json", "pd.png"]


def test_chart_cli_with_a_model(cli):
    code, out, _ = cli("chart", "pd", "--model", "paper_acceleration", "--A", "0.2",
                       "--resolution", "6", "--format", "json")
    data = json.loads(out)
    assert code == 0 and data["model"] == "paper_acceleration" and data["params"]["A"] == 0.2
    assert np.array(data["unstable_roots"]).shape == (6, 6)
    code, out, _ = cli("chart", "kf-tau", "--model", "delays_1_3_3", "--points", "3",
                       "--range", "250,1000", "--format", "json")
    sweep = json.loads(out)
    from derive.analysis import analyze

    r = analyze(POINT_M.replace(kf=1000.0), 1.0, model="delays_1_3_3")
    assert code == 0 and sweep["tau_c"][-1] == r.tau_c


@pytest.mark.parametrize("args", [
    ["chart", "pd", "--format", "png"],
    ["chart", "pd", "--P-range", "5,1", "--output", "{out}/x.csv"],
    ["chart", "pd", "--resolution", "1", "--output", "{out}/x.csv"],
    ["chart", "nope"],
    ["chart", "kf-tau", "--output", "/no/such/dir/x.csv"],
    ["chart", "pd", "--model", "delays_1_1_1", "--kf", "-1", "--output", "{out}/x.csv"],
    ["figures", "--only", "9", "--output-dir", "{out}"],
    ["analyze", "--config", "/no/such.toml"],
    ["audit", "--output", "/no/such/dir/audit.md"],
    ["audit", "--reference", "{out}/missing.json", "--output", "{out}/audit.md"],
    ["continue", "--tau-max", "-1"],
    ["roots"],
])
def test_bad_input_one_line_exit_2_and_no_file(cli, args, tmp_path, monkeypatch):
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    monkeypatch.chdir(tmp_path)
    code, out, err = cli(*[a.format(out=out_dir) for a in args])
    assert code == 2, (out, err)
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert list(out_dir.iterdir()) == []


def test_malformed_toml(cli, tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("kf = [\n")
    code, _, err = cli("analyze", "--config", str(cfg))
    assert code == 2 and "malformed TOML" in err
    cfg.write_text("kf = 'x'\n")
    code, _, err = cli("analyze", "--config", str(cfg))
    assert code == 2 and "must be a number" in err


def test_progress_only_on_a_terminal(cli, tmp_path, monkeypatch):
    """A sweep shows a rich progress bar on a terminal only: piped, stderr stays empty on
    success (the README's promise)."""
    import rich.progress

    from derive import progress

    shown: list[str] = []
    real_track = rich.progress.track

    def recording_track(items, description="", **kw):
        shown.append(description)
        return real_track(items, description=description, **kw)

    monkeypatch.setattr(rich.progress, "track", recording_track)
    args = ("chart", "kf-tau", "--points", "3", "--format", "json")
    code, out, err = cli(*args, "--output", str(tmp_path / "piped.json"))
    assert code == 0 and out == "" and shown == []
    assert err.strip() == f"wrote {tmp_path / 'piped.json'}"

    monkeypatch.setattr(progress.sys.stderr, "isatty", lambda: True, raising=False)
    code, _, _ = cli(*args, "--output", str(tmp_path / "terminal.json"))
    assert code == 0 and shown == ["sweeping kf"]
    # with --json-like output on stdout (no --output) the bar stays off even on a terminal
    code, out, _ = cli(*args)
    assert code == 0 and json.loads(out)["kind"] == "kf-tau" and shown == ["sweeping kf"]
