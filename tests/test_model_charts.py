"""D-subdivision and stability charts of the model descriptions (issue 6).

The boundaries come from the description's characteristic function (analogues of (12)-(14)),
the chart counts from the crossing walk of the model's generated C; they are checked against
the characteristic function itself and against the spectral roots of the full model's
linearisation (a different route: CasADi Jacobian + Chebyshev collocation).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import sympy as sp

from derive import charts
from derive import description as Dm
from derive import generalised as G
from derive import linear as L
from derive.model_analysis import _ev
from derive.numeric.described import described_functions
from derive.numeric.linear import rightmost_roots
from derive.parameters import POINT_M

MODELS = Dm.shipped_models()


def _accel(desc):
    return desc.default_values().get("A", 0.0)


def test_paper_description_gives_the_papers_boundaries():
    d = Dm.load("paper")
    p, q = G.d_subdivision_curves(d)
    p0, q0 = L.d_subdivision_curves()
    assert sp.simplify(p - p0) == 0 and sp.simplify(q - q0) == 0
    assert sp.simplify(G.static_boundary(d) - L.static_boundary()) == 0


@pytest.mark.parametrize("name", MODELS)
def test_boundary_points_are_roots_on_the_imaginary_axis(name):
    """On (P(omega), D(omega)) the characteristic function vanishes at lambda = i omega; on the
    static boundary at lambda = 0."""
    d = Dm.load(name)
    a = _accel(d)
    tau = 0.1
    w, cp, cd = charts.d_subdivision(POINT_M, tau, 20.0, points=40, model=d, accel=a)
    assert w.size == 40 and np.all(np.isfinite(cp)) and np.all(np.isfinite(cd))
    for wk, pk, dk in zip(w, cp, cd, strict=True):
        p = POINT_M.replace(P=float(pk), D=float(dk)) if dk > 0 and pk > 0 else None
        if p is None:
            continue  # the gains must be positive for a parameter set
        v = complex(_ev(d, "characteristic", p, a, 1j * wk, tau))
        assert abs(v) <= 1e-10 * (1 + wk**2), (wk, v)
    ps = float(_ev(d, "static_boundary_P", POINT_M, a))
    v = complex(_ev(d, "characteristic", POINT_M.replace(P=ps), a, 0.0, tau))
    assert abs(v) <= 1e-12


@pytest.mark.parametrize("name", MODELS)
def test_chart_counts_equal_the_spectral_counts(name):
    """The C crossing-walk count of every cell of a coarse (P, D) grid = the number of
    spectral roots with Re > 0 of the full model's linearisation."""
    d = Dm.load(name)
    a = _accel(d)
    tau = 0.1
    chart = charts.pd_chart(POINT_M, tau, (0.5, 40), (0.5, 15), resolution=7, model=d,
                            accel=a)
    for i, dv in enumerate(chart.D):
        for j, pv in enumerate(chart.P):
            p = POINT_M.replace(P=float(pv), D=float(dv))
            roots = rightmost_roots(described_functions(d, p, a), tau)
            assert chart.counts[i, j] == int(np.count_nonzero(roots.real > 0)), (pv, dv)


def test_chart_of_the_paper_description_equals_the_papers_chart():
    c = charts.pd_chart(POINT_M, 0.1, resolution=40, model=Dm.load("paper"))
    ref = charts.pd_chart(POINT_M, 0.1, resolution=40)
    assert np.array_equal(c.counts, ref.counts)
    assert np.allclose(c.curve_P, ref.curve_P, rtol=1e-12)
    assert np.allclose(c.curve_D, ref.curve_D, rtol=1e-12)
    assert c.static_P == pytest.approx(ref.static_P, rel=1e-14)


def test_chart_cli_with_a_model(capsys):
    from derive.cli import main

    assert main(["chart", "pd", "--model", "paper_acceleration", "--A", "0.2",
                 "--resolution", "6", "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["model"] == "paper_acceleration" and data["params"]["A"] == 0.2
    assert np.array(data["unstable_roots"]).shape == (6, 6)
    assert main(["chart", "kf-tau", "--model", "delays_1_3_3", "--points", "3",
                 "--range", "250,1000", "--format", "json"]) == 0
    sweep = json.loads(capsys.readouterr().out)
    from derive.model_analysis import analyze_model

    r = analyze_model(Dm.load("delays_1_3_3"), POINT_M.replace(kf=1000.0), 0.0, 1.0)
    assert sweep["tau_c"][-1] == pytest.approx(r.tau_c, rel=1e-12)
