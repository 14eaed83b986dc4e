"""Which derived quantity of a model becomes which generated function (the generator's data).

One set of :class:`~derive.codegen.specs.FunctionSpec` per model description, built from its
derivation (:func:`derive.cache.model_quantities`, never typed in): the derived parameters,
the frequency polynomial (the analogue of (17)) and E1, the characteristic function (the
analogue of (8)) with its derivatives, on the imaginary axis with the Jacobian of Newton's
method, d lambda/d tau (19), D at tau = 0, the static boundary and D-subdivision (12)-(14),
gamma and Delta by multiple scales (33) and by the independent route, both by named stages,
the steady amplitude (36), the control torque (5), the foot moment (4), the plant (3) and
the full right-hand side in original and in scaled time with their Jacobians.  Complex
quantities are split into real and imaginary parts
(:class:`~derive.codegen.specs.ComplexLowering`), so the C needs no complex.h.

C identifiers start with the model name (a C identifier); the algorithms (roots, the crossing
walk) are the hand-written runtime's (``runtime/hb_runtime.c``), which the generated
``<name>.c`` wires to the closed forms.
"""

from __future__ import annotations

import copy
import re
from functools import cache

import sympy as sp

from derive import symbols as S
from derive.cache import model_quantities
from derive.codegen import c_prefix as c_prefix  # re-exported (defined where it is light)
from derive.codegen.c_printer import c_code
from derive.codegen.specs import (
    C_TARGETS,
    CASADI_TARGET,
    PARAMETER_FIELDS,
    Argument,
    ComplexLowering,
    FunctionSpec,
    Output,
    Requirement,
    Stage,
    c_function_data,
    struct_fields,
)
from derive.models.derivation import a_plus_b, channel_input, x_cos
from derive.models.description import A_gain, ModelDescription

#: status codes of every generated C function (the runtime's hb_status): (suffix, value, doc)
STATUSES: tuple[tuple[str, int, str], ...] = (
    ("OK", 0, "success; every output is finite"),
    ("INVALID_ARGUMENT", 1, "a NULL pointer, or a scalar argument outside its domain"),
    ("INVALID_PARAMETER", 2, "the physical parameters have no meaning (<prefix>_check_parameters)"),
    ("NONFINITE", 3, "the result overflowed or is undefined (division by zero) at this point"),
    ("NO_SOLUTION", 4, "the requested quantity does not exist here (e.g. (36) below tau_c)"),
    ("NO_CROSSING", 5, "no loss of stability for 0 < tau <= tau_max"),
    ("BUFFER_TOO_SMALL", 6, "more crossings than the buffer holds (count says how many)"),
    ("LIMIT_REACHED", 7, "a work cap (crossings, bracket or polish steps) reached first"),
    ("PRECISION_LOST", 8, "float: crossing frequencies not resolved; use the double library"),
)
#: the acceleration gain as a parameter-struct field (models with an acceleration channel)
ACCELERATION_FIELD = ("A", A_gain, "acceleration gain A = K_a/J_A (dimensionless), |A| < 1")
#: validity of a parameter set (beyond every field finite); mirrors PhysicalParameters
PARAMETER_CHECKS: tuple[tuple[str, str], ...] = (
    ("p->J_A > 0.0", "J_A > 0"),
    ("p->alpha > 0.0", "alpha > 0"),
    ("p->mg > 0.0", "m g > 0"),
    ("p->l > 0.0", "l > 0"),
    ("p->k_t >= 0.0 && p->k_f >= 0.0", "k_t >= 0 and k_f >= 0"),
    ("p->k_t + p->k_f > 0.0", "k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined)"),
)
#: output file suffix -> (template, C precision or None), for one model's folder: the double
#: library, the same library in float (its own prefix <name>_float, so that both link side by
#: side), the ABI and the CasADi builders
TARGETS: tuple[tuple[str, str, str | None], ...] = (
    (".h", "model/MODEL.h.jinja", "double"),
    (".c", "model/MODEL.c.jinja", "double"),
    ("_float.h", "model/MODEL.h.jinja", "float"),
    ("_float.c", "model/MODEL.c.jinja", "float"),
    ("_control.h", "model/MODEL_control.h.jinja", "control-double"),
    ("_control.c", "model/MODEL_control.c.jinja", "control-double"),
    ("_control_float.h", "model/MODEL_control.h.jinja", "control-float"),
    ("_control_float.c", "model/MODEL_control.c.jinja", "control-float"),
    ("_abi.py", "model/MODEL_abi.py.jinja", "double"),
    ("_casadi.py", "model/MODEL_casadi.py.jinja", None),
)
#: precision -> (suffix of the C prefix, prefix of the runtime's names)
PRECISION_NAMES: dict[str, tuple[str, str]] = {"double": ("", "hb"), "float": ("_float", "hbf")}
lam_re, lam_im = sp.symbols("lambda_re lambda_im", real=True)
_DERIVED_DOC = {
    "a": "a = (m g l - k_t)/J_A, after (7) (s^-2)",
    "b": "b = k_t^2/(J_A (k_f + k_t)), after (7) (s^-2)",
    "r_0": "r_0 = k_t/(k_f + k_t), after (3)",
    "F_r": "F_r = F k_f r_0, after (23) (s^-2)",
}
_KIND_DOC = {"phi": "phi(t - {n} tau) (rad)", "dphi": "phi'(t - {n} tau) (rad/s)",
             "ddphi": "phi''(t - {n} tau) (rad/s^2)", "M_f": "M_f(t - {n} tau) (Nm)",
             "x": "phi(T - {n}) (rad)", "v": "dphi/dT (T - {n}) (rad)",
             "w": "d^2phi/dT^2 (T - {n}) (rad)"}


def parameter_fields(desc: ModelDescription) -> tuple[tuple[str, sp.Symbol, str], ...]:
    """Fields of ``<prefix>_params``: the paper's nine, plus A with an acceleration channel."""
    return PARAMETER_FIELDS + ((ACCELERATION_FIELD,) if desc.neutral else ())


