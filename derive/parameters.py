"""Physical parameters of the model: Table 1 and the paper's point M (Fig. 2)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import sympy as sp

#: the smallest k_t + k_f (Nm): below it 1/(k_f + k_t) is not a finite double (the generated
#: code computes r_0 = k_t/(k_f + k_t) through it)
MIN_STIFFNESS_SUM = 1e-300


class ParameterError(ValueError):
    """A parameter set without physical meaning (one line, suitable for a CLI error)."""


@dataclass(frozen=True)
class PhysicalParameters:
    """Body, foot and controller parameters.

    Defaults are Table 1 (k_t, mg, l, J_A) and point M of Fig. 2 (k_f, F, P, D) with the torque
    limit alpha = 15 Nm of Table 2.  Gains are the normalised ones of (7): P = K_p/J_A,
    D = K_d/J_A, F = K_f/J_A.
    """

    kt: float = 471.0  #: ankle stiffness k_t (Nm)
    mg: float = 600.0  #: body weight m g (N)
    l: float = 1.0  #: heel to centre of mass (m)
    JA: float = 60.0  #: inertia about the ankle J_A (kg m^2)
    kf: float = 500.0  #: foot torsional stiffness k_f (Nm)
    F: float = 0.0083  #: normalised foot-pressure gain K_f/J_A (kg^-1 m^-2)
    P: float = 10.0  #: normalised position gain K_p/J_A (s^-2)
    D: float = 3.0  #: normalised velocity gain K_d/J_A (s^-1)
    alpha: float = 15.0  #: active torque limit (Nm)

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ParameterError(f"parameter {f.name} must be a number, got {v!r}")
            if not math.isfinite(v):
                raise ParameterError(f"parameter {f.name} must be finite, got {v}")
        positive = {"JA": "J_A", "alpha": "alpha", "mg": "mg", "l": "l"}
        for name, label in positive.items():
            if getattr(self, name) <= 0:
                raise ParameterError(f"{label} must be > 0, got {getattr(self, name)}")
        if self.kt < 0 or self.kf < 0:
            raise ParameterError(f"stiffnesses must be >= 0, got k_t={self.kt}, k_f={self.kf}")
        for name in ("P", "D", "F"):
            if getattr(self, name) < 0:
                raise ParameterError(f"gain {name} must be >= 0, got {getattr(self, name)}")
        if not self.kt + self.kf >= MIN_STIFFNESS_SUM:
            raise ParameterError(f"k_t + k_f must be >= {MIN_STIFFNESS_SUM:g} Nm (r_0 = "
                                 "k_t/(k_f + k_t) is undefined, or 1/(k_f + k_t) overflows)")

    def as_dict(self) -> dict[str, float]:
        return {k: float(v) for k, v in asdict(self).items()}

    def subs(self) -> dict[sp.Symbol, float]:
        """Substitution map onto the symbols of :mod:`derive.symbols`."""
        from derive import symbols as S  # sympy only where symbols are used

        return {
            S.k_t: self.kt,
            S.mg: self.mg,
            S.l: self.l,
            S.J_A: self.JA,
            S.k_f: self.kf,
            S.F: self.F,
            S.P: self.P,
            S.D: self.D,
            S.alpha: self.alpha,
        }

    def replace(self, **changes: float) -> PhysicalParameters:
        return PhysicalParameters(**{**self.as_dict(), **changes})


#: point M of Fig. 2 with Table 1 body parameters and alpha = 15 Nm
POINT_M = PhysicalParameters()
#: Table 1 reaction delay (s)
TABLE_1_TAU = 0.1
#: the k_f column of Table 2
TABLE_2_KF = (250.0, 500.0, 1000.0, 2500.0, 5000.0)
