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
    # |E| = e^{-Re lambda tau}: 0 intermediate terms
    E_mod = ca.exp(-lambda_re*tau)
    # E = e^{-lambda tau} = E_re + i E_im: 1 intermediate terms
    t1_0 = lambda_im*tau
    E_re = E_mod*ca.cos(t1_0)
    E_im = -E_mod*ca.sin(t1_0)
    # output terms: 26 intermediate terms
    u0 = 3*D
    u1 = lambda_im*u0
    u2 = 1/(k_f + k_t)
    u3 = E_im**2
    u4 = E_re**2
    u5 = -u3 + u4
    u6 = 1/(4*u3*u4 + u5**2)
    u7 = 2*E_im*E_re*F*k_f*k_t*u2*u6 - u1
    u8 = 2*E_im
    u9 = F*k_f*k_t*u2*u6
    u10 = -2*E_re*u3 + E_re*u5
    u11 = E_im*u5 + u4*u8
    u12 = 2/(u10**2 + u11**2)
    u13 = lambda_im*u12
    u14 = lambda_re*u12
    u15 = -E_re*tau*u8*u9 + tau*u1 - u10*u13 + u11*u14
    u16 = 3*P
    u17 = lambda_re*u0
    u18 = u5*u9
    u19 = -D + tau*u16 + tau*u17 + tau*u18 - u10*u14 - u11*u13
    u20 = 1/(u15**2 + u19**2)
    u21 = lambda_re*u20
    u22 = lambda_im*u20
    u23 = -u15*u21 + u19*u22
    u24 = -u16 - u17 - u18
    u25 = u15*u22 + u19*u21
    r_re_dlambda_dtau = -u23*u7 + u24*u25
    r_im_dlambda_dtau = u23*u24 + u25*u7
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
    # k_sum = k_f + k_t: 0 intermediate terms
    k_sum = k_f + k_t
    # cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms
    t1_0 = omega_c*tau_c
    cos_1Omega = ca.cos(t1_0)
    sin_1Omega = ca.sin(t1_0)
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms
    t2_0 = cos_1Omega**2
    t2_1 = sin_1Omega**2
    cos_2Omega = t2_0 - t2_1
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    cos_3Omega = cos_1Omega**3 - 3*cos_1Omega*t2_1
    sin_3Omega = -sin_1Omega**3 + 3*sin_1Omega*t2_0
    # coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms
    t3_0 = tau_c**2
    t3_1 = 3*t3_0
    t3_2 = F*t3_0
    t3_3 = D*omega_c*t3_1
    t3_4 = 1/k_sum
    t3_5 = k_t**2
    rdot_re = (D*cos_3Omega*tau_c + F*cos_1Omega*t3_0*t3_4*t3_5 - P*cos_3Omega*t3_1 - cos_1Omega*k_t*t3_2
        - sin_3Omega*t3_3)
    rdot_im = (-D*sin_3Omega*tau_c + F*k_t*sin_1Omega*t3_0 + 3*P*sin_3Omega*t3_0 - cos_3Omega*t3_3 + 2*omega_c*tau_c
        - sin_1Omega*t3_2*t3_4*t3_5)
    # coefficient of mu_1 R (the linear part): 8 intermediate terms
    t4_0 = 2*tau_c
    t4_1 = P*t4_0
    t4_2 = D*omega_c*tau_c
    t4_3 = F*t4_0
    t4_4 = k_t*t4_3
    t4_5 = t4_0/J_A
    t4_6 = k_t**2/k_sum
    t4_7 = t4_3*t4_6
    mu_re = cos_1Omega*t4_4 - cos_1Omega*t4_7 + cos_3Omega*t4_1 + k_t*t4_5 - l*mg*t4_5 + sin_3Omega*t4_2 - t4_5*t4_6
    mu_im = cos_3Omega*t4_2 - sin_1Omega*t4_4 + sin_1Omega*t4_7 - sin_3Omega*t4_1
    # R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 10 intermediate terms
    t5_0 = tau_c**2
    t5_1 = D*omega_c
    t5_2 = -P*sin_2Omega + cos_2Omega*t5_1
    t5_3 = -t5_2
    t5_4 = F*k_t*(k_sum - k_t)/k_sum + P*cos_2Omega + sin_2Omega*t5_1
    t5_5 = 2*t5_2*t5_4
    t5_6 = -t5_2**2 + t5_4**2
    t5_7 = cos_1Omega*t5_5 - sin_1Omega*t5_6
    t5_8 = cos_1Omega*t5_6 + sin_1Omega*t5_5
    t5_9 = J_A**2*t5_0
    cubic_g_re = (1/2)*l*mg*t5_0/J_A
    cubic_g_im = 0
    cubic_s_re = -t5_9*(-t5_3*t5_7 + t5_4*t5_8)
    cubic_s_im = -t5_9*(t5_3*t5_8 + t5_4*t5_7)
    # coefficient of R^2 conj(R) (the cubic form): geometric + saturation / alpha^2: 1 intermediate terms
    t6_0 = alpha**(-2)
    cubic_re = cubic_g_re + cubic_s_re*t6_0
    cubic_im = cubic_g_im + cubic_s_im*t6_0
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
    # k_sum = k_f + k_t: 0 intermediate terms
    k_sum = k_f + k_t
    # cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms
    t1_0 = omega_c*tau_c
    cos_1Omega = ca.cos(t1_0)
    sin_1Omega = ca.sin(t1_0)
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms
    t2_0 = cos_1Omega**2
    t2_1 = sin_1Omega**2
    cos_2Omega = t2_0 - t2_1
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    cos_3Omega = cos_1Omega**3 - 3*cos_1Omega*t2_1
    sin_3Omega = -sin_1Omega**3 + 3*sin_1Omega*t2_0
    # dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 14 intermediate terms
    t3_0 = 3*tau_c
    t3_1 = F*k_t
    t3_2 = D*sin_3Omega
    t3_3 = omega_c*t3_0
    t3_4 = 1/k_sum
    t3_5 = k_t**2
    t3_6 = omega_c*t3_1
    t3_7 = P*omega_c
    t3_8 = 3*sin_2Omega
    t3_9 = cos_1Omega*t3_8
    t3_10 = 3*cos_2Omega
    t3_11 = sin_1Omega*t3_10
    t3_12 = omega_c**2
    t3_13 = D*t3_12
    D_lambda_re = D*cos_3Omega + F*cos_1Omega*t3_4*t3_5*tau_c - P*cos_3Omega*t3_0 - cos_1Omega*t3_1*tau_c - t3_2*t3_3
    D_lambda_im = (-D*cos_3Omega*t3_3 + F*k_t*sin_1Omega*tau_c - F*sin_1Omega*t3_4*t3_5*tau_c + 3*P*sin_3Omega*tau_c
        + 2*omega_c - t3_2)
    D_tau_re = (3*D*cos_1Omega*cos_2Omega*t3_12 + F*omega_c*sin_1Omega*t3_4*t3_5 - sin_1Omega*t3_13*t3_8
        - sin_1Omega*t3_6 - t3_11*t3_7 - t3_7*t3_9)
    D_tau_im = (F*cos_1Omega*omega_c*t3_4*t3_5 + 3*P*omega_c*sin_1Omega*sin_2Omega - cos_1Omega*t3_10*t3_7
        - cos_1Omega*t3_6 - t3_11*t3_13 - t3_13*t3_9)
    # resonant cubic C(q, q, conj q), q the critical eigenfunction: 100 intermediate terms
    t4_0 = tau_c**2
    t4_1 = F**3
    t4_2 = cos_1Omega*t4_1
    t4_3 = k_t**3
    t4_4 = J_A**2
    t4_5 = alpha**(-2)
    t4_6 = t4_0*t4_4*t4_5
    t4_7 = 2*t4_6
    t4_8 = t4_3*t4_7
    t4_9 = cos_2Omega**3
    t4_10 = P**3*t4_7
    t4_11 = t4_10*t4_9
    t4_12 = sin_2Omega**3
    t4_13 = t4_10*t4_12
    t4_14 = cos_1Omega*t4_10
    t4_15 = sin_2Omega**2
    t4_16 = cos_2Omega*t4_15
    t4_17 = sin_1Omega*t4_10
    t4_18 = cos_2Omega**2
    t4_19 = sin_2Omega*t4_18
    t4_20 = 4*t4_6
    t4_21 = sin_1Omega*t4_20
    t4_22 = P**2
    t4_23 = F*t4_22
    t4_24 = k_t*t4_23
    t4_25 = cos_2Omega*sin_2Omega
    t4_26 = t4_24*t4_25
    t4_27 = D*omega_c
    t4_28 = F*t4_27
    t4_29 = k_t*t4_28
    t4_30 = 8*t4_25
    t4_31 = t4_29*t4_30
    t4_32 = cos_1Omega*t4_6
    t4_33 = P*t4_32
    t4_34 = t4_12*t4_7
    t4_35 = cos_1Omega*t4_34
    t4_36 = t4_22*t4_27
    t4_37 = t4_7*t4_9
    t4_38 = sin_1Omega*t4_36
    t4_39 = 6*t4_6
    t4_40 = cos_1Omega*t4_39
    t4_41 = t4_18*t4_24
    t4_42 = cos_1Omega*t4_7
    t4_43 = t4_15*t4_24
    t4_44 = k_t**2
    t4_45 = t4_40*t4_44
    t4_46 = F**2
    t4_47 = cos_2Omega*t4_46
    t4_48 = P*t4_47
    t4_49 = t4_44*t4_7
    t4_50 = P*sin_1Omega
    t4_51 = sin_2Omega*t4_46
    t4_52 = t4_50*t4_51
    t4_53 = t4_20*t4_50
    t4_54 = t4_15*t4_29
    t4_55 = D**3
    t4_56 = omega_c**3
    t4_57 = t4_55*t4_56
    t4_58 = sin_1Omega*t4_57
    t4_59 = k_t**6
    t4_60 = k_sum**(-3)
    t4_61 = t4_2*t4_39
    t4_62 = k_sum**(-2)
    t4_63 = k_t**5*t4_62
    t4_64 = k_t**4
    t4_65 = 1/k_sum
    t4_66 = t4_27*t4_51
    t4_67 = t4_27*t4_47
    t4_68 = t4_19*t4_42
    t4_69 = t4_16*t4_7
    t4_70 = D**2
    t4_71 = omega_c**2
    t4_72 = t4_70*t4_71
    t4_73 = P*t4_72
    t4_74 = t4_50*t4_72
    t4_75 = t4_58*t4_7
    t4_76 = F*t4_72
    t4_77 = k_t*t4_76
    t4_78 = t4_21*t4_25
    t4_79 = t4_18*t4_77
    t4_80 = t4_15*t4_77
    t4_81 = t4_19*t4_7
    t4_82 = t4_62*t4_64
    t4_83 = t4_40*t4_82
    t4_84 = t4_3*t4_65
    t4_85 = t4_32*t4_84
    t4_86 = 12*t4_85
    t4_87 = sin_1Omega*t4_7
    t4_88 = t4_23*t4_65
    t4_89 = t4_28*t4_44*t4_65
    t4_90 = cos_1Omega*t4_49
    t4_91 = t4_53*t4_89
    t4_92 = t4_65*t4_76
    t4_93 = t4_44*t4_92
    t4_94 = sin_1Omega*t4_1
    t4_95 = 4*t4_32
    t4_96 = sin_1Omega*t4_39
    t4_97 = P*t4_51
    t4_98 = t4_39*t4_47*t4_50
    t4_99 = P*t4_95
    cubic_re = (cos_1Omega*t4_11 + cos_1Omega*t4_37*t4_73 - sin_1Omega*t4_13 + sin_1Omega*t4_49*t4_67 + t4_14*t4_16
        - t4_15*t4_45*t4_92 - t4_15*t4_88*t4_90 + t4_15*t4_91 + t4_16*t4_42*t4_73 + t4_16*t4_75 - t4_17*t4_19
        + t4_18*t4_29*t4_53 - t4_18*t4_45*t4_88 - t4_18*t4_90*t4_92 - t4_18*t4_91 + t4_19*t4_42*t4_57
        - t4_2*t4_59*t4_60*t4_7 + t4_2*t4_8 + t4_20*t4_52*t4_84 - t4_21*t4_26 - t4_21*t4_67*t4_84 - t4_30*t4_33*t4_89
        + t4_31*t4_33 - t4_34*t4_74 + t4_35*t4_36 + t4_35*t4_57 + t4_36*t4_68 + t4_37*t4_38 + t4_37*t4_58 + t4_38*t4_69
        + t4_40*t4_41 + t4_40*t4_80 + t4_42*t4_43 + t4_42*t4_79 + t4_44*t4_78*t4_88 + t4_45*t4_48 + t4_45*t4_66
        + t4_48*t4_83 - t4_48*t4_86 - t4_49*t4_52 - t4_52*t4_7*t4_82 - t4_53*t4_54 + t4_61*t4_63 - t4_61*t4_64*t4_65
        + t4_66*t4_83 - t4_66*t4_86 + t4_67*t4_82*t4_87 - t4_74*t4_81 + t4_77*t4_78 - t4_78*t4_93 - l*mg*t4_0/J_A)
    cubic_im = (4*D*F*P*cos_1Omega*k_t*omega_c*t4_0*t4_18*t4_4*t4_5
        + 4*D*F*P*cos_1Omega*omega_c*t4_0*t4_15*t4_4*t4_44*t4_5*t4_65
        + 8*D*F*P*cos_2Omega*omega_c*sin_1Omega*sin_2Omega*t4_0*t4_4*t4_44*t4_5*t4_65
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_15*t4_22*t4_4*t4_5
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_4*t4_44*t4_46*t4_5
        + 2*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_4*t4_46*t4_5*t4_62*t4_64
        + 2*D*cos_1Omega*omega_c*t4_0*t4_22*t4_4*t4_5*t4_9
        + 12*D*omega_c*sin_1Omega*sin_2Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 4*F*cos_1Omega*cos_2Omega*k_t*sin_2Omega*t4_0*t4_4*t4_5*t4_70*t4_71
        + 4*F*cos_1Omega*cos_2Omega*sin_2Omega*t4_0*t4_22*t4_4*t4_44*t4_5*t4_65
        + 2*F*sin_1Omega*t4_0*t4_15*t4_22*t4_4*t4_44*t4_5*t4_65
        + 6*F*sin_1Omega*t4_0*t4_15*t4_4*t4_44*t4_5*t4_65*t4_70*t4_71
        + 6*F*sin_1Omega*t4_0*t4_18*t4_22*t4_4*t4_44*t4_5*t4_65
        + 2*F*sin_1Omega*t4_0*t4_18*t4_4*t4_44*t4_5*t4_65*t4_70*t4_71
        + 4*P*cos_1Omega*sin_2Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 12*P*cos_2Omega*sin_1Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 2*cos_1Omega*cos_2Omega*t4_0*t4_15*t4_4*t4_5*t4_55*t4_56 + 2*cos_1Omega*t4_0*t4_4*t4_5*t4_55*t4_56*t4_9
        - cos_1Omega*t4_13 + 2*sin_1Omega*t4_0*t4_1*t4_4*t4_5*t4_59*t4_60 + 6*sin_1Omega*t4_0*t4_1*t4_4*t4_5*t4_64*t4_65
        - sin_1Omega*t4_11 - t4_14*t4_19 - t4_16*t4_17 - t4_18*t4_89*t4_99 - t4_19*t4_75 - t4_25*t4_93*t4_95
        - t4_26*t4_95 - t4_31*t4_50*t4_6 - t4_34*t4_38 - t4_34*t4_58 - t4_35*t4_73 - t4_37*t4_74 - t4_38*t4_81
        - t4_39*t4_63*t4_94 - t4_41*t4_96 - t4_42*t4_82*t4_97 - t4_43*t4_87 - t4_44*t4_66*t4_96 - t4_44*t4_98
        - t4_54*t4_99 - t4_66*t4_82*t4_96 - 4*t4_67*t4_85 - t4_68*t4_73 - t4_69*t4_74 - t4_79*t4_87 - t4_8*t4_94
        - t4_80*t4_96 - t4_82*t4_98 - t4_90*t4_97)
    # projection denominator 2 chi'(i Omega): 13 intermediate terms
    t5_0 = tau_c**2
    t5_1 = 6*t5_0
    t5_2 = P*t5_1
    t5_3 = D*sin_3Omega
    t5_4 = omega_c*t5_1
    t5_5 = 2*F*t5_0
    t5_6 = k_t*t5_5
    t5_7 = cos_3Omega*t5_6
    t5_8 = sin_3Omega*t5_6
    t5_9 = 1/k_sum
    t5_10 = k_t**2
    t5_11 = 4*omega_c*tau_c
    t5_12 = t5_10*t5_5*t5_9
    denominator_re = (2*D*cos_3Omega*tau_c + 2*F*cos_2Omega*cos_3Omega*t5_0*t5_10*t5_9
        + 2*F*sin_2Omega*sin_3Omega*t5_0*t5_10*t5_9 - cos_2Omega*t5_7 - cos_3Omega*t5_2 - sin_2Omega*t5_8 - t5_3*t5_4)
    denominator_im = (-D*cos_3Omega*t5_4 - cos_2Omega*sin_3Omega*t5_12 + cos_2Omega*t5_8 + cos_3Omega**2*t5_11
        + cos_3Omega*sin_2Omega*t5_12 - sin_2Omega*t5_7 + sin_3Omega**2*t5_11 + sin_3Omega*t5_2 - 2*t5_3*tau_c)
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


