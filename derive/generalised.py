"""The derivation run from a model description (:mod:`derive.description`).

Same stages as for the paper's model -- equations of motion (1), (2) with J_1 = 0 and the
foot moment (4) from :mod:`derive.reduction`, the control law of the description in place of
(5) -- for any integer delay multiples and for delayed acceleration feedback (neutral):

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
  :mod:`derive.normal_form` (implicit differentiation; centre-manifold projection of the
  third derivative of the full right-hand side).
"""

from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

from derive import linear as L
from derive import model as M
from derive import normal_form as NF
from derive import reduction as R
from derive import symbols as S
from derive.description import A_gain, ModelDescription

x_cos = sp.Symbol("x", real=True)  #: cos(omega tau)
#: a + b as one symbol while eliminating (fewer symbols make the resultant much cheaper)
a_plus_b = sp.Symbol("c_ab", real=True)
_NAMED = {a_plus_b: S.a + S.b, S.F_r: S.F * S.k_f * S.r_0}
_s = NF.s_T  # exponent in scaled time
_KIND = {"position": "x", "foot": "x", "velocity": "v", "acceleration": "w"}


def state(kind: str, n: int) -> sp.Symbol:
    """x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n) (same symbols as
    :mod:`derive.reduction` for x_0, x_1, x_2, v_2)."""
    return sp.Symbol(f"{kind}_{n}", real=True)


def _gain(desc: ModelDescription, signal: str) -> sp.Expr:
    return next(c.gain for c in desc.channels if c.signal == signal)


@cache
def control_input(desc: ModelDescription) -> sp.Expr:
    """u / J_A of the description in scaled-time states (original-time derivatives
    phi' = v/tau, phi'' = w/tau^2); the foot channel is F M_f(t - n tau) with (4)."""
    fm = R.foot_moment()  # k_f r_0 phi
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
            terms.append(S.F * fm.subs(M.phi, state("x", n)))
    return sp.Add(*terms)


@cache
def scaled_acceleration(desc: ModelDescription) -> sp.Expr:
    """d^2 phi/dT^2 of the full model of the description in scaled time T = t/tau."""
    u = S.J_A * control_input(desc)
    torque = S.alpha * sp.tanh(u / S.alpha) if desc.saturation == "tanh" else u
    eq = R.reduced_equation().subs(M.Q, torque)
    eq = eq.subs({M.phi: state("x", 0), M.phi_ddot: state("w", 0) / S.tau**2},
                 simultaneous=True)
    (acc,) = sp.solve(eq, state("w", 0))  # w_0 is already d^2 phi / dT^2
    return sp.simplify(acc)


def states(desc: ModelDescription) -> tuple[sp.Symbol, ...]:
    """The states f depends on, in a fixed order (x_0 first)."""
    f = scaled_acceleration(desc)
    syms = [x for x in f.free_symbols if x.name[:2] in ("x_", "v_", "w_")]
    return tuple(sorted(syms, key=lambda x: ("xvw".index(x.name[0]), int(x.name[2:]))))


@cache
def scaled_characteristic_function(desc: ModelDescription) -> sp.Expr:
    """chi(s) = s^2 - sum (df/dx)(0) q(s) from the linearisation of the full model."""
    return NF.characteristic_from_linearisation(scaled_acceleration(desc), states(desc))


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
    diff = sp.simplify(sp.expand(chi - d.subs(dict(L.derived_parameters()))))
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


