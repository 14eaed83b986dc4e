# generated from derive/codegen/templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "delays_1_3_3".

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.backends.casadi.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (delays_1_3_3.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, x_3, v_3, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``x_3``, ``v_3``, ``tau``
(x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n); the states in the
order of :data:`STATES`, which is ``derive.models.derivation.states``) and the one output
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
    """Derived parameters a, b, r_0 and F_r of the normalised equation.

    Equation: after (3), (7), (23).

    Inputs: p, A.  Outputs: a, b, r_0, F_r.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    # output terms: 3 intermediate terms
    u0 = 1/J_A
    u1 = 1/(k_f + k_t)
    u2 = k_t*u1
    r_a = u0*(-k_t + l*mg)
    r_b = k_t**2*u0*u1
    r_r_0 = u2
    r_F_r = F*k_f*u2
    return ca.Function(
        "derived_parameters",
        [p, A],
        [r_a, r_b, r_r_0, r_F_r],
        ["p", "A"],
        ["a", "b", "r_0", "F_r"],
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
    r_c_8 = (12*c_ab*u0*u4 - u0*u17 - u10*u18 - u11*u4 + 3*u12 + 15*u13 - u15 - u16 + 2*u2*u3 - 6*u2*u6 - u3*u5
        + 3*u3*u6)
    r_c_9 = 0
    r_c_10 = (6*c_ab**5 + 6*c_ab*u12 - 4*c_ab*u14 - u0*u19 + 4*u0*u2*u4 + 6*u0*u4*u6 - u1*u12 - u1*u13 - u10*u6
        - u16*u18 - u17*u4 - u8*u9)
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


def delay_coefficients() -> ca.Function:
    """D(i omega) = sum_n a_n(omega) z^n, z = e^{-i omega tau} (degree 3): the coefficients a_n at omega.

    Equation: analogue of (8) on the axis.
    coefficients[2 n] = Re a_n, coefficients[2 n + 1] = Im a_n; at a crossing
    z = e^{-i omega tau} is a root on the unit circle.

    Inputs: p, A, omega.  Outputs: a_0_re, a_0_im, a_1_re, a_1_im, a_2_re, a_2_im, a_3_re, a_3_im.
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
    # output terms: 0 intermediate terms
    r_a_0_re = -c_ab - omega**2
    r_a_0_im = 0
    r_a_1_re = F_r
    r_a_1_im = 0
    r_a_2_re = 0
    r_a_2_im = 0
    r_a_3_re = P
    r_a_3_im = D*omega
    return ca.Function(
        "delay_coefficients",
        [p, A, omega],
        [r_a_0_re, r_a_0_im, r_a_1_re, r_a_1_im, r_a_2_re, r_a_2_im, r_a_3_re, r_a_3_im],
        ["p", "A", "omega"],
        ["a_0_re", "a_0_im", "a_1_re", "a_1_im", "a_2_re", "a_2_im", "a_3_re", "a_3_im"],
    )


