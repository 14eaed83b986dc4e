# generated from derive/codegen/templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "delays_1_1_1".

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.backends.casadi.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (delays_1_1_1.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, v_1, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``v_1``, ``tau``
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
    "v_1",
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


def delay_coefficients() -> ca.Function:
    """D(i omega) = sum_n a_n(omega) z^n, z = e^{-i omega tau} (degree 1): the coefficients a_n at omega.

    Equation: analogue of (8) on the axis.
    coefficients[2 n] = Re a_n, coefficients[2 n + 1] = Im a_n; at a crossing
    z = e^{-i omega tau} is a root on the unit circle.

    Inputs: p, A, omega.  Outputs: a_0_re, a_0_im, a_1_re, a_1_im.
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
    r_a_1_re = F_r + P
    r_a_1_im = D*omega
    return ca.Function(
        "delay_coefficients",
        [p, A, omega],
        [r_a_0_re, r_a_0_im, r_a_1_re, r_a_1_im],
        ["p", "A", "omega"],
        ["a_0_re", "a_0_im", "a_1_re", "a_1_im"],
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
    # output terms: 1 intermediate terms
    u0 = D*omega
    r_R0 = F_r*x + P*x - c_ab - omega**2
    r_R1 = u0
    r_I0 = u0*x
    r_I1 = -F_r - P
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
    # output terms: 9 intermediate terms
    u0 = P*cos_1wt
    u1 = D*omega*sin_1wt
    u2 = 1/(k_f + k_t)
    u3 = F*k_f*k_t*u2
    u4 = cos_1wt*u3
    u5 = 1/J_A
    u6 = P*sin_1wt
    u7 = sin_1wt*u3
    u8 = -P - u3
    r_value_re = -k_t**2*u2*u5 - omega**2 + u0 + u1 + u4 - u5*(-k_t + l*mg)
    r_value_im = D*cos_1wt*omega - u6 - u7
    r_d_omega_re = D*cos_1wt*omega*tau + D*sin_1wt - 2*omega - tau*u6 - tau*u7
    r_d_omega_im = D*cos_1wt - tau*u0 - tau*u1 - tau*u4
    r_d_tau_re = omega*(D*cos_1wt*omega + sin_1wt*u8)
    r_d_tau_im = omega*(cos_1wt*u8 - u1)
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
    # output terms: 14 intermediate terms
    u0 = D*lambda_im
    u1 = 2/(E_im**2 + E_re**2)
    u2 = lambda_re*u1
    u3 = lambda_im*u1
    u4 = E_im*u2 - E_re*u3 + tau*u0
    u5 = D*lambda_re
    u6 = F*k_f*k_t/(k_f + k_t)
    u7 = -D - E_im*u3 - E_re*u2 + P*tau + tau*u5 + tau*u6
    u8 = 1/(u4**2 + u7**2)
    u9 = lambda_re*u8
    u10 = lambda_im*u8
    u11 = u10*u7 - u4*u9
    u12 = -P - u5 - u6
    u13 = u10*u4 + u7*u9
    r_re_dlambda_dtau = u0*u11 + u12*u13
    r_im_dlambda_dtau = -u0*u13 + u11*u12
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
    # coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms
    t2_0 = tau_c**2
    t2_1 = sin_1Omega*t2_0
    t2_2 = D*omega_c
    t2_3 = cos_1Omega*t2_0
    t2_4 = 1/k_sum
    t2_5 = k_t**2
    rdot_re = D*cos_1Omega*tau_c + F*cos_1Omega*t2_0*t2_4*t2_5 - F*k_t*t2_3 - P*cos_1Omega*t2_0 - t2_1*t2_2
    rdot_im = (-D*sin_1Omega*tau_c + F*k_t*sin_1Omega*t2_0 - F*t2_1*t2_4*t2_5 + P*sin_1Omega*t2_0 + 2*omega_c*tau_c
        - t2_2*t2_3)
    # coefficient of mu_1 R (the linear part): 8 intermediate terms
    t3_0 = 2*tau_c
    t3_1 = P*t3_0
    t3_2 = D*omega_c*tau_c
    t3_3 = F*t3_0
    t3_4 = k_t*t3_3
    t3_5 = t3_0/J_A
    t3_6 = k_t**2/k_sum
    t3_7 = t3_3*t3_6
    mu_re = cos_1Omega*t3_1 + cos_1Omega*t3_4 - cos_1Omega*t3_7 + k_t*t3_5 - l*mg*t3_5 + sin_1Omega*t3_2 - t3_5*t3_6
    mu_im = cos_1Omega*t3_2 - sin_1Omega*t3_1 - sin_1Omega*t3_4 + sin_1Omega*t3_7
    # R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 8 intermediate terms
    t4_0 = tau_c**2
    t4_1 = F*k_t*(k_sum - k_t)/k_sum + P
    t4_2 = D*omega_c
    t4_3 = 2*t4_1*t4_2
    t4_4 = -D**2*omega_c**2 + t4_1**2
    t4_5 = cos_1Omega*t4_3 - sin_1Omega*t4_4
    t4_6 = cos_1Omega*t4_4 + sin_1Omega*t4_3
    t4_7 = J_A**2*t4_0
    cubic_g_re = (1/2)*l*mg*t4_0/J_A
    cubic_g_im = 0
    cubic_s_re = -t4_7*(t4_1*t4_6 + t4_2*t4_5)
    cubic_s_im = -t4_7*(t4_1*t4_5 - t4_2*t4_6)
    # coefficient of R^2 conj(R) (the cubic form): geometric + saturation / alpha^2: 1 intermediate terms
    t5_0 = alpha**(-2)
    cubic_re = cubic_g_re + cubic_s_re*t5_0
    cubic_im = cubic_g_im + cubic_s_im*t5_0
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
    # dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 10 intermediate terms
    t2_0 = D*sin_1Omega
    t2_1 = omega_c*tau_c
    t2_2 = F*k_t
    t2_3 = 1/k_sum
    t2_4 = k_t**2
    t2_5 = D*cos_1Omega
    t2_6 = F*t2_3*t2_4
    t2_7 = P*omega_c
    t2_8 = omega_c**2
    t2_9 = omega_c*t2_2
    D_lambda_re = D*cos_1Omega + F*cos_1Omega*t2_3*t2_4*tau_c - P*cos_1Omega*tau_c - cos_1Omega*t2_2*tau_c - t2_0*t2_1
    D_lambda_im = F*k_t*sin_1Omega*tau_c + P*sin_1Omega*tau_c + 2*omega_c - sin_1Omega*t2_6*tau_c - t2_0 - t2_1*t2_5
    D_tau_re = omega_c*sin_1Omega*t2_6 - sin_1Omega*t2_7 - sin_1Omega*t2_9 + t2_5*t2_8
    D_tau_im = F*cos_1Omega*omega_c*t2_3*t2_4 - cos_1Omega*t2_7 - cos_1Omega*t2_9 - t2_0*t2_8
    # resonant cubic C(q, q, conj q), q the critical eigenfunction: 52 intermediate terms
    t3_0 = tau_c**2
    t3_1 = J_A**2*t3_0/alpha**2
    t3_2 = 2*t3_1
    t3_3 = P**3*t3_2
    t3_4 = sin_1Omega*t3_2
    t3_5 = P**2
    t3_6 = D*omega_c
    t3_7 = t3_5*t3_6
    t3_8 = 6*t3_1
    t3_9 = cos_1Omega*t3_8
    t3_10 = F*k_t
    t3_11 = t3_10*t3_5
    t3_12 = sin_1Omega*t3_1
    t3_13 = 4*P*t3_6
    t3_14 = t3_10*t3_13
    t3_15 = D**3*omega_c**3
    t3_16 = cos_1Omega*t3_2
    t3_17 = F**3
    t3_18 = k_t**3
    t3_19 = t3_17*t3_18
    t3_20 = D**2*omega_c**2
    t3_21 = P*t3_20
    t3_22 = F**2
    t3_23 = P*t3_22
    t3_24 = k_t**2
    t3_25 = t3_24*t3_9
    t3_26 = t3_22*t3_6
    t3_27 = t3_24*t3_4
    t3_28 = t3_10*t3_20
    t3_29 = k_t**6*t3_17/k_sum**3
    t3_30 = t3_17*t3_9
    t3_31 = k_sum**(-2)
    t3_32 = k_t**5*t3_31
    t3_33 = k_t**4
    t3_34 = 1/k_sum
    t3_35 = t3_33*t3_34
    t3_36 = F*t3_34
    t3_37 = t3_36*t3_5
    t3_38 = t3_31*t3_33
    t3_39 = cos_1Omega*t3_1
    t3_40 = t3_18*t3_34
    t3_41 = t3_39*t3_40
    t3_42 = 12*t3_23
    t3_43 = t3_13*t3_24*t3_36
    t3_44 = t3_26*t3_38
    t3_45 = t3_12*t3_40
    t3_46 = 4*t3_26
    t3_47 = t3_16*t3_24
    t3_48 = t3_20*t3_36
    t3_49 = sin_1Omega*t3_8
    t3_50 = t3_23*t3_49
    t3_51 = t3_17*t3_49
    cubic_re = (cos_1Omega*t3_3 + t3_11*t3_9 + t3_12*t3_14 - t3_12*t3_43 + t3_15*t3_4 + t3_16*t3_19 + t3_16*t3_21
        + t3_16*t3_28 - t3_16*t3_29 + t3_23*t3_25 + t3_23*t3_38*t3_9 - t3_25*t3_37 + t3_26*t3_27 + t3_30*t3_32
        - t3_30*t3_35 + t3_4*t3_44 + t3_4*t3_7 - t3_41*t3_42 - t3_45*t3_46 - t3_47*t3_48 - l*mg*t3_0/J_A)
    cubic_im = (-sin_1Omega*t3_3 - t3_11*t3_49 + t3_14*t3_39 + t3_15*t3_16 + t3_16*t3_44 + t3_16*t3_7 - t3_19*t3_4
        - t3_21*t3_4 + t3_24*t3_37*t3_49 - t3_24*t3_50 + t3_26*t3_47 + t3_27*t3_48 - t3_28*t3_4 + t3_29*t3_4
        - t3_32*t3_51 + t3_35*t3_51 - t3_38*t3_50 - t3_39*t3_43 - t3_41*t3_46 + t3_42*t3_45)
    # projection denominator 2 chi'(i Omega): 11 intermediate terms
    t4_0 = 2*cos_1Omega
    t4_1 = tau_c**2
    t4_2 = P*t4_1
    t4_3 = 2*sin_1Omega
    t4_4 = t4_1*t4_3
    t4_5 = D*omega_c
    t4_6 = t4_0*t4_1
    t4_7 = F*k_t
    t4_8 = 1/k_sum
    t4_9 = k_t**2
    t4_10 = 4*omega_c*tau_c
    denominator_re = 2*D*cos_1Omega*tau_c + 2*F*cos_1Omega*t4_1*t4_8*t4_9 - t4_0*t4_2 - t4_4*t4_5 - t4_6*t4_7
    denominator_im = (-D*t4_3*tau_c - F*t4_4*t4_8*t4_9 + cos_1Omega**2*t4_10 + sin_1Omega**2*t4_10 + t4_2*t4_3
        + t4_4*t4_7 - t4_5*t4_6)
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
    # coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms
    t2_0 = tau_c**2
    t2_1 = sin_1Omega*t2_0
    t2_2 = D*omega_c
    t2_3 = cos_1Omega*t2_0
    t2_4 = 1/k_sum
    t2_5 = k_t**2
    rdot_re = D*cos_1Omega*tau_c + F*cos_1Omega*t2_0*t2_4*t2_5 - F*k_t*t2_3 - P*cos_1Omega*t2_0 - t2_1*t2_2
    rdot_im = (-D*sin_1Omega*tau_c + F*k_t*sin_1Omega*t2_0 - F*t2_1*t2_4*t2_5 + P*sin_1Omega*t2_0 + 2*omega_c*tau_c
        - t2_2*t2_3)
    # R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 8 intermediate terms
    t3_0 = tau_c**2
    t3_1 = F*k_t*(k_sum - k_t)/k_sum + P
    t3_2 = D*omega_c
    t3_3 = 2*t3_1*t3_2
    t3_4 = -D**2*omega_c**2 + t3_1**2
    t3_5 = cos_1Omega*t3_3 - sin_1Omega*t3_4
    t3_6 = cos_1Omega*t3_4 + sin_1Omega*t3_3
    t3_7 = J_A**2*t3_0
    cubic_g_re = (1/2)*l*mg*t3_0/J_A
    cubic_g_im = 0
    cubic_s_re = -t3_7*(t3_1*t3_6 + t3_2*t3_5)
    cubic_s_im = -t3_7*(t3_1*t3_5 - t3_2*t3_6)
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
    alpha_B = sqrt(-B/A) (Nm), A and B from delays_1_1_1_delta_split; it exists only where A B < 0.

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

    Inputs: p, A, M_f_1, phi_1, dphi_1.  Outputs: Q.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    M_f_1 = ca.SX.sym("M_f_1")
    phi_1 = ca.SX.sym("phi_1")
    dphi_1 = ca.SX.sym("dphi_1")
    J_A = p[3]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 0 intermediate terms
    r_Q = alpha*ca.tanh(J_A*(D*dphi_1 + F*M_f_1 + P*phi_1)/alpha)
    return ca.Function(
        "control_torque",
        [p, A, M_f_1, phi_1, dphi_1],
        [r_Q],
        ["p", "A", "M_f_1", "phi_1", "dphi_1"],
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

    Inputs: p, A, phi_0, phi_1, dphi_1.  Outputs: phi_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    phi_0 = ca.SX.sym("phi_0")
    phi_1 = ca.SX.sym("phi_1")
    dphi_1 = ca.SX.sym("dphi_1")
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
    u3 = alpha*ca.tanh(J_A*(D*dphi_1 + F*phi_1*u0*u1 + P*phi_1)/alpha)
    r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A
    return ca.Function(
        "rhs",
        [p, A, phi_0, phi_1, dphi_1],
        [r_phi_ddot],
        ["p", "A", "phi_0", "phi_1", "dphi_1"],
        ["phi_ddot"],
    )


def rhs_jacobian() -> ca.Function:
    """phi'' and its Jacobian in the current and delayed states.

    Equation: analogue of (3) with (4), (5).
    The value and its exact partial derivatives (SymPy).

    Inputs: p, A, phi_0, phi_1, dphi_1.  Outputs: phi_ddot, d_phi_0, d_phi_1, d_dphi_1.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    phi_0 = ca.SX.sym("phi_0")
    phi_1 = ca.SX.sym("phi_1")
    dphi_1 = ca.SX.sym("dphi_1")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 11 intermediate terms
    u0 = k_f*k_t
    u1 = ca.sin(phi_0)
    u2 = 1/(k_f + k_t)
    u3 = F*u0*u2
    u4 = ca.tanh(J_A*(D*dphi_1 + P*phi_1 + phi_1*u3)/alpha)
    u5 = alpha*u4
    u6 = u2/J_A
    u7 = l*mg*ca.cos(phi_0)
    u8 = J_A*(1 - u4**2)
    u9 = u8*(P + u3)
    u10 = D*u8
    r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0)
    r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0)
    r_d_phi_1 = u6*(-k_f*u9 - k_t*u9)
    r_d_dphi_1 = u6*(-k_f*u10 - k_t*u10)
    return ca.Function(
        "rhs_jacobian",
        [p, A, phi_0, phi_1, dphi_1],
        [r_phi_ddot, r_d_phi_0, r_d_phi_1, r_d_dphi_1],
        ["p", "A", "phi_0", "phi_1", "dphi_1"],
        ["phi_ddot", "d_phi_0", "d_phi_1", "d_dphi_1"],
    )