def parameter_checks(desc: ModelDescription) -> tuple[tuple[str, str], ...]:
    """Validity of a parameter set (beyond finite fields): the paper's, and |A| < 1 for a
    neutral model (its essential spectrum is unstable otherwise)."""
    extra = (("fabs(p->A) < 1.0", "|A| < 1 (stable essential spectrum)"),) if desc.neutral \
        else ()
    return PARAMETER_CHECKS + extra


def _arg(symbol: sp.Symbol, domain: str = "finite", doc: str | None = None) -> Argument:
    if doc is None:
        kind, _, n = symbol.name.rpartition("_")
        doc = _KIND_DOC[kind].format(n=n)
    return Argument(symbol.name, symbol, domain, doc)


def _lowered(outputs: list[tuple[str, sp.Expr, str]]) -> tuple[Output, ...]:
    """Outputs ``name_re``, ``name_im`` of complex expressions (real arithmetic only)."""
    low = ComplexLowering("z")
    parts = [(name, low.split(expr), doc) for name, expr, doc in outputs]
    outs: list[Output] = []
    for name, (re_, im_), doc in parts:
        outs += [Output(f"{name}_re", low.resolve(re_), f"Re {doc}"),
                 Output(f"{name}_im", low.resolve(im_), f"Im {doc}")]
    return tuple(outs)


def _harmonics(exprs: list[sp.Expr], omega: sp.Expr = S.omega_c * S.tau_c,
               label: str = "Omega") -> tuple[tuple[Stage, ...], list[sp.Expr]]:
    """The exponentials e^{i k Omega}, Omega = omega_c tau_c, of ``exprs`` as cos(k Omega) +
    i sin(k Omega) of named values: the stages of those values (cos Omega and sin Omega, then
    the higher harmonics from them, (cos Omega + i sin Omega)^k: one sin and one cos call) and
    the rewritten exprs."""
    exprs = [sp.factor_terms(e) for e in exprs]  # exponentials out of the denominators
    ks: set[int] = set()
    for e in exprs:
        for ex in e.atoms(sp.exp):
            k = sp.simplify(ex.args[0] / (sp.I * omega))
            if not k.is_integer:
                raise ArithmeticError(f"unexpected exponential {ex}")
            ks.add(abs(int(k)))
    ks |= {1}
    c1, s1 = sp.symbols(f"cos_1{label} sin_1{label}", real=True)
    values, subs = [], {1: (c1, s1)}
    for k in sorted(ks - {1}):
        c, s = sp.symbols(f"cos_{k}{label} sin_{k}{label}", real=True)
        power = sp.expand((c1 + sp.I * s1) ** k)
        values += [(c, sp.re(power)), (s, sp.im(power))]
        subs[k] = (c, s)

    def rewrite(arg: sp.Expr) -> sp.Expr:
        k = int(sp.simplify(arg / (sp.I * omega)))
        c, s = subs[abs(k)]
        return c + sp.sign(k) * sp.I * s

    out = [e.replace(sp.exp, rewrite) for e in exprs]
    first = Stage(f"cos {label}, sin {label}, {label} = {omega}",
                  ((c1, sp.cos(omega)), (s1, sp.sin(omega))))
    if not values:
        return (first,), out
    return (first, Stage(f"harmonics cos(k {label}), sin(k {label}): parts of (cos {label} + "
                         f"i sin {label})^k", tuple(values))), out


#: k_f + k_t as one value: the Hopf stages and d lambda/d tau written in k_t and k_sum lose
#: the expanded powers of k_f + k_t that r_0 = k_t/(k_f + k_t) leaves (the paper's coefficient
#: of mu_1 R: 1285 operations in k_f, k_t; 49 in k_t, k_sum)
k_sum = sp.Symbol("k_sum", positive=True)
STIFFNESS_SUM = Stage("k_sum = k_f + k_t", ((k_sum, S.k_f + S.k_t),))


def _in_stiffness_sum(e: sp.Expr, expand: bool = True) -> sp.Expr:
    """``e`` with k_f = k_sum - k_t, expanded (no exponentials of sums in ``e``) unless not
    ``expand`` (a factored form kept as it is)."""
    e = e.subs(S.k_f, k_sum - S.k_t)
    return sp.expand(e) if expand else e


def _complex_stage(comment: str, named: list[tuple[str, sp.Expr]], expand: bool = True
                   ) -> tuple[Stage, dict[str, tuple[sp.Symbol, sp.Symbol]]]:
    """A stage holding Re and Im of complex expressions, and the symbols naming them; the
    expressions expanded first unless not ``expand`` (a product of sums is then lowered as
    complex products of its factors)."""
    low = ComplexLowering("c")
    values, syms = [], {}
    for name, e in named:
        re_, im_ = low.split(sp.expand(e) if expand else e)
        s_re, s_im = sp.symbols(f"{name}_re {name}_im", real=True)
        values += [(s_re, low.resolve(re_)), (s_im, low.resolve(im_))]
        syms[name] = (s_re, s_im)
    return Stage(comment, tuple(values)), syms


def _ratio(num: tuple[sp.Symbol, sp.Symbol], den: tuple[sp.Symbol, sp.Symbol],
           mod2: sp.Symbol, sign: int = 1) -> tuple[sp.Expr, sp.Expr]:
    """Re and Im of sign * num / den, with mod2 = |den|^2 named."""
    (nr, ni), (dr, di) = num, den
    return sign * (nr * dr + ni * di) / mod2, sign * (ni * dr - nr * di) / mod2


