"""Which derived quantities become which generated functions (the generator's data model).

Each :class:`~derive.codegen.codegen_util.FunctionSpec` is built from the stage modules of the
derivation (never typed in): the closed forms of the linear analysis, (8), (12)-(19), the cubic
coefficients of (23), gamma and Delta of (33), the amplitude (36), the control torque (5) and
the right-hand side of the full nonlinear model (3).  Complex quantities are split into real
and imaginary parts with real symbols here, so the C needs no complex.h.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from derive import frequency as Fq
from derive import linear as L
from derive import model as M
from derive import multiple_scales as MS
from derive import nonlinear as N
from derive import reduction as R
from derive import symbols as S
from derive.codegen.codegen_util import Argument, FunctionSpec, Output, Requirement, Stage

#: status codes of every generated C function: (enumerator suffix, value, meaning)
STATUSES: tuple[tuple[str, int, str], ...] = (
    ("OK", 0, "success; every output is finite"),
    ("INVALID_ARGUMENT", 1, "a NULL pointer, or a scalar argument outside its domain"),
    ("INVALID_PARAMETER", 2, "the physical parameters have no meaning (balance_check_parameters)"),
    ("NONFINITE", 3, "the result overflowed or is undefined (division by zero) at this point"),
    ("NO_SOLUTION", 4, "the requested quantity does not exist here (e.g. (36) below tau_c)"),
    ("NO_CROSSING", 5, "no loss of stability for 0 < tau <= tau_max"),
    ("BUFFER_TOO_SMALL", 6, "more crossings than the buffer holds (count says how many)"),
    ("LIMIT_REACHED", 7, "more than BALANCE_MAX_CROSSINGS crossings below tau_max"),
)

lam_re, lam_im = sp.symbols("lambda_re lambda_im", real=True)

_DERIVED_DOC = {
    S.a: "a = (m g l - k_t)/J_A, after (7) (s^-2)",
    S.b: "b = k_t^2/(J_A (k_f + k_t)), after (7) (s^-2)",
    S.r_0: "r_0 = k_t/(k_f + k_t), after (3)",
    S.F_r: "F_r = F k_f r_0, after (23) (s^-2)",
}


def _doc(fn: object) -> str:
    return (getattr(fn, "__doc__", None) or "").strip()


def _derived_stage(*names: sp.Symbol) -> Stage:
    par = L.derived_parameters()
    return Stage("derived parameters (after (3), (7), (23))", tuple((n, par[n]) for n in names))


def _arg(name: str, symbol: sp.Symbol, domain: str, doc: str) -> Argument:
    return Argument(name, symbol, domain, doc)


def _split(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    re, im = sp.expand_complex(expr).as_real_imag()
    return re, im


def _complex_ratio(expr: sp.Expr, tag: str) -> tuple[Stage, sp.Expr, sp.Expr]:
    """A stage with Re/Im of numerator and denominator of ``expr``, and (re, im) of the ratio."""
    num, den = sp.fraction(sp.together(expr))
    nr, ni = _split(sp.expand(num))
    dr, di = _split(sp.expand(den))
    s_nr, s_ni, s_dr, s_di = sp.symbols(f"{tag}_num_re {tag}_num_im {tag}_den_re {tag}_den_im",
                                        real=True)
    stage = Stage(f"{tag}: numerator and denominator split into real and imaginary parts",
                  ((s_nr, nr), (s_ni, ni), (s_dr, dr), (s_di, di)))
    mod2 = s_dr**2 + s_di**2
    return stage, (s_nr * s_dr + s_ni * s_di) / mod2, (s_ni * s_dr - s_nr * s_di) / mod2


@cache
def derived_parameters_spec() -> FunctionSpec:
    par = L.derived_parameters()
    return FunctionSpec(
        name="balance_derived_parameters", equation="(3), (7), (23)",
        brief="Derived parameters a, b, r_0 and F_r of the normalised equation (7).",
        details="", arguments=(),
        outputs=tuple(Output(str(s), par[s], _DERIVED_DOC[s]) for s in (S.a, S.b, S.r_0, S.F_r)),
        output_struct="balance_derived", source=_doc(L.derived_parameters))


@cache
def characteristic_spec() -> FunctionSpec:
    d = L.characteristic_function()
    lam = lam_re + sp.I * lam_im
    parts = []
    for name, e, doc in (("value", d, "D(lambda)"),
                         ("d_lambda", sp.diff(d, S.lam), "dD/dlambda"),
                         ("d_tau", sp.diff(d, S.tau), "dD/dtau")):
        re, im = _split(e.subs(S.lam, lam))
        parts += [Output(f"{name}_re", re, f"Re {doc}"), Output(f"{name}_im", im, f"Im {doc}")]
    return FunctionSpec(
        name="balance_characteristic_function", equation="(8)",
        brief="Characteristic function (8) and its lambda- and tau-derivatives at complex lambda.",
        details="D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}\n"
                "            + F k_f r_0 e^{-lambda tau}",
        arguments=(_arg("tau", S.tau, "positive", "delay tau (s)"),
                   _arg("lambda_re", lam_re, "finite", "Re lambda (s^-1)"),
                   _arg("lambda_im", lam_im, "finite", "Im lambda (s^-1)")),
        stages=(_derived_stage(S.a, S.b, S.r_0),), outputs=tuple(parts),
        output_struct="balance_characteristic", source=_doc(L.characteristic_function))


@cache
def characteristic_on_axis_spec() -> FunctionSpec:
    d = L.characteristic_function().subs(S.lam, sp.I * S.omega)
    re, im = _split(d)
    outs = [Output("value_re", re, "Re D(i omega)"), Output("value_im", im, "Im D(i omega)")]
    for var, name in ((S.omega, "omega"), (S.tau, "tau")):
        outs += [Output(f"d_{name}_re", sp.diff(re, var), f"d Re D(i omega) / d {name}"),
                 Output(f"d_{name}_im", sp.diff(im, var), f"d Im D(i omega) / d {name}")]
    return FunctionSpec(
        name="balance_characteristic_on_axis", equation="(8), (10), (11)",
        brief="(8) at lambda = i omega split into real and imaginary parts, with their "
              "omega- and tau-derivatives (the Jacobian of Newton's method on (8)).",
        details="", arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),
                               _arg("tau", S.tau, "positive", "delay tau (s)")),
        stages=(_derived_stage(S.a, S.b, S.r_0),), outputs=tuple(outs),
        output_struct="balance_on_axis", source=_doc(L.characteristic_function))


@cache
def zero_delay_spec() -> FunctionSpec:
    poly = sp.Poly(sp.expand(L.characteristic_function().subs(S.tau, 0)), S.lam)
    if poly.degree() != 2 or poly.LC() != 1:
        raise ArithmeticError("(8) at tau = 0 is not a monic quadratic in lambda")
    return FunctionSpec(
        name="balance_zero_delay_polynomial", equation="(8)",
        brief="(8) at tau = 0: lambda^2 + c_1 lambda + c_0.",
        details="", arguments=(), stages=(_derived_stage(S.a, S.b, S.r_0),),
        outputs=(Output("c_1", poly.coeff_monomial(S.lam), "coefficient of lambda"),
                 Output("c_0", poly.coeff_monomial(1), "constant term")),
        output_struct="balance_quadratic", source=_doc(L.characteristic_function))


@cache
def static_boundary_spec() -> FunctionSpec:
    return FunctionSpec(
        name="balance_static_boundary", equation="(12)",
        brief="Static boundary (12): the P at which lambda = 0 is a root of (8) (any D).",
        details="", arguments=(), stages=(_derived_stage(S.a, S.b, S.r_0),),
        outputs=(Output("P_boundary", L.static_boundary(), "P on the static boundary (s^-2)"),),
        source=_doc(L.static_boundary))


@cache
def d_subdivision_spec() -> FunctionSpec:
    p13, d14 = L.d_subdivision_curves()
    return FunctionSpec(
        name="balance_d_subdivision", equation="(13), (14)",
        brief="D-subdivision point (13), (14): (P, D) for which lambda = i omega is a root.",
        details="", arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),
                               _arg("tau", S.tau, "positive", "delay tau (s)")),
        stages=(_derived_stage(S.a, S.b, S.r_0),),
        outputs=(Output("P_boundary", p13, "P(omega, tau), (13) (s^-2)"),
                 Output("D_boundary", d14, "D(omega, tau), (14) (s^-1)")),
        source=_doc(L.d_subdivision_curves))


@cache
def octic_spec() -> FunctionSpec:
    al = Fq.octic_coefficients()
    return FunctionSpec(
        name="balance_octic_coefficients", equation="(17)",
        brief="alpha_1 ... alpha_4 of the frequency equation (17).",
        details="omega^8 + alpha_1 omega^6 + alpha_2 omega^4 + alpha_3 omega^2 + alpha_4 = 0,\n"
                "a quartic in s = omega^2.",
        arguments=(), stages=(_derived_stage(S.a, S.b, S.r_0),),
        outputs=tuple(Output(f"alpha_{i + 1}", e, f"alpha_{i + 1} of (17)")
                      for i, e in enumerate(al)),
        output_struct="balance_octic", source=_doc(Fq.octic_coefficients))


@cache
def harmonic_spec() -> FunctionSpec:
    c, s = Fq.harmonic_terms()
    return FunctionSpec(
        name="balance_harmonic_terms", equation="(15), (16)",
        brief="cos(omega tau) (15) and sin(omega tau) (16) on the imaginary axis.",
        details="", arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),),
        stages=(_derived_stage(S.a, S.b, S.r_0),),
        outputs=(Output("cos_omega_tau", c, "cos(omega tau), (15)"),
                 Output("sin_omega_tau", s, "sin(omega tau), (16)")),
        source=_doc(Fq.harmonic_terms))


@cache
def crossing_direction_spec() -> FunctionSpec:
    re = Fq.crossing_direction()
    _, im = Fq.crossing_sensitivity_re_im()
    return FunctionSpec(
        name="balance_crossing_direction", equation="(19)",
        brief="Crossing direction (19): d lambda/d tau at lambda = i omega.",
        details="Re > 0: the root pair moves into the right half-plane as tau grows.",
        arguments=(_arg("omega", S.omega, "positive", "frequency omega (rad/s)"),
                   _arg("tau", S.tau, "positive", "delay tau (s)")),
        stages=(_derived_stage(S.a, S.b, S.r_0),),
        outputs=(Output("re_dlambda_dtau", re, "Re d lambda/d tau, (19) (s^-2)"),
                 Output("im_dlambda_dtau", im, "Im d lambda/d tau (s^-2)")),
        source=_doc(Fq.crossing_direction))


def _cubic_stage() -> Stage:
    vals = [(S.rho_g, N.geometric_coefficient())]
    vals += [(S.p_ijk[idx], e) for idx, e in N.saturation_coefficients().items()]
    return Stage("cubic coefficients rho_g and p_ijk of (23)", tuple(vals))


@cache
def cubic_spec() -> FunctionSpec:
    vals = _cubic_stage().values
    docs = {S.rho_g: "rho_g of (23), coefficient of x^3(T)"}
    return FunctionSpec(
        name="balance_cubic_coefficients", equation="(23)",
        brief="rho_g and the ten p_ijk of the cubic equation (23) at tau = tau_c.",
        details="p_ijk multiplies x^i(T-2) x'^j(T-2) x^k(T-1), in scaled time T = t/tau.",
        arguments=(_arg("tau_c", S.tau_c, "positive", "critical delay tau_c (s)"),),
        stages=(_derived_stage(S.F_r),),
        outputs=tuple(Output(str(s), e, docs.get(s, f"{s} of (23)")) for s, e in vals),
        output_struct="balance_cubic", source=_doc(N.saturation_coefficients))


@cache
def hopf_spec() -> FunctionSpec:
    gamma, delta = MS.hopf_coefficients()
    sg, g_re, g_im = _complex_ratio(gamma, "gamma")
    sd, d_re, d_im = _complex_ratio(delta, "Delta")
    return FunctionSpec(
        name="balance_hopf_coefficients", equation="(32), (33)",
        brief="gamma and Delta of the amplitude equation (32), (33), scaled time T = t/tau.",
        details="R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.",
        arguments=(_arg("omega_c", S.omega_c, "positive", "critical frequency omega_c (rad/s)"),
                   _arg("tau_c", S.tau_c, "positive", "critical delay tau_c (s)")),
        stages=(_derived_stage(S.a, S.b, S.F_r), _cubic_stage(), sg, sd),
        outputs=(Output("re_gamma", g_re, "Re gamma (per unit of mu, s^-1)"),
                 Output("im_gamma", g_im, "Im gamma"),
                 Output("re_delta", d_re, "Re Delta"),
                 Output("im_delta", d_im, "Im Delta")),
        output_struct="balance_hopf", source=_doc(MS.hopf_coefficients))


@cache
def amplitude_spec() -> FunctionSpec:
    rho = MS.steady_amplitude()
    (radicand,) = [p.base for p in rho.atoms(sp.Pow) if p.exp == sp.Rational(1, 2)]
    return FunctionSpec(
        name="balance_steady_amplitude", equation="(36)",
        brief="Steady amplitude (36) of the bifurcating periodic solution.",
        details="rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta) (rad).",
        arguments=(_arg("re_gamma", MS.re_gamma, "finite", "Re gamma of (33)"),
                   _arg("re_delta", MS.re_delta, "finite", "Re Delta of (33)"),
                   _arg("tau", S.tau, "positive", "delay tau (s)"),
                   _arg("tau_c", S.tau_c, "positive", "critical delay tau_c (s)")),
        requirements=(Requirement(sp.Ne(MS.re_delta, 0), "INVALID_ARGUMENT",
                                  "Re Delta = 0: degenerate Hopf point"),
                      Requirement(radicand >= 0, "NO_SOLUTION",
                                  "no periodic solution on this side of tau_c")),
        outputs=(Output("rho", rho, "amplitude rho of phi (rad)"),),
        uses_parameters=False, source=_doc(MS.steady_amplitude))


@cache
def control_torque_spec() -> FunctionSpec:
    q = M.control_torque().subs(M.gain_normalisation())
    return FunctionSpec(
        name="balance_control_torque", equation="(5)",
        brief="Saturated delayed control torque Q of (5).",
        details="Q = alpha tanh[(K_p phi(t-2tau) + K_d phi'(t-2tau) + K_f M_f(t-tau))/alpha],\n"
                "K_p = J_A P, K_d = J_A D, K_f = J_A F.",
        arguments=(_arg("phi_tau1", M.phi_tau1, "finite", "phi(t - tau_1), tau_1 = 2 tau (rad)"),
                   _arg("dphi_tau2", M.phi_dot_tau2, "finite",
                        "phi'(t - tau_2), tau_2 = 2 tau (rad/s)"),
                   _arg("M_tau3", M.M_tau3, "finite", "M_f(t - tau_3), tau_3 = tau (Nm)")),
        outputs=(Output("Q", q, "control torque Q (Nm)"),), source=_doc(M.control_torque))


@cache
def rhs_spec() -> FunctionSpec:
    acc = R.angular_acceleration_in_phi().subs(M.gain_normalisation())
    return FunctionSpec(
        name="balance_rhs", equation="(3), (4), (5)",
        brief="Right-hand side phi'' of the full nonlinear model (3) with (4), (5).",
        details="For simulation on a controller: current and delayed states in, phi'' out.",
        arguments=(_arg("phi", M.phi, "finite", "phi(t) (rad)"),
                   _arg("phi_tau3", R.phi_tau3, "finite", "phi(t - tau) (rad)"),
                   _arg("phi_tau1", M.phi_tau1, "finite", "phi(t - 2 tau) (rad)"),
                   _arg("dphi_tau2", M.phi_dot_tau2, "finite", "phi'(t - 2 tau) (rad/s)")),
        outputs=(Output("phi_ddot", acc, "phi''(t) (rad/s^2)"),),
        source=_doc(R.angular_acceleration_in_phi))


@cache
def scaled_rhs_spec() -> FunctionSpec:
    return FunctionSpec(
        name="balance_scaled_rhs", equation="(22)",
        brief="Right-hand side of the full model in scaled time T = t/tau (22).",
        details="Delays 1 (foot pressure) and 2 (position, velocity) in T.",
        arguments=(_arg("x_0", R.x_0, "finite", "x(T) (rad)"),
                   _arg("x_1", R.x_1, "finite", "x(T - 1) (rad)"),
                   _arg("x_2", R.x_2, "finite", "x(T - 2) (rad)"),
                   _arg("v_2", R.v_2, "finite", "dx/dT (T - 2) (rad)"),
                   _arg("tau", S.tau, "positive", "delay tau (s)")),
        outputs=(Output("x_ddot", R.scaled_acceleration(), "d^2x/dT^2 (rad)"),),
        source=_doc(R.scaled_acceleration))


@cache
def plant_acceleration_spec() -> FunctionSpec:
    (acc,) = sp.solve(R.reduced_equation(), M.phi_ddot)
    return FunctionSpec(
        name="balance_plant_acceleration", equation="(3)",
        brief="phi'' of the pendulum (3) for a given active torque Q (the plant alone).",
        details="For a sampled controller that computes Q itself (balance_control_torque).",
        arguments=(_arg("phi", M.phi, "finite", "phi(t) (rad)"),
                   _arg("Q", M.Q, "finite", "active control torque Q(t) (Nm)")),
        outputs=(Output("phi_ddot", acc, "phi''(t) (rad/s^2)"),),
        source=_doc(R.reduced_equation))


@cache
def foot_moment_spec() -> FunctionSpec:
    return FunctionSpec(
        name="balance_foot_moment", equation="(4)",
        brief="Foot spring moment M_f = k_f r_0 phi of (4), the foot-pressure signal of (5).",
        details="", arguments=(_arg("phi", M.phi, "finite", "phi(t) (rad)"),),
        outputs=(Output("M_f", R.foot_moment(), "M_f(t) (Nm)"),), source=_doc(R.foot_moment))


def _jacobian_spec(base: FunctionSpec, name: str, struct: str, wrt: tuple[str, ...],
                   brief: str) -> FunctionSpec:
    (value,) = base.outputs
    by_name = {a.name: a.symbol for a in base.arguments}
    outs = (value,) + tuple(
        Output(f"d_{w}", sp.diff(value.expr, by_name[w]), f"d {value.name} / d {w}") for w in wrt
    )
    return FunctionSpec(
        name=name, equation=base.equation, brief=brief,
        details="The value and its exact partial derivatives (SymPy).",
        arguments=base.arguments, outputs=outs, output_struct=struct, source=base.source)


@cache
def rhs_jacobian_spec() -> FunctionSpec:
    return _jacobian_spec(rhs_spec(), "balance_rhs_jacobian", "balance_rhs_derivatives",
                          ("phi", "phi_tau3", "phi_tau1", "dphi_tau2"),
                          "phi'' of (3) and its Jacobian in the current and delayed states.")


@cache
def scaled_rhs_jacobian_spec() -> FunctionSpec:
    return _jacobian_spec(scaled_rhs_spec(), "balance_scaled_rhs_jacobian",
                          "balance_scaled_rhs_derivatives", ("x_0", "x_1", "x_2", "v_2", "tau"),
                          "d^2x/dT^2 in scaled time (22) and its Jacobian in states and tau.")


@cache
def c_specs() -> tuple[FunctionSpec, ...]:
    """Every closed-form function of the C library, in header order."""
    return (
        derived_parameters_spec(), characteristic_spec(), characteristic_on_axis_spec(),
        zero_delay_spec(), static_boundary_spec(),
        d_subdivision_spec(), octic_spec(), harmonic_spec(), crossing_direction_spec(),
        cubic_spec(), hopf_spec(), amplitude_spec(), control_torque_spec(),
        foot_moment_spec(), plant_acceleration_spec(), rhs_spec(),
        rhs_jacobian_spec(), scaled_rhs_spec(), scaled_rhs_jacobian_spec(),
    )


#: validity of a parameter set (beyond every field finite); mirrors PhysicalParameters
PARAMETER_CHECKS: tuple[tuple[str, str], ...] = (
    ("p->J_A > 0.0", "J_A > 0"),
    ("p->alpha > 0.0", "alpha > 0"),
    ("p->mg > 0.0", "m g > 0"),
    ("p->l > 0.0", "l > 0"),
    ("p->k_t >= 0.0 && p->k_f >= 0.0", "k_t >= 0 and k_f >= 0"),
    ("p->k_t + p->k_f > 0.0", "k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined)"),
)

#: structs of the root solvers: (name, doc, ((type, field, doc), ...))
SOLVER_STRUCTS: tuple[tuple[str, str, tuple[tuple[str, str, str], ...]], ...] = (
    ("balance_crossing", "A pair of roots +-i omega of (8) at delay tau, (18), (19).", (
        ("double", "tau", "delay tau at which +-i omega is a root (s)"),
        ("double", "omega", "frequency omega (rad/s)"),
        ("double", "re_dlambda_dtau", "Re d lambda/d tau there, (19) (s^-2)"),
        ("int", "direction", "sign of (19): +1 into the right half-plane, -1 out, 0 tangent"),
        ("int", "branch", "k of (18): tau = (theta + 2 k pi)/omega"),
    )),
    ("balance_hopf_result", "The first loss of stability and its Hopf coefficients (33).", (
        ("double", "tau_c", "critical delay tau_c (s)"),
        ("double", "omega_c", "critical frequency omega_c (rad/s)"),
        ("double", "re_gamma", "Re gamma (scaled time)"),
        ("double", "im_gamma", "Im gamma"),
        ("double", "re_delta", "Re Delta (scaled time)"),
        ("double", "im_delta", "Im Delta"),
        ("int", "supercritical", "1 if Re Delta < 0 (supercritical), else 0"),
        ("int", "branch", "k of (18) of the critical crossing"),
        ("int", "unstable_roots_at_zero_delay", "roots of (8) with Re > 0 at tau = 0"),
    )),
)
