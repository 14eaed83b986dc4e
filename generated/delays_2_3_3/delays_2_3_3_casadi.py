# generated from templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "delays_2_3_3" (foot-pressure feedback at 2 tau, position and velocity feedback at 3 tau).

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.codegen.casadi_backend.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (delays_2_3_3.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_2, x_3, v_3, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_2``, ``x_3``, ``v_3``, ``tau``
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
    "x_2",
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
    # output terms: 24 intermediate terms
    u0 = D**2
    u1 = 3*u0
    u2 = D**4
    u3 = F_r**2
    u4 = 2*u3
    u5 = P**2
    u6 = 3*u5
    u7 = c_ab**2
    u8 = 12*c_ab
    u9 = u0*u8
    u10 = c_ab**3
    u11 = 8*u3
    u12 = 18*u7
    u13 = F_r**4
    u14 = P**4
    u15 = 3*u14
    u16 = c_ab**4
    u17 = u3*u5
    u18 = 2*F_r**3
    u19 = u0*u18
    u20 = 12*u10
    u21 = c_ab*u4
    u22 = u18*u5
    u23 = u0*u5
    r_c_0 = 1
    r_c_1 = 0
    r_c_2 = 6*c_ab - u1
    r_c_3 = 0
    r_c_4 = 3*u2 - u4 - u6 + 15*u7 - u9
    r_c_5 = 0
    r_c_6 = -D**6 - c_ab*u11 + 6*c_ab*u2 - u0*u12 + u0*u3 + 6*u0*u5 + 20*u10 - u5*u8
    r_c_7 = 0
    r_c_8 = -u0*u20 + u0*u21 - u12*u5 + u13 + u15 + 15*u16 + u17 + u19 + u2*u3 - u2*u6 + 3*u2*u7 - 12*u3*u7 + u5*u9
    r_c_9 = 0
    r_c_10 = 6*c_ab**5 + 2*c_ab*u13 + 6*c_ab*u14 + c_ab*u19 + u0*u3*u7 - u1*u14 - u1*u16 - u10*u11 - u20*u5 + u21*u5 - u22 + u23*u4 + 6*u23*u7
    r_c_11 = 0
    r_c_12 = -P**6 + c_ab**6 - c_ab*u22 + u13*u7 + u14*u3 + u15*u7 - u16*u4 - u16*u6 + u17*u7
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
    # output terms: 9 intermediate terms
    u0 = P**2
    u1 = omega**2
    u2 = D**2*u1
    u3 = 16*u0 + 16*u2
    u4 = F_r*P
    u5 = F_r**2
    u6 = P*c_ab
    u7 = P*u1
    u8 = 2*F_r
    r_e_0 = -u3
    r_e_1 = -16*u4
    r_e_2 = u3 - 4*u5
    r_e_3 = 12*u4 + 4*u6 + 4*u7
    r_e_4 = c_ab*u8 - 3*u0 + u1*u8 - 3*u2 + 2*u5
    r_e_5 = -u4 - u6 - u7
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
    # output terms: 37 intermediate terms
    u0 = lambda_re**2
    u1 = lambda_im**2
    u2 = 1/J_A
    u3 = 3*tau
    u4 = ca.exp(-lambda_re*u3)
    u5 = lambda_im*u3
    u6 = ca.cos(u5)
    u7 = u4*u6
    u8 = P*u7
    u9 = 1/(k_f + k_t)
    u10 = 2*lambda_im
    u11 = tau*u10
    u12 = ca.cos(u11)
    u13 = 2*lambda_re
    u14 = ca.exp(-tau*u13)
    u15 = F*k_f*k_t*u9
    u16 = u14*u15
    u17 = u12*u16
    u18 = ca.sin(u5)
    u19 = lambda_im*u4
    u20 = u18*u19
    u21 = lambda_re*u7 + u20
    u22 = D*u21
    u23 = u18*u4
    u24 = P*u23
    u25 = ca.sin(u11)
    u26 = u16*u25
    u27 = u19*u6
    u28 = -lambda_re*u23 + u27
    u29 = D*u28
    u30 = 2*tau
    u31 = 3*P
    u32 = lambda_im*u14
    u33 = lambda_re*u14
    u34 = 2*u15
    u35 = u0 - u1
    u36 = 3*D
    r_value_re = -k_t**2*u2*u9 + u0 - u1 + u17 - u2*(-k_t + l*mg) + u22 + u8
    r_value_im = lambda_im*u13 - u24 - u26 + u29
    r_d_lambda_re = D*u4*u6 + 2*lambda_re - u17*u30 - u22*u3 - u3*u8
    r_d_lambda_im = -D*u23 + u10 + u24*u3 + u26*u30 - u29*u3
    r_d_tau_re = -u21*u31 - u34*(u12*u33 + u25*u32) - u36*(u13*u20 + u35*u7)
    r_d_tau_im = -u28*u31 - u34*(u12*u32 - u25*u33) - u36*(u13*u27 - u23*u35)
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
    # output terms: 17 intermediate terms
    u0 = omega**2
    u1 = 3*tau
    u2 = omega*u1
    u3 = ca.cos(u2)
    u4 = P*u3
    u5 = ca.sin(u2)
    u6 = D*u5
    u7 = 1/J_A
    u8 = 1/(k_f + k_t)
    u9 = 2*omega
    u10 = tau*u9
    u11 = F*k_f*k_t*u8
    u12 = u11*ca.cos(u10)
    u13 = P*u5
    u14 = u11*ca.sin(u10)
    u15 = 2*tau
    u16 = 3*omega
    r_value_re = -k_t**2*u7*u8 + omega*u6 - u0 + u12 + u4 - u7*(-k_t + l*mg)
    r_value_im = D*omega*u3 - u13 - u14
    r_d_omega_re = 3*D*omega*tau*u3 + D*u5 - u1*u13 - u14*u15 - u9
    r_d_omega_im = D*u3 - u1*u4 - u12*u15 - u2*u6
    r_d_tau_re = 3*D*u0*u3 - u13*u16 - u14*u9
    r_d_tau_im = -3*u0*u6 - u12*u9 - u16*u4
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
    u0 = 3*D
    u1 = lambda_im*tau
    u2 = lambda_re*tau
    u3 = 2*F*k_f*k_t*ca.exp(u2)/(k_f + k_t)
    u4 = u3*ca.sin(u1)
    u5 = -lambda_im*u0 - u4
    u6 = 3*u1
    u7 = 3*u2
    u8 = 2*ca.exp(u7)
    u9 = u8*ca.cos(u6)
    u10 = u8*ca.sin(u6)
    u11 = D*u6 - lambda_im*u9 - lambda_re*u10 + tau*u4
    u12 = 3*P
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
    # output terms: 10 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = 3*u1
    u3 = ca.cos(u2)
    u4 = 1/(k_f + k_t)
    u5 = F*k_f*k_t*u4
    u6 = 1/J_A
    u7 = u6*(-k_t + l*mg)
    u8 = k_t**2*u4*u6
    u9 = ca.sin(u2)
    r_P_boundary = u0*u3 + u3*u7 + u3*u8 - u5*ca.cos(u1)
    r_D_boundary = (u0*u9 - u5*ca.sin(u1) + u7*u9 + u8*u9)/omega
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
    # output terms: 255 intermediate terms
    u0 = tau_c**2
    u1 = omega_c*tau_c
    u2 = 3*u1
    u3 = ca.sin(u2)
    u4 = k_f**2
    u5 = J_A*tau_c
    u6 = u4*u5
    u7 = k_t**2
    u8 = u5*u7
    u9 = J_A*k_f
    u10 = 2*k_t
    u11 = tau_c*u10
    u12 = u11*u9
    u13 = u12*u3 + u3*u6 + u3*u8
    u14 = ca.cos(u2)
    u15 = u14*u4
    u16 = u12*u14 + u14*u8 + u15*u5
    u17 = 1/(u13**2 + u16**2)
    u18 = u16*u17
    u19 = u0*u18
    u20 = D*omega_c
    u21 = k_t*u20
    u22 = 4*u21
    u23 = u0*u4
    u24 = J_A*u17
    u25 = u16*u24
    u26 = D*u25
    u27 = 2*omega_c
    u28 = u0*u7
    u29 = 2*u1
    u30 = ca.sin(u29)
    u31 = u12*u30 + u30*u6 + u30*u8
    u32 = ca.cos(u29)
    u33 = u12*u32 + u32*u6 + u32*u8
    u34 = 1/(u31**2 + u33**2)
    u35 = k_f**4
    u36 = tau_c**3
    u37 = u35*u36
    u38 = J_A**2
    u39 = u0*u38
    u40 = u35*u39
    u41 = k_t**4
    u42 = u39*u41
    u43 = k_t**3
    u44 = 4*u39
    u45 = k_f*u44
    u46 = u43*u45
    u47 = k_f**3
    u48 = k_t*u44
    u49 = u47*u48
    u50 = 6*u39
    u51 = u4*u7
    u52 = u50*u51
    u53 = u3*u40 + u3*u42 + u3*u46 + u3*u49 + u3*u52
    u54 = u14*u35
    u55 = u14*u43
    u56 = u14*u47
    u57 = u15*u7
    u58 = u14*u42 + u39*u54 + u45*u55 + u48*u56 + u50*u57
    u59 = 1/(u53**2 + u58**2)
    u60 = u38*u59
    u61 = P*u60
    u62 = u53*u61
    u63 = u36*u41
    u64 = F*k_f
    u65 = u63*u64
    u66 = u30*u40 + u30*u42 + u30*u46 + u30*u49 + u30*u52
    u67 = u32*u40 + u32*u42 + u32*u46 + u32*u49 + u32*u52
    u68 = u38/(u66**2 + u67**2)
    u69 = u66*u68
    u70 = k_t*u37
    u71 = F*u69
    u72 = k_f*u43
    u73 = u36*u72
    u74 = 4*u62
    u75 = k_t*u36
    u76 = u47*u75
    u77 = u36*u4
    u78 = u43*u77
    u79 = 3*u71
    u80 = u36*u7
    u81 = u47*u80
    u82 = 6*u36*u51
    u83 = 4*D*k_f*omega_c*u36*u38*u43*u58*u59 + 4*D*k_t*omega_c*u36*u38*u47*u58*u59 + D*omega_c*u35*u36*u38*u58*u59 + 6*D*omega_c*u36*u38*u4*u58*u59*u7 + D*omega_c*u36*u38*u41*u58*u59 + 3*F*J_A*k_f*u0*u31*u34*u7 + 3*F*J_A*k_t*u0*u31*u34*u4 + 6*J_A*P*k_f*k_t*u0*u13*u17 + 3*J_A*P*u0*u13*u17*u4 + 3*J_A*P*u0*u13*u17*u7 - u19*u22*u9 - u23*u26*u27 - u26*u27*u28 - u37*u62 - u62*u63 - u62*u82 - u65*u69 - u70*u71 - u73*u74 - u74*u76 - u78*u79 - u79*u81
    u84 = 6*u9
    u85 = P*u84
    u86 = 3*P*u25
    u87 = u13*u17
    u88 = u20*u75*u84
    u89 = D*u13*u24
    u90 = 3*omega_c
    u91 = u89*u90
    u92 = F*u34
    u93 = 2*u33*u92
    u94 = J_A*k_t
    u95 = 2*D*J_A*k_f*k_t*u0*u16*u17 + D*J_A*u0*u16*u17*u4 + D*J_A*u0*u16*u17*u7 - u18*u75*u85 - u77*u86 - u77*u91 - u77*u93*u94 - u80*u86 - u80*u9*u93 - u80*u91 - u87*u88
    u96 = u23*u89
    u97 = u28*u89
    u98 = u0*u87*u9
    u99 = u26*u90
    u100 = -D*u10*u98 + 2*F*J_A*k_f*u31*u34*u36*u7 + 2*F*J_A*k_t*u31*u34*u36*u4 + 6*J_A*P*k_f*k_t*u13*u17*u36 + 3*J_A*P*u13*u17*u36*u4 + 3*J_A*P*u13*u17*u36*u7 + 2*omega_c*tau_c - u18*u88 - u77*u99 - u80*u99 - u96 - u97
    u101 = 1/(u100**2 + u95**2)
    u102 = u100*u101
    u103 = 1/(u9 + u94)
    u104 = k_f*u103
    u105 = l*mg
    u106 = 3*u33*u92
    u107 = u58*u61
    u108 = u20*u53*u60
    u109 = u67*u68
    u110 = F*u109
    u111 = 4*u107
    u112 = 4*u108
    u113 = 3*u110
    u114 = -k_t*u19*u85 + 2*tau_c*u104*u105 + u103*u105*u11 - u104*u11 - u106*u23*u94 - u106*u28*u9 + u107*u37 + u107*u63 + u107*u82 + u108*u37 + u108*u63 + u108*u82 + u109*u65 + u110*u70 + u111*u73 + u111*u76 + u112*u73 + u112*u76 + u113*u78 + u113*u81 - u22*u98 - u23*u86 - u27*u96 - u27*u97 - u28*u86
    u115 = u101*u95
    u116 = J_A**3
    u117 = tau_c**5
    u118 = u116*u117
    u119 = 6*u118
    u120 = u119*u41
    u121 = F**2
    u122 = u121*u4
    u123 = P*u122
    u124 = u120*u123
    u125 = ca.sin(u1)
    u126 = alpha**2
    u127 = 6*J_A
    u128 = u126*u127
    u129 = u128*u37
    u130 = u128*u63
    u131 = u126*u36
    u132 = 24*u131
    u133 = u132*u9
    u134 = u133*u43
    u135 = u132*u94
    u136 = u135*u47
    u137 = 36*J_A*u131
    u138 = u137*u51
    u139 = u125*u129 + u125*u130 + u125*u134 + u125*u136 + u125*u138
    u140 = ca.cos(u1)
    u141 = u129*u140 + u130*u140 + u134*u140 + u136*u140 + u138*u140
    u142 = 1/(u139**2 + u141**2)
    u143 = u139*u142
    u144 = 12*u118
    u145 = u121*u43
    u146 = u144*u145*u47
    u147 = P*u143
    u148 = u119*u35
    u149 = u121*u7
    u150 = u148*u149
    u151 = u120*u122
    u152 = u141*u142
    u153 = u152*u20
    u154 = P**3
    u155 = u129*u3 + u130*u3 + u134*u3 + u136*u3 + u138*u3
    u156 = u127*u131*u54 + u130*u14 + u133*u55 + u135*u56 + u137*u57
    u157 = 1/(u155**2 + u156**2)
    u158 = u119*u157
    u159 = u154*u158
    u160 = u155*u35
    u161 = u159*u41
    u162 = 24*u72
    u163 = u118*u157
    u164 = u154*u163
    u165 = u155*u164
    u166 = 24*u47
    u167 = k_t*u166
    u168 = P**2
    u169 = u168*u64
    u170 = u169*u41
    u171 = u129*u30 + u130*u30 + u134*u30 + u136*u30 + u138*u30
    u172 = u129*u32 + u130*u32 + u134*u32 + u136*u32 + u138*u32
    u173 = 1/(u171**2 + u172**2)
    u174 = u171*u173
    u175 = u144*u174
    u176 = u120*u169
    u177 = 4*u1
    u178 = ca.sin(u177)
    u179 = u129*u178 + u130*u178 + u134*u178 + u136*u178 + u138*u178
    u180 = ca.cos(u177)
    u181 = u129*u180 + u130*u180 + u134*u180 + u136*u180 + u138*u180
    u182 = 1/(u179**2 + u181**2)
    u183 = u179*u182
    u184 = F*u168
    u185 = k_t*u184
    u186 = u185*u35
    u187 = u148*u185
    u188 = D**3
    u189 = omega_c**3
    u190 = F**3
    u191 = u120*u190
    u192 = u174*u47
    u193 = u148*u190
    u194 = u174*u43
    u195 = 36*u51
    u196 = u158*u160
    u197 = D**2
    u198 = omega_c**2
    u199 = u197*u198
    u200 = P*u199
    u201 = u155*u41
    u202 = u158*u201
    u203 = u118*u184
    u204 = u203*u4
    u205 = 36*u204
    u206 = u204*u43
    u207 = 18*u183
    u208 = u203*u7
    u209 = 36*u208
    u210 = u208*u47
    u211 = 12*u163
    u212 = u145*u166
    u213 = u155*u163
    u214 = u212*u213
    u215 = u149*u211
    u216 = u160*u215
    u217 = u199*u64
    u218 = u217*u41
    u219 = F*u199
    u220 = k_t*u219
    u221 = u220*u35
    u222 = u200*u213
    u223 = u118*u219
    u224 = 36*u223
    u225 = u224*u4
    u226 = u224*u7
    u227 = 12*D*F*P*k_f*omega_c*u116*u117*u181*u182*u41 + 12*D*F*P*k_t*omega_c*u116*u117*u181*u182*u35 + 36*D*F*P*omega_c*u116*u117*u181*u182*u4*u43 + 36*D*F*P*omega_c*u116*u117*u181*u182*u47*u7 + 24*D*k_f*omega_c*u116*u117*u156*u157*u168*u43 + 24*D*k_t*omega_c*u116*u117*u156*u157*u168*u47 + 12*D*omega_c*u116*u117*u121*u156*u157*u35*u7 + 12*D*omega_c*u116*u117*u121*u156*u157*u4*u41 + 24*D*omega_c*u116*u117*u121*u156*u157*u43*u47 + 6*D*omega_c*u116*u117*u156*u157*u168*u35 + 36*D*omega_c*u116*u117*u156*u157*u168*u4*u7 + 6*D*omega_c*u116*u117*u156*u157*u168*u41 + 6*F*k_f*u116*u117*u179*u182*u197*u198*u41 + 6*F*k_t*u116*u117*u179*u182*u197*u198*u35 + 18*F*u116*u117*u179*u182*u197*u198*u4*u43 + 18*F*u116*u117*u179*u182*u197*u198*u47*u7 - P*u214 - P*u216 + 24*k_f*u116*u117*u156*u157*u188*u189*u43 + 24*k_t*u116*u117*u156*u157*u188*u189*u47 + 6*u116*u117*u156*u157*u188*u189*u35 + 36*u116*u117*u156*u157*u188*u189*u4*u7 + 6*u116*u117*u156*u157*u188*u189*u41 - u123*u201*u211 - u124*u143 - u146*u147 - u146*u153 - u147*u150 - u150*u153 - u151*u153 - u155*u161 - u159*u160 - u162*u165 - u162*u222 - u165*u167 - u165*u195 - u167*u222 - u170*u175 - u175*u186 - u175*u218 - u175*u221 - u176*u183 - u183*u187 - u191*u192 - u192*u209 - u192*u226 - u193*u194 - u194*u205 - u194*u225 - u195*u222 - u196*u200 - u200*u202 - u206*u207 - u207*u210
    u228 = 3*u0*u105/(u84 + 6*u94)
    u229 = P*u152
    u230 = u143*u20
    u231 = u156*u35
    u232 = u156*u164
    u233 = u168*u20
    u234 = u172*u173
    u235 = u144*u234
    u236 = u181*u182
    u237 = P*u144*u183
    u238 = u188*u189
    u239 = u234*u47
    u240 = u234*u43
    u241 = u213*u233
    u242 = P*u231
    u243 = u158*u199
    u244 = P*u156*u41
    u245 = u213*u238
    u246 = 18*u236
    u247 = u122*u211
    u248 = P*u156*u163
    u249 = u4*u43
    u250 = 36*F*P*u118*u183*u20
    u251 = u47*u7
    u252 = u199*u248
    u253 = u223*u246
    u254 = F*u21*u237*u35 - k_f*u228 - k_t*u228 - u120*u217*u236 + u124*u152 + u146*u229 - u146*u230 - u148*u220*u236 + u150*u229 - u150*u230 - u151*u230 + u156*u161 + u158*u201*u238 + u159*u231 + u162*u213*u238 + u162*u232 + u162*u241 + u162*u252 + u167*u232 + u167*u241 + u167*u245 + u167*u252 + u170*u235 + u176*u236 + u186*u235 + u187*u236 + u191*u239 + u193*u240 + u195*u232 + u195*u241 + u195*u245 + u195*u252 + u196*u233 + u196*u238 + u20*u201*u247 + u20*u214 + u20*u216 + u20*u237*u41*u64 + u202*u233 + u205*u240 + u206*u246 + u209*u239 + u210*u246 + u212*u248 + u215*u242 + u218*u235 + u221*u235 + u225*u240 + u226*u239 + u242*u243 + u243*u244 + u244*u247 + u249*u250 - u249*u253 + u250*u251 - u251*u253
    r_re_gamma = u102*u83 + u114*u115
    r_im_gamma = -u102*u114 + u115*u83
    r_re_delta = u102*u227 + u115*u254
    r_im_delta = -u102*u254 + u115*u227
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
    # output terms: 68 intermediate terms
    u0 = 3*P
    u1 = omega_c*tau_c
    u2 = ca.cos(u1)
    u3 = F*k_f*k_t
    u4 = u2*u3
    u5 = k_f + k_t
    u6 = 1/u5
    u7 = 2*u6
    u8 = u4*u7
    u9 = -u0 - u8
    u10 = 3*u1
    u11 = ca.cos(u10)
    u12 = 2*omega_c
    u13 = ca.sin(u1)
    u14 = u13*u3
    u15 = u14*u7
    u16 = D*u10 + tau_c*u15 - u11*u12
    u17 = ca.sin(u10)
    u18 = -D + tau_c*u0 + tau_c*u8 + u12*u17
    u19 = 1/(u16**2 + u18**2)
    u20 = D*omega_c
    u21 = u19*(-u15 - 3*u20)
    u22 = 2*u1
    u23 = ca.cos(u22)
    u24 = P*u5
    u25 = u20*u5
    u26 = u13*u25 + u2*u24 + u3
    u27 = u26**2
    u28 = -u13*u24 + u2*u25
    u29 = 2*u28
    u30 = -u28
    u31 = u27 - u28**2
    u32 = u27*u29 + u30*u31
    u33 = ca.sin(u22)
    u34 = -u26*u29*u30 + u26*u31
    u35 = 2*J_A**3/(alpha**2*u5**3)
    u36 = u35*(u23*u32 - u33*u34)
    u37 = k_f*u36 + k_t*u36
    u38 = tau_c**2
    u39 = J_A*u38
    u40 = u39*u4
    u41 = omega_c**2*u39*u5
    u42 = u11*u41
    u43 = l*mg
    u44 = k_f*u43
    u45 = k_t*u43
    u46 = u38*(k_f*k_t - u44 - u45)
    u47 = u11*u46
    u48 = u24*u39 + u40 - u42 + u47
    u49 = u14*u39
    u50 = u17*u41
    u51 = u17*u46
    u52 = u25*u39 + u49 - u50 + u51
    u53 = 1/J_A
    u54 = u53*u6
    u55 = 6*u54
    u56 = J_A*u5
    u57 = u22*u56
    u58 = u11*u57 + u49 - 3*u50 + 3*u51
    u59 = D*tau_c*u56 - u17*u57 + u40 - 3*u42 + 3*u47
    u60 = 2*u53*u6*(u11*u59 + u17*u58) - u55*(u11*u48 + u17*u52)
    u61 = 2*u53*u6*(u11*u58 - u17*u59) - u55*(u11*u52 - u17*u48)
    u62 = 1/(u60**2 + u61**2)
    u63 = u61*u62
    u64 = u35*(u23*u34 + u32*u33)
    u65 = k_f*u64 + k_t*u64 - u44 - u45
    u66 = u60*u62
    u67 = u38*u54
    r_re_gamma = u1*(u16*u19*u9 - u18*u21)
    r_im_gamma = omega_c + u1*(u16*u21 + u18*u19*u9)
    r_re_delta = u67*(u37*u63 + u65*u66)
    r_im_delta = u67*(u37*u66 - u63*u65)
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

    Inputs: p, A, x_0, x_2, x_3, v_3, tau.  Outputs: x_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    x_0 = ca.SX.sym("x_0")
    x_2 = ca.SX.sym("x_2")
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
    u4 = alpha*ca.tanh(J_A*u1*(D*u0*v_3 + F*tau*u2*x_2 + P*tau*u0*x_3)/(alpha*tau))
    r_x_ddot = -tau**2*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A
    return ca.Function(
        "scaled_rhs",
        [p, A, x_0, x_2, x_3, v_3, tau],
        [r_x_ddot],
        ["p", "A", "x_0", "x_2", "x_3", "v_3", "tau"],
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