class ModelSpecs:
    """The function specifications of one model (names prefixed by its C prefix)."""

    def __init__(self, desc: ModelDescription) -> None:
        self.desc = desc
        self.prefix = c_prefix(desc)
        self.quantities = model_quantities(desc)

    def _name(self, suffix: str) -> str:
        return f"{self.prefix}_{suffix}"

    def _q(self, key: str) -> sp.Expr:
        return self.quantities[key].expr

    def _doc(self, key: str) -> str:
        q = self.quantities[key]
        return f"{q.description} ({q.equation}), derivation of model {self.desc.name}"

    def _grouped_stage(self) -> Stage:
        """c_ab = a + b and F_r, the two groups the frequency polynomial and E1 are in."""
        return Stage("derived parameters c_ab = a + b and F_r (after (7), (23))",
                     ((a_plus_b, self._q("a") + self._q("b")), (S.F_r, self._q("F_r"))))

    def derived_parameters(self) -> FunctionSpec:
        return FunctionSpec(
            name=self._name("derived_parameters"), equation="after (3), (7), (23)",
            brief="Derived parameters a, b, r_0 and F_r of the normalised equation.",
            details="", arguments=(),
            outputs=tuple(Output(n, self._q(n), _DERIVED_DOC[n]) for n in ("a", "b", "r_0", "F_r")),
            output_struct=self._name("derived"), source=self._doc("a"))

    def frequency_coefficients(self) -> tuple[sp.Expr, ...]:
        """Coefficients of the frequency polynomial in omega, highest power first (monic)."""
        deg = int(self._q("frequency_degree"))
        coeffs = tuple(self._q(f"frequency_coefficient_{i}") for i in range(deg + 1))
        if deg % 2 or any(sp.simplify(c) != 0 for c in coeffs[1::2]) or coeffs[0] != 1:
            raise ArithmeticError(f"model {self.desc.name}: the frequency polynomial is not "
                                  "monic and even in omega")
        return coeffs

    def frequency_polynomial(self) -> FunctionSpec:
        coeffs = self.frequency_coefficients()
        deg = len(coeffs) - 1
        return FunctionSpec(
            name=self._name("frequency_coefficients"), equation="analogue of (17)",
            brief=f"Coefficients of the frequency polynomial (degree {deg} in omega, even).",
            details="sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;\n"
                    "odd powers vanish identically: a polynomial in s = omega^2.",
            arguments=(), stages=(self._grouped_stage(),),
            outputs=tuple(Output(f"c_{i}", c, f"coefficient of omega^{deg - i}")
                          for i, c in enumerate(coeffs)),
            output_array="coefficients", source=self._doc("frequency_coefficient_0"))

    def elimination_polynomial(self) -> FunctionSpec:
        deg = int(self._q("elimination_degree"))
        coeffs = [self._q(f"elimination_coefficient_{i}") for i in range(deg + 1)]
        return FunctionSpec(
            name=self._name("elimination_coefficients"), equation="E1 of the elimination",
            brief=f"Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) "
                  f"(degree {deg}).",
            details="D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing\n"
                    "x is a real root of E1 in [-1, 1].",
            arguments=(_arg(S.omega, "positive", "frequency omega (rad/s)"),),
            stages=(self._grouped_stage(),),
            outputs=tuple(Output(f"e_{i}", c, f"coefficient of x^{deg - i}")
                          for i, c in enumerate(coeffs)),
            output_array="coefficients", source=self._doc("elimination_coefficient_0"))

    def delay_polynomial(self) -> FunctionSpec:
        deg = int(self._q("delay_degree"))
        outs = _lowered([(f"a_{n}", self._q(f"delay_coefficient_{n}"),
                          f"a_{n}, the coefficient of z^{n}") for n in range(deg + 1)])
        return FunctionSpec(
            name=self._name("delay_coefficients"), equation="analogue of (8) on the axis",
            brief=f"D(i omega) = sum_n a_n(omega) z^n, z = e^{{-i omega tau}} (degree {deg}): "
                  "the coefficients a_n at omega.",
            details="coefficients[2 n] = Re a_n, coefficients[2 n + 1] = Im a_n; at a crossing\n"
                    "z = e^{-i omega tau} is a root on the unit circle.",
            arguments=(_arg(S.omega, "positive", "frequency omega (rad/s)"),),
            stages=(self._grouped_stage(),), outputs=outs,
            output_array="coefficients", source=self._doc("delay_coefficient_0"))

    def axis_polynomials(self) -> FunctionSpec:
        return FunctionSpec(
            name=self._name("axis_polynomials"), equation="analogue of (10), (11)",
            brief="D(i omega) = R0 + y R1 + i (I0 + y I1) with x = cos(omega tau), "
                  "y = sin(omega tau): the polynomials R0, R1, I0, I1 at (omega, x).",
            details="At a crossing y = -R0/R1 = -I0/I1 (the phase from a root x of E1).",
            arguments=(_arg(S.omega, "positive", "frequency omega (rad/s)"),
                       _arg(x_cos, doc="x = cos(omega tau)")),
            stages=(self._grouped_stage(),),
            outputs=tuple(Output(n, self._q(f"axis_{n}"), f"{n}(omega, x)")
                          for n in ("R0", "R1", "I0", "I1")),
            output_array="parts", source=self._doc("axis_R0"))

    def characteristic(self) -> FunctionSpec:
        lam = lam_re + sp.I * lam_im
        outs = _lowered([(n, self._q(k).subs(S.lam, lam), doc) for n, k, doc in (
            ("value", "characteristic", "D(lambda)"),
            ("d_lambda", "characteristic_d_lambda", "dD/dlambda"),
            ("d_tau", "characteristic_d_tau", "dD/dtau"))])
        return FunctionSpec(
            name=self._name("characteristic_function"), equation="analogue of (8)",
            brief="Characteristic function D(lambda; tau) and its lambda- and "
                  "tau-derivatives at complex lambda.",
            details="", arguments=(_arg(S.tau, "positive", "delay tau (s)"),
                                   _arg(lam_re, doc="Re lambda (s^-1)"),
                                   _arg(lam_im, doc="Im lambda (s^-1)")),
            outputs=outs, output_struct=self._name("characteristic"),
            source=self._doc("characteristic"))

    def on_axis(self) -> FunctionSpec:
        d = self._q("characteristic").subs(S.lam, sp.I * S.omega)
        harm, (value, d_omega, d_tau) = _harmonics(
            [d, sp.diff(d, S.omega), sp.diff(d, S.tau)], S.omega * S.tau, "wt")
        outs = _lowered([("value", value, "D(i omega)"),
                         ("d_omega", d_omega, "dD(i omega)/d omega"),
                         ("d_tau", d_tau, "dD(i omega)/d tau")])
        return FunctionSpec(
            name=self._name("characteristic_on_axis"), equation="analogue of (8), (10), (11)",
            brief="D(i omega; tau) split into real and imaginary parts, with their omega- and "
                  "tau-derivatives (the Jacobian of Newton's method on D = 0).",
            details="", arguments=(_arg(S.omega, "positive", "frequency omega (rad/s)"),
                                   _arg(S.tau, "positive", "delay tau (s)")),
            stages=harm, outputs=outs, output_struct="hb_on_axis",
            source=self._doc("characteristic"))

    def root_sensitivity(self) -> FunctionSpec:
        # e^{-n lambda tau} = E^n with E = e^{-lambda tau} named: one exp, one sin and cos
        e_re, e_im, e_mod = sp.symbols("E_re E_im E_mod", real=True)
        unit = e_re + sp.I * e_im

        def power(arg: sp.Expr) -> sp.Expr:
            n = sp.simplify(arg / (-S.lam * S.tau))
            if not n.is_integer:
                raise ArithmeticError(f"unexpected exponential exp({arg})")
            return unit ** int(n)

        e = self._q("root_sensitivity").replace(sp.exp, power)
        e = e.subs(S.lam, lam_re + sp.I * lam_im)
        powers = (Stage("|E| = e^{-Re lambda tau}", ((e_mod, sp.exp(-lam_re * S.tau)),)),
                  Stage("E = e^{-lambda tau} = E_re + i E_im", (
                      (e_re, e_mod * sp.cos(lam_im * S.tau)),
                      (e_im, -e_mod * sp.sin(lam_im * S.tau)))))
        o_re, o_im = _lowered([("dlambda_dtau", e, "d lambda/d tau")])
        return FunctionSpec(
            name=self._name("root_sensitivity"), equation="analogue of (19)",
            brief="d lambda/d tau of a simple root lambda of D at delay tau.",
            details="At lambda = i omega: Re > 0 means the pair moves into the right "
                    "half-plane as tau grows.",
            arguments=(_arg(S.tau, "nonnegative", "delay tau (s)"),
                       _arg(lam_re, doc="Re lambda (s^-1)"),
                       _arg(lam_im, doc="Im lambda (s^-1)")),
            stages=powers,
            outputs=(Output("re_dlambda_dtau", o_re.expr, "Re d lambda/d tau (s^-2)"),
                     Output("im_dlambda_dtau", o_im.expr, "Im d lambda/d tau (s^-2)")),
            source=self._doc("root_sensitivity"))

    def zero_delay(self) -> FunctionSpec:
        return FunctionSpec(
            name=self._name("zero_delay_polynomial"), equation="analogue of (8)",
            brief="D at tau = 0: c_2 lambda^2 + c_1 lambda + c_0.",
            details="", arguments=(),
            outputs=tuple(Output(f"c_{k}", self._q(f"zero_delay_c{k}"),
                                 f"coefficient of lambda^{k}") for k in (2, 1, 0)),
            output_struct=self._name("quadratic"), source=self._doc("zero_delay_c2"))

    def static_boundary(self) -> FunctionSpec | None:
        if "static_boundary_P" not in self.quantities:
            return None
        return FunctionSpec(
            name=self._name("static_boundary"), equation="analogue of (12)",
            brief="Static boundary: the P at which lambda = 0 is a root (any D).",
            details="", arguments=(),
            outputs=(Output("P_static", self._q("static_boundary_P"),
                            "P of the static boundary (s^-2)"),),
            source=self._doc("static_boundary_P"))

    def d_subdivision(self) -> FunctionSpec | None:
        if "d_subdivision_P" not in self.quantities:
            return None
        return FunctionSpec(
            name=self._name("d_subdivision"), equation="analogue of (13), (14)",
            brief="D-subdivision point: (P, D) for which lambda = i omega is a root.",
            details="", arguments=(_arg(S.omega, "positive", "frequency omega (rad/s)"),
                                   _arg(S.tau, "positive", "delay tau (s)")),
            outputs=(Output("P_boundary", self._q("d_subdivision_P"), "P(omega, tau) (s^-2)"),
                     Output("D_boundary", self._q("d_subdivision_D"), "D(omega, tau) (s^-1)")),
            output_struct=self._name("pd_point"), source=self._doc("d_subdivision_P"))

    def _hopf_arguments(self) -> tuple[Argument, ...]:
        return (_arg(S.omega_c, "positive", "critical frequency omega_c (rad/s)"),
                _arg(S.tau_c, "positive", "critical delay tau_c (s)"))

    @cache  # noqa: B019 -- one instance per description (see specs())
    def _secular_stages(self) -> tuple[tuple[Stage, ...], dict[str, tuple[Stage, dict]]]:
        """The stages of the secular coefficients (31), shared by the multiple scales' gamma
        and Delta and by the split of Delta: the harmonics of Omega and, per coefficient, the
        stage of its real and imaginary parts with their names (each lowered once).  The
        cubic coefficient is c_g + c_s/alpha^2 of its two parts (exactly, by
        :func:`derive.models.derivation.secular_cubic_split`), not lowered a second time."""
        keys = {"rdot": "secular_rdot", "mu": "secular_mu",
                "cubic_g": "secular_cubic_geometric", "cubic_s": "secular_cubic_saturation"}
        harm, exprs = _harmonics([self._q(k) for k in keys.values()])
        # the saturation part is factored (J_A^3 b U^2 Ubar of one linear form U, see
        # derive.models.derivation.saturation_cubic): lowered as it stands, not expanded
        e = {k: _in_stiffness_sum(x, expand=k != "cubic_s")
             for k, x in zip(keys, exprs, strict=True)}
        split, names = _complex_stage(
            "R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part",
            [("cubic_g", e["cubic_g"]), ("cubic_s", e["cubic_s"])], expand=False)
        c_re, c_im = sp.symbols("cubic_re cubic_im", real=True)
        (g_re, g_im), (s_re, s_im) = names["cubic_g"], names["cubic_s"]
        cubic = Stage("coefficient of R^2 conj(R) (the cubic form): geometric + saturation "
                      "/ alpha^2", ((c_re, g_re + s_re / S.alpha**2),
                                    (c_im, g_im + s_im / S.alpha**2)))
        return harm, {
            "rdot": _complex_stage("coefficient of R'(T_1) in the secular terms (31)",
                                   [("rdot", e["rdot"])]),
            "mu": _complex_stage("coefficient of mu_1 R (the linear part)", [("mu", e["mu"])]),
            "split": (split, names),
            "cubic": (cubic, {"cubic": (c_re, c_im)}),
        }

    def hopf_multiple_scales(self) -> FunctionSpec:
        """gamma = -(mu_1 R coefficient)/(R' coefficient), Delta = -(R^2 Rbar coefficient)/
        (R' coefficient) of the secular terms (31), by stages."""
        harm, parts = self._secular_stages()
        (s_rdot, n_rdot), (s_mu, n_mu), (s_split, _), (s_cub, n_cub) = (
            parts[k] for k in ("rdot", "mu", "split", "cubic"))
        mod2 = sp.Symbol("rdot_mod2", real=True)
        den = Stage("denominator |R' coefficient|^2",
                    ((mod2, n_rdot["rdot"][0] ** 2 + n_rdot["rdot"][1] ** 2),))
        g_re, g_im = _ratio(n_mu["mu"], n_rdot["rdot"], mod2, -1)
        d_re, d_im = _ratio(n_cub["cubic"], n_rdot["rdot"], mod2, -1)
        return self._hopf_spec(
            "hopf_coefficients", "analogue of (32), (33)",
            "multiple scales ((24)-(32) on the model's equation)",
            (STIFFNESS_SUM, *harm, s_rdot, s_mu, s_split, s_cub, den), (g_re, g_im, d_re, d_im),
            "secular_rdot")

    def hopf_direct(self) -> FunctionSpec:
        """gamma = i omega_c + tau_c d lambda/d tau, Delta = C(q, q, conj q)/(2 chi'(i Omega)),
        by stages."""
        lam = {S.lam: sp.I * S.omega_c, S.tau: S.tau_c}
        harm, exprs = _harmonics(
            [self._q("characteristic_d_lambda").subs(lam), self._q("characteristic_d_tau")
             .subs(lam), self._q("resonant_cubic"), self._q("projection_denominator")])
        d_lam, d_tau, cubic, den = map(_in_stiffness_sum, exprs)
        s_d, n_d = _complex_stage("dD/dlambda and dD/dtau at lambda = i omega_c (for (19))",
                                  [("D_lambda", d_lam), ("D_tau", d_tau)])
        s_c, n_c = _complex_stage("resonant cubic C(q, q, conj q), q the critical eigenfunction",
                                  [("cubic", cubic)])
        s_p, n_p = _complex_stage("projection denominator 2 chi'(i Omega)",
                                  [("denominator", den)])
        m_l, m_p = sp.symbols("D_lambda_mod2 denominator_mod2", real=True)
        mods = Stage("moduli |dD/dlambda|^2 and |2 chi'(i Omega)|^2", (
            (m_l, n_d["D_lambda"][0] ** 2 + n_d["D_lambda"][1] ** 2),
            (m_p, n_p["denominator"][0] ** 2 + n_p["denominator"][1] ** 2)))
        s_re, s_im = _ratio(n_d["D_tau"], n_d["D_lambda"], m_l, -1)  # d lambda/d tau (19)
        d_re, d_im = _ratio(n_c["cubic"], n_p["denominator"], m_p)
        return self._hopf_spec(
            "hopf_coefficients_direct", "(19) and the centre-manifold projection",
            "the direct route (implicit differentiation, centre-manifold projection)",
            (STIFFNESS_SUM, *harm, s_d, s_c, s_p, mods),
            (S.tau_c * s_re, S.omega_c + S.tau_c * s_im, d_re, d_im), "resonant_cubic")

    def _hopf_spec(self, suffix: str, equation: str, route: str, stages: tuple[Stage, ...],
                   values: tuple[sp.Expr, ...], source: str) -> FunctionSpec:
        names = (("re_gamma", "Re gamma (per unit of mu, s^-1)"), ("im_gamma", "Im gamma"),
                 ("re_delta", "Re Delta"), ("im_delta", "Im Delta"))
        return FunctionSpec(
            name=self._name(suffix), equation=equation,
            brief=f"gamma and Delta of the amplitude equation, scaled time T = t/tau, by {route}.",
            details="R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.",
            arguments=self._hopf_arguments(), stages=stages,
            outputs=tuple(Output(n, v, d) for (n, d), v in zip(names, values, strict=True)),
            output_struct=self._name("hopf"), source=self._doc(source))

    def delta_split(self) -> FunctionSpec:
        """Delta = Delta_g + Delta_s/alpha^2 of the multiple scales: the parts of the R^2 Rbar
        coefficient (31) of the geometric and of the saturation nonlinearity over minus the
        R' coefficient, by stages."""
        harm, parts = self._secular_stages()
        (s_rdot, n_rdot), (s_cub, n_cub) = parts["rdot"], parts["split"]
        mod2 = sp.Symbol("rdot_mod2", real=True)
        den = Stage("denominator |R' coefficient|^2",
                    ((mod2, n_rdot["rdot"][0] ** 2 + n_rdot["rdot"][1] ** 2),))
        g_re, g_im = _ratio(n_cub["cubic_g"], n_rdot["rdot"], mod2, -1)
        s_re, s_im = _ratio(n_cub["cubic_s"], n_rdot["rdot"], mod2, -1)
        return FunctionSpec(
            name=self._name("delta_split"), equation="Re Delta = A + B/alpha^2",
            brief="Delta = Delta_g + Delta_s/alpha^2 (multiple scales, scaled time): the parts "
                  "of the geometric and of the saturation nonlinearity.",
            details="alpha enters only the cubic saturation term, so the split is exact;\n"
                    "A = re_delta_g, B = re_delta_s (Nm^2).",
            arguments=self._hopf_arguments(), stages=(STIFFNESS_SUM, *harm, s_rdot, s_cub, den),
            outputs=(Output("re_delta_g", g_re, "A = Re Delta_g (geometric part)"),
                     Output("im_delta_g", g_im, "Im Delta_g"),
                     Output("re_delta_s", s_re,
                            "B = Re Delta_s (saturation part times alpha^2, Nm^2)"),
                     Output("im_delta_s", s_im, "Im Delta_s (Nm^2)")),
            output_struct=self._name("delta_parts"), source=self._doc("secular_cubic_geometric"))

    def alpha_bautin(self) -> FunctionSpec:
        q = self.quantities["alpha_bautin"]
        a, b = q.args
        return FunctionSpec(
            name=self._name("alpha_bautin"), equation="Re Delta = A + B/alpha^2 = 0",
            brief="Torque limit alpha_B at which Re Delta vanishes (a Bautin point): the Hopf "
                  "point is supercritical on one side of it, subcritical on the other.",
            details="alpha_B = sqrt(-B/A) (Nm), A and B from <prefix>_delta_split; it exists "
                    "only where A B < 0.".replace("<prefix>", self.prefix),
            arguments=(_arg(a, doc="A = Re Delta_geometric"),
                       _arg(b, doc="B = Re Delta_saturation (Nm^2)")),
            requirements=(Requirement(a * b < 0, "NO_SOLUTION",
                                      "A B >= 0: Re Delta has one sign for every alpha"),),
            outputs=(Output("alpha_B", q.expr, "torque limit alpha_B (Nm)"),),
            uses_parameters=False, source=self._doc("alpha_bautin"))

    def steady_amplitude(self) -> FunctionSpec:
        q = self.quantities["amplitude"]
        re_g, re_d, tau, tau_c = q.args
        (radicand,) = [p.base for p in q.expr.atoms(sp.Pow) if p.exp == sp.Rational(1, 2)]
        return FunctionSpec(
            name=self._name("steady_amplitude"), equation="(36)",
            brief="Steady amplitude (36) of the bifurcating periodic solution.",
            details="rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta) (rad).",
            arguments=(_arg(re_g, doc="Re gamma"), _arg(re_d, doc="Re Delta"),
                       _arg(tau, "positive", "delay tau (s)"),
                       _arg(tau_c, "positive", "critical delay tau_c (s)")),
            requirements=(Requirement(sp.Ne(re_d, 0), "INVALID_ARGUMENT",
                                      "Re Delta = 0: degenerate Hopf point"),
                          Requirement(radicand >= 0, "NO_SOLUTION",
                                      "no periodic solution on this side of tau_c")),
            outputs=(Output("rho", q.expr, "amplitude rho of phi (rad)"),),
            uses_parameters=False, source=self._doc("amplitude"))

    def control_torque(self) -> FunctionSpec:
        q = self.quantities["control_torque"]
        return FunctionSpec(
            name=self._name("control_torque"), equation="analogue of (5)",
            brief="Delayed control torque Q of the model (saturated: " + self.desc.saturation
                  + ").",
            details="The delayed signals in, Q out: the control law of a sampled controller.",
            arguments=tuple(_arg(a) for a in q.args),
            outputs=(Output("Q", q.expr, "control torque Q (Nm)"),),
            source=self._doc("control_torque"))

    def foot_moment(self) -> FunctionSpec:
        q = self.quantities["foot_moment"]
        return FunctionSpec(
            name=self._name("foot_moment"), equation="(4)",
            brief="Foot spring moment M_f = k_f r_0 phi of (4), the foot-pressure signal.",
            details="", arguments=(_arg(q.args[0], doc="phi(t) (rad)"),),
            outputs=(Output("M_f", q.expr, "M_f(t) (Nm)"),), source=self._doc("foot_moment"))

    def plant_acceleration(self) -> FunctionSpec:
        q = self.quantities["plant_acceleration"]
        phi, torque = q.args
        return FunctionSpec(
            name=self._name("plant_acceleration"), equation="(3)",
            brief="phi'' of the pendulum (3) for a given active torque Q (the plant alone).",
            details="For a sampled controller that computes Q itself.",
            arguments=(_arg(phi, doc="phi(t) (rad)"),
                       _arg(torque, doc="active control torque Q(t) (Nm)")),
            outputs=(Output("phi_ddot", q.expr, "phi''(t) (rad/s^2)"),),
            source=self._doc("plant_acceleration"))

    def rhs(self) -> FunctionSpec:
        q = self.quantities["rhs"]
        return FunctionSpec(
            name=self._name("rhs"), equation="analogue of (3) with (4), (5)",
            brief="Right-hand side phi'' of the full nonlinear model in original time t.",
            details="For simulation: current and delayed states in, phi'' out.",
            arguments=tuple(_arg(a) for a in q.args),
            outputs=(Output("phi_ddot", q.expr, "phi''(t) (rad/s^2)"),), source=self._doc("rhs"))

    def scaled_rhs(self) -> FunctionSpec:
        q = self.quantities["scaled_rhs"]
        return FunctionSpec(
            name=self._name("scaled_rhs"), equation="analogue of (22)",
            brief="Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time "
                  "T = t/tau.",
            details="x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n).",
            arguments=(*(_arg(s) for s in q.args[:-1]), _arg(S.tau, "positive", "delay tau (s)")),
            outputs=(Output("x_ddot", q.expr, "d^2phi/dT^2 (rad)"),),
            source=self._doc("scaled_rhs"))

    def jacobian(self, base: FunctionSpec, suffix: str, brief: str) -> FunctionSpec:
        (value,) = base.outputs
        outs = (value,) + tuple(Output(f"d_{a.name}", sp.diff(value.expr, a.symbol),
                                       f"d {value.name} / d {a.name}") for a in base.arguments)
        return FunctionSpec(
            name=self._name(suffix), equation=base.equation, brief=brief,
            details="The value and its exact partial derivatives (SymPy).",
            arguments=base.arguments, outputs=outs,
            output_struct=self._name(suffix.replace("jacobian", "derivatives")),
            source=base.source)

    @cache  # noqa: B019 -- one instance per description (see specs())
    def all(self) -> tuple[FunctionSpec, ...]:
        """Every closed-form function of the model's C library, in header order."""
        optional = (self.static_boundary(), self.d_subdivision())
        rhs, srhs = self.rhs(), self.scaled_rhs()
        return (self.derived_parameters(), self.frequency_polynomial(),
                self.elimination_polynomial(), self.delay_polynomial(), self.axis_polynomials(),
                self.characteristic(),
                self.on_axis(),
                self.root_sensitivity(), self.zero_delay(),
                *(f for f in optional if f is not None),
                self.hopf_multiple_scales(), self.hopf_direct(), self.steady_amplitude(),
                self.delta_split(), self.alpha_bautin(),
                self.control_torque(), self.foot_moment(), self.plant_acceleration(), rhs,
                self.jacobian(rhs, "rhs_jacobian", "phi'' and its Jacobian in the current and "
                              "delayed states."),
                srhs,
                self.jacobian(srhs, "scaled_rhs_jacobian", "d^2phi/dT^2 in scaled time and its "
                              "Jacobian in the states and tau."))