@cache
def imaginary_axis_polynomials(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """(R0, R1, I0, I1): D(i omega) = R0 + y R1 + i (I0 + y I1), polynomials in x and omega,
    written with c_ab = a + b and F_r = F k_f r_0 (the foot gain enters only through F_r)."""
    w = S.omega
    r0 = -w**2 - a_plus_b
    r1 = i0 = i1 = sp.Integer(0)
    sig = {"position": (1, 0), "velocity": (0, w), "acceleration": (-w**2, 0), "foot": (1, 0)}
    gain = {"position": S.P, "velocity": S.D, "acceleration": A_gain, "foot": S.F_r}
    for c in desc.channels:
        sre, sim = sig[c.signal]
        tn = sp.chebyshevt(c.delay, x_cos)
        un = sp.chebyshevu(c.delay - 1, x_cos)
        g = gain[c.signal]  # g (sre + i sim)(T_n - i y U_{n-1})
        r0 += g * sre * tn
        i0 += g * sim * tn
        r1 += g * sim * un
        i1 += -g * sre * un
    return tuple(sp.expand(e) for e in (r0, r1, i0, i1))


@cache
def elimination_polynomials(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """E1 = R0 I1 - I0 R1 and E2 = (R1^2 + I1^2)(1 - x^2) - (R0^2 + I0^2)."""
    r0, r1, i0, i1 = imaginary_axis_polynomials(desc)
    return (sp.expand(r0 * i1 - i0 * r1),
            sp.expand((r1**2 + i1**2) * (1 - x_cos**2) - (r0**2 + i0**2)))


@cache
def frequency_resultant_factors(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """The distinct factors, depending on omega, of Res_x(E1, E2) (in c_ab and F_r)."""
    e1, e2 = elimination_polynomials(desc)
    res = sp.resultant(e1, e2, x_cos)
    _, factors = sp.factor_list(res, S.omega)
    return tuple(sp.expand(f) for f, _ in factors if f.has(S.omega))


def _named(expr: sp.Expr) -> sp.Expr:
    return sp.expand(expr.subs(_NAMED))


def _genuine_at(desc: ModelDescription, factor: sp.Expr, subs: dict) -> bool | None:
    """Does a positive real root of ``factor`` give a root of D on the imaginary axis?"""
    poly = sp.Poly(factor.subs(subs), S.omega)
    roots = [r.real for r in np.roots([complex(c) for c in poly.all_coeffs()])
             if abs(r.imag) < 1e-7 * max(1, abs(r)) and r.real > 1e-9]
    if not roots:
        return None
    e1, e2 = elimination_polynomials(desc)
    for w in roots:
        c1 = sp.Poly(e1.subs(subs).subs(S.omega, w), x_cos).all_coeffs()
        for xr in np.roots([complex(c) for c in c1]):
            if abs(xr.imag) > 1e-7 or abs(xr.real) > 1 + 1e-9:
                continue
            xv = float(np.clip(xr.real, -1, 1))
            for yv in (np.sqrt(1 - xv**2), -np.sqrt(1 - xv**2)):
                theta = float(np.arctan2(yv, xv)) % (2 * np.pi)
                d = characteristic_function(desc).subs(subs).subs(
                    {S.lam: sp.I * w, S.tau: theta / w})
                if abs(complex(d)) < 1e-6 * (1 + w**2):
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


def _numeric_subs(vals: dict[str, float]) -> dict[sp.Symbol, float]:
    sym = {"kt": S.k_t, "mg": S.mg, "l": S.l, "JA": S.J_A, "kf": S.k_f, "alpha": S.alpha,
           "F": S.F, "P": S.P, "D": S.D, "A": A_gain}
    subs = {sym[k]: v for k, v in vals.items()}
    for name, expr in L.derived_parameters().items():
        subs[name] = float(expr.subs(subs))
    subs[a_plus_b] = subs[S.a] + subs[S.b]
    subs[S.F_r] = subs[S.F] * subs[S.k_f] * subs[S.r_0]
    return subs


@cache
def root_sensitivity(desc: ModelDescription) -> sp.Expr:
    """d lambda / d tau of a simple root of D (analogue of (19))."""
    d = characteristic_function(desc)
    return sp.simplify(-sp.diff(d, S.tau) / sp.diff(d, S.lam))


@cache
def hopf_coefficients_direct(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """(gamma, Delta) in the paper's scaled-time convention, by the independent route:
    gamma = i omega_c + tau_c d lambda/d tau; Delta = C(q, q, conj q)/(2 chi'(i Omega))."""
    par = dict(L.derived_parameters())
    dl = root_sensitivity(desc).subs(par).subs({S.lam: sp.I * S.omega_c, S.tau: S.tau_c})
    gamma = sp.I * S.omega_c + S.tau_c * dl
    cubic = NF.resonant_cubic_of(scaled_acceleration(desc), states(desc))
    return gamma, NF.cubic_coefficient(cubic, scaled_characteristic_function(desc))


def quantities(desc: ModelDescription) -> dict:
    """The evaluated expressions of a described model (physical parameters substituted), for
    :func:`derive.analysis.analyze_model`; same layout as :func:`derive.expressions.quantities`.
    Arguments after the parameters (k_t, mg, l, J_A, k_f, F, P, D, alpha, A)."""
    from derive.expressions import Quantity

    par = dict(L.derived_parameters())
    gamma, delta = hopf_coefficients_direct(desc)
    gamma_ms, delta_ms = hopf_coefficients_multiple_scales(desc)
    fpoly = sp.Poly(frequency_polynomial_grouped(desc), S.omega)
    e1, _ = elimination_polynomials(desc)
    grouped = (a_plus_b, S.F_r)
    return {
        **{f"frequency_coefficient_{i}": Quantity(c, grouped, "(17)-like",
                                                  f"coefficient {i} of the frequency polynomial")
           for i, c in enumerate(fpoly.all_coeffs())},
        "frequency_degree": Quantity(sp.Integer(fpoly.degree()), (), "(17)-like", "degree"),
        "a": Quantity(par[S.a], (), "after (7)", "a"),
        "b": Quantity(par[S.b], (), "after (7)", "b"),
        "F_r": Quantity(par[S.F_r], (), "after (23)", "F_r"),
        "E1": Quantity(e1, (x_cos, S.omega, *grouped), "elimination", "R0 I1 - I0 R1"),
        "characteristic": Quantity(characteristic_function(desc).subs(par), (S.lam, S.tau),
                                   "(8)-like", "D(lambda)"),
        "root_sensitivity": Quantity(root_sensitivity(desc).subs(par), (S.lam, S.tau),
                                     "(19)-like", "d lambda / d tau"),
        "gamma": Quantity(gamma_ms, (S.omega_c, S.tau_c), "(33)", "gamma (multiple scales)"),
        "Delta": Quantity(delta_ms, (S.omega_c, S.tau_c), "(33)", "Delta (multiple scales)"),
        "gamma_direct": Quantity(gamma, (S.omega_c, S.tau_c), "(19)", "gamma"),
        "Delta_direct": Quantity(delta, (S.omega_c, S.tau_c), "(8)", "Delta"),
        **_d_subdivision_quantities(desc),
        "scaled_rhs": Quantity(scaled_acceleration(desc), (*states(desc), S.tau), "(3)-like",
                               "d^2 phi/dT^2 of the full model, scaled time T = t/tau"),
    }


def _d_subdivision_quantities(desc: ModelDescription) -> dict:
    from derive.expressions import Quantity

    par = dict(L.derived_parameters())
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


# --- multiple scales for a description (the paper's (24)-(33), generalised) ------------------
_eps_h = sp.Symbol("h", positive=True)


@cache
def small_amplitude_equation(desc: ModelDescription) -> sp.Expr:
    """The analogue of (25) for a description: w_0 - f with f = L(x; tau_c) + eps mu_1
    dL/dtau(x; tau_c) + eps C_3(x; tau_c), L the linear and C_3 the cubic part of the full
    right-hand side (its quadratic part vanishes: sin and tanh are odd)."""
    f = scaled_acceleration(desc)
    sts = [x for x in states(desc) if x != state("w", 0)]
    scaled = f.subs({x: _eps_h * x for x in sts}, simultaneous=True)
    lin = sp.expand(sp.diff(scaled, _eps_h).subs(_eps_h, 0))
    quad = sp.simplify(sp.diff(scaled, _eps_h, 2).subs(_eps_h, 0))
    if quad != 0:
        raise ArithmeticError(f"model {desc.name}: unexpected quadratic terms")
    cub = sp.expand(sp.diff(scaled, _eps_h, 3).subs(_eps_h, 0) / 6)
    at_c = {S.tau: S.tau_c}
    return sp.expand(state("w", 0) - lin.subs(at_c)
                     - S.epsilon * S.mu_1 * sp.diff(lin, S.tau).subs(at_c)
                     - S.epsilon * cub.subs(at_c))


@cache
def hopf_coefficients_multiple_scales(desc: ModelDescription) -> tuple[sp.Expr, sp.Expr]:
    """(gamma, Delta) of R'(T_1) = gamma R mu_1 + Delta R^2 Rbar by the method of multiple
    scales of :mod:`derive.multiple_scales` ((26)-(32)), applied to the description's
    small-amplitude equation; the acceleration states w_n become d^2/dT^2 of the two-scale
    expansion at T - n."""
    from derive import multiple_scales as MS

    ansatz = {}
    for st in (*states(desc), state("w", 0)):
        n = int(st.name[2:])
        base = MS._two_scale(n)
        ansatz[st] = {"x": base, "v": MS._d_dt(base), "w": MS._d_dt(MS._d_dt(base))}[st.name[0]]
    expr = small_amplitude_equation(desc).subs(ansatz, simultaneous=True)
    first = MS._order(expr, 1)
    u, v = sp.symbols("u v", real=True)
    first = first.subs(MS.X1, sp.Lambda((u, v), 0)).doit()
    sec = sp.expand(MS._placeholders(MS._split_exponentials(first))).coeff(MS._z, 1)
    rdot = sec.coeff(MS._Rd)
    mu = sec.coeff(S.mu_1).coeff(MS._R)
    cubic = sec.coeff(MS._R, 2).coeff(MS._Rb)
    rest = sp.expand(sec - rdot * MS._Rd - mu * S.mu_1 * MS._R - cubic * MS._R**2 * MS._Rb)
    if rest != 0:
        raise ArithmeticError(f"model {desc.name}: secular terms beyond R', mu_1 R, R^2 Rbar")
    return -mu / rdot, -cubic / rdot
