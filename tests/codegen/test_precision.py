"""The float library against the double one, the control fast path, and the edges of the C
(issue 11, items 1, 2 and 4).

(a) Every model's float library (``<name>_float.c``), its control fast path and the runtime
compiled with -DHB_FLOAT=1 build under the strict flags plus -Wdouble-promotion -Werror, and
their objects reference no double routine of libm (only the f variants).  (b) Over 10^4 random
parameter sets the float library's Hopf point (tau_c, omega_c, gamma, Delta), its status and the
unstable-root count agree with the double library's, within tolerances derived from
FLT_EPSILON (below).  (c) The control fast path computes the derivation's Q and M_f, refuses a
NaN input also when compiled with -ffast-math, and the full library refuses to compile with
-ffast-math (the old one silently returned HB_OK with Q = NaN).  (d) hb_status is 4 bytes also
under -fshort-enums (the old enum was 1 byte there, as on arm-none-eabi).  (e) A huge delay
(up to DBL_MAX) gives a correct count or a status, never a false HB_OK.
"""

from __future__ import annotations

import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from codegen_helpers import GENERATED, HAVE_CC, MODELS, compile_c

from derive.backends.build import STRICT_FLAGS, compiler, shared_library
from derive.backends.c import ModelLibrary
from derive.models import load
from derive.parameters import POINT_M

pytestmark = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")

RUNTIME = GENERATED / "runtime"
FLT_EPSILON = float(np.finfo(np.float32).eps)  # 2^-23 = 1.19e-7
#: tau_c and omega_c: the float runtime accepts a crossing once |D| <= 1e-4 (1 + omega^2)
#: (HB_RESIDUAL of the float build, about 840 ulp of the terms of D); for a root of condition
#: about one that is its relative error: 1000 FLT_EPSILON
RTOL_ROOT = 1000 * FLT_EPSILON
#: gamma and Delta, relative to their modulus: the closed forms evaluated at (omega_c, tau_c),
#: whose error propagates (the derivatives of the scaled-time coefficients in tau_c, omega_c are
#: of order ten), plus their own rounding: ten times the root's tolerance
RTOL_COEFF = 10 * RTOL_ROOT
#: random parameter sets of the comparison; the ranges bracket the paper's Table 1 values
N_SETS = 10_000
LOW = np.array([300.0, 500.0, 0.8, 40.0, 200.0, 0.0, 5.0, 1.0, 5.0])
HIGH = np.array([600.0, 900.0, 1.2, 90.0, 800.0, 0.02, 30.0, 10.0, 50.0])
#: HB_PRECISION_LOST: the float runtime's check of its crossing frequencies against the zeros of
#: the delay polynomial inside the unit circle found a change it could not explain (or not
#: recover by bisection): the float build says so instead of returning a later tau_c (the old
#: float library of the degree-12 models did that for 104 and 91 of the 10^4 sets)
PRECISION_LOST = 8
#: the largest fraction of sets a model's float library may give up on (PRECISION_LOST): a
#: requirement on its usefulness, not a measured figure -- a controller designer who must fall
#: back to the double library for more than one parameter set in twenty has no float library
LOST_RATE = 0.05
#: libm routines in double: the float objects must reference none of them
DOUBLE_LIBM = {"sin", "cos", "tan", "tanh", "exp", "log", "sqrt", "fabs", "atan2", "hypot",
               "frexp", "ldexp", "floor", "copysign", "pow", "sincos", "atan", "fmax", "fmin"}
FLOAT_FLAGS = [*STRICT_FLAGS, "-DHB_FLOAT=1", "-Wdouble-promotion", "-Wfloat-equal",
               "-Wconversion"]


#: (compiler, runtime source) whose object passed its checks: the runtime is the same for
#: every model, so the per-model tests below compile it once
_PASSED: set[tuple[str, Path]] = set()


def _libs(name: str) -> tuple[ModelLibrary, ModelLibrary]:
    desc = load(name)
    return (ModelLibrary(desc, shared_library(desc), "double"),
            ModelLibrary(desc, shared_library(desc, precision="float"), "float"))


