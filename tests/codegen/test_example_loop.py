"""The example 1 kHz control loop: builds with a bare ``cc ... -lm`` (and strict flags, and
under the sanitizers), its simulated sway matches the model (the method-of-steps simulation
of the DDE (3) + (5) in derive.numeric.simulate), and its stability monitor reports
tau_c - tau for the current gains."""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest

from derive.codegen.loader import C_DIR, LIBRARY_SOURCES, SANITIZE_FLAGS, STRICT_FLAGS, compiler
from derive.parameters import POINT_M

pytestmark = pytest.mark.skipif(shutil.which(compiler()) is None, reason="no C compiler")

SOURCES = [str(C_DIR / "example_control_loop.c"), *[str(C_DIR / s) for s in LIBRARY_SOURCES]]


def _build(tmp_path, name, flags):
    exe = tmp_path / name
    res = subprocess.run([compiler(), *flags, "-I", str(C_DIR), *SOURCES, "-o", str(exe), "-lm"],
                         capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stderr
    return exe


@pytest.fixture(scope="module")
def example(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("example")
    _build(tmp, "bare", [])  # a bare cc ... -lm
    return _build(tmp, "strict", list(STRICT_FLAGS))


def run(exe, *args):
    res = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                         check=False, timeout=120)
    assert res.returncode == 0, res.stdout[-500:] + res.stderr
    data = np.loadtxt(res.stdout.splitlines(), comments="#")
    margins = re.findall(r"# margin t=(\S+) P=(\S+) D=(\S+) tau=(\S+) tau_c=(\S+) margin=(\S+)",
                         res.stdout)
    return data, [tuple(float(x) for x in m) for m in margins]


def model(tau, duration):
    from derive.numeric.simulate import SimulationOptions, simulate

    return simulate(POINT_M, tau, SimulationOptions(steps_per_delay=100, duration=duration,
                                                    initial_amplitude=0.01, initial_omega=3.0))


def test_stable_sway_matches_the_model(example):
    data, margins = run(example, 0.1, 5, 0.01, 3.0)
    traj = model(0.1, 5.0)
    ref = np.interp(data[:, 0], traj.t, traj.phi)
    # the only difference is the 1 kHz sampling with zero-order hold of Q
    assert np.max(np.abs(data[:, 1] - ref)) < 0.01 * np.max(np.abs(ref))
    (t, p, d, tau, tau_c, margin), = margins
    assert tau_c == pytest.approx(0.1127864, abs=1e-7)
    assert margin == pytest.approx(tau_c - 0.1, abs=1e-9)


def test_limit_cycle_amplitude_matches_the_model(example):
    tau = 0.125
    data, _ = run(example, tau, 20, 0.01, 3.0)
    traj = model(tau, 20.0)
    last = data[:, 0] > 15.0
    amp_c = np.max(np.abs(data[last, 1]))
    amp_m = np.max(np.abs(traj.phi[traj.t > 15.0]))
    assert amp_c == pytest.approx(amp_m, rel=0.05)


def test_monitor_follows_gain_changes(example, lib):
    _, margins = run(example, 0.1, 2, 0.01, 3.0, 14.0, 1.0)
    assert len(margins) == 2
    for _, p_gain, d_gain, tau, tau_c, margin in margins:
        st, h = lib.hopf_point(POINT_M.replace(P=p_gain, D=d_gain), 10.0)
        assert st == 0
        assert tau_c == pytest.approx(h["tau_c"], abs=1e-9)
        assert margin == pytest.approx(h["tau_c"] - tau, abs=1e-9)
    assert margins[1][5] < 0 < margins[0][5]


def test_example_under_sanitizers(tmp_path):
    exe = _build(tmp_path, "asan", [*STRICT_FLAGS, "-g", *SANITIZE_FLAGS])
    res = subprocess.run([str(exe), "0.1", "2", "0.01", "3", "14", "1"], capture_output=True,
                         text=True, check=False, timeout=120)
    assert res.returncode == 0 and "runtime error" not in res.stderr, res.stderr
