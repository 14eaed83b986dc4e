# generated from templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "paper" (foot-pressure feedback at tau, position and velocity feedback at 2 tau (the paper)).

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.codegen.casadi_backend.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (paper.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, x_2, v_2, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``x_2``, ``v_2``, ``tau``
(x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n); the states in the
order of :data:`STATES`, which is ``derive.generalised.states``) and the one output
``x_ddot`` = d^2phi/dT^2 (T), all scalars except ``p``.
"""

import casadi as ca

#: order of the entries of the parameter vector p
PARAMETERS = (
    "k_t",  # ankle stiffness k_t (Nm)
    "mg",  # body weight m g (N)
    "l",  # heel to centre-of-mass distance l (m)
    "J_A",  # inertia about the ankle J_A (kg m^2)
    "k_f",  # foot torsional stiffness k_f (Nm)
    "F",  # foot-pressure gain F = K_f/J_A (kg^-1 m^-2)
    "P",  # position gain P = K_p/J_A (s^-2)
    "D",  # velocity gain D = K_d/J_A (s^-1)
    "alpha",  # active torque limit alpha (Nm)
)

#: the delayed states of scaled_rhs, in input order (after p and A, before tau)
STATES = (
    "x_0",
    "x_1",
    "x_2",
    "v_2",
)


def derived_parameters() -> ca.Function:
    """Derived parameters a, b and F_r of the normalised equation.

    Equation: after (7), (23).

    Inputs: p, A.  Outputs: a, b, F_r.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    # output terms: 2 intermediate terms
    u0 = 1/J_A
    u1 = 1/(k_f + k_t)
    r_a = u0*(-k_t + l*mg)
    r_b = k_t**2*u0*u1
    r_F_r = F*k_f*k_t*u1
    return ca.Function(
        "derived_parameters",
        [p, A],
        [r_a, r_b, r_F_r],
        ["p", "A"],
        ["a", "b", "F_r"],
    )


def frequency_coefficients() -> ca.Function:
    """Coefficients of the frequency polynomial (degree 8 in omega, even).

    Equation: analogue of (17).
    sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;
    odd powers vanish identically: a polynomial in s = omega^2.

    Inputs: p, A.  Outputs: c_0, c_1, c_2, c_3, c_4, c_5, c_6, c_7, c_8.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    c_ab = k_t**2*t0_0*t0_1 + t0_0*(-k_t + l*mg)
    F_r = F*k_f*k_t*t0_1
    # output terms: 9 intermediate terms
    u0 = D**2
    u1 = 2*u0
    u2 = F_r**2
    u3 = P**2
    u4 = 2*u3
    u5 = c_ab**2
    u6 = 4*c_ab
    u7 = 2*u2
    u8 = P*u7
    r_c_0 = 1
    r_c_1 = 0
    r_c_2 = 4*c_ab - u1
    r_c_3 = 0
    r_c_4 = D**4 - u0*u6 - u2 - u4 + 6*u5
    r_c_5 = 0
    r_c_6 = 4*c_ab**3 - c_ab*u7 - u0*u2 + 2*u0*u3 - u1*u5 - u3*u6 - u8
    r_c_7 = 0
    r_c_8 = P**4 + c_ab**4 - c_ab*u8 - u2*u3 - u2*u5 - u4*u5
    return ca.Function(
        "frequency_coefficients",
        [p, A],
        [r_c_0, r_c_1, r_c_2, r_c_3, r_c_4, r_c_5, r_c_6, r_c_7, r_c_8],
        ["p", "A"],
        ["c_0", "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_7", "c_8"],
    )


def elimination_coefficients() -> ca.Function:
    """Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) (degree 3).

    Equation: E1 of the elimination.
    D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing
    x is a real root of E1 in [-1, 1].

    Inputs: p, A, omega.  Outputs: e_0, e_1, e_2, e_3.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    omega = ca.SX.sym("omega")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    c_ab = k_t**2*t0_0*t0_1 + t0_0*(-k_t + l*mg)
    F_r = F*k_f*k_t*t0_1
    # output terms: 5 intermediate terms
    u0 = P**2
    u1 = omega**2
    u2 = D**2*u1
    u3 = F_r*P
    u4 = 2*P
    r_e_0 = -4*u0 - 4*u2
    r_e_1 = -4*u3
    r_e_2 = -F_r**2 + c_ab*u4 + 2*u0 + u1*u4 + 2*u2
    r_e_3 = F_r*c_ab + F_r*u1 + u3
    return ca.Function(
        "elimination_coefficients",
        [p, A, omega],
        [r_e_0, r_e_1, r_e_2, r_e_3],
        ["p", "A", "omega"],
        ["e_0", "e_1", "e_2", "e_3"],
    )