def _rows(seed: int = 11) -> np.ndarray:
    """N_SETS parameter sets, rounded to float (both libraries see the same numbers)."""
    rng = np.random.default_rng(seed)
    rows = LOW + (HIGH - LOW) * rng.random((N_SETS, 9))
    return rows.astype(np.float32).astype(np.float64)


def _undefined(obj: Path) -> set[str]:
    res = subprocess.run(["nm", "-u", str(obj)], capture_output=True, text=True, check=True)
    return {line.split()[-1] for line in res.stdout.splitlines() if line.strip()}


@pytest.mark.skipif(shutil.which("nm") is None, reason="no nm (binutils)")
@pytest.mark.parametrize("name", MODELS)
def test_float_library_builds_strict_and_calls_no_double_routine(name, tmp_path):
    folder = GENERATED / name
    sources = [folder / f"{name}_float.c", folder / f"{name}_control_float.c",
               RUNTIME / "hb_runtime.c", RUNTIME / "hb_delay.c"]
    for src in sources:
        if ("host", src) in _PASSED:  # the runtime, model-independent, passed for another model
            continue
        obj = tmp_path / f"{src.stem}.o"
        cmd = [compiler(), *FLOAT_FLAGS, f"-I{folder}", f"-I{RUNTIME}", "-c", str(src), "-o",
               str(obj)]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        assert res.returncode == 0 and res.stderr == "", " ".join(cmd) + "\n" + res.stderr
        undefined = _undefined(obj)
        assert not undefined & DOUBLE_LIBM, (src.name, sorted(undefined & DOUBLE_LIBM))
        assert not {s for s in undefined if s.startswith("hb_")}, (src.name, undefined)
        if src.parent == RUNTIME:
            _PASSED.add(("host", src))


def test_both_precisions_link_into_one_program(tmp_path):
    """One program with the double and the float library of a model and both runtimes:
    distinct names (paper_* / paper_float_*, hb_* / hbf_*), one status type."""
    folder = GENERATED / "paper"
    main = tmp_path / "main.c"
    main.write_text(
        '#include "paper.h"\n#include "paper_float.h"\n#include "paper_control_float.h"\n'
        "#include <stdio.h>\n"
        "int main(void)\n{\n"
        "    paper_params p = {471.0, 600.0, 1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0};\n"
        "    paper_float_params q = {471.0f, 600.0f, 1.0f, 60.0f, 500.0f, 0.0083f, 10.0f,\n"
        "                            3.0f, 15.0f};\n"
        "    hb_crossing a;\n    hbf_crossing b;\n"
        "    if (paper_critical_delay(&p, 10.0, &a) != HB_OK) return 1;\n"
        "    if (paper_float_critical_delay(&q, 10.0f, &b) != HB_OK) return 2;\n"
        '    printf("%.17g %.9g\\n", a.tau, (double)b.tau);\n'
        "    return sizeof(hb_status) == 4 ? 0 : 3;\n}\n")
    exe = tmp_path / "both"
    srcs = [folder / "paper.c", folder / "paper_float.c", tmp_path / "rt_float.o",
            RUNTIME / "hb_runtime.c", main]
    res = subprocess.run([compiler(), *STRICT_FLAGS, "-DHB_FLOAT=1", f"-I{RUNTIME}", "-c",
                          str(RUNTIME / "hb_runtime.c"), "-o", str(tmp_path / "rt_float.o")],
                         capture_output=True, text=True, check=False)
    assert res.returncode == 0, res.stderr
    res = compile_c(srcs, [folder, RUNTIME], exe)
    assert res.returncode == 0 and res.stderr == "", res.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=False, timeout=30)
    assert run.returncode == 0, run.stdout + run.stderr
    tau_d, tau_f = map(float, run.stdout.split())
    assert abs(tau_f / tau_d - 1) <= RTOL_ROOT


