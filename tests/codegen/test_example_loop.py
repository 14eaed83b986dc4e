"""The hand-written example 1 kHz control loop (examples/control_loop.c on generated/paper/,
its control fast path paper_control.h, and generated/runtime/ with its delay lines): it
builds with the strict flags and runs clean under ASan + UBSan; its sway matches an
independent simulation of the DDE (the method of steps of derive.numeric.simulate on the
paper's derived right-hand side); its limit cycle above tau_c has the simulation's amplitude;
its monitor judges the delay the loop runs (whole ticks), and the verdict of its last line
matches whether the loop's own sway decays.

Each defect of issue 11 about the old example has a test here that fails on it: the monitor
judged the requested delay, not the ticks run (test_the_verdict_matches_the_sway_...); its
ring buffers were 48 KiB whatever the delay (test_the_delay_lines_are_sized_...); the delay
could not change at run time (test_the_delay_changes_at_run_time); printf ran inside the tick
(test_the_tick_does_no_io); 2 * lag overflowed for huge tau and atof took anything
(test_bad_arguments_are_one_line_and_exit_2)."""

from __future__ import annotations

import re
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from codegen_helpers import GENERATED, HAVE_CC, ROOT, compile_c

from derive.backends.build import SANITIZE_FLAGS, STRICT_FLAGS, compiler
from derive.parameters import POINT_M

pytestmark = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")

EXAMPLE = ROOT / "examples" / "control_loop.c"
SOURCES = [EXAMPLE, GENERATED / "paper" / "paper.c", GENERATED / "paper" / "paper_control.c",
           GENERATED / "runtime" / "hb_runtime.c", GENERATED / "runtime" / "hb_delay.c"]
INCLUDES = [GENERATED / "paper", GENERATED / "runtime"]
TICK = 1e-3
#: max |phi_loop - phi_simulated| over 5 s at tau = 0.1 s, relative to max |phi| (the 1 kHz
#: sampling with a zero-order hold of Q is the only difference): the old test's 1 %
#: (measured 0.69 %)
SWAY_RTOL = 0.01
#: limit-cycle amplitude at tau = 0.125 s, loop vs simulation: the old test's 5 % (measured
#: 1.7 %)
AMPLITUDE_RTOL = 0.05
MONITOR = re.compile(r"^# monitor t=(\S+) P=(\S+) D=(\S+) tau=(\S+) (?:ticks=(\d+) "
                     r"unstable_roots=(\d+) margin=(\S+) (stable|unstable)|status=(\d+) .*)$",
                     re.M)
VERDICT = re.compile(r"^(stable|unstable) margin=(\S+) s tau=(\S+) s ticks=(\d+)$")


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


@pytest.fixture(scope="module")
def sanitized(builds):
    exe, res = builds["sanitized"]
    assert res.returncode == 0 and res.stderr == "", f"{' '.join(res.args)}\n{res.stderr}"
    return exe


def run(exe, *args) -> tuple[np.ndarray, list[tuple], tuple]:  # noqa: ANN001 - a path
    """The sway (t, phi, dphi, Q), the monitor lines and the last line's verdict."""
    res = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                         check=False, timeout=120)
    assert res.returncode == 0, res.stdout[-500:] + res.stderr
    lines = res.stdout.splitlines()
    last = VERDICT.match(lines[-1])
    assert last is not None, lines[-3:]
    data = np.loadtxt(lines[:-1], comments="#")
    return data, MONITOR.findall(res.stdout), last.groups()


def simulated(tau: float, duration: float, amplitude: float = 0.01):  # noqa: ANN201
    from derive.numeric.rhs import model_functions
    from derive.numeric.simulate import SimulationOptions, simulate

    return simulate(model_functions("paper"), tau,
                    SimulationOptions(steps_per_delay=100, duration=duration,
                                      initial_amplitude=amplitude, initial_omega=3.0))


