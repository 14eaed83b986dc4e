"""Generated C and CasADi for a model description (:mod:`derive.description`), one folder each.

The function specifications are built from :func:`derive.model_analysis.model_quantities` of
the description (never typed in): the derived parameters a, b, F_r, the coefficients of the
frequency polynomial (the analogue of (17), in omega) and of E1(x; omega) = R0 I1 - I0 R1 (a
polynomial in x = cos(omega tau)), the characteristic function D(lambda; tau) (the analogue of
(8)) with its lambda- and tau-derivatives, D on the imaginary axis with its omega- and
tau-derivatives (the Jacobian of Newton's method), d lambda/d tau (the analogue of (19)),
D at tau = 0, gamma and Delta by multiple scales and by the direct route, and the full
nonlinear right-hand side in scaled time.  Complex quantities are split into real and
imaginary parts by :class:`~derive.codegen.codegen_util.ComplexLowering`, so the C needs no
complex.h.  The same machinery as the paper's library prints them: :class:`FunctionSpec`,
:func:`c_function_data` (CSE, C and CasADi printers), the templates' shared macros.

C identifiers start with a prefix, the model name (which must be a C identifier); the folder
``generated/<name>/`` holds ``<name>.h``, ``<name>.c``, ``<name>_roots.c``, ``<name>_abi.py``
and ``<name>_casadi.py``.
"""

from __future__ import annotations

import keyword
import re
from functools import cache

import sympy as sp

from derive import generalised as G
from derive import symbols as S
from derive.codegen import functions as FN
from derive.codegen.casadi_printer import casadi_code
from derive.codegen.codegen_util import (
    PARAMETER_FIELDS,
    Argument,
    ComplexLowering,
    FunctionSpec,
    Output,
    Stage,
    c_function_data,
    struct_fields,
)
from derive.codegen.render import render
from derive.description import A_gain, DescriptionError, ModelDescription
from derive.model_analysis import model_quantities

#: the acceleration gain as a parameter-struct field (models with an acceleration channel)
ACCELERATION_FIELD = ("A", A_gain, "acceleration gain A = K_a/J_A (dimensionless), |A| < 1")
#: hard bound on the crossings scanned by the C root solvers
MAX_CROSSINGS = 100000
#: folder and template names of a model's files: output suffix -> template
TARGETS: tuple[tuple[str, str], ...] = (
    (".h", "model/MODEL.h.jinja"),
    (".c", "model/MODEL.c.jinja"),
    ("_roots.c", "model/MODEL_roots.c.jinja"),
    ("_abi.py", "model/MODEL_abi.py.jinja"),
    ("_casadi.py", "model/MODEL_casadi.py.jinja"),
)
#: names that cannot be a model's C prefix or folder under generated/
_RESERVED = frozenset({
    "c", "casadi", "auto", "break", "case", "char", "const", "continue", "default", "do",
    "double", "else", "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long",
    "register", "restrict", "return", "short", "signed", "sizeof", "static", "struct",
    "switch", "typedef", "union", "unsigned", "void", "volatile", "while",
})

lam_re, lam_im = FN.lam_re, FN.lam_im


def c_prefix(desc: ModelDescription) -> str:
    """The C prefix (and folder name) of a model: its name, which must be a C identifier."""
    name = desc.name
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]{0,39}", name) or name.lower() in _RESERVED \
            or keyword.iskeyword(name) or name == "balance":
        raise DescriptionError(
            f"model name {name!r} cannot name generated code: it must be a C identifier "
            "(letters, digits, _; not starting with a digit; at most 40 characters; not a C "
            "keyword, 'c', 'casadi' or 'balance')")
    return name


def parameter_fields(desc: ModelDescription) -> tuple[tuple[str, sp.Symbol, str], ...]:
    """Fields of ``<prefix>_params``: the paper's nine, plus A with an acceleration channel."""
    return PARAMETER_FIELDS + ((ACCELERATION_FIELD,) if desc.neutral else ())


def parameter_checks(desc: ModelDescription) -> tuple[tuple[str, str], ...]:
    """Validity of a parameter set (beyond finite fields): the paper's, and |A| < 1 for a
    neutral model (its essential spectrum is unstable otherwise)."""
    extra = (("fabs(p->A) < 1.0", "|A| < 1 (stable essential spectrum)"),) if desc.neutral \
        else ()
    return FN.PARAMETER_CHECKS + extra


