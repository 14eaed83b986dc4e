"""The derivation run from a model description (:mod:`derive.models.description`).

The stages of the paper for any model -- equations of motion (1), (2) with J_1 = 0 and the
foot moment (4) from :mod:`derive.models.body`, the control law of the description in place
of (5) -- for any integer delay multiples and for delayed acceleration feedback (neutral):

* :func:`scaled_acceleration` -- the full model in scaled time T = t/tau (sin, tanh kept);
* :func:`scaled_characteristic_function` -- chi(s) from its linearisation;
* :func:`characteristic_function` -- D(lambda) in the paper's names, the analogue of (8),
  checked against chi;
* :func:`frequency_polynomial` -- the analogue of (17) by elimination with Chebyshev
  polynomials: with x = cos(omega tau), y = sin(omega tau), e^{-i n omega tau} =
  T_n(x) - i y U_{n-1}(x), so D(i omega) = (R0 + y R1) + i (I0 + y I1); eliminating y with
  x^2 + y^2 = 1 gives E1 = R0 I1 - I0 R1 and E2 = (R1^2 + I1^2)(1 - x^2) - (R0^2 + I0^2),
  and the resultant in x is a polynomial in omega.  For the paper's model its genuine factor
  is exactly the octic (17);
* :func:`hopf_coefficients_multiple_scales` -- gamma and Delta by the multiple scales of
  (24)-(32) on the description's small-amplitude equation, and
  :func:`hopf_coefficients_direct` -- the same two numbers by the route of
  :mod:`derive.models.centre_manifold` (implicit differentiation; centre-manifold projection of the
  third derivative of the full right-hand side).
"""

from __future__ import annotations

import math
from functools import cache
from typing import NamedTuple

import flint
import numpy as np
import sympy as sp

from derive import symbols as S
from derive.models import body as B
from derive.models import centre_manifold as CM
from derive.models import two_scale as TS
from derive.models.description import A_gain, Channel, ModelDescription


class Quantity(NamedTuple):
    """A derived expression with the arguments it is a function of (after the parameters)."""

    expr: sp.Expr
    args: tuple[sp.Symbol, ...]
    equation: str
    description: str


x_cos = sp.Symbol("x", real=True)  #: cos(omega tau)
#: a + b as one symbol while eliminating (fewer symbols make the resultant much cheaper)
a_plus_b = sp.Symbol("c_ab", real=True)
_NAMED = {a_plus_b: S.a + S.b, S.F_r: S.F * S.k_f * S.r_0}
_s = CM.s_T  # exponent in scaled time
_KIND = {"position": "x", "foot": "x", "velocity": "v", "acceleration": "w"}


def state(kind: str, n: int) -> sp.Symbol:
    """x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n) (same symbols as
    :mod:`derive.models.body` for x_0, x_1, x_2, v_2)."""
    return sp.Symbol(f"{kind}_{n}", real=True)


def _gain(desc: ModelDescription, signal: str) -> sp.Expr:
    return next(c.gain for c in desc.channels if c.signal == signal)


@cache
def control_input(desc: ModelDescription) -> sp.Expr:
    """u / J_A of the description in scaled-time states (original-time derivatives
    phi' = v/tau, phi'' = w/tau^2); the foot channel is F M_f(t - n tau) with (4)."""
    fm = B.foot_moment()  # k_f r_0 phi
    terms = []
    for ch in desc.channels:
        n = ch.delay
        if ch.signal == "position":
            terms.append(S.P * state("x", n))
        elif ch.signal == "velocity":
            terms.append(S.D * state("v", n) / S.tau)
        elif ch.signal == "acceleration":
            terms.append(A_gain * state("w", n) / S.tau**2)
        else:
            terms.append(S.F * fm.subs(B.phi, state("x", n)))
    return sp.Add(*terms)


@cache
def scaled_plant_equation() -> sp.Expr:
    """(3) in scaled time T = t/tau, = 0, with phi = x_0, phi'' = w_0 / tau^2 and the torque Q
    a symbol (every model's: the description only chooses Q)."""
    scaled = {B.phi: state("x", 0), B.phi_ddot: state("w", 0) / S.tau**2}
    return B.reduced_equation().subs(scaled, simultaneous=True)


def _scaled_acceleration_of(eq: sp.Expr, model: str) -> sp.Expr:
    """w_0 (= d^2 phi / dT^2) from an equation of motion ``eq`` = 0 linear in it (J_A w_0 /
    tau^2 + ...), as one fraction; raises if it is not linear."""
    w_0 = state("w", 0)
    coefficients = sp.Poly(eq, w_0).all_coeffs()
    if len(coefficients) != 2:
        raise ArithmeticError(f"the equation of motion of {model} is not linear in phi'': {eq}")
    return sp.cancel(-coefficients[1] / coefficients[0])


@cache
def scaled_acceleration(desc: ModelDescription) -> sp.Expr:
    """d^2 phi/dT^2 of the full model of the description in scaled time T = t/tau."""
    u = S.J_A * control_input(desc)
    torque = S.alpha * sp.tanh(u / S.alpha) if desc.saturation == "tanh" else u
    eq = scaled_plant_equation().subs(B.Q, torque)
    return _simplified_rational(_scaled_acceleration_of(eq, desc.name))


