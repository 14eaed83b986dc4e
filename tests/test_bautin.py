"""The criticality boundary Re Delta = A + B/alpha^2 = 0 (issue 13, item 1), for every shipped
model and every backend.

The closed form alpha_B = sqrt(-B/A) (A, B from the multiple scales' cubic coefficient, split
by the derivation) is checked against an independent evaluation: Re Delta of the *direct*
route (centre-manifold projection of the full right-hand side) at two torque limits, the line
A + B/alpha^2 through them solved for its zero.
"""

import math

import numpy as np
import pytest
from conftest import MODELS

from derive.analysis import HopfAnalysis, analyze, random_hopf_points
from derive.backends import BACKENDS, bautin_or_none, get_backend
from derive.models import load
from derive.parameters import PhysicalParameters

#: the two torque limits (Nm) of the independent evaluation: A and B/alpha^2 of one order there
ALPHAS = (300.0, 3000.0)


def _accel(desc) -> float:
    return desc.default_values().get("A", 0.0) if desc.neutral else 0.0


def _direct_re_delta(be, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                     ) -> float:
    return be.hopf_coefficients(p, A, omega_c, tau_c).delta_direct.real


def _independent_alpha_b(be, p, A, omega_c, tau_c) -> float | None:
    """alpha_B from Re Delta of the direct route at two alpha (no split, no closed form)."""
    (a1, a2) = ALPHAS
    d1, d2 = (_direct_re_delta(be, p.replace(alpha=a), A, omega_c, tau_c) for a in ALPHAS)
    b = (d1 - d2) / (1 / a1**2 - 1 / a2**2)
    a = d1 - b / a1**2
    return math.sqrt(-b / a) if a * b < 0 else None


@pytest.mark.parametrize("name", MODELS)
def test_alpha_bautin_agrees_with_the_direct_route_at_two_alpha(name):
    model = load(name)
    be = get_backend("python", model)
    A = _accel(model)
    checked = 0
    for p, x in random_hopf_points(6, seed=11, model=model.name):
        closed = be.alpha_bautin(p, A, x.omega, x.tau)
        independent = _independent_alpha_b(be, p, A, x.omega, x.tau)
        if independent is None:
            assert closed is None, (p, closed)
            continue
        assert closed is not None, p
        assert abs(closed / independent - 1) <= 1e-10, (p, closed, independent)
        # at alpha_B, Re Delta (direct route) vanishes to 1e-12 of its alpha = 15 value
        at_b = _direct_re_delta(be, p.replace(alpha=closed), A, x.omega, x.tau)
        at_15 = _direct_re_delta(be, p.replace(alpha=15.0), A, x.omega, x.tau)
        assert abs(at_b) <= 1e-12 * abs(at_15), (p, at_b, at_15)
        checked += 1
    assert checked >= 3  # the random sets near point M have a Bautin point (A > 0 > B)


@pytest.mark.parametrize("name", MODELS)
def test_backends_agree_on_the_split_and_alpha_bautin(name):
    model = load(name)
    A = _accel(model)
    bes = [get_backend(b, model) for b in BACKENDS]
    for p, x in random_hopf_points(3, seed=5, model=model.name):
        ref_g, ref_s = bes[0].delta_split(p, A, x.omega, x.tau)
        ref_b = bes[0].alpha_bautin(p, A, x.omega, x.tau)
        for be in bes[1:]:
            g, s = be.delta_split(p, A, x.omega, x.tau)
            assert abs(g - ref_g) <= 1e-11 * abs(ref_g), (be.name, g, ref_g)
            assert abs(s - ref_s) <= 1e-11 * abs(ref_s), (be.name, s, ref_s)
            b = be.alpha_bautin(p, A, x.omega, x.tau)
            assert (b is None) == (ref_b is None)
            if b is not None:
                assert abs(b / ref_b - 1) <= 1e-11, (be.name, b, ref_b)


def test_the_split_adds_up_to_re_delta_and_is_exact_in_alpha():
    """Re Delta (multiple scales, whole) = A + B/alpha^2 at several alpha, A, B from one
    alpha: alpha enters only the cubic saturation term."""
    base = analyze()
    g, s = base.delta_geometric, base.delta_saturation
    for alpha in (5.0, 15.0, 200.0, 1e4):
        r = analyze(PhysicalParameters().replace(alpha=alpha))
        whole = r.delta
        assert abs(whole - (g + s / alpha**2)) <= 1e-12 * abs(whole) + 1e-15 * abs(s)
        js = r.to_json()
        assert js["re_delta_geometric"] + js["re_delta_saturation"] == pytest.approx(
            js["re_delta"], rel=1e-12, abs=1e-15)
        assert js["alpha_bautin"] == pytest.approx(base.alpha_bautin, rel=1e-13)


def test_issue_figures_at_point_m_and_at_p5_d1():
    """The figures measured by the issue's author (another computation): alpha_B = 1639.41 Nm
    at point M (Re Delta = +0.029 at alpha = 1e4), 509.42 Nm at (P, D) = (5, 1)."""
    m = analyze(tau_max=1.0)
    assert m.alpha_bautin == pytest.approx(1639.41, abs=0.005)
    assert m.criticality == "supercritical"
    big = analyze(PhysicalParameters().replace(alpha=1e4))
    assert big.criticality == "subcritical"
    assert big.delta.real == pytest.approx(0.029, abs=0.0005)
    pd = analyze(PhysicalParameters().replace(P=5.0, D=1.0))
    assert pd.alpha_bautin == pytest.approx(509.42, abs=0.005)


@pytest.mark.parametrize("backend", BACKENDS)
def test_analyze_json_has_alpha_bautin(cli, backend):
    import json

    code, out, _ = cli("analyze", "--json", "--backend", backend, "--P", "5", "--D", "1")
    assert code == 0
    data = json.loads(out)
    assert data["alpha_bautin"] == pytest.approx(509.42, abs=0.005)
    assert {"re_delta_geometric", "re_delta_saturation",
            "re_delta_saturation_coefficient"} <= set(data)


def test_no_bautin_point_is_null_and_one_nonlinearity_has_no_split():
    assert bautin_or_none(1.0, 2.0, lambda a, b: 1.0) is None
    assert bautin_or_none(-1.0, -2.0, lambda a, b: 1.0) is None
    assert bautin_or_none(1.0, math.nan, lambda a, b: 1.0) is None
    assert bautin_or_none(-1.0, 4.0, lambda a, b: math.sqrt(-b / a)) == 2.0
    r = HopfAnalysis(model="m", backend="python", params={"alpha": 15.0}, tau_max=1.0,
                     stable_at_zero_delay=True, unstable_roots_at_zero_delay=0, crossings=[],
                     stable_intervals=[], nonlinearities=("geometric",))
    js = r.to_json()
    assert js["alpha_bautin"] is None
    assert js["re_delta_geometric"] is None and js["re_delta_saturation"] is None


def test_below_alpha_b_supercritical_above_subcritical_every_model():
    for model in map(load, MODELS):
        r = analyze(model=model)
        if r.alpha_bautin is None:
            continue
        p = PhysicalParameters().replace(**{k: v for k, v in model.default_values().items()
                                            if k != "A"})
        lo = analyze(p.replace(alpha=0.9 * r.alpha_bautin), model=model)
        hi = analyze(p.replace(alpha=1.1 * r.alpha_bautin), model=model)
        assert (lo.criticality, hi.criticality) == ("supercritical", "subcritical"), model.name
        assert np.sign(lo.delta.real) == -np.sign(hi.delta.real)
