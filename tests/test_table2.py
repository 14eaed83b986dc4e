"""Table 2 of the paper (alpha = 15, F = 0.0083, P = 10, D = 3) and DDE-BIFTOOL's point M."""

import math

import pytest

from derive.analysis import analyze
from derive.paper import printed as paper
from derive.paper.expressions import evaluate
from derive.parameters import POINT_M


@pytest.mark.parametrize("row", paper.TABLE_2, ids=lambda r: f"kf={r.k_f:g}")
def test_table_2(row):
    r = analyze(POINT_M.replace(kf=row.k_f))
    # the paper truncates tau_c to four decimals
    assert math.floor(r.tau_c * 1e4) / 1e4 == pytest.approx(row.tau_c, abs=1e-12)
    # printed to three decimals: measured within 0.00067 (f) and 0.00065 (Re gamma)
    assert abs(r.freq_hz - row.freq_hz) <= 0.001
    assert abs(r.gamma.real - row.re_gamma) <= 0.001
    assert r.criticality == row.kind
    # Re Delta is reported, not forced (docs/audit.md): the printed value is larger in
    # magnitude, by 4.4e-4 ... 9.0e-4 relative (measured); one-sided, within 10x that
    dev = (r.delta.real - row.re_delta) / abs(row.re_delta)
    assert 0 < dev < 1e-2


def test_hopf_point_against_ddebiftool(ddebiftool_reference):
    """Another tool with finite-difference Jacobians: measured 6.1e-8 (tau_c), 7.7e-8
    (omega_c), 6.0e-7 (L1)."""
    ref = ddebiftool_reference["hopf"]
    r = analyze(POINT_M)
    assert r.tau_c == pytest.approx(ref["tau_c"], rel=6e-7)
    assert r.omega_c == pytest.approx(ref["omega_c"], rel=8e-7)
    # DDE-BIFTOOL's L1 is Re c1 / omega_T with |q| = 1 for the state (phi, dphi/dT):
    # c1 = Delta / (1 + omega_T^2), omega_T = omega_c tau_c
    w = r.omega_c * r.tau_c
    assert r.delta.real / ((1 + w**2) * w) == pytest.approx(ref["L1"], rel=6e-6)


def test_hopf_point_is_a_root_of_the_papers_8():
    r = analyze(POINT_M)
    d = complex(evaluate("characteristic", POINT_M, 1j * r.omega_c, r.tau_c))
    assert abs(d) < 1e-14  # measured 9.9e-16