def python_tau_c(P: float, D: float) -> float:
    from derive.analysis import analyze

    return analyze(POINT_M.replace(P=P, D=D), 10.0, model="paper").tau_c


def spectral_unstable(P: float, D: float, tau: float) -> int:
    from derive.numeric.linear import unstable_root_count
    from derive.numeric.rhs import model_functions

    return unstable_root_count(model_functions("paper", POINT_M.replace(P=P, D=D)), tau)


def sway(data: np.ndarray, t0: float, t1: float) -> float:
    t, phi = data[:, 0], data[:, 1]
    return float(np.max(np.abs(phi[(t >= t0) & (t < t1)])))


def test_builds_with_the_strict_flags_and_runs_clean_under_the_sanitizers(builds, sanitized):
    for kind, (_, res) in builds.items():
        assert res.returncode == 0 and res.stderr == "", f"{kind}: {' '.join(res.args)}\n" \
                                                         f"{res.stderr}"
    res = subprocess.run([str(sanitized), "0.1", "2", "0.01", "3", "0.125", "14", "1"],
                         capture_output=True, text=True, check=False, timeout=120)
    assert res.returncode == 0 and "runtime error" not in res.stderr \
        and "Sanitizer" not in res.stderr, res.stderr[:4000]


def test_stable_sway_matches_the_simulated_model(example):
    data, monitors, (verdict, margin, tau, ticks) = run(example, 0.1, 5, 0.01, 3.0)
    traj = simulated(0.1, 5.0)
    ref = np.interp(data[:, 0], traj.t, traj.phi)
    assert data[-1, 0] == pytest.approx(5.0)
    err = np.max(np.abs(data[:, 1] - ref)) / np.max(np.abs(ref))
    assert err < SWAY_RTOL, err
    assert sway(data, 4.0, 5.1) < 0.5 * 0.01  # decays: below tau_c
    ((_, p, d, mtau, mticks, unstable, mmargin, mverdict, _),) = monitors
    assert (float(p), float(d), float(mtau), int(mticks)) == (10.0, 3.0, 0.1, 100)
    want = python_tau_c(10.0, 3.0)
    assert float(mmargin) == pytest.approx(want - 0.1, abs=6e-10)  # printed with 9 decimals
    assert (verdict, float(margin), float(tau), int(ticks)) == (mverdict, float(mmargin),
                                                                0.1, 100)
    assert verdict == "stable" and int(unstable) == 0 == spectral_unstable(10.0, 3.0, 0.1)


def test_above_tau_c_the_verdict_is_unstable_and_the_cycle_has_the_models_amplitude(example):
    tau = 0.125
    data, _, (verdict, margin, _, ticks) = run(example, tau, 20, 0.01, 3.0)
    assert verdict == "unstable" and int(ticks) == 125
    assert float(margin) == pytest.approx(python_tau_c(10.0, 3.0) - tau, abs=6e-10)
    assert spectral_unstable(10.0, 3.0, tau) == 2
    traj = simulated(tau, 20.0)
    amp_loop = sway(data, 15.0, 20.1)
    amp_model = np.max(np.abs(traj.phi[traj.t > 15.0]))
    assert amp_loop == pytest.approx(amp_model, rel=AMPLITUDE_RTOL)
    assert amp_loop > 2 * 0.01  # grew from the initial amplitude onto the cycle