def delta_split() -> ca.Function:
    """Delta = Delta_g + Delta_s/alpha^2 (multiple scales, scaled time): the parts of the geometric and of
    the saturation nonlinearity.

    Equation: Re Delta = A + B/alpha^2.
    alpha enters only the cubic saturation term, so the split is exact;
    A = re_delta_g, B = re_delta_s (Nm^2).

    Inputs: p, A, omega_c, tau_c.  Outputs: re_delta_g, im_delta_g, re_delta_s, im_delta_s.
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
    # k_sum = k_f + k_t: 0 intermediate terms
    k_sum = k_f + k_t
    # cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms
    t1_0 = omega_c*tau_c
    cos_1Omega = ca.cos(t1_0)
    sin_1Omega = ca.sin(t1_0)
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms
    t2_0 = cos_1Omega**2
    t2_1 = sin_1Omega**2
    cos_2Omega = t2_0 - t2_1
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    cos_3Omega = cos_1Omega**3 - 3*cos_1Omega*t2_1
    sin_3Omega = -sin_1Omega**3 + 3*sin_1Omega*t2_0
    # coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms
    t3_0 = tau_c**2
    t3_1 = 3*t3_0
    t3_2 = F*t3_0
    t3_3 = D*omega_c*t3_1
    t3_4 = 1/k_sum
    t3_5 = k_t**2
    rdot_re = (D*cos_3Omega*tau_c + F*cos_1Omega*t3_0*t3_4*t3_5 - P*cos_3Omega*t3_1 - cos_1Omega*k_t*t3_2
        - sin_3Omega*t3_3)
    rdot_im = (-D*sin_3Omega*tau_c + F*k_t*sin_1Omega*t3_0 + 3*P*sin_3Omega*t3_0 - cos_3Omega*t3_3 + 2*omega_c*tau_c
        - sin_1Omega*t3_2*t3_4*t3_5)
    # R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 10 intermediate terms
    t4_0 = tau_c**2
    t4_1 = D*omega_c
    t4_2 = -P*sin_2Omega + cos_2Omega*t4_1
    t4_3 = -t4_2
    t4_4 = F*k_t*(k_sum - k_t)/k_sum + P*cos_2Omega + sin_2Omega*t4_1
    t4_5 = 2*t4_2*t4_4
    t4_6 = -t4_2**2 + t4_4**2
    t4_7 = cos_1Omega*t4_5 - sin_1Omega*t4_6
    t4_8 = cos_1Omega*t4_6 + sin_1Omega*t4_5
    t4_9 = J_A**2*t4_0
    cubic_g_re = (1/2)*l*mg*t4_0/J_A
    cubic_g_im = 0
    cubic_s_re = -t4_9*(-t4_3*t4_7 + t4_4*t4_8)
    cubic_s_im = -t4_9*(t4_3*t4_8 + t4_4*t4_7)
    # denominator |R' coefficient|^2: 0 intermediate terms
    rdot_mod2 = rdot_im**2 + rdot_re**2
    # output terms: 1 intermediate terms
    u0 = 1/rdot_mod2
    r_re_delta_g = u0*(-cubic_g_im*rdot_im - cubic_g_re*rdot_re)
    r_im_delta_g = u0*(-cubic_g_im*rdot_re + cubic_g_re*rdot_im)
    r_re_delta_s = u0*(-cubic_s_im*rdot_im - cubic_s_re*rdot_re)
    r_im_delta_s = u0*(-cubic_s_im*rdot_re + cubic_s_re*rdot_im)
    return ca.Function(
        "delta_split",
        [p, A, omega_c, tau_c],
        [r_re_delta_g, r_im_delta_g, r_re_delta_s, r_im_delta_s],
        ["p", "A", "omega_c", "tau_c"],
        ["re_delta_g", "im_delta_g", "re_delta_s", "im_delta_s"],
    )


def alpha_bautin() -> ca.Function:
    """Torque limit alpha_B at which Re Delta vanishes (a Bautin point): the Hopf point is supercritical on
    one side of it, subcritical on the other.

    Equation: Re Delta = A + B/alpha^2 = 0.
    alpha_B = sqrt(-B/A) (Nm), A and B from delays_1_3_3_delta_split; it exists only where A B < 0.

    Inputs: Re_Delta_geometric, Re_Delta_saturation.  Outputs: alpha_B.
    """
    Re_Delta_geometric = ca.SX.sym("Re_Delta_geometric")
    Re_Delta_saturation = ca.SX.sym("Re_Delta_saturation")
    # output terms: 0 intermediate terms
    r_alpha_B = ca.sqrt(-Re_Delta_saturation/Re_Delta_geometric)
    return ca.Function(
        "alpha_bautin",
        [Re_Delta_geometric, Re_Delta_saturation],
        [r_alpha_B],
        ["Re_Delta_geometric", "Re_Delta_saturation"],
        ["alpha_B"],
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
    "delta_split": delta_split,
    "alpha_bautin": alpha_bautin,
    "control_torque": control_torque,
    "foot_moment": foot_moment,
    "plant_acceleration": plant_acceleration,
    "rhs": rhs,
    "rhs_jacobian": rhs_jacobian,
    "scaled_rhs": scaled_rhs,
    "scaled_rhs_jacobian": scaled_rhs_jacobian,
}