def scaled_rhs() -> ca.Function:
    """Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time T = t/tau.

    Equation: analogue of (22).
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


def scaled_rhs_jacobian() -> ca.Function:
    """d^2phi/dT^2 in scaled time and its Jacobian in the states and tau.

    Equation: analogue of (22).
    The value and its exact partial derivatives (SymPy).

    Inputs: p, A, x_0, x_1, v_1, tau.  Outputs: x_ddot, d_x_0, d_x_1, d_v_1, d_tau.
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
    # output terms: 27 intermediate terms
    u0 = k_f*k_t
    u1 = l*mg
    u2 = u1*ca.sin(x_0)
    u3 = k_f + k_t
    u4 = F*u0
    u5 = tau*u4
    u6 = P*u3
    u7 = tau*u6
    u8 = D*u3*v_1 + u5*x_1 + u7*x_1
    u9 = 1/alpha
    u10 = 1/u3
    u11 = J_A/tau
    u12 = u10*u11
    u13 = u12*u9
    u14 = ca.tanh(u13*u8)
    u15 = alpha*u14
    u16 = k_f*u15 - k_f*u2 + k_t*u15 - k_t*u2 + u0*x_0
    u17 = 1/J_A
    u18 = tau**2
    u19 = u10*u17*u18
    u20 = u1*ca.cos(x_0)
    u21 = 1 - u14**2
    u22 = k_f*u21
    u23 = u12*(u5 + u7)
    u24 = k_t*u21
    u25 = D*u11
    u26 = alpha*(-J_A*u10*u8*u9/u18 + u13*(u4*x_1 + u6*x_1))
    r_x_ddot = -u16*u19
    r_d_x_0 = -u19*(k_f*k_t - k_f*u20 - k_t*u20)
    r_d_x_1 = -u19*(u22*u23 + u23*u24)
    r_d_v_1 = -u19*(u22*u25 + u24*u25)
    r_d_tau = -2*tau*u10*u16*u17 - u19*(u22*u26 + u24*u26)
    return ca.Function(
        "scaled_rhs_jacobian",
        [p, A, x_0, x_1, v_1, tau],
        [r_x_ddot, r_d_x_0, r_d_x_1, r_d_v_1, r_d_tau],
        ["p", "A", "x_0", "x_1", "v_1", "tau"],
        ["x_ddot", "d_x_0", "d_x_1", "d_v_1", "d_tau"],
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