def characteristic_function() -> ca.Function:
    """Characteristic function D(lambda; tau) and its lambda- and tau-derivatives at complex lambda.

    Equation: analogue of (8).

    Inputs: p, A, tau, lambda_re, lambda_im.  Outputs: value_re, value_im, d_lambda_re, d_lambda_im, d_tau_re, d_tau_im.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    tau = ca.SX.sym("tau")
    lambda_re = ca.SX.sym("lambda_re")
    lambda_im = ca.SX.sym("lambda_im")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # output terms: 35 intermediate terms
    u0 = lambda_re**2
    u1 = lambda_im**2
    u2 = 1/J_A
    u3 = lambda_re*tau
    u4 = ca.exp(-2*u3)
    u5 = lambda_im*tau
    u6 = 2*u5
    u7 = ca.cos(u6)
    u8 = u4*u7
    u9 = P*u8
    u10 = 1/(k_f + k_t)
    u11 = ca.cos(u5)
    u12 = ca.exp(-u3)
    u13 = F*k_f*k_t*u10
    u14 = u12*u13
    u15 = u11*u14
    u16 = ca.sin(u6)
    u17 = lambda_im*u4
    u18 = u16*u17
    u19 = lambda_re*u8 + u18
    u20 = D*u19
    u21 = 2*lambda_re
    u22 = u16*u4
    u23 = P*u22
    u24 = ca.sin(u5)
    u25 = u14*u24
    u26 = u17*u7
    u27 = -lambda_re*u22 + u26
    u28 = D*u27
    u29 = 2*tau
    u30 = 2*P
    u31 = lambda_im*u12
    u32 = lambda_re*u12
    u33 = u0 - u1
    u34 = 2*D
    r_value_re = -k_t**2*u10*u2 + u0 - u1 + u15 - u2*(-k_t + l*mg) + u20 + u9
    r_value_im = lambda_im*u21 - u23 - u25 + u28
    r_d_lambda_re = D*u4*u7 + 2*lambda_re - tau*u15 - u20*u29 - u29*u9
    r_d_lambda_im = -D*u22 + 2*lambda_im + tau*u25 + u23*u29 - u28*u29
    r_d_tau_re = -u13*(u11*u32 + u24*u31) - u19*u30 - u34*(u18*u21 + u33*u8)
    r_d_tau_im = -u13*(u11*u31 - u24*u32) - u27*u30 - u34*(u21*u26 - u22*u33)
    return ca.Function(
        "characteristic_function",
        [p, A, tau, lambda_re, lambda_im],
        [r_value_re, r_value_im, r_d_lambda_re, r_d_lambda_im, r_d_tau_re, r_d_tau_im],
        ["p", "A", "tau", "lambda_re", "lambda_im"],
        ["value_re", "value_im", "d_lambda_re", "d_lambda_im", "d_tau_re", "d_tau_im"],
    )


def characteristic_on_axis() -> ca.Function:
    """D(i omega; tau) split into real and imaginary parts, with their omega- and tau-derivatives (the Jacobian of Newton's method on D = 0).

    Equation: analogue of (8), (10), (11).

    Inputs: p, A, omega, tau.  Outputs: value_re, value_im, d_omega_re, d_omega_im, d_tau_re, d_tau_im.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    omega = ca.SX.sym("omega")
    tau = ca.SX.sym("tau")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # output terms: 15 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = 2*u1
    u3 = ca.cos(u2)
    u4 = P*u3
    u5 = ca.sin(u2)
    u6 = D*u5
    u7 = 1/J_A
    u8 = 1/(k_f + k_t)
    u9 = F*k_f*k_t*u8
    u10 = u9*ca.cos(u1)
    u11 = P*u5
    u12 = u9*ca.sin(u1)
    u13 = 2*omega
    u14 = 2*tau
    r_value_re = -k_t**2*u7*u8 + omega*u6 - u0 + u10 + u4 - u7*(-k_t + l*mg)
    r_value_im = D*omega*u3 - u11 - u12
    r_d_omega_re = 2*D*omega*tau*u3 + D*u5 - tau*u12 - u11*u14 - u13
    r_d_omega_im = D*u3 - tau*u10 - u14*u4 - u2*u6
    r_d_tau_re = 2*D*u0*u3 - omega*u12 - u11*u13
    r_d_tau_im = -omega*u10 - 2*u0*u6 - u13*u4
    return ca.Function(
        "characteristic_on_axis",
        [p, A, omega, tau],
        [r_value_re, r_value_im, r_d_omega_re, r_d_omega_im, r_d_tau_re, r_d_tau_im],
        ["p", "A", "omega", "tau"],
        ["value_re", "value_im", "d_omega_re", "d_omega_im", "d_tau_re", "d_tau_im"],
    )


def root_sensitivity() -> ca.Function:
    """d lambda/d tau of a simple root lambda of D at delay tau.

    Equation: analogue of (19).
    At lambda = i omega: Re > 0 means the pair moves into the right half-plane as tau grows.

    Inputs: p, A, tau, lambda_re, lambda_im.  Outputs: re_dlambda_dtau, im_dlambda_dtau.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    tau = ca.SX.sym("tau")
    lambda_re = ca.SX.sym("lambda_re")
    lambda_im = ca.SX.sym("lambda_im")
    k_t = p[0]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # output terms: 21 intermediate terms
    u0 = 2*D
    u1 = lambda_im*tau
    u2 = lambda_re*tau
    u3 = F*k_f*k_t*ca.exp(u2)/(k_f + k_t)
    u4 = u3*ca.sin(u1)
    u5 = -lambda_im*u0 - u4
    u6 = 2*u1
    u7 = 2*u2
    u8 = 2*ca.exp(u7)
    u9 = u8*ca.cos(u6)
    u10 = u8*ca.sin(u6)
    u11 = D*u6 - lambda_im*u9 - lambda_re*u10 + tau*u4
    u12 = 2*P
    u13 = u3*ca.cos(u1)
    u14 = D*u7 - D + lambda_im*u10 - lambda_re*u9 + tau*u12 + tau*u13
    u15 = 1/(u11**2 + u14**2)
    u16 = lambda_re*u15
    u17 = lambda_im*u15
    u18 = -u11*u16 + u14*u17
    u19 = -lambda_re*u0 - u12 - u13
    u20 = u11*u17 + u14*u16
    r_re_dlambda_dtau = -u18*u5 + u19*u20
    r_im_dlambda_dtau = u18*u19 + u20*u5
    return ca.Function(
        "root_sensitivity",
        [p, A, tau, lambda_re, lambda_im],
        [r_re_dlambda_dtau, r_im_dlambda_dtau],
        ["p", "A", "tau", "lambda_re", "lambda_im"],
        ["re_dlambda_dtau", "im_dlambda_dtau"],
    )


def zero_delay_polynomial() -> ca.Function:
    """D at tau = 0: c_2 lambda^2 + c_1 lambda + c_0.

    Equation: analogue of (8).

    Inputs: p, A.  Outputs: c_2, c_1, c_0.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # output terms: 3 intermediate terms
    u0 = J_A*k_f
    u1 = J_A*k_t
    u2 = l*mg
    r_c_2 = 1
    r_c_1 = D
    r_c_0 = (F*k_t*u0 + P*u0 + P*u1 + k_f*k_t - k_f*u2 - k_t*u2)/(u0 + u1)
    return ca.Function(
        "zero_delay_polynomial",
        [p, A],
        [r_c_2, r_c_1, r_c_0],
        ["p", "A"],
        ["c_2", "c_1", "c_0"],
    )


def static_boundary() -> ca.Function:
    """Static boundary: the P at which lambda = 0 is a root (any D).

    Equation: analogue of (12).

    Inputs: p, A.  Outputs: P_static.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    # output terms: 2 intermediate terms
    u0 = 1/(k_f + k_t)
    u1 = 1/J_A
    r_P_static = -F*k_f*k_t*u0 + k_t**2*u0*u1 + u1*(-k_t + l*mg)
    return ca.Function(
        "static_boundary",
        [p, A],
        [r_P_static],
        ["p", "A"],
        ["P_static"],
    )


def d_subdivision() -> ca.Function:
    """D-subdivision point: (P, D) for which lambda = i omega is a root.

    Equation: analogue of (13), (14).

    Inputs: p, A, omega, tau.  Outputs: P_boundary, D_boundary.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    omega = ca.SX.sym("omega")
    tau = ca.SX.sym("tau")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    # output terms: 12 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = ca.sin(u1)
    u3 = 2*u2**2
    u4 = 1/J_A
    u5 = -k_t + l*mg
    u6 = k_t**2
    u7 = 1/(k_f + k_t)
    u8 = F*k_f*k_t*u7
    u9 = u4*u5
    u10 = u4*u6*u7
    u11 = ca.sin(2*u1)
    r_P_boundary = -u0*u3 + u0 - u10*u3 - u3*u9 + u4*u5 + u4*u6*u7 - u8*ca.cos(u1)
    r_D_boundary = (u0*u11 + u10*u11 + u11*u9 - u2*u8)/omega
    return ca.Function(
        "d_subdivision",
        [p, A, omega, tau],
        [r_P_boundary, r_D_boundary],
        ["p", "A", "omega", "tau"],
        ["P_boundary", "D_boundary"],
    )


def hopf_coefficients() -> ca.Function:
    """gamma and Delta of the amplitude equation, scaled time T = t/tau, by multiple scales ((24)-(32) on the model's equation).

    Equation: analogue of (33).
    R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.

    Inputs: p, A, omega_c, tau_c.  Outputs: re_gamma, im_gamma, re_delta, im_delta.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    omega_c = ca.SX.sym("omega_c")
    tau_c = ca.SX.sym("tau_c")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 235 intermediate terms
    u0 = k_t**2
    u1 = tau_c**2
    u2 = omega_c*tau_c
    u3 = ca.sin(u2)
    u4 = k_f**2
    u5 = J_A*tau_c
    u6 = u4*u5
    u7 = u0*u5
    u8 = J_A*k_f
    u9 = 2*k_t
    u10 = tau_c*u9
    u11 = u10*u8
    u12 = u11*u3 + u3*u6 + u3*u7
    u13 = ca.cos(u2)
    u14 = u11*u13 + u13*u6 + u13*u7
    u15 = 1/(u12**2 + u14**2)
    u16 = 2*u2
    u17 = ca.sin(u16)
    u18 = u11*u17 + u17*u6 + u17*u7
    u19 = ca.cos(u16)
    u20 = u19*u4
    u21 = u11*u19 + u19*u7 + u20*u5
    u22 = 1/(u18**2 + u21**2)
    u23 = u21*u22
    u24 = u1*u8
    u25 = D*omega_c
    u26 = 4*k_t
    u27 = u25*u26
    u28 = u1*u4
    u29 = J_A*u22
    u30 = u21*u29
    u31 = D*u30
    u32 = 2*omega_c
    u33 = u0*u1
    u34 = k_t**4
    u35 = tau_c**3
    u36 = u34*u35
    u37 = F*k_f
    u38 = u36*u37
    u39 = k_f**4
    u40 = J_A**2
    u41 = u1*u40
    u42 = u39*u41
    u43 = u34*u41
    u44 = k_t**3
    u45 = 4*u41
    u46 = k_f*u45
    u47 = u44*u46
    u48 = k_f**3
    u49 = k_t*u45
    u50 = u48*u49
    u51 = 6*u41
    u52 = u0*u4
    u53 = u51*u52
    u54 = u3*u42 + u3*u43 + u3*u47 + u3*u50 + u3*u53
    u55 = u13*u42 + u13*u43 + u13*u47 + u13*u50 + u13*u53
    u56 = u40/(u54**2 + u55**2)
    u57 = u54*u56
    u58 = u35*u39
    u59 = k_t*u58
    u60 = F*u57
    u61 = u35*u44
    u62 = u4*u61
    u63 = 3*u60
    u64 = u35*u48
    u65 = u0*u64
    u66 = u17*u42 + u17*u43 + u17*u47 + u17*u50 + u17*u53
    u67 = u19*u39
    u68 = u19*u44
    u69 = u19*u48
    u70 = u0*u20
    u71 = u19*u43 + u41*u67 + u46*u68 + u49*u69 + u51*u70
    u72 = 1/(u66**2 + u71**2)
    u73 = u40*u72
    u74 = P*u73
    u75 = u66*u74
    u76 = 4*k_f*u61
    u77 = u26*u64
    u78 = u35*u52
    u79 = 6*u78
    u80 = 4*D*k_f*omega_c*u35*u40*u44*u71*u72 + 4*D*k_t*omega_c*u35*u40*u48*u71*u72 + 6*D*omega_c*u0*u35*u4*u40*u71*u72 + D*omega_c*u34*u35*u40*u71*u72 + D*omega_c*u35*u39*u40*u71*u72 + 3*F*J_A*k_f*u0*u1*u12*u15 + 3*F*J_A*k_t*u1*u12*u15*u4 + 6*J_A*P*k_f*k_t*u1*u18*u22 + 3*J_A*P*u0*u1*u18*u22 + 3*J_A*P*u1*u18*u22*u4 - u23*u24*u27 - u28*u31*u32 - u31*u32*u33 - u36*u75 - u38*u57 - u58*u75 - u59*u60 - u62*u63 - u63*u65 - u75*u76 - u75*u77 - u75*u79
    u81 = F*u14*u15
    u82 = u35*u8
    u83 = J_A*k_t
    u84 = u35*u83
    u85 = P*u23
    u86 = u26*u82
    u87 = P*u30
    u88 = 2*u35
    u89 = u4*u88
    u90 = u0*u88
    u91 = u18*u22
    u92 = u25*u86
    u93 = D*u18*u29
    u94 = omega_c*u93
    u95 = 2*D*J_A*k_f*k_t*u1*u21*u22 + D*J_A*u0*u1*u21*u22 + D*J_A*u1*u21*u22*u4 - u0*u81*u82 - u4*u81*u84 - u85*u86 - u87*u89 - u87*u90 - u89*u94 - u90*u94 - u91*u92
    u96 = u28*u93
    u97 = u33*u93
    u98 = u24*u91
    u99 = omega_c*u31
    u100 = -D*u9*u98 + F*J_A*k_f*u0*u12*u15*u35 + F*J_A*k_t*u12*u15*u35*u4 + 4*J_A*P*k_f*k_t*u18*u22*u35 + 2*J_A*P*u0*u18*u22*u35 + 2*J_A*P*u18*u22*u35*u4 + 2*omega_c*tau_c - u23*u92 - u89*u99 - u90*u99 - u96 - u97
    u101 = 1/(u100**2 + u95**2)
    u102 = u100*u101
    u103 = 1/(u8 + u83)
    u104 = k_f*u103
    u105 = l*mg
    u106 = 3*u81
    u107 = 6*u8
    u108 = 3*u87
    u109 = u55*u56
    u110 = F*u109
    u111 = 3*u110
    u112 = u71*u74
    u113 = u25*u66*u73
    u114 = -k_t*u1*u107*u85 + 2*tau_c*u104*u105 + u10*u103*u105 - u10*u104 - u106*u28*u83 - u106*u33*u8 - u108*u28 - u108*u33 + u109*u38 + u110*u59 + u111*u62 + u111*u65 + u112*u36 + u112*u58 + u112*u76 + u112*u77 + u112*u79 + u113*u36 + u113*u58 + u113*u76 + u113*u77 + u113*u79 - u27*u98 - u32*u96 - u32*u97
    u115 = u101*u95
    u116 = J_A**3
    u117 = tau_c**5
    u118 = u116*u117
    u119 = 6*u118
    u120 = u119*u34
    u121 = F**2
    u122 = alpha**2
    u123 = J_A*u122
    u124 = 6*u123
    u125 = u124*u58
    u126 = u124*u36
    u127 = 24*u44
    u128 = u122*u82
    u129 = u127*u128
    u130 = 24*u48
    u131 = u122*u84
    u132 = u130*u131
    u133 = 36*u123
    u134 = u133*u78
    u135 = u121/(u125 + u126 + u129 + u132 + u134)
    u136 = u135*u4
    u137 = 12*u118
    u138 = u137*u44*u48
    u139 = u135*u25
    u140 = u119*u39
    u141 = u0*u140
    u142 = P**2
    u143 = u142*u37
    u144 = u137*u34
    u145 = u143*u144
    u146 = u125*u3 + u126*u3 + u129*u3 + u132*u3 + u134*u3
    u147 = u125*u13 + u126*u13 + u129*u13 + u13*u132 + u13*u134
    u148 = 1/(u146**2 + u147**2)
    u149 = u146*u148
    u150 = F*u142
    u151 = k_t*u150
    u152 = u137*u39
    u153 = u151*u152
    u154 = u120*u48
    u155 = F**3*u148
    u156 = u146*u155
    u157 = u140*u44
    u158 = u4*u44
    u159 = u118*u150
    u160 = 36*u159
    u161 = u149*u160
    u162 = u0*u48
    u163 = u144*u37
    u164 = D**2
    u165 = omega_c**2
    u166 = u164*u165
    u167 = u149*u166
    u168 = F*k_t
    u169 = u152*u168
    u170 = F*u118
    u171 = u158*u170
    u172 = 36*u171
    u173 = u162*u170
    u174 = 36*u173
    u175 = u125*u17 + u126*u17 + u129*u17 + u132*u17 + u134*u17
    u176 = u124*u35*u67 + u126*u19 + 24*u128*u68 + 24*u131*u69 + u133*u35*u70
    u177 = 1/(u175**2 + u176**2)
    u178 = P**3*u177
    u179 = u175*u178
    u180 = k_f*u127
    u181 = u118*u179
    u182 = k_t*u130
    u183 = u120*u143
    u184 = 3*u2
    u185 = ca.sin(u184)
    u186 = u125*u185 + u126*u185 + u129*u185 + u132*u185 + u134*u185
    u187 = ca.cos(u184)
    u188 = u125*u187 + u126*u187 + u129*u187 + u132*u187 + u134*u187
    u189 = 1/(u186**2 + u188**2)
    u190 = u186*u189
    u191 = u140*u151
    u192 = D**3
    u193 = omega_c**3
    u194 = 36*u52
    u195 = u175*u177
    u196 = u140*u195
    u197 = P*u166
    u198 = P*u120
    u199 = u166*u198
    u200 = 18*u159
    u201 = u190*u200
    u202 = u144*u4
    u203 = P*u121
    u204 = u195*u203
    u205 = u118*u127*u48
    u206 = u0*u152
    u207 = u118*u180
    u208 = u195*u197
    u209 = u118*u182
    u210 = u118*u194
    u211 = 12*D*F*P*k_f*omega_c*u116*u117*u188*u189*u34 + 12*D*F*P*k_t*omega_c*u116*u117*u188*u189*u39 + 36*D*F*P*omega_c*u0*u116*u117*u188*u189*u48 + 36*D*F*P*omega_c*u116*u117*u188*u189*u4*u44 + 24*D*k_f*omega_c*u116*u117*u142*u176*u177*u44 + 24*D*k_t*omega_c*u116*u117*u142*u176*u177*u48 + 12*D*omega_c*u0*u116*u117*u121*u176*u177*u39 + 36*D*omega_c*u0*u116*u117*u142*u176*u177*u4 + 12*D*omega_c*u116*u117*u121*u176*u177*u34*u4 + 24*D*omega_c*u116*u117*u121*u176*u177*u44*u48 + 6*D*omega_c*u116*u117*u142*u176*u177*u34 + 6*D*omega_c*u116*u117*u142*u176*u177*u39 + 6*F*k_f*u116*u117*u164*u165*u186*u189*u34 + 6*F*k_t*u116*u117*u164*u165*u186*u189*u39 + 18*F*u0*u116*u117*u164*u165*u186*u189*u48 + 18*F*u116*u117*u164*u165*u186*u189*u4*u44 + 24*k_f*u116*u117*u176*u177*u192*u193*u44 + 24*k_t*u116*u117*u176*u177*u192*u193*u48 + 36*u0*u116*u117*u176*u177*u192*u193*u4 + 6*u116*u117*u176*u177*u192*u193*u34 + 6*u116*u117*u176*u177*u192*u193*u39 - u120*u136*u25 - u120*u179 - u138*u139 - u139*u141 - u140*u179 - u145*u149 - u149*u153 - u154*u156 - u156*u157 - u158*u161 - u158*u201 - u161*u162 - u162*u201 - u163*u167 - u167*u169 - u167*u172 - u167*u174 - u180*u181 - u181*u182 - u181*u194 - u183*u190 - u190*u191 - u195*u199 - u196*u197 - u202*u204 - u204*u205 - u204*u206 - u207*u208 - u208*u209 - u208*u210
    u212 = 3*u1*u105/(u107 + 6*u83)
    u213 = P*u135
    u214 = u147*u148
    u215 = u147*u155
    u216 = u160*u214
    u217 = u166*u214
    u218 = 36*u217
    u219 = u176*u178
    u220 = u118*u219
    u221 = u142*u25
    u222 = u188*u189
    u223 = P*u190*u25
    u224 = u192*u193
    u225 = u195*u221
    u226 = u176*u177
    u227 = u118*u195*u224
    u228 = u200*u222
    u229 = u203*u226
    u230 = u121*u195*u25
    u231 = u166*u222
    u232 = u197*u226
    u233 = 18*u231
    u234 = -k_f*u212 - k_t*u212 + u120*u195*u221 + u120*u195*u224 + u120*u219 - u120*u231*u37 + u136*u198 + u138*u213 - u140*u168*u231 + u140*u197*u226 + u140*u219 + u141*u213 + u145*u214 + u153*u214 + u154*u215 + u157*u215 + u158*u216 + u158*u228 + u162*u216 + u162*u228 + u163*u217 + u163*u223 + u169*u217 + u169*u223 + u171*u218 - u171*u233 + u172*u223 + u173*u218 - u173*u233 + u174*u223 + u180*u220 + u180*u227 + u182*u220 + u182*u227 + u183*u222 + u191*u222 + u194*u220 + u194*u227 + u196*u221 + u196*u224 + u199*u226 + u202*u229 + u202*u230 + u205*u229 + u205*u230 + u206*u229 + u206*u230 + u207*u225 + u207*u232 + u209*u225 + u209*u232 + u210*u225 + u210*u232
    r_re_gamma = u102*u80 + u114*u115
    r_im_gamma = -u102*u114 + u115*u80
    r_re_delta = u102*u211 + u115*u234
    r_im_delta = -u102*u234 + u115*u211
    return ca.Function(
        "hopf_coefficients",
        [p, A, omega_c, tau_c],
        [r_re_gamma, r_im_gamma, r_re_delta, r_im_delta],
        ["p", "A", "omega_c", "tau_c"],
        ["re_gamma", "im_gamma", "re_delta", "im_delta"],
    )


def hopf_coefficients_direct() -> ca.Function:
    """gamma and Delta of the amplitude equation, scaled time T = t/tau, by the direct route (implicit differentiation, centre-manifold projection).

    Equation: (19), (8)-like.
    R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.

    Inputs: p, A, omega_c, tau_c.  Outputs: re_gamma, im_gamma, re_delta, im_delta.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    omega_c = ca.SX.sym("omega_c")
    tau_c = ca.SX.sym("tau_c")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 65 intermediate terms
    u0 = 2*P
    u1 = omega_c*tau_c
    u2 = ca.cos(u1)
    u3 = k_f + k_t
    u4 = 1/u3
    u5 = F*k_f*k_t
    u6 = u4*u5
    u7 = u2*u6
    u8 = -u0 - u7
    u9 = 2*u1
    u10 = ca.cos(u9)
    u11 = 2*omega_c
    u12 = ca.sin(u1)
    u13 = u12*u6
    u14 = D*u9 + tau_c*u13 - u10*u11
    u15 = ca.sin(u9)
    u16 = -D + tau_c*u0 + tau_c*u7 + u11*u15
    u17 = 1/(u14**2 + u16**2)
    u18 = u17*(-D*u11 - u13)
    u19 = P*u3
    u20 = D*u3
    u21 = omega_c*u20
    u22 = u12*u21 + u19*u2 + u5
    u23 = u22**2
    u24 = -u12*u19 + u2*u21
    u25 = 2*u24
    u26 = -u24
    u27 = u23 - u24**2
    u28 = u23*u25 + u26*u27
    u29 = -u22*u25*u26 + u22*u27
    u30 = 2*J_A**3/(alpha**2*u3**3)
    u31 = u30*(-u12*u29 + u2*u28)
    u32 = k_f*u31 + k_t*u31
    u33 = tau_c**2
    u34 = J_A*u33
    u35 = u34*u5
    u36 = u2*u35
    u37 = u10*u3
    u38 = omega_c**2*u34
    u39 = u37*u38
    u40 = l*mg
    u41 = k_f*u40
    u42 = k_t*u40
    u43 = u33*(k_f*k_t - u41 - u42)
    u44 = u10*u43
    u45 = u19*u34 + u36 - u39 + u44
    u46 = u12*u35
    u47 = u15*u3
    u48 = u38*u47
    u49 = u15*u43
    u50 = u21*u34 + u46 - u48 + u49
    u51 = 1/J_A
    u52 = u4*u51
    u53 = 4*u52
    u54 = J_A*u9
    u55 = u37*u54 + u46 - 2*u48 + 2*u49
    u56 = J_A*tau_c*u20 + u36 - 2*u39 + 2*u44 - u47*u54
    u57 = 2*u4*u51*(u10*u56 + u15*u55) - u53*(u10*u45 + u15*u50)
    u58 = 2*u4*u51*(u10*u55 - u15*u56) - u53*(u10*u50 - u15*u45)
    u59 = 1/(u57**2 + u58**2)
    u60 = u58*u59
    u61 = u30*(u12*u28 + u2*u29)
    u62 = k_f*u61 + k_t*u61 - u41 - u42
    u63 = u57*u59
    u64 = u33*u52
    r_re_gamma = u1*(u14*u17*u8 - u16*u18)
    r_im_gamma = omega_c + u1*(u14*u18 + u16*u17*u8)
    r_re_delta = u64*(u32*u60 + u62*u63)
    r_im_delta = u64*(u32*u63 - u60*u62)
    return ca.Function(
        "hopf_coefficients_direct",
        [p, A, omega_c, tau_c],
        [r_re_gamma, r_im_gamma, r_re_delta, r_im_delta],
        ["p", "A", "omega_c", "tau_c"],
        ["re_gamma", "im_gamma", "re_delta", "im_delta"],
    )


def scaled_rhs() -> ca.Function:
    """Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time T = t/tau.

    Equation: full model in scaled time.
    x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n).

    Inputs: p, A, x_0, x_1, x_2, v_2, tau.  Outputs: x_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    x_0 = ca.SX.sym("x_0")
    x_1 = ca.SX.sym("x_1")
    x_2 = ca.SX.sym("x_2")
    v_2 = ca.SX.sym("v_2")
    tau = ca.SX.sym("tau")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 5 intermediate terms
    u0 = k_f + k_t
    u1 = 1/u0
    u2 = k_f*k_t
    u3 = l*mg*ca.sin(x_0)
    u4 = alpha*ca.tanh(J_A*u1*(D*u0*v_2 + F*tau*u2*x_1 + P*tau*u0*x_2)/(alpha*tau))
    r_x_ddot = -tau**2*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A
    return ca.Function(
        "scaled_rhs",
        [p, A, x_0, x_1, x_2, v_2, tau],
        [r_x_ddot],
        ["p", "A", "x_0", "x_1", "x_2", "v_2", "tau"],
        ["x_ddot"],
    )


#: every builder by name
BUILDERS = {
    "derived_parameters": derived_parameters,
    "frequency_coefficients": frequency_coefficients,
    "elimination_coefficients": elimination_coefficients,
    "characteristic_function": characteristic_function,
    "characteristic_on_axis": characteristic_on_axis,
    "root_sensitivity": root_sensitivity,
    "zero_delay_polynomial": zero_delay_polynomial,
    "static_boundary": static_boundary,
    "d_subdivision": d_subdivision,
    "hopf_coefficients": hopf_coefficients,
    "hopf_coefficients_direct": hopf_coefficients_direct,
    "scaled_rhs": scaled_rhs,
}
