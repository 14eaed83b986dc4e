"""The right-hand side of every model as CasADi functions: against the paper's own (22), between
its two sources (generated CasADi, lambdified derivation), its exact derivatives, its
linearisation and its saddle equilibria."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp

from derive import symbols as S
from derive.cache import model_quantities
from derive.models import DescriptionError, load, shipped_models
from derive.numeric.rhs import (
    PAPER_LAYOUT,
    equilibrium_residual,
    linear_coefficients,
    model_functions,
    saddle_equilibria,
)
from derive.paper import reduction as R

MODELS = shipped_models()

ARGS = (R.x_0, R.x_1, R.x_2, R.v_2, S.tau)


def _points(n: int = 20, seed: int = 4) -> np.ndarray:
    """(phi0, phi1, phi2, psi2, tau) in the paper's layout."""
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-0.08, 0.08, size=(n, 4))
    pts[:, 3] *= 5.0  # psi in rad/s
    tau = rng.uniform(0.05, 0.3, size=(n, 1))
    return np.hstack([pts, tau])


@pytest.fixture(scope="module")
def paper_22(params) -> sp.Expr:
    """The paper's (22), d^2phi/dT^2 in x_0, x_1, x_2, v_2, tau, at point M."""
    return R.scaled_acceleration().subs(params.subs())


def test_paper_scaled_rhs_is_the_papers_22(params):
    """The description ``paper`` through the generic derivation: its scaled_rhs equals the
    paper's own (22) (derive.paper.reduction), at random points with every parameter free
    (30 digits)."""
    q = model_quantities(load("paper"))["scaled_rhs"]
    assert q.args == ARGS
    e22 = R.scaled_acceleration()
    assert q.expr.free_symbols == e22.free_symbols
    free = sorted(e22.free_symbols - set(ARGS), key=str)
    ours, paper = (sp.lambdify((*free, *ARGS), e, "mpmath") for e in (q.expr, e22))
    scale = [getattr(params, {"k_t": "kt", "J_A": "JA", "k_f": "kf"}.get(str(s), str(s)))
             for s in free]
    rng = np.random.default_rng(11)
    with mpmath.workdps(30):
        for _ in range(20):
            x = [mpmath.mpf(v) * rng.uniform(0.5, 2.0) for v in scale]
            x += [mpmath.mpf(v) for v in (*rng.uniform(-0.2, 0.2, 4), rng.uniform(0.05, 0.3))]
            a, b = ours(*x), paper(*x)
            assert abs(a - b) <= mpmath.mpf("1e-25") * (1 + abs(b)), (a, b)


def test_acceleration_matches_the_papers_22(params, model, paper_22):
    """g = f(x0, x1, x2, tau psi2; tau) / tau^2 from the generated CasADi vs (22) at 30 digits."""
    assert model.layout == PAPER_LAYOUT
    worst = 0.0
    for phi0, phi1, phi2, psi2, tau in _points():
        exact = sp.N(paper_22.subs(dict(zip(ARGS, (phi0, phi1, phi2, tau * psi2, tau),
                                            strict=True))), 30)
        got = float(model.accel(phi0, phi1, phi2, psi2, tau))
        worst = max(worst, abs(got - float(exact) / tau**2) / (1 + abs(got)))
    assert worst <= 1.5e-15, worst  # measured 1.4e-16


def test_exact_derivatives_match_the_papers_22(model, paper_22):
    """The CasADi gradient (inputs and tau) vs the derivatives of (22) at 30 digits."""
    psi2 = sp.Symbol("psi2", real=True)
    g = paper_22.subs(R.v_2, S.tau * psi2) / S.tau**2
    grads = [sp.diff(g, v) for v in (R.x_0, R.x_1, R.x_2, psi2, S.tau)]
    worst = 0.0
    for pt in _points(8, seed=9):
        subs = dict(zip((R.x_0, R.x_1, R.x_2, psi2, S.tau), pt, strict=True))
        got = np.asarray(model.accel_jac(*pt)).ravel()[1:]
        want = np.array([float(sp.N(d.subs(subs), 30)) for d in grads])
        worst = max(worst, float(np.max(np.abs(got - want) / (1 + np.abs(want)))))
    assert worst <= 4e-14, worst  # measured 3.6e-15