def statuses(desc: ModelDescription) -> tuple[tuple[str, int, str], ...]:
    prefix = c_prefix(desc)
    return tuple((n, v, d.replace("balance_", f"{prefix}_").replace("BALANCE_",
                                                                     f"{prefix.upper()}_"))
                 for n, v, d in FN.STATUSES)


def _arg(name: str, symbol: sp.Symbol, domain: str, doc: str) -> Argument:
    return Argument(name, symbol, domain, doc)


def _q(desc: ModelDescription, name: str) -> sp.Expr:
    return model_quantities(desc)[name].expr


def _grouped_stage(desc: ModelDescription) -> Stage:
    """c_ab = a + b and F_r, the two groups the frequency polynomial and E1 are written in."""
    return Stage("derived parameters c_ab = a + b and F_r (after (7), (23))",
                 ((G.a_plus_b, _q(desc, "a") + _q(desc, "b")), (S.F_r, _q(desc, "F_r"))))


def frequency_coefficients(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """Coefficients of the frequency polynomial in omega, highest power first (monic)."""
    q = model_quantities(desc)
    deg = int(q["frequency_degree"].expr)
    coeffs = tuple(q[f"frequency_coefficient_{i}"].expr for i in range(deg + 1))
    if deg % 2 or any(sp.simplify(c) != 0 for c in coeffs[1::2]) or coeffs[0] != 1:
        raise ArithmeticError(f"model {desc.name}: the frequency polynomial is not monic and "
                              "even in omega")
    return coeffs


def elimination_coefficients(desc: ModelDescription) -> tuple[sp.Expr, ...]:
    """Coefficients of E1(x; omega) as a polynomial in x = cos(omega tau), highest first."""
    return tuple(sp.Poly(_q(desc, "E1"), G.x_cos).all_coeffs())


def _lowered(outputs: list[tuple[str, sp.Expr, str]]) -> tuple[Output, ...]:
    """Outputs ``name_re``, ``name_im`` of complex expressions (real arithmetic only)."""
    low = ComplexLowering("z")
    parts = [(name, low.split(expr), doc) for name, expr, doc in outputs]
    outs: list[Output] = []
    for name, (re_, im_), doc in parts:
        outs += [Output(f"{name}_re", low.resolve(re_), f"Re {doc}"),
                 Output(f"{name}_im", low.resolve(im_), f"Im {doc}")]
    return tuple(outs)


class ModelSpecs:
    """The function specifications of one model (names prefixed by its C prefix)."""

    def __init__(self, desc: ModelDescription) -> None:
        self.desc = desc
        self.prefix = c_prefix(desc)
        self.quantities = model_quantities(desc)

    def _name(self, suffix: str) -> str:
        return f"{self.prefix}_{suffix}"

    def _doc(self, key: str) -> str:
        q = self.quantities[key]
        return f"{q.description} ({q.equation}), from generalised.quantities of {self.desc.name}"

    def derived_parameters(self) -> FunctionSpec:
        q = self.quantities
        return FunctionSpec(
            name=self._name("derived_parameters"), equation="after (7), (23)",
            brief="Derived parameters a, b and F_r of the normalised equation.",
            details="", arguments=(),
            outputs=(Output("a", q["a"].expr, FN._DERIVED_DOC[S.a]),
                     Output("b", q["b"].expr, FN._DERIVED_DOC[S.b]),
                     Output("F_r", q["F_r"].expr, FN._DERIVED_DOC[S.F_r])),
            output_struct=self._name("derived"), source=self._doc("a"))

    def frequency_polynomial(self) -> FunctionSpec:
        coeffs = frequency_coefficients(self.desc)
        deg = len(coeffs) - 1
        return FunctionSpec(
            name=self._name("frequency_coefficients"), equation="analogue of (17)",
            brief=f"Coefficients of the frequency polynomial (degree {deg} in omega, even).",
            details="sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;\n"
                    "odd powers vanish identically: a polynomial in s = omega^2.",
            arguments=(), stages=(_grouped_stage(self.desc),),
            outputs=tuple(Output(f"c_{i}", c, f"coefficient of omega^{deg - i}")
                          for i, c in enumerate(coeffs)),
            output_array="coefficients", source=self._doc("frequency_coefficient_0"))

    def elimination_polynomial(self) -> FunctionSpec:
        coeffs = elimination_coefficients(self.desc)
        deg = len(coeffs) - 1
        return FunctionSpec(
            name=self._name("elimination_coefficients"), equation="E1 of the elimination",
            brief=f"Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) "
                  f"(degree {deg}).",
            details="D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing\n"
                    "x is a real root of E1 in [-1, 1].",
            arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),),
            stages=(_grouped_stage(self.desc),),
            outputs=tuple(Output(f"e_{i}", c, f"coefficient of x^{deg - i}")
                          for i, c in enumerate(coeffs)),
            output_array="coefficients", source=self._doc("E1"))

    def characteristic(self) -> FunctionSpec:
        d = self.quantities["characteristic"].expr
        lam = lam_re + sp.I * lam_im
        outs = _lowered([("value", d.subs(S.lam, lam), "D(lambda)"),
                         ("d_lambda", sp.diff(d, S.lam).subs(S.lam, lam), "dD/dlambda"),
                         ("d_tau", sp.diff(d, S.tau).subs(S.lam, lam), "dD/dtau")])
        return FunctionSpec(
            name=self._name("characteristic_function"), equation="analogue of (8)",
            brief="Characteristic function D(lambda; tau) and its lambda- and "
                  "tau-derivatives at complex lambda.",
            details="", arguments=(_arg("tau", S.tau, "positive", "delay tau (s)"),
                                   _arg("lambda_re", lam_re, "finite", "Re lambda (s^-1)"),
                                   _arg("lambda_im", lam_im, "finite", "Im lambda (s^-1)")),
            outputs=outs, output_struct=self._name("characteristic"),
            source=self._doc("characteristic"))

    def on_axis(self) -> FunctionSpec:
        d = self.quantities["characteristic"].expr.subs(S.lam, sp.I * S.omega)
        outs = _lowered([("value", d, "D(i omega)"),
                         ("d_omega", sp.diff(d, S.omega), "dD(i omega)/d omega"),
                         ("d_tau", sp.diff(d, S.tau), "dD(i omega)/d tau")])
        return FunctionSpec(
            name=self._name("characteristic_on_axis"), equation="analogue of (8), (10), (11)",
            brief="D(i omega; tau) split into real and imaginary parts, with their omega- and "
                  "tau-derivatives (the Jacobian of Newton's method on D = 0).",
            details="", arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),
                                   _arg("tau", S.tau, "positive", "delay tau (s)")),
            outputs=outs, output_struct=self._name("on_axis"),
            source=self._doc("characteristic"))

    def root_sensitivity(self) -> FunctionSpec:
        e = self.quantities["root_sensitivity"].expr.subs(S.lam, lam_re + sp.I * lam_im)
        o_re, o_im = _lowered([("dlambda_dtau", e, "d lambda/d tau")])
        return FunctionSpec(
            name=self._name("root_sensitivity"), equation="analogue of (19)",
            brief="d lambda/d tau of a simple root lambda of D at delay tau.",
            details="At lambda = i omega: Re > 0 means the pair moves into the right "
                    "half-plane as tau grows.",
            arguments=(_arg("tau", S.tau, "nonnegative", "delay tau (s)"),
                       _arg("lambda_re", lam_re, "finite", "Re lambda (s^-1)"),
                       _arg("lambda_im", lam_im, "finite", "Im lambda (s^-1)")),
            outputs=(Output("re_dlambda_dtau", o_re.expr, "Re d lambda/d tau (s^-2)"),
                     Output("im_dlambda_dtau", o_im.expr, "Im d lambda/d tau (s^-2)")),
            source=self._doc("root_sensitivity"))

    def zero_delay(self) -> FunctionSpec:
        d = self.quantities["characteristic"].expr
        poly = sp.Poly(sp.expand(d.subs(S.tau, 0)), S.lam)
        if poly.degree() != 2:
            raise ArithmeticError(f"model {self.desc.name}: D at tau = 0 is not quadratic")
        return FunctionSpec(
            name=self._name("zero_delay_polynomial"), equation="analogue of (8)",
            brief="D at tau = 0: c_2 lambda^2 + c_1 lambda + c_0.",
            details="", arguments=(),
            outputs=(Output("c_2", poly.coeff_monomial(S.lam**2), "coefficient of lambda^2"),
                     Output("c_1", poly.coeff_monomial(S.lam), "coefficient of lambda"),
                     Output("c_0", poly.coeff_monomial(1), "constant term")),
            output_struct=self._name("quadratic"), source=self._doc("characteristic"))

    def hopf(self, direct: bool) -> FunctionSpec:
        g_key, d_key = ("gamma_direct", "Delta_direct") if direct else ("gamma", "Delta")
        g_re, g_im, d_re, d_im = _lowered([("gamma", self.quantities[g_key].expr, "gamma"),
                                           ("Delta", self.quantities[d_key].expr, "Delta")])
        route = "the direct route (implicit differentiation, centre-manifold projection)" \
            if direct else "multiple scales ((24)-(32) on the model's equation)"
        return FunctionSpec(
            name=self._name("hopf_coefficients_direct" if direct else "hopf_coefficients"),
            equation="(19), (8)-like" if direct else "analogue of (33)",
            brief=f"gamma and Delta of the amplitude equation, scaled time T = t/tau, by {route}.",
            details="R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.",
            arguments=(_arg("omega_c", S.omega_c, "positive", "critical frequency omega_c (rad/s)"),
                       _arg("tau_c", S.tau_c, "positive", "critical delay tau_c (s)")),
            outputs=(Output("re_gamma", g_re.expr, "Re gamma (per unit of mu, s^-1)"),
                     Output("im_gamma", g_im.expr, "Im gamma"),
                     Output("re_delta", d_re.expr, "Re Delta"),
                     Output("im_delta", d_im.expr, "Im Delta")),
            output_struct=self._name("hopf_direct" if direct else "hopf"),
            source=self._doc(g_key))

    def scaled_rhs(self) -> FunctionSpec:
        q = self.quantities["scaled_rhs"]
        kinds = {"x": "phi(T - {n})", "v": "dphi/dT (T - {n})", "w": "d^2phi/dT^2 (T - {n})"}
        args = tuple(_arg(s.name, s, "finite", kinds[s.name[0]].format(n=s.name[2:]) + " (rad)")
                     for s in q.args[:-1])
        return FunctionSpec(
            name=self._name("scaled_rhs"), equation="full model in scaled time",
            brief="Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time "
                  "T = t/tau.",
            details="x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n).",
            arguments=(*args, _arg("tau", S.tau, "positive", "delay tau (s)")),
            outputs=(Output("x_ddot", q.expr, "d^2phi/dT^2 (rad)"),),
            source=self._doc("scaled_rhs"))

    def static_boundary(self) -> FunctionSpec | None:
        if "static_boundary_P" not in self.quantities:
            return None
        return FunctionSpec(
            name=self._name("static_boundary"), equation="analogue of (12)",
            brief="Static boundary: the P at which lambda = 0 is a root (any D).",
            details="", arguments=(),
            outputs=(Output("P_static", self.quantities["static_boundary_P"].expr,
                            "P of the static boundary (s^-2)"),),
            source=self._doc("static_boundary_P"))

    def d_subdivision(self) -> FunctionSpec | None:
        if "d_subdivision_P" not in self.quantities:
            return None
        return FunctionSpec(
            name=self._name("d_subdivision"), equation="analogue of (13), (14)",
            brief="D-subdivision point: (P, D) for which lambda = i omega is a root.",
            details="", arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),
                                   _arg("tau", S.tau, "positive", "delay tau (s)")),
            outputs=(Output("P_boundary", self.quantities["d_subdivision_P"].expr,
                            "P(omega, tau) (s^-2)"),
                     Output("D_boundary", self.quantities["d_subdivision_D"].expr,
                            "D(omega, tau) (s^-1)")),
            output_struct=self._name("pd_point"), source=self._doc("d_subdivision_P"))

    @cache  # noqa: B019 -- one instance per description (see specs())
    def all(self) -> tuple[FunctionSpec, ...]:
        """Every closed-form function of the model's C library, in header order."""
        optional = (self.static_boundary(), self.d_subdivision())
        return (self.derived_parameters(), self.frequency_polynomial(),
                self.elimination_polynomial(), self.characteristic(), self.on_axis(),
                self.root_sensitivity(), self.zero_delay(),
                *(f for f in optional if f is not None),
                self.hopf(False), self.hopf(True), self.scaled_rhs())


