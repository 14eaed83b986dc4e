# generated from templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "paper_acceleration" (the paper's model plus acceleration feedback A phi''(t - 2 tau), A = K_a / J_A).

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.codegen.casadi_backend.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (paper_acceleration.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, x_2, v_2, w_2, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``x_2``, ``v_2``, ``w_2``, ``tau``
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
    "w_2",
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
    # output terms: 13 intermediate terms
    u0 = A**2
    u1 = 4*c_ab
    u2 = 4*A
    u3 = P*u2
    u4 = D**2
    u5 = 2*u0
    u6 = 1/(A**4 - u5 + 1)
    u7 = F_r**2
    u8 = P**2
    u9 = 2*u8
    u10 = c_ab**2
    u11 = 2*u7
    u12 = P*u11
    r_c_0 = 1
    r_c_1 = 0
    r_c_2 = (-u1 - u3 + 2*u4)/(u0 - 1)
    r_c_3 = 0
    r_c_4 = u6*(8*A*P*c_ab + 2*A*u7 + D**4 - u0*u7 + 6*u0*u8 - u1*u4 - u10*u5 + 6*u10 - u3*u4 - u7 - u9)
    r_c_5 = 0
    r_c_6 = u6*(4*A*P*u10 + 2*A*P*u7 + 2*A*c_ab*u7 - P**3*u2 + 4*c_ab**3 - c_ab*u11 - u1*u8 - 2*u10*u4 - u12 - u4*u7 + 2*u4*u8)
    r_c_7 = 0
    r_c_8 = u6*(P**4 + c_ab**4 - c_ab*u12 - u10*u7 - u10*u9 - u7*u8)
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
    # output terms: 10 intermediate terms
    u0 = P**2
    u1 = omega**2
    u2 = omega**4
    u3 = A**2*u2
    u4 = D**2*u1
    u5 = F_r*P
    u6 = F_r*u1
    u7 = A*u6
    u8 = 2*P
    u9 = 2*A
    r_e_0 = 8*A*P*u1 - 4*u0 - 4*u3 - 4*u4
    r_e_1 = -4*u5 + 4*u7
    r_e_2 = -4*A*P*u1 - F_r**2 - c_ab*u1*u9 + c_ab*u8 + 2*u0 + u1*u8 - u2*u9 + 2*u3 + 2*u4
    r_e_3 = F_r*c_ab + u5 + u6 - u7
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
    # output terms: 41 intermediate terms
    u0 = lambda_re**2
    u1 = lambda_im**2
    u2 = 1/J_A
    u3 = lambda_im*tau
    u4 = 2*u3
    u5 = ca.cos(u4)
    u6 = lambda_re*tau
    u7 = ca.exp(-2*u6)
    u8 = u5*u7
    u9 = P*u8
    u10 = 1/(k_f + k_t)
    u11 = ca.cos(u3)
    u12 = ca.exp(-u6)
    u13 = F*k_f*k_t*u10
    u14 = u12*u13
    u15 = u11*u14
    u16 = u7*ca.sin(u4)
    u17 = lambda_im*u16
    u18 = lambda_re*u8 + u17
    u19 = D*u18
    u20 = 2*lambda_re
    u21 = u0 - u1
    u22 = u17*u20 + u21*u8
    u23 = A*u22
    u24 = P*u16
    u25 = ca.sin(u3)
    u26 = u14*u25
    u27 = lambda_im*u8
    u28 = -lambda_re*u16 + u27
    u29 = D*u28
    u30 = -u16*u21 + u20*u27
    u31 = A*u30
    u32 = 2*tau
    u33 = 2*lambda_im
    u34 = 2*A
    u35 = 2*P
    u36 = lambda_im*u12
    u37 = lambda_re*u12
    u38 = 2*D
    u39 = lambda_im*u21 + u0*u33
    u40 = lambda_re*u21 - u1*u20
    r_value_re = -k_t**2*u10*u2 + u0 - u1 + u15 + u19 - u2*(-k_t + l*mg) + u23 + u9
    r_value_im = lambda_im*u20 - u24 - u26 + u29 + u31
    r_d_lambda_re = 2*A*u18 + D*u5*u7 + 2*lambda_re - tau*u15 - u19*u32 - u23*u32 - u32*u9
    r_d_lambda_im = -D*u16 + tau*u26 + u24*u32 + u28*u34 - u29*u32 - u31*u32 + u33
    r_d_tau_re = -u13*(u11*u37 + u25*u36) - u18*u35 - u22*u38 - u34*(u16*u39 + u40*u8)
    r_d_tau_im = -u13*(u11*u36 - u25*u37) - u28*u35 - u30*u38 - u34*(-u16*u40 + u39*u8)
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
    # output terms: 22 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = 2*u1
    u3 = ca.cos(u2)
    u4 = ca.sin(u2)
    u5 = A*u0
    u6 = u3*u5
    u7 = 1/J_A
    u8 = 1/(k_f + k_t)
    u9 = ca.cos(u1)
    u10 = P*u4
    u11 = D*u3
    u12 = F*k_f*k_t*u8
    u13 = u12*ca.sin(u1)
    u14 = 2*omega
    u15 = A*u14
    u16 = 2*tau
    u17 = P*u3
    u18 = D*u4
    u19 = u12*u9
    u20 = omega**3
    u21 = 2*u0
    r_value_re = D*omega*u4 + F*k_f*k_t*u8*u9 + P*u3 - k_t**2*u7*u8 - u0 - u6 - u7*(-k_t + l*mg)
    r_value_im = omega*u11 - u10 - u13 + u4*u5
    r_d_omega_re = 2*A*tau*u0*u4 + 2*D*omega*tau*u3 + D*u4 - tau*u13 - u10*u16 - u14 - u15*u3
    r_d_omega_im = -tau*u19 + u11 + u15*u4 - u16*u17 + u16*u6 - u18*u2
    r_d_tau_re = 2*A*u20*u4 - omega*u13 - u10*u14 + u11*u21
    r_d_tau_im = 2*A*u20*u3 - omega*u19 - u14*u17 - u18*u21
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
    # output terms: 24 intermediate terms
    u0 = 2*D
    u1 = 4*A*lambda_im
    u2 = lambda_im*tau
    u3 = lambda_re*tau
    u4 = F*k_f*k_t*ca.exp(u3)/(k_f + k_t)
    u5 = u4*ca.sin(u2)
    u6 = -lambda_im*u0 - lambda_re*u1 - u5
    u7 = 2*A
    u8 = 2*u2
    u9 = 2*u3
    u10 = 2*ca.exp(u9)
    u11 = u10*ca.cos(u8)
    u12 = u10*ca.sin(u8)
    u13 = D*u8 - lambda_im*u11 - lambda_im*u7 - lambda_re*u12 + tau*u5 + u1*u3
    u14 = 2*P
    u15 = u7*(-lambda_im**2 + lambda_re**2)
    u16 = u4*ca.cos(u2)
    u17 = D*u9 - D + lambda_im*u12 - lambda_re*u11 - lambda_re*u7 + tau*u14 + tau*u15 + tau*u16
    u18 = 1/(u13**2 + u17**2)
    u19 = lambda_re*u18
    u20 = lambda_im*u18
    u21 = -u13*u19 + u17*u20
    u22 = -lambda_re*u0 - u14 - u15 - u16
    u23 = u13*u20 + u17*u19
    r_re_dlambda_dtau = -u21*u6 + u22*u23
    r_im_dlambda_dtau = u21*u22 + u23*u6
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
    r_c_2 = A + 1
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
    u1 = 1/J_A
    u2 = u1*(-k_t + l*mg)
    u3 = omega*tau
    u4 = ca.sin(u3)
    u5 = 2*u4**2
    u6 = 1/(k_f + k_t)
    u7 = k_t**2*u1*u6
    u8 = F*k_f*k_t*u6
    u9 = ca.sin(2*u3)
    r_P_boundary = A*u0 - u0*u5 + u0 - u2*u5 + u2 - u5*u7 + u7 - u8*ca.cos(u3)
    r_D_boundary = (u0*u9 + u2*u9 - u4*u8 + u7*u9)/omega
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
    # output terms: 355 intermediate terms
    u0 = J_A*k_f
    u1 = k_t**2
    u2 = tau_c**3
    u3 = u1*u2
    u4 = u0*u3
    u5 = omega_c*tau_c
    u6 = ca.sin(u5)
    u7 = k_f**2
    u8 = tau_c**2
    u9 = J_A*u8
    u10 = u7*u9
    u11 = u1*u9
    u12 = 2*k_t
    u13 = u12*u8
    u14 = u0*u13
    u15 = u10*u6 + u11*u6 + u14*u6
    u16 = ca.cos(u5)
    u17 = u10*u16 + u11*u16 + u14*u16
    u18 = 1/(u15**2 + u17**2)
    u19 = F*u18
    u20 = 4*u15*u19
    u21 = J_A*k_t
    u22 = u2*u7
    u23 = u21*u22
    u24 = P*k_t
    u25 = 2*u5
    u26 = ca.sin(u25)
    u27 = u10*u26 + u11*u26 + u14*u26
    u28 = ca.cos(u25)
    u29 = u28*u7
    u30 = u0*u28
    u31 = u11*u28 + u13*u30 + u29*u9
    u32 = 1/(u27**2 + u31**2)
    u33 = u0*u32
    u34 = u27*u33
    u35 = 8*u2
    u36 = J_A*u32
    u37 = u27*u36
    u38 = 4*P*u37
    u39 = 6*u0
    u40 = D*omega_c
    u41 = k_t*u40
    u42 = u2*u32*u39*u41
    u43 = u31*u36
    u44 = D*u43
    u45 = u22*u44
    u46 = 3*omega_c
    u47 = u3*u44
    u48 = 4*u2
    u49 = u34*u48
    u50 = omega_c**2
    u51 = A*u50
    u52 = k_t*u51
    u53 = A*u37
    u54 = 2*u50
    u55 = u53*u54
    u56 = J_A**2
    u57 = tau_c**5*u56
    u58 = 2*u57
    u59 = k_t**4
    u60 = k_f*u59
    u61 = u58*u60
    u62 = k_f**4
    u63 = tau_c**4
    u64 = u56*u63
    u65 = u62*u64
    u66 = u59*u64
    u67 = k_t**3
    u68 = k_f*u67
    u69 = 4*u64
    u70 = u6*u69
    u71 = k_f**3
    u72 = k_t*u71
    u73 = 6*u64
    u74 = u1*u7
    u75 = u73*u74
    u76 = u6*u65 + u6*u66 + u6*u75 + u68*u70 + u70*u72
    u77 = u16*u69
    u78 = u16*u65 + u16*u66 + u16*u75 + u68*u77 + u72*u77
    u79 = F/(u76**2 + u78**2)
    u80 = u76*u79
    u81 = u12*u62
    u82 = u57*u80
    u83 = u67*u7
    u84 = 6*u82
    u85 = u1*u71
    u86 = P*u62
    u87 = u26*u69
    u88 = u26*u65 + u26*u66 + u26*u75 + u68*u87 + u72*u87
    u89 = u28*u62
    u90 = u28*u69
    u91 = u1*u29
    u92 = u28*u66 + u64*u89 + u68*u90 + u72*u90 + u73*u91
    u93 = 1/(u88**2 + u92**2)
    u94 = u58*u93
    u95 = u88*u94
    u96 = P*u59
    u97 = u92*u94
    u98 = u62*u97
    u99 = u40*u59
    u100 = P*u68
    u101 = u57*u93
    u102 = u101*u88
    u103 = 8*u102
    u104 = P*u72
    u105 = u101*u92
    u106 = 8*u105
    u107 = u106*u40
    u108 = u62*u95
    u109 = u51*u59
    u110 = 12*P
    u111 = u110*u74
    u112 = u103*u51
    u113 = 12*u74
    u114 = u113*u40
    u115 = u113*u51
    u116 = -u100*u103 - u102*u111 + u102*u115 - u103*u104 + u105*u114 + u107*u68 + u107*u72 + u108*u51 + u109*u95 + u112*u68 + u112*u72 + u20*u23 + u20*u4 + u22*u38 - u22*u55 + u24*u34*u35 + u3*u38 - u3*u55 - u31*u42 + u40*u98 - u45*u46 - u46*u47 - u49*u52 - u61*u80 - u81*u82 - u83*u84 - u84*u85 - u86*u95 - u95*u96 + u97*u99
    u117 = u17*u19
    u118 = u1*u63
    u119 = u63*u7
    u120 = u31*u33
    u121 = D*u120
    u122 = u12*u2
    u123 = u120*u24
    u124 = 4*u63
    u125 = P*u43
    u126 = 2*u119
    u127 = 2*u118
    u128 = k_t*omega_c
    u129 = D*u34
    u130 = u124*u128
    u131 = 2*omega_c*u53
    u132 = D*u37
    u133 = omega_c*u132
    u134 = u124*u52
    u135 = u126*u50
    u136 = A*u43
    u137 = u127*u50
    u138 = A*u128*u49 - u0*u117*u118 - u117*u119*u21 + u120*u134 + u121*u122 - u123*u124 - u125*u126 - u125*u127 - u126*u133 - u127*u133 - u129*u130 + u131*u22 + u131*u3 + u135*u136 + u136*u137 + u45 + u47
    u139 = u132*u22
    u140 = u132*u3
    u141 = omega_c*u44
    u142 = 4*A*J_A*k_f*k_t*omega_c*u2*u31*u32 + 2*A*J_A*omega_c*u1*u2*u31*u32 + 2*A*J_A*omega_c*u2*u31*u32*u7 + F*J_A*k_f*u1*u15*u18*u63 + F*J_A*k_t*u15*u18*u63*u7 + 4*J_A*P*k_f*k_t*u27*u32*u63 + 2*J_A*P*u1*u27*u32*u63 + 2*J_A*P*u27*u32*u63*u7 + 2*omega_c*tau_c - u121*u130 - u122*u129 - u126*u141 - u127*u141 - u134*u34 - u135*u53 - u137*u53 - u139 - u140
    u143 = 1/(u138**2 + u142**2)
    u144 = u142*u143
    u145 = 1/(u0 + u21)
    u146 = k_f*tau_c*u145
    u147 = l*mg
    u148 = 4*u117
    u149 = 4*u125
    u150 = u136*u54
    u151 = u78*u79
    u152 = u151*u57
    u153 = 6*u152
    u154 = u103*u40
    u155 = u106*u51
    u156 = tau_c*u12*u145*u147 + u100*u106 + u102*u114 + u104*u106 + u105*u111 - u105*u115 + u108*u40 - u109*u97 - u12*u146 + u120*u48*u52 - u123*u35 - u139*u46 - u140*u46 + 2*u146*u147 - u148*u23 - u148*u4 - u149*u22 - u149*u3 + u150*u22 + u150*u3 + u151*u61 + u152*u81 + u153*u83 + u153*u85 + u154*u68 + u154*u72 - u155*u68 - u155*u72 - u27*u42 - u51*u98 + u86*u97 + u95*u99 + u96*u97
    u157 = u138*u143
    u158 = J_A**3*tau_c**8
    u159 = 6*u158
    u160 = u159*u59
    u161 = F**2
    u162 = 6*u62
    u163 = alpha**2*tau_c**6
    u164 = J_A*u163
    u165 = u162*u164
    u166 = 6*u164
    u167 = u166*u59
    u168 = 24*u163
    u169 = u168*u67
    u170 = u0*u169
    u171 = u168*u21*u71
    u172 = 36*u164
    u173 = u172*u74
    u174 = u161/(u165 + u167 + u170 + u171 + u173)
    u175 = u174*u7
    u176 = u160*u175
    u177 = u158*u67*u71
    u178 = u174*u177
    u179 = 12*u178
    u180 = u158*u162
    u181 = u1*u174*u180
    u182 = 12*u158
    u183 = u182*u60
    u184 = u165*u6 + u167*u6 + u170*u6 + u171*u6 + u173*u6
    u185 = u16*u165 + u16*u167 + u16*u170 + u16*u171 + u16*u173
    u186 = 1/(u184**2 + u185**2)
    u187 = P**2
    u188 = F*u187
    u189 = u186*u188
    u190 = u184*u189
    u191 = u187*u62
    u192 = k_t*u182
    u193 = u191*u192
    u194 = F*u186
    u195 = u184*u194
    u196 = u160*u71
    u197 = F**3*u186
    u198 = u184*u197
    u199 = u180*u67
    u200 = u158*u83
    u201 = 36*u200
    u202 = u158*u85
    u203 = 36*u202
    u204 = k_f*u96
    u205 = u204*u51
    u206 = 24*u158
    u207 = u195*u206
    u208 = u52*u86
    u209 = omega_c**4
    u210 = A**2
    u211 = u209*u210
    u212 = u195*u211
    u213 = u192*u62
    u214 = D**2
    u215 = u214*u50
    u216 = u195*u215
    u217 = P*u51
    u218 = 72*u217
    u219 = u195*u218
    u220 = u165*u26 + u167*u26 + u170*u26 + u171*u26 + u173*u26
    u221 = u166*u89 + u167*u28 + u169*u30 + u171*u28 + u172*u91
    u222 = 1/(u220**2 + u221**2)
    u223 = P**3*u222
    u224 = u220*u223
    u225 = u158*u224
    u226 = 24*u225
    u227 = u180*u222
    u228 = u221*u227
    u229 = u187*u40
    u230 = u160*u222
    u231 = u221*u230
    u232 = k_f*u160
    u233 = 3*u5
    u234 = ca.sin(u233)
    u235 = u165*u234 + u167*u234 + u170*u234 + u171*u234 + u173*u234
    u236 = ca.cos(u233)
    u237 = u165*u236 + u167*u236 + u170*u236 + u171*u236 + u173*u236
    u238 = 1/(u235**2 + u237**2)
    u239 = u188*u238
    u240 = u235*u239
    u241 = k_t*u180
    u242 = F*u238
    u243 = u237*u242
    u244 = u182*u243
    u245 = u204*u40
    u246 = u41*u86
    u247 = A**3*omega_c**6
    u248 = u220*u227
    u249 = u230*u247
    u250 = omega_c**3
    u251 = D**3*u250
    u252 = u230*u251
    u253 = 36*u74
    u254 = u221*u222
    u255 = u158*u254
    u256 = 12*u255
    u257 = u256*u86
    u258 = A*D*u250
    u259 = u258*u96
    u260 = u255*u68
    u261 = 24*u260
    u262 = u255*u72
    u263 = 24*u262
    u264 = A*u209
    u265 = u214*u264
    u266 = u220*u230
    u267 = u191*u51
    u268 = u220*u222
    u269 = u158*u268
    u270 = 18*u269
    u271 = u109*u187
    u272 = D*omega_c**5*u210
    u273 = u211*u270
    u274 = 24*u247
    u275 = u269*u68
    u276 = u269*u72
    u277 = P*u50
    u278 = u214*u277
    u279 = u159*u96
    u280 = u215*u279
    u281 = 24*u251
    u282 = u281*u68
    u283 = 18*u200
    u284 = 18*u202
    u285 = u161*u7
    u286 = u285*u96
    u287 = u182*u268
    u288 = 24*u161*u177
    u289 = P*u288
    u290 = u1*u161
    u291 = u287*u86
    u292 = u243*u258
    u293 = u100*u255
    u294 = 48*u258
    u295 = u104*u255
    u296 = u235*u242
    u297 = u182*u296
    u298 = P*u40
    u299 = u243*u298
    u300 = 24*u265
    u301 = u187*u51
    u302 = 72*u301
    u303 = u211*u296
    u304 = 72*u211
    u305 = u269*u304
    u306 = u285*u99
    u307 = u288*u40
    u308 = u290*u62
    u309 = u308*u40
    u310 = u253*u255
    u311 = u215*u296
    u312 = 24*u215
    u313 = u269*u312
    u314 = u253*u269
    u315 = P*u255
    u316 = 72*u258*u74
    u317 = u201*u296
    u318 = u203*u296
    u319 = u109*u285
    u320 = u288*u51
    u321 = u308*u51
    u322 = 108*u74
    u323 = u211*u322
    u324 = P*u269
    u325 = -u100*u305 - u100*u313 - u104*u305 - u104*u313 - u160*u224 - u176*u40 - u179*u40 - u180*u224 - u181*u40 - u183*u190 - u183*u212 - u183*u216 - u183*u292 - u190*u201 - u190*u203 - u193*u195 - u196*u198 - u198*u199 + u200*u219 - u201*u212 - u201*u216 - u201*u292 + u201*u299 + u202*u219 - u203*u212 - u203*u216 - u203*u292 + u203*u299 + u205*u207 + u205*u297 + u207*u208 + u208*u297 - u212*u213 - u213*u216 - u213*u292 + u217*u317 + u217*u318 + u220*u249 + u221*u252 - u225*u253 - u226*u68 - u226*u72 + u228*u229 + u228*u251 + u228*u272 + u229*u231 + u229*u261 + u229*u263 + u229*u310 + u231*u272 - u232*u240 - u232*u303 + u232*u311 - u240*u241 - u240*u283 - u240*u284 - u241*u303 + u241*u311 + u244*u245 + u244*u246 + u247*u248 + u247*u314 + u248*u265 - u248*u278 + u251*u310 + u254*u307 + u255*u282 - u256*u259 + u256*u306 + u256*u309 - u257*u258 + u261*u272 + u262*u281 + u263*u272 + u265*u266 + u265*u314 + u267*u270 - u268*u280 - u268*u289 + u268*u320 + u269*u301*u322 + u270*u271 + u272*u310 - u273*u86 - u273*u96 + u274*u275 + u274*u276 + u275*u300 + u275*u302 + u276*u300 + u276*u302 - u278*u314 - u283*u303 + u283*u311 - u284*u303 + u284*u311 - u286*u287 + u287*u319 + u287*u321 - u290*u291 - u293*u294 - u294*u295 - u315*u316 - u323*u324
    u326 = 3*u147*u8/(6*u21 + u39)
    u327 = u185*u189
    u328 = u185*u194
    u329 = u185*u197
    u330 = 36*u327
    u331 = u206*u328
    u332 = u183*u328
    u333 = u211*u328
    u334 = u215*u328
    u335 = u218*u328
    u336 = u221*u223
    u337 = u158*u336
    u338 = 24*u337
    u339 = u237*u239
    u340 = 24*u275
    u341 = 24*u276
    u342 = u214*u228
    u343 = 18*u255
    u344 = u211*u343
    u345 = u247*u255
    u346 = 24*u345
    u347 = 18*u339
    u348 = u258*u296
    u349 = u269*u294
    u350 = u255*u301
    u351 = u211*u243
    u352 = u215*u243
    u353 = u217*u243
    u354 = P*u181 - k_f*u326 - k_t*u326 - u100*u349 - u104*u349 + u110*u178 + u160*u336 + u175*u279 - u176*u51 - u179*u51 + u180*u336 - u181*u51 + u183*u327 - u183*u348 + u193*u328 + u196*u329 + u199*u329 + u200*u330 - u200*u335 + u200*u347 + u201*u333 + u201*u334 - u201*u348 - u201*u353 + u202*u330 - u202*u335 + u202*u347 + u203*u333 + u203*u334 - u203*u348 - u203*u353 - u205*u244 - u205*u331 - u208*u244 - u208*u331 + u211*u332 + u213*u333 + u213*u334 - u213*u348 + u215*u332 + u220*u252 - u221*u249 - u228*u247 + u229*u248 + u229*u266 + u229*u314 + u229*u340 + u229*u341 - u231*u265 + u232*u339 + u232*u351 - u232*u352 + u241*u339 + u241*u351 - u241*u352 + u245*u297 + u246*u297 + u248*u251 + u248*u272 + u251*u314 + u253*u337 - u253*u345 + u254*u280 + u254*u289 - u254*u320 + u256*u286 - u256*u319 - u256*u321 + u257*u290 - u258*u291 - u259*u287 - u260*u300 - u262*u300 - u262*u302 - u264*u342 - u265*u310 + u266*u272 - u267*u343 + u268*u307 + u269*u282 - u271*u343 + u272*u314 + u272*u340 + u272*u341 + u276*u281 + u277*u342 + u278*u310 + u283*u351 - u283*u352 + u284*u351 - u284*u352 + u287*u306 + u287*u309 + u293*u304 + u293*u312 + u295*u304 + u295*u312 + u298*u317 + u298*u318 + u315*u323 - u316*u324 - u322*u350 + u338*u68 + u338*u72 + u344*u86 + u344*u96 - u346*u68 - u346*u72 - 72*u350*u68
    r_re_gamma = u116*u144 + u156*u157
    r_im_gamma = u116*u157 - u144*u156
    r_re_delta = u144*u325 + u157*u354
    r_im_delta = -u144*u354 + u157*u325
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
    u0 = 2*omega_c
    u1 = omega_c*tau_c
    u2 = ca.sin(u1)
    u3 = k_f + k_t
    u4 = 1/u3
    u5 = F*k_f*k_t
    u6 = u4*u5
    u7 = -D*u0 - u2*u6
    u8 = 2*u1
    u9 = ca.cos(u8)
    u10 = -A*u0 + 2*D*omega_c*tau_c + F*k_f*k_t*tau_c*u2*u4 - u0*u9
    u11 = 2*P
    u12 = omega_c**2
    u13 = A*u12
    u14 = ca.sin(u8)
    u15 = ca.cos(u1)
    u16 = u15*u6
    u17 = -D + tau_c*u11 - 2*tau_c*u13 + tau_c*u16 + u0*u14
    u18 = 1/(u10**2 + u17**2)
    u19 = u17*u18
    u20 = 2*A*u12 - u11 - u16
    u21 = P*u3
    u22 = D*omega_c
    u23 = u15*u3
    u24 = u2*u3
    u25 = u13*u24 - u2*u21 + u22*u23
    u26 = u25**2
    u27 = -u13*u23 + u15*u21 + u22*u24 + u5
    u28 = 2*u27
    u29 = -u27
    u30 = -u26 + u27**2
    u31 = -u26*u28 + u29*u30
    u32 = u25*u28*u29 + u25*u30
    u33 = 2*J_A**3/(alpha**2*u3**3)
    u34 = u33*(u15*u32 - u2*u31)
    u35 = k_f*u34 + k_t*u34
    u36 = tau_c**2
    u37 = J_A*u3
    u38 = D*u37
    u39 = J_A*u36*u5
    u40 = u2*u39
    u41 = u12*u36
    u42 = u14*u37
    u43 = u41*u42
    u44 = l*mg
    u45 = k_f*u44 + k_t*u44
    u46 = u36*(k_f*k_t - u45)
    u47 = u14*u46
    u48 = omega_c*u36*u38 + u40 - u43 + u47
    u49 = u15*u39
    u50 = u37*u9
    u51 = u41*u50
    u52 = u46*u9
    u53 = u37*(P*u36 - u13*u36) + u49 - u51 + u52
    u54 = 1/J_A
    u55 = u4*u54
    u56 = 4*u55
    u57 = tau_c*u38 - u42*u8 + u49 - 2*u51 + 2*u52
    u58 = A*u37*u8 + u40 - 2*u43 + 2*u47 + u50*u8
    u59 = 2*u4*u54*(u14*u58 + u57*u9) - u56*(u14*u48 + u53*u9)
    u60 = 2*u4*u54*(-u14*u57 + u58*u9) - u56*(-u14*u53 + u48*u9)
    u61 = 1/(u59**2 + u60**2)
    u62 = u60*u61
    u63 = u33*(u15*u31 + u2*u32)
    u64 = k_f*u63 + k_t*u63 + u45
    u65 = u59*u61
    u66 = u36*u55
    r_re_gamma = u1*(u10*u18*u20 - u19*u7)
    r_im_gamma = omega_c + u1*(u10*u18*u7 + u19*u20)
    r_re_delta = -u66*(u35*u62 + u64*u65)
    r_im_delta = -u66*(u35*u65 - u62*u64)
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

    Inputs: p, A, x_0, x_1, x_2, v_2, w_2, tau.  Outputs: x_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    x_0 = ca.SX.sym("x_0")
    x_1 = ca.SX.sym("x_1")
    x_2 = ca.SX.sym("x_2")
    v_2 = ca.SX.sym("v_2")
    w_2 = ca.SX.sym("w_2")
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
    u0 = tau**2
    u1 = k_f + k_t
    u2 = 1/u1
    u3 = k_f*k_t
    u4 = l*mg*ca.sin(x_0)
    u5 = alpha*ca.tanh(J_A*u2*(A*u1*w_2 + D*tau*u1*v_2 + F*u0*u3*x_1 + P*u0*u1*x_2)/(alpha*u0))
    r_x_ddot = -u0*u2*(-k_f*u4 + k_f*u5 - k_t*u4 + k_t*u5 + u3*x_0)/J_A
    return ca.Function(
        "scaled_rhs",
        [p, A, x_0, x_1, x_2, v_2, w_2, tau],
        [r_x_ddot],
        ["p", "A", "x_0", "x_1", "x_2", "v_2", "w_2", "tau"],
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
