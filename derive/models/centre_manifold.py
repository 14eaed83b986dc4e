"""An independent route to gamma and Delta for any model (no multiple scales, no p_ijk).

For the scalar DDE x'' = f(states) in scaled time T = t/tau, with states x_n = x(T - n),
v_n = x'(T - n), w_n = x''(T - n):

* the characteristic function chi(s) = s^2 - sum_i (df/dx_i)(0) q_i(s) from the
  linearisation of f, q the exponential eigenfunction e^{sT} (:func:`eigenfunction`);
* Delta = C(q, q, conj q) / (2 chi'(i Omega)), Omega = omega_c tau_c: the resonant
  (e^{i Omega T}) part of the cubic nonlinearity, C the third derivative of the *full*
  right-hand side f (sin and tanh, not their truncations) at the equilibrium, projected by
  the derivative of chi (centre-manifold / harmonic-balance reduction).

:func:`derive.models.derivation.hopf_coefficients_direct` applies it to a model description;
:mod:`derive.paper.normal_form` applies it to the paper's (22).
"""

from __future__ import annotations

import sympy as sp

from derive import symbols as S

s_T = sp.Symbol("s_T")  # characteristic exponent in scaled time
_h1, _h3 = sp.symbols("h_1 h_3")


def eigenfunction(states: tuple[sp.Symbol, ...], sv: sp.Expr) -> dict[sp.Symbol, sp.Expr]:
    """x(T) = e^{s T}: each state x_n, v_n, w_n (x, dx/dT, d^2x/dT^2 at T - n) as a multiple
    of e^{s T}: s^p e^{-n s} (p = 0, 1, 2)."""
    out = {}
    for st in states:
        kind, _, n = st.name.partition("_")
        out[st] = sv ** {"x": 0, "v": 1, "w": 2}[kind] * sp.exp(-int(n) * sv)
    return out


def characteristic_from_linearisation(f: sp.Expr, states: tuple[sp.Symbol, ...]) -> sp.Expr:
    """chi(s) = s^2 - sum_i (df/dx_i)(0) q_i(s) for the scaled DDE x'' = f(states)."""
    zero = {x: 0 for x in states}
    lin = sum(sp.diff(f, x).subs(zero) * qx for x, qx in eigenfunction(states, s_T).items())
    return sp.simplify(s_T**2 - lin)


def resonant_cubic(f: sp.Expr, states: tuple[sp.Symbol, ...]) -> sp.Expr:
    """C(q, q, conj q) = d^3 f(h1 q + h3 conj q) / dh1^2 dh3 at 0, s = i omega_c tau_c, for the
    scaled right-hand side f (with tau) of any model.

    The conjugate eigenfunction is taken as the same expression at s -> -s (all parameters
    are real), so no complex conjugation of symbols is needed.
    """
    f = f.subs(S.tau, S.tau_c)
    sv = sp.I * S.omega_c * S.tau_c
    q, qb = eigenfunction(states, sv), eigenfunction(states, -sv)
    g = f.subs({x: _h1 * q[x] + _h3 * qb[x] for x in q}, simultaneous=True)
    return sp.diff(g, _h1, 2, _h3, 1).subs({_h1: 0, _h3: 0})


def projection_denominator(chi: sp.Expr) -> sp.Expr:
    """2 chi'(i Omega), Omega = omega_c tau_c: the denominator of Delta."""
    return 2 * sp.diff(chi, s_T).subs({S.tau: S.tau_c, s_T: sp.I * S.omega_c * S.tau_c})


def cubic_coefficient(cubic: sp.Expr, chi: sp.Expr) -> sp.Expr:
    """Delta = C(q, q, conj q) / (2 chi'(i Omega)), Omega = omega_c tau_c."""
    return cubic / projection_denominator(chi)


# --- to fifth order: the second Lyapunov coefficient ----------------------------------------
# The normal form on the centre manifold at the Hopf point (tau = tau_c), in scaled time:
#     z' = z g(|z|^2),  g(r) = i Omega + c_1 r + c_2 r^2,
# and the solution on the manifold x(T) = H(z(T), conj z(T)) with H = z + conj z + h_30 z^3 +
# h_03 conj z^3 + (fifth-order terms).  h_21 (and h_32) multiply resonant monomials, on which
# the linear operator vanishes (chi(i Omega) = 0): they are free, and set to 0 (the
# normalisation of the multiple scales too: x_0 = R e^{i Omega T_0} + conj, R = z e^{-i Omega T}).
# A delayed state is H at the *delayed* point of the normal-form flow: ln z(T - n) = ln z -
# int_{T-n}^{T} g(r(s)) ds with r' = 2 Re g(r) r, i.e. to fifth order
#     z(T - n) = z e^{-i n Omega} exp(-c_1 n r + (c_1 Re c_1 n^2 - c_2 n) r^2),
# and its derivatives are Lie derivatives along the flow.  x'' = f(states) is then an identity
# between polynomials in z, conj z: the coefficient of z^3 gives h_30 (chi(3 i Omega) h_30 =
# ...), that of z^2 conj z gives c_1 (= Delta of the direct route), that of z^3 conj z^2 gives
# c_2.  At a Bautin point (Re c_1 = 0) Re c_2 does not depend on the normalisation; the
# amplitude rho of phi (x ~ rho cos, rho = 2|z|) obeys
#     rho' = rho (Re gamma mu + Re c_1 rho^2/4 + Re c_2 rho^4/16).
z_nf, zb_nf = sp.symbols("z zbar")  # z and conj z (independent symbols)
c1_nf, c1b_nf, c2_nf, c2b_nf = sp.symbols("c_1 cbar_1 c_2 cbar_2")
h30_nf, h03_nf = sp.symbols("h_30 h_03")
_u = sp.Symbol("u")  # e^{-i Omega}; 1/u = e^{i Omega}
_ORDER = 5