@pytest.mark.parametrize("requested", [0.1124, 0.1125, 0.1127])
def test_the_verdict_matches_the_sway_at_the_delay_the_loop_runs(example, requested):
    """Just below and just above tau_c = 0.112786 s: 0.1124 s runs 112 ticks (0.112 s,
    stable), 0.1125 and 0.1127 s, below tau_c as requested, run lround(tau/tick) = 113 ticks
    = 0.113 s, above it.  The loop's own sway from a small initial amplitude (1e-3 rad, well
    below the limit cycle's) decays over 120 s exactly when the last line says stable, and
    the margin is tau_c - 0.112 or tau_c - 0.113.  (The old monitor said stable at 0.1125
    and 0.1127 s.)"""
    data, _, (verdict, margin, tau, ticks) = run(example, requested, 120, 0.001, 3.0)
    lag = round(requested / TICK + 1e-9)  # C's lround: halves away from zero (0.1125 -> 113)
    assert int(ticks) == lag and float(tau) == pytest.approx(lag * TICK, abs=1e-12)
    tau_c = python_tau_c(10.0, 3.0)
    assert float(margin) == pytest.approx(tau_c - lag * TICK, abs=6e-10)
    early, late = sway(data, 5.0, 15.0), sway(data, 105.0, 115.0)
    decays = late < 0.8 * early
    grows = late > 1.25 * early
    assert decays or grows, (early, late)  # a clear outcome either way
    assert verdict == ("stable" if decays else "unstable"), (requested, verdict, early, late)
    assert (verdict == "stable") == (spectral_unstable(10.0, 3.0, lag * TICK) == 0)
    assert (verdict == "stable") == (requested < 0.1125)


def test_the_delay_changes_at_run_time(example):
    """tau = 0.1 s, then 0.125 s from half time on: the monitor judges both, the sway decays in
    the first half and grows in the second, and the last line is the second verdict."""
    data, monitors, (verdict, margin, tau, ticks) = run(example, 0.1, 40, 0.001, 3.0, 0.125)
    assert [(float(m[3]), int(m[4]), m[7]) for m in monitors] == [(0.1, 100, "stable"),
                                                                  (0.125, 125, "unstable")]
    assert (verdict, float(tau), int(ticks)) == ("unstable", 0.125, 125)
    assert float(margin) == pytest.approx(python_tau_c(10.0, 3.0) - 0.125, abs=6e-10)
    assert sway(data, 15.0, 20.0) < 0.5 * sway(data, 0.0, 5.0)  # decays at 100 ticks
    assert sway(data, 35.0, 40.1) > 3.0 * sway(data, 15.0, 20.0)  # grows at 125 ticks


def test_the_monitor_follows_gain_changes(example):
    _, monitors, (verdict, margin, _, _) = run(example, 0.1, 2, 0.01, 3.0, 0.1, 14.0, 1.0)
    assert len(monitors) == 2
    for _, p, d, tau, _, unstable, mmargin, mverdict, _ in monitors:
        want = python_tau_c(float(p), float(d))
        assert float(mmargin) == pytest.approx(want - float(tau), abs=6e-10), (p, d)
        count = spectral_unstable(float(p), float(d), float(tau))
        assert int(unstable) == count and mverdict == ("unstable" if count else "stable")
    assert [m[7] for m in monitors] == ["stable", "unstable"]
    assert verdict == "unstable" and float(margin) == float(monitors[1][6])


def test_the_verdict_is_unstable_without_a_margin_for_gains_unstable_at_zero_delay(example):
    _, monitors, (verdict, margin, _, _) = run(example, 0.1, 2, 0.01, 3.0, 0.1, 2.0, 3.0)
    assert spectral_unstable(2.0, 3.0, 0.1) > 0
    assert monitors[1][7] == "unstable" and (verdict, margin) == ("unstable", "none")


def _bss_and_data(tmp_path, max_lag: int) -> int:
    obj = tmp_path / f"loop_{max_lag}.o"
    cmd = [compiler(), *STRICT_FLAGS, f"-DMAX_LAG={max_lag}", "-c", str(EXAMPLE),
           *(f"-I{d}" for d in INCLUDES), "-o", str(obj)]
    subprocess.run(cmd, check=True, capture_output=True)
    size = shutil.which("size")
    out = subprocess.run([size, "-A", str(obj)], capture_output=True, text=True,
                         check=True).stdout
    return sum(int(n) for name, n in re.findall(r"^(\.bss|\.data)\S*\s+(\d+)", out, re.M))


