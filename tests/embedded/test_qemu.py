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
pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(bool(MISSING), reason=f"not installed: {' '.join(MISSING)} "
                                 "(Debian packages; .ci/run installs them)")]


TESTED = ["m4f", "m7"]


@pytest.fixture(scope="module")
def build(tmp_path_factory):
    out = tmp_path_factory.mktemp("embedded")
    E.build_libraries(out, targets=TESTED)
    return out


@pytest.fixture(scope="module")
def runs(build) -> dict:
    # the two targets of the issue (m4f-double, the double library on the M4F, is the
    # benchmark's comparison)
    return {(r.target.name, r.model): r
            for r in E.run_all(build, E.models(), TESTED, make=False)}


def test_make_embedded_builds_every_model_for_every_target_with_stack_usage(build):
    for target in TESTED:
        for model in E.models():
            folder = build / target / model
            assert (folder / f"lib{model}.a").is_file(), folder
            lib = E.built_library(E.TARGETS[target], model, build)
            assert lib.real == ("float" if target == "m4f" and lib.prefix.endswith("_float")
                                else "double"), (target, lib)
            su = (folder / f"{lib.sources[0].stem}.su").read_text()
            assert re.search(rf":{lib.prefix}_hopf_point\t\d+\tstatic$", su, re.M), su[:300]
        assert list((build / target / "runtime").glob("hb_runtime*.su"))


@pytest.mark.parametrize("target", TESTED)
def test_the_objects_are_for_the_target(build, target):
    readelf = shutil.which("arm-none-eabi-readelf") or shutil.which("readelf")
    if readelf is None:
        pytest.skip("no readelf")
    (obj,) = [o for o in (build / target / "paper").glob("paper*.o") if "control" not in o.name]
    out = subprocess.run([readelf, "-A", str(obj)],
                         capture_output=True, text=True, check=True).stdout
    fpu = {"m4f": "Tag_FP_arch: VFPv4-D16", "m4f-double": "Tag_FP_arch: VFPv4-D16",
           "m7": "Tag_FP_arch: FPv5/FP-D16 for ARMv8"}[target]
    assert "Tag_CPU_arch: v7E-M" in out and fpu in out, out
    assert "Tag_ABI_VFP_args: VFP registers" in out, out  # hard float ABI
    assert ("Tag_ABI_HardFP_use: SP only" in out) == target.startswith("m4f"), out


@pytest.mark.parametrize("target", TESTED)
@pytest.mark.parametrize("model", E.models())
def test_the_emulated_library_gives_the_host_results(runs, target, model):
    r = runs[target, model]
    c = r.comparison
    assert not c.mismatches, "\n".join(c.mismatches[:20])
    # every public function was called on every case, and the cases reach failures too
    assert c.calls >= 30 * 30, c.calls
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


def _float_libraries(build) -> list:
    libs = [E.built_library(E.TARGETS["m4f"], m, build) for m in E.models()]
    return [lib for lib in libs if lib.real == "float"]


def test_the_float_libraries_reference_no_double_routine(build):
    """The Cortex-M4F float libraries (the model's, its control fast path and the runtime
    built with -DHB_FLOAT=1, all compiled with -Wdouble-promotion -Werror by make embedded)
    call no software double routine (__aeabi_d*, __aeabi_[fl]2d, __aeabi_d2[fl])."""
    libs = _float_libraries(build)
    if not libs:
        pytest.skip("no float library in generated/ (<model>_float.c)")
    nm = shutil.which("arm-none-eabi-nm")
    for lib in libs:
        a = build / "m4f" / lib.model / f"lib{lib.model}.a"
        out = subprocess.run([nm, "-u", str(a)], capture_output=True, text=True,
                             check=True).stdout
        doubles = sorted(set(re.findall(r"\b(__aeabi_\w*d\w*)\b", out)) -
                         {"__aeabi_memcpy", "__aeabi_memmove", "__aeabi_idiv",
                          "__aeabi_idivmod", "__aeabi_uidiv", "__aeabi_uidivmod",
                          "__aeabi_ldivmod", "__aeabi_uldivmod", "__aeabi_memclr",
                          "__aeabi_memset", "__aeabi_memcpy4", "__aeabi_memcpy8"})
        assert not doubles, (lib.model, doubles)