def axis_polynomials() -> ca.Function:
    """D(i omega) = R0 + y R1 + i (I0 + y I1) with x = cos(omega tau), y = sin(omega tau): the polynomials
    R0, R1, I0, I1 at (omega, x).

    Equation: analogue of (10), (11).
    At a crossing y = -R0/R1 = -I0/I1 (the phase from a root x of E1).

    Inputs: p, A, omega, x.  Outputs: R0, R1, I0, I1.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    omega = ca.SX.sym("omega")
    x = ca.SX.sym("x")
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
    u0 = 3*x
    u1 = x**3
    u2 = D*omega
    u3 = x**2
    u4 = 4*u2
    r_R0 = F_r*x - P*u0 + 4*P*u1 - c_ab - omega**2
    r_R1 = -u2 + u3*u4
    r_I0 = -u0*u2 + u1*u4
    r_I1 = -F_r - 4*P*u3 + P
    return ca.Function(
        "axis_polynomials",
        [p, A, omega, x],
        [r_R0, r_R1, r_I0, r_I1],
        ["p", "A", "omega", "x"],
        ["R0", "R1", "I0", "I1"],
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
    """D(i omega; tau) split into real and imaginary parts, with their omega- and tau-derivatives (the
    Jacobian of Newton's method on D = 0).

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
    # cos wt, sin wt, wt = omega*tau: 1 intermediate terms
    t0_0 = omega*tau
    cos_1wt = ca.cos(t0_0)
    sin_1wt = ca.sin(t0_0)
    # harmonics cos(k wt), sin(k wt): parts of (cos wt + i sin wt)^k: 2 intermediate terms
    t1_0 = cos_1wt**2
    t1_1 = sin_1wt**2
    cos_2wt = t1_0 - t1_1
    sin_2wt = 2*cos_1wt*sin_1wt
    cos_3wt = cos_1wt**3 - 3*cos_1wt*t1_1
    sin_3wt = -sin_1wt**3 + 3*sin_1wt*t1_0
    # output terms: 13 intermediate terms
    u0 = P*cos_3wt
    u1 = D*omega*sin_3wt
    u2 = 1/(k_f + k_t)
    u3 = F*k_f*k_t*u2
    u4 = cos_1wt*u3
    u5 = 1/J_A
    u6 = P*sin_3wt
    u7 = sin_1wt*u3
    u8 = 3*tau
    u9 = 3*P
    u10 = 3*D*omega
    u11 = cos_2wt*u10 - sin_2wt*u9
    u12 = -cos_2wt*u9 - sin_2wt*u10 - u3
    r_value_re = -k_t**2*u2*u5 - omega**2 + u0 + u1 + u4 - u5*(-k_t + l*mg)
    r_value_im = D*cos_3wt*omega - u6 - u7
    r_d_omega_re = 3*D*cos_3wt*omega*tau + D*sin_3wt - 2*omega - tau*u7 - u6*u8
    r_d_omega_im = D*cos_3wt - tau*u4 - u0*u8 - u1*u8
    r_d_tau_re = omega*(cos_1wt*u11 + sin_1wt*u12)
    r_d_tau_im = omega*(cos_1wt*u12 - sin_1wt*u11)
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
    """gamma and Delta of the amplitude equation, scaled time T = t/tau, by multiple scales ((24)-(32) on
    the model's equation).

    Equation: analogue of (32), (33).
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
    # cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms
    t0_0 = omega_c*tau_c
    cos_1Omega = ca.cos(t0_0)
    sin_1Omega = ca.sin(t0_0)
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 4 intermediate terms
    t1_0 = cos_1Omega**3
    t1_1 = sin_1Omega**2
    t1_2 = sin_1Omega**3
    t1_3 = cos_1Omega**2
    cos_3Omega = -3*cos_1Omega*t1_1 + t1_0
    sin_3Omega = 3*sin_1Omega*t1_3 - t1_2
    cos_5Omega = cos_1Omega**5 + 5*cos_1Omega*sin_1Omega**4 - 10*t1_0*t1_1
    sin_5Omega = 5*cos_1Omega**4*sin_1Omega + sin_1Omega**5 - 10*t1_2*t1_3
    # coefficient of R'(T_1) in the secular terms (31): 20 intermediate terms
    t2_0 = k_f**2
    t2_1 = k_t**2
    t2_2 = k_f*k_t
    t2_3 = 2*t2_2
    t2_4 = 1/(t2_0 + t2_1 + t2_3)
    t2_5 = cos_3Omega*t2_4
    t2_6 = tau_c**2
    t2_7 = P*t2_6
    t2_8 = 6*t2_2
    t2_9 = t2_0*t2_5
    t2_10 = 3*t2_7
    t2_11 = F*cos_1Omega*t2_4
    t2_12 = t2_1*t2_6
    t2_13 = sin_3Omega*t2_4
    t2_14 = D*omega_c*t2_6*t2_8
    t2_15 = t2_0*t2_13
    t2_16 = 3*D*omega_c
    t2_17 = t2_16*t2_6
    t2_18 = t2_12*t2_16
    t2_19 = D*tau_c
    rdot_re = (2*D*cos_3Omega*k_f*k_t*t2_4*tau_c + D*cos_3Omega*t2_0*t2_4*tau_c + D*cos_3Omega*t2_1*t2_4*tau_c
        - k_f*t2_11*t2_12 - k_t*t2_0*t2_11*t2_6 - t2_1*t2_10*t2_5 - t2_10*t2_9 - t2_13*t2_14 - t2_13*t2_18 - t2_15*t2_17
        - t2_5*t2_7*t2_8)
    rdot_im = (F*k_f*sin_1Omega*t2_1*t2_4*t2_6 + F*k_t*sin_1Omega*t2_0*t2_4*t2_6 + 6*P*k_f*k_t*sin_3Omega*t2_4*t2_6
        + 3*P*sin_3Omega*t2_0*t2_4*t2_6 + 3*P*sin_3Omega*t2_1*t2_4*t2_6 + 2*omega_c*tau_c - t2_1*t2_13*t2_19
        - t2_13*t2_19*t2_3 - t2_14*t2_5 - t2_15*t2_19 - t2_17*t2_9 - t2_18*t2_5)
    # coefficient of mu_1 R (the linear part): 39 intermediate terms
    t3_0 = 1/(J_A*k_f + J_A*k_t)
    t3_1 = 2*k_f
    t3_2 = l*mg*t3_0*tau_c
    t3_3 = k_f**2
    t3_4 = k_t**2
    t3_5 = 1/(k_t*t3_1 + t3_3 + t3_4)
    t3_6 = k_f**4
    t3_7 = k_t**4
    t3_8 = k_t**3
    t3_9 = 4*k_f
    t3_10 = t3_8*t3_9
    t3_11 = k_f**3
    t3_12 = 4*k_t*t3_11
    t3_13 = 6*t3_3*t3_4
    t3_14 = tau_c/(t3_10 + t3_12 + t3_13 + t3_6 + t3_7)
    t3_15 = P*t3_14
    t3_16 = cos_3Omega*t3_15
    t3_17 = t3_14*t3_6
    t3_18 = D*omega_c
    t3_19 = sin_3Omega*t3_18
    t3_20 = t3_14*t3_7
    t3_21 = F*cos_1Omega
    t3_22 = k_f*t3_20
    t3_23 = k_t*t3_17
    t3_24 = t3_14*t3_19
    t3_25 = t3_14*t3_21
    t3_26 = 3*t3_3
    t3_27 = t3_26*t3_8
    t3_28 = 3*t3_4
    t3_29 = t3_11*t3_28
    t3_30 = t3_5*tau_c
    t3_31 = P*sin_3Omega*t3_30
    t3_32 = cos_3Omega*t3_18
    t3_33 = 2*t3_30*t3_32
    t3_34 = F*sin_1Omega
    t3_35 = t3_30*t3_34
    t3_36 = sin_3Omega*t3_15
    t3_37 = t3_14*t3_32
    t3_38 = t3_14*t3_34
    mu_re = (4*D*k_f*k_t*omega_c*sin_3Omega*t3_5*tau_c + 2*D*omega_c*sin_3Omega*t3_3*t3_5*tau_c
        + 2*D*omega_c*sin_3Omega*t3_4*t3_5*tau_c + 3*F*cos_1Omega*k_f*t3_4*t3_5*tau_c
        + 3*F*cos_1Omega*k_t*t3_3*t3_5*tau_c + 6*P*cos_3Omega*k_f*k_t*t3_5*tau_c + 3*P*cos_3Omega*t3_3*t3_5*tau_c
        + 3*P*cos_3Omega*t3_4*t3_5*tau_c + 2*k_f*k_t*t3_0*tau_c - 2*k_t*t3_2 - t3_1*t3_2 - t3_10*t3_16 - t3_10*t3_24
        - t3_12*t3_16 - t3_12*t3_24 - t3_13*t3_16 - t3_13*t3_24 - t3_16*t3_6 - t3_16*t3_7 - t3_17*t3_19 - t3_19*t3_20
        - t3_21*t3_22 - t3_21*t3_23 - t3_25*t3_27 - t3_25*t3_29)
    mu_im = (-6*k_f*k_t*t3_31 - k_f*t3_28*t3_35 - k_t*t3_26*t3_35 + k_t*t3_30*t3_32*t3_9 + t3_10*t3_36 - t3_10*t3_37
        + t3_12*t3_36 - t3_12*t3_37 + t3_13*t3_36 - t3_13*t3_37 - t3_17*t3_32 - t3_20*t3_32 + t3_22*t3_34 + t3_23*t3_34
        - t3_26*t3_31 + t3_27*t3_38 - t3_28*t3_31 + t3_29*t3_38 + t3_3*t3_33 + t3_33*t3_4 + t3_36*t3_6 + t3_36*t3_7)
    # coefficient of R^2 conj(R) (the cubic form): 117 intermediate terms
    t4_0 = tau_c**2
    t4_1 = 2*J_A
    t4_2 = 1/(k_f*t4_1 + k_t*t4_1)
    t4_3 = k_f**4
    t4_4 = J_A**2
    t4_5 = alpha**2
    t4_6 = k_t**4
    t4_7 = 4*t4_5
    t4_8 = k_t**3
    t4_9 = k_f*t4_8
    t4_10 = k_f**3
    t4_11 = k_t*t4_10
    t4_12 = k_t**2
    t4_13 = k_f**2
    t4_14 = 6*t4_13
    t4_15 = t4_12*t4_14
    t4_16 = 1/(t4_11*t4_7 + t4_15*t4_5 + t4_3*t4_5 + t4_5*t4_6 + t4_7*t4_9)
    t4_17 = t4_16*t4_4
    t4_18 = t4_0*t4_17
    t4_19 = P**3*t4_18
    t4_20 = cos_3Omega*t4_19
    t4_21 = 4*t4_20
    t4_22 = t4_18*t4_3
    t4_23 = sin_3Omega*t4_22
    t4_24 = P**2
    t4_25 = D*omega_c
    t4_26 = t4_24*t4_25
    t4_27 = t4_18*t4_6
    t4_28 = sin_3Omega*t4_27
    t4_29 = F*t4_24
    t4_30 = t4_17*t4_29
    t4_31 = cos_5Omega*t4_30
    t4_32 = k_f*t4_0*t4_6
    t4_33 = k_t*t4_0*t4_3
    t4_34 = D**3*omega_c**3
    t4_35 = t4_27*t4_34
    t4_36 = F**3
    t4_37 = cos_1Omega*t4_36
    t4_38 = t4_10*t4_27
    t4_39 = t4_22*t4_8
    t4_40 = 2*t4_30
    t4_41 = cos_1Omega*t4_40
    t4_42 = F*P*t4_25
    t4_43 = sin_5Omega*t4_42
    t4_44 = 2*t4_17
    t4_45 = t4_43*t4_44
    t4_46 = D**2
    t4_47 = omega_c**2
    t4_48 = t4_46*t4_47
    t4_49 = cos_3Omega*t4_22
    t4_50 = P*t4_49
    t4_51 = P*t4_27
    t4_52 = cos_3Omega*t4_48
    t4_53 = F**2
    t4_54 = cos_1Omega*t4_53
    t4_55 = t4_13*t4_51
    t4_56 = P*t4_54
    t4_57 = t4_12*t4_22
    t4_58 = t4_18*t4_9
    t4_59 = sin_3Omega*t4_26
    t4_60 = 4*t4_59
    t4_61 = t4_11*t4_18
    t4_62 = t4_18*t4_34
    t4_63 = sin_3Omega*t4_62
    t4_64 = 4*t4_63
    t4_65 = cos_1Omega*t4_29
    t4_66 = t4_18*t4_8
    t4_67 = t4_14*t4_66
    t4_68 = t4_10*t4_12*t4_18
    t4_69 = 6*t4_68
    t4_70 = 3*t4_29
    t4_71 = cos_5Omega*t4_70
    t4_72 = t4_13*t4_66
    t4_73 = t4_10*t4_66
    t4_74 = 2*t4_73
    t4_75 = cos_3Omega*t4_53
    t4_76 = 2*t4_75
    t4_77 = 4*P
    t4_78 = t4_73*t4_77
    t4_79 = 2*t4_53
    t4_80 = t4_12*t4_79
    t4_81 = sin_1Omega*t4_53
    t4_82 = t4_25*t4_81
    t4_83 = t4_13*t4_27
    t4_84 = t4_57*t4_81
    t4_85 = t4_13*t4_28*t4_79
    t4_86 = sin_3Omega*t4_53
    t4_87 = 4*t4_25*t4_73
    t4_88 = t4_23*t4_80
    t4_89 = t4_15*t4_18
    t4_90 = F*t4_48
    t4_91 = t4_17*t4_90
    t4_92 = 2*t4_91
    t4_93 = cos_1Omega*t4_92
    t4_94 = t4_52*t4_77
    t4_95 = cos_1Omega*t4_90
    t4_96 = sin_3Omega*t4_19
    t4_97 = 4*t4_96
    t4_98 = sin_5Omega*t4_30
    t4_99 = sin_1Omega*t4_36
    t4_100 = cos_3Omega*t4_26
    t4_101 = sin_1Omega*t4_40
    t4_102 = cos_5Omega*t4_42
    t4_103 = t4_102*t4_44
    t4_104 = P*t4_48
    t4_105 = 4*t4_100
    t4_106 = cos_3Omega*t4_62
    t4_107 = 4*t4_106
    t4_108 = sin_1Omega*t4_29
    t4_109 = sin_5Omega*t4_70
    t4_110 = t4_25*t4_54
    t4_111 = sin_1Omega*t4_92
    t4_112 = sin_5Omega*t4_91
    t4_113 = sin_3Omega*t4_104
    t4_114 = 4*t4_113
    t4_115 = sin_1Omega*t4_90
    t4_116 = 3*sin_5Omega*t4_90
    cubic_re = (F*cos_5Omega*k_f*t4_0*t4_16*t4_4*t4_46*t4_47*t4_6 + F*cos_5Omega*k_t*t4_0*t4_16*t4_3*t4_4*t4_46*t4_47
        + 3*F*cos_5Omega*t4_0*t4_10*t4_12*t4_16*t4_4*t4_46*t4_47 + 3*F*cos_5Omega*t4_0*t4_13*t4_16*t4_4*t4_46*t4_47*t4_8
        - P*t4_52*t4_89 + k_f*l*mg*t4_0*t4_2 + k_t*l*mg*t4_0*t4_2 - sin_3Omega*t4_35 - t4_11*t4_21 - t4_11*t4_64
        - t4_15*t4_20 - t4_15*t4_63 - t4_20*t4_3 - t4_20*t4_6 - t4_21*t4_9 - t4_23*t4_26 - t4_23*t4_34 - t4_25*t4_84
        - t4_25*t4_85 - t4_25*t4_88 - t4_26*t4_28 - t4_31*t4_32 - t4_31*t4_33 - t4_32*t4_41 - t4_32*t4_45 - t4_32*t4_93
        - t4_33*t4_41 - t4_33*t4_45 - t4_33*t4_93 - t4_37*t4_38 - t4_37*t4_39 - t4_43*t4_67 - t4_43*t4_69 - t4_48*t4_50
        - t4_50*t4_80 - t4_51*t4_52 - t4_54*t4_55 - t4_55*t4_76 - t4_56*t4_57 - t4_56*t4_74 - t4_58*t4_60 - t4_58*t4_94
        - t4_59*t4_89 - t4_60*t4_61 - t4_61*t4_94 - t4_64*t4_9 - t4_65*t4_67 - t4_65*t4_69 - t4_67*t4_95 - t4_68*t4_71
        - t4_69*t4_95 - t4_71*t4_72 - t4_74*t4_82 - t4_75*t4_78 - t4_82*t4_83 - t4_86*t4_87)
    cubic_im = (-P*t4_74*t4_81 - P*t4_84 + P*t4_85 + P*t4_88 - cos_3Omega*t4_35 - t4_100*t4_27 - t4_100*t4_89
        + t4_101*t4_32 + t4_101*t4_33 - t4_102*t4_67 - t4_102*t4_69 - t4_103*t4_32 - t4_103*t4_33 + t4_104*t4_23
        + t4_104*t4_28 - t4_105*t4_58 - t4_105*t4_61 - t4_106*t4_15 - t4_107*t4_11 - t4_107*t4_9 + t4_108*t4_67
        + t4_108*t4_69 + t4_109*t4_68 + t4_109*t4_72 + t4_11*t4_97 + t4_110*t4_57 + t4_110*t4_74 + t4_110*t4_83
        + t4_111*t4_32 + t4_111*t4_33 - t4_112*t4_32 - t4_112*t4_33 + t4_113*t4_89 + t4_114*t4_58 + t4_114*t4_61
        + t4_115*t4_67 + t4_115*t4_69 - t4_116*t4_68 - t4_116*t4_72 + t4_15*t4_96 - t4_25*t4_49*t4_80
        - t4_25*t4_76*t4_83 - t4_26*t4_49 + t4_3*t4_96 + t4_32*t4_98 + t4_33*t4_98 - t4_34*t4_49 + t4_38*t4_99
        + t4_39*t4_99 - t4_55*t4_81 + t4_6*t4_96 - t4_75*t4_87 + t4_78*t4_86 + t4_9*t4_97)
    # denominator |R' coefficient|^2: 0 intermediate terms
    rdot_mod2 = rdot_im**2 + rdot_re**2
    # output terms: 1 intermediate terms
    u0 = 1/rdot_mod2
    r_re_gamma = u0*(-mu_im*rdot_im - mu_re*rdot_re)
    r_im_gamma = u0*(-mu_im*rdot_re + mu_re*rdot_im)
    r_re_delta = u0*(-cubic_im*rdot_im - cubic_re*rdot_re)
    r_im_delta = u0*(-cubic_im*rdot_re + cubic_re*rdot_im)
    return ca.Function(
        "hopf_coefficients",
        [p, A, omega_c, tau_c],
        [r_re_gamma, r_im_gamma, r_re_delta, r_im_delta],
        ["p", "A", "omega_c", "tau_c"],
        ["re_gamma", "im_gamma", "re_delta", "im_delta"],
    )


def hopf_coefficients_direct() -> ca.Function:
    """gamma and Delta of the amplitude equation, scaled time T = t/tau, by the direct route (implicit
    differentiation, centre-manifold projection).

    Equation: (19) and the centre-manifold projection.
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
    # cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms
    t0_0 = omega_c*tau_c
    cos_1Omega = ca.cos(t0_0)
    sin_1Omega = ca.sin(t0_0)
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms
    t1_0 = cos_1Omega**2
    t1_1 = sin_1Omega**2
    cos_2Omega = t1_0 - t1_1
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    cos_3Omega = cos_1Omega**3 - 3*cos_1Omega*t1_1
    sin_3Omega = -sin_1Omega**3 + 3*sin_1Omega*t1_0
    # dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 14 intermediate terms
    t2_0 = 3*tau_c
    t2_1 = P*t2_0
    t2_2 = D*sin_3Omega
    t2_3 = omega_c*t2_0
    t2_4 = F*k_f*k_t/(k_f + k_t)
    t2_5 = t2_4*tau_c
    t2_6 = P*omega_c
    t2_7 = 3*sin_2Omega
    t2_8 = cos_1Omega*t2_7
    t2_9 = 3*cos_2Omega
    t2_10 = sin_1Omega*t2_9
    t2_11 = omega_c**2
    t2_12 = D*t2_11
    t2_13 = omega_c*t2_4
    D_lambda_re = D*cos_3Omega - cos_1Omega*t2_5 - cos_3Omega*t2_1 - t2_2*t2_3
    D_lambda_im = -D*cos_3Omega*t2_3 + 2*omega_c + sin_1Omega*t2_5 + sin_3Omega*t2_1 - t2_2
    D_tau_re = 3*D*cos_1Omega*cos_2Omega*t2_11 - sin_1Omega*t2_12*t2_7 - sin_1Omega*t2_13 - t2_10*t2_6 - t2_6*t2_8
    D_tau_im = 3*P*omega_c*sin_1Omega*sin_2Omega - cos_1Omega*t2_13 - cos_1Omega*t2_6*t2_9 - t2_10*t2_12 - t2_12*t2_8
    # resonant cubic C(q, q, conj q), q the critical eigenfunction: 210 intermediate terms
    t3_0 = tau_c**2
    t3_1 = k_f*t3_0
    t3_2 = J_A*k_f
    t3_3 = J_A*k_t
    t3_4 = l*mg/(t3_2 + t3_3)
    t3_5 = k_t*t3_0
    t3_6 = k_t**4
    t3_7 = 2*t3_0
    t3_8 = cos_1Omega*t3_7
    t3_9 = t3_6*t3_8
    t3_10 = F**3
    t3_11 = k_f**3
    t3_12 = J_A**3
    t3_13 = k_f**4
    t3_14 = alpha**2
    t3_15 = J_A*t3_14
    t3_16 = k_t**3
    t3_17 = 4*t3_14
    t3_18 = k_f**2
    t3_19 = k_t**2
    t3_20 = t3_18*t3_19
    t3_21 = 1/(t3_11*t3_17*t3_3 + t3_13*t3_15 + 6*t3_15*t3_20 + t3_15*t3_6 + t3_16*t3_17*t3_2)
    t3_22 = t3_12*t3_21
    t3_23 = t3_11*t3_22
    t3_24 = t3_10*t3_23
    t3_25 = t3_13*t3_8
    t3_26 = t3_16*t3_22
    t3_27 = t3_10*t3_26
    t3_28 = cos_2Omega**3
    t3_29 = P**3*t3_22
    t3_30 = t3_28*t3_29
    t3_31 = sin_1Omega*t3_13
    t3_32 = sin_2Omega**3
    t3_33 = t3_29*t3_32
    t3_34 = t3_33*t3_7
    t3_35 = t3_34*t3_6
    t3_36 = sin_2Omega**2
    t3_37 = cos_2Omega*t3_36
    t3_38 = t3_29*t3_37
    t3_39 = cos_1Omega*t3_30
    t3_40 = t3_1*t3_16
    t3_41 = 8*t3_40
    t3_42 = t3_11*t3_5
    t3_43 = 8*t3_42
    t3_44 = t3_31*t3_7
    t3_45 = t3_29*t3_44
    t3_46 = cos_2Omega**2
    t3_47 = sin_2Omega*t3_46
    t3_48 = sin_1Omega*t3_6
    t3_49 = t3_48*t3_7
    t3_50 = t3_29*t3_47
    t3_51 = sin_1Omega*t3_33
    t3_52 = 8*t3_51
    t3_53 = t3_1*t3_48
    t3_54 = P**2
    t3_55 = F*t3_54
    t3_56 = cos_2Omega*t3_55
    t3_57 = sin_2Omega*t3_22
    t3_58 = 4*t3_57
    t3_59 = t3_56*t3_58
    t3_60 = t3_31*t3_5
    t3_61 = cos_1Omega*t3_1
    t3_62 = t3_6*t3_61
    t3_63 = D*omega_c
    t3_64 = cos_2Omega*t3_63
    t3_65 = F*P
    t3_66 = t3_64*t3_65
    t3_67 = t3_57*t3_66
    t3_68 = 8*t3_67
    t3_69 = cos_1Omega*t3_13
    t3_70 = t3_5*t3_69
    t3_71 = t3_22*t3_32
    t3_72 = t3_25*t3_71
    t3_73 = t3_54*t3_63
    t3_74 = t3_71*t3_73
    t3_75 = t3_22*t3_44
    t3_76 = t3_28*t3_73
    t3_77 = t3_22*t3_49
    t3_78 = t3_46*t3_62
    t3_79 = t3_22*t3_55
    t3_80 = 6*t3_79
    t3_81 = t3_46*t3_80
    t3_82 = 2*t3_36*t3_79
    t3_83 = cos_1Omega*cos_2Omega
    t3_84 = 6*t3_0
    t3_85 = t3_6*t3_84
    t3_86 = F**2
    t3_87 = P*t3_86
    t3_88 = t3_22*t3_87
    t3_89 = t3_18*t3_88
    t3_90 = t3_16*t3_86
    t3_91 = 12*t3_0
    t3_92 = t3_23*t3_91
    t3_93 = P*t3_92
    t3_94 = t3_19*t3_69
    t3_95 = cos_2Omega*t3_84
    t3_96 = t3_88*t3_95
    t3_97 = P*t3_49
    t3_98 = t3_57*t3_86
    t3_99 = t3_18*t3_98
    t3_100 = sin_1Omega*sin_2Omega
    t3_101 = t3_100*t3_90
    t3_102 = t3_0*t3_23
    t3_103 = 4*P
    t3_104 = t3_102*t3_103
    t3_105 = sin_2Omega*t3_19
    t3_106 = cos_1Omega*t3_38
    t3_107 = sin_1Omega*t3_50
    t3_108 = t3_103*t3_22
    t3_109 = F*t3_63
    t3_110 = t3_109*t3_46
    t3_111 = t3_108*t3_110
    t3_112 = t3_109*t3_36
    t3_113 = t3_108*t3_112
    t3_114 = D**3
    t3_115 = omega_c**3
    t3_116 = t3_114*t3_115
    t3_117 = t3_116*t3_71
    t3_118 = t3_116*t3_28
    t3_119 = t3_118*t3_22
    t3_120 = t3_20*t3_91
    t3_121 = t3_63*t3_99
    t3_122 = sin_2Omega*t3_90
    t3_123 = cos_1Omega*t3_23
    t3_124 = t3_63*t3_91
    t3_125 = t3_123*t3_124
    t3_126 = t3_63*t3_84*t3_98
    t3_127 = t3_64*t3_86
    t3_128 = cos_2Omega*t3_90
    t3_129 = sin_1Omega*t3_63
    t3_130 = t3_22*t3_25
    t3_131 = t3_47*t3_73
    t3_132 = t3_22*t3_9
    t3_133 = 8*t3_26
    t3_134 = t3_133*t3_61
    t3_135 = t3_32*t3_73
    t3_136 = 8*t3_5
    t3_137 = t3_123*t3_136
    t3_138 = t3_37*t3_73
    t3_139 = t3_1*t3_133
    t3_140 = sin_1Omega*t3_139
    t3_141 = t3_136*t3_23
    t3_142 = sin_1Omega*t3_141
    t3_143 = t3_18*t3_26
    t3_144 = t3_143*t3_91
    t3_145 = t3_100*t3_56
    t3_146 = t3_19*t3_92
    t3_147 = 24*t3_0*t3_143
    t3_148 = t3_63*t3_65*t3_83
    t3_149 = D**2
    t3_150 = omega_c**2
    t3_151 = t3_149*t3_150
    t3_152 = P*t3_151
    t3_153 = t3_152*t3_28
    t3_154 = t3_44*t3_71
    t3_155 = t3_151*t3_97
    t3_156 = t3_116*t3_47
    t3_157 = t3_116*t3_32
    t3_158 = t3_136*t3_157
    t3_159 = t3_116*t3_37
    t3_160 = sin_1Omega*t3_118
    t3_161 = cos_1Omega*t3_55
    t3_162 = t3_143*t3_161
    t3_163 = 18*t3_46
    t3_164 = t3_0*t3_163
    t3_165 = t3_102*t3_19
    t3_166 = t3_161*t3_165
    t3_167 = t3_143*t3_36
    t3_168 = t3_167*t3_84
    t3_169 = 6*t3_36
    t3_170 = t3_129*t3_65
    t3_171 = sin_1Omega*t3_93
    t3_172 = t3_171*t3_19
    t3_173 = F*t3_151
    t3_174 = cos_2Omega*t3_173
    t3_175 = t3_174*t3_58
    t3_176 = cos_1Omega*t3_120
    t3_177 = sin_1Omega*t3_120
    t3_178 = t3_177*t3_22
    t3_179 = t3_173*t3_22
    t3_180 = 2*t3_179
    t3_181 = t3_180*t3_46
    t3_182 = t3_169*t3_179
    t3_183 = t3_152*t3_37
    t3_184 = t3_47*t3_75
    t3_185 = t3_155*t3_22
    t3_186 = t3_152*t3_32
    t3_187 = t3_176*t3_22
    t3_188 = t3_100*t3_174
    t3_189 = t3_152*t3_47
    t3_190 = cos_1Omega*t3_173
    t3_191 = t3_190*t3_46
    t3_192 = t3_143*t3_84
    t3_193 = 6*t3_165
    t3_194 = 18*t3_190
    t3_195 = t3_0*t3_167
    t3_196 = t3_165*t3_36
    t3_197 = t3_152*t3_71
    t3_198 = cos_1Omega*t3_33
    t3_199 = sin_1Omega*t3_30
    t3_200 = P*t3_19
    t3_201 = t3_19*t3_31
    t3_202 = cos_1Omega*t3_50
    t3_203 = sin_1Omega*t3_38
    t3_204 = t3_100*t3_66
    t3_205 = sin_1Omega*t3_55
    t3_206 = t3_165*t3_205
    t3_207 = sin_1Omega*t3_173
    t3_208 = t3_207*t3_46
    t3_209 = 18*t3_207
    cubic_re = (cos_1Omega*t3_121*t3_85 - sin_1Omega*t3_35 + sin_2Omega*t3_147*t3_148 - t3_1*t3_4 - t3_101*t3_104
        + 24*t3_102*t3_105*t3_148 + 4*t3_102*t3_128*t3_129 - t3_105*t3_75*t3_87 + t3_106*t3_120 + t3_106*t3_41
        + t3_106*t3_43 - t3_107*t3_120 - t3_107*t3_41 - t3_107*t3_43 + t3_110*t3_172 + t3_111*t3_53 + t3_111*t3_60
        - t3_112*t3_172 - t3_113*t3_53 - t3_113*t3_60 + t3_116*t3_72 + t3_117*t3_176 + t3_117*t3_9 + t3_118*t3_75
        + t3_119*t3_177 + t3_119*t3_49 + t3_120*t3_39 - t3_120*t3_51 + t3_122*t3_125 + t3_123*t3_158 + t3_126*t3_94
        + t3_127*t3_18*t3_77 + t3_127*t3_19*t3_75 + t3_130*t3_131 + t3_130*t3_153 + t3_130*t3_156 + t3_130*t3_183
        + t3_131*t3_132 + t3_131*t3_134 + t3_131*t3_137 + t3_131*t3_187 + t3_132*t3_153 + t3_132*t3_156 + t3_132*t3_183
        + t3_134*t3_135 + t3_134*t3_153 + t3_134*t3_156 + t3_134*t3_157 + t3_134*t3_183 + t3_135*t3_137 + t3_137*t3_153
        + t3_137*t3_156 + t3_137*t3_183 + t3_138*t3_140 + t3_138*t3_142 + t3_138*t3_178 + t3_138*t3_75 + t3_138*t3_77
        + t3_139*t3_160 + t3_140*t3_159 - t3_140*t3_186 - t3_140*t3_189 + t3_140*t3_76 + t3_141*t3_160 + t3_142*t3_159
        - t3_142*t3_186 - t3_142*t3_189 + t3_142*t3_76 - t3_144*t3_145 + t3_144*t3_170*t3_46 + t3_144*t3_188
        - t3_145*t3_146 + t3_146*t3_188 - t3_152*t3_154 - t3_152*t3_184 + t3_153*t3_187 - t3_155*t3_71 + t3_156*t3_187
        + t3_159*t3_178 + t3_159*t3_75 + t3_159*t3_77 + t3_161*t3_168 + t3_162*t3_164 + t3_163*t3_166 + t3_166*t3_169
        - t3_167*t3_170*t3_91 + t3_175*t3_53 + t3_175*t3_60 + t3_176*t3_74 - t3_177*t3_197 - t3_178*t3_189
        + t3_178*t3_76 + t3_180*t3_78 + t3_181*t3_70 + t3_182*t3_62 + t3_182*t3_70 + t3_183*t3_187 - t3_185*t3_47
        + t3_191*t3_192 + t3_191*t3_193 + t3_194*t3_195 + t3_194*t3_196 + t3_24*t3_9 + t3_25*t3_27 + t3_25*t3_30
        + t3_25*t3_38 + t3_30*t3_9 - t3_31*t3_34 + t3_38*t3_9 + t3_39*t3_41 + t3_39*t3_43 - t3_4*t3_5 - t3_40*t3_52
        - t3_42*t3_52 - t3_45*t3_47 - t3_49*t3_50 - t3_53*t3_59 - t3_59*t3_60 + t3_62*t3_68 + t3_62*t3_82 + t3_68*t3_70
        + t3_70*t3_81 + t3_70*t3_82 + t3_72*t3_73 + t3_74*t3_9 + t3_75*t3_76 + t3_76*t3_77 + t3_78*t3_80
        + t3_83*t3_85*t3_89 + t3_83*t3_90*t3_93 + t3_94*t3_96 - t3_97*t3_99)
    cubic_im = (4*D*F*P*cos_1Omega*k_f*omega_c*t3_0*t3_12*t3_21*t3_46*t3_6
        + 4*D*F*P*cos_1Omega*k_t*omega_c*t3_0*t3_12*t3_13*t3_21*t3_46
        + 12*D*F*P*cos_1Omega*omega_c*t3_0*t3_11*t3_12*t3_19*t3_21*t3_46
        + 12*D*F*P*cos_1Omega*omega_c*t3_0*t3_12*t3_16*t3_18*t3_21*t3_46
        + 8*D*cos_1Omega*cos_2Omega*k_f*omega_c*t3_0*t3_12*t3_16*t3_21*t3_36*t3_54
        + 8*D*cos_1Omega*cos_2Omega*k_t*omega_c*t3_0*t3_11*t3_12*t3_21*t3_36*t3_54
        + 4*D*cos_1Omega*cos_2Omega*omega_c*t3_0*t3_11*t3_12*t3_16*t3_21*t3_86
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t3_0*t3_12*t3_13*t3_19*t3_21*t3_86
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t3_0*t3_12*t3_13*t3_21*t3_36*t3_54
        + 12*D*cos_1Omega*cos_2Omega*omega_c*t3_0*t3_12*t3_18*t3_19*t3_21*t3_36*t3_54
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t3_0*t3_12*t3_18*t3_21*t3_6*t3_86
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t3_0*t3_12*t3_21*t3_36*t3_54*t3_6
        + 8*D*cos_1Omega*k_f*omega_c*t3_0*t3_12*t3_16*t3_21*t3_28*t3_54
        + 8*D*cos_1Omega*k_t*omega_c*t3_0*t3_11*t3_12*t3_21*t3_28*t3_54
        + 2*D*cos_1Omega*omega_c*t3_0*t3_12*t3_13*t3_21*t3_28*t3_54
        + 12*D*cos_1Omega*omega_c*t3_0*t3_12*t3_18*t3_19*t3_21*t3_28*t3_54
        + 2*D*cos_1Omega*omega_c*t3_0*t3_12*t3_21*t3_28*t3_54*t3_6
        + 4*F*cos_1Omega*cos_2Omega*k_f*sin_2Omega*t3_0*t3_12*t3_149*t3_150*t3_21*t3_6
        + 4*F*cos_1Omega*cos_2Omega*k_t*sin_2Omega*t3_0*t3_12*t3_13*t3_149*t3_150*t3_21
        + 12*F*cos_1Omega*cos_2Omega*sin_2Omega*t3_0*t3_11*t3_12*t3_149*t3_150*t3_19*t3_21
        + 12*F*cos_1Omega*cos_2Omega*sin_2Omega*t3_0*t3_12*t3_149*t3_150*t3_16*t3_18*t3_21 - F*t3_125*t3_200*t3_36
        - P*t3_9*t3_99 + 8*cos_1Omega*cos_2Omega*k_f*t3_0*t3_114*t3_115*t3_12*t3_16*t3_21*t3_36
        + 8*cos_1Omega*cos_2Omega*k_t*t3_0*t3_11*t3_114*t3_115*t3_12*t3_21*t3_36
        + 2*cos_1Omega*cos_2Omega*t3_0*t3_114*t3_115*t3_12*t3_13*t3_21*t3_36
        + 12*cos_1Omega*cos_2Omega*t3_0*t3_114*t3_115*t3_12*t3_18*t3_19*t3_21*t3_36
        + 2*cos_1Omega*cos_2Omega*t3_0*t3_114*t3_115*t3_12*t3_21*t3_36*t3_6
        + 8*cos_1Omega*k_f*t3_0*t3_114*t3_115*t3_12*t3_16*t3_21*t3_28
        + 8*cos_1Omega*k_t*t3_0*t3_11*t3_114*t3_115*t3_12*t3_21*t3_28
        + 2*cos_1Omega*t3_0*t3_114*t3_115*t3_12*t3_13*t3_21*t3_28
        + 12*cos_1Omega*t3_0*t3_114*t3_115*t3_12*t3_18*t3_19*t3_21*t3_28
        + 2*cos_1Omega*t3_0*t3_114*t3_115*t3_12*t3_21*t3_28*t3_6 - cos_1Omega*t3_104*t3_122
        - cos_1Omega*t3_124*t3_167*t3_65 - cos_1Omega*t3_35 - cos_2Omega*sin_2Omega*t3_162*t3_91
        - cos_2Omega*t3_105*t3_161*t3_92 - sin_1Omega*t3_158*t3_23 - t3_101*t3_63*t3_92 - t3_113*t3_62 - t3_113*t3_70
        - t3_117*t3_177 - t3_117*t3_44 - t3_117*t3_49 - t3_120*t3_198 - t3_120*t3_199 - t3_121*t3_48*t3_84
        - t3_126*t3_201 - t3_128*t3_171 - t3_130*t3_189 - t3_131*t3_140 - t3_131*t3_142 - t3_131*t3_178 - t3_131*t3_77
        - t3_132*t3_189 - t3_134*t3_186 - t3_134*t3_189 - t3_135*t3_140 - t3_135*t3_142 - t3_136*t3_31*t3_67
        - t3_137*t3_186 - t3_137*t3_189 - t3_140*t3_153 - t3_140*t3_156 - t3_140*t3_157 - t3_140*t3_183 - t3_142*t3_153
        - t3_142*t3_156 - t3_142*t3_183 - t3_143*t3_164*t3_205 - t3_147*t3_204 - t3_152*t3_72 - t3_153*t3_178
        - t3_153*t3_75 - t3_154*t3_73 - t3_156*t3_178 - t3_156*t3_75 - t3_156*t3_77 - t3_163*t3_206 - 24*t3_165*t3_204
        - t3_168*t3_205 - t3_169*t3_206 - t3_176*t3_197 - t3_176*t3_50 - t3_177*t3_38 - t3_177*t3_74 - t3_178*t3_183
        - t3_181*t3_53 - t3_181*t3_60 - t3_182*t3_53 - t3_182*t3_60 - t3_183*t3_75 - t3_184*t3_73 - t3_185*t3_28
        - t3_185*t3_37 - t3_187*t3_189 - t3_192*t3_208 - t3_193*t3_208 - t3_195*t3_209 - t3_196*t3_209 - t3_197*t3_9
        - t3_198*t3_41 - t3_198*t3_43 - t3_199*t3_41 - t3_199*t3_43 - t3_200*t3_25*t3_98 - t3_201*t3_96 - t3_202*t3_41
        - t3_202*t3_43 - t3_203*t3_41 - t3_203*t3_43 - t3_24*t3_49 - t3_25*t3_50 - t3_27*t3_44 - t3_30*t3_44
        - t3_30*t3_49 - t3_34*t3_69 - t3_37*t3_45 - t3_38*t3_49 - t3_48*t3_89*t3_95 - t3_49*t3_74 - t3_50*t3_9
        - t3_53*t3_68 - t3_53*t3_81 - t3_53*t3_82 - t3_59*t3_62 - t3_59*t3_70 - t3_60*t3_81 - t3_60*t3_82)
    # projection denominator 2 chi'(i Omega): 25 intermediate terms
    t4_0 = J_A*k_f
    t4_1 = J_A*k_t
    t4_2 = 1/(t4_0 + t4_1)
    t4_3 = cos_3Omega*t4_2
    t4_4 = t4_0*t4_3
    t4_5 = tau_c**2
    t4_6 = 6*t4_5
    t4_7 = P*t4_6
    t4_8 = t4_1*t4_3
    t4_9 = t4_0*t4_2
    t4_10 = omega_c*t4_9
    t4_11 = D*t4_6
    t4_12 = sin_3Omega*t4_11
    t4_13 = t4_1*t4_2
    t4_14 = omega_c*t4_13
    t4_15 = 2*F*k_t*t4_5
    t4_16 = t4_15*t4_4
    t4_17 = sin_3Omega*t4_15*t4_9
    t4_18 = 2*D*sin_3Omega*tau_c
    t4_19 = sin_3Omega*t4_7
    t4_20 = cos_3Omega**2
    t4_21 = 4*tau_c
    t4_22 = t4_10*t4_21
    t4_23 = t4_14*t4_21
    t4_24 = sin_3Omega**2
    denominator_re = (2*D*J_A*cos_3Omega*k_f*t4_2*tau_c + 2*D*J_A*cos_3Omega*k_t*t4_2*tau_c - cos_2Omega*t4_16
        - sin_2Omega*t4_17 - t4_10*t4_12 - t4_12*t4_14 - t4_4*t4_7 - t4_7*t4_8)
    denominator_im = (-D*omega_c*t4_4*t4_6 + cos_2Omega*t4_17 - omega_c*t4_11*t4_8 - sin_2Omega*t4_16 - t4_13*t4_18
        + t4_13*t4_19 - t4_18*t4_9 + t4_19*t4_9 + t4_20*t4_22 + t4_20*t4_23 + t4_22*t4_24 + t4_23*t4_24)
    # moduli |dD/dlambda|^2 and |2 chi'(i Omega)|^2: 0 intermediate terms
    D_lambda_mod2 = D_lambda_im**2 + D_lambda_re**2
    denominator_mod2 = denominator_im**2 + denominator_re**2
    # output terms: 2 intermediate terms
    u0 = tau_c/D_lambda_mod2
    u1 = 1/denominator_mod2
    r_re_gamma = u0*(-D_lambda_im*D_tau_im - D_lambda_re*D_tau_re)
    r_im_gamma = omega_c + u0*(D_lambda_im*D_tau_re - D_lambda_re*D_tau_im)
    r_re_delta = u1*(cubic_im*denominator_im + cubic_re*denominator_re)
    r_im_delta = u1*(cubic_im*denominator_re - cubic_re*denominator_im)
    return ca.Function(
        "hopf_coefficients_direct",
        [p, A, omega_c, tau_c],
        [r_re_gamma, r_im_gamma, r_re_delta, r_im_delta],
        ["p", "A", "omega_c", "tau_c"],
        ["re_gamma", "im_gamma", "re_delta", "im_delta"],
    )


def steady_amplitude() -> ca.Function:
    """Steady amplitude (36) of the bifurcating periodic solution.

    Equation: (36).
    rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta) (rad).

    Inputs: Re_gamma, Re_Delta, tau, tau_c.  Outputs: rho.
    """
    Re_gamma = ca.SX.sym("Re_gamma")
    Re_Delta = ca.SX.sym("Re_Delta")
    tau = ca.SX.sym("tau")
    tau_c = ca.SX.sym("tau_c")
    # output terms: 0 intermediate terms
    r_rho = 2*ca.sqrt(-Re_gamma*(tau - tau_c)/Re_Delta)
    return ca.Function(
        "steady_amplitude",
        [Re_gamma, Re_Delta, tau, tau_c],
        [r_rho],
        ["Re_gamma", "Re_Delta", "tau", "tau_c"],
        ["rho"],
    )


def control_torque() -> ca.Function:
    """Delayed control torque Q of the model (saturated: tanh).

    Equation: analogue of (5).
    The delayed signals in, Q out: the control law of a sampled controller.

    Inputs: p, A, M_f_1, phi_3, dphi_3.  Outputs: Q.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    M_f_1 = ca.SX.sym("M_f_1")
    phi_3 = ca.SX.sym("phi_3")
    dphi_3 = ca.SX.sym("dphi_3")
    J_A = p[3]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 0 intermediate terms
    r_Q = alpha*ca.tanh(J_A*(D*dphi_3 + F*M_f_1 + P*phi_3)/alpha)
    return ca.Function(
        "control_torque",
        [p, A, M_f_1, phi_3, dphi_3],
        [r_Q],
        ["p", "A", "M_f_1", "phi_3", "dphi_3"],
        ["Q"],
    )


def foot_moment() -> ca.Function:
    """Foot spring moment M_f = k_f r_0 phi of (4), the foot-pressure signal.

    Equation: (4).

    Inputs: p, A, varphi.  Outputs: M_f.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    varphi = ca.SX.sym("varphi")
    k_t = p[0]
    k_f = p[4]
    # output terms: 0 intermediate terms
    r_M_f = k_f*k_t*varphi/(k_f + k_t)
    return ca.Function(
        "foot_moment",
        [p, A, varphi],
        [r_M_f],
        ["p", "A", "varphi"],
        ["M_f"],
    )


def plant_acceleration() -> ca.Function:
    """phi'' of the pendulum (3) for a given active torque Q (the plant alone).

    Equation: (3).
    For a sampled controller that computes Q itself.

    Inputs: p, A, varphi, Q.  Outputs: phi_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    varphi = ca.SX.sym("varphi")
    Q = ca.SX.sym("Q")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    # output terms: 1 intermediate terms
    u0 = ca.sin(varphi)
    r_phi_ddot = (-Q*k_f - Q*k_t - k_f*k_t*varphi + k_f*l*mg*u0 + k_t*l*mg*u0)/(J_A*(k_f + k_t))
    return ca.Function(
        "plant_acceleration",
        [p, A, varphi, Q],
        [r_phi_ddot],
        ["p", "A", "varphi", "Q"],
        ["phi_ddot"],
    )


def rhs() -> ca.Function:
    """Right-hand side phi'' of the full nonlinear model in original time t.

    Equation: analogue of (3) with (4), (5).
    For simulation: current and delayed states in, phi'' out.

    Inputs: p, A, phi_0, phi_1, phi_3, dphi_3.  Outputs: phi_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    phi_0 = ca.SX.sym("phi_0")
    phi_1 = ca.SX.sym("phi_1")
    phi_3 = ca.SX.sym("phi_3")
    dphi_3 = ca.SX.sym("dphi_3")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 4 intermediate terms
    u0 = 1/(k_f + k_t)
    u1 = k_f*k_t
    u2 = ca.sin(phi_0)
    u3 = alpha*ca.tanh(J_A*(D*dphi_3 + F*phi_1*u0*u1 + P*phi_3)/alpha)
    r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A
    return ca.Function(
        "rhs",
        [p, A, phi_0, phi_1, phi_3, dphi_3],
        [r_phi_ddot],
        ["p", "A", "phi_0", "phi_1", "phi_3", "dphi_3"],
        ["phi_ddot"],
    )


def rhs_jacobian() -> ca.Function:
    """phi'' and its Jacobian in the current and delayed states.

    Equation: analogue of (3) with (4), (5).
    The value and its exact partial derivatives (SymPy).

    Inputs: p, A, phi_0, phi_1, phi_3, dphi_3.  Outputs: phi_ddot, d_phi_0, d_phi_1, d_phi_3, d_dphi_3.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    phi_0 = ca.SX.sym("phi_0")
    phi_1 = ca.SX.sym("phi_1")
    phi_3 = ca.SX.sym("phi_3")
    dphi_3 = ca.SX.sym("dphi_3")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 12 intermediate terms
    u0 = k_f*k_t
    u1 = ca.sin(phi_0)
    u2 = 1/(k_f + k_t)
    u3 = F*u2
    u4 = ca.tanh(J_A*(D*dphi_3 + P*phi_3 + phi_1*u0*u3)/alpha)
    u5 = alpha*u4
    u6 = u2/J_A
    u7 = l*mg*ca.cos(phi_0)
    u8 = J_A*(1 - u4**2)
    u9 = u3*u8
    u10 = P*u8
    u11 = D*u8
    r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0)
    r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0)
    r_d_phi_1 = u6*(-k_f**2*k_t*u9 - k_f*k_t**2*u9)
    r_d_phi_3 = u6*(-k_f*u10 - k_t*u10)
    r_d_dphi_3 = u6*(-k_f*u11 - k_t*u11)
    return ca.Function(
        "rhs_jacobian",
        [p, A, phi_0, phi_1, phi_3, dphi_3],
        [r_phi_ddot, r_d_phi_0, r_d_phi_1, r_d_phi_3, r_d_dphi_3],
        ["p", "A", "phi_0", "phi_1", "phi_3", "dphi_3"],
        ["phi_ddot", "d_phi_0", "d_phi_1", "d_phi_3", "d_dphi_3"],
    )


def scaled_rhs() -> ca.Function:
    """Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time T = t/tau.

    Equation: analogue of (22).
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


def scaled_rhs_jacobian() -> ca.Function:
    """d^2phi/dT^2 in scaled time and its Jacobian in the states and tau.

    Equation: analogue of (22).
    The value and its exact partial derivatives (SymPy).

    Inputs: p, A, x_0, x_1, x_3, v_3, tau.  Outputs: x_ddot, d_x_0, d_x_1, d_x_3, d_v_3, d_tau.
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
    # output terms: 26 intermediate terms
    u0 = k_f*k_t
    u1 = l*mg
    u2 = u1*ca.sin(x_0)
    u3 = k_f + k_t
    u4 = F*u0*x_1
    u5 = P*u3*x_3
    u6 = D*u3*v_3 + tau*u4 + tau*u5
    u7 = 1/u3
    u8 = 1/alpha
    u9 = J_A/tau
    u10 = u7*u8*u9
    u11 = ca.tanh(u10*u6)
    u12 = alpha*u11
    u13 = k_f*u12 - k_f*u2 + k_t*u12 - k_t*u2 + u0*x_0
    u14 = 1/J_A
    u15 = tau**2
    u16 = u14*u15*u7
    u17 = u1*ca.cos(x_0)
    u18 = 1 - u11**2
    u19 = k_f*u18
    u20 = J_A*u7
    u21 = F*u20
    u22 = k_t*u18
    u23 = J_A*P
    u24 = D*u9
    u25 = alpha*(u10*(u4 + u5) - u20*u6*u8/u15)
    r_x_ddot = -u13*u16
    r_d_x_0 = -u16*(k_f*k_t - k_f*u17 - k_t*u17)
    r_d_x_1 = -u16*(k_f**2*u21*u22 + k_t**2*u19*u21)
    r_d_x_3 = -u16*(u19*u23 + u22*u23)
    r_d_v_3 = -u16*(u19*u24 + u22*u24)
    r_d_tau = -2*tau*u13*u14*u7 - u16*(u19*u25 + u22*u25)
    return ca.Function(
        "scaled_rhs_jacobian",
        [p, A, x_0, x_1, x_3, v_3, tau],
        [r_x_ddot, r_d_x_0, r_d_x_1, r_d_x_3, r_d_v_3, r_d_tau],
        ["p", "A", "x_0", "x_1", "x_3", "v_3", "tau"],
        ["x_ddot", "d_x_0", "d_x_1", "d_x_3", "d_v_3", "d_tau"],
    )


#: every builder by name
BUILDERS = {
    "derived_parameters": derived_parameters,
    "frequency_coefficients": frequency_coefficients,
    "elimination_coefficients": elimination_coefficients,
    "delay_coefficients": delay_coefficients,
    "axis_polynomials": axis_polynomials,
    "characteristic_function": characteristic_function,
    "characteristic_on_axis": characteristic_on_axis,
    "root_sensitivity": root_sensitivity,
    "zero_delay_polynomial": zero_delay_polynomial,
    "static_boundary": static_boundary,
    "d_subdivision": d_subdivision,
    "hopf_coefficients": hopf_coefficients,
    "hopf_coefficients_direct": hopf_coefficients_direct,
    "steady_amplitude": steady_amplitude,
    "control_torque": control_torque,
    "foot_moment": foot_moment,
    "plant_acceleration": plant_acceleration,
    "rhs": rhs,
    "rhs_jacobian": rhs_jacobian,
    "scaled_rhs": scaled_rhs,
    "scaled_rhs_jacobian": scaled_rhs_jacobian,
}