@pytest.mark.skipif(shutil.which("size") is None, reason="binutils' size not installed")
def test_the_delay_lines_are_sized_from_the_configured_maximum_delay(tmp_path):
    """Three delay lines of 2 MAX_LAG + 1 doubles: 0.1125 s needs 2 * 113 + 1 = 227 samples
    each (the old rings took 3 * 2048 doubles = 48 KiB whatever the delay); the static
    memory grows by exactly 3 * 8 bytes per sample, and beside the lines it is the monitor's
    crossing buffer (256 crossings)."""
    small, large = _bss_and_data(tmp_path, 113), _bss_and_data(tmp_path, 226)
    assert large - small == 3 * 8 * 2 * (226 - 113)
    assert small < 3 * 8 * 227 + 256 * 32 + 256, small


def test_a_delay_above_the_configured_maximum_is_refused(tmp_path):
    exe = tmp_path / "loop_113"
    res = compile_c(SOURCES, INCLUDES, exe, extra=["-DMAX_LAG=113"])
    assert res.returncode == 0, res.stderr
    _, _, (verdict, _, tau, _) = run(exe, 0.1125, 1)
    assert verdict == "unstable" and float(tau) == 0.113
    res = subprocess.run([str(exe), "0.1136"], capture_output=True, text=True, check=False)
    assert res.returncode == 2 and res.stdout == "" and len(res.stderr.splitlines()) == 1
    assert "0.113" in res.stderr, res.stderr


def test_the_tick_does_no_io(tmp_path):
    """The controller's tick is a function of its own whose only calls are the library's
    control fast path and delay lines: no printf, puts, fwrite ... inside the 1 ms tick."""
    obj = tmp_path / "loop_sections.o"
    cmd = [compiler(), *STRICT_FLAGS, "-O0", "-ffunction-sections", "-c", str(EXAMPLE),
           *(f"-I{d}" for d in INCLUDES), "-o", str(obj)]
    subprocess.run(cmd, check=True, capture_output=True)
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.skip("binutils' readelf not installed")
    out = subprocess.run([readelf, "-rW", str(obj)], capture_output=True, text=True,
                         check=True).stdout
    sections = re.split(r"^Relocation section '", out, flags=re.M)
    (tick,) = [s for s in sections if s.startswith(".rela.text.controller_tick'")]
    called = set(re.findall(r"R_X86_64_PLT32\s+[0-9a-f]+\s+(\S+?)\s", tick)) or \
        set(re.findall(r"\s([A-Za-z_][A-Za-z0-9_.]*)\s*[-+]\s*[0-9a-f]+\s*$", tick, re.M))
    assert called, tick
    assert called <= {"paper_controller_foot_moment", "paper_controller_torque",
                      "hb_delay_push", "hb_delay_read"}, called


@pytest.mark.parametrize("args", [
    ["0.1abc"], ["abc"], [""], ["nan"], ["inf"], ["-0.1"], ["0"], ["1e300"], ["9.3e15"],
    ["1e-400"], ["0.0004"], ["0.26"], ["0.1", "1e300"], ["0.1", "0"], ["0.1", "5", "2"],
    ["0.1", "5", "0.01", "3", "1e300"], ["0.1", "5", "0.01", "3", "0.1", "1e400", "1"],
    ["0.1", "5", "0.01", "3", "0.1", "14"], [],
])
def test_bad_arguments_are_one_line_and_exit_2(sanitized, args):
    """strtod with range checks: trailing characters, non-numbers, NaN/Inf, out of range
    (tau <= 0, above MAX_TAU, below half a tick, huge: 2 * lround(1e300/tick) overflowed),
    ERANGE; one line on stderr, nothing on stdout, exit 2, no sanitizer report."""
    res = subprocess.run([str(sanitized), *args], capture_output=True, text=True, check=False,
                         timeout=60)
    assert res.returncode == 2 and res.stdout == "", (args, res.returncode, res.stdout[:300])
    assert len(res.stderr.splitlines()) == 1 and "runtime error" not in res.stderr, res.stderr