@cache
def specs(desc: ModelDescription) -> ModelSpecs:
    return ModelSpecs(desc)


def solver_structs(prefix: str) -> tuple[tuple[str, str, tuple[tuple[str, str, str], ...]], ...]:
    """The struct of the Hopf point: the first loss of stability and gamma, Delta of the
    multiple-scales route (the direct route is hopf_coefficients_direct, a separate call)."""
    return ((f"{prefix}_hopf_result", "The first loss of stability and its Hopf coefficients.", (
        ("double", "tau_c", "critical delay tau_c (s)"),
        ("double", "omega_c", "critical frequency omega_c (rad/s)"),
        ("double", "re_gamma", "Re gamma (multiple scales, scaled time)"),
        ("double", "im_gamma", "Im gamma (multiple scales)"),
        ("double", "re_delta", "Re Delta (multiple scales, scaled time)"),
        ("double", "im_delta", "Im Delta (multiple scales)"),
        ("int", "supercritical", "1 if Re Delta < 0 (supercritical), else 0"),
        ("int", "branch", "k of the critical crossing: tau = (theta + 2 k pi)/omega"),
        ("int", "unstable_roots_at_zero_delay", "roots of D with Re > 0 just above tau = 0"))),)


#: the runtime's structs, as the ABI sees them (layouts of hb_runtime.h)
RUNTIME_STRUCTS: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] = (
    ("hb_crossing", (("tau", "double"), ("omega", "double"), ("re_dlambda_dtau", "double"),
                     ("direction", "int"), ("branch", "int"))),
    ("hb_on_axis", tuple((f"{n}_{p}", "double") for n in ("value", "d_omega", "d_tau")
                         for p in ("re", "im"))),
)


