"""The C printer: exact strings for small expressions (layer 1 of the tests)."""

import sympy as sp

from derive.codegen.c_printer import c_code

x, y = sp.symbols("x y", real=True)


def test_small_powers_are_products():
    assert c_code(x**2) == "(x*x)"
    assert c_code(x**3 * y) == "(x*x*x)*y"
    assert c_code(1 / x**2) == "(1.0/(x*x))"
    assert c_code((x + y) ** 2) == "((x + y)*(x + y))"


def test_power_in_a_denominator_is_bracketed():
    assert c_code(y / x**2) == "y/(x*x)"


def test_rationals_and_integers_are_double():
    assert c_code(sp.Rational(1, 3) * x) == "(1.0/3.0)*x"
    assert c_code(sp.Rational(-2, 3) * x * y) == "-2.0/3.0*x*y"
    assert c_code(2 * x) == "2.0*x"


def test_roots_and_functions():
    assert c_code(sp.sqrt(x)) == "sqrt(x)"
    assert c_code(sp.tanh(x / y)) == "tanh(x/y)"
    assert c_code(x ** sp.Rational(3, 2)) == "pow(x, 3.0/2.0)"
