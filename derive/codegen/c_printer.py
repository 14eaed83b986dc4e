"""The C99 printer of the generated library: SymPy's C99 printer with embedded-friendly powers.

Differences from :class:`sympy.printing.c.C99CodePrinter`:
  * small integer powers are written as products (``x*x*x``), negative ones as ``1.0/(...)``,
    so no ``pow`` call is emitted for them (faster, and exact for squares);
  * rational numbers are printed as ``(p.0/q.0)`` in double precision;
  * floats are printed with 17 significant digits (round-trip exact).
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter

#: powers x**n with |n| <= this are written as products
MAX_PRODUCT_POWER = 8


class BalanceCPrinter(C99CodePrinter):
    """C99 printer for double-precision embedded code (no complex.h, no pow for small n)."""

    def __init__(self, settings: dict | None = None) -> None:
        super().__init__({"full_prec": True, **(settings or {})})

    def _print_Pow(self, expr: sp.Pow) -> str:
        base, exp = expr.base, expr.exp
        if exp.is_Integer and 0 < abs(int(exp)) <= MAX_PRODUCT_POWER:
            n = int(exp)
            b = self.parenthesize(base, 100)  # always bracket compound bases
            prod = "*".join([b] * abs(n))
            if abs(n) > 1:
                prod = f"({prod})"
            return prod if n > 0 else f"(1.0/{prod})"
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"1.0/sqrt({self._print(base)})"
        return super()._print_Pow(expr)

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"{int(expr.p)}.0/{int(expr.q)}.0"

    def _print_Integer(self, expr: sp.Integer) -> str:
        return f"{int(expr)}.0"

    def _print_Float(self, expr: sp.Float) -> str:
        return repr(float(expr))


_PRINTER = BalanceCPrinter()


def c_code(expr: sp.Expr) -> str:
    """One C expression (no assignment) for ``expr``."""
    return _PRINTER.doprint(expr)