@cache
def specs(desc: ModelDescription) -> ModelSpecs:
    return ModelSpecs(desc)


def solver_structs(prefix: str) -> tuple[tuple[str, str, tuple[tuple[str, str, str], ...]], ...]:
    """The root solvers' structs: a crossing and the Hopf point (both routes)."""
    hopf = (("double", "tau_c", "critical delay tau_c (s)"),
            ("double", "omega_c", "critical frequency omega_c (rad/s)"),
            ("double", "re_gamma", "Re gamma (multiple scales, scaled time)"),
            ("double", "im_gamma", "Im gamma (multiple scales)"),
            ("double", "re_delta", "Re Delta (multiple scales, scaled time)"),
            ("double", "im_delta", "Im Delta (multiple scales)"),
            ("double", "re_gamma_direct", "Re gamma (direct route)"),
            ("double", "im_gamma_direct", "Im gamma (direct route)"),
            ("double", "re_delta_direct", "Re Delta (direct route)"),
            ("double", "im_delta_direct", "Im Delta (direct route)"),
            ("int", "supercritical", "1 if Re Delta < 0 (supercritical), else 0"),
            ("int", "branch", "k of the critical crossing: tau = (theta + 2 k pi)/omega"),
            ("int", "unstable_roots_at_zero_delay", "roots of D with Re > 0 just above tau = 0"))
    return (
        (f"{prefix}_crossing", "A pair of roots +-i omega of D at delay tau.", (
            ("double", "tau", "delay tau at which +-i omega is a root (s)"),
            ("double", "omega", "frequency omega (rad/s)"),
            ("double", "re_dlambda_dtau", "Re d lambda/d tau there (s^-2)"),
            ("int", "direction", "sign of Re d lambda/d tau: +1 into the right half-plane"),
            ("int", "branch", "k: tau = (theta + 2 k pi)/omega, theta in [0, 2 pi)"),
        )),
        (f"{prefix}_hopf_result", "The first loss of stability and its Hopf coefficients.", hopf),
    )


