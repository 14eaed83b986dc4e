"""The cross-built libraries on emulated Cortex-M (issue 11 item 5): ``make embedded`` builds
every model's library for both targets with -fstack-usage, the QEMU image of every target and
model runs the reference vectors (semihosting) and gives the host build's statuses and
outputs, and the image's instruction counter counts instructions.  Skipped, saying which
Debian packages are missing, where arm-none-eabi-gcc or qemu-system-arm is not installed
(.ci/run installs them)."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest

from derive.bench import embedded as E

MISSING = E.missing_tools()
pytestmark = pytest.mark.skipif(bool(MISSING), reason=f"not installed: {' '.join(MISSING)} "
                                "(Debian packages; .ci/run installs them)")


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    out = tmp_path_factory.mktemp("embedded")
    E.build_libraries(out)
    return out


@pytest.fixture(scope="module")
def runs(build) -> dict:
    return {(r.target.name, r.model): r
            for r in E.run_all(build, E.models(), list(E.TARGETS), make=False)}


def test_make_embedded_builds_every_model_for_every_target_with_stack_usage(build):
    for target in E.TARGETS:
        for model in E.models():
            folder = build / target / model
            assert (folder / f"lib{model}.a").is_file(), folder
            su = (folder / f"{model}.su").read_text()
            assert re.search(rf":{model}_hopf_point\t\d+\tstatic$", su, re.M), su[:300]
        assert (build / target / "runtime" / "hb_runtime.su").is_file()


@pytest.mark.parametrize("target", list(E.TARGETS))
def test_the_objects_are_for_the_target(build, target):
    readelf = shutil.which("arm-none-eabi-readelf") or shutil.which("readelf")
    if readelf is None:
        pytest.skip("no readelf")
    out = subprocess.run([readelf, "-A", str(build / target / "paper" / "paper.o")],
                         capture_output=True, text=True, check=True).stdout
    fpu = {"m4f": "Tag_FP_arch: VFPv4-D16", "m7": "Tag_FP_arch: FPv5/FP-D16 for ARMv8"}[target]
    assert "Tag_CPU_arch: v7E-M" in out and fpu in out, out
    assert "Tag_ABI_VFP_args: VFP registers" in out, out  # hard float ABI
    assert ("Tag_ABI_HardFP_use: SP only" in out) == (target == "m4f"), out


@pytest.mark.parametrize("target", list(E.TARGETS))
@pytest.mark.parametrize("model", E.models())
def test_the_emulated_library_gives_the_host_results(runs, target, model):
    r = runs[target, model]
    c = r.comparison
    assert not c.mismatches, "\n".join(c.mismatches[:20])
    # every public function was called on every case, and the cases reach failures too
    assert c.calls >= 24 * 30, c.calls
    assert set(c.statuses) >= {0, 1, 2, 5}, c.statuses


def test_the_comparison_can_fail():
    """An output off by 1.5e-11 (65536 ulps), a changed status or an unfinished run is a
    mismatch."""
    host = "rhs 0 0 3ff0000000000000\nhopf_point 1 0 3ff0000000000000\ndone 2\n"
    assert not E.compare(host, host, "double", 1e-13).mismatches
    bad = host.replace("rhs 0 0 3ff0000000000000", "rhs 0 0 3ff0000000010000")
    assert E.compare(host, bad, "double", 1e-13).mismatches
    bad = host.replace("hopf_point 1 0 3ff0000000000000", "hopf_point 1 5")
    assert E.compare(host, bad, "double", 1e-13).mismatches
    assert E.compare(host, host.replace("done 2\n", ""), "double", 1e-13).mismatches


def test_the_instruction_counter_counts_instructions(runs):
    """Every measured function has a count, the cheapest closed forms tens of instructions and
    the crossing walk thousands; the stack painting sees the runtime's big frames."""
    m = runs["m7", "paper"].measured
    assert set(m) >= {"control_torque", "hopf_point", "crossings", "unstable_root_count"}
    assert 10 < m["foot_moment"][0] < 1000, m["foot_moment"]
    assert m["hopf_point"][0] > 10 * m["control_torque"][0], m
    static = runs["m7", "paper"].static_stack
    # painted (everything, libm too) >= static (own frames only) for the root solving
    assert static["unstable_root_count"] is not None
    assert m["unstable_root_count"][1] >= static["unstable_root_count"] > 1000, \
        (m["unstable_root_count"], static["unstable_root_count"])