@pytest.mark.parametrize("name", MODELS)
def test_float_agrees_with_double_on_random_parameter_sets(name):
    """tau_c, omega_c, gamma, Delta and the status of hopf_point over N_SETS sets, and the
    unstable-root count at delays 1 % to 50 % away from tau_c (a count differs only if a
    crossing moves by more than that), float against double."""
    libd, libf = _libs(name)
    rows = _rows()
    sd, hd = libd.hopf_point_batch(rows, 10.0, A=0.1)
    sf, hf = libf.hopf_point_batch(rows, 10.0, A=0.1)
    lost = sf == PRECISION_LOST
    ok = (sd == 0) & (sf == 0)
    assert ok.sum() >= 0.9 * N_SETS, f"{name}: only {ok.sum()} sets with a Hopf point"
    assert (sd[~lost] == sf[~lost]).all(), \
        f"{name}: statuses differ for {(sd[~lost] != sf[~lost]).sum()} sets"
    assert lost.sum() <= LOST_RATE * N_SETS, (name, lost.sum())
    worst = {}
    for f in ("tau_c", "omega_c"):
        err = np.abs(hf[f][ok].astype(np.float64) / hd[f][ok] - 1)
        worst[f] = float(err.max())
        assert worst[f] <= RTOL_ROOT, (name, f, worst[f])
    for part in ("gamma", "delta"):
        size = np.hypot(hd[f"re_{part}"], hd[f"im_{part}"])[ok]
        for f in (f"re_{part}", f"im_{part}"):
            err = np.abs(hf[f][ok].astype(np.float64) - hd[f][ok]) / size
            worst[f] = float(err.max())
            assert worst[f] <= RTOL_COEFF, (name, f, worst[f])
    assert (hf["supercritical"][ok] == hd["supercritical"][ok]).all()
    assert (hf["branch"][ok] == hd["branch"][ok]).all()
    rng = np.random.default_rng(12)
    offset = rng.uniform(0.01, 0.5, N_SETS) * rng.choice([-1.0, 1.0], N_SETS)
    taus = np.where(ok, hd["tau_c"] * (1 + offset), 0.1)
    s1, c1 = libd.unstable_root_counts(rows, taus, A=0.1)
    s2, c2 = libf.unstable_root_counts(rows, taus.astype(np.float32), A=0.1)
    both = ok & (s1 == 0) & (s2 == 0)
    counted = ok & (s2 != PRECISION_LOST)
    assert both.sum() >= 0.9 * ok.sum()
    assert (s1[counted] == s2[counted]).all() and (c1[both] == c2[both]).all(), name
    print(f"{name}: {ok.sum()} sets, {lost.sum()} PRECISION_LOST in float, "
          f"{(ok & (s2 == PRECISION_LOST)).sum()} root counts lost; worst relative differences "
          + ", ".join(f"{k} {v:.2g}" for k, v in worst.items()))


@pytest.mark.parametrize("name", MODELS)
def test_float_never_returns_a_wrong_first_crossing(name):
    """Every float result with HB_OK has the double library's first crossing (tau_c, omega_c
    within RTOL_ROOT) and double's HB_OK; float's HB_NO_CROSSING is double's; every other
    disagreement is HB_PRECISION_LOST, counted, at most LOST_RATE of the sets.  The old float
    library of delays_1_3_3 and delays_2_3_3 returned HB_OK with a later tau_c (or
    HB_NO_CROSSING) for about 1 % of the sets."""
    libd, libf = _libs(name)
    rows = _rows()
    sd, hd = libd.hopf_point_batch(rows, 10.0, A=0.1)
    sf, hf = libf.hopf_point_batch(rows, 10.0, A=0.1)
    fok = sf == 0
    assert (sd[fok] == 0).all(), (name, np.flatnonzero(fok & (sd != 0))[:10])
    for f in ("tau_c", "omega_c"):
        rel = np.abs(hf[f][fok].astype(np.float64) / hd[f][fok] - 1)
        assert (rel <= RTOL_ROOT).all(), (name, f, np.flatnonzero(fok)[rel > RTOL_ROOT][:10])
    none = sf == 5  # HB_NO_CROSSING
    assert (sd[none] == 5).all(), (name, np.flatnonzero(none & (sd != 5))[:10])
    lost = sf == PRECISION_LOST
    assert (fok | none | lost | (sf == sd)).all()
    print(f"{name}: float PRECISION_LOST for {lost.sum()} of {N_SETS} sets "
          f"({(lost & (sd == 0)).sum()} with a double Hopf point)")
    assert lost.sum() <= LOST_RATE * N_SETS, (name, lost.sum())