@pytest.mark.parametrize("name", MODELS)
def test_python_and_casadi_sources_agree(name):
    """The generated CasADi ``scaled_rhs`` (default) vs the derivation lambdified into CasADi:
    f, the original-time gradient and Hessian, at random points."""
    a, b = model_functions(name), model_functions(name, source="python")
    assert a.layout == b.layout and a.accel_gain == b.accel_gain
    rng = np.random.default_rng(5)
    worst = dict.fromkeys(("scaled", "accel_jac", "accel_hess"), 0.0)
    for _ in range(100):
        pt = [*rng.uniform(-0.2, 0.2, len(a.layout)), rng.uniform(0.05, 0.3)]
        for fn in worst:
            da, db = np.asarray(getattr(a, fn)(*pt)), np.asarray(getattr(b, fn)(*pt))
            err = float(np.max(np.abs(da - db) / np.maximum(1.0, np.abs(db))))
            worst[fn] = max(worst[fn], err)
    # measured over the models: f <= 3.3e-16, gradient <= 7.1e-15, Hessian <= 8.0e-13 (entries
    # up to ~3e2 with cancellations in the tau-derivatives of f / tau^2)
    assert worst["scaled"] <= 3e-15, worst
    assert worst["accel_jac"] <= 7e-14, worst
    assert worst["accel_hess"] <= 8e-12, worst


def test_unknown_source_is_refused():
    with pytest.raises(ValueError, match="source must be one of"):
        model_functions("paper", source="sympy")


def _expected_coefficients(name: str, params) -> dict[tuple[str, int], float]:
    """The linearisation typed from the paper: phi'' = (a + b) phi - F k_f r_0 phi(t - n_f tau)
    - P phi(t - n_p tau) - D phi'(t - n_v tau) [- A phi''(t - n_a tau)], a, b, r_0 as after
    (3) and (7), the delays n of the description's channels ((8) for the paper)."""
    p = params
    a = (p.mg * p.l - p.kt) / p.JA
    b = p.kt**2 / (p.JA * (p.kf + p.kt))
    r0 = p.kt / (p.kf + p.kt)
    desc = load(name)
    gain = {"foot": ("x", -p.F * p.kf * r0), "position": ("x", -p.P),
            "velocity": ("v", -p.D), "acceleration": ("w", None)}
    out = {("x", 0): a + b}
    for ch in desc.channels:
        kind, c = gain[ch.signal]
        c = -desc.default_values()["A"] if c is None else c
        out[(kind, ch.delay)] = out.get((kind, ch.delay), 0.0) + c
    return out


@pytest.mark.parametrize("name", MODELS)
def test_linear_coefficients_are_those_of_equation_8(name, params):
    """c = (a + b, -F k_f r_0, -P, -D[, -A]) on the description's delays; no tau dependence."""
    mf = model_functions(name)
    assert mf.params == params  # every shipped model defaults to point M
    want = _expected_coefficients(name, params)
    c, dc = linear_coefficients(mf, 0.11)
    assert set(mf.layout) == set(want)
    # measured <= 2.2e-16 relative, |dc/dtau| <= 2.8e-14 (rounding of the tau-derivative)
    assert np.allclose(c, [want[k] for k in mf.layout], rtol=3e-15, atol=0)
    assert np.allclose(dc, 0.0, atol=3e-13)


@pytest.fixture(scope="module")
def saddle_of_22(paper_22) -> float:
    """phi* > 0 with (22) = 0 at x_0 = x_1 = x_2 = phi*, v_2 = 0, by mpmath at 30 digits."""
    static = sp.lambdify(R.x_0, paper_22.subs({R.x_1: R.x_0, R.x_2: R.x_0, R.v_2: 0,
                                               S.tau: 0.1}), "mpmath")
    with mpmath.workdps(30):
        return float(mpmath.findroot(static, 0.04))


@pytest.mark.parametrize("name", MODELS)
def test_saddle_equilibria(name, saddle_of_22):
    """+-phi*, the roots of the static equation, the same for every model (the delays do not
    enter), equal to the root of the paper's (22) at rest."""
    mf = model_functions(name)
    saddles = saddle_equilibria(mf)
    assert len(saddles) == 2 and saddles[0] == -saddles[1]
    phi_star = abs(saddles[0])
    # measured <= 1.6e-15 (Brent's xtol 1e-15 rad is 2.5e-14 relative)
    assert abs(phi_star / saddle_of_22 - 1) <= 3e-14, (phi_star, saddle_of_22)
    assert abs(equilibrium_residual(mf, phi_star)) < 3e-15  # measured <= 3.1e-16
    # without the saturation the torque would grow linearly: for a stronger limit the
    # saddles move out
    stronger = saddle_equilibria(model_functions(name, mf.params.replace(alpha=30.0)))
    assert abs(stronger[0]) > phi_star


@pytest.mark.parametrize("accel", [1.0, -1.5, float("nan"), float("inf")])
def test_unstable_essential_spectrum_is_refused(accel):
    with pytest.raises(DescriptionError, match="acceleration gain"):
        model_functions("paper_acceleration", accel=accel)