@cache
def _in_precision(code: str, precision: str) -> str:
    """A hand-written C condition (:data:`PARAMETER_CHECKS`) in ``precision``: f-suffixed
    literals and fabsf in float."""
    if precision == "double":
        return code
    return re.sub(r"\b(\d+\.\d+)\b", r"\1f", code).replace("fabs(", "fabsf(")


def header_costs(name: str, prefix: str, precision: str) -> dict | None:
    """The measured worst cases of a model's public functions for its header
    (derive/codegen/embedded_costs.py, written by derive.bench.bench_embedded): the float
    library on the Cortex-M4F, the double one on the Cortex-M7; None for a model not
    measured.  The control fast path's functions are left to its own header."""
    from derive.codegen.embedded_costs import CASES, COSTS

    target = "m4f" if precision == "float" else "m7"
    rows = [{"name": f"{prefix}_{fn}", "instructions": f"{insns:,}", "stack": f"{stack:,}"}
            for (model, tgt, fn), (insns, stack) in COSTS.items()
            if model == name and tgt == target
            and not (fn.startswith("controller_") or fn == "control_tick")]
    if not rows:
        return None
    cpu = "Cortex-M4F (float)" if precision == "float" else "Cortex-M7 (double)"
    return {"cpu": cpu, "cases": CASES, "rows": rows}


