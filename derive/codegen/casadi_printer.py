"""Printer of SymPy expressions as Python source building CasADi SX expressions."""

from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

_FUNCTIONS = ("sin", "cos", "tan", "tanh", "sinh", "cosh", "exp", "log", "atan2", "fabs")


class CasadiPrinter(PythonCodePrinter):
    """``sin`` -> ``ca.sin`` etc.; square roots -> ``ca.sqrt``; rationals as float quotients."""

    _kf = {name: f"ca.{name}" for name in _FUNCTIONS}

    def __init__(self, settings: dict | None = None) -> None:
        super().__init__({"fully_qualified_modules": True, **(settings or {})})
        self.known_functions = dict(self._kf)

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        return self._hprint_Pow(expr, rational=rational, sqrt="ca.sqrt")

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"{int(expr.p)}/{int(expr.q)}"

    def _print_Abs(self, expr: sp.Abs) -> str:
        return f"ca.fabs({self._print(expr.args[0])})"


_PRINTER = CasadiPrinter()


def casadi_code(expr: sp.Expr) -> str:
    """One Python expression (CasADi calls) for ``expr``."""
    return _PRINTER.doprint(expr)
