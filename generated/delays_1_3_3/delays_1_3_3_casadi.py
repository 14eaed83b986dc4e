# generated from templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "delays_1_3_3" (foot-pressure feedback at 1 tau, position and velocity feedback at 3 tau).

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.codegen.casadi_backend.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (delays_1_3_3.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, x_3, v_3, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``x_3``, ``v_3``, ``tau``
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
    "x_3",
    "v_3",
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
    """Coefficients of the frequency polynomial (degree 12 in omega, even).

    Equation: analogue of (17).
    sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;
    odd powers vanish identically: a polynomial in s = omega^2.

    Inputs: p, A.  Outputs: c_0, c_1, c_2, c_3, c_4, c_5, c_6, c_7, c_8, c_9, c_10, c_11, c_12.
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
    # output terms: 20 intermediate terms
    u0 = D**2
    u1 = 3*u0
    u2 = F_r**2
    u3 = D**4
    u4 = P**2
    u5 = 3*u4
    u6 = c_ab**2
    u7 = 12*c_ab
    u8 = c_ab**3
    u9 = 4*u2
    u10 = u0*u2
    u11 = 18*u6
    u12 = P**4
    u13 = c_ab**4
    u14 = F_r**3*P
    u15 = 2*u14
    u16 = u2*u4
    u17 = 12*u8
    u18 = 2*c_ab
    u19 = F_r**4
    r_c_0 = 1
    r_c_1 = 0
    r_c_2 = 6*c_ab - u1
    r_c_3 = 0
    r_c_4 = -u0*u7 - u2 + 3*u3 - u5 + 15*u6
    r_c_5 = 0
    r_c_6 = -D**6 + 6*c_ab*u3 - c_ab*u9 - u0*u11 + 6*u0*u4 - u10 - u4*u7 + 20*u8
    r_c_7 = 0
    r_c_8 = 12*c_ab*u0*u4 - u0*u17 - u10*u18 - u11*u4 + 3*u12 + 15*u13 - u15 - u16 + 2*u2*u3 - 6*u2*u6 - u3*u5 + 3*u3*u6
    r_c_9 = 0
    r_c_10 = 6*c_ab**5 + 6*c_ab*u12 - 4*c_ab*u14 - u0*u19 + 4*u0*u2*u4 + 6*u0*u4*u6 - u1*u12 - u1*u13 - u10*u6 - u16*u18 - u17*u4 - u8*u9
    r_c_11 = 0
    r_c_12 = -P**6 + c_ab**6 + 2*u12*u2 + 3*u12*u6 - u13*u2 - u13*u5 - u15*u6 - u16*u6 - u19*u4
    return ca.Function(
        "frequency_coefficients",
        [p, A],
        [r_c_0, r_c_1, r_c_2, r_c_3, r_c_4, r_c_5, r_c_6, r_c_7, r_c_8, r_c_9, r_c_10, r_c_11, r_c_12],
        ["p", "A"],
        ["c_0", "c_1", "c_2", "c_3", "c_4", "c_5", "c_6", "c_7", "c_8", "c_9", "c_10", "c_11", "c_12"],
    )


def elimination_coefficients() -> ca.Function:
    """Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) (degree 5).

    Equation: E1 of the elimination.
    D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing
    x is a real root of E1 in [-1, 1].

    Inputs: p, A, omega.  Outputs: e_0, e_1, e_2, e_3, e_4, e_5.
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
    # output terms: 6 intermediate terms
    u0 = P**2
    u1 = omega**2
    u2 = D**2*u1
    u3 = 16*u0 + 16*u2
    u4 = P*c_ab
    u5 = P*u1
    r_e_0 = -u3
    r_e_1 = 0
    r_e_2 = -8*F_r*P + u3
    r_e_3 = 4*u4 + 4*u5
    r_e_4 = -F_r**2 + 4*F_r*P - 3*u0 - 3*u2
    r_e_5 = F_r*c_ab + F_r*u1 - u4 - u5
    return ca.Function(
        "elimination_coefficients",
        [p, A, omega],
        [r_e_0, r_e_1, r_e_2, r_e_3, r_e_4, r_e_5],
        ["p", "A", "omega"],
        ["e_0", "e_1", "e_2", "e_3", "e_4", "e_5"],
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
    u4 = ca.exp(-3*u3)
    u5 = lambda_im*tau
    u6 = 3*u5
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
    u29 = 3*tau
    u30 = 3*P
    u31 = lambda_im*u12
    u32 = lambda_re*u12
    u33 = u0 - u1
    u34 = 3*D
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
    u2 = 3*u1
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
    u13 = 3*tau
    u14 = 3*omega
    r_value_re = -k_t**2*u7*u8 + omega*u6 - u0 + u10 + u4 - u7*(-k_t + l*mg)
    r_value_im = D*omega*u3 - u11 - u12
    r_d_omega_re = 3*D*omega*tau*u3 + D*u5 - 2*omega - tau*u12 - u11*u13
    r_d_omega_im = D*u3 - tau*u10 - u13*u4 - u2*u6
    r_d_tau_re = 3*D*u0*u3 - omega*u12 - u11*u14
    r_d_tau_im = -omega*u10 - 3*u0*u6 - u14*u4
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
    # output terms: 22 intermediate terms
    u0 = 3*D
    u1 = 2*tau
    u2 = lambda_im*u1
    u3 = F*k_f*k_t*ca.exp(lambda_re*u1)/(k_f + k_t)
    u4 = u3*ca.sin(u2)
    u5 = -lambda_im*u0 - u4
    u6 = 3*tau
    u7 = lambda_im*u6
    u8 = lambda_re*u6
    u9 = 2*ca.exp(u8)
    u10 = u9*ca.cos(u7)
    u11 = u9*ca.sin(u7)
    u12 = D*u7 - lambda_im*u10 - lambda_re*u11 + tau*u4
    u13 = 3*P
    u14 = u3*ca.cos(u2)
    u15 = D*u8 - D + lambda_im*u11 - lambda_re*u10 + tau*u13 + tau*u14
    u16 = 1/(u12**2 + u15**2)
    u17 = lambda_re*u16
    u18 = lambda_im*u16
    u19 = -u12*u17 + u15*u18
    u20 = -lambda_re*u0 - u13 - u14
    u21 = u12*u18 + u15*u17
    r_re_dlambda_dtau = -u19*u5 + u20*u21
    r_im_dlambda_dtau = u19*u20 + u21*u5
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
    # output terms: 11 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = 3*u1
    u3 = ca.cos(u2)
    u4 = 2*u1
    u5 = 1/(k_f + k_t)
    u6 = F*k_f*k_t*u5
    u7 = 1/J_A
    u8 = u7*(-k_t + l*mg)
    u9 = k_t**2*u5*u7
    u10 = ca.sin(u2)
    r_P_boundary = u0*u3 + u3*u8 + u3*u9 - u6*ca.cos(u4)
    r_D_boundary = (u0*u10 + u10*u8 + u10*u9 - u6*ca.sin(u4))/omega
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
    # output terms: 241 intermediate terms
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
    u16 = 3*u2
    u17 = ca.sin(u16)
    u18 = u11*u17 + u17*u6 + u17*u7
    u19 = ca.cos(u16)
    u20 = u19*u4
    u21 = u11*u19 + u19*u7 + u20*u5
    u22 = 1/(u18**2 + u21**2)
    u23 = u21*u22
    u24 = u1*u23
    u25 = D*omega_c
    u26 = k_t*u25
    u27 = 4*u26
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
    u61 = u4*u44
    u62 = 3*u35
    u63 = u60*u62
    u64 = u0*u48
    u65 = u17*u42 + u17*u43 + u17*u47 + u17*u50 + u17*u53
    u66 = u19*u39
    u67 = u19*u44
    u68 = u19*u48
    u69 = u0*u20
    u70 = u19*u43 + u41*u66 + u46*u67 + u49*u68 + u51*u69
    u71 = 1/(u65**2 + u70**2)
    u72 = u40*u71
    u73 = P*u72
    u74 = u65*u73
    u75 = k_f*u35*u44
    u76 = 4*u74
    u77 = k_t*u35
    u78 = u48*u77
    u79 = u35*u52
    u80 = 6*u79
    u81 = 4*D*k_f*omega_c*u35*u40*u44*u70*u71 + 4*D*k_t*omega_c*u35*u40*u48*u70*u71 + 6*D*omega_c*u0*u35*u4*u40*u70*u71 + D*omega_c*u34*u35*u40*u70*u71 + D*omega_c*u35*u39*u40*u70*u71 + 3*F*J_A*k_f*u0*u1*u12*u15 + 3*F*J_A*k_t*u1*u12*u15*u4 + 6*J_A*P*k_f*k_t*u1*u18*u22 + 3*J_A*P*u0*u1*u18*u22 + 3*J_A*P*u1*u18*u22*u4 - u24*u27*u8 - u28*u31*u32 - u31*u32*u33 - u36*u74 - u38*u57 - u58*u74 - u59*u60 - u61*u63 - u63*u64 - u74*u80 - u75*u76 - u76*u78
    u82 = F*u14*u15
    u83 = u35*u8
    u84 = J_A*k_t
    u85 = u35*u84
    u86 = 6*u8
    u87 = P*u86
    u88 = 3*P
    u89 = u30*u35*u88
    u90 = u18*u22
    u91 = u25*u77*u86
    u92 = D*u18*u29
    u93 = omega_c*u62
    u94 = u92*u93
    u95 = 2*D*J_A*k_f*k_t*u1*u21*u22 + D*J_A*u0*u1*u21*u22 + D*J_A*u1*u21*u22*u4 - u0*u82*u83 - u0*u89 - u0*u94 - u23*u77*u87 - u4*u82*u85 - u4*u89 - u4*u94 - u90*u91
    u96 = u28*u92
    u97 = u33*u92
    u98 = u1*u8*u90
    u99 = u31*u93
    u100 = -D*u9*u98 + F*J_A*k_f*u0*u12*u15*u35 + F*J_A*k_t*u12*u15*u35*u4 + 6*J_A*P*k_f*k_t*u18*u22*u35 + 3*J_A*P*u0*u18*u22*u35 + 3*J_A*P*u18*u22*u35*u4 + 2*omega_c*tau_c - u0*u99 - u23*u91 - u4*u99 - u96 - u97
    u101 = 1/(u100**2 + u95**2)
    u102 = u100*u101
    u103 = 1/(u8 + u84)
    u104 = k_f*u103
    u105 = l*mg
    u106 = 3*u82
    u107 = u30*u88
    u108 = u55*u56
    u109 = F*u108
    u110 = u109*u62
    u111 = u70*u73
    u112 = u25*u65*u72
    u113 = 4*u111
    u114 = 4*u112
    u115 = -k_t*u24*u87 + 2*tau_c*u104*u105 + u10*u103*u105 - u10*u104 - u106*u28*u84 - u106*u33*u8 - u107*u28 - u107*u33 + u108*u38 + u109*u59 + u110*u61 + u110*u64 + u111*u36 + u111*u58 + u111*u80 + u112*u36 + u112*u58 + u112*u80 + u113*u75 + u113*u78 + u114*u75 + u114*u78 - u27*u98 - u32*u96 - u32*u97
    u116 = u101*u95
    u117 = F**2
    u118 = J_A**3
    u119 = tau_c**5
    u120 = alpha**2
    u121 = J_A*u120
    u122 = 6*u121
    u123 = u122*u58
    u124 = u122*u36
    u125 = 24*u44
    u126 = u120*u83
    u127 = u125*u126
    u128 = 24*u48
    u129 = u120*u85
    u130 = u128*u129
    u131 = 36*u121
    u132 = u131*u79
    u133 = 1/(u123 + u124 + u127 + u130 + u132)
    u134 = u118*u119
    u135 = 6*u134
    u136 = u135*u34
    u137 = u117*u4
    u138 = u136*u137
    u139 = u13*u133
    u140 = u139*u25
    u141 = 12*u134
    u142 = u117*u48
    u143 = u141*u142*u44
    u144 = u135*u39
    u145 = u0*u117
    u146 = u144*u145
    u147 = P**2
    u148 = u147*u37
    u149 = u148*u34
    u150 = u123*u3 + u124*u3 + u127*u3 + u130*u3 + u132*u3
    u151 = u123*u13 + u124*u13 + u127*u13 + u13*u130 + u13*u132
    u152 = 1/(u150**2 + u151**2)
    u153 = u150*u152
    u154 = u141*u153
    u155 = F*u147
    u156 = k_t*u155
    u157 = u156*u39
    u158 = u136*u48
    u159 = F**3
    u160 = u153*u159
    u161 = u144*u44
    u162 = u134*u155
    u163 = u162*u61
    u164 = 36*u153
    u165 = u162*u64
    u166 = D**2
    u167 = omega_c**2
    u168 = u166*u167
    u169 = u168*u37
    u170 = u169*u34
    u171 = F*u168
    u172 = k_t*u171
    u173 = u172*u39
    u174 = u134*u171
    u175 = u164*u174
    u176 = P**3
    u177 = u123*u17 + u124*u17 + u127*u17 + u130*u17 + u132*u17
    u178 = u122*u35*u66 + u124*u19 + 24*u126*u67 + 24*u129*u68 + u131*u35*u69
    u179 = 1/(u177**2 + u178**2)
    u180 = u135*u179
    u181 = u176*u180
    u182 = u177*u39
    u183 = u181*u34
    u184 = k_f*u125
    u185 = u134*u179
    u186 = u176*u185
    u187 = u177*u186
    u188 = k_t*u128
    u189 = u136*u148
    u190 = 5*u2
    u191 = ca.sin(u190)
    u192 = u123*u191 + u124*u191 + u127*u191 + u130*u191 + u132*u191
    u193 = ca.cos(u190)
    u194 = u123*u193 + u124*u193 + u127*u193 + u130*u193 + u132*u193
    u195 = 1/(u192**2 + u194**2)
    u196 = u192*u195
    u197 = u144*u156
    u198 = D**3
    u199 = omega_c**3
    u200 = 36*u52
    u201 = u180*u182
    u202 = P*u168
    u203 = u177*u34
    u204 = u180*u203
    u205 = 18*u196
    u206 = P*u137
    u207 = 12*u185
    u208 = u125*u142
    u209 = u177*u185
    u210 = u208*u209
    u211 = u145*u207
    u212 = u182*u211
    u213 = u202*u209
    u214 = 12*D*F*P*k_f*omega_c*u118*u119*u194*u195*u34 + 12*D*F*P*k_t*omega_c*u118*u119*u194*u195*u39 + 36*D*F*P*omega_c*u0*u118*u119*u194*u195*u48 + 36*D*F*P*omega_c*u118*u119*u194*u195*u4*u44 + 24*D*k_f*omega_c*u118*u119*u147*u178*u179*u44 + 24*D*k_t*omega_c*u118*u119*u147*u178*u179*u48 + 12*D*omega_c*u0*u117*u118*u119*u178*u179*u39 + 36*D*omega_c*u0*u118*u119*u147*u178*u179*u4 + 12*D*omega_c*u117*u118*u119*u178*u179*u34*u4 + 24*D*omega_c*u117*u118*u119*u178*u179*u44*u48 + 6*D*omega_c*u118*u119*u147*u178*u179*u34 + 6*D*omega_c*u118*u119*u147*u178*u179*u39 + 6*F*k_f*u118*u119*u166*u167*u192*u195*u34 + 6*F*k_t*u118*u119*u166*u167*u192*u195*u39 + 18*F*u0*u118*u119*u166*u167*u192*u195*u48 + 18*F*u118*u119*u166*u167*u192*u195*u4*u44 + 6*P*u0*u117*u118*u119*u133*u3*u39 + 6*P*u117*u118*u119*u133*u3*u34*u4 + 12*P*u117*u118*u119*u133*u3*u44*u48 - P*u210 - P*u212 + 24*k_f*u118*u119*u178*u179*u198*u199*u44 + 24*k_t*u118*u119*u178*u179*u198*u199*u48 + 36*u0*u118*u119*u178*u179*u198*u199*u4 + 6*u118*u119*u178*u179*u198*u199*u34 + 6*u118*u119*u178*u179*u198*u199*u39 - u138*u140 - u140*u143 - u140*u146 - u149*u154 - u154*u157 - u154*u170 - u154*u173 - u158*u160 - u160*u161 - u163*u164 - u163*u205 - u164*u165 - u165*u205 - u175*u61 - u175*u64 - u177*u183 - u181*u182 - u184*u187 - u184*u213 - u187*u188 - u187*u200 - u188*u213 - u189*u196 - u196*u197 - u200*u213 - u201*u202 - u202*u204 - u203*u206*u207
    u215 = 3*u1*u105/(6*u84 + u86)
    u216 = P*u139
    u217 = u133*u25*u3
    u218 = u151*u152
    u219 = u141*u218
    u220 = u159*u218
    u221 = 36*u218
    u222 = u174*u221
    u223 = u178*u39
    u224 = u178*u186
    u225 = u147*u25
    u226 = u194*u195
    u227 = P*u141*u196
    u228 = u198*u199
    u229 = u209*u225
    u230 = P*u223
    u231 = u168*u180
    u232 = P*u178*u34
    u233 = u209*u228
    u234 = 18*u226
    u235 = u137*u207
    u236 = P*u178*u185
    u237 = 36*F*P*u134*u196*u25
    u238 = u168*u236
    u239 = u174*u234
    u240 = F*u227*u26*u39 - k_f*u215 - k_t*u215 + u136*u139*u206 - u136*u169*u226 + u138*u217 + u143*u216 + u143*u217 - u144*u172*u226 + u146*u216 + u146*u217 + u149*u219 + u157*u219 + u158*u220 + u161*u220 + u163*u221 + u163*u234 + u165*u221 + u165*u234 + u170*u219 + u173*u219 + u178*u183 + u180*u203*u228 + u181*u223 + u184*u209*u228 + u184*u224 + u184*u229 + u184*u238 + u188*u224 + u188*u229 + u188*u233 + u188*u238 + u189*u226 + u197*u226 + u200*u224 + u200*u229 + u200*u233 + u200*u238 + u201*u225 + u201*u228 + u203*u235*u25 + u204*u225 + u208*u236 + u210*u25 + u211*u230 + u212*u25 + u222*u61 + u222*u64 + u227*u25*u34*u37 + u230*u231 + u231*u232 + u232*u235 + u237*u61 + u237*u64 - u239*u61 - u239*u64
    r_re_gamma = u102*u81 + u115*u116
    r_im_gamma = -u102*u115 + u116*u81
    r_re_delta = u102*u214 + u116*u240
    r_im_delta = -u102*u240 + u116*u214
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
    # output terms: 67 intermediate terms
    u0 = 3*P
    u1 = omega_c*tau_c
    u2 = 2*u1
    u3 = ca.cos(u2)
    u4 = k_f + k_t
    u5 = 1/u4
    u6 = F*k_f*k_t
    u7 = u5*u6
    u8 = u3*u7
    u9 = -u0 - u8
    u10 = 3*u1
    u11 = ca.cos(u10)
    u12 = 2*omega_c
    u13 = ca.sin(u2)
    u14 = u13*u7
    u15 = D*u10 + tau_c*u14 - u11*u12
    u16 = ca.sin(u10)
    u17 = -D + tau_c*u0 + tau_c*u8 + u12*u16
    u18 = 1/(u15**2 + u17**2)
    u19 = D*omega_c
    u20 = u18*(-u14 - 3*u19)
    u21 = ca.cos(u1)
    u22 = P*u4
    u23 = u19*u4
    u24 = u13*u23 + u22*u3 + u6
    u25 = u24**2
    u26 = -u13*u22 + u23*u3
    u27 = 2*u26
    u28 = -u26
    u29 = u25 - u26**2
    u30 = u25*u27 + u28*u29
    u31 = ca.sin(u1)
    u32 = -u24*u27*u28 + u24*u29
    u33 = 2*J_A**3/(alpha**2*u4**3)
    u34 = u33*(u21*u30 - u31*u32)
    u35 = k_f*u34 + k_t*u34
    u36 = tau_c**2
    u37 = J_A*u36
    u38 = u37*u6
    u39 = u3*u38
    u40 = omega_c**2*u37*u4
    u41 = u11*u40
    u42 = l*mg
    u43 = k_f*u42
    u44 = k_t*u42
    u45 = u36*(k_f*k_t - u43 - u44)
    u46 = u11*u45
    u47 = u22*u37 + u39 - u41 + u46
    u48 = u13*u38
    u49 = u16*u40
    u50 = u16*u45
    u51 = u23*u37 + u48 - u49 + u50
    u52 = 1/J_A
    u53 = u5*u52
    u54 = 6*u53
    u55 = J_A*u4
    u56 = u2*u55
    u57 = u11*u56 + 2*u48 - 3*u49 + 3*u50
    u58 = D*tau_c*u55 - u16*u56 + 2*u39 - 3*u41 + 3*u46
    u59 = 2*u5*u52*(u11*u58 + u16*u57) - u54*(u11*u47 + u16*u51)
    u60 = 2*u5*u52*(u11*u57 - u16*u58) - u54*(u11*u51 - u16*u47)
    u61 = 1/(u59**2 + u60**2)
    u62 = u60*u61
    u63 = u33*(u21*u32 + u30*u31)
    u64 = k_f*u63 + k_t*u63 - u43 - u44
    u65 = u59*u61
    u66 = u36*u53
    r_re_gamma = u1*(u15*u18*u9 - u17*u20)
    r_im_gamma = omega_c + u1*(u15*u20 + u17*u18*u9)
    r_re_delta = u66*(u35*u62 + u64*u65)
    r_im_delta = u66*(u35*u65 - u62*u64)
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

    Inputs: p, A, x_0, x_1, x_3, v_3, tau.  Outputs: x_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    x_0 = ca.SX.sym("x_0")
    x_1 = ca.SX.sym("x_1")
    x_3 = ca.SX.sym("x_3")
    v_3 = ca.SX.sym("v_3")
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
    u4 = alpha*ca.tanh(J_A*u1*(D*u0*v_3 + F*tau*u2*x_1 + P*tau*u0*x_3)/(alpha*tau))
    r_x_ddot = -tau**2*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A
    return ca.Function(
        "scaled_rhs",
        [p, A, x_0, x_1, x_3, v_3, tau],
        [r_x_ddot],
        ["p", "A", "x_0", "x_1", "x_3", "v_3", "tau"],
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