Poly2 = dict  # {(j, k): coefficient of z^j conj z^k}, degrees j + k <= _ORDER


def _mul(a: Poly2, b: Poly2) -> Poly2:
    out: Poly2 = {}
    for (j1, k1), ca in a.items():
        for (j2, k2), cb in b.items():
            if j1 + k1 + j2 + k2 <= _ORDER:
                key = (j1 + j2, k1 + k2)
                out[key] = out.get(key, 0) + ca * cb
    return out


def _add(*ps: Poly2, scale: sp.Expr = 1) -> Poly2:
    out: Poly2 = {}
    for p in ps:
        for key, c in p.items():
            out[key] = out.get(key, 0) + scale * c
    return out


def _scale(p: Poly2, s: sp.Expr) -> Poly2:
    return {k: s * c for k, c in p.items()}


def _lie(p: Poly2) -> Poly2:
    """d/dT of p(z(T), conj z(T)) along z' = z g(r), conj z' = conj z conj g(r)."""
    omega = sp.Symbol("Omega_nf")
    out: Poly2 = {}
    for (j, k), c in p.items():
        # d(z^j zb^k) = z^j zb^k (j g + k gbar), g = i Omega + c1 r + c2 r^2
        terms = {(0, 0): sp.I * omega * (j - k), (1, 1): j * c1_nf + k * c1b_nf,
                 (2, 2): j * c2_nf + k * c2b_nf}
        for (a, b), t in terms.items():
            if j + k + a + b <= _ORDER and t != 0:
                key = (j + a, k + b)
                out[key] = out.get(key, 0) + c * t
    return out


def _delayed_point(n: int) -> tuple[Poly2, Poly2]:
    """(z(T - n), conj z(T - n)) as polynomials in z, conj z (fifth order)."""
    re_c1 = (c1_nf + c1b_nf) / 2
    a, b = -c1_nf * n, c1_nf * re_c1 * n**2 - c2_nf * n
    ab, bb = -c1b_nf * n, c1b_nf * re_c1 * n**2 - c2b_nf * n
    zn = {(1, 0): _u**n, (2, 1): _u**n * a, (3, 2): _u**n * (b + a**2 / 2)}
    zbn = {(0, 1): _u**-n, (1, 2): _u**-n * ab, (2, 3): _u**-n * (bb + ab**2 / 2)}
    return zn, zbn


def _compose(h: Poly2, zn: Poly2, zbn: Poly2) -> Poly2:
    """h(zn, zbn), truncated."""
    powers_z, powers_zb = [{(0, 0): sp.Integer(1)}], [{(0, 0): sp.Integer(1)}]
    for _ in range(_ORDER):
        powers_z.append(_mul(powers_z[-1], zn))
        powers_zb.append(_mul(powers_zb[-1], zbn))
    out: Poly2 = {}
    for (j, k), c in h.items():
        out = _add(out, _scale(_mul(powers_z[j], powers_zb[k]), c))
    return out


def _state_values(states: tuple[sp.Symbol, ...]) -> dict[sp.Symbol, Poly2]:
    """Each state x_n, v_n, w_n of H(z(T - n)) (its 0, 1, 2 Lie derivatives at the delayed
    point) as a polynomial in z, conj z."""
    h: Poly2 = {(1, 0): sp.Integer(1), (0, 1): sp.Integer(1), (3, 0): h30_nf, (0, 3): h03_nf}
    derivs = [h, _lie(h), _lie(_lie(h))]
    out = {}
    for st in states:
        kind, _, n = st.name.partition("_")
        zn, zbn = _delayed_point(int(n))
        out[st] = _compose(derivs["xvw".index(kind)], zn, zbn)
    return out


