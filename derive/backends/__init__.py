"""One interface, three implementations: how a model's derived quantities are evaluated.

* ``python`` (:mod:`.python`): the SymPy derivation (from the disk cache), lambdified;
* ``casadi`` (:mod:`.casadi`): the model's generated CasADi functions;
* ``c`` (:mod:`.c`): the model's generated C library with the hand-written runtime, compiled
  on first use (:mod:`.build`).

Each backend gives what :func:`derive.analysis.analyze` needs (the
:class:`derive.analysis.Backend` protocol): derived parameters, unstable roots at zero delay,
the crossings, gamma and Delta, the split Delta = Delta_g + Delta_s/alpha^2 and the torque
limit alpha_B of the Bautin point (``delta_split``, ``alpha_bautin``).  :class:`ClosedForms`
holds what the python and casadi backends share: the crossing walk of
:class:`derive.analysis.PolynomialCrossings` over their closed forms.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from typing import Any

from derive.analysis import (
    Crossing,
    HopfCoefficients,
    PolynomialCrossings,
    delay_free_unstable_count,
)
from derive.models import ModelDescription
from derive.parameters import PhysicalParameters

BACKENDS = ("python", "c", "casadi")


class ClosedForms:
    """The crossings and the zero-delay count from a backend's closed forms.

    A subclass gives ``frequency_coefficients``, ``elimination_coefficients``,
    ``axis_polynomials`` (R0, R1, I0, I1 at (omega, x)), ``on_axis``
    (Re D, Im D, d/d omega and d/d tau of both, at lambda = i omega), ``root_sensitivity``
    (d lambda/d tau at a complex lambda) and ``zero_delay`` ((c2, c1, c0) of D at tau = 0).
    """

    name: str
    model: ModelDescription

    def frequency_coefficients(self, p: PhysicalParameters, A: float) -> list[float]:
        raise NotImplementedError

    def elimination_coefficients(self, p: PhysicalParameters, A: float, w: float
                                 ) -> list[float]:
        raise NotImplementedError

    def axis_polynomials(self, p: PhysicalParameters, A: float, w: float, x: float
                         ) -> list[float]:
        raise NotImplementedError

    def on_axis(self, p: PhysicalParameters, A: float, w: float, t: float) -> list[float]:
        raise NotImplementedError

    def root_sensitivity(self, p: PhysicalParameters, A: float, tau: float,
                         lam: complex) -> complex:
        raise NotImplementedError

    def zero_delay(self, p: PhysicalParameters, A: float) -> tuple[float, float, float]:
        raise NotImplementedError

    def unstable_roots_at_zero_delay(self, p: PhysicalParameters, A: float) -> int:
        c2, c1, c0 = self.zero_delay(p, A)
        return delay_free_unstable_count(
            c2, c1, c0, lambda w: self.root_sensitivity(p, A, 0.0, 1j * w).real)

    def crossings(self, p: PhysicalParameters, A: float, tau_max: float) -> list[Crossing]:
        return PolynomialCrossings(
            frequency_coefficients=lambda: self.frequency_coefficients(p, A),
            elimination_coefficients=lambda w: self.elimination_coefficients(p, A, w),
            axis_polynomials=lambda w, x: self.axis_polynomials(p, A, w, x),
            on_axis=lambda w, t: self.on_axis(p, A, w, t),
            sensitivity=lambda w, t: self.root_sensitivity(p, A, t, 1j * w).real,
        ).walk(tau_max)

    def hopf_coefficients(self, p: PhysicalParameters, A: float, omega_c: float,
                          tau_c: float) -> HopfCoefficients:
        raise NotImplementedError

    def delta_split(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                    ) -> tuple[complex, complex]:
        """(Delta_g, Delta_s): Delta = Delta_g + Delta_s/alpha^2 (multiple scales)."""
        raise NotImplementedError

    def alpha_bautin(self, p: PhysicalParameters, A: float, omega_c: float, tau_c: float
                     ) -> float | None:
        """alpha_B (Nm) where Re Delta = A + B/alpha^2 vanishes at this Hopf point (the
        torque limit of p is not used), None where there is none."""
        g, s = self.delta_split(p, A, omega_c, tau_c)
        return bautin_or_none(g.real, s.real, self.bautin_closed_form)

    def bautin_closed_form(self, re_delta_geometric: float, re_delta_saturation: float
                           ) -> float:
        raise NotImplementedError


def bautin_or_none(re_delta_geometric: float, re_delta_saturation: float,
                   closed_form: Callable[[float, float], float]) -> float | None:
    """alpha_B = sqrt(-B/A) by a backend's closed form, or None where A B >= 0 (Re Delta =
    A + B/alpha^2 keeps one sign for every alpha: no Bautin point) or a part is not finite."""
    a, b = re_delta_geometric, re_delta_saturation
    if not (math.isfinite(a) and math.isfinite(b) and a * b < 0):
        return None
    value = float(closed_form(a, b))
    return value if math.isfinite(value) and value > 0 else None


def finite(values: list[float], what: str) -> list[float]:
    """``values``, or an ArithmeticError naming ``what`` if one is not finite."""
    if not all(math.isfinite(v) for v in values):
        raise ArithmeticError(f"{what} is not finite for these parameters")
    return values


@cache
def get_backend(name: str, model: ModelDescription) -> Any:
    """The backend ``name`` (python, c or casadi) of a model description; one per process."""
    if name == "python":
        from derive.backends.python import PythonBackend

        return PythonBackend(model)
    if name == "casadi":
        from derive.backends.casadi import CasadiBackend

        return CasadiBackend(model)
    if name == "c":
        from derive.backends.c import CBackend

        return CBackend(model)
    raise ValueError(f"unknown backend {name!r} (expected one of {', '.join(BACKENDS)})")
