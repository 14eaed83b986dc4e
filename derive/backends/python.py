"""The ``python`` backend: the derived expressions of a model, lambdified with numpy.

The derivation comes from the disk cache (:func:`derive.cache.model_quantities`); each
quantity is lambdified on first use (common subexpressions shared, ``cse=True``).  Arguments
are the physical parameters (k_t, mg, l, J_A, k_f, F, P, D, alpha), the acceleration gain A,
then the quantity's own arguments.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import sympy as sp

from derive import symbols as S
from derive.analysis import HopfCoefficients
from derive.backends import ClosedForms, finite
from derive.cache import fifth_order_quantities, model_quantities
from derive.models import ModelDescription
from derive.models.description import A_gain
from derive.parameters import PhysicalParameters

#: the parameter arguments of every lambdified quantity
ARGS = (*S.PHYSICAL, A_gain)


def values(p: PhysicalParameters, A: float) -> list[np.float64]:
    return [np.float64(v) for v in (p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha, A)]


class PythonBackend(ClosedForms):
    """Lambdified SymPy of one model description."""

    name = "python"

    def __init__(self, model: ModelDescription) -> None:
        self.model = model
        self.quantities = model_quantities(model)
        self._fns: dict[str, Callable[..., Any]] = {}
        self._fifth: tuple[Callable[..., Any], ...] | None = None

    def function(self, *names: str) -> Callable[..., Any]:
        """numpy function f(k_t, mg, l, J_A, k_f, F, P, D, alpha, A, *args) of a quantity, or
        of several with the same arguments (then it returns a tuple, sharing their common
        subexpressions)."""
        if names not in self._fns:
            qs = [self.quantities[n] for n in names]
            if any(q.args != qs[0].args for q in qs):
                raise ValueError(f"{names} do not take the same arguments")
            expr = qs[0].expr if len(qs) == 1 else tuple(q.expr for q in qs)
            self._fns[names] = sp.lambdify((*ARGS, *qs[0].args), expr, modules="numpy",
                                           cse=True)
        return self._fns[names]

    def evaluate(self, name: str | tuple[str, ...], p: PhysicalParameters, A: float,
                 *args: Any) -> Any:
        """A quantity (or a tuple of them) with numpy semantics (division by zero gives
        inf/nan, which the callers check, instead of raising)."""
        names = (name,) if isinstance(name, str) else name
        with np.errstate(all="ignore"):
            return self.function(*names)(*values(p, A), *args)

    def derived_parameters(self, p: PhysicalParameters, A: float
                           ) -> tuple[float, float, float, float]:
        a, b, r0, fr = (float(v) for v in self.evaluate(("a", "b", "r_0", "F_r"), p, A))
        return a, b, r0, fr

    def _grouped(self, p: PhysicalParameters, A: float) -> tuple[float, float]:
        a, b, _, fr = self.derived_parameters(p, A)
        return a + b, fr

    def _coefficients(self, kind: str) -> tuple[str, ...]:
        deg = int(self.quantities[f"{kind}_degree"].expr)
        return tuple(f"{kind}_coefficient_{i}" for i in range(deg + 1))

    def frequency_coefficients(self, p: PhysicalParameters, A: float) -> list[float]:
        g = self._grouped(p, A)
        return [float(c) for c in self.evaluate(self._coefficients("frequency"), p, A, *g)]

    def elimination_coefficients(self, p: PhysicalParameters, A: float, w: float
                                 ) -> list[float]:
        g = self._grouped(p, A)
        return [float(c) for c in self.evaluate(self._coefficients("elimination"), p, A, w, *g)]

    def axis_polynomials(self, p: PhysicalParameters, A: float, w: float, x: float
                         ) -> list[float]:
        g = self._grouped(p, A)
        return [float(v) for v in self.evaluate(("axis_R0", "axis_R1", "axis_I0", "axis_I1"),
                                                p, A, x, w, *g)]

    def characteristic(self, p: PhysicalParameters, A: float, lam: complex, tau: float
                       ) -> tuple[complex, complex, complex]:
        """(D, dD/dlambda, dD/dtau) at a complex lambda."""
        d, d_lam, d_tau = self.evaluate(
            ("characteristic", "characteristic_d_lambda", "characteristic_d_tau"), p, A,
            np.complex128(lam), tau)
        return complex(d), complex(d_lam), complex(d_tau)

    def on_axis(self, p: PhysicalParameters, A: float, w: float, t: float) -> list[float]:
        d, d_lam, d_tau = self.characteristic(p, A, 1j * w, t)
        d_w = 1j * d_lam  # d/d omega of D(i omega)
        return [d.real, d.imag, d_w.real, d_w.imag, d_tau.real, d_tau.imag]

    def root_sensitivity(self, p: PhysicalParameters, A: float, tau: float,
                         lam: complex) -> complex:
        return complex(self.evaluate("root_sensitivity", p, A, np.complex128(lam), tau))

    def zero_delay(self, p: PhysicalParameters, A: float) -> tuple[float, float, float]:
        c2, c1, c0 = finite([float(v) for v in self.evaluate(
            ("zero_delay_c2", "zero_delay_c1", "zero_delay_c0"), p, A)], "D at tau = 0")
        return c2, c1, c0

    def hopf_coefficients(self, p: PhysicalParameters, A: float, omega_c: float,
                          tau_c: float) -> HopfCoefficients:
        def ev(name: str) -> complex:
            return complex(self.evaluate(name, p, A, omega_c, tau_c))

        rdot = ev("secular_rdot")
        sens = self.root_sensitivity(p, A, tau_c, 1j * omega_c)
        return HopfCoefficients(
            gamma=-ev("secular_mu") / rdot, delta=-ev("secular_cubic") / rdot,
            gamma_direct=1j * omega_c + tau_c * sens,
            delta_direct=ev("resonant_cubic") / ev("projection_denominator"))

    def delta_split(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                    ) -> tuple[complex, complex]:
        rdot, cub_g, cub_s = (complex(v) for v in self.evaluate(
            ("secular_rdot", "secular_cubic_geometric", "secular_cubic_saturation"), p, A,
            omega_c, tau_c))
        return -cub_g / rdot, -cub_s / rdot

    def bautin_closed_form(self, re_delta_geometric: float, re_delta_saturation: float
                           ) -> float:
        return float(self.function("alpha_bautin")(*values(PhysicalParameters(), 0.0),
                                                   re_delta_geometric, re_delta_saturation))

    def normal_form_fifth_order(self, p: PhysicalParameters, A: float, omega_c: float,
                                tau_c: float) -> tuple[complex, complex]:
        """(c_1, c_2) of z' = z (i Omega + c_1 |z|^2 + c_2 |z|^4) on the centre manifold at
        this Hopf point (scaled time; c_1 = Delta): the fifth-order normal form, derived on
        first use (:func:`derive.cache.fifth_order_quantities`)."""
        if self._fifth is None:
            q = fifth_order_quantities(self.model)
            self._fifth = tuple(
                sp.lambdify((*ARGS, *q[n].args), q[n].expr, modules="numpy", cse=True)
                for n in ("normal_form_h30", "normal_form_c1", "normal_form_c2"))
        fh, f1, f2 = self._fifth
        with np.errstate(all="ignore"):
            args = (*values(p, A), omega_c, tau_c)
            h30, c1 = complex(fh(*args)), complex(f1(*args))
            c2 = complex(f2(*args, c1, c1.conjugate(), h30, h30.conjugate()))
        return c1, c2