def test_a_double_routine_would_be_seen(tmp_path):
    """The check above can fail: double arithmetic built for the M4F calls __aeabi_dmul."""
    src = tmp_path / "d.c"
    src.write_text("double twice(double x);\ndouble twice(double x) { return x * x; }\n")
    obj = tmp_path / "d.o"
    subprocess.run([E.ARM_CC, *E.TARGETS["m4f"].arch, "-O2", "-c", str(src), "-o", str(obj)],
                   check=True, capture_output=True)
    out = subprocess.run([shutil.which("arm-none-eabi-nm"), "-u", str(obj)],
                         capture_output=True, text=True, check=True).stdout
    assert "__aeabi_dmul" in out, out


def test_the_control_tick_takes_at_most_400_instructions_on_the_m4f_in_float(runs, build):
    """Issue 11 item 2: the per-tick call of the control fast path (foot moment and torque)
    <= 400 instructions on the Cortex-M4F in float, worst case of the reference vectors."""
    if not _float_libraries(build):
        pytest.skip("no float library in generated/ (<model>_float.c)")
    for model in E.models():
        m = runs["m4f", model].measured
        if "control_tick" not in m:
            continue
        assert m["control_tick"][0] <= 400, (model, m["control_tick"])


#: a fresh measurement may exceed the header's figure by this fraction plus HEADER_SLACK
#: instructions: the image reads QEMU's instruction count from the boards' 25 MHz timer (0.8
#: instructions a tick) and calibrates it on a loop, so one call's count is exact only to a few
#: instructions; the vectors of this test are the first 24 of the benchmark's 100 (the same
#: seeded generator; the edge cases' delays do not depend on the number of random cases, and
#: the last two of the 24, made invalid and zero-state, take early exits) and -icount is
#: deterministic, so the same code never measures more
HEADER_MARGIN = 0.01
HEADER_SLACK = 16
#: painted stack: the same code and inputs write the same stack; 8 bytes for the paint's
#: granularity
STACK_SLACK = 8
_COST_ROW = re.compile(r"^ \*   (\w+) +([\d,]+) +([\d,]+)$", re.M)


@pytest.mark.parametrize("target", TESTED)
def test_header_worst_cases_bound_a_fresh_measurement(runs, target):
    """Every model's generated header (float on the M4F, double on the M7) states the
    benchmark's worst-case instructions and stack of each public function
    (derive/codegen/embedded_costs.py); this test's own measurement on its vectors stays
    within them (HEADER_MARGIN, HEADER_SLACK, STACK_SLACK), and every function measured has
    its figure.  A change of the code that costs more fails here until the benchmark is run
    again (python -m derive.bench.bench_embedded --write-costs; make derive)."""
    for model in E.models():
        r = runs[target, model]
        header = (E.ROOT / "generated" / model / f"{r.library.prefix}.h").read_text()
        figures = {name: (int(i.replace(",", "")), int(s.replace(",", "")))
                   for name, i, s in _COST_ROW.findall(header)}
        assert figures, f"{model}: no cost table in {r.library.prefix}.h"
        for name, (insns, stack, _) in r.measured.items():
            full = f"{r.library.prefix}_{name}"
            if name.startswith("controller_") or name == "control_tick":
                continue  # in the control fast path's header
            assert full in figures, (model, full)
            h_insns, h_stack = figures[full]
            assert insns <= h_insns * (1 + HEADER_MARGIN) + HEADER_SLACK, \
                (target, full, insns, h_insns)
            assert stack <= h_stack + STACK_SLACK, (target, full, stack, h_stack)
