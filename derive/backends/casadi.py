"""The ``casadi`` backend: a model's generated CasADi functions, evaluated numerically.

The generated module ``<name>_casadi.py`` (:func:`derive.backends.build.generated_module`)
has one builder per closed form; each ``casadi.Function`` is built once per process and takes
(p, A, arguments...), p the nine physical parameters of :func:`pvec`.  The root solving is
the Python walk of :class:`derive.backends.ClosedForms` on these functions.
"""

from __future__ import annotations

import casadi as ca

from derive.analysis import HopfCoefficients
from derive.backends import ClosedForms, finite
from derive.backends.build import generated_module
from derive.models import ModelDescription
from derive.parameters import PhysicalParameters


def pvec(p: PhysicalParameters) -> list[float]:
    """The parameter vector of the generated CasADi functions."""
    return [p.kt, p.mg, p.l, p.JA, p.kf, p.F, p.P, p.D, p.alpha]


def floats(out: object) -> list[float]:
    if isinstance(out, (list, tuple)):
        return [float(x) for x in out]
    return [float(out)]


class CasadiBackend(ClosedForms):
    """The generated CasADi functions of one model description."""

    name = "casadi"

    def __init__(self, model: ModelDescription) -> None:
        self.model = model
        self.module = generated_module(model, "_casadi")
        self._fns: dict[str, ca.Function] = {}

    def function(self, name: str) -> ca.Function:
        """The casadi.Function of the generated builder ``name`` (built once)."""
        if name not in self._fns:
            self._fns[name] = self.module.BUILDERS[name]()
        return self._fns[name]

    def call(self, name: str, p: PhysicalParameters, A: float, *args: float) -> list[float]:
        return floats(self.function(name)(pvec(p), A, *args))

    def derived_parameters(self, p: PhysicalParameters, A: float
                           ) -> tuple[float, float, float, float]:
        a, b, r0, fr = self.call("derived_parameters", p, A)
        return a, b, r0, fr

    def frequency_coefficients(self, p: PhysicalParameters, A: float) -> list[float]:
        return self.call("frequency_coefficients", p, A)

    def elimination_coefficients(self, p: PhysicalParameters, A: float, w: float
                                 ) -> list[float]:
        return self.call("elimination_coefficients", p, A, w)

    def axis_polynomials(self, p: PhysicalParameters, A: float, w: float, x: float
                         ) -> list[float]:
        return self.call("axis_polynomials", p, A, w, x)

    def on_axis(self, p: PhysicalParameters, A: float, w: float, t: float) -> list[float]:
        return self.call("characteristic_on_axis", p, A, w, t)

    def root_sensitivity(self, p: PhysicalParameters, A: float, tau: float,
                         lam: complex) -> complex:
        re, im = self.call("root_sensitivity", p, A, tau, lam.real, lam.imag)
        return complex(re, im)

    def zero_delay(self, p: PhysicalParameters, A: float) -> tuple[float, float, float]:
        c2, c1, c0 = finite(self.call("zero_delay_polynomial", p, A), "D at tau = 0")
        return c2, c1, c0

    def hopf_coefficients(self, p: PhysicalParameters, A: float, omega_c: float,
                          tau_c: float) -> HopfCoefficients:
        g_re, g_im, d_re, d_im = self.call("hopf_coefficients", p, A, omega_c, tau_c)
        gd_re, gd_im, dd_re, dd_im = self.call("hopf_coefficients_direct", p, A, omega_c, tau_c)
        return HopfCoefficients(complex(g_re, g_im), complex(d_re, d_im),
                                complex(gd_re, gd_im), complex(dd_re, dd_im))

    def delta_split(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                    ) -> tuple[complex, complex]:
        g_re, g_im, s_re, s_im = self.call("delta_split", p, A, omega_c, tau_c)
        return complex(g_re, g_im), complex(s_re, s_im)

    def bautin_closed_form(self, re_delta_geometric: float, re_delta_saturation: float
                           ) -> float:
        (value,) = floats(self.function("alpha_bautin")(re_delta_geometric,
                                                        re_delta_saturation))
        return value
