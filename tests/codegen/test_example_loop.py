"""The hand-written example 1 kHz control loop (examples/control_loop.c on generated/paper/ and
generated/runtime/): it builds with the strict flags and runs clean under ASan + UBSan; its
sway matches an independent simulation of the DDE (the method of steps of
derive.numeric.simulate on the paper's derived right-hand side); its limit cycle above tau_c has
the simulation's amplitude; its stability monitor reports tau_c of the python backend, the
margin tau_c - tau and the verdict of the spectral root count."""

from __future__ import annotations

import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from codegen_helpers import GENERATED, HAVE_CC, ROOT, compile_c

from derive.backends.build import SANITIZE_FLAGS, STRICT_FLAGS
from derive.parameters import POINT_M

pytestmark = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")

SOURCES = [ROOT / "examples" / "control_loop.c", GENERATED / "paper" / "paper.c",
           GENERATED / "runtime" / "hb_runtime.c"]
INCLUDES = [GENERATED / "paper", GENERATED / "runtime"]
#: max |phi_loop - phi_simulated| over 5 s at tau = 0.1 s, relative to max |phi| (the 1 kHz
#: sampling with a zero-order hold of Q is the only difference): the old test's 1 %
#: (measured 0.69 %)
SWAY_RTOL = 0.01
#: limit-cycle amplitude at tau = 0.125 s, loop vs simulation: the old test's 5 % (measured
#: 1.7 %)
AMPLITUDE_RTOL = 0.05
MARGIN = re.compile(r"^# margin t=(\S+) P=(\S+) D=(\S+) tau=(\S+) (?:(?:tau_c=(\S+) margin=(\S+) "
                    r"|no tau_c below 10 s )(stable|UNSTABLE)|status=(\d+) \((.*)\))$", re.M)


@pytest.fixture(scope="module")
def builds(tmp_path_factory) -> dict:
    tmp = tmp_path_factory.mktemp("example")
    flags = {"strict": list(STRICT_FLAGS), "sanitized": [*STRICT_FLAGS, "-g", *SANITIZE_FLAGS]}
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(zip(flags, pool.map(
            lambda kv: compile_c(SOURCES, INCLUDES, tmp / kv[0], flags=kv[1]), flags.items()),
            strict=True))
    return {k: (tmp / k, r) for k, r in results.items()}


@pytest.fixture(scope="module")
def example(builds):
    exe, res = builds["strict"]
    assert res.returncode == 0 and res.stderr == "", f"{' '.join(res.args)}\n{res.stderr}"
    return exe


def run(exe, *args) -> tuple[np.ndarray, list[tuple]]:  # noqa: ANN001 - a path
    res = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                         check=False, timeout=120)
    assert res.returncode == 0, res.stdout[-500:] + res.stderr
    data = np.loadtxt(res.stdout.splitlines(), comments="#")
    return data, MARGIN.findall(res.stdout)


def simulated(tau: float, duration: float):  # noqa: ANN201 - a Trajectory
    from derive.numeric.rhs import model_functions
    from derive.numeric.simulate import SimulationOptions, simulate

    return simulate(model_functions("paper"), tau,
                    SimulationOptions(steps_per_delay=100, duration=duration,
                                      initial_amplitude=0.01, initial_omega=3.0))


def python_tau_c(P: float, D: float) -> float:
    from derive.analysis import analyze

    return analyze(POINT_M.replace(P=P, D=D), 10.0, model="paper").tau_c


def spectral_unstable(P: float, D: float, tau: float) -> int:
    from derive.numeric.linear import unstable_root_count
    from derive.numeric.rhs import model_functions

    return unstable_root_count(model_functions("paper", POINT_M.replace(P=P, D=D)), tau)


