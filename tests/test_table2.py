"""Table 2 of the paper (alpha = 15, F = 0.0083, P = 10, D = 3) and the DDE-BIFTOOL point M."""

import math

import pytest

from derive import paper
from derive.analysis import analyze
from derive.parameters import POINT_M


@pytest.mark.parametrize("row", paper.TABLE_2, ids=lambda r: f"kf={r.k_f:g}")
def test_table_2(row):
    r = analyze(POINT_M.replace(kf=row.k_f))
    # the paper truncates tau_c to four decimals
    assert math.floor(r.tau_c * 1e4) / 1e4 == pytest.approx(row.tau_c, abs=1e-12)
    assert abs(r.freq_hz - row.freq_hz) <= 0.001
    assert abs(r.gamma.real - row.re_gamma) <= 0.001
    assert r.criticality == row.kind
    # Re Delta is reported, not forced; it must at least be the same number to 1 %
    dev = (r.delta.real - row.re_delta) / abs(row.re_delta)
    print(f"k_f={row.k_f:g}: Re Delta derived {r.delta.real:.3f}, printed {row.re_delta}, "
          f"relative deviation {dev:+.2e}")
    assert abs(dev) < 0.01


def test_hopf_point_against_ddebiftool(ddebiftool_reference):
    ref = ddebiftool_reference["hopf"]
    r = analyze(POINT_M)
    assert r.tau_c == pytest.approx(ref["tau_c"], rel=1e-6)
    assert r.omega_c == pytest.approx(ref["omega_c"], rel=1e-6)
    # DDE-BIFTOOL's L1 is Re c1 / omega_T with |q| = 1 for the state (phi, dphi/dT):
    # c1 = Delta / (1 + omega_T^2), omega_T = omega_c tau_c
    w = r.omega_c * r.tau_c
    assert r.delta.real / ((1 + w**2) * w) == pytest.approx(ref["L1"], rel=1e-5)


def test_hopf_point_is_a_root_of_8():
    from derive.analysis import evaluate

    r = analyze(POINT_M)
    assert abs(complex(evaluate("characteristic", POINT_M, 1j * r.omega_c, r.tau_c))) < 1e-12