def _simplified_rational(expr: sp.Expr) -> sp.Expr:
    """``expr`` (one fraction) simplified as a rational function of its function values (sin,
    tanh), each value's arguments simplified on their own, the sign drawn out of the numerator.

    This is the form ``sp.solve`` gave for every shipped model (checked byte for byte by the
    regenerated output), at a tenth of the cost: sp.solve's ``sp.simplify`` spends 4-9 s per
    model in trigsimp and exptrigsimp, which find nothing to do between independent
    function values."""
    values = sorted(expr.atoms(sp.Function), key=sp.default_sort_key)
    as_symbols = {value: sp.Dummy() for value in values}
    back = {symbol: value.func(*[sp.simplify(a) for a in value.args])
            for value, symbol in as_symbols.items()}
    simplified = sp.simplify(expr.xreplace(as_symbols)).xreplace(back)
    numerator, denominator = sp.fraction(simplified)
    return sp.signsimp(-numerator / (-denominator))


def states(desc: ModelDescription) -> tuple[sp.Symbol, ...]:
    """The states f depends on, in a fixed order (x_0 first)."""
    f = scaled_acceleration(desc)
    syms = [x for x in f.free_symbols if x.name[:2] in ("x_", "v_", "w_")]
    return tuple(sorted(syms, key=lambda x: ("xvw".index(x.name[0]), int(x.name[2:]))))


@cache
def scaled_characteristic_function(desc: ModelDescription) -> sp.Expr:
    """chi(s) = s^2 - sum (df/dx)(0) q(s) from the linearisation of the full model."""
    return CM.characteristic_from_linearisation(scaled_acceleration(desc), states(desc))


@cache
def characteristic_function(desc: ModelDescription) -> sp.Expr:
    """D(lambda) = lambda^2 - (a + b) + sum_channels g sigma(lambda) e^{-n lambda tau}
    (sigma = 1, lambda, lambda^2, k_f r_0), the analogue of (8); raises unless it equals
    chi(lambda tau)/tau^2 of the full model's linearisation."""
    sigma = {"position": sp.Integer(1), "velocity": S.lam, "acceleration": S.lam**2,
             "foot": S.k_f * S.r_0}
    d = S.lam**2 - (S.a + S.b) + sp.Add(*[
        c.gain * sigma[c.signal] * sp.exp(-c.delay * S.lam * S.tau) for c in desc.channels])
    chi = scaled_characteristic_function(desc).subs(_s, S.lam * S.tau) / S.tau**2
    diff = sp.cancel(sp.expand(chi - d.subs(dict(B.derived_parameters()))))
    if diff != 0:  # cancel leaves what only simplify can show to vanish (0.07 against 0.24 s)
        diff = sp.simplify(diff)
    if diff != 0:
        raise ArithmeticError(f"characteristic function of {desc.name} disagrees: {diff}")
    return d


@cache
def static_boundary(desc: ModelDescription) -> sp.Expr | None:
    """The analogue of (12): the P at which lambda = 0 is a root (None without a position
    channel)."""
    if desc.delay_of("position") is None:
        return None
    (sol,) = sp.solve(characteristic_function(desc).subs(S.lam, 0), S.P)
    return sol


@cache
def d_subdivision_curves(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr] | None:
    """The analogue of (13), (14): (P, D) where lambda = i omega, omega != 0, is a root; D is
    linear in P and D, its real and imaginary parts at lambda = i omega are solved for them
    (None unless the description has position and velocity channels)."""
    if desc.delay_of("position") is None or desc.delay_of("velocity") is None:
        return None
    expr = sp.expand_complex(characteristic_function(desc).subs(S.lam, sp.I * S.omega))
    re, im = expr.as_real_imag()
    sol = sp.solve([re, im], [S.P, S.D], dict=True)[0]
    return sp.simplify(sol[S.P]), sp.simplify(sol[S.D])


#: sigma(i omega) of each signal, and its gain (the foot enters only through F_r)
_AXIS_SIGNAL = {"position": (sp.Integer(1), S.P), "velocity": (sp.I * S.omega, S.D),
                "acceleration": (-S.omega**2, A_gain), "foot": (sp.Integer(1), S.F_r)}


