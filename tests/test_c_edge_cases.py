"""The C side of issue 14 (items 5, 6, 9, 10, 22 and the sanitizer flags), checked from here
without touching the runtime: the generated C's counts against the spectral method at
degenerate parameters, huge delays and the order of the crossing list under
-fsanitize=address,undefined,float-cast-overflow (``tests/c_edge/edge_driver.c``, built on
generated/paper/ and generated/runtime/).  The C half of item 9 (D = 5e-324) is checked in
tests/test_robustness.py and tests/test_degenerate_property.py."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from derive.analysis import analyze
from derive.backends import get_backend
from derive.backends.build import SANITIZE_FLAGS, STRICT_FLAGS, compiler
from derive.models import load
from derive.numeric.linear import SpectralOptions, unstable_root_count
from derive.numeric.rhs import model_functions
from derive.parameters import POINT_M

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"
DRIVER = Path(__file__).resolve().parent / "c_edge" / "edge_driver.c"
SANITIZER_MARKS = ("runtime error", "AddressSanitizer", "UndefinedBehavior")
HAVE_CC = subprocess.run(["sh", "-c", f"command -v {compiler()}"], capture_output=True
                         ).returncode == 0
pytestmark = pytest.mark.skipif(not HAVE_CC, reason="no C compiler")


@pytest.fixture(scope="module")
def driver(tmp_path_factory) -> Path:
    exe = tmp_path_factory.mktemp("c_edge") / "edge_driver"
    cmd = [compiler(), *STRICT_FLAGS, "-g", *SANITIZE_FLAGS,
           f"-I{GENERATED / 'runtime'}", f"-I{GENERATED / 'paper'}",
           str(GENERATED / "paper" / "paper.c"), str(GENERATED / "runtime" / "hb_runtime.c"),
           str(DRIVER), "-o", str(exe), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0 and res.stderr == "", " ".join(cmd) + "\n" + res.stderr
    return exe


def run(exe: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "ASAN_OPTIONS": "detect_leaks=1", "UBSAN_OPTIONS": "print_stacktrace=1"}
    return subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=300,
                          env=env)


def test_float_cast_overflow_is_in_the_sanitizer_flags():
    """gcc's -fsanitize=undefined leaves out float-cast-overflow (the out-of-range double ->
    int conversion of item 10): every sanitized build of the project adds it."""
    assert any("float-cast-overflow" in f and "undefined" in f and "address" in f
               for f in SANITIZE_FLAGS), SANITIZE_FLAGS


def test_item_10_huge_delays_give_a_status_not_undefined_behaviour(driver):
    """Delays up to 1e308 (item 10: tau >= 4e9 overflowed an int and converted an
    out-of-range double): every call returns a documented status, a count only with HB_OK
    and never negative, and the sanitizers (float-cast-overflow included) stay silent."""
    res = run(driver, "huge")
    assert not any(m in res.stderr for m in SANITIZER_MARKS), res.stderr[:4000]
    assert res.returncode == 0, res.stdout[-2000:]
    rows = re.findall(r"count status (\d+) count (-?\d+)", res.stdout)
    assert len(rows) == 40
    for status, count in rows:
        assert (status == "0" and int(count) >= 0) or (status == "7" and count == "-12345")


def test_item_10_huge_delay_on_the_command_line(cli):
    code, out, err = cli("analyze", "--backend", "c", "--tau-max", "5e9")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    code, out, err = cli("chart", "pd", "--tau", "5e9", "--resolution", "2")
    assert code == 0 and "-613991800" not in out and ",-" not in out


def test_item_22_crossing_lists_are_in_increasing_tau(driver):
    """3000 random parameter sets (zeros, tiny, huge and plausible values), tau_max up to
    20.5 s: every crossing list of the C is in increasing tau (item 22 saw two lists out of
    order by 1 ulp in 1e7 calls; on the runtime of 87c9597 this test finds one, see
    ITEM_22_SET)."""
    res = run(driver, "order", "3000", "22")
    assert not any(m in res.stderr for m in SANITIZER_MARKS), res.stderr[:4000]
    assert res.returncode == 0 and "order checked 3000 breaches 0" in res.stdout, \
        res.stdout[-3000:]


#: item 22 reproduced: the first set of ``edge_driver order 3000 22`` out of order on the
#: runtime of 87c9597 (k_t = 0, D = 0; %a): crossings 1 and 2 of 15, 2.5198914588397985 then
#: 2.519891458839798 s.  That walk chose the next crossing by the unpolished
#: tau_k = (theta + 2 pi k)/omega of each branch and stored the tau Newton polished after the
#: choice; two branches 1 ulp apart swapped.  Since 7a1c363 every branch is polished once
#: (theta from the polished point) and the walk stores the very tau it compared: a merge of
#: non-decreasing sequences, in order by construction.
ITEM_22_SET = ("0x0p+0", "0x1.8527bb0d16946p+9", "0x1.b5a960fcff12ap-1", "0x1.cadb6976deb48p+5",
               "0x1.665857bcaee32p+10", "0x1.4d16bc5b293dbp-6", "0x1.1d10b026bd775p+4",
               "0x0p+0", "0x1.ep+3", "0x1.adaba3f1d9957p+3")


def test_item_22_the_reproduced_inversion_is_in_order(driver):
    """The set that gave a 1-ulp inversion on the old walk (ITEM_22_SET): its crossing list
    is in non-decreasing tau (exactly: the driver compares the doubles)."""
    res = run(driver, "one", *ITEM_22_SET)
    assert not any(m in res.stderr for m in SANITIZER_MARKS), res.stderr[:4000]
    assert res.returncode == 0 and "out of order" not in res.stdout, res.stdout[-3000:]


def test_item_22_the_c_backend_crossings_are_sorted():
    for p in (POINT_M, POINT_M.replace(F=0.0), POINT_M.replace(kf=0.001, P=30.0, D=12.0)):
        taus = [x.tau for x in analyze(p, 20.0, backend="c").crossings]
        assert taus == sorted(taus) and len(taus) > 3


#: the degenerate parameter sets of items 5 and 6 (F, k_t, k_f zero or tiny) on a (P, D) grid
#: that holds the issue's (40, 15)
DEGENERATE_SETS = {"F_zero": {"F": 0.0}, "kt_zero": {"kt": 0.0}, "kf_tiny": {"kf": 1e-3}}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(DEGENERATE_SETS))
def test_items_05_06_c_counts_equal_spectral_counts(case):
    """The C unstable-root counts of the chart (one batch call) against the spectral method
    at every grid point that is not on the static boundary (12) and not within 1e-3 of a
    crossing; never negative."""
    base = POINT_M.replace(**DEGENERATE_SETS[case])
    lib = get_backend("c", load("paper")).lib
    be = get_backend("python", load("paper"))
    grid = [(P, D) for P in (0.0, 5.0, 25.0, 40.0) for D in (0.5, 3.0, 15.0)]
    checked = 0
    for tau in (0.1, 0.3):
        rows = np.array([[base.kt, base.mg, base.l, base.JA, base.kf, base.F, P, D, base.alpha]
                         for P, D in grid])
        status, counts = lib.unstable_root_counts(rows, tau)
        for (P, D), st, n in zip(grid, status, counts, strict=True):
            p = base.replace(P=P, D=D)
            a, b, _, f_r = be.derived_parameters(p, 0.0)
            if abs(P + f_r - a - b) <= 1e-9 * (P + abs(a + b)):
                continue
            if any(abs(x.tau - tau) <= 1e-3 for x in analyze(p, 1.0).crossings):
                continue
            assert st == 0 and n >= 0, (case, P, D, tau, st, n)
            want = unstable_root_count(model_functions("paper", p), tau,
                                       SpectralOptions(nodes=60))
            assert n == want, (case, P, D, tau, n, want)
            checked += 1
    assert checked >= 18