# --- the control fast path --------------------------------------------------------------------
CONTROL_MAIN = r"""
#include "{header}"
#include <math.h>
#include <stdio.h>
int main(void)
{{
    {lib}_params p = {{{params}}};
    {lib}_controller c;
    {real} q = 0, m = 0, nan_v = ({real})NAN;
    int st_init = {lib}_controller_init(&p, &c);
    int st_q = {lib}_controller_torque(&c, {args}, &q);
    int st_m = {lib}_controller_foot_moment(&c, ({real})0.02, &m);
    int st_nan = {lib}_controller_torque(&c, {nan_args}, &q);
    p.J_A = -1;
    printf("%d %d %d %d %d %.17g %.17g\n", st_init, st_q, st_m, st_nan,
           {lib}_controller_init(&p, &c), (double)q, (double)m);
    return 0;
}}
"""


def _control_program(tmp_path: Path, name: str, precision: str, extra: list[str]
                     ) -> list[str]:
    desc = load(name)
    lib = name + ("_float" if precision == "float" else "")
    real = "float" if precision == "float" else "double"
    suffix = "f" if precision == "float" else ""
    inputs = ModelLibrary(desc, shared_library(desc), "double").abi.CONTROL_INPUTS
    values = [0.3 + 0.1 * i for i in range(len(inputs))]
    params = [*(POINT_M.kt, POINT_M.mg, POINT_M.l, POINT_M.JA, POINT_M.kf, POINT_M.F,
                POINT_M.P, POINT_M.D, POINT_M.alpha), *([0.1] if desc.neutral else [])]
    main = tmp_path / f"control_{name}_{precision}.c"
    main.write_text(CONTROL_MAIN.format(
        header=f"{name}_control{'_float' if precision == 'float' else ''}.h", lib=lib,
        real=real, params=", ".join(f"{v!r}{suffix}" for v in params),
        args=", ".join(f"{v!r}{suffix}" for v in values),
        nan_args=", ".join(["nan_v", *(f"{v!r}{suffix}" for v in values[1:])])))
    exe = tmp_path / f"control_{name}_{precision}"
    control = GENERATED / name / f"{name}_control{'_float' if precision == 'float' else ''}.c"
    flags = [*STRICT_FLAGS, *(["-DHB_FLOAT=1"] if precision == "float" else []), *extra]
    res = compile_c([control, main], [GENERATED / name, RUNTIME], exe, flags=flags)
    assert res.returncode == 0 and res.stderr == "", " ".join(res.args) + "\n" + res.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=False, timeout=30)
    assert run.returncode == 0, run.stderr
    return run.stdout.split()


@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("fast_math", [False, True], ids=["ieee", "fast-math"])
@pytest.mark.parametrize("name", ["paper", "paper_acceleration"])
def test_control_fast_path_is_the_closed_form_and_refuses_nan(name, precision, fast_math,
                                                              tmp_path):
    """Q and M_f of the prepared law equal the library's closed forms <name>_control_torque
    and <name>_foot_moment (float: within 4 FLT_EPSILON of the double values); a NaN input
    gives HB_INVALID_ARGUMENT also under -ffast-math; a non-physical J_A is refused once at
    initialisation."""
    out = _control_program(tmp_path, name, precision, ["-ffast-math"] if fast_math else [])
    st_init, st_q, st_m, st_nan, st_bad = map(int, out[:5])
    q, m = float(out[5]), float(out[6])
    assert (st_init, st_q, st_m, st_nan, st_bad) == (0, 0, 0, 1, 2)
    libd = ModelLibrary(load(name), shared_library(load(name)), "double")
    values = [0.3 + 0.1 * i for i in range(len(libd.abi.CONTROL_INPUTS))]
    want_q = libd.values("control_torque", POINT_M, *values, A=0.1)[0]
    want_m = libd.values("foot_moment", POINT_M, 0.02, A=0.1)[0]
    rtol = 4 * FLT_EPSILON if precision == "float" else 1e-15
    assert abs(q - want_q) <= rtol * abs(want_q) + 1e-300, (q, want_q)
    assert abs(m - want_m) <= rtol * abs(want_m), (m, want_m)


