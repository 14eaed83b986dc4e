"""The paper's printed formulas, typed in by hand -- the reference for the audit.

This is the **only** module of the package with formulas typed in from the paper (Li Wei,
Zhang Li, "Human balance dynamics analysis considering the influence of foot pressure
feedback", the text in ``/work/shared/paper/000_e04f4d23087f58b4.txt``).  Every other stage
derives its results independently with SymPy; the audit compares those results against the
entries here.  Fidelity to the printed text is therefore the only goal of this module:

* nothing is derived, simplified or corrected -- apparent typos and inconsistencies are kept
  as printed and described in the entry's ``note``;
* ``latex`` holds the paper's own LaTeX source of the formula (line breaks ``\\\\`` of the
  two-column layout included where the formula spans several lines);
* ``expr`` is the printed right-hand side (for a printed ``lhs = 0``, the expression ``lhs``).
  SymPy's automatic canonicalisation on construction (term order, ``2*(x + y)`` distributed
  into ``2*x + 2*y``, powers collected) is the only change; no ``simplify``/``expand`` is
  applied.

Symbols come from :mod:`derive.symbols`.  The few quantities the paper prints that have no
symbol there are defined below (:data:`re_gamma`, :data:`re_delta`, :data:`rho`,
:data:`varphi`, :data:`n`) and collected in :data:`PAPER_SYMBOLS`.

Notation of the paper kept here: ``omega`` where the paper writes omega (13), (14) and
``omega_c`` where it writes omega_c (10), (11), (15)-(18), (31), (33); ``tau`` where it writes
tau, ``tau_c`` where tau_c.  ``mg`` is the product m g.  In (8) the gain ``D`` is the symbol
:data:`derive.symbols.D` (the paper also calls the characteristic function D(lambda)), and in
(17) ``F(omega_c)`` is a function name while ``F`` in the coefficients is the gain.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from derive.symbols import (
    J_A,
    D,
    F,
    F_r,
    K_d,
    K_f,
    K_p,
    P,
    a,
    alpha,
    b,
    epsilon,
    k,
    k_f,
    k_t,
    l,
    lam,
    mg,
    mu,
    mu_1,
    omega,
    omega_c,
    p_ijk,
    r_0,
    rho_g,
    t,
    tau,
    tau_c,
)

# --- symbols the paper prints that derive.symbols does not have -------------------------------
re_gamma = sp.Symbol("Re_gamma", real=True)  #: Re(gamma), (35), (36), Table 2
re_delta = sp.Symbol("Re_Delta", real=True)  #: Re(Delta), (35), (36), Table 2
rho = sp.Symbol("rho", nonnegative=True)  #: amplitude of the bifurcated solution, (34)-(36)
varphi = sp.Symbol("varphi", real=True)  #: sway angle phi (same name/assumptions as model.phi)
n = sp.Symbol("n", integer=True, positive=True)  #: exponent in the delay expansion of (21)

#: the extra symbols defined in this module
PAPER_SYMBOLS: tuple[sp.Symbol, ...] = (re_gamma, re_delta, rho, varphi, n)

__all__ = [
    "PAPER_SYMBOLS",
    "PRINTED",
    "TABLE_1",
    "TABLE_2",
    "TABLE_2_CONDITIONS",
    "PrintedFormula",
    "Table2Row",
    "printed",
    "re_delta",
    "re_gamma",
    "rho",
    "varphi",
    "n",
]


@dataclass(frozen=True)
class PrintedFormula:
    """One formula as printed in the paper."""

    key: str  #: e.g. "alpha_3"
    equation: str  #: the equation number as printed, e.g. "(17)", "after (3)", "Table 2"
    quantity: str  #: short English description
    expr: sp.Expr  #: the printed right-hand side (for "lhs = 0", the expression lhs)
    latex: str  #: the formula in the paper's LaTeX source
    note: str = ""  #: anything odd about the printed form


@dataclass(frozen=True)
class Table2Row:
    """One row of Table 2 (F = 0.0083 kg^-1 m^-2, alpha = 15 Nm, point M: P = 10, D = 3)."""

    k_f: float  #: foot torsional stiffness (Nm)
    tau_c: float  #: critical delay (s)
    freq_hz: float  #: critical frequency omega_c / (2 pi) (Hz)
    re_gamma: float  #: Re gamma
    re_delta: float  #: Re Delta
    kind: str  #: Hopf bifurcation type ("supercritical" for the printed 超临界)


# --- shorthands used only to type the printed formulas ----------------------------------------
_I = sp.I
_pi = sp.pi


def _e(m: int) -> sp.Expr:
    """e^{m i omega_c tau_c}, the exponentials of (31) and (33)."""
    return sp.exp(m * _I * omega_c * tau_c)


p_030, p_003, p_102, p_012, p_201 = (
    p_ijk[i] for i in [(0, 3, 0), (0, 0, 3), (1, 0, 2), (0, 1, 2), (2, 0, 1)]
)
p_111, p_021, p_300, p_210, p_120 = (
    p_ijk[i] for i in [(1, 1, 1), (0, 2, 1), (3, 0, 0), (2, 1, 0), (1, 2, 0)]
)

# (15) and (16) share the printed denominator
_den_15_16 = omega_c**4 - (D**2 - 2 * a - 2 * b) * omega_c**2 - P**2 + (a + b) ** 2
_cos_15 = (omega_c**2 + P + a + b) * F * r_0 * k_f / _den_15_16
_sin_16 = D * F * r_0 * k_f * omega_c / _den_15_16

# the alpha_i of (17); "F^2 r_0^2 k_f^2" is typed as printed in each
_alpha_1 = -2 * D**2 + 4 * a + 4 * b
_alpha_2 = D**4 - 4 * (a + b) * D**2 - F**2 * r_0**2 * k_f**2 - 2 * P**2 + 6 * (a + b) ** 2
_alpha_3 = (
    2 * (6 * b**2 - F**2 * r_0**2 * k_f**2 - 2 * D**2 * b - 2 * P**2) * a
    + 2 * (6 * b - D**2) * a**2
    + 4 * a**3
    - 2 * (F**2 * r_0**2 * k_f**2 + 2 * P**2) * b
    - 2 * D**2 * b**2
    + 4 * b**3
    + (2 * P**2 - F**2 * r_0**2 * k_f**2) * D**2
    - 2 * P * F**2 * r_0**2 * k_f**2
)
_alpha_4 = -((P + a + b) ** 2) * (F**2 * r_0**2 * k_f**2 - (P - a - b) ** 2)

# the common denominator of gamma and Delta in (33)
_den_33 = 2 * (_I * omega_c * D + P) * tau_c - D - 2 * _I * omega_c * _e(2) + F_r * tau_c * _e(1)
_Delta_1 = (
    (_I * omega_c * tau_c * p_012 - p_102 - 3 * rho_g) * sp.exp(2 * _I * tau_c * omega_c)
    - 3 * _I * omega_c**3 * tau_c**3 * p_030
    - 2 * p_102
    + (omega_c**2 * tau_c**2 * p_021 - _I * omega_c * tau_c * p_111 - p_201) * _e(-1)
    - omega_c**2 * tau_c**2 * p_120
    - 3 * p_300
    - (2 * omega_c**2 * tau_c**2 * p_021 + 3 * p_003 + 2 * p_201) * _e(1)
    - _I * omega_c * tau_c * (p_210 + 2 * p_012)
)

_NOTE_TIME_31 = (
    "In (24)-(31) the paper writes x(t) although t there is the dimensionless time T = t/tau "
    "of (22) (phi(T) = sqrt(epsilon) x(t)); omega_c tau_c is the critical frequency in that "
    "dimensionless time."
)

_ENTRIES: list[PrintedFormula] = [
    # ----------------------------------------------------------------------- 1.1 equations
    PrintedFormula(
        "r_0",
        "after (3)",
        "foot-compliance ratio r_0 defined after the reduced equation of motion (3)",
        k_t / (k_f + k_t),
        r"r_0 = k_t / (k_f + k_t)",
    ),
    PrintedFormula(
        "M_f",
        "(4)",
        "moment of the foot contact force about the ankle, M_f(t), in the sway angle phi(t)",
        k_f * r_0 * varphi,
        r"M_f(t) = k_f r_0 \varphi(t) \quad (4)",
        "phi(t) is the symbol `varphi` defined in this module (same name and assumptions as "
        "derive.model.phi).  (4) is the foot spring k_f theta with theta = r_0 phi from (2) "
        "with J_1 = 0; the paper does not print theta = r_0 phi.",
    ),
    # ----------------------------------------------------------------------- 1.2 linear
    PrintedFormula(
        "a",
        "after (7)",
        "normalised gravity-minus-ankle-stiffness parameter a",
        (mg * l - k_t) / J_A,
        r"a = \frac{mgl - k_t}{J_A}",
    ),
    PrintedFormula(
        "b",
        "after (7)",
        "normalised foot-compliance parameter b",
        k_t**2 / (J_A * (k_f + k_t)),
        r"b = \frac{k_t^2}{J_A(k_f + k_t)}",
    ),
    PrintedFormula(
        "P_norm",
        "after (7)",
        "normalised position gain P = K_p / J_A",
        K_p / J_A,
        r"P = \frac{K_p}{J_A}",
    ),
    PrintedFormula(
        "D_norm",
        "after (7)",
        "normalised velocity gain D = K_d / J_A",
        K_d / J_A,
        r"D = \frac{K_d}{J_A}",
    ),
    PrintedFormula(
        "F_norm",
        "after (7)",
        "normalised foot-pressure gain F = K_f / J_A",
        K_f / J_A,
        r"F = \frac{K_f}{J_A}",
    ),
    PrintedFormula(
        "characteristic_8",
        "(8)",
        "characteristic function D(lambda) of the linearised delay equation (7)",
        lam**2
        - a
        - b
        + P * sp.exp(-2 * lam * tau)
        + D * lam * sp.exp(-2 * lam * tau)
        + F * k_f * r_0 * sp.exp(-lam * tau),
        r"D(\lambda) = \lambda^2 - a - b + P e^{-2\lambda\tau} + D\lambda e^{-2\lambda\tau} "
        r"+ F k_f r_0 e^{-\lambda\tau} \quad (8)",
        "The paper uses D both as the name of the characteristic function D(lambda) and as the "
        "velocity gain; here D is the gain.  The delays are tau_1 = tau_2 = 2 tau (position, "
        "velocity) and tau_3 = tau (foot pressure).",
    ),
    PrintedFormula(
        "characteristic_9",
        "(9)",
        "characteristic function multiplied by e^{lambda tau}, e^{lambda tau} D(lambda)",
        (lam**2 - a - b) * sp.exp(lam * tau) + (P + D * lam) * sp.exp(-lam * tau) + F * k_f * r_0,
        r"e^{\lambda\tau} D(\lambda) = (\lambda^2 - a - b) e^{\lambda\tau} "
        r"+ (P + D\lambda) e^{-\lambda\tau} + F k_f r_0 \quad (9)",
    ),
    PrintedFormula(
        "real_part_10",
        "(10)",
        "real part of (9) at lambda = i omega_c (left-hand side of '= 0')",
        D * omega_c * sp.sin(omega_c * tau)
        - (omega_c**2 - P + a + b) * sp.cos(omega_c * tau)
        + F * k_f * r_0,
        r"D\omega_c \sin \omega_c \tau - (\omega_c^2 - P + a + b) \cos \omega_c \tau "
        r"+ F k_f r_0 = 0 \quad (10)",
        "Mixed notation: the critical frequency omega_c appears with the running delay tau "
        "(not tau_c).  The text below (12)-(14) calls the same frequency omega.",
    ),
    PrintedFormula(
        "imag_part_11",
        "(11)",
        "imaginary part of (9) at lambda = i omega_c (left-hand side of '= 0')",
        D * omega_c * sp.cos(omega_c * tau) - (omega_c**2 + P + a + b) * sp.sin(omega_c * tau),
        r"D\omega_c \cos \omega_c \tau - (\omega_c^2 + P + a + b) \sin \omega_c \tau = 0 "
        r"\quad (11)",
        "Same mixed omega_c / tau notation as (10).",
    ),
    PrintedFormula(
        "static_boundary_12",
        "(12)",
        "static (omega = 0) stability boundary: the value of P, for any D",
        a + b - F * k_f * r_0,
        r"P = a + b - F k_f r_0, D \in \mathbb{R} \quad (12)",
        "Printed with 'D in R' (any real D) although D is a positive gain elsewhere; the "
        "condition is stated for omega = 0 while (10), (11) are written in omega_c.",
    ),
    PrintedFormula(
        "P_13",
        "(13)",
        "position gain P on the dynamic (omega != 0) stability boundary, parametrised by omega",
        (omega**2 + a + b) * sp.cos(2 * omega * tau) - F * k_f * r_0 * sp.cos(omega * tau),
        r"P = (\omega^2 + a + b) \cos 2\omega\tau - F k_f r_0 \cos \omega\tau \quad (13)",
        "Written in omega (not omega_c).  The sentence after (14) swaps the names: it calls P "
        "the 'velocity feedback gain' and D the 'displacement feedback gain' (速度反馈增益 P 和"
        "位移反馈增益 D), contrary to the definitions after (5) and the rest of the text.",
    ),
    PrintedFormula(
        "D_14",
        "(14)",
        "velocity gain D on the dynamic (omega != 0) stability boundary, parametrised by omega",
        ((omega**2 + a + b) * sp.sin(2 * omega * tau) - F * k_f * r_0 * sp.sin(omega * tau))
        / omega,
        r"D = \frac{(\omega^2 + a + b) \sin 2\omega\tau - F k_f r_0 \sin \omega\tau}{\omega} "
        r"\quad (14)",
        "Written in omega (not omega_c); see the note on P_13 about the swapped gain names.",
    ),
    PrintedFormula(
        "cos_15",
        "(15)",
        "cos(omega_c tau) solved from (10) and (11) (right-hand side; C_r of (18))",
        _cos_15,
        r"\cos\omega_c\tau = \frac{(\omega_c^2 + P + a + b)Fr_0k_f}{\omega_c^4 - (D^2 - 2a - "
        r"2b)\omega_c^2 - P^2 + (a + b)^2} \quad (15)",
        "The left-hand side has the running delay tau, not tau_c.",
    ),
    PrintedFormula(
        "sin_16",
        "(16)",
        "sin(omega_c tau) solved from (10) and (11) (right-hand side)",
        _sin_16,
        r"\sin\omega_c\tau = \frac{DFr_0k_f\omega_c}{\omega_c^4 - (D^2 - 2a - 2b)\omega_c^2 - "
        r"P^2 + (a + b)^2} \quad (16)",
        "The left-hand side has the running delay tau, not tau_c.",
    ),
    PrintedFormula(
        "octic_17",
        "(17)",
        "octic frequency polynomial F(omega_c) with alpha_1..alpha_4 substituted",
        omega_c**8
        + _alpha_1 * omega_c**6
        + _alpha_2 * omega_c**4
        + _alpha_3 * omega_c**2
        + _alpha_4,
        r"F(\omega_c) = \omega_c^8 + \alpha_1\omega_c^6 + \alpha_2\omega_c^4 + "
        r"\alpha_3\omega_c^2 + \alpha_4 \quad (17)",
        "The paper calls it an 'equation' (八次代数方程) but prints only the polynomial, "
        "without '= 0'; omega_c is 'a positive root of F(omega_c)' (the text does not say "
        "which one when there are several).  F is reused as the name "
        "of the polynomial while F is also the foot gain inside the alpha_i.  Only even powers "
        "occur (a quartic in s = omega_c^2).",
    ),
    PrintedFormula(
        "alpha_1",
        "(17)",
        "coefficient alpha_1 of omega_c^6 in the octic frequency equation",
        _alpha_1,
        r"\alpha_1 = -2D^2 + 4a + 4b",
    ),
    PrintedFormula(
        "alpha_2",
        "(17)",
        "coefficient alpha_2 of omega_c^4 in the octic frequency equation",
        _alpha_2,
        r"\alpha_2 = D^4 - 4(a + b)D^2 - F^2r_0^2k_f^2 - 2P^2 + 6(a + b)^2",
    ),
    PrintedFormula(
        "alpha_3",
        "(17)",
        "coefficient alpha_3 of omega_c^2 in the octic frequency equation",
        _alpha_3,
        r"\alpha_3 = 2(6b^2 - F^2r_0^2k_f^2 - 2D^2b - 2P^2)a + 2(6b - D^2)a^2 + 4a^3 - "
        r"2(F^2r_0^2k_f^2 + 2P^2)b - 2D^2b^2 + 4b^3 + (2P^2 - F^2r_0^2k_f^2)D^2 - "
        r"2PF^2r_0^2k_f^2",
        "Printed partly grouped by powers of a, not symmetric in (a + b) although alpha_1, "
        "alpha_2, alpha_4 are written in a + b.",
    ),
    PrintedFormula(
        "alpha_4",
        "(17)",
        "constant term alpha_4 of the octic frequency equation",
        _alpha_4,
        r"\alpha_4 = -(P + a + b)^2[F^2r_0^2k_f^2 - (P - a - b)^2]",
    ),
    PrintedFormula(
        "tau_c_18_sin_nonneg",
        "(18)",
        "critical delay tau_c, branch sin(omega_c tau) >= 0 (C_r = right-hand side of (15))",
        (1 / omega_c) * (sp.acos(_cos_15) + 2 * k * _pi),
        r"\frac{1}{\omega_c}[\arccos(C_r) + 2k\pi], & \sin(\omega_c\tau) \geqslant 0",
        "The branch condition is written with the running delay, sin(omega_c tau), not "
        "sin(omega_c tau_c); its sign is that of the right-hand side of (16).  arccos is the "
        "principal value in [0, pi].  k = 0, 1, 2, ... (the letter k is reused as a summation "
        "index in (23) and in T_k after (25)).",
    ),
    PrintedFormula(
        "tau_c_18_sin_neg",
        "(18)",
        "critical delay tau_c, branch sin(omega_c tau) < 0 (C_r = right-hand side of (15))",
        (1 / omega_c) * (2 * (k + 1) * _pi - sp.acos(_cos_15)),
        r"\frac{1}{\omega_c}[2(k+1)\pi - \arccos(C_r)], & \sin(\omega_c\tau) < 0",
        "Same remarks as for tau_c_18_sin_nonneg.",
    ),
    # ----------------------------------------------------------------------- 2 Hopf
    PrintedFormula(
        "tau_20",
        "(20)",
        "delay as bifurcation parameter, tau = tau_c + mu",
        tau_c + mu,
        r"\tau = \tau_c + \mu \quad (20)",
    ),
    PrintedFormula(
        "sin_21",
        "(21)",
        "cubic approximation of sin(phi)",
        varphi - sp.Rational(1, 6) * varphi**3,
        r"\sin\varphi &\approx \varphi - \frac{1}{6}\varphi^3",
    ),
    PrintedFormula(
        "tanh_21",
        "(21)",
        "cubic approximation of tanh(phi)",
        varphi - sp.Rational(1, 3) * varphi**3,
        r"\tanh\varphi \approx \varphi - \frac{1}{3}\varphi^3",
        "Printed for tanh(phi); in (5) the argument is (K_p phi + K_d phi' + K_f M)/alpha, "
        "not phi.",
    ),
    PrintedFormula(
        "inv_power_21",
        "(21)",
        "first-order expansion of 1/(tau_c + mu)^n in mu",
        1 / tau_c**n - n / tau_c ** (n + 1) * mu,
        r"\frac{1}{(\tau_c + \mu)^n} &\approx \frac{1}{\tau_c^n} - \frac{n}{\tau_c^{n+1}}\mu",
    ),
    PrintedFormula(
        "T_22",
        "(22)",
        "dimensionless time T = t / tau",
        t / tau,
        r"T = t/\tau \quad (22)",
    ),
    PrintedFormula(
        "lin_23_velocity",
        "(23)",
        "coefficient of phi'(T-2) on the left of (23)",
        (tau_c + mu) * D,
        r"(\tau_c + \mu)D\dot{\varphi}(T-2)",
        "Dots in (23) are derivatives with respect to the dimensionless time T of (22).",
    ),
    PrintedFormula(
        "lin_23_stiffness",
        "(23)",
        "factor multiplying [P phi(T-2) - (a+b) phi(T) + F_r phi(T-1)] on the left of (23)",
        tau_c**2 + 2 * mu * tau_c,
        r"(\tau_c^2 + 2\mu\tau_c)[P\varphi(T-2) - (a+b)\varphi(T) + F_r\varphi(T-1)]",
        "tau^2 = (tau_c + mu)^2 truncated at first order in mu, while the velocity coefficient "
        "(tau_c + mu) D is exact.",
    ),
    PrintedFormula(
        "rho_g",
        "after (23)",
        "geometric-nonlinearity cubic coefficient rho_g (coefficient of phi^3(T) on the right)",
        -(tau_c**2) * mg * l / (6 * J_A),
        r"\rho_g = -\tau_c^2 mg l / 6 J_A",
        "Inline slash '/ 6 J_A' is ambiguous; read as -tau_c^2 m g l / (6 J_A) (J_A in the "
        "denominator, as dimensions and the other coefficients require), not (.../6) * J_A.  "
        "In (25) and (29) the same coefficient is printed as p_g instead of rho_g.",
    ),
    PrintedFormula(
        "p_030",
        "after (23)",
        "saturation cubic coefficient p_030 of phi'^3(T-2)",
        J_A**2 * D**3 / (3 * tau_c * alpha**2),
        r"p_{030} = \frac{J_A^2 D^3}{3\tau_c \alpha^2}",
        "Index convention of (23): p_ijk multiplies phi^i(T-2) phi'^j(T-2) phi^k(T-1).  All "
        "p_ijk are evaluated at tau_c (the mu-dependence is dropped at cubic order).",
    ),
    PrintedFormula(
        "p_003",
        "after (23)",
        "saturation cubic coefficient p_003 of phi^3(T-1)",
        tau_c**2 * J_A**2 * F_r**3 / (3 * alpha**2),
        r"p_{003} = \frac{\tau_c^2 J_A^2 F_r^3}{3\alpha^2}",
    ),
    PrintedFormula(
        "p_102",
        "after (23)",
        "saturation cubic coefficient p_102 of phi(T-2) phi^2(T-1)",
        tau_c**2 * J_A**2 * P * F_r**2 / alpha**2,
        r"p_{102} = \frac{\tau_c^2 J_A^2 P F_r^2}{\alpha^2}",
    ),
    PrintedFormula(
        "p_012",
        "after (23)",
        "saturation cubic coefficient p_012 of phi'(T-2) phi^2(T-1)",
        tau_c * J_A**2 * D * F_r**2 / alpha**2,
        r"p_{012} = \frac{\tau_c J_A^2 D F_r^2}{\alpha^2}",
    ),
    PrintedFormula(
        "p_201",
        "after (23)",
        "saturation cubic coefficient p_201 of phi^2(T-2) phi(T-1)",
        tau_c**2 * J_A**2 * P**2 * F_r / alpha**2,
        r"p_{201} = \frac{\tau_c^2 J_A^2 P^2 F_r}{\alpha^2}",
    ),
    PrintedFormula(
        "p_111",
        "after (23)",
        "saturation cubic coefficient p_111 of phi(T-2) phi'(T-2) phi(T-1)",
        2 * tau_c * J_A**2 * P * D * F_r / alpha**2,
        r"p_{111} = \frac{2\tau_c J_A^2 P D F_r}{\alpha^2}",
    ),
    PrintedFormula(
        "p_021",
        "after (23)",
        "saturation cubic coefficient p_021 of phi'^2(T-2) phi(T-1)",
        J_A**2 * D**2 * F_r / alpha**2,
        r"p_{021} = \frac{J_A^2 D^2 F_r}{\alpha^2}",
    ),
    PrintedFormula(
        "p_300",
        "after (23)",
        "saturation cubic coefficient p_300 of phi^3(T-2)",
        tau_c**2 * J_A**2 * P**3 / (3 * alpha**2),
        r"p_{300} = \frac{\tau_c^2 J_A^2 P^3}{3\alpha^2}",
    ),
    PrintedFormula(
        "p_210",
        "after (23)",
        "saturation cubic coefficient p_210 of phi^2(T-2) phi'(T-2)",
        tau_c * J_A**2 * P**2 * D / alpha**2,
        r"p_{210} = \frac{\tau_c J_A^2 P^2 D}{\alpha^2}",
    ),
    PrintedFormula(
        "p_120",
        "after (23)",
        "saturation cubic coefficient p_120 of phi(T-2) phi'^2(T-2)",
        J_A**2 * P * D**2 / alpha**2,
        r"p_{120} = \frac{J_A^2 P D^2}{\alpha^2}",
    ),
    PrintedFormula(
        "F_r",
        "after (23)",
        "foot-pressure feedback coefficient F_r = F k_f r_0",
        F * k_f * r_0,
        r"F_r = F k_f r_0",
    ),
    PrintedFormula(
        "mu_24",
        "(24)",
        "detuning of the delay, mu = epsilon mu_1",
        epsilon * mu_1,
        r"\mu = \epsilon\mu_1 \quad (24)",
        "(24) also prints phi(T) = sqrt(epsilon) x(t): the argument switches from T to t, and "
        "t denotes the dimensionless time from here on.",
    ),
    PrintedFormula(
        "secular_31_mu",
        "(31)",
        "secular-term coefficient of R(T_1) mu_1 in (31) (literal bracket reading)",
        (2 * (a + b) * tau_c - (_I * omega_c * D + 2 * P) * tau_c) * _e(-2)
        - 2 * tau_c * F_r * _e(-1),
        r"[2(a+b)\tau_c - (i\omega_c D + 2P)\tau_c]e^{-2i\omega_c \tau_c} - \\ "
        r"2\tau_c F_r e^{-i\omega_c \tau_c} R(T_1) \mu_1",
        "Ambiguous bracket structure.  Printed: '[2(a+b)tau_c - (i omega_c D + 2P) tau_c] "
        "e^{-2i omega_c tau_c} - 2 tau_c F_r e^{-i omega_c tau_c} R(T_1) mu_1': there is no "
        "outer bracket, so read strictly R(T_1) mu_1 multiplies only the last term and the "
        "first group carries no R at all, which cannot be a secular term.  Reading used for "
        "`expr` (most literal meaningful one): an implied outer bracket around everything "
        "before R(T_1) mu_1, with the printed square bracket kept, so e^{-2i omega_c tau_c} "
        "multiplies 2(a+b) tau_c as well.  Alternative reading B, the one consistent with the "
        "mu_1 term of (29) and with the numerator of gamma in (33) (gamma = -coef_mu / "
        "coef_Rdot): the ']' belongs after the exponential, i.e. "
        "2*(a+b)*tau_c - (I*omega_c*D + 2*P)*tau_c*exp(-2*I*omega_c*tau_c) "
        "- 2*tau_c*F_r*exp(-I*omega_c*tau_c) (no exponential on 2(a+b) tau_c).  " + _NOTE_TIME_31,
    ),
    PrintedFormula(
        "secular_31_Rdot",
        "(31)",
        "secular-term coefficient of R'(T_1) in (31)",
        (2 * P * tau_c + D * (2 * _I * omega_c * tau_c - 1)) * tau_c * _e(-2)
        + F_r * tau_c**2 * _e(-1)
        - 2 * _I * omega_c * tau_c,
        r"[\{2P\tau_c + D(2i\omega_c \tau_c - \\ 1)\}\tau_c e^{-2i\omega_c \tau_c} + "
        r"F_r \tau_c^2 e^{-i\omega_c \tau_c} - 2i\omega_c \tau_c] \dot{R}(T_1)",
        "Bracket structure unambiguous.  Multiplied by e^{2i omega_c tau_c}/tau_c it is the "
        "printed denominator of gamma and Delta in (33).  " + _NOTE_TIME_31,
    ),
    PrintedFormula(
        "secular_31_cubic",
        "(31)",
        "secular-term coefficient of R^2(T_1) conj(R)(T_1) in (31)",
        3 * rho_g
        + p_102
        - _I * omega_c * tau_c * p_012
        + (2 * omega_c**2 * tau_c**2 * p_021 + 3 * p_003 + 2 * p_201) * _e(-1)
        + (
            3 * _I * tau_c**3 * omega_c**3 * p_030
            + p_120 * omega_c**2 * tau_c**2
            + _I * omega_c * (2 * p_012 + p_210)
            + 2 * p_102
            + 3 * p_300
        )
        * _e(-2)
        + (-p_021 * omega_c**2 * tau_c**2 + _I * p_111 * omega_c * tau_c + p_201) * _e(-3),
        r"\{3\rho_g + p_{102} - i\omega_c \tau_c p_{012} + (2\omega_c^2 \tau_c^2 p_{021} + "
        r"3p_{003} + \\ 2p_{201})e^{-i\omega_c \tau_c} + [3i\tau_c^3 \omega_c^3 p_{030} + "
        r"p_{120} \omega_c^2 \tau_c^2 + \\ i\omega_c(2p_{012} + p_{210}) + 2p_{102} + "
        r"3p_{300}]e^{-2i\omega_c \tau_c} + \\ (-p_{021} \omega_c^2 \tau_c^2 + ip_{111} "
        r"\omega_c \tau_c + \\ p_{201})e^{-3i\omega_c \tau_c}\} R^2(T_1) \overline{R}(T_1)",
        "Suspected typo: the term 'i omega_c (2 p_012 + p_210)' in the e^{-2i omega_c tau_c} "
        "bracket lacks a factor tau_c; every other derivative term carries omega_c tau_c "
        "(D_0 acting on e^{i omega_c tau_c T_0}), and the matching term of Delta_1 in (33) is "
        "printed as 'i omega_c tau_c (p_210 + 2 p_012)'.  Kept without tau_c as printed.  "
        "Here rho_g is printed (not p_g as in (29)).  " + _NOTE_TIME_31,
    ),
    PrintedFormula(
        "gamma_33",
        "(33)",
        "linear coefficient gamma of the amplitude equation (32), R' = gamma R mu_1 + ...",
        (_I * omega_c * D - 2 * (a + b) * _e(2) + 2 * F_r * _e(1) + 2 * P) / _den_33,
        r"\gamma = \frac{i\omega_c D - 2(a+b)e^{2i\omega_c \tau_c} + 2F_r e^{i\omega_c "
        r"\tau_c} + 2P}{2(i\omega_c D + P)\tau_c - D - 2i\omega_c e^{2i\omega_c \tau_c} + F_r "
        r"\tau_c e^{i\omega_c \tau_c}}",
        "The symbol gamma is used twice: in (19) gamma = Re d lambda/d tau (real), here gamma "
        "is complex and (35), (36), Table 2 use Re gamma.  The numerator matches reading B of "
        "the mu_1 coefficient of (31) (see secular_31_mu), not its literal bracket.  Whether "
        "gamma refers to physical or dimensionless time is not stated (see amplitude_"
        "equation_35).",
    ),
    PrintedFormula(
        "Delta_33",
        "(33)",
        "cubic coefficient Delta of the amplitude equation (32), with Delta_1 substituted",
        _Delta_1 / (_den_33 * tau_c),
        r"\Delta = \frac{\Delta_1}{(2(i\omega_c D + P)\tau_c - D - 2i\omega_c e^{2i\omega_c "
        r"\tau_c} + F_r \tau_c e^{i\omega_c \tau_c})\tau_c}",
        "Delta_1 is the printed expression of key Delta_1_33.  Compared with gamma the "
        "denominator has an extra factor tau_c.",
    ),
    PrintedFormula(
        "Delta_1_33",
        "(33)",
        "numerator Delta_1 of the cubic coefficient Delta in (33)",
        _Delta_1,
        r"\Delta_1 = (i\omega_c \tau_c p_{012} - p_{102} - 3\rho_g) e^{2i\tau_c \omega_c} - "
        r"3i\omega_c^3 \tau_c^3 p_{030} - \\ 2p_{102} + (\omega_c^2 \tau_c^2 p_{021} - "
        r"i\omega_c \tau_c p_{111} - p_{201}) e^{-i\omega_c \tau_c} - \\ \omega_c^2 \tau_c^2 "
        r"p_{120} - 3p_{300} - (2\omega_c^2 \tau_c^2 p_{021} + 3p_{003} + 2p_{201}) "
        r"e^{i\omega_c \tau_c} - \\ i\omega_c \tau_c (p_{210} + 2p_{012})",
        "The last term is printed with tau_c, i omega_c tau_c (p_210 + 2 p_012), unlike the "
        "corresponding term of the cubic coefficient of (31) (see secular_31_cubic).",
    ),
    PrintedFormula(
        "amplitude_equation_35",
        "(35)",
        "amplitude equation d rho / dt (right-hand side)",
        (re_gamma * mu + sp.Rational(1, 4) * re_delta * rho**2) * rho,
        r"\frac{d\rho(t)}{dt} = \left[ \text{Re}\gamma \cdot \mu + \frac{1}{4} \text{Re}\Delta "
        r"\cdot \rho^2(t) \right] \rho(t) \quad (35)",
        "Said to be 'converted back to the original time scale', but it is not stated whether "
        "t is the physical time or the dimensionless t (= T of (22)) used since (24); the "
        "factor 1/tau_c between the two is not shown.  mu (not mu_1) appears after undoing "
        "mu = epsilon mu_1.  Re Delta is called the Poincare-Lyapunov constant; Re Delta < 0 "
        "is stated to give a supercritical Hopf bifurcation.",
    ),
    PrintedFormula(
        "amplitude_36",
        "(36)",
        "steady amplitude rho of the bifurcated periodic motion",
        2 * sp.sqrt(-re_gamma / re_delta * (tau - tau_c)),
        r"\rho = 2 \sqrt{-\frac{\text{Re}\gamma}{\text{Re}\Delta}(\tau - \tau_c)} \quad (36)",
        "tau - tau_c is mu of (20).",
    ),
]

#: the printed formulas, in paper order
PRINTED: dict[str, PrintedFormula] = {}
for _entry in _ENTRIES:
    if _entry.key in PRINTED:
        raise ValueError(f"duplicate printed-formula key {_entry.key!r}")
    PRINTED[_entry.key] = _entry
del _entry


def printed(key: str) -> sp.Expr:
    """The printed expression of ``key`` (``PRINTED[key].expr``)."""
    return PRINTED[key].expr


#: Table 1, human body parameters (cited from ref. [16]), values as printed
TABLE_1: dict[str, float] = {
    "tau": 0.1,  # s
    "k_t": 471.0,  # Nm
    "mg": 600.0,  # N
    "l": 1.0,  # m
    "J_A": 60.0,  # kg m^2
    "a": 2.15,  # s^-2
}

#: conditions of Table 2 as stated in the text before it (with point M of Fig. 2: P, D)
TABLE_2_CONDITIONS: dict[str, float] = {"F": 0.0083, "alpha": 15.0, "P": 10.0, "D": 3.0}

#: Table 2, influence of the foot torsional stiffness on the Hopf bifurcation
TABLE_2: tuple[Table2Row, ...] = (
    Table2Row(250.0, 0.1212, 0.411, 2.358, -349.16, "supercritical"),
    Table2Row(500.0, 0.1127, 0.492, 2.315, -360.59, "supercritical"),
    Table2Row(1000.0, 0.1061, 0.558, 2.292, -372.92, "supercritical"),
    Table2Row(2500.0, 0.1006, 0.615, 2.278, -385.12, "supercritical"),
    Table2Row(5000.0, 0.0984, 0.638, 2.272, -390.52, "supercritical"),
)
