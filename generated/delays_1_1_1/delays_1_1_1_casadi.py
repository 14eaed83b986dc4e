# generated from templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "delays_1_1_1" (foot-pressure feedback at 1 tau, position and velocity feedback at 1 tau).

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.codegen.casadi_backend.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (delays_1_1_1.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, v_1, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``v_1``, ``tau``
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
    "v_1",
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
    """Coefficients of the frequency polynomial (degree 4 in omega, even).

    Equation: analogue of (17).
    sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;
    odd powers vanish identically: a polynomial in s = omega^2.

    Inputs: p, A.  Outputs: c_0, c_1, c_2, c_3, c_4.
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
    # output terms: 0 intermediate terms
    r_c_0 = 1
    r_c_1 = 0
    r_c_2 = -D**2 + 2*c_ab
    r_c_3 = 0
    r_c_4 = -F_r**2 - 2*F_r*P - P**2 + c_ab**2
    return ca.Function(
        "frequency_coefficients",
        [p, A],
        [r_c_0, r_c_1, r_c_2, r_c_3, r_c_4],
        ["p", "A"],
        ["c_0", "c_1", "c_2", "c_3", "c_4"],
    )


def elimination_coefficients() -> ca.Function:
    """Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) (degree 1).

    Equation: E1 of the elimination.
    D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing
    x is a real root of E1 in [-1, 1].

    Inputs: p, A, omega.  Outputs: e_0, e_1.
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
    # output terms: 1 intermediate terms
    u0 = omega**2
    r_e_0 = -D**2*u0 - F_r**2 - 2*F_r*P - P**2
    r_e_1 = F_r*c_ab + F_r*u0 + P*c_ab + P*u0
    return ca.Function(
        "elimination_coefficients",
        [p, A, omega],
        [r_e_0, r_e_1],
        ["p", "A", "omega"],
        ["e_0", "e_1"],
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
    # output terms: 24 intermediate terms
    u0 = lambda_re**2
    u1 = lambda_im**2
    u2 = ca.exp(-lambda_re*tau)
    u3 = lambda_im*tau
    u4 = ca.cos(u3)
    u5 = u2*u4
    u6 = P*u5
    u7 = 1/J_A
    u8 = 1/(k_f + k_t)
    u9 = F*k_f*k_t*u8
    u10 = u5*u9
    u11 = ca.sin(u3)
    u12 = lambda_im*u2
    u13 = u11*u12
    u14 = lambda_re*u5 + u13
    u15 = D*u14
    u16 = 2*lambda_re
    u17 = u11*u2
    u18 = P*u17
    u19 = u17*u9
    u20 = u12*u4
    u21 = -lambda_re*u17 + u20
    u22 = D*u21
    u23 = u0 - u1
    r_value_re = -k_t**2*u7*u8 + u0 - u1 + u10 + u15 + u6 - u7*(-k_t + l*mg)
    r_value_im = lambda_im*u16 - u18 - u19 + u22
    r_d_lambda_re = D*u2*u4 + 2*lambda_re - tau*u10 - tau*u15 - tau*u6
    r_d_lambda_im = -D*u17 + 2*lambda_im + tau*u18 + tau*u19 - tau*u22
    r_d_tau_re = -D*(u13*u16 + u23*u5) - P*u14 - u14*u9
    r_d_tau_im = -D*(u16*u20 - u17*u23) - P*u21 - u21*u9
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
    # output terms: 12 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = ca.cos(u1)
    u3 = P*u2
    u4 = ca.sin(u1)
    u5 = D*u4
    u6 = 1/J_A
    u7 = 1/(k_f + k_t)
    u8 = F*k_f*k_t*u7
    u9 = u2*u8
    u10 = P*u4
    u11 = u4*u8
    r_value_re = -k_t**2*u6*u7 + omega*u5 - u0 + u3 - u6*(-k_t + l*mg) + u9
    r_value_im = D*omega*u2 - u10 - u11
    r_d_omega_re = D*omega*tau*u2 + D*u4 - 2*omega - tau*u10 - tau*u11
    r_d_omega_im = D*u2 - tau*u3 - tau*u9 - u1*u5
    r_d_tau_re = D*u0*u2 - omega*u10 - omega*u11
    r_d_tau_im = -omega*u3 - omega*u9 - u0*u5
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
    # output terms: 15 intermediate terms
    u0 = lambda_im*tau
    u1 = lambda_re*tau
    u2 = 2*ca.exp(u1)
    u3 = u2*ca.cos(u0)
    u4 = u2*ca.sin(u0)
    u5 = D*lambda_im*tau - lambda_im*u3 - lambda_re*u4
    u6 = F*k_f*k_t/(k_f + k_t)
    u7 = D*u1 - D + P*tau + lambda_im*u4 - lambda_re*u3 + tau*u6
    u8 = 1/(u5**2 + u7**2)
    u9 = lambda_re*u8
    u10 = lambda_im*u8
    u11 = u10*u7 - u5*u9
    u12 = D*lambda_im
    u13 = -D*lambda_re - P - u6
    u14 = u10*u5 + u7*u9
    r_re_dlambda_dtau = u11*u12 + u13*u14
    r_im_dlambda_dtau = u11*u13 - u12*u14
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
    # output terms: 7 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = ca.cos(u1)
    u3 = 1/(k_f + k_t)
    u4 = 1/J_A
    u5 = u4*(-k_t + l*mg)
    u6 = k_t**2*u3*u4
    r_P_boundary = -F*k_f*k_t*u3 + u0*u2 + u2*u5 + u2*u6
    r_D_boundary = (u0 + u5 + u6)*ca.sin(u1)/omega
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
    # output terms: 192 intermediate terms
    u0 = tau_c**2
    u1 = J_A*tau_c
    u2 = k_f**2
    u3 = omega_c*tau_c
    u4 = ca.sin(u3)
    u5 = u2*u4
    u6 = k_t**2
    u7 = u1*u6
    u8 = J_A*k_f
    u9 = 2*k_t
    u10 = tau_c*u9
    u11 = u10*u8
    u12 = u1*u5 + u11*u4 + u4*u7
    u13 = ca.cos(u3)
    u14 = u13*u2
    u15 = u1*u14 + u11*u13 + u13*u7
    u16 = 1/(u12**2 + u15**2)
    u17 = u16*u8
    u18 = u15*u17
    u19 = D*u0
    u20 = 4*k_t*omega_c*u19
    u21 = D*u2
    u22 = J_A*u16
    u23 = u15*u22
    u24 = u0*u23
    u25 = 2*omega_c
    u26 = D*u6
    u27 = k_f**4
    u28 = J_A**2
    u29 = u0*u28
    u30 = u29*u4
    u31 = k_t**4
    u32 = u29*u31
    u33 = 4*u30
    u34 = k_t**3
    u35 = k_f*u34
    u36 = k_f**3
    u37 = k_t*u36
    u38 = 6*u29
    u39 = u5*u6
    u40 = u27*u30 + u32*u4 + u33*u35 + u33*u37 + u38*u39
    u41 = tau_c**3
    u42 = P*u41
    u43 = u13*u27
    u44 = u13*u34
    u45 = 4*u29
    u46 = u14*u6
    u47 = k_f*u44*u45 + u13*u32 + u13*u37*u45 + u29*u43 + u38*u46
    u48 = 1/(u40**2 + u47**2)
    u49 = u28*u48
    u50 = u42*u49
    u51 = u40*u50
    u52 = F*u41
    u53 = u31*u49
    u54 = k_f*u53
    u55 = u27*u49
    u56 = u40*u55
    u57 = 4*u51
    u58 = u2*u52
    u59 = u34*u58
    u60 = u40*u49
    u61 = 3*u60
    u62 = u52*u6
    u63 = u36*u62
    u64 = 6*u6
    u65 = u2*u42*u64
    u66 = 4*D*k_f*omega_c*u28*u34*u41*u47*u48 + 4*D*k_t*omega_c*u28*u36*u41*u47*u48 + 6*D*omega_c*u2*u28*u41*u47*u48*u6 + D*omega_c*u27*u28*u41*u47*u48 + D*omega_c*u28*u31*u41*u47*u48 + 3*F*J_A*k_f*u0*u12*u16*u6 + 3*F*J_A*k_t*u0*u12*u16*u2 + 6*J_A*P*k_f*k_t*u0*u12*u16 + 3*J_A*P*u0*u12*u16*u2 + 3*J_A*P*u0*u12*u16*u6 - k_t*u52*u56 - u18*u20 - u21*u24*u25 - u24*u25*u26 - u27*u51 - u31*u51 - u35*u57 - u37*u57 - u40*u52*u54 - u59*u61 - u60*u65 - u61*u63
    u67 = u23*u42
    u68 = u18*u9
    u69 = u12*u22
    u70 = omega_c*u41
    u71 = u69*u70
    u72 = u15*u16
    u73 = J_A*k_t
    u74 = D*u70
    u75 = u12*u17
    u76 = u75*u9
    u77 = 2*D*J_A*k_f*k_t*u0*u15*u16 + D*J_A*u0*u15*u16*u2 + D*J_A*u0*u15*u16*u6 - u18*u62 - u2*u67 - u21*u71 - u26*u71 - u42*u68 - u58*u72*u73 - u6*u67 - u74*u76
    u78 = u0*u69
    u79 = u21*u78
    u80 = u26*u78
    u81 = u23*u70
    u82 = F*J_A*k_f*u12*u16*u41*u6 + F*J_A*k_t*u12*u16*u2*u41 + 2*J_A*P*k_f*k_t*u12*u16*u41 + J_A*P*u12*u16*u2*u41 + J_A*P*u12*u16*u41*u6 + 2*omega_c*tau_c - u19*u76 - u21*u81 - u26*u81 - u68*u74 - u79 - u80
    u83 = 1/(u77**2 + u82**2)
    u84 = u82*u83
    u85 = 1/(u73 + u8)
    u86 = k_f*u85
    u87 = l*mg
    u88 = 6*u8
    u89 = P*k_t
    u90 = P*u2
    u91 = 3*u24
    u92 = P*u6
    u93 = 3*u0
    u94 = F*u93
    u95 = u47*u50
    u96 = u47*u52
    u97 = 4*u95
    u98 = u60*u74
    u99 = u47*u49
    u100 = 3*u99
    u101 = k_t*u55*u96 + 2*tau_c*u86*u87 - u0*u72*u88*u89 + u10*u85*u87 - u10*u86 + u100*u59 + u100*u63 - u18*u6*u94 - u2*u72*u73*u94 - u20*u75 + u21*u60*u64*u70 - u25*u79 - u25*u80 + u27*u95 + u31*u95 + u35*u97 + 4*u35*u98 + u37*u97 + 4*u37*u98 + u40*u53*u74 + u54*u96 + u56*u74 + u65*u99 - u90*u91 - u91*u92
    u102 = u77*u83
    u103 = P**3
    u104 = J_A**3
    u105 = tau_c**5
    u106 = alpha**2*u41
    u107 = J_A*u106
    u108 = 6*u107
    u109 = u108*u31
    u110 = 24*u106
    u111 = u110*u8
    u112 = u110*u36*u73
    u113 = 36*u107
    u114 = u108*u27*u4 + u109*u4 + u111*u34*u4 + u112*u4 + u113*u39
    u115 = u108*u43 + u109*u13 + u111*u44 + u112*u13 + u113*u46
    u116 = 1/(u114**2 + u115**2)
    u117 = u104*u105*u116
    u118 = 6*u117
    u119 = u103*u118
    u120 = u114*u27
    u121 = u119*u31
    u122 = 24*u35
    u123 = u103*u117
    u124 = u114*u123
    u125 = 24*u37
    u126 = P**2
    u127 = F*k_f
    u128 = 18*u117
    u129 = u128*u31
    u130 = u127*u129
    u131 = F*u126
    u132 = k_t*u131
    u133 = u120*u128
    u134 = D**3
    u135 = omega_c**3
    u136 = F**3
    u137 = u136*u36
    u138 = u118*u31
    u139 = u114*u138
    u140 = u118*u120
    u141 = u136*u34
    u142 = 36*u6
    u143 = u142*u2
    u144 = D**2*omega_c**2
    u145 = P*u144
    u146 = u117*u34
    u147 = u114*u146
    u148 = 54*u131
    u149 = u36*u6
    u150 = u114*u117
    u151 = u129*u90
    u152 = F**2
    u153 = u114*u152
    u154 = 36*P
    u155 = u146*u36
    u156 = u153*u155
    u157 = u152*u92
    u158 = u127*u144
    u159 = F*u144
    u160 = k_t*u159
    u161 = u145*u150
    u162 = F*u2
    u163 = u144*u162*u34
    u164 = u114*u128
    u165 = u149*u159
    u166 = u142*u150
    u167 = u144*u90
    u168 = 12*D*F*P*k_f*omega_c*u104*u105*u115*u116*u31 + 12*D*F*P*k_t*omega_c*u104*u105*u115*u116*u27 + 36*D*F*P*omega_c*u104*u105*u115*u116*u2*u34 + 36*D*F*P*omega_c*u104*u105*u115*u116*u36*u6 + 24*D*k_f*omega_c*u104*u105*u115*u116*u126*u34 + 24*D*k_t*omega_c*u104*u105*u115*u116*u126*u36 + 36*D*omega_c*u104*u105*u115*u116*u126*u2*u6 + 6*D*omega_c*u104*u105*u115*u116*u126*u27 + 6*D*omega_c*u104*u105*u115*u116*u126*u31 + 6*D*omega_c*u104*u105*u115*u116*u152*u2*u31 + 6*D*omega_c*u104*u105*u115*u116*u152*u27*u6 + 12*D*omega_c*u104*u105*u115*u116*u152*u34*u36 + 24*k_f*u104*u105*u115*u116*u134*u135*u34 + 24*k_t*u104*u105*u115*u116*u134*u135*u36 + 36*u104*u105*u115*u116*u134*u135*u2*u6 + 6*u104*u105*u115*u116*u134*u135*u27 + 6*u104*u105*u115*u116*u134*u135*u31 - u114*u121 - u114*u126*u130 - u119*u120 - u122*u124 - u122*u161 - u124*u125 - u124*u143 - u125*u161 - u132*u133 - u133*u157 - u137*u139 - u139*u145 - u139*u158 - u140*u141 - u140*u145 - u140*u160 - u147*u148*u2 - u148*u149*u150 - u151*u153 - u154*u156 - u163*u164 - u164*u165 - u166*u167
    u169 = u87*u93/(6*u73 + u88)
    u170 = u115*u27
    u171 = u115*u123
    u172 = omega_c*u140
    u173 = D*u126
    u174 = omega_c*u173
    u175 = u115*u126
    u176 = u128*u170
    u177 = 12*D*omega_c
    u178 = F*u117
    u179 = u134*u135
    u180 = u114*u179
    u181 = u115*u138
    u182 = u118*u170
    u183 = u150*u174
    u184 = u117*u180
    u185 = 54*u175
    u186 = u115*u152
    u187 = omega_c*u21
    u188 = u115*u117
    u189 = u145*u188
    u190 = u115*u128
    u191 = F*u147*u154*u187 + P*u127*u150*u177*u31 - k_f*u169 - k_t*u169 + omega_c*u114*u154*u178*u26*u36 + u115*u121 + u119*u170 + u120*u177*u178*u89 + u122*u171 + u122*u183 + u122*u184 + u122*u189 + u125*u171 + u125*u183 + u125*u184 + u125*u189 + u126*u166*u187 + u130*u175 + u132*u176 + u137*u181 + u138*u180 + u139*u152*u187 + u139*u174 + u140*u179 + u141*u182 + u142*u167*u188 + u143*u171 + u143*u184 + u145*u181 + u145*u182 + u146*u162*u185 + u149*u178*u185 + u151*u186 + u152*u172*u26 + u154*u155*u186 + u156*u177 + u157*u176 + u158*u181 + u160*u182 + u163*u190 + u165*u190 + u172*u173
    r_re_gamma = u101*u102 + u66*u84
    r_im_gamma = -u101*u84 + u102*u66
    r_re_delta = u102*u191 + u168*u84
    r_im_delta = u102*u168 - u191*u84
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
    # output terms: 52 intermediate terms
    u0 = omega_c*tau_c
    u1 = ca.cos(u0)
    u2 = 2*omega_c
    u3 = D*u0 - u1*u2
    u4 = ca.sin(u0)
    u5 = k_f + k_t
    u6 = 1/u5
    u7 = F*k_f*k_t
    u8 = u6*u7
    u9 = -D + P*tau_c + tau_c*u8 + u2*u4
    u10 = 1/(u3**2 + u9**2)
    u11 = -P - u8
    u12 = D*omega_c
    u13 = u10*u12
    u14 = P*u5 + u7
    u15 = u14**2
    u16 = omega_c**2
    u17 = D**2*u16*u5**2
    u18 = u15 - u17
    u19 = u12*u5
    u20 = 2*D*omega_c*u15*u5 - u18*u19
    u21 = 2*u14*u17 + u14*u18
    u22 = 2*J_A**3/(alpha**2*u5**3)
    u23 = u22*(u1*u20 - u21*u4)
    u24 = k_f*u23 + k_t*u23
    u25 = tau_c**2
    u26 = J_A*u25
    u27 = l*mg
    u28 = k_f*u27
    u29 = k_t*u27
    u30 = u25*(k_f*k_t - u28 - u29)
    u31 = u16*u26
    u32 = u4*u5
    u33 = u30*u4 - u31*u32
    u34 = u19*u26 + u33
    u35 = u1*u5
    u36 = u1*u30 - u31*u35
    u37 = u14*u26 + u36
    u38 = 1/J_A
    u39 = u38*u6
    u40 = 2*u39
    u41 = 2*J_A*u0
    u42 = u33 + u35*u41
    u43 = D*J_A*tau_c*u5 - u32*u41 + u36
    u44 = 2*u38*u6*(u1*u43 + u4*u42) - u40*(u1*u37 + u34*u4)
    u45 = 2*u38*u6*(u1*u42 - u4*u43) - u40*(u1*u34 - u37*u4)
    u46 = 1/(u44**2 + u45**2)
    u47 = u45*u46
    u48 = u22*(u1*u21 + u20*u4)
    u49 = k_f*u48 + k_t*u48 - u28 - u29
    u50 = u44*u46
    u51 = u25*u39
    r_re_gamma = u0*(u10*u11*u3 + u13*u9)
    r_im_gamma = omega_c + u0*(u10*u11*u9 - u13*u3)
    r_re_delta = u51*(u24*u47 + u49*u50)
    r_im_delta = u51*(u24*u50 - u47*u49)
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

    Inputs: p, A, x_0, x_1, v_1, tau.  Outputs: x_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    x_0 = ca.SX.sym("x_0")
    x_1 = ca.SX.sym("x_1")
    v_1 = ca.SX.sym("v_1")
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
    # output terms: 6 intermediate terms
    u0 = k_f + k_t
    u1 = 1/u0
    u2 = k_f*k_t
    u3 = l*mg*ca.sin(x_0)
    u4 = tau*x_1
    u5 = alpha*ca.tanh(J_A*u1*(D*u0*v_1 + F*u2*u4 + P*u0*u4)/(alpha*tau))
    r_x_ddot = -tau**2*u1*(-k_f*u3 + k_f*u5 - k_t*u3 + k_t*u5 + u2*x_0)/J_A
    return ca.Function(
        "scaled_rhs",
        [p, A, x_0, x_1, v_1, tau],
        [r_x_ddot],
        ["p", "A", "x_0", "x_1", "v_1", "tau"],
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