@pytest.mark.parametrize("precision", ["double", "float"])
def test_full_library_refuses_fast_math(precision, tmp_path):
    """-ffast-math removes every isfinite() test (the old library returned HB_OK with Q = NaN
    for phi = NaN): the library and the runtime now stop the build with #error."""
    name = "paper" + ("_float" if precision == "float" else "")
    for src, inc in ((GENERATED / "paper" / f"{name}.c", GENERATED / "paper"),
                     (RUNTIME / "hb_runtime.c", RUNTIME)):
        cmd = [compiler(), *STRICT_FLAGS, "-ffast-math",
               *(["-DHB_FLOAT=1"] if precision == "float" else []), f"-I{inc}", f"-I{RUNTIME}",
               "-c", str(src), "-o", str(tmp_path / "x.o")]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        assert res.returncode != 0 and "needs IEEE semantics" in res.stderr, res.stderr
        cmd[cmd.index("-ffast-math")] = "-ffinite-math-only"
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        assert res.returncode != 0 and "needs IEEE semantics" in res.stderr, res.stderr


# --- status width and huge delays -------------------------------------------------------------
def test_status_is_four_bytes_even_with_short_enums(tmp_path):
    """hb_status is int32_t: the batch status arrays have one layout on every target (the old
    enum was 1 byte under -fshort-enums, the default of arm-none-eabi)."""
    main = tmp_path / "size.c"
    main.write_text('#include "hb_runtime.h"\n#include <stdio.h>\n'
                    'int main(void) { printf("%u\\n", (unsigned)sizeof(hb_status)); '
                    "return 0; }\n")
    exe = tmp_path / "size"
    res = compile_c([main], [RUNTIME], exe, extra=["-fshort-enums"])
    assert res.returncode == 0, res.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=True, timeout=30)
    assert run.stdout.strip() == "4"


@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("name", ["paper", "delays_1_1_1"])
def test_huge_delay_gives_a_status_or_a_correct_count(name, precision):
    """tau from 1 s up to the largest finite value: HB_OK only with a plausible count (even and
    positive above tau_c, as at point M where every crossing is destabilising),
    HB_LIMIT_REACHED once a branch has more than HB_MAX_CROSSINGS crossings.
    The old generated code overflowed an int and returned HB_OK with a negative count at
    tau = 2e9 and 0 ("stable") at 1e10, 1e300 and DBL_MAX."""
    libd, libf = _libs(name)
    lib = libf if precision == "float" else libd
    biggest = float(np.finfo(np.float32 if precision == "float" else np.float64).max)
    st, h = libd.hopf_point(POINT_M, 10.0, A=0.1)
    assert st == 0
    omega_max = max(libd.frequency_roots(POINT_M, A=0.1)[1])
    limit_tau = 2 * math.pi * 100_000 / omega_max  # beyond it one branch passes the cap
    seen = []
    for tau in (1.0, 10.0, 1e3, 1e5, 2e9, 1e10, 1e30, 1e300, biggest):
        if tau > biggest:
            continue
        status, count = lib.unstable_root_count(POINT_M, tau, A=0.1)
        seen.append((tau, status, count))
        if tau > 1.01 * limit_tau:
            assert status == 7, (tau, status, count)  # HB_LIMIT_REACHED
        elif status == 0:
            assert count > 0 and count % 2 == 0, (tau, count)
        else:
            assert status == 7, (tau, status)
    assert [s for _, s, _ in seen].count(0) >= 3, seen  # the small delays are counted


