"""Model descriptions and their derivation: every shipped model (the paper's is ``paper``,
other delay ratios, delayed acceleration feedback (neutral))."""

import json
import subprocess
import sys

import numpy as np
import pytest

from derive import models as Dm
from derive import symbols as S
from derive.analysis import analyze
from derive.backends import get_backend
from derive.models import derivation as G
from derive.models import shipped_models
from derive.parameters import POINT_M

MODELS = shipped_models()


def _ev(desc, name, p, accel, *args):
    return get_backend("python", desc).evaluate(name, p, accel, *args)


def crossings(desc, p, accel, tau_max):
    return get_backend("python", desc).crossings(p, accel, tau_max)


def test_shipped_models():
    assert set(MODELS) == {"paper", "delays_1_1_1", "delays_1_3_3", "delays_2_3_3",
                           "paper_acceleration"}


def _direct_imaginary_axis_roots(desc, accel):
    """All (omega, theta = omega tau mod 2 pi) with D(i omega) = 0, by a grid search of |D|
    over (omega, theta) and Newton -- no frequency polynomial involved."""
    def dval(w, th):
        tau = th / w
        return complex(_ev(desc, "characteristic", POINT_M, accel, 1j * w, tau))

    ws = np.linspace(0.05, 12.0, 240)
    ths = np.linspace(1e-3, 2 * np.pi, 360)
    W, TH = np.meshgrid(ws, ths, indexing="ij")
    vals = np.abs(_ev(desc, "characteristic", POINT_M, accel, 1j * W, TH / W))
    found = []
    for i in range(1, len(ws) - 1):
        for j in range(len(ths)):
            v = vals[i, j]
            nb = vals[i - 1:i + 2, [(j - 1) % len(ths), j, (j + 1) % len(ths)]]
            if v > nb.min() or v > 3.0:
                continue
            w, th = ws[i], ths[j]
            for _ in range(40):
                d = dval(w, th)
                h = 1e-7
                jw = (dval(w + h, th) - d) / h
                jt = (dval(w, th + h) - d) / h
                m = np.array([[jw.real, jt.real], [jw.imag, jt.imag]])
                step = np.linalg.solve(m, [-d.real, -d.imag])
                w, th = w + step[0], (th + step[1]) % (2 * np.pi)
            if w > 0 and abs(dval(w, th)) < 1e-10 and all(abs(w - u) > 1e-6 for u, _ in found):
                found.append((w, th))
    return sorted(found)


@pytest.mark.parametrize("name", MODELS)
def test_frequency_polynomial_vs_direct_solve(name):
    d = Dm.load(name)
    accel = d.default_values().get("A", 0.0)
    direct = _direct_imaginary_axis_roots(d, accel)
    coeffs = get_backend("python", d).frequency_coefficients(POINT_M, accel)
    poly_roots = sorted(r.real for r in np.roots(coeffs)
                        if abs(r.imag) < 1e-7 * max(1, abs(r)) and r.real > 0)
    assert len(direct) >= 1
    assert len(poly_roots) == len(direct), (poly_roots, direct)
    for (w, _), u in zip(direct, poly_roots, strict=True):
        assert abs(w - u) < 1e-8 * w
    # and the crossing list contains every branch of every direct root below tau_max
    xs = crossings(d, POINT_M, accel, 3.0)
    for w, th in direct:
        taus = [(th + 2 * np.pi * k) / w for k in range(10) if (th + 2 * np.pi * k) / w <= 3.0]
        for t in taus:
            assert any(abs(c.tau - t) < 1e-8 and abs(c.omega - w) < 1e-8 for c in xs), (w, t)


@pytest.mark.parametrize("name", MODELS)
def test_direction_matches_root_motion(name):
    d = Dm.load(name)
    accel = d.default_values().get("A", 0.0)

    def root_near(lam, tau):
        for _ in range(60):
            v = complex(_ev(d, "characteristic", POINT_M, accel, complex(lam), tau))
            h = 1e-7
            dv = (complex(_ev(d, "characteristic", POINT_M, accel, complex(lam + h), tau))
                  - v) / h
            lam = lam - v / dv
        return lam

    for c in crossings(d, POINT_M, accel, 2.0):
        before = root_near(1j * c.omega, c.tau - 1e-5)
        after = root_near(1j * c.omega, c.tau + 1e-5)
        assert np.sign(after.real - before.real) == c.direction


