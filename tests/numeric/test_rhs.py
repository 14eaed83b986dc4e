"""The CasADi right-hand side against the SymPy expression it is built from, and its derivatives."""

from __future__ import annotations

import numpy as np
import sympy as sp

from derive import reduction as R
from derive import symbols as S
from derive.numeric.rhs import equilibrium_residual, linear_coefficients, saddle_equilibria

ARGS = (R.x_0, R.x_1, R.x_2, R.v_2, S.tau)


def _points(n: int = 20, seed: int = 4) -> np.ndarray:
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-0.08, 0.08, size=(n, 4))
    pts[:, 3] *= 5.0  # psi in rad/s
    tau = rng.uniform(0.05, 0.3, size=(n, 1))
    return np.hstack([pts, tau])


def test_acceleration_matches_sympy(params, model):
    expr = R.scaled_acceleration().subs(params.subs())
    for phi0, phi1, phi2, psi2, tau in _points():
        exact = sp.N(expr.subs(dict(zip(ARGS, (phi0, phi1, phi2, tau * psi2, tau), strict=True))),
                     30)
        got = float(model.accel(phi0, phi1, phi2, psi2, tau))
        assert abs(got - float(exact) / tau**2) <= 1e-12 * (1 + abs(got))


def test_exact_derivatives_match_sympy(params, model):
    expr = R.scaled_acceleration().subs(params.subs())
    # g = f(x0, x1, x2, tau * psi2; tau) / tau^2
    psi2 = sp.Symbol("psi2", real=True)
    g = expr.subs(R.v_2, S.tau * psi2) / S.tau**2
    grads = [sp.diff(g, v) for v in (R.x_0, R.x_1, R.x_2, psi2, S.tau)]
    for pt in _points(8, seed=9):
        subs = dict(zip((R.x_0, R.x_1, R.x_2, psi2, S.tau), pt, strict=True))
        got = np.asarray(model.accel_jac(*pt)).ravel()[1:]
        want = np.array([float(sp.N(d.subs(subs), 30)) for d in grads])
        assert np.allclose(got, want, rtol=1e-11, atol=1e-11), (got, want)


def test_linear_coefficients_are_those_of_equation_8(params):
    """c = (a + b, -F k_f r_0, -P, -D) with a, b, r_0 as defined after (3) and (7)."""
    p = params
    a = (p.mg * p.l - p.kt) / p.JA
    b = p.kt**2 / (p.JA * (p.kf + p.kt))
    r0 = p.kt / (p.kf + p.kt)
    c, dc = linear_coefficients(p, 0.11)
    assert np.allclose(c, [a + b, -p.F * p.kf * r0, -p.P, -p.D], rtol=1e-13, atol=1e-13)
    assert np.allclose(dc, 0.0, atol=1e-12)


def test_saddle_equilibria(params):
    saddles = saddle_equilibria(params)
    assert len(saddles) == 2 and saddles[0] == -saddles[1]
    phi_star = abs(saddles[0])
    assert 0.0 < phi_star < 0.1
    assert abs(equilibrium_residual(params, phi_star)) < 1e-12
    # without the saturation the torque would grow linearly: for a stronger limit the
    # saddles move out
    stronger = saddle_equilibria(params.replace(alpha=30.0))
    assert abs(stronger[0]) > phi_star


def test_generated_casadi_source_equals_the_sympy_expression():
    """The continuation's default right-hand side (generated CasADi) vs the SymPy one."""
    import numpy as np

    from derive.numeric.rhs import generated_source, sympy_source
    from derive.parameters import POINT_M

    g, s = generated_source(POINT_M), sympy_source(POINT_M)
    rng = np.random.default_rng(5)
    for _ in range(200):
        x = rng.uniform(-0.2, 0.2, 4)
        tau = rng.uniform(0.05, 0.3)
        a, b = float(g(*x, tau)), float(s(*x, tau))
        assert abs(a - b) <= 1e-13 * max(1.0, abs(b))