def test_builds_with_the_strict_flags_and_runs_clean_under_the_sanitizers(builds):
    for kind, (_, res) in builds.items():
        assert res.returncode == 0 and res.stderr == "", f"{kind}: {' '.join(res.args)}\n" \
                                                         f"{res.stderr}"
    exe, _ = builds["sanitized"]
    res = subprocess.run([str(exe), "0.1", "2", "0.01", "3", "14", "1"], capture_output=True,
                         text=True, check=False, timeout=120)
    assert res.returncode == 0 and "runtime error" not in res.stderr \
        and "Sanitizer" not in res.stderr, res.stderr[:4000]


def test_stable_sway_matches_the_simulated_model(example):
    data, margins = run(example, 0.1, 5, 0.01, 3.0)
    traj = simulated(0.1, 5.0)
    ref = np.interp(data[:, 0], traj.t, traj.phi)
    assert data[-1, 0] == pytest.approx(5.0)
    err = np.max(np.abs(data[:, 1] - ref)) / np.max(np.abs(ref))
    assert err < SWAY_RTOL, err
    assert np.max(np.abs(data[data[:, 0] > 4.0, 1])) < 0.5 * 0.01  # decays: below tau_c
    ((_, p, d, tau, tau_c, margin, verdict, _, _),) = margins
    assert (float(p), float(d), float(tau)) == (10.0, 3.0, 0.1)
    want = python_tau_c(10.0, 3.0)
    assert float(tau_c) == pytest.approx(want, abs=6e-10)  # printed with 9 decimals
    assert float(margin) == pytest.approx(want - 0.1, abs=6e-10)
    assert verdict == "stable" and spectral_unstable(10.0, 3.0, 0.1) == 0


def test_above_tau_c_the_monitor_says_unstable_and_the_cycle_has_the_models_amplitude(example):
    tau = 0.125
    data, margins = run(example, tau, 20, 0.01, 3.0)
    ((_, _, _, _, tau_c, margin, verdict, _, _),) = margins
    assert float(tau_c) < tau and float(margin) < 0
    assert verdict == "UNSTABLE" and spectral_unstable(10.0, 3.0, tau) == 2
    traj = simulated(tau, 20.0)
    amp_loop = np.max(np.abs(data[data[:, 0] > 15.0, 1]))
    amp_model = np.max(np.abs(traj.phi[traj.t > 15.0]))
    assert amp_loop == pytest.approx(amp_model, rel=AMPLITUDE_RTOL)
    assert amp_loop > 2 * 0.01  # grew from the initial amplitude onto the cycle


def test_the_monitor_follows_gain_changes(example):
    _, margins = run(example, 0.1, 2, 0.01, 3.0, 14.0, 1.0)
    assert len(margins) == 2
    for t, p, d, tau, tau_c, margin, verdict, _, _ in margins:
        want = python_tau_c(float(p), float(d))
        assert float(tau_c) == pytest.approx(want, abs=6e-10), (t, p, d)
        assert float(margin) == pytest.approx(want - float(tau), abs=6e-10)
        unstable = spectral_unstable(float(p), float(d), float(tau))
        assert verdict == ("UNSTABLE" if unstable else "stable"), (p, d, unstable)
    assert [m[6] for m in margins] == ["stable", "UNSTABLE"]


def test_the_monitor_says_unstable_for_gains_unstable_at_zero_delay(example):
    _, margins = run(example, 0.1, 2, 0.01, 3.0, 2.0, 3.0)
    assert spectral_unstable(2.0, 3.0, 0.1) > 0
    assert margins[1][6] == "UNSTABLE", margins[1]


def test_the_monitor_judges_the_delay_the_loop_runs(example):
    """tau = 0.1127 s is below tau_c = 0.112786 s, but the loop runs lround(tau/tick) = 113
    ticks = 0.113 s, above it: the monitor reports that delay, and UNSTABLE (the spectral
    count of the full model's linearisation agrees)."""
    _, margins = run(example, 0.1127, 1, 0.01, 3.0)
    ((_, p, d, tau, tau_c, _, verdict, _, _),) = margins
    assert float(tau) == 0.113 and float(tau_c) < 0.113
    assert spectral_unstable(float(p), float(d), 0.113) == 2
    assert verdict == "UNSTABLE"