def _taylor_parts(f: sp.Expr, states: tuple[sp.Symbol, ...]
                  ) -> list[dict[tuple[int, ...], sp.Expr]]:
    """[f_1, f_3, f_5]: the homogeneous parts of degree 1, 3, 5 of f in the states (f odd), as
    {exponents of the states: coefficient}.

    Each function application g(a) of f whose argument a is linear in the states, zero at the
    equilibrium (sin x_0, tanh(u/alpha)), is replaced by its Taylor polynomial in a to fifth
    order (derivatives of g alone, not of the whole of f: seconds less a model); other
    applications, if any, by differentiating f along eps * states."""
    t = sp.Dummy("t")
    zero = {x: 0 for x in states}
    generic = False
    named: dict[sp.Symbol, sp.Expr] = {}

    def taylor(app: sp.Expr) -> sp.Expr:
        nonlocal generic
        (arg,) = app.args
        if sp.simplify(arg.subs(zero)) != 0 or any(
                sp.diff(arg, x, y) != 0 for x in states for y in states):
            generic = True
            return app
        # the argument's coefficients as symbols while expanding its powers (cheap)
        linear = 0
        for x in states:
            a = sp.diff(arg, x)
            if a != 0:
                sym = sp.Symbol(f"a_nf{len(named)}")
                named[sym] = a
                linear += sym * x
        g = app.func(t)
        return sp.Add(*[sp.diff(g, t, k).subs(t, 0) / sp.factorial(k) * linear**k
                        for k in range(_ORDER + 1)])

    poly = f.replace(lambda e: isinstance(e, sp.Function) and len(e.args) == 1
                     and e.args[0].has(*states), taylor)
    if not generic and not any(isinstance(e, sp.Function) and e.has(*states)
                               for e in sp.preorder_traversal(poly)):
        terms = sp.Poly(sp.expand(poly), *states).terms()
        return [{m: c.xreplace(named) for m, c in terms if sum(m) == k} for k in (1, 3, 5)]
    eps = sp.Symbol("eps_nf")
    scaled = f.subs({x: eps * x for x in states}, simultaneous=True)
    return [dict(sp.Poly(sp.expand(sp.diff(scaled, eps, k).subs(eps, 0) / sp.factorial(k)),
                         *states).terms()) for k in (1, 3, 5)]


def _evaluate(poly: dict[tuple[int, ...], sp.Expr], states: tuple[sp.Symbol, ...],
              values: dict[sp.Symbol, Poly2], wanted: set[tuple[int, int]],
              placeholders: dict[sp.Expr, sp.Symbol]) -> dict[tuple[int, int], sp.Expr]:
    """The coefficients ``wanted`` of a polynomial in the states at the state polynomials,
    the polynomial's coefficients replaced by symbols (``placeholders``: coefficient ->
    symbol), so that the expansion is in the normal-form symbols only."""
    out = {w: sp.Integer(0) for w in wanted}
    for monom, coeff in poly.items():
        coeff = placeholders.setdefault(coeff, sp.Symbol(f"k_nf{len(placeholders)}"))
        prod: Poly2 = {(0, 0): sp.Integer(1)}
        for st, e in zip(states, monom, strict=True):
            for _ in range(e):
                prod = _mul(prod, values[st])
        for w in wanted:
            if w in prod:
                out[w] += coeff * prod[w]
    return out


def fifth_order_normal_form(f: sp.Expr, states: tuple[sp.Symbol, ...]
                            ) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(h_30, c_1, c_2) of the normal form above for the scaled DDE x'' = f(states) at
    tau = tau_c, s = i Omega, Omega = omega_c tau_c:

    * h_30 in the physical parameters, omega_c and tau_c;
    * c_1 likewise (equal to C(q, q, conj q)/(2 chi'(i Omega)), :func:`cubic_coefficient`);
    * c_2 in those and the symbols c_1, cbar_1 (conj c_1), h_30, h_03 (conj h_30)
      (:data:`c1_nf`, ...): evaluate with the numbers of the first two.
    """
    f = f.subs(S.tau, S.tau_c)
    omega = S.omega_c * S.tau_c
    f1, f3, f5 = _taylor_parts(f, states)
    values = _state_values(states)
    lhs = _lie(_lie({(1, 0): sp.Integer(1), (0, 1): sp.Integer(1), (3, 0): h30_nf,
                     (0, 3): h03_nf}))
    wanted = {(3, 0), (2, 1), (3, 2)}
    rhs = {w: sp.Integer(0) for w in wanted}
    placeholders: dict[sp.Expr, sp.Symbol] = {}
    for part in (f1, f3, f5):
        for w, v in _evaluate(part, states, values, wanted, placeholders).items():
            rhs[w] += v
    eq = {w: sp.expand(lhs.get(w, 0) - rhs[w]) for w in wanted}
    back = {sp.Symbol("Omega_nf"): omega, _u: sp.exp(-sp.I * omega),
            **{sym: coeff for coeff, sym in placeholders.items()}}

    def linear(e: sp.Expr, unknown: sp.Symbol) -> sp.Expr:
        k = e.coeff(unknown)
        rest = sp.expand(e - k * unknown)
        if rest.has(unknown):
            raise ArithmeticError(f"the normal form is not linear in {unknown}")
        return (-rest / k).xreplace(back)

    return linear(eq[(3, 0)], h30_nf), linear(eq[(2, 1)], c1_nf), linear(eq[(3, 2)], c2_nf)
