"""The C99 printer of the generated library: SymPy's C99 printer with embedded-friendly powers.

Differences from :class:`sympy.printing.c.C99CodePrinter`:
  * small integer powers are written as products (``x*x*x``), negative ones as ``1.0/(...)``,
    so no ``pow`` call is emitted for them (faster, and exact for squares);
  * rational numbers are printed as ``(p.0/q.0)``;
  * floats are printed with 17 significant digits (round-trip exact in double).

Two precisions from the same expressions (:data:`PRECISIONS`): ``"double"`` (plain literals,
``sin``, ``sqrt``...) and ``"float"`` (``f``-suffixed literals and the ``f`` variants of libm,
``sinf``, ``sqrtf``...: no double operation anywhere, the code compiles with
``-Wdouble-promotion``).  A float literal keeps the 17 digits: the compiler rounds the
decimal once, to the nearest float.
"""

from __future__ import annotations

import sympy as sp
from sympy.codegen.ast import float32, real
from sympy.printing.c import C99CodePrinter

#: powers x**n with |n| <= this are written as products
MAX_PRODUCT_POWER = 8
#: precision -> (C type, literal suffix, libm function suffix)
PRECISIONS: dict[str, tuple[str, str, str]] = {
    "double": ("double", "", ""),
    "float": ("float", "f", "f"),
}


class BalanceCPrinter(C99CodePrinter):
    """C99 printer for embedded code (no complex.h, no pow for small n), in one precision."""

    def __init__(self, settings: dict | None = None, precision: str = "double") -> None:
        extra = {"type_aliases": {real: float32}} if precision == "float" else {}
        super().__init__({"full_prec": True, **extra, **(settings or {})})
        self.ctype, self.suffix, self.fsuffix = PRECISIONS[precision]

    def _lit(self, text: str) -> str:
        return text + self.suffix

    def _print_Pow(self, expr: sp.Pow) -> str:
        base, exp = expr.base, expr.exp
        if exp.is_Integer and 0 < abs(int(exp)) <= MAX_PRODUCT_POWER:
            n = int(exp)
            b = self.parenthesize(base, 100)  # always bracket compound bases
            prod = "*".join([b] * abs(n))
            if abs(n) > 1:
                prod = f"({prod})"
            return prod if n > 0 else f"({self._lit('1.0')}/{prod})"
        if exp == sp.Rational(1, 2):
            return f"sqrt{self.fsuffix}({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"{self._lit('1.0')}/sqrt{self.fsuffix}({self._print(base)})"
        return super()._print_Pow(expr)

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"{self._lit(f'{int(expr.p)}.0')}/{self._lit(f'{int(expr.q)}.0')}"

    def _print_Integer(self, expr: sp.Integer) -> str:
        return self._lit(f"{int(expr)}.0")

    def _print_Float(self, expr: sp.Float) -> str:
        return self._lit(repr(float(expr)))

    def _print_Relational(self, expr: sp.Basic) -> str:
        """x == 0 and x != 0 as fabs(x) <= 0 and !(fabs(x) <= 0): the same truth table, NaN
        included, without an exact floating comparison (-Wfloat-equal, MISRA C:2012 Dir
        1.1 / rule 13.x practice)."""
        if expr.rel_op in ("==", "!=") and expr.rhs == 0:
            test = f"fabs{self.fsuffix}({self._print(expr.lhs)}) <= {self._lit('0.0')}"
            return test if expr.rel_op == "==" else f"!({test})"
        return super()._print_Relational(expr)


_PRINTERS = {p: BalanceCPrinter(precision=p) for p in PRECISIONS}


def c_code(expr: sp.Basic, precision: str = "double") -> str:
    """One C expression (no assignment) for ``expr`` in ``precision`` (see :data:`PRECISIONS`)."""
    return _PRINTERS[precision].doprint(expr)


def c_literal(text: str, precision: str = "double") -> str:
    """A floating literal such as ``"0.0"`` in ``precision`` (``"0.0f"`` in float)."""
    return text + PRECISIONS[precision][1]