@cache
def delay_polynomial(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """(a_0, ..., a_N): D(i omega) = sum_n a_n(omega) z^n with z = e^{-i omega tau} and N the
    largest delay multiple; a_0 = -omega^2 - c_ab, a_n the sum of g sigma(i omega) over the
    channels delayed by n tau (complex polynomials in omega, in c_ab and F_r).  At a crossing
    z is a root of this polynomial on the unit circle."""
    a = [sp.Integer(0)] * (max(c.delay for c in desc.channels) + 1)
    a[0] = -S.omega**2 - a_plus_b
    for c in desc.channels:
        sigma, gain = _AXIS_SIGNAL[c.signal]
        a[c.delay] += gain * sigma
    return tuple(sp.expand(e) for e in a)


@cache
def imaginary_axis_polynomials(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """(R0, R1, I0, I1): D(i omega) = R0 + y R1 + i (I0 + y I1), polynomials in x and omega,
    written with c_ab = a + b and F_r = F k_f r_0 (the foot gain enters only through F_r):
    from :func:`delay_polynomial` with z^n = e^{-i n omega tau} = T_n(x) - i y U_{n-1}(x)."""
    r0 = r1 = i0 = i1 = sp.Integer(0)
    for n, a in enumerate(delay_polynomial(desc)):
        are, aim = a.as_real_imag()  # a (T_n - i y U_{n-1})
        tn = sp.chebyshevt(n, x_cos)
        un = sp.chebyshevu(n - 1, x_cos) if n > 0 else sp.Integer(0)
        r0 += are * tn
        i0 += aim * tn
        r1 += aim * un
        i1 += -are * un
    return tuple(sp.expand(e) for e in (r0, r1, i0, i1))


@cache
def elimination_polynomials(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """E1 = R0 I1 - I0 R1 and E2 = (R1^2 + I1^2)(1 - x^2) - (R0^2 + I0^2)."""
    r0, r1, i0, i1 = imaginary_axis_polynomials(desc)
    return (sp.expand(r0 * i1 - i0 * r1),
            sp.expand((r1**2 + i1**2) * (1 - x_cos**2) - (r0**2 + i0**2)))


def _resultant_factors(e1: sp.Expr, e2: sp.Expr) -> list[tuple[sp.Poly, int]]:
    """The irreducible factors of Res_x(E1, E2) with their multiplicities, each a polynomial
    in omega over the integer polynomials in the other symbols the resultant has, with a
    positive leading coefficient (lex order: omega, then those symbols), as SymPy's
    ``factor_list`` normalises them; the constant content is dropped.

    FLINT (python-flint) computes the resultant and factors it: 0.04 s for delays_2_3_3,
    against 3.8 s for SymPy's fraction-free Sylvester determinant and Wang's factorisation
    (and minutes for an unlucky random draw of the latter).  The factors are unique, so they
    are those of SymPy's ``factor_list`` of ``sp.resultant`` (a test compares the two)."""
    p1, p2 = sp.Poly(e1, x_cos), sp.Poly(e2, x_cos)
    ring = p1.domain.unify(p2.domain)
    symbols = tuple(getattr(ring, "symbols", ()))
    if S.omega not in symbols:
        raise ArithmeticError(f"E1, E2 are not polynomials in omega: {ring}")
    gens = (x_cos, *symbols)
    context = flint.fmpz_mpoly_ctx.get(tuple(f"g{i}" for i in range(len(gens))), "lex")

    def to_flint(e: sp.Expr) -> flint.fmpz_mpoly:
        poly = sp.Poly(e, *gens)
        if not poly.domain.is_QQ and not poly.domain.is_ZZ:
            raise ArithmeticError(f"E1, E2 have coefficients that are not rational: {poly}")
        _, integral = poly.clear_denoms(convert=True)
        return context.from_dict({m: int(c) for m, c in integral.terms()})

    res = to_flint(e1).resultant(to_flint(e2), "g0")
    if res.is_zero():
        raise ArithmeticError("E1 and E2 have a common factor in x: their resultant vanishes")
    # the ring of the symbols the resultant has, as factor_list builds it (the factor order
    # compares polynomials of that ring)
    used = res.degrees()
    present = tuple(g for g, d in zip(gens, used, strict=True) if d > 0 and g != S.omega)
    domain = sp.ZZ[present] if present else sp.ZZ
    out = []
    for factor, k in res.factor()[1]:
        expr = sp.Add(*[int(c) * sp.Mul(*[g**e for g, e in zip(gens, m, strict=True)])
                        for m, c in factor.terms()])
        poly = sp.Poly(expr, S.omega, *present)
        if poly.LC() < 0:
            poly = -poly
        out.append((sp.Poly(poly.as_expr(), S.omega, domain=domain), k))
    return out


def _factor_key(item: tuple[sp.Poly, int]) -> tuple:
    """The order of ``sp.factor_list`` (its ``_sorted_factors``): degree, multiplicity, rep."""
    poly, k = item
    rep = poly.rep.to_list()
    return (len(rep), len(poly.gens), k, str(poly.domain), rep)


@cache
def frequency_resultant_factors(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """The distinct factors, depending on omega, of Res_x(E1, E2) (in c_ab and F_r), in the
    order of ``sp.factor_list(Res_x(E1, E2), omega)`` (:func:`_resultant_factors`)."""
    factors = sorted(_resultant_factors(*elimination_polynomials(desc)), key=_factor_key)
    return tuple(sp.expand(f.as_expr()) for f, _ in factors if f.as_expr().has(S.omega))


def _named(expr: sp.Expr) -> sp.Expr:
    return sp.expand(expr.subs(_NAMED))


def _numeric(expr: sp.Expr, modules: str = "math") -> tuple[tuple[sp.Symbol, ...], object]:
    """``expr`` as a float function of its symbols (sorted by name) for the numerical tests
    below: the same numbers as substituting floats into the expression, without SymPy
    arithmetic (which made these tests seconds per model)."""
    syms = tuple(sorted(expr.free_symbols, key=str))
    return syms, sp.lambdify(syms, expr, modules)


@cache
def _genuine_test_functions(desc: ModelDescription, factor: sp.Expr) -> tuple:
    """The coefficients of ``factor`` in omega, of E1 in x and D(lambda; tau), each as
    numerical functions (:func:`_numeric`)."""
    e1 = elimination_polynomials(desc)[0]
    return ([_numeric(c) for c in sp.Poly(factor, S.omega).all_coeffs()],
            [_numeric(c) for c in sp.Poly(e1, x_cos).all_coeffs()],
            _numeric(characteristic_function(desc), "numpy"))


def _call(fn: tuple[tuple[sp.Symbol, ...], object], subs: dict) -> complex:
    syms, f = fn
    return complex(f(*(subs[s] for s in syms)))


def _genuine_at(desc: ModelDescription, factor: sp.Expr, subs: dict) -> bool | None:
    """Does a positive real root of ``factor`` give a root of D on the imaginary axis?"""
    fac_coeffs, e1_coeffs, d = _genuine_test_functions(desc, factor)
    roots = [r.real for r in np.roots([_call(c, subs) for c in fac_coeffs])
             if abs(r.imag) < 1e-7 * max(1, abs(r)) and r.real > 1e-9]
    if not roots:
        return None
    for w in roots:
        at_w = {**subs, S.omega: w}
        for xr in np.roots([_call(c, at_w) for c in e1_coeffs]):
            if abs(xr.imag) > 1e-7 or abs(xr.real) > 1 + 1e-9:
                continue
            xv = float(np.clip(xr.real, -1, 1))
            for yv in (np.sqrt(1 - xv**2), -np.sqrt(1 - xv**2)):
                theta = float(np.arctan2(yv, xv)) % (2 * np.pi)
                value = _call(d, {**subs, S.lam: 1j * w, S.tau: theta / w})
                if abs(value) < 1e-6 * (1 + w**2):
                    return True
    return False


@cache
def frequency_polynomial(desc: ModelDescription) -> sp.Expr:
    """The frequency polynomial in the paper's names (a, b, F, k_f, r_0), monic in omega; see
    :func:`frequency_polynomial_grouped`."""
    poly = sp.Poly(_named(frequency_polynomial_grouped(desc)), S.omega)
    return sp.expand(poly.as_expr() / poly.LC())


@cache
def frequency_polynomial_grouped(desc: ModelDescription) -> sp.Expr:
    """The frequency polynomial (analogue of (17)) in c_ab = a + b and F_r: the product of
    the genuine factors of the resultant, monic in omega.  A factor is genuine when its
    positive roots give roots of D on the imaginary axis (tested at parameter points around
    the description's defaults); spurious factors (e.g. |P + i D omega|^2) have complex
    common roots x only."""
    rng = np.random.default_rng(0)
    base = desc.default_values()
    keep = []
    for fac in frequency_resultant_factors(desc):
        verdicts = []
        for _ in range(12):
            vals = {k: v * rng.uniform(0.5, 1.5) for k, v in base.items()}
            subs = _numeric_subs(vals)
            v = _genuine_at(desc, fac, subs)
            if v is not None:
                verdicts.append(v)
            if len(verdicts) >= 3:
                break
        if any(verdicts):
            keep.append(fac)
    poly = sp.Poly(sp.Mul(*keep), S.omega)
    return sp.expand(poly.as_expr() / poly.LC())


@cache
def _derived_parameter_functions() -> tuple:
    return tuple((name, _numeric(expr)) for name, expr in B.derived_parameters().items())


def _numeric_subs(vals: dict[str, float]) -> dict[sp.Symbol, float]:
    sym = {"kt": S.k_t, "mg": S.mg, "l": S.l, "JA": S.J_A, "kf": S.k_f, "alpha": S.alpha,
           "F": S.F, "P": S.P, "D": S.D, "A": A_gain}
    subs = {sym[k]: v for k, v in vals.items()}
    # a description without a foot channel has no F: F_r = F k_f r_0 is then absent (and
    # unused: no expression of such a model contains it)
    subs.setdefault(S.F, math.nan)
    for name, fn in _derived_parameter_functions():
        subs[name] = _call(fn, subs).real
    subs[a_plus_b] = subs[S.a] + subs[S.b]
    subs[S.F_r] = subs[S.F] * subs[S.k_f] * subs[S.r_0]
    return subs


@cache
def root_sensitivity(desc: ModelDescription) -> sp.Expr:
    """d lambda / d tau of a simple root of D (analogue of (19))."""
    d = characteristic_function(desc)
    return sp.simplify(-sp.diff(d, S.tau) / sp.diff(d, S.lam))


# --- the full model in original time: control torque, right-hand side ----------------------
_SIGNAL_SYMBOL = {"position": "phi", "velocity": "dphi", "acceleration": "ddphi", "foot": "M_f"}


def channel_input(ch: Channel) -> sp.Symbol:
    """The delayed signal a channel feeds back, in original time: phi_n = phi(t - n tau),
    dphi_n = phi'(t - n tau), ddphi_n = phi''(t - n tau), M_f_n = M_f(t - n tau)."""
    return sp.Symbol(f"{_SIGNAL_SYMBOL[ch.signal]}_{ch.delay}", real=True)


def delayed_angle(n: int) -> sp.Symbol:
    """phi_n = phi(t - n tau) (phi_0 = phi(t))."""
    return sp.Symbol(f"phi_{n}", real=True)


@cache
def control_torque(desc: ModelDescription) -> sp.Expr:
    """The control torque Q of the description (the analogue of (5)), in the delayed signals of
    :func:`channel_input`: Q = alpha tanh(u / alpha) (or u without saturation),
    u = J_A (P phi_n + D dphi_n + A ddphi_n + F M_f_n)."""
    u = S.J_A * sp.Add(*[ch.gain * channel_input(ch) for ch in desc.channels])
    return S.alpha * sp.tanh(u / S.alpha) if desc.saturation == "tanh" else u


def acceleration_inputs(desc: ModelDescription) -> tuple[sp.Symbol, ...]:
    """The arguments of :func:`acceleration`: phi(t), then the delayed signals of the channels
    in the order of the scaled states (foot pressure enters as phi(t - n tau) through (4))."""
    out = []
    for st in states(desc):
        kind, _, n = st.name.partition("_")
        out.append(sp.Symbol({"x": "phi", "v": "dphi", "w": "ddphi"}[kind] + f"_{n}", real=True))
    return tuple(out)


@cache
def acceleration(desc: ModelDescription) -> sp.Expr:
    """phi'' of the full model in original time t: the plant (3) under the torque of
    :func:`control_torque`, the foot moment M_f(t - n tau) = k_f r_0 phi(t - n tau) by (4)."""
    foot = {channel_input(ch): B.foot_moment().subs(B.phi, delayed_angle(ch.delay))
            for ch in desc.channels if ch.signal == "foot"}
    q = control_torque(desc).subs(foot)
    return B.plant_acceleration().subs({B.Q: q, B.phi: delayed_angle(0)}, simultaneous=True)


# --- the Hopf coefficients by the two routes --------------------------------------------------
_eps_h = sp.Symbol("h", positive=True)


@cache
def small_amplitude_equation(desc: ModelDescription) -> sp.Expr:
    """The analogue of (25) for a description: w_0 - f with f = L(x; tau_c) + eps mu_1
    dL/dtau(x; tau_c) + eps C_3(x; tau_c), L the linear and C_3 the cubic part of the full
    right-hand side (its quadratic part vanishes: sin and tanh are odd)."""
    f = scaled_acceleration(desc)
    sts = [x for x in states(desc) if x != state("w", 0)]
    scaled = f.subs({x: _eps_h * x for x in sts}, simultaneous=True)
    # each derivative from the one before (not three from scratch: the same expressions)
    d1 = sp.diff(scaled, _eps_h)
    d2 = sp.diff(d1, _eps_h)
    lin = sp.expand(d1.subs(_eps_h, 0))
    quad = sp.simplify(d2.subs(_eps_h, 0))
    if quad != 0:
        raise ArithmeticError(f"model {desc.name}: unexpected quadratic terms")
    cub = sp.expand(sp.diff(d2, _eps_h).subs(_eps_h, 0) / 6)
    at_c = {S.tau: S.tau_c}
    return sp.expand(state("w", 0) - lin.subs(at_c)
                     - S.epsilon * S.mu_1 * sp.diff(lin, S.tau).subs(at_c)
                     - S.epsilon * cub.subs(at_c))


@cache
def secular_coefficients(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(coefficient of R'(T_1), of mu_1 R, of R^2 Rbar) in the secular terms (31) of the
    description's small-amplitude equation, by the multiple scales of
    :mod:`derive.models.two_scale`; the acceleration states w_n become d^2/dT^2 of the
    two-scale expansion at T - n.  Functions of omega_c, tau_c and the physical parameters."""
    sts = (*states(desc), state("w", 0))
    secular = TS.secular_terms_of_polynomial(small_amplitude_equation(desc), sts)
    if secular is None:  # not polynomial in the states: the two-scale substitution whole
        ansatz = {}
        for st in sts:
            base = TS.two_scale(int(st.name[2:]))
            ansatz[st] = {"x": base, "v": TS.d_dT(base),
                          "w": TS.d_dT(TS.d_dT(base))}[st.name[0]]
        expr = small_amplitude_equation(desc).subs(ansatz, simultaneous=True)
        secular = TS.secular_terms(expr)
    try:
        return TS.secular_coefficients(secular)
    except ArithmeticError as exc:
        raise ArithmeticError(f"model {desc.name}: {exc}") from None


@cache
def hopf_coefficients_multiple_scales(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """(gamma, Delta) of R'(T_1) = gamma R mu_1 + Delta R^2 Rbar (the analogue of (32), (33)):
    gamma = -(mu_1 R coefficient)/(R' coefficient), Delta = -(R^2 Rbar coefficient)/(R'
    coefficient), in scaled time."""
    rdot, mu, cubic = secular_coefficients(desc)
    return -mu / rdot, -cubic / rdot


def _same_at_random_points(a: sp.Expr, b: sp.Expr, points: int = 3) -> bool:
    """a and b agree to 30 digits at seeded random values (in [0.5, 2]) of their symbols, in
    40-digit arithmetic: the two forms of one expression, one of them too large to simplify."""
    import mpmath as mp

    syms = sorted(a.free_symbols | b.free_symbols, key=str)
    fa, fb = (sp.lambdify(syms, e, modules="mpmath") for e in (a, b))
    rng = np.random.default_rng(1)
    with mp.workdps(40):
        for _ in range(points):
            vals = [mp.mpf(float(v)) for v in rng.uniform(0.5, 2.0, len(syms))]
            va, vb = mp.mpc(fa(*vals)), mp.mpc(fb(*vals))
            if not abs(va - vb) <= mp.mpf(10) ** -30 * (abs(va) + abs(vb)):
                return False
    return True


@cache
def saturation_cubic(desc: ModelDescription) -> sp.Expr:
    """The alpha^2 R^2 Rbar coefficient of the saturation in the secular terms (31), built in
    factored form: the torque enters the scaled acceleration as b Q (b free of the states),
    alpha tanh(v/alpha) has the cubic term -v^3/(3 alpha^2) with v = J_A u linear in the
    states, u = sum a_s s (:func:`control_input`), and each state is up_s e^{i Omega T_0} +
    down_s e^{-i Omega T_0} at first order (:func:`derive.models.two_scale.state_expansion`):
    the resonant part of -epsilon b (-(J_A u)^3/3) is epsilon b J_A^3 U^2 Ubar R^2 Rbar, U =
    sum a_s up_s/R, Ubar = sum a_s down_s/Rbar, at tau = tau_c.  The same coefficient as the
    expanded one of :func:`secular_coefficients` (checked by :func:`secular_cubic_split`), in
    a few products instead of hundreds of terms: the generated Hopf coefficients evaluate it
    as it stands."""
    b = sp.diff(_scaled_acceleration_of(scaled_plant_equation(), desc.name), B.Q)
    if b.has(B.Q, *[x for x in b.free_symbols if x.name[:2] in ("x_", "v_", "w_")]):
        raise ArithmeticError(f"model {desc.name}: the torque does not enter linearly")
    u = control_input(desc)
    up = down = sp.Integer(0)
    for term in sp.Add.make_args(sp.expand(u)):
        sts = [x for x in term.free_symbols if x.name[:2] in ("x_", "v_", "w_")]
        if len(sts) != 1:
            raise ArithmeticError(f"model {desc.name}: u is not linear in the states")
        (st,) = sts
        a = term / st
        e_up, e_down, _ = TS.state_expansion(st.name[0], int(st.name[2:]))
        up += a * e_up / TS.R
        down += a * e_down / TS.Rb
    at_c = {S.tau: S.tau_c}
    return sp.cancel(b * S.J_A**3).subs(at_c) * up.subs(at_c) ** 2 * down.subs(at_c)


@cache
def secular_cubic_split(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """(c_g, c_s): the coefficient of R^2 Rbar in the secular terms (31) is c_g + c_s/alpha^2
    exactly.  alpha enters the full right-hand side only through alpha tanh(u/alpha), whose
    cubic term is -u^3/(3 alpha^2); the Hopf point (tau_c, omega_c) is that of the
    linearisation, free of alpha.  c_g is the part of the geometric nonlinearity (sin phi), c_s
    (units of alpha^2) that of the saturation; c_s = 0 without saturation.  Raises if the
    coefficient has any other power of alpha."""
    _, _, cubic = secular_coefficients(desc)
    parts: dict[sp.Expr, list[sp.Expr]] = {}
    # cubic is a coefficient of the expanded (31): already expanded (expanding it again took
    # 0.13-0.35 s a model and changed nothing)
    for term in sp.Add.make_args(cubic):
        coeff, power = term.as_coeff_exponent(S.alpha)
        if coeff.has(S.alpha):
            raise ArithmeticError(f"model {desc.name}: alpha not a power in {term}")
        parts.setdefault(power, []).append(coeff)
    if set(parts) - {sp.Integer(0), sp.Integer(-2)}:
        raise ArithmeticError(f"model {desc.name}: the cubic coefficient has powers of alpha "
                              f"{sorted(parts)}, not only alpha^0 and alpha^-2")
    geometric, saturation = (sp.Add(*parts.get(sp.Integer(k), [])) for k in (0, -2))
    if desc.saturation != "tanh" and saturation != 0:
        raise ArithmeticError(f"model {desc.name}: an alpha^-2 part without saturation")
    if desc.saturation == "tanh":  # the factored form, where it is the same coefficient
        factored = saturation_cubic(desc)
        if not _same_at_random_points(factored, saturation):
            raise ArithmeticError(f"model {desc.name}: the factored saturation cubic differs "
                                  "from the expanded secular coefficient")
        saturation = factored
    return geometric, saturation


@cache
def delta_split(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """(Delta_g, Delta_s) with Delta = Delta_g + Delta_s / alpha^2 (multiple scales, scaled
    time): the parts of Delta from the geometric and from the saturation nonlinearity
    (:func:`secular_cubic_split` over minus the R' coefficient).  Re Delta = A + B/alpha^2
    with A = Re Delta_g, B = Re Delta_s."""
    rdot, _, _ = secular_coefficients(desc)
    geometric, saturation = secular_cubic_split(desc)
    return -geometric / rdot, -saturation / rdot


@cache
def resonant_cubic(desc: ModelDescription) -> sp.Expr:
    """C(q, q, conj q) of the description's full right-hand side at the Hopf point."""
    return CM.resonant_cubic(scaled_acceleration(desc), states(desc))


@cache
def projection_denominator(desc: ModelDescription) -> sp.Expr:
    """2 chi'(i Omega) of the description, the denominator of Delta by the direct route."""
    return CM.projection_denominator(scaled_characteristic_function(desc))


@cache
def hopf_coefficients_direct(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """(gamma, Delta) in the paper's scaled-time convention, by the independent route:
    gamma = i omega_c + tau_c d lambda/d tau; Delta = C(q, q, conj q)/(2 chi'(i Omega))."""
    par = dict(B.derived_parameters())
    dl = root_sensitivity(desc).subs(par).subs({S.lam: sp.I * S.omega_c, S.tau: S.tau_c})
    gamma = sp.I * S.omega_c + S.tau_c * dl
    return gamma, resonant_cubic(desc) / projection_denominator(desc)


def fifth_order_quantities(desc: ModelDescription, f: sp.Expr | None = None,
                           sts: tuple[sp.Symbol, ...] | None = None) -> dict[str, Quantity]:
    """The normal form to fifth order at the Hopf point (:func:`derive.models.centre_manifold.
    fifth_order_normal_form` on the description's full right-hand side ``f``, default
    :func:`scaled_acceleration`, its states ``sts``): h_30, c_1 (= Delta of the direct route)
    and c_2, the coefficient of z^3 conj(z)^2 whose real part at a Bautin point is the second
    Lyapunov coefficient (scaled time).  Not part of :func:`quantities` (the generated code
    does not need it; about 10 s a model): derived on demand (:func:`derive.cache.
    fifth_order_quantities`)."""
    if f is None or sts is None:
        f, sts = scaled_acceleration(desc), states(desc)
    h30, c1, c2 = CM.fifth_order_normal_form(f, sts)
    hopf = (S.omega_c, S.tau_c)
    return {
        "normal_form_h30": Quantity(h30, hopf, "centre manifold, fifth order",
                                    "h_30: the z^3 coefficient of the manifold"),
        "normal_form_c1": Quantity(c1, hopf, "centre manifold, fifth order",
                                   "c_1 = Delta (z^2 conj z of the normal form)"),
        "normal_form_c2": Quantity(c2, (*hopf, CM.c1_nf, CM.c1b_nf, CM.h30_nf, CM.h03_nf),
                                   "centre manifold, fifth order",
                                   "c_2 (z^3 conj(z)^2 of the normal form), in c_1, conj c_1, "
                                   "h_30, conj h_30"),
    }


# --- everything a backend or the code generator evaluates ------------------------------------
def quantities(desc: ModelDescription) -> dict[str, Quantity]:
    """name -> Quantity: every expression the backends and the code generator evaluate, in the
    physical parameters (k_t, mg, l, J_A, k_f, F, P, D, alpha, A) and the named arguments.

    gamma, Delta of both routes are kept as the parts they are ratios of (the secular
    coefficients (31); the resonant cubic and 2 chi'(i Omega)), so that evaluating them is
    cheap and the generated code reads by stages.
    """
    par = dict(B.derived_parameters())
    d = characteristic_function(desc).subs(par)
    grouped = (a_plus_b, S.F_r)
    fpoly = sp.Poly(frequency_polynomial_grouped(desc), S.omega)
    e1 = sp.Poly(elimination_polynomials(desc)[0], x_cos)
    zero = sp.Poly(sp.expand(characteristic_function(desc).subs(S.tau, 0).subs(par)), S.lam)
    rdot, mu, cubic = secular_coefficients(desc)
    cubic_g, cubic_s = secular_cubic_split(desc)
    hopf = (S.omega_c, S.tau_c)
    sts = states(desc)
    q: dict[str, Quantity] = {
        **{str(s): Quantity(par[s], (), "after (3), (7), (23)", str(s))
           for s in (S.a, S.b, S.r_0, S.F_r)},
        "frequency_degree": Quantity(sp.Integer(fpoly.degree()), (), "(17)-like", "degree"),
        **{f"frequency_coefficient_{i}": Quantity(c, grouped, "(17)-like",
                                                  f"coefficient {i} of the frequency polynomial")
           for i, c in enumerate(fpoly.all_coeffs())},
        "elimination_degree": Quantity(sp.Integer(e1.degree()), (), "elimination", "degree"),
        **{f"elimination_coefficient_{i}": Quantity(c, (S.omega, *grouped), "elimination",
                                                    f"coefficient {i} of E1 in x")
           for i, c in enumerate(e1.all_coeffs())},
        "delay_degree": Quantity(sp.Integer(len(delay_polynomial(desc)) - 1), (),
                                 "(8)-like", "largest delay multiple N"),
        **{f"delay_coefficient_{n}": Quantity(a, (S.omega, *grouped), "(8)-like",
                                              f"a_{n} of D(i omega) = sum a_n z^n")
           for n, a in enumerate(delay_polynomial(desc))},
        **{f"axis_{n}": Quantity(e, (x_cos, S.omega, *grouped), "(10), (11)-like",
                                 f"{n} of D(i omega) = R0 + y R1 + i (I0 + y I1)")
           for n, e in zip(("R0", "R1", "I0", "I1"), imaginary_axis_polynomials(desc),
                           strict=True)},
        "characteristic": Quantity(d, (S.lam, S.tau), "(8)-like", "D(lambda)"),
        "characteristic_d_lambda": Quantity(sp.diff(d, S.lam), (S.lam, S.tau), "(8)-like",
                                            "dD/dlambda"),
        "characteristic_d_tau": Quantity(sp.diff(d, S.tau), (S.lam, S.tau), "(8)-like",
                                         "dD/dtau"),
        "root_sensitivity": Quantity(root_sensitivity(desc).subs(par), (S.lam, S.tau),
                                     "(19)-like", "d lambda / d tau"),
        **{f"zero_delay_c{k}": Quantity(zero.coeff_monomial(S.lam**k), (), "(8)-like",
                                        f"coefficient of lambda^{k} of D at tau = 0")
           for k in (2, 1, 0)},
        **_d_subdivision_quantities(desc),
        "secular_rdot": Quantity(rdot, hopf, "(31)-like", "coefficient of R'(T_1)"),
        "secular_mu": Quantity(mu, hopf, "(31)-like", "coefficient of mu_1 R"),
        "secular_cubic": Quantity(cubic, hopf, "(31)-like", "coefficient of R^2 Rbar"),
        "secular_cubic_geometric": Quantity(cubic_g, hopf, "(31)-like",
                                            "R^2 Rbar coefficient, sin phi part"),
        "secular_cubic_saturation": Quantity(cubic_s, hopf, "(31)-like",
                                             "R^2 Rbar coefficient, alpha^2 x tanh part"),
        "alpha_bautin": Quantity(TS.bautin_limit(), (TS.re_delta_geometric,
                                                     TS.re_delta_saturation),
                                 "Re Delta = A + B/alpha^2 = 0",
                                 "alpha_B = sqrt(-B/A) (Nm)"),
        "resonant_cubic": Quantity(resonant_cubic(desc), hopf, "centre manifold",
                                   "C(q, q, conj q)"),
        "projection_denominator": Quantity(projection_denominator(desc), hopf,
                                           "centre manifold", "2 chi'(i Omega)"),
        "scaled_rhs": Quantity(scaled_acceleration(desc), (*sts, S.tau), "(22)-like",
                               "d^2 phi/dT^2 of the full model, scaled time T = t/tau"),
        "rhs": Quantity(acceleration(desc), acceleration_inputs(desc), "(3)-like",
                        "phi'' of the full model, original time t"),
        "control_torque": Quantity(control_torque(desc),
                                   tuple(channel_input(c) for c in desc.channels), "(5)-like",
                                   "control torque Q"),
        "foot_moment": Quantity(B.foot_moment(), (B.phi,), "(4)", "foot moment M_f"),
        "plant_acceleration": Quantity(B.plant_acceleration(), (B.phi, B.Q), "(3)",
                                       "phi'' of the plant for a torque Q"),
        "amplitude": Quantity(TS.steady_amplitude(),
                              (TS.re_gamma, TS.re_delta, S.tau, S.tau_c), "(36)",
                              "steady amplitude rho of phi (rad)"),
    }
    return q


def _d_subdivision_quantities(desc: ModelDescription) -> dict[str, Quantity]:
    par = dict(B.derived_parameters())
    out = {}
    static = static_boundary(desc)
    if static is not None:
        out["static_boundary_P"] = Quantity(static.subs(par), (), "(12)-like",
                                            "P of the static boundary")
    curves = d_subdivision_curves(desc)
    if curves is not None:
        for name, expr in zip(("P", "D"), curves, strict=True):
            out[f"d_subdivision_{name}"] = Quantity(expr.subs(par), (S.omega, S.tau),
                                                    "(13), (14)-like", f"{name}(omega)")
    return out