def test_acceleration_gain_changes_tau_c_and_is_bounded():
    d = Dm.load("paper_acceleration")
    r0 = analyze(POINT_M, model=d, accel=0.0)
    ref = analyze(POINT_M)
    # A = 0 is the paper's model (measured 1.1e-16 and 5.4e-16)
    assert abs(r0.tau_c / ref.tau_c - 1) < 2e-15 and abs(r0.delta / ref.delta - 1) < 5e-15
    r1 = analyze(POINT_M, model=d, accel=0.1)
    assert r1.tau_c > r0.tau_c  # reference [12]: acceleration feedback raises tau_c
    with pytest.raises(Dm.DescriptionError):
        analyze(POINT_M, model=d, accel=1.0)


def run(*args):
    return subprocess.run([sys.executable, "-m", "derive", *args], capture_output=True,
                          text=True, timeout=600)


def test_cli_model_name_and_file(tmp_path):
    r = run("analyze", "--model", "delays_1_1_1", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["model"] == "delays_1_1_1"
    f = tmp_path / "m.toml"
    f.write_text((Dm.description.MODELS_DIR / "delays_1_1_1.toml").read_text())
    r2 = run("analyze", "--model", str(f), "--json")
    assert r2.returncode == 0 and json.loads(r2.stdout)["tau_c"] == json.loads(r.stdout)["tau_c"]
    f.write_text("[model]\nname='x'\n[[channels]]\nsignal='gyro'\ndelay=1\n")
    r3 = run("analyze", "--model", str(f))
    assert r3.returncode == 2 and "unknown signal" in r3.stderr
    assert run("analyze", "--model", "paper_acceleration", "--A", "1.5").returncode == 2


def test_description_validation():
    with pytest.raises(Dm.DescriptionError):
        Dm.ModelDescription("x", (Dm.Channel("position", 0),))
    with pytest.raises(Dm.DescriptionError):
        Dm.description.from_toml_text("[[channels]]\nsignal='foot'\n", "x")
    assert S.omega in G.frequency_polynomial(Dm.load("delays_1_1_1")).free_symbols


@pytest.mark.parametrize("name", MODELS)
def test_multiple_scales_vs_independent_route(name):
    """gamma, Delta by multiple scales on the description's equation vs the independent
    route, at the default point and at 10 random parameter points of each model."""
    d = Dm.load(name)
    accel0 = d.default_values().get("A", 0.0)
    rng = np.random.default_rng(3)
    checked = 0
    for k in range(11):
        p = POINT_M if k == 0 else POINT_M.replace(
            kf=float(rng.uniform(100, 3000)), P=float(rng.uniform(8, 14)),
            D=float(rng.uniform(2, 4)), alpha=float(rng.uniform(5, 40)))
        accel = accel0 if k == 0 else accel0 * float(rng.uniform(0.5, 1.5))
        r = analyze(p, 2.0, model=d, accel=accel)
        if r.tau_c is None:
            continue
        # measured <= 1.4e-15 (gamma) and 1.0e-15 (Delta)
        assert abs(r.gamma - r.gamma_direct) <= 1e-13 * abs(r.gamma)
        assert abs(r.delta - r.delta_direct) <= 1e-13 * abs(r.delta)
        checked += 1
    assert checked >= 6


@pytest.mark.parametrize("name", MODELS)
def test_axis_polynomials_are_d_on_the_imaginary_axis(name):
    """D(i omega; tau) = R0 + y R1 + i (I0 + y I1) with x = cos(omega tau), y = sin(omega tau),
    at random (omega, tau): the polynomials the crossing walk takes the phase from."""
    d = Dm.load(name)
    accel = d.default_values().get("A", 0.0)
    be = get_backend("python", d)
    rng = np.random.default_rng(2)
    worst = 0.0
    for _ in range(50):
        w, tau = rng.uniform(0.3, 10.0), rng.uniform(0.02, 0.5)
        r0, r1, i0, i1 = be.axis_polynomials(POINT_M, accel, w, np.cos(w * tau))
        y = np.sin(w * tau)
        got = complex(r0 + y * r1, i0 + y * i1)
        want, _, _ = be.characteristic(POINT_M, accel, 1j * w, tau)
        worst = max(worst, abs(got - want) / (1 + w * w))
    assert worst <= 6e-14, worst  # measured 6.5e-15


# --- the faster derivation steps give what the direct ones give (issue 12, goal 4) ----------
def test_resultant_factors_are_those_of_factoring_the_whole_resultant():
    """The factors of Res_x(E1, E2) from FLINT are, in order and sign, those of SymPy's
    ``factor_list`` of SymPy's resultant (delays_1_1_1 has a square factor), and with their
    multiplicities they multiply to that resultant up to a constant."""
    import sympy as sp
    import sympy.core.random as sympy_random

    d = Dm.load("delays_1_1_1")
    e1, e2 = G.elimination_polynomials(d)
    res = sp.resultant(e1, e2, G.x_cos)
    sympy_random.rng.seed(0)
    _, whole = sp.factor_list(res, S.omega)
    assert max(k for _, k in whole) >= 2
    expected = [sp.expand(f) for f, _ in whole if f.has(S.omega)]
    assert [sp.srepr(f) for f in G.frequency_resultant_factors(d)] == \
        [sp.srepr(f) for f in expected]
    product = sp.Mul(*[f.as_expr() ** k for f, k in G._resultant_factors(e1, e2)])
    assert sp.cancel(res / product).is_Number
    x = G.x_cos
    with pytest.raises(ArithmeticError, match="common factor"):
        G._resultant_factors(x * (x + S.omega), x * (x - S.omega) * S.P)


def test_secular_terms_by_state_expansions_equal_the_two_scale_substitution():
    """(31) of a small-amplitude equation from each state's first-order expansion is the same
    expression (srepr) as substituting the two-scale expansions into the whole equation and
    differentiating: x, v and w states, delays 0 to 3, linear, mu_1 and cubic terms."""
    import sympy as sp

    from derive.models import two_scale as TS

    c = sp.symbols("c1:10", real=True)
    st = {n: G.state(k, int(n[1])) for k in "xvw" for n in (f"{k}0", f"{k}1", f"{k}2", f"{k}3")}
    eq = sp.expand(
        st["w0"] + c[0] * st["x0"] + c[1] * st["x2"] + c[2] * st["v1"] + c[3] * st["w2"]
        + S.epsilon * S.mu_1 * (c[4] * st["x2"] + c[5] * st["v2"] + c[6] * st["w3"])
        + S.epsilon * (c[7] * st["x0"] ** 3 + c[8] * st["x1"] * st["x3"] * st["v2"]
                       + st["v1"] ** 2 * st["w2"]))
    states = [st[n] for n in ("x0", "x1", "x2", "x3", "v1", "v2", "w0", "w2", "w3")]
    fast = TS.secular_terms_of_polynomial(eq, states)
    ansatz = {}
    for s in states:
        base = TS.two_scale(int(s.name[2:]))
        ansatz[s] = {"x": base, "v": TS.d_dT(base), "w": TS.d_dT(TS.d_dT(base))}[s.name[0]]
    reference = TS.secular_terms(eq.subs(ansatz, simultaneous=True))
    assert fast is not None and sp.srepr(sp.expand(fast)) == sp.srepr(reference)
    assert TS.secular_coefficients(fast) == TS.secular_coefficients(reference)
    # not of that form: a term of the O(1) part that is not linear in the states; not expanded
    assert TS.secular_terms_of_polynomial(eq + st["x1"] * st["x2"], states) is None
    assert TS.secular_terms_of_polynomial(st["w0"] + (1 + S.epsilon) * st["x1"], states) is None


def test_secular_coefficients_refuse_any_other_term():
    """(31) split into its R', mu_1 R and R^2 Rbar coefficients; a term of any other monomial
    (R' R, R Rbar, R^3, mu_1 R^2 Rbar, R inside a function) is refused, not dropped."""
    import sympy as sp

    from derive.models import two_scale as TS

    a, b, c = sp.symbols("a b c")
    good = a * TS.Rdot + b * S.mu_1 * TS.R + c * TS.R**2 * TS.Rb + 2 * TS.Rdot
    assert TS.secular_coefficients(good) == (a + 2, b, c)
    for extra in (TS.Rdot * TS.R, TS.R * TS.Rb, TS.R**3, S.mu_1 * TS.R**2 * TS.Rb,
                  a * sp.exp(TS.R) * TS.Rdot):
        with pytest.raises(ArithmeticError, match="terms beyond"):
            TS.secular_coefficients(good + extra)


def test_factored_saturation_cubic_is_the_expanded_secular_coefficient():
    """The saturation part of the R^2 Rbar coefficient of (31) as the Hopf stages evaluate it,
    J_A^3 b U^2 Ubar (derivation.saturation_cubic, a few products), is the alpha^-2 part of
    the expanded secular coefficient: to 30 digits at 20 random points in 40-digit arithmetic
    (a rational function in the parameters and e^{i Omega}: a polynomial identity test), and
    the random-point check that secular_cubic_split makes sees a relative change of 1e-20.
    The paper's model here; every derivation of every model makes the same check."""
    import sympy as sp

    from derive.cache import model_quantities

    desc = Dm.load("paper")
    q = model_quantities(desc)  # the derivation (cached): its expanded R^2 Rbar coefficient
    expanded = sp.Add(*[c for c, e in (t.as_coeff_exponent(S.alpha) for t in sp.Add.make_args(
        sp.expand(q["secular_cubic"].expr))) if e == -2])
    factored = G.saturation_cubic(desc)
    assert q["secular_cubic_saturation"].expr == factored
    assert sp.count_ops(factored) < sp.count_ops(expanded) / 10
    assert G._same_at_random_points(factored, expanded, points=20)
    assert not G._same_at_random_points(factored * (1 + sp.Rational(1, 10**20)), expanded)


@pytest.mark.parametrize("name", Dm.shipped_models())
def test_scaled_acceleration_solves_the_equation_of_motion(name):
    """The scaled acceleration (the linear equation of motion solved for phi'', simplified as a
    rational function of its sin and tanh values) is -(the rest of the equation) tau^2 / J_A,
    to 30 digits at random points in 40-digit arithmetic; a change of 1e-20 is seen."""
    import sympy as sp

    from derive.models import body as B

    desc = Dm.load(name)
    w0 = G.state("w", 0)
    u = S.J_A * G.control_input(desc)
    torque = S.alpha * sp.tanh(u / S.alpha) if desc.saturation == "tanh" else u
    eq = B.reduced_equation().subs(B.Q, torque).subs(
        {B.phi: G.state("x", 0), B.phi_ddot: w0 / S.tau**2}, simultaneous=True)
    direct = -eq.subs(w0, 0) * S.tau**2 / S.J_A
    acc = G.scaled_acceleration(desc)
    assert not acc.has(w0)
    assert G._same_at_random_points(acc, direct, points=5)
    assert not G._same_at_random_points(acc * (1 + sp.Rational(1, 10**20)), direct)


def test_characteristic_function_check_refuses_a_wrong_linearisation(monkeypatch):
    """characteristic_function raises unless D(lambda) is chi(lambda tau)/tau^2 of the full
    model's linearisation: a chi with one coefficient changed is refused."""
    desc = Dm.load("paper")
    chi = G.scaled_characteristic_function(desc)
    assert G.characteristic_function.__wrapped__(desc) == G.characteristic_function(desc)
    monkeypatch.setattr(G, "scaled_characteristic_function",
                        lambda d: chi + S.tau**2 * S.P / 1000)
    with pytest.raises(ArithmeticError, match="disagrees"):
        G.characteristic_function.__wrapped__(desc)
