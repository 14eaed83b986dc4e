"""The fifth-order normal form at the Bautin point (issue 13, item 2), against the numerics of
the full model: a normal-form-free fit of the collocation orbits at alpha_B, and the folds of
cycles found by the continuation near alpha_B.

Normal form (derive.analysis.BautinPoint): rho' = rho (Re gamma mu + Re Delta(alpha) rho^2/4 +
Re c_2 rho^4/16), so a fold of cycles sits at rho_f^2 = -2 Re Delta/Re c_2, tau_f - tau_c =
Re Delta^2/(4 Re gamma Re c_2), on the side of alpha_B where Re Delta Re c_2 < 0.
"""

import math

import numpy as np
import pytest
from conftest import MODELS

from derive.analysis import BautinPoint, bautin_point, random_hopf_points
from derive.backends import get_backend
from derive.models import load
from derive.numeric.collocation import CollocationOptions, CollocationSystem, Mesh, Orbit
from derive.numeric.continuation import ContinuationOptions, continue_branch, orbit_at_amplitude
from derive.numeric.linear import hopf_point
from derive.numeric.rhs import model_functions
from derive.parameters import PhysicalParameters


def _params(b: BautinPoint, alpha: float) -> tuple[PhysicalParameters, float | None]:
    return (PhysicalParameters(**{k: v for k, v in b.params.items() if k != "A"})
            .replace(alpha=alpha), b.params.get("A"))


@pytest.mark.parametrize("name", MODELS)
def test_third_order_of_the_fifth_order_normal_form_is_delta(name):
    """c_1 of the fifth-order computation is Delta of the direct route (and so of the multiple
    scales) at random Hopf points."""
    desc = load(name)
    be = get_backend("python", desc)
    A = desc.default_values().get("A", 0.0) if desc.neutral else 0.0
    for p, x in random_hopf_points(2, seed=2, model=name):
        c1, _ = be.normal_form_fifth_order(p, A, x.omega, x.tau)
        delta = be.hopf_coefficients(p, A, x.omega, x.tau).delta_direct
        assert abs(c1 - delta) <= 1e-12 * abs(delta), (p, c1, delta)


#: amplitudes (rad) of the orbits fitted at alpha_B
FIT_AMPLITUDES = (0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.15)


@pytest.mark.parametrize("name", MODELS)
def test_re_c2_agrees_with_the_orbits_at_alpha_b(name):
    """At alpha_B the cycles obey tau - tau_c = -Re c_2 rho^4/(16 Re gamma) + O(rho^6) (the
    rho^2 term vanishes, so the amplitude's definition -- max |phi| here -- does not enter at
    rho^4): a fit of 40 x 4 collocation orbits gives Re c_2 without any normal form.
    Measured (paper): 0.00793736 against 0.00793775, 5e-5 relative."""
    b = bautin_point(model=name)
    assert b is not None
    assert abs(b.c1.real) <= 1e-12 * abs(b.c1.imag) + 1e-15  # Re Delta = 0 at alpha_B
    p, A = _params(b, b.alpha_bautin)
    model = model_functions(name, p, A)
    hopf = hopf_point(model)
    system = CollocationSystem(model, Mesh.uniform(CollocationOptions()))
    amps, dts = [], []
    for a in FIT_AMPLITUDES:
        u, _ = orbit_at_amplitude(system, hopf, a)
        o = Orbit.from_vector(system.mesh, u)
        amps.append(o.amplitude)
        dts.append(o.tau - hopf.tau_c)
    fit = np.polyfit(np.array(amps) ** 2, np.array(dts), 3)
    fitted = -16 * hopf.tau_c * hopf.crossing_speed * fit[-3]
    assert abs(fitted / b.c2.real - 1) <= 1e-3, (fitted, b.c2.real)
    assert abs(fit[-2]) <= 1e-3 * abs(fit[-3])  # no rho^2 term: a Bautin point


#: relative distances (alpha - alpha_B)/alpha_B of the fold check, on the fold's side
DELTAS = (0.02, 0.01, 0.005)


@pytest.mark.parametrize("name", MODELS)
def test_fold_of_cycles_near_alpha_b_matches_the_continuation(name):
    """Every shipped model at its defaults (point M's gains; data below for paper, the
    others within 0.6 % of them): Re c_2 > 0, so the small folds are below alpha_B (Re Delta
    < 0, supercritical Hopf): the branch grows from tau_c, turns at tau_f > tau_c and comes
    back unstable.  The continuation's first fold (dtau/ds = 0, a Floquet multiplier through
    +1) against the prediction: tau_f - tau_c within 6 |delta| + 0.01 relative (the leading
    order's error is O(delta); measured -11 %, -6.1 %, -3.0 % at delta = 0.02, 0.01,
    0.005), the fold amplitude within 6 % (measured -5.0 %, -4.8 %, -2.5 %; max |phi| against
    the first harmonic's rho).  Above alpha_B: no small fold."""
    b = bautin_point(model=name)
    assert b is not None and b.c2.real > 0 and b.fold_side == "below"
    rows = []
    for delta in DELTAS:
        alpha = b.alpha_bautin * (1 - delta)
        p, A = _params(b, alpha)
        model = model_functions(name, p, A)
        hopf = hopf_point(model)
        branch = continue_branch(model, ContinuationOptions(max_points=20), hopf=hopf)
        assert branch.folds, delta
        fold = branch.folds[0]
        assert fold.multiplier_crosses_one
        tau_f, rho_f = b.fold(alpha)
        assert tau_f > b.tau_c and fold.tau > hopf.tau_c  # above tau_c: Re gamma > 0
        err_tau = (fold.tau - hopf.tau_c) / (tau_f - b.tau_c) - 1
        err_rho = fold.amplitude / rho_f - 1
        assert abs(err_tau) <= 6 * delta + 0.01, (delta, err_tau)
        assert abs(err_rho) <= 0.06, (delta, err_rho)
        rows.append((delta, fold.tau - hopf.tau_c, fold.amplitude))
    # the scaling laws: tau_f - tau_c ~ delta^2, rho_f ~ delta^(1/2)
    (d1, t1, r1), (d2, t2, r2) = rows[0], rows[-1]
    assert math.log(t1 / t2) / math.log(d1 / d2) == pytest.approx(2, abs=0.1)
    assert math.log(r1 / r2) / math.log(d1 / d2) == pytest.approx(0.5, abs=0.05)
    # above alpha_B: none predicted, and the continuation's branch has no small fold
    alpha = b.alpha_bautin * 1.005
    assert b.fold(alpha) is None
    p, A = _params(b, alpha)
    model = model_functions(name, p, A)
    branch = continue_branch(model, ContinuationOptions(max_points=20), hopf=hopf_point(model))
    assert all(f.amplitude > 1.0 for f in branch.folds)
    assert branch.points[-1].tau < branch.hopf.tau_c  # subcritical: the branch goes down


def test_bautin_json(cli):
    import json

    code, out, err = cli("analyze", "--json", "--bautin")
    assert code == 0, err
    data = json.loads(out)["bautin"]
    assert data["alpha_bautin"] == pytest.approx(1639.41, abs=0.005)
    assert data["fold_side"] == "below"
    assert data["l2"] == pytest.approx(data["re_c2"] / (data["omega_c"] * data["tau_c"]),
                                       rel=1e-14)