def c_context(desc: ModelDescription, precision: str = "double") -> dict:
    """Plain data for templates/model/*: statuses, parameters, structs, functions (CSE done,
    printed, wrapped), the sizes the runtime needs; in ``precision`` ("double": prefix
    <name>, runtime hb_*; "float": prefix <name>_float, runtime hbf_*).  Computed once per
    description and precision (a model's rendering asks for it eight times: the header, the
    source, the ABI, the CasADi and control contexts); each call returns a copy of its own."""
    return copy.deepcopy(_c_context(desc, precision))


@cache
def _c_context(desc: ModelDescription, precision: str) -> dict:
    sp_ = specs(desc)
    base = sp_.prefix
    suffix, rt = PRECISION_NAMES[precision]
    prefix = base + suffix
    target = C_TARGETS[precision]
    real = target.real

    def renamed(name: str | None) -> str | None:
        """A C name of the double library in this precision."""
        if name is None or precision == "double":
            return name
        if name.startswith(base + "_"):
            return prefix + name[len(base):]
        return rt + name[2:] if name.startswith("hb_") else name

    fields = parameter_fields(desc)
    fns = sp_.all()
    structs, seen = [], {"hb_on_axis"}
    for s in fns:
        if s.output_struct and s.output_struct not in seen:
            seen.add(s.output_struct)
            structs.append({"name": renamed(s.output_struct), "doc": s.brief,
                            "fields": struct_fields(s, real)})
    structs += [{"name": renamed(n), "doc": d,
                 "fields": [{"type": real if t == "double" else t, "name": f, "doc": fd}
                            for t, f, fd in fl]}
                for n, d, fl in solver_structs(base)]
    freq_deg = len(sp_.frequency_coefficients()) - 1
    e_deg = int(sp_._q("elimination_degree"))
    delay_deg = int(sp_._q("delay_degree"))
    functions = []
    for s in fns:
        data = dict(c_function_data(s, target=target, parameter_fields=fields))
        data["name"] = renamed(data["name"])
        data["output_struct"] = renamed(data["output_struct"])
        functions.append(data)
    by_name = {f["name"]: f for f in functions}
    return {
        "prefix": prefix,
        "PREFIX": prefix.upper(),
        "base_prefix": base,
        "precision": precision,
        "real": real,
        "rt": rt,
        "zero": target.literal("0.0"),
        "model": {"name": desc.name, "saturation": desc.saturation,
                  "channels": [{"signal": c.signal, "delay": c.delay} for c in desc.channels]},
        "statuses": [{"name": n, "value": v, "doc": d.replace("<prefix>", prefix)}
                     for n, v, d in STATUSES],
        "parameter_fields": [{"name": n, "doc": d} for n, _, d in fields],
        "parameter_checks": [{"condition": _in_precision(c, precision), "doc": d}
                             for c, d in parameter_checks(desc)],
        "structs": structs,
        "runtime_structs": [{"name": n, "fields": [{"name": f, "type": t} for f, t in fl]}
                            for n, fl in RUNTIME_STRUCTS],
        "functions": functions,
        "frequency_degree": freq_deg,
        "s_degree": freq_deg // 2,
        "elimination_degree": e_deg,
        "delay_degree": delay_deg,
        "max_degree": max(freq_deg // 2, e_deg, delay_deg, 2),
        "max_branches": freq_deg // 2 * e_deg * 2,
        "states": [a["name"] for a in by_name[f"{prefix}_scaled_rhs"]["arguments"][:-1]],
        "rhs_inputs": [a["name"] for a in by_name[f"{prefix}_rhs"]["arguments"]],
        "control_inputs": [a["name"] for a in by_name[f"{prefix}_control_torque"]["arguments"]],
        "costs": header_costs(desc.name, prefix, precision),
    }


@cache
def casadi_context(desc: ModelDescription) -> dict:
    """Plain data for templates/model/MODEL_casadi.py.jinja: every closed form as a builder
    with inputs (p, A, arguments...): p the paper's nine parameters, A the acceleration gain
    (ignored by a model without an acceleration channel)."""
    sp_ = specs(desc)
    fields = parameter_fields(desc)
    entries = []
    for s in sp_.all():
        data = c_function_data(s, target=CASADI_TARGET, parameter_fields=fields)
        params = [{"name": p["name"], "binding": f"p[{p['index']}]"}
                  for p in data["parameters"] if p["name"] != "A"]
        inputs = (["p", "A"] if s.uses_parameters else []) + [a["name"] for a in data["arguments"]]
        entries.append({**data, "py_name": s.name.removeprefix(sp_.prefix + "_"),
                        "inputs": inputs, "bindings": params,
                        "output_names": [o["name"] for o in data["outputs"]],
                        "output_locals": [o["local"] for o in data["outputs"]]})
    ctx = c_context(desc)
    return {"prefix": sp_.prefix, "model": ctx["model"], "states": ctx["states"],
            "parameter_fields": [{"name": n, "doc": d} for n, _, d in PARAMETER_FIELDS],
            "functions": entries}


@cache
def control_context(desc: ModelDescription, precision: str = "double") -> dict:
    """Plain data for templates/model/MODEL_control.*: the control-law fast path of a sampled
    controller in ``precision``.  The derivation's control torque Q (the analogue of (5)) is
    split into what depends on the parameters only -- the gains J_A K of the channels, alpha
    and 1/alpha, the foot gain k_f r_0 of (4) -- computed once by ``<prefix>_controller_init``
    (which validates the parameters), and the per-tick law Q = alpha tanh((1/alpha) sum_i
    (J_A K_i) s_i) (or the sum without saturation) on the prepared constants."""
    sp_ = specs(desc)
    target = C_TARGETS[precision]
    suffix, _ = PRECISION_NAMES[precision]
    lib = sp_.prefix + suffix  # the library whose parameter struct the controller takes
    q = sp_.quantities["control_torque"]
    inputs = list(q.args)
    tanh_terms = list(q.expr.atoms(sp.tanh))
    u = sp.expand(tanh_terms[0].args[0] * S.alpha) if tanh_terms else sp.expand(q.expr)
    if tanh_terms and sp.simplify(q.expr - S.alpha * sp.tanh(u / S.alpha)) != 0:
        raise ArithmeticError(f"model {desc.name}: the control torque is not alpha tanh(u/alpha)")
    gains = [(f"gain_{a.name}", sp.diff(u, a)) for a in inputs]
    if sp.simplify(u - sum(g * a for (_, g), a in zip(gains, inputs, strict=True))) != 0:
        raise ArithmeticError(f"model {desc.name}: the control torque is not linear in u")
    foot = sp_.quantities["foot_moment"]
    (phi,) = foot.args
    prepared = [*gains, ("alpha", S.alpha), ("inv_alpha", 1 / S.alpha),
                ("foot_gain", sp.simplify(foot.expr / phi))]
    if not tanh_terms:
        prepared = [e for e in prepared if e[0] not in ("alpha", "inv_alpha")]
    rename = {sym: sp.Symbol(f"p->{name}", real=True)
              for name, sym, _ in parameter_fields(desc)}
    k = {name: sp.Symbol(f"c->{name}", real=True) for name, _ in prepared}
    law = sum(k[g] * sp.Symbol(a.name, real=True) for (g, _), a in zip(gains, inputs,
                                                                      strict=True))
    if tanh_terms:
        law = k["alpha"] * sp.tanh(k["inv_alpha"] * law)
    doc = {"alpha": "alpha, the torque limit (Nm)", "inv_alpha": "1/alpha (1/Nm)",
           "foot_gain": "k_f r_0 = k_f k_t/(k_f + k_t), M_f = foot_gain phi (4) (Nm)"}
    ctx = c_context(desc, precision)
    by_input = {channel_input(ch).name: ch for ch in desc.channels}
    return {
        "prefix": lib,
        "PREFIX": lib.upper(),
        "base_prefix": sp_.prefix,
        "name": f"{lib}_controller",
        "file": f"{sp_.prefix}_control{suffix}",
        "precision": precision,
        "runtime": "hbf" if precision == "float" else "hb",  # the runtime's names
        "real": target.real,
        "zero": target.literal("0.0"),
        "model": ctx["model"],
        "saturation": desc.saturation,
        "parameter_fields": ctx["parameter_fields"],
        "parameter_checks": ctx["parameter_checks"],
        "prepared": [{"name": n, "value": c_code(e.xreplace(rename), precision),
                      "doc": doc.get(n, f"J_A times the gain of {n[5:]} (Nm per unit)")}
                     for n, e in prepared],
        "inputs": [{"name": a.name, "signal": by_input[a.name].signal,
                    "delay": by_input[a.name].delay,
                    "doc": _KIND_DOC[a.name.rpartition("_")[0]].format(
                        n=a.name.rpartition("_")[2])} for a in inputs],
        "law": target.statement_rhs("q", c_code(law, precision)),
        "foot_law": c_code(k["foot_gain"] * sp.Symbol("phi", real=True), precision),
        "max_delay": max(ch.delay for ch in desc.channels),
    }
