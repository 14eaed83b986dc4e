"""Stage 5 -- harmonic terms (15), (16), the octic frequency equation (17), the critical-delay
branches (18) and the crossing direction (19)."""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import symbols as S
from derive.paper import linear as L

#: placeholders for cos(omega tau), sin(omega tau) while (10), (11) are solved as a linear system
_C, _S = sp.symbols("C_r S_r", real=True)


@cache
def harmonic_terms() -> tuple[sp.Expr, sp.Expr]:
    """(15), (16): cos(omega tau) and sin(omega tau) solved from (10), (11).

    (10), (11) are linear in c = cos(omega tau), s = sin(omega tau); the solution is returned
    over the common denominator omega^4 - (D^2 - 2a - 2b) omega^2 - P^2 + (a + b)^2.
    """
    trig = {sp.cos(S.omega * S.tau): _C, sp.sin(S.omega * S.tau): _S}
    re, im = (sp.expand(e.subs(trig)) for e in L.imaginary_axis_parts())
    sol = sp.solve([re, im], [_C, _S], dict=True)[0]
    return sp.factor(sol[_C]), sp.factor(sol[_S])


@cache
def common_denominator() -> sp.Expr:
    """The determinant of the linear system (10), (11) in (cos, sin), monic in omega."""
    c, _ = harmonic_terms()
    den = sp.Poly(sp.denom(sp.together(c)), S.omega)
    return sp.expand(den.as_expr() / den.LC())


@cache
def frequency_polynomial() -> sp.Expr:
    """(17): F(omega) = omega^8 + alpha_1 omega^6 + ... + alpha_4, from cos^2 + sin^2 = 1.

    The numerator of cos^2 + sin^2 - 1 over (15), (16), made monic in omega.
    """
    c, s = harmonic_terms()
    num = sp.numer(sp.together(c**2 + s**2 - 1))
    poly = sp.Poly(sp.expand(num), S.omega)
    return sp.expand(poly.as_expr() / poly.LC())


@cache
def octic_coefficients() -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    """alpha_1 ... alpha_4 of (17): coefficients of omega^6, omega^4, omega^2, omega^0.

    Raises if the polynomial has odd powers or is not of degree 8 (it is a quartic in omega^2).
    """
    poly = sp.Poly(frequency_polynomial(), S.omega)
    if poly.degree() != 8 or any(poly.coeff_monomial(S.omega**n) != 0 for n in (1, 3, 5, 7)):
        raise ArithmeticError("(17) is not an even octic in omega")
    return tuple(sp.expand(poly.coeff_monomial(S.omega**n)) for n in (6, 4, 2, 0))  # type: ignore[return-value]


@cache
def frequency_quartic() -> sp.Expr:
    """(17) as a quartic in s = omega^2 (what the root finders work on)."""
    return sp.expand(frequency_polynomial().subs(S.omega, sp.sqrt(S.s)))


@cache
def critical_delay_branches() -> tuple[sp.Expr, sp.Expr]:
    """(18): tau_c on the branch k for sin(omega tau) >= 0 and for sin(omega tau) < 0.

    From cos(omega tau) = C_r of (15): omega tau = +-acos(C_r) + 2 k pi, the sign chosen by
    the sign of sin(omega tau) in (16).
    """
    c_r, _ = harmonic_terms()
    w = S.omega
    return (sp.acos(c_r) + 2 * S.k * sp.pi) / w, (2 * (S.k + 1) * sp.pi - sp.acos(c_r)) / w


@cache
def root_sensitivity() -> sp.Expr:
    """d lambda / d tau of a simple root of (8) by implicit differentiation (used in (19))."""
    d = L.characteristic_function()
    return sp.simplify(-sp.diff(d, S.tau) / sp.diff(d, S.lam))


@cache
def crossing_direction() -> sp.Expr:
    """(19): Re d lambda/d tau at lambda = i omega -- positive when the root pair moves right."""
    expr = sp.expand_complex(root_sensitivity().subs(S.lam, sp.I * S.omega))
    re, _ = expr.as_real_imag()
    return re


@cache
def crossing_sensitivity_re_im() -> tuple[sp.Expr, sp.Expr]:
    """Real and imaginary parts of d lambda/d tau at lambda = i omega."""
    expr = sp.expand_complex(root_sensitivity().subs(S.lam, sp.I * S.omega))
    return expr.as_real_imag()