@cache
def c_context(desc: ModelDescription) -> dict:
    """Plain data for templates/model/*: the same layout as the paper's c_context, plus the
    prefix, the model and the solver's sizes."""
    sp_ = specs(desc)
    prefix = sp_.prefix
    fields = parameter_fields(desc)
    fns = sp_.all()
    structs = [{"name": s.output_struct, "doc": s.brief, "fields": struct_fields(s)}
               for s in fns if s.output_struct]
    structs += [{"name": n, "doc": d, "fields": [{"type": t, "name": f, "doc": fd}
                                                for t, f, fd in fl]}
                for n, d, fl in solver_structs(prefix)]
    freq_deg = len(frequency_coefficients(desc)) - 1
    e1_deg = len(elimination_coefficients(desc)) - 1
    s_deg = freq_deg // 2
    functions = [c_function_data(s, parameter_fields=fields) for s in fns]
    by_name = {f["name"]: f for f in functions}
    rhs = by_name[f"{prefix}_scaled_rhs"]
    return {
        "prefix": prefix,
        "PREFIX": prefix.upper(),
        "model": {"name": desc.name, "summary": desc.summary or desc.name,
                  "saturation": desc.saturation,
                  "channels": [{"signal": c.signal, "delay": c.delay} for c in desc.channels]},
        "statuses": [{"name": n, "value": v, "doc": d} for n, v, d in statuses(desc)],
        "parameter_fields": [{"name": n, "doc": d} for n, _, d in fields],
        "parameter_checks": [{"condition": c, "doc": d} for c, d in parameter_checks(desc)],
        "structs": structs,
        "functions": functions,
        "max_crossings": MAX_CROSSINGS,
        "frequency_degree": freq_deg,
        "s_degree": s_deg,
        "elimination_degree": e1_deg,
        "max_degree": max(s_deg, e1_deg, 2),
        "max_branches": s_deg * 2 * e1_deg,
        "states": [a["name"] for a in rhs["arguments"][:-1]],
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
        data = c_function_data(s, printer=casadi_code, parameter_fields=fields)
        py = s.name.removeprefix(sp_.prefix + "_")
        params = [{"name": p["name"], "binding": f"p[{p['index']}]"}
                  for p in data["parameters"] if p["name"] != "A"]
        inputs = (["p", "A"] if s.uses_parameters else []) + [a["name"] for a in data["arguments"]]
        entries.append({**data, "py_name": py, "inputs": inputs, "bindings": params,
                        "output_names": [o["name"] for o in data["outputs"]],
                        "output_locals": [o["local"] for o in data["outputs"]]})
    ctx = c_context(desc)
    return {"prefix": sp_.prefix, "model": ctx["model"], "states": ctx["states"],
            "parameter_fields": [{"name": n, "doc": d} for n, _, d in PARAMETER_FIELDS],
            "functions": entries}


@cache
def rendered_files(desc: ModelDescription) -> dict[str, str]:
    """``<prefix>/<prefix><suffix>`` -> text, for every file of one model."""
    prefix = c_prefix(desc)
    ctx = c_context(desc)
    out = {}
    for suffix, template in TARGETS:
        context = casadi_context(desc) if suffix == "_casadi.py" else ctx
        out[f"{prefix}/{prefix}{suffix}"] = render(template, **context)
    return out