DELAY_MAIN = r"""
#include "hb_runtime.h"
#include <math.h>
#include <stdio.h>
#define R {real}
#define ID(name) {rt}_##name
int main(void)
{{
    R store[5];
    ID(delay_line) d;
    R v = 0;
    int i, bad = 0;
    bad |= ID(delay_init)(&d, store, 0, (R)0) != HB_INVALID_ARGUMENT;
    bad |= ID(delay_init)(&d, store, 5, (R)NAN) != HB_INVALID_ARGUMENT;
    bad |= ID(delay_init)(NULL, store, 5, (R)0) != HB_INVALID_ARGUMENT;
    bad |= ID(delay_init)(&d, store, 5, (R)-1) != HB_OK;
    bad |= ID(delay_read)(&d, 4, &v) != HB_OK || v != (R)-1;  /* the initial history */
    for (i = 1; i <= 12; ++i) {{
        bad |= ID(delay_push)(&d, (R)i) != HB_OK;
    }}
    for (i = 0; i < 5; ++i) {{  /* age i: the sample pushed i pushes ago */
        bad |= ID(delay_read)(&d, i, &v) != HB_OK || v != (R)(12 - i);
    }}
    v = (R)99;
    bad |= ID(delay_read)(&d, 5, &v) != HB_INVALID_ARGUMENT || v != (R)99;
    bad |= ID(delay_read)(&d, -1, &v) != HB_INVALID_ARGUMENT;
    bad |= ID(delay_push)(&d, (R)INFINITY) != HB_INVALID_ARGUMENT;
    bad |= ID(delay_push)(&d, (R)NAN) != HB_INVALID_ARGUMENT;
    bad |= ID(delay_read)(&d, 0, &v) != HB_OK || v != (R)12;  /* the refused ones left out */
    printf("%d\n", bad);
    return bad;
}}
"""


@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("fast_math", [False, True], ids=["ieee", "fast-math"])
def test_delay_line(precision, fast_math, tmp_path):
    """The delay line: the initial history, ages 0 ... capacity - 1 after wrapping, ages out of
    range and non-finite samples refused (also under -ffast-math: bit-level tests)."""
    real, rt = ("float", "hbf") if precision == "float" else ("double", "hb")
    main = tmp_path / "delay.c"
    main.write_text(DELAY_MAIN.format(real=real, rt=rt))
    exe = tmp_path / "delay"
    flags = [*STRICT_FLAGS, "-Wno-float-equal", *(["-DHB_FLOAT=1"] if rt == "hbf" else []),
             *(["-ffast-math"] if fast_math else [])]
    res = compile_c([RUNTIME / "hb_delay.c", main], [RUNTIME], exe, flags=flags)
    assert res.returncode == 0 and res.stderr == "", res.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=False, timeout=30)
    assert run.returncode == 0 and run.stdout.strip() == "0", run.stdout + run.stderr


ARM_CC = "arm-none-eabi-gcc"
ARM_M4F = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]


@pytest.mark.skipif(shutil.which(ARM_CC) is None or shutil.which("arm-none-eabi-nm") is None,
                    reason="no arm-none-eabi-gcc (Debian gcc-arm-none-eabi)")
@pytest.mark.parametrize("name", MODELS)
def test_float_objects_for_cortex_m4f_call_no_double_helper(name, tmp_path):
    """For the Cortex-M4F (single-precision FPU), the float library, its control fast path
    and the float runtime reference no __aeabi_d* routine (software double) and no double
    libm function; hb_status is 4 bytes there too (arm-none-eabi uses short enums)."""
    folder = GENERATED / name
    size_check = tmp_path / "size.c"
    size_check.write_text('#include "hb_runtime.h"\n'
                          "typedef char hb_status_is_4_bytes[(sizeof(hb_status) == 4) ? 1 : -1];\n"
                          "extern hb_status_is_4_bytes *use;\n")
    for src in (folder / f"{name}_float.c", folder / f"{name}_control_float.c",
                RUNTIME / "hb_runtime.c", RUNTIME / "hb_delay.c", size_check):
        if ("arm", src) in _PASSED:  # the runtime, model-independent, passed for another model
            continue
        obj = tmp_path / f"{src.stem}.o"
        cmd = [ARM_CC, *FLOAT_FLAGS, *ARM_M4F, f"-I{folder}", f"-I{RUNTIME}", "-c", str(src),
               "-o", str(obj)]
        res = subprocess.run(cmd, capture_output=True, text=True, check=False)
        assert res.returncode == 0 and res.stderr == "", " ".join(cmd) + "\n" + res.stderr
        nm = subprocess.run(["arm-none-eabi-nm", "-u", str(obj)], capture_output=True,
                            text=True, check=True)
        undefined = {ln.split()[-1] for ln in nm.stdout.splitlines() if ln.strip()}
        assert not {s for s in undefined if s.startswith("__aeabi_d")}, (src.name, undefined)
        assert not undefined & DOUBLE_LIBM, (src.name, sorted(undefined & DOUBLE_LIBM))
        if src.parent == RUNTIME:
            _PASSED.add(("arm", src))
