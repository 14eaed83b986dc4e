"""The fall atlas (issue 13 items 4, 5): cells against the analysis, the continuation's facts
measured by the issue's author and DDE-BIFTOOL, one-line errors, resume after a kill, and a
real Dask scheduler and worker started as separate processes."""

from __future__ import annotations

import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from derive.analysis import analyze
from derive.atlas import VARIABLES, AtlasSpec, Axis, compute_cell, open_atlas
from derive.models import load
from derive.parameters import POINT_M

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = pathlib.Path(sys.executable).parent
#: the issue's author: at point M the period diverges at tau_fall = 0.124904 s, tau_c =
#: 0.112786 s; DDE-BIFTOOL: at alpha = 2500 Nm the fold of cycles is at tau = 0.104429 s
TAU_FALL_M = 0.124904
TAU_C_M = 0.112786
FOLD_2500 = 0.104429


def _cli(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "derive", "atlas", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


def _spec(x: Axis, y: Axis, **params: float) -> AtlasSpec:
    return AtlasSpec(model=load("paper"), params=POINT_M.replace(**params).as_dict(),
                     accel=0.0, tau_max=1.0, x=x, y=y)


def test_point_m_cell_has_the_issues_fall_delay():
    """The cell at point M: tau_c, omega_c, gamma, Delta equal the analysis (python backend,
    another evaluation than the atlas's C) to 1e-12; tau_fall at the issue's 0.124904 s (six
    digits) to 1e-6 s (the atlas's 40 x 4 mesh, period 20 s: measured 0.1249043, 4e-8 below
    the branch to a period of 30 s; the 20 x 4 mesh it had before gave 0.1249080); sway
    region; no fold."""
    spec = _spec(Axis("P", 10.0, 10.0, 1), Axis("D", 3.0, 3.0, 1))
    _, _, cell = compute_cell(spec, 0, 0)
    ref = analyze(POINT_M, 1.0)
    assert abs(cell["tau_c"] / ref.tau_c - 1) <= 1e-12
    assert abs(cell["omega_c"] / ref.omega_c - 1) <= 1e-12
    assert abs(cell["re_gamma"] / ref.gamma.real - 1) <= 1e-12
    assert abs(cell["re_delta"] / ref.delta.real - 1) <= 1e-12
    assert abs(cell["tau_c"] - TAU_C_M) <= 1e-6
    assert abs(cell["tau_fall"] - TAU_FALL_M) <= 1e-6, cell["tau_fall"]
    assert cell["fall_window"] == cell["tau_fall"] - cell["tau_c"]
    assert cell["region"] == 1
    assert np.isnan(cell["tau_fold"])
    # the issue: alpha_B = 1639.41 Nm at point M (the closed form of the bautin work)
    assert abs(cell["alpha_bautin"] - 1639.41) <= 0.01, cell["alpha_bautin"]


def test_a_branch_that_stops_short_is_continued_again_on_the_finer_mesh(monkeypatch):
    """Numerics.retry_intervals: a cell's branch that ends at max_points (or with a corrector
    failure) is continued again, once, on retry_intervals; the default mesh is continue's
    (40 x 4) and the default retry twice as fine; no retry where retry_intervals is not
    finer."""
    import dataclasses

    import derive.numeric.continuation as continuation
    from derive.atlas import Numerics

    meshes = []
    original = continuation.continue_branch

    def recorded(model, options, **kw):  # noqa: ANN001, ANN202
        meshes.append(options.collocation.intervals)
        return original(model, options, **kw)

    monkeypatch.setattr(continuation, "continue_branch", recorded)
    assert (Numerics().intervals, Numerics().retry_intervals) == (40, 80)
    spec = _spec(Axis("P", 10.0, 10.0, 1), Axis("D", 3.0, 3.0, 1))
    short = Numerics(intervals=8, max_points=5, retry_intervals=12)
    compute_cell(dataclasses.replace(spec, numerics=short), 0, 0)
    assert meshes == [8, 12]
    meshes.clear()
    compute_cell(dataclasses.replace(spec, numerics=dataclasses.replace(
        short, retry_intervals=8)), 0, 0)
    assert meshes == [8]


def test_regions_over_alpha():
    """alpha = 15 Nm: supercritical sway with a fall window; alpha = 2500 Nm: subcritical,
    the branch turns back to its fold of cycles at DDE-BIFTOOL's tau (1e-4 s) below tau_c and
    regains stability: bistable; no saddles, so no tau_fall."""
    spec = _spec(Axis("alpha", 15.0, 2500.0, 2), Axis("D", 3.0, 3.0, 1))
    _, _, low = compute_cell(spec, 0, 0)
    _, _, high = compute_cell(spec, 0, 1)
    assert low["region"] == 1 and low["fall_window"] > 0
    assert high["region"] == 2
    assert high["re_delta"] > 0
    # alpha_B does not depend on alpha; 15 < alpha_B < 2500 as the signs of Re Delta say
    assert abs(high["alpha_bautin"] / low["alpha_bautin"] - 1) <= 1e-12
    assert 15.0 < low["alpha_bautin"] < 2500.0
    assert abs(high["tau_fold"] - FOLD_2500) <= 1e-4, high["tau_fold"]
    assert high["tau_fold"] < high["tau_c"]
    assert np.isnan(high["tau_fall"]) and np.isnan(high["fall_window"])


def test_fall_region_without_fold():
    """(P, D) = (5, 1) at alpha = 600 Nm, above its Bautin value (509.42 Nm, the issue): the
    orbits born at tau_c are unstable up to the amplitude bound, no fold of cycles: 'fall';
    at 400 Nm (below) sway."""
    spec = _spec(Axis("alpha", 400.0, 600.0, 2), Axis("D", 1.0, 1.0, 1), P=5.0)
    _, _, below = compute_cell(spec, 0, 0)
    _, _, above = compute_cell(spec, 0, 1)
    assert below["region"] == 1 and below["re_delta"] < 0
    assert above["region"] == 3 and above["re_delta"] > 0
    assert abs(above["alpha_bautin"] - 509.42) <= 0.01  # the issue's value at (5, 1)
    assert np.isnan(above["tau_fold"]) and np.isnan(above["tau_fall"])


def test_sway_that_loses_stability_before_the_fall():
    """(P, D) = (7.6923, 7): the supercritical sway loses stability at a branch point (a real
    multiplier through +1, tau still growing) long before the saddles; the cell's
    tau_sway_unstable agrees with the default continuation's (the same 40 x 4 mesh, another
    start: the analytic Hopf point) to 1e-9 s (measured 2.2e-13 s; the 20 x 4 mesh the atlas
    had before was 1e-3 s off)."""
    from derive.numeric.continuation import continue_branch
    from derive.numeric.rhs import model_functions

    p = 10.0 / 1.3
    spec = _spec(Axis("P", p, p, 1), Axis("D", 7.0, 7.0, 1))
    _, _, cell = compute_cell(spec, 0, 0)
    branch = continue_branch(model_functions("paper", POINT_M.replace(P=p, D=7.0)))
    first = [c for c in branch.changes if c.destabilising][0]
    assert first.kind == "branch point"
    assert cell["region"] == 1 and cell["tau_c"] < cell["tau_sway_unstable"]
    assert abs(cell["tau_sway_unstable"] - first.tau) <= 1e-9, (cell, first)


def test_stable_and_unstable_cells():
    """A cell with no loss of stability below tau_max is 'stable' with NaN everywhere; below
    the static boundary (P < a + b - F_r) the upright is unstable at zero delay."""
    spec = AtlasSpec(model=load("paper"), params=POINT_M.as_dict(), accel=0.0, tau_max=0.05,
                     x=Axis("P", 0.5, 10.0, 2), y=Axis("D", 3.0, 3.0, 1))
    _, _, unstable = compute_cell(spec, 0, 0)
    _, _, stable = compute_cell(spec, 0, 1)
    assert stable["region"] == 0 and unstable["region"] == 4
    for cell in (stable, unstable):
        assert all(np.isnan(cell[v]) for v in VARIABLES if v != "alpha_bautin")


@pytest.mark.parametrize("args, message", [
    (["--x", "P=8:12:0", "--y", "D=2:4:2"], "COUNT must be at least 1"),
    (["--x", "P=12:8:3", "--y", "D=2:4:2"], "START < STOP"),
    (["--x", "P=8:8:3", "--y", "D=2:4:2"], "START < STOP"),
    (["--x", "Q=8:12:2", "--y", "D=2:4:2"], "unknown parameter"),
    (["--x", "P=8:12", "--y", "D=2:4:2"], "START:STOP:COUNT"),
    (["--x", "P=8:x:2", "--y", "D=2:4:2"], "not a number"),
    (["--x", "P=8:12:2", "--y", "P=2:4:2"], "two parameters"),
    (["--x", "P=-1:12:2", "--y", "D=2:4:2"], "P="),
    (["--x", "A=0:0.5:2", "--y", "D=2:4:2"], "no acceleration channel"),
    (["--x", "P=8:12:2", "--y", "D=2:4:2", "--png", "/nonexistent/x.png"], "--png"),
])
def test_bad_input_is_one_line(tmp_path, capsys, args, message):
    """(in this process: the same main() as the command line)"""
    from derive.cli import main

    out = tmp_path / "a.zarr"
    with pytest.raises(SystemExit) as exc:
        main(["atlas", *args, "--output", str(out), "--workers", "0"])
    err = capsys.readouterr().err
    assert exc.value.code == 2, err
    assert err.count("\n") == 1 and message in err, err
    assert "Traceback" not in err
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_existing_outputs_refused(tmp_path):
    """A regular file, a folder that is no Zarr store, a path without .zarr, and a store of
    another atlas are refused (one line, exit 2) and left as they were."""
    plain = tmp_path / "file.zarr"
    plain.write_text("keep")
    folder = tmp_path / "dir.zarr"
    folder.mkdir()
    (folder / "x").write_text("keep")
    for out, msg in ((plain, "not a Zarr store"), (folder, "not a Zarr store"),
                     (tmp_path / "a.nc", ".zarr")):
        r = _cli("--x", "P=10:10:1", "--y", "D=3:3:1", "--output", str(out), "--workers", "0")
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and msg in r.stderr, r.stderr
    assert plain.read_text() == "keep" and (folder / "x").read_text() == "keep"
    store = tmp_path / "s.zarr"
    r = _cli("--x", "P=10:10:1", "--y", "D=3:3:1", "--output", str(store), "--workers", "0")
    assert r.returncode == 0, r.stderr
    r = _cli("--x", "P=10:10:1", "--y", "D=3:3:1", "--kf", "600", "--output", str(store),
             "--workers", "0")
    assert r.returncode == 2 and "another grid, model or parameters" in r.stderr, r.stderr


def test_unreachable_scheduler_leaves_no_store(tmp_path):
    """--scheduler at a port where nothing listens: one line, exit 2, no store written (at
    once: the refused connection is not retried for the Client's 5-s timeout)."""
    import socket

    with socket.socket() as sock:  # a free port on 127.0.0.1, closed again
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    out = tmp_path / "a.zarr"
    r = _cli("--x", "P=10:10:1", "--y", "D=3:3:1", "--output", str(out), "--scheduler",
             f"tcp://127.0.0.1:{port}")
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and "cannot connect" in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == []


def _computed(store: pathlib.Path) -> np.ndarray | None:
    import zarr

    try:
        return np.asarray(zarr.open_group(str(store), mode="r")["computed"][...])
    except Exception:  # noqa: BLE001 - not created yet
        return None


GRID = ["--x", "P=9:14:4", "--y", "D=2.5:3.5:2"]


@pytest.mark.slow
def test_killed_run_resumes(tmp_path):
    """Kill a run (SIGKILL) once some cells are written; the restarted run computes only the
    others (they carry run number 2, the first run's cells keep 1 and their values), and the
    result equals an uninterrupted run."""
    store = tmp_path / "k.zarr"
    proc = subprocess.Popen([sys.executable, "-m", "derive", "atlas", *GRID, "--output",
                             str(store), "--workers", "0"], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        first = None
        while time.monotonic() < deadline:
            done = _computed(store)
            if done is not None and 0 < np.count_nonzero(done) < done.size:
                proc.send_signal(signal.SIGKILL)
                break
            if proc.poll() is not None:
                break
            time.sleep(0.02)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    first = _computed(store)
    n_first = int(np.count_nonzero(first))
    assert 0 < n_first < first.size, first
    before = open_atlas(store).load()
    r = _cli(*GRID, "--output", str(store), "--workers", "0")
    assert r.returncode == 0, r.stderr
    assert (f"{first.size} cells, {n_first} already written, {first.size - n_first} "
            "computed") in r.stderr, r.stderr
    after = open_atlas(store).load()
    comp = after["computed"].values
    assert np.array_equal(comp == 1, first == 1) and np.all(comp[first == 0] == 2)
    for v in (*VARIABLES, "region"):
        kept = first == 1
        assert np.array_equal(after[v].values[kept], before[v].values[kept], equal_nan=True)
    fresh = tmp_path / "u.zarr"
    r = _cli(*GRID, "--output", str(fresh), "--workers", "0")
    assert r.returncode == 0, r.stderr
    whole = open_atlas(fresh).load()
    for v in (*VARIABLES, "region"):
        assert np.array_equal(after[v].values, whole[v].values, equal_nan=True), v
    assert after.attrs["runs"] == 2 and json.loads(after.attrs["atlas"]) == json.loads(
        whole.attrs["atlas"])
    # a third start has nothing to do
    r = _cli(*GRID, "--output", str(store), "--workers", "0")
    assert r.returncode == 0 and "0 computed" in r.stderr, r.stderr


def _wait_for(path: pathlib.Path, proc: subprocess.Popen, seconds: float = 60) -> None:
    deadline = time.monotonic() + seconds
    while not path.exists():
        if proc.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError(f"{proc.args[:2]} did not start")
        time.sleep(0.1)


@pytest.mark.slow
def test_scheduler_and_worker_processes(tmp_path):
    """A Dask scheduler and a worker started from the venv as separate processes on
    127.0.0.1; the atlas through --scheduler equals the cells computed in this process (every
    variable bit for bit), and the LocalCluster (two workers) gives the same."""
    dask = str(BIN / "dask")
    sched_file = tmp_path / "scheduler.json"
    env = dict(os.environ, DASK_DISTRIBUTED__WORKER__DAEMON="False")
    procs = []
    try:
        procs.append(subprocess.Popen(
            [dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
             "--scheduler-file", str(sched_file)], cwd=tmp_path, env=env,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        _wait_for(sched_file, procs[0])
        address = json.loads(sched_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        procs.append(subprocess.Popen(
            [dask, "worker", address, "--host", "127.0.0.1", "--nthreads", "1",
             "--nworkers", "1", "--no-dashboard", "--no-nanny"], cwd=tmp_path, env=env,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        store = tmp_path / "remote.zarr"
        r = _cli("--x", "P=9:12:2", "--y", "D=2.5:3.5:2", "--output", str(store),
                 "--scheduler", address)
        assert r.returncode == 0, r.stderr
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
    remote = open_atlas(store).load()
    spec = _spec(Axis("P", 9.0, 12.0, 2), Axis("D", 2.5, 3.5, 2))
    for i in range(2):
        for j in range(2):
            _, _, cell = compute_cell(spec, i, j)
            for v in (*VARIABLES, "region"):
                assert np.array_equal(remote[v].values[i, j], cell[v], equal_nan=True), v
    local = tmp_path / "local.zarr"
    r = _cli("--x", "P=9:12:2", "--y", "D=2.5:3.5:2", "--output", str(local), "--workers",
             "2")
    assert r.returncode == 0, r.stderr
    lc = open_atlas(local).load()
    for v in (*VARIABLES, "region"):
        assert np.array_equal(lc[v].values, remote[v].values, equal_nan=True), v


def test_png(tmp_path):
    """--png draws the maps of a finished store (a PNG file)."""
    store = tmp_path / "p.zarr"
    png = tmp_path / "p.png"
    r = _cli("--x", "P=10:10:1", "--y", "D=3:3:1", "--output", str(store), "--workers", "0",
             "--png", str(png))
    assert r.returncode == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_other_commands_do_not_import_dask():
    """The atlas's engines are imported only by the atlas command: ``analyze`` starts without
    dask, distributed, xarray or zarr."""
    code = ("import sys, contextlib, io\n"
            "from derive.cli import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    main(['analyze', '--json'])\n"
            "print(sorted(m for m in ('dask', 'distributed', 'xarray', 'zarr') "
            "if m in sys.modules))\n")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]", r.stdout
