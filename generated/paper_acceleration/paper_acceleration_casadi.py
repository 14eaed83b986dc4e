# generated from derive/codegen/templates/model/MODEL_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the balance model "paper_acceleration".

Every builder returns a ``casadi.Function``.  Functions of the physical parameters take
``p``, a 9-vector in the order of :data:`PARAMETERS` (k_t, mg, l, J_A, k_f, F, P, D, alpha,
as ``derive.backends.casadi.pvec``), then ``A``, the acceleration gain K_a/J_A (a
scalar, ignored unless the model has an acceleration channel), then the scalars named as in
the C library (paper_acceleration.h).  Complex quantities are split into real and imaginary parts.

The right-hand side of the full nonlinear model in scaled time T = t/tau is

    scaled_rhs()(p, A, x_0, x_1, x_2, v_2, w_2, tau) -> x_ddot

with inputs named ``p``, ``A``, ``x_0``, ``x_1``, ``x_2``, ``v_2``, ``w_2``, ``tau``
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
    "x_2",
    "v_2",
    "w_2",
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
    r_c_6 = (u6*(4*A*P*u10 + 2*A*P*u7 + 2*A*c_ab*u7 - P**3*u2 + 4*c_ab**3 - c_ab*u11 - u1*u8 - 2*u10*u4 - u12 - u4*u7
        + 2*u4*u8))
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


def delay_coefficients() -> ca.Function:
    """D(i omega) = sum_n a_n(omega) z^n, z = e^{-i omega tau} (degree 2): the coefficients a_n at omega.

    Equation: analogue of (8) on the axis.
    coefficients[2 n] = Re a_n, coefficients[2 n + 1] = Im a_n; at a crossing
    z = e^{-i omega tau} is a root on the unit circle.

    Inputs: p, A, omega.  Outputs: a_0_re, a_0_im, a_1_re, a_1_im, a_2_re, a_2_im.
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
    r_a_0_re = -c_ab - u0
    r_a_0_im = 0
    r_a_1_re = F_r
    r_a_1_im = 0
    r_a_2_re = -A*u0 + P
    r_a_2_im = D*omega
    return ca.Function(
        "delay_coefficients",
        [p, A, omega],
        [r_a_0_re, r_a_0_im, r_a_1_re, r_a_1_im, r_a_2_re, r_a_2_im],
        ["p", "A", "omega"],
        ["a_0_re", "a_0_im", "a_1_re", "a_1_im", "a_2_re", "a_2_im"],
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
    # output terms: 4 intermediate terms
    u0 = omega**2
    u1 = x**2
    u2 = 2*u1
    u3 = D*omega
    r_R0 = -A*u0*u2 + A*u0 + F_r*x + 2*P*u1 - P - c_ab - u0
    r_R1 = 2*u3*x
    r_I0 = u2*u3 - u3
    r_I1 = 2*A*u0*x - F_r - 2*P*x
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
    # harmonics cos(k Omega), sin(k Omega), Omega = omega_c tau_c: 3 intermediate terms
    t0_0 = omega_c*tau_c
    t0_1 = 2*t0_0
    t0_2 = 3*t0_0
    cos_1Omega = ca.cos(t0_0)
    sin_1Omega = ca.sin(t0_0)
    cos_2Omega = ca.cos(t0_1)
    sin_2Omega = ca.sin(t0_1)
    cos_3Omega = ca.cos(t0_2)
    sin_3Omega = ca.sin(t0_2)
    # coefficient of R'(T_1) in the secular terms (31): 41 intermediate terms
    t1_0 = D*tau_c
    t1_1 = k_f**2
    t1_2 = k_t**2
    t1_3 = k_f*k_t
    t1_4 = 2*t1_3
    t1_5 = 1/(t1_1 + t1_2 + t1_4)
    t1_6 = cos_2Omega*t1_5
    t1_7 = t1_1*t1_6
    t1_8 = t1_0*t1_2
    t1_9 = t1_0*t1_4
    t1_10 = sin_2Omega*t1_5
    t1_11 = omega_c*t1_10
    t1_12 = 4*t1_3
    t1_13 = t1_12*tau_c
    t1_14 = t1_1*t1_10
    t1_15 = 2*omega_c
    t1_16 = t1_15*tau_c
    t1_17 = A*t1_16
    t1_18 = t1_17*t1_2
    t1_19 = tau_c**2
    t1_20 = P*t1_19
    t1_21 = t1_12*t1_20
    t1_22 = 2*t1_20
    t1_23 = t1_2*t1_22
    t1_24 = t1_12*t1_19
    t1_25 = D*t1_24
    t1_26 = D*t1_15
    t1_27 = t1_14*t1_19
    t1_28 = t1_19*t1_2
    t1_29 = t1_10*t1_28
    t1_30 = F*t1_5
    t1_31 = cos_1Omega*t1_30
    t1_32 = k_f*t1_28
    t1_33 = k_t*t1_1*t1_19
    t1_34 = A*t1_6
    t1_35 = omega_c**2
    t1_36 = t1_24*t1_35
    t1_37 = t1_19*t1_7
    t1_38 = 2*A*t1_35
    t1_39 = t1_28*t1_6
    t1_40 = sin_1Omega*t1_30
    rdot_re = (A*t1_11*t1_13 + t1_0*t1_7 + t1_10*t1_18 - t1_11*t1_25 + t1_14*t1_17 - t1_21*t1_6 - t1_22*t1_7
        - t1_23*t1_6 - t1_26*t1_27 - t1_26*t1_29 - t1_31*t1_32 - t1_31*t1_33 + t1_34*t1_36 + t1_37*t1_38 + t1_38*t1_39
        + t1_6*t1_8 + t1_6*t1_9)
    rdot_im = (-A*t1_10*t1_36 + omega_c*t1_13*t1_34 - omega_c*t1_25*t1_6 - t1_0*t1_14 + t1_10*t1_21 + t1_10*t1_23
        - t1_10*t1_8 - t1_10*t1_9 + t1_14*t1_22 + t1_16 + t1_17*t1_7 + t1_18*t1_6 - t1_26*t1_37 - t1_26*t1_39
        - t1_27*t1_38 - t1_29*t1_38 + t1_32*t1_40 + t1_33*t1_40)
    # coefficient of mu_1 R (the linear part): 50 intermediate terms
    t2_0 = 1/(J_A*k_f + J_A*k_t)
    t2_1 = 2*k_f
    t2_2 = l*mg*t2_0*tau_c
    t2_3 = k_f**2
    t2_4 = k_t**2
    t2_5 = 1/(k_t*t2_1 + t2_3 + t2_4)
    t2_6 = omega_c**2
    t2_7 = A*t2_6
    t2_8 = cos_2Omega*t2_7
    t2_9 = 4*t2_5
    t2_10 = k_f*tau_c
    t2_11 = t2_3*tau_c
    t2_12 = 2*t2_8
    t2_13 = t2_4*tau_c
    t2_14 = P*tau_c
    t2_15 = cos_2Omega*t2_14
    t2_16 = k_f**4
    t2_17 = k_t**4
    t2_18 = k_t**3
    t2_19 = k_f*t2_18
    t2_20 = k_f**3
    t2_21 = k_t*t2_20
    t2_22 = t2_3*t2_4
    t2_23 = 1/(t2_16 + t2_17 + 4*t2_19 + 4*t2_21 + 6*t2_22)
    t2_24 = 2*t2_23
    t2_25 = t2_16*t2_24
    t2_26 = t2_17*t2_24
    t2_27 = t2_25*tau_c
    t2_28 = D*omega_c
    t2_29 = sin_2Omega*t2_28
    t2_30 = t2_26*tau_c
    t2_31 = F*cos_1Omega
    t2_32 = t2_23*t2_31
    t2_33 = t2_15*t2_23
    t2_34 = 8*t2_33
    t2_35 = t2_23*tau_c
    t2_36 = t2_29*t2_35
    t2_37 = 8*t2_36
    t2_38 = 6*t2_32
    t2_39 = 12*t2_22
    t2_40 = sin_2Omega*t2_14
    t2_41 = t2_3*t2_9
    t2_42 = t2_4*t2_9
    t2_43 = F*sin_1Omega
    t2_44 = cos_2Omega*t2_28
    t2_45 = 8*t2_35
    t2_46 = t2_44*t2_45
    t2_47 = sin_2Omega*t2_7
    t2_48 = t2_45*t2_47
    t2_49 = t2_35*t2_39
    mu_re = (8*A*cos_2Omega*k_f*t2_18*t2_23*t2_6*tau_c + 8*A*cos_2Omega*k_t*t2_20*t2_23*t2_6*tau_c
        + 2*A*cos_2Omega*t2_16*t2_23*t2_6*tau_c + 2*A*cos_2Omega*t2_17*t2_23*t2_6*tau_c
        + 12*A*cos_2Omega*t2_23*t2_3*t2_4*t2_6*tau_c + 6*D*k_f*k_t*omega_c*sin_2Omega*t2_5*tau_c
        + 3*D*omega_c*sin_2Omega*t2_3*t2_5*tau_c + 3*D*omega_c*sin_2Omega*t2_4*t2_5*tau_c
        + 4*F*cos_1Omega*k_f*t2_4*t2_5*tau_c + 4*F*cos_1Omega*k_t*t2_3*t2_5*tau_c + 8*P*cos_2Omega*k_f*k_t*t2_5*tau_c
        + 4*P*cos_2Omega*t2_3*t2_5*tau_c + 4*P*cos_2Omega*t2_4*t2_5*tau_c + 2*k_f*k_t*t2_0*tau_c - k_t*t2_10*t2_8*t2_9
        - 2*k_t*t2_2 - k_t*t2_27*t2_31 - t2_1*t2_17*t2_32*tau_c - t2_1*t2_2 - t2_11*t2_12*t2_5 - t2_11*t2_18*t2_38
        - t2_12*t2_13*t2_5 - t2_13*t2_20*t2_38 - t2_15*t2_25 - t2_15*t2_26 - t2_19*t2_34 - t2_19*t2_37 - t2_21*t2_34
        - t2_21*t2_37 - t2_27*t2_29 - t2_29*t2_30 - t2_33*t2_39 - t2_36*t2_39)
    mu_im = (4*A*k_f*k_t*sin_2Omega*t2_5*t2_6*tau_c + 2*A*sin_2Omega*t2_3*t2_5*t2_6*tau_c
        + 2*A*sin_2Omega*t2_4*t2_5*t2_6*tau_c + 6*D*cos_2Omega*k_f*k_t*omega_c*t2_5*tau_c
        + 3*D*cos_2Omega*omega_c*t2_3*t2_5*tau_c + 3*D*cos_2Omega*omega_c*t2_4*t2_5*tau_c
        + 2*F*k_f*sin_1Omega*t2_17*t2_23*tau_c + 2*F*k_t*sin_1Omega*t2_16*t2_23*tau_c
        + 6*F*sin_1Omega*t2_18*t2_23*t2_3*tau_c + 6*F*sin_1Omega*t2_20*t2_23*t2_4*tau_c
        + 8*P*k_f*sin_2Omega*t2_18*t2_23*tau_c + 8*P*k_t*sin_2Omega*t2_20*t2_23*tau_c + 2*P*sin_2Omega*t2_16*t2_23*tau_c
        + 2*P*sin_2Omega*t2_17*t2_23*tau_c + 12*P*sin_2Omega*t2_23*t2_3*t2_4*tau_c - 8*k_f*k_t*t2_40*t2_5
        - k_t*t2_41*t2_43*tau_c - t2_10*t2_42*t2_43 - t2_19*t2_46 - t2_19*t2_48 - t2_21*t2_46 - t2_21*t2_48
        - t2_27*t2_44 - t2_27*t2_47 - t2_30*t2_44 - t2_30*t2_47 - t2_40*t2_41 - t2_40*t2_42 - t2_44*t2_49 - t2_47*t2_49)
    # coefficient of R^2 conj(R) (the cubic form): 133 intermediate terms
    t3_0 = tau_c**2
    t3_1 = 2*J_A
    t3_2 = 1/(k_f*t3_1 + k_t*t3_1)
    t3_3 = k_f**4
    t3_4 = P**3
    t3_5 = J_A**2
    t3_6 = alpha**2
    t3_7 = k_t**4
    t3_8 = 4*t3_6
    t3_9 = k_t**3
    t3_10 = k_f*t3_9
    t3_11 = k_f**3
    t3_12 = k_t*t3_11
    t3_13 = k_t**2
    t3_14 = k_f**2
    t3_15 = 6*t3_14
    t3_16 = t3_13*t3_15
    t3_17 = 1/(t3_10*t3_8 + t3_12*t3_8 + t3_16*t3_6 + t3_3*t3_6 + t3_6*t3_7)
    t3_18 = t3_17*t3_5
    t3_19 = t3_0*t3_18
    t3_20 = cos_2Omega*t3_19*t3_4
    t3_21 = 4*t3_20
    t3_22 = t3_19*t3_3
    t3_23 = sin_2Omega*t3_22
    t3_24 = D*t3_23
    t3_25 = P**2
    t3_26 = omega_c*t3_25
    t3_27 = t3_19*t3_7
    t3_28 = sin_2Omega*t3_27
    t3_29 = D*t3_28
    t3_30 = F*t3_25
    t3_31 = t3_18*t3_30
    t3_32 = cos_3Omega*t3_31
    t3_33 = k_f*t3_0*t3_7
    t3_34 = k_t*t3_0*t3_3
    t3_35 = omega_c**3
    t3_36 = D**3*t3_35
    t3_37 = F**2
    t3_38 = P*t3_37
    t3_39 = t3_14*t3_27
    t3_40 = t3_13*t3_22
    t3_41 = F**3
    t3_42 = cos_1Omega*t3_41
    t3_43 = 2*t3_31
    t3_44 = cos_1Omega*t3_33
    t3_45 = F*t3_18
    t3_46 = sin_3Omega*t3_45
    t3_47 = t3_33*t3_46
    t3_48 = D*omega_c
    t3_49 = 2*P*t3_48
    t3_50 = t3_34*t3_46
    t3_51 = A**3
    t3_52 = omega_c**6
    t3_53 = 2*t3_38
    t3_54 = t3_19*t3_9
    t3_55 = t3_11*t3_54
    t3_56 = A**2
    t3_57 = omega_c**5*t3_56
    t3_58 = D**2
    t3_59 = cos_2Omega*t3_22
    t3_60 = omega_c**2
    t3_61 = P*t3_60
    t3_62 = cos_2Omega*t3_27
    t3_63 = D*t3_26
    t3_64 = t3_10*t3_19
    t3_65 = 4*sin_2Omega
    t3_66 = t3_64*t3_65
    t3_67 = t3_12*t3_19
    t3_68 = t3_65*t3_67
    t3_69 = omega_c**4
    t3_70 = t3_56*t3_69
    t3_71 = P*t3_70
    t3_72 = sin_2Omega*t3_36
    t3_73 = 4*t3_72
    t3_74 = cos_1Omega*t3_30
    t3_75 = t3_15*t3_54
    t3_76 = t3_13*t3_19
    t3_77 = t3_11*t3_76
    t3_78 = 6*t3_77
    t3_79 = t3_14*t3_54
    t3_80 = 3*cos_3Omega*t3_30
    t3_81 = t3_14*t3_62
    t3_82 = 4*cos_2Omega
    t3_83 = t3_13*t3_59
    t3_84 = cos_3Omega*t3_45
    t3_85 = t3_33*t3_84
    t3_86 = t3_34*t3_84
    t3_87 = F*sin_3Omega
    t3_88 = t3_75*t3_87
    t3_89 = P*t3_48
    t3_90 = t3_78*t3_87
    t3_91 = D*t3_57
    t3_92 = 2*t3_45
    t3_93 = t3_44*t3_92
    t3_94 = cos_1Omega*t3_34
    t3_95 = cos_2Omega*t3_71
    t3_96 = 12*t3_95
    t3_97 = t3_37*t3_39
    t3_98 = 2*sin_2Omega
    t3_99 = t3_37*t3_55
    t3_100 = t3_48*t3_99
    t3_101 = t3_37*t3_40
    t3_102 = t3_16*t3_19
    t3_103 = sin_2Omega*t3_102
    t3_104 = t3_58*t3_60
    t3_105 = t3_58*t3_61
    t3_106 = t3_105*t3_82
    t3_107 = F*cos_1Omega
    t3_108 = t3_107*t3_70
    t3_109 = 3*F
    t3_110 = cos_3Omega*t3_109*t3_70
    t3_111 = 18*t3_14*t3_76
    t3_112 = t3_104*t3_107
    t3_113 = cos_2Omega*t3_102
    t3_114 = t3_51*t3_52
    t3_115 = A*t3_58*t3_69
    t3_116 = t3_64*t3_82
    t3_117 = t3_67*t3_82
    t3_118 = A*t3_60
    t3_119 = t3_118*t3_25
    t3_120 = 3*t3_119
    t3_121 = sin_2Omega*t3_114
    t3_122 = 4*t3_121
    t3_123 = t3_36*t3_82
    t3_124 = t3_104*t3_46
    t3_125 = P*t3_118
    t3_126 = 4*t3_125*t3_45
    t3_127 = 2*P*t3_118
    t3_128 = F*cos_3Omega*t3_89
    t3_129 = sin_2Omega*t3_119
    t3_130 = 2*t3_37*t3_48
    t3_131 = 12*F*sin_1Omega*t3_125
    t3_132 = sin_3Omega*t3_104*t3_109
    cubic_re = (2*A*D*F*k_f*sin_3Omega*t3_0*t3_17*t3_35*t3_5*t3_7 + 2*A*D*F*k_t*sin_3Omega*t3_0*t3_17*t3_3*t3_35*t3_5
        + 6*A*D*F*sin_3Omega*t3_0*t3_11*t3_13*t3_17*t3_35*t3_5 + 6*A*D*F*sin_3Omega*t3_0*t3_14*t3_17*t3_35*t3_5*t3_9
        + 8*A*D*P*k_f*sin_2Omega*t3_0*t3_17*t3_35*t3_5*t3_9 + 8*A*D*P*k_t*sin_2Omega*t3_0*t3_11*t3_17*t3_35*t3_5
        + 12*A*D*P*sin_2Omega*t3_0*t3_13*t3_14*t3_17*t3_35*t3_5 + 2*A*D*P*sin_2Omega*t3_0*t3_17*t3_3*t3_35*t3_5
        + 2*A*D*P*sin_2Omega*t3_0*t3_17*t3_35*t3_5*t3_7 + 4*A*F*P*cos_1Omega*k_f*t3_0*t3_17*t3_5*t3_60*t3_7
        + 4*A*F*P*cos_1Omega*k_t*t3_0*t3_17*t3_3*t3_5*t3_60 + 12*A*F*P*cos_1Omega*t3_0*t3_11*t3_13*t3_17*t3_5*t3_60
        + 12*A*F*P*cos_1Omega*t3_0*t3_14*t3_17*t3_5*t3_60*t3_9 + 2*A*F*P*cos_3Omega*k_f*t3_0*t3_17*t3_5*t3_60*t3_7
        + 2*A*F*P*cos_3Omega*k_t*t3_0*t3_17*t3_3*t3_5*t3_60 + 6*A*F*P*cos_3Omega*t3_0*t3_11*t3_13*t3_17*t3_5*t3_60
        + 6*A*F*P*cos_3Omega*t3_0*t3_14*t3_17*t3_5*t3_60*t3_9 + 12*A*cos_2Omega*k_f*t3_0*t3_17*t3_25*t3_5*t3_60*t3_9
        + 4*A*cos_2Omega*k_f*t3_0*t3_17*t3_5*t3_58*t3_69*t3_9 + 12*A*cos_2Omega*k_t*t3_0*t3_11*t3_17*t3_25*t3_5*t3_60
        + 4*A*cos_2Omega*k_t*t3_0*t3_11*t3_17*t3_5*t3_58*t3_69 + 4*A*cos_2Omega*t3_0*t3_11*t3_17*t3_37*t3_5*t3_60*t3_9
        + 18*A*cos_2Omega*t3_0*t3_13*t3_14*t3_17*t3_25*t3_5*t3_60
        + 6*A*cos_2Omega*t3_0*t3_13*t3_14*t3_17*t3_5*t3_58*t3_69 + 2*A*cos_2Omega*t3_0*t3_13*t3_17*t3_3*t3_37*t3_5*t3_60
        + 2*A*cos_2Omega*t3_0*t3_14*t3_17*t3_37*t3_5*t3_60*t3_7 + 3*A*cos_2Omega*t3_0*t3_17*t3_25*t3_3*t3_5*t3_60
        + 3*A*cos_2Omega*t3_0*t3_17*t3_25*t3_5*t3_60*t3_7 + A*cos_2Omega*t3_0*t3_17*t3_3*t3_5*t3_58*t3_69
        + A*cos_2Omega*t3_0*t3_17*t3_5*t3_58*t3_69*t3_7 + 2*A*t3_0*t3_11*t3_17*t3_37*t3_5*t3_60*t3_9
        + A*t3_0*t3_13*t3_17*t3_3*t3_37*t3_5*t3_60 + A*t3_0*t3_14*t3_17*t3_37*t3_5*t3_60*t3_7
        + F*cos_3Omega*k_f*t3_0*t3_17*t3_5*t3_58*t3_60*t3_7 + F*cos_3Omega*k_t*t3_0*t3_17*t3_3*t3_5*t3_58*t3_60
        + 3*F*cos_3Omega*t3_0*t3_11*t3_13*t3_17*t3_5*t3_58*t3_60 + 3*F*cos_3Omega*t3_0*t3_14*t3_17*t3_5*t3_58*t3_60*t3_9
        - cos_1Omega*t3_34*t3_43 + 4*cos_2Omega*k_f*t3_0*t3_17*t3_5*t3_51*t3_52*t3_9
        + 4*cos_2Omega*k_t*t3_0*t3_11*t3_17*t3_5*t3_51*t3_52 + 6*cos_2Omega*t3_0*t3_13*t3_14*t3_17*t3_5*t3_51*t3_52
        + cos_2Omega*t3_0*t3_17*t3_3*t3_5*t3_51*t3_52 + cos_2Omega*t3_0*t3_17*t3_5*t3_51*t3_52*t3_7 + k_f*l*mg*t3_0*t3_2
        + k_t*l*mg*t3_0*t3_2 - t3_10*t3_21 - t3_100*t3_65 - t3_101*t3_48*t3_98 - t3_102*t3_72 - t3_103*t3_63
        - t3_103*t3_91 - t3_104*t3_92*t3_94 - t3_104*t3_93 - t3_105*t3_113 - t3_106*t3_64 - t3_106*t3_67 - t3_108*t3_75
        - t3_108*t3_78 - t3_11*t3_27*t3_42 - t3_110*t3_77 - t3_110*t3_79 - t3_111*t3_95 - t3_112*t3_75 - t3_112*t3_78
        - t3_12*t3_21 - t3_16*t3_20 - t3_20*t3_3 - t3_20*t3_7 - t3_22*t3_42*t3_9 - t3_23*t3_36 - t3_24*t3_26
        - t3_24*t3_57 - t3_26*t3_29 - t3_28*t3_36 - t3_29*t3_57 - t3_32*t3_33 - t3_32*t3_34 - t3_38*t3_39 - t3_38*t3_40
        - t3_38*t3_55*t3_82 - t3_43*t3_44 - t3_47*t3_49 - t3_48*t3_97*t3_98 - t3_49*t3_50 - t3_53*t3_55 - t3_53*t3_81
        - t3_53*t3_83 - t3_58*t3_59*t3_61 - t3_58*t3_61*t3_62 - 3*t3_59*t3_71 - 3*t3_62*t3_71 - t3_63*t3_66
        - t3_63*t3_68 - t3_64*t3_73 - t3_64*t3_96 - t3_66*t3_91 - t3_67*t3_73 - t3_67*t3_96 - t3_68*t3_91 - t3_70*t3_85
        - t3_70*t3_86 - t3_70*t3_92*t3_94 - t3_70*t3_93 - t3_74*t3_75 - t3_74*t3_78 - t3_77*t3_80 - t3_79*t3_80
        - t3_88*t3_89 - t3_89*t3_90)
    cubic_im = (2*A*D*F*cos_3Omega*k_f*t3_0*t3_17*t3_35*t3_5*t3_7 + 2*A*D*F*cos_3Omega*k_t*t3_0*t3_17*t3_3*t3_35*t3_5
        + 6*A*D*F*cos_3Omega*t3_0*t3_11*t3_13*t3_17*t3_35*t3_5 + 6*A*D*F*cos_3Omega*t3_0*t3_14*t3_17*t3_35*t3_5*t3_9
        + 8*A*D*P*cos_2Omega*k_f*t3_0*t3_17*t3_35*t3_5*t3_9 + 8*A*D*P*cos_2Omega*k_t*t3_0*t3_11*t3_17*t3_35*t3_5
        + 12*A*D*P*cos_2Omega*t3_0*t3_13*t3_14*t3_17*t3_35*t3_5 + 2*A*D*P*cos_2Omega*t3_0*t3_17*t3_3*t3_35*t3_5
        + 2*A*D*P*cos_2Omega*t3_0*t3_17*t3_35*t3_5*t3_7 + 2*D*omega_c*t3_0*t3_11*t3_17*t3_37*t3_5*t3_9
        + D*omega_c*t3_0*t3_13*t3_17*t3_3*t3_37*t3_5 + D*omega_c*t3_0*t3_14*t3_17*t3_37*t3_5*t3_7
        + 2*F*k_f*sin_1Omega*t3_0*t3_17*t3_25*t3_5*t3_7 + 2*F*k_f*sin_1Omega*t3_0*t3_17*t3_5*t3_56*t3_69*t3_7
        + 2*F*k_f*sin_1Omega*t3_0*t3_17*t3_5*t3_58*t3_60*t3_7 + F*k_f*sin_3Omega*t3_0*t3_17*t3_25*t3_5*t3_7
        + F*k_f*sin_3Omega*t3_0*t3_17*t3_5*t3_56*t3_69*t3_7 + 2*F*k_t*sin_1Omega*t3_0*t3_17*t3_25*t3_3*t3_5
        + 2*F*k_t*sin_1Omega*t3_0*t3_17*t3_3*t3_5*t3_56*t3_69 + 2*F*k_t*sin_1Omega*t3_0*t3_17*t3_3*t3_5*t3_58*t3_60
        + F*k_t*sin_3Omega*t3_0*t3_17*t3_25*t3_3*t3_5 + F*k_t*sin_3Omega*t3_0*t3_17*t3_3*t3_5*t3_56*t3_69
        + 6*F*sin_1Omega*t3_0*t3_11*t3_13*t3_17*t3_25*t3_5 + 6*F*sin_1Omega*t3_0*t3_11*t3_13*t3_17*t3_5*t3_56*t3_69
        + 6*F*sin_1Omega*t3_0*t3_11*t3_13*t3_17*t3_5*t3_58*t3_60 + 6*F*sin_1Omega*t3_0*t3_14*t3_17*t3_25*t3_5*t3_9
        + 6*F*sin_1Omega*t3_0*t3_14*t3_17*t3_5*t3_56*t3_69*t3_9 + 6*F*sin_1Omega*t3_0*t3_14*t3_17*t3_5*t3_58*t3_60*t3_9
        + 3*F*sin_3Omega*t3_0*t3_11*t3_13*t3_17*t3_25*t3_5 + 3*F*sin_3Omega*t3_0*t3_11*t3_13*t3_17*t3_5*t3_56*t3_69
        + 3*F*sin_3Omega*t3_0*t3_14*t3_17*t3_25*t3_5*t3_9 + 3*F*sin_3Omega*t3_0*t3_14*t3_17*t3_5*t3_56*t3_69*t3_9
        + 12*P*k_f*sin_2Omega*t3_0*t3_17*t3_5*t3_56*t3_69*t3_9 + 4*P*k_f*sin_2Omega*t3_0*t3_17*t3_5*t3_58*t3_60*t3_9
        + 12*P*k_t*sin_2Omega*t3_0*t3_11*t3_17*t3_5*t3_56*t3_69 + 4*P*k_t*sin_2Omega*t3_0*t3_11*t3_17*t3_5*t3_58*t3_60
        + 4*P*sin_2Omega*t3_0*t3_11*t3_17*t3_37*t3_5*t3_9 + 18*P*sin_2Omega*t3_0*t3_13*t3_14*t3_17*t3_5*t3_56*t3_69
        + 6*P*sin_2Omega*t3_0*t3_13*t3_14*t3_17*t3_5*t3_58*t3_60 + 2*P*sin_2Omega*t3_0*t3_13*t3_17*t3_3*t3_37*t3_5
        + 2*P*sin_2Omega*t3_0*t3_14*t3_17*t3_37*t3_5*t3_7 + 3*P*sin_2Omega*t3_0*t3_17*t3_3*t3_5*t3_56*t3_69
        + P*sin_2Omega*t3_0*t3_17*t3_3*t3_5*t3_58*t3_60 + 3*P*sin_2Omega*t3_0*t3_17*t3_5*t3_56*t3_69*t3_7
        + P*sin_2Omega*t3_0*t3_17*t3_5*t3_58*t3_60*t3_7 + 4*k_f*sin_2Omega*t3_0*t3_17*t3_4*t3_5*t3_9
        + 4*k_t*sin_2Omega*t3_0*t3_11*t3_17*t3_4*t3_5 + sin_1Omega*t3_0*t3_11*t3_17*t3_41*t3_5*t3_7
        + sin_1Omega*t3_0*t3_17*t3_3*t3_41*t3_5*t3_9 - sin_1Omega*t3_126*t3_33 - sin_1Omega*t3_126*t3_34
        + 6*sin_2Omega*t3_0*t3_13*t3_14*t3_17*t3_4*t3_5 + sin_2Omega*t3_0*t3_17*t3_3*t3_4*t3_5
        + sin_2Omega*t3_0*t3_17*t3_4*t3_5*t3_7 - t3_100*t3_82 - t3_101*t3_118*t3_98 - t3_102*t3_121 - t3_103*t3_115
        - t3_111*t3_129 - t3_113*t3_36 - t3_113*t3_63 - t3_113*t3_91 - t3_114*t3_23 - t3_114*t3_28 - t3_115*t3_23
        - t3_115*t3_28 - t3_115*t3_66 - t3_115*t3_68 - t3_116*t3_63 - t3_116*t3_91 - t3_117*t3_63 - t3_117*t3_91
        - t3_118*t3_65*t3_99 - t3_118*t3_97*t3_98 - t3_120*t3_23 - t3_120*t3_28 - t3_122*t3_64 - t3_122*t3_67
        - t3_123*t3_64 - t3_123*t3_67 - t3_124*t3_33 - t3_124*t3_34 - t3_125*t3_88 - t3_125*t3_90 - t3_127*t3_47
        - t3_127*t3_50 - t3_128*t3_75 - t3_128*t3_78 - 12*t3_129*t3_64 - 12*t3_129*t3_67 - t3_130*t3_81 - t3_130*t3_83
        - t3_131*t3_77 - t3_131*t3_79 - t3_132*t3_77 - t3_132*t3_79 - t3_36*t3_59 - t3_36*t3_62 - t3_49*t3_85
        - t3_49*t3_86 - t3_59*t3_63 - t3_59*t3_91 - t3_62*t3_63 - t3_62*t3_91)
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
    # harmonics cos(k Omega), sin(k Omega), Omega = omega_c tau_c: 2 intermediate terms
    t0_0 = omega_c*tau_c
    t0_1 = 2*t0_0
    cos_1Omega = ca.cos(t0_0)
    sin_1Omega = ca.sin(t0_0)
    cos_2Omega = ca.cos(t0_1)
    sin_2Omega = ca.sin(t0_1)
    # dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 18 intermediate terms
    t1_0 = D*cos_2Omega
    t1_1 = 2*omega_c
    t1_2 = A*t1_1
    t1_3 = 2*tau_c
    t1_4 = P*t1_3
    t1_5 = D*sin_2Omega
    t1_6 = t1_1*tau_c
    t1_7 = omega_c**2
    t1_8 = A*t1_3*t1_7
    t1_9 = F*k_f*k_t/(k_f + k_t)
    t1_10 = t1_9*tau_c
    t1_11 = omega_c*sin_1Omega
    t1_12 = 4*cos_1Omega
    t1_13 = omega_c**3
    t1_14 = cos_1Omega**2
    t1_15 = sin_1Omega**2
    t1_16 = 2*t1_15
    t1_17 = D*t1_7
    D_lambda_re = -cos_1Omega*t1_10 - cos_2Omega*t1_4 + cos_2Omega*t1_8 + sin_2Omega*t1_2 + t1_0 - t1_5*t1_6
    D_lambda_im = cos_2Omega*t1_2 + sin_1Omega*t1_10 + sin_2Omega*t1_4 - sin_2Omega*t1_8 - t1_0*t1_6 + t1_1 - t1_5
    D_tau_re = 4*A*cos_1Omega*sin_1Omega*t1_13 + 2*D*t1_14*t1_7 - P*t1_11*t1_12 - t1_11*t1_9 - t1_16*t1_17
    D_tau_im = (2*A*t1_13*t1_14 - A*t1_13*t1_16 + 2*P*omega_c*t1_15 - P*t1_1*t1_14 - cos_1Omega*omega_c*t1_9
        - sin_1Omega*t1_12*t1_17)
    # resonant cubic C(q, q, conj q), q the critical eigenfunction: 268 intermediate terms
    t2_0 = tau_c**2
    t2_1 = k_f*t2_0
    t2_2 = J_A*k_f
    t2_3 = J_A*k_t
    t2_4 = l*mg/(t2_2 + t2_3)
    t2_5 = k_t*t2_0
    t2_6 = k_f**4
    t2_7 = 2*t2_0
    t2_8 = t2_6*t2_7
    t2_9 = cos_1Omega**4
    t2_10 = J_A**3
    t2_11 = alpha**2
    t2_12 = J_A*t2_11
    t2_13 = k_t**4
    t2_14 = k_t**3
    t2_15 = 4*t2_11
    t2_16 = k_f**3
    t2_17 = k_f**2
    t2_18 = k_t**2
    t2_19 = t2_17*t2_18
    t2_20 = 1/(t2_12*t2_13 + 6*t2_12*t2_19 + t2_12*t2_6 + t2_14*t2_15*t2_2 + t2_15*t2_16*t2_3)
    t2_21 = t2_10*t2_20
    t2_22 = P**3*t2_21
    t2_23 = t2_22*t2_9
    t2_24 = t2_13*t2_7
    t2_25 = sin_1Omega**4
    t2_26 = t2_22*t2_25
    t2_27 = F**3
    t2_28 = cos_1Omega*t2_27
    t2_29 = t2_21*t2_24
    t2_30 = t2_16*t2_29
    t2_31 = t2_21*t2_8
    t2_32 = t2_14*t2_31
    t2_33 = t2_1*t2_14
    t2_34 = 8*t2_23
    t2_35 = t2_16*t2_5
    t2_36 = 8*t2_26
    t2_37 = t2_1*t2_13
    t2_38 = P**2
    t2_39 = t2_21*t2_38
    t2_40 = cos_1Omega**3
    t2_41 = F*t2_40
    t2_42 = t2_39*t2_41
    t2_43 = 6*t2_42
    t2_44 = t2_5*t2_6
    t2_45 = P*t2_21
    t2_46 = 4*t2_45
    t2_47 = D*omega_c
    t2_48 = sin_1Omega**3
    t2_49 = F*t2_48
    t2_50 = t2_47*t2_49
    t2_51 = t2_46*t2_50
    t2_52 = A**3
    t2_53 = omega_c**6
    t2_54 = t2_52*t2_53
    t2_55 = t2_31*t2_9
    t2_56 = t2_29*t2_54
    t2_57 = t2_25*t2_31
    t2_58 = 12*t2_0
    t2_59 = t2_19*t2_58
    t2_60 = cos_1Omega*t2_48
    t2_61 = t2_0*t2_6
    t2_62 = 4*t2_61
    t2_63 = t2_60*t2_62
    t2_64 = t2_39*t2_47
    t2_65 = t2_0*t2_13
    t2_66 = 4*t2_65
    t2_67 = t2_60*t2_66
    t2_68 = sin_1Omega*t2_40
    t2_69 = t2_62*t2_68
    t2_70 = t2_66*t2_68
    t2_71 = F*t2_39
    t2_72 = sin_1Omega**2
    t2_73 = cos_1Omega*t2_72
    t2_74 = t2_71*t2_73
    t2_75 = 2*t2_74
    t2_76 = 12*t2_37
    t2_77 = t2_45*t2_47
    t2_78 = cos_1Omega**2
    t2_79 = sin_1Omega*t2_78
    t2_80 = F*t2_79
    t2_81 = t2_77*t2_80
    t2_82 = 12*t2_44
    t2_83 = omega_c**4
    t2_84 = D**2
    t2_85 = A*t2_84
    t2_86 = t2_83*t2_85
    t2_87 = t2_29*t2_9
    t2_88 = t2_25*t2_83
    t2_89 = t2_85*t2_88
    t2_90 = 6*t2_61
    t2_91 = t2_21*t2_9
    t2_92 = A*t2_91
    t2_93 = omega_c**2
    t2_94 = t2_38*t2_93
    t2_95 = t2_92*t2_94
    t2_96 = 6*t2_65
    t2_97 = A*t2_90
    t2_98 = t2_21*t2_25
    t2_99 = t2_94*t2_98
    t2_100 = A*t2_96
    t2_101 = A**2
    t2_102 = t2_101*t2_83
    t2_103 = P*t2_102*t2_91
    t2_104 = t2_45*t2_90
    t2_105 = t2_101*t2_88
    t2_106 = t2_45*t2_96
    t2_107 = t2_54*t2_91
    t2_108 = 8*t2_107
    t2_109 = t2_54*t2_98
    t2_110 = 8*t2_33
    t2_111 = 8*t2_35
    t2_112 = t2_84*t2_93
    t2_113 = P*t2_112
    t2_114 = t2_25*t2_29
    t2_115 = D**3
    t2_116 = omega_c**3
    t2_117 = t2_115*t2_116
    t2_118 = t2_117*t2_21
    t2_119 = t2_118*t2_60
    t2_120 = t2_118*t2_68
    t2_121 = 18*t2_42
    t2_122 = t2_0*t2_14
    t2_123 = t2_122*t2_17
    t2_124 = t2_0*t2_18
    t2_125 = t2_124*t2_16
    t2_126 = F**2
    t2_127 = t2_126*t2_78
    t2_128 = t2_127*t2_17
    t2_129 = t2_16*t2_45
    t2_130 = t2_14*t2_58
    t2_131 = t2_127*t2_130
    t2_132 = t2_127*t2_18
    t2_133 = t2_126*t2_72
    t2_134 = P*t2_133
    t2_135 = t2_17*t2_29
    t2_136 = t2_133*t2_16
    t2_137 = t2_122*t2_136
    t2_138 = t2_18*t2_31
    t2_139 = t2_21*t2_49
    t2_140 = D*t2_116
    t2_141 = A*t2_140
    t2_142 = t2_139*t2_141
    t2_143 = 4*t2_142
    t2_144 = t2_45*t2_61
    t2_145 = 8*t2_141
    t2_146 = t2_145*t2_60
    t2_147 = t2_45*t2_65
    t2_148 = t2_145*t2_68
    t2_149 = A*t2_93
    t2_150 = t2_149*t2_41*t2_45
    t2_151 = 12*t2_150
    t2_152 = t2_17*t2_45
    t2_153 = t2_130*t2_152
    t2_154 = t2_18*t2_58
    t2_155 = t2_21*t2_47
    t2_156 = cos_1Omega*sin_1Omega*t2_126
    t2_157 = 8*t2_156
    t2_158 = t2_157*t2_65
    t2_159 = 16*t2_122*t2_156
    t2_160 = t2_157*t2_18
    t2_161 = t2_33*t2_60
    t2_162 = 16*t2_161
    t2_163 = 16*t2_64
    t2_164 = t2_35*t2_60
    t2_165 = t2_33*t2_68
    t2_166 = t2_35*t2_68
    t2_167 = t2_83*t2_84*t2_92
    t2_168 = t2_21*t2_89
    t2_169 = 24*t2_95
    t2_170 = 24*t2_33
    t2_171 = A*t2_99
    t2_172 = 24*t2_35
    t2_173 = omega_c**5
    t2_174 = t2_101*t2_173
    t2_175 = D*t2_174
    t2_176 = t2_175*t2_21
    t2_177 = t2_21*t2_41
    t2_178 = t2_177*t2_37
    t2_179 = 6*t2_102
    t2_180 = t2_177*t2_44
    t2_181 = t2_105*t2_45
    t2_182 = 24*t2_181
    t2_183 = 2*t2_112
    t2_184 = t2_113*t2_91
    t2_185 = t2_112*t2_45
    t2_186 = t2_185*t2_25
    t2_187 = 16*t2_119
    t2_188 = 16*t2_120
    t2_189 = 6*t2_123
    t2_190 = 6*t2_125
    t2_191 = F*t2_21
    t2_192 = t2_191*t2_79
    t2_193 = t2_141*t2_192
    t2_194 = 12*t2_193
    t2_195 = t2_141*t2_45
    t2_196 = 32*t2_195
    t2_197 = F*t2_73
    t2_198 = t2_149*t2_197
    t2_199 = 36*t2_123
    t2_200 = 36*t2_124
    t2_201 = t2_129*t2_200*t2_47
    t2_202 = t2_130*t2_17
    t2_203 = t2_154*t2_16
    t2_204 = t2_129*t2_149
    t2_205 = 16*t2_176
    t2_206 = t2_191*t2_73
    t2_207 = t2_102*t2_206
    t2_208 = 2*t2_207
    t2_209 = t2_0*t2_19
    t2_210 = 24*t2_209
    t2_211 = t2_210*t2_60
    t2_212 = t2_210*t2_68
    t2_213 = t2_112*t2_206
    t2_214 = 10*t2_37
    t2_215 = 10*t2_44
    t2_216 = t2_21*t2_93
    t2_217 = A*t2_216
    t2_218 = t2_133*t2_149
    t2_219 = 36*t2_209
    t2_220 = 18*t2_123
    t2_221 = t2_102*t2_177
    t2_222 = 18*t2_125
    t2_223 = t2_112*t2_177
    t2_224 = 48*t2_195*t2_209
    t2_225 = 30*t2_123
    t2_226 = 30*t2_125
    t2_227 = sin_1Omega*t2_27
    t2_228 = 4*t2_22
    t2_229 = t2_228*t2_61
    t2_230 = t2_228*t2_65
    t2_231 = D*t2_57
    t2_232 = omega_c*t2_38
    t2_233 = D*t2_114
    t2_234 = t2_48*t2_71
    t2_235 = 2*t2_234
    t2_236 = t2_22*t2_60
    t2_237 = 16*t2_236
    t2_238 = t2_22*t2_68
    t2_239 = 16*t2_238
    t2_240 = P*t2_140*t2_92
    t2_241 = D*t2_232
    t2_242 = t2_110*t2_98
    t2_243 = t2_111*t2_98
    t2_244 = t2_71*t2_79
    t2_245 = 10*t2_244
    t2_246 = t2_197*t2_77
    t2_247 = t2_118*t2_25
    t2_248 = 4*t2_141
    t2_249 = 16*t2_240
    t2_250 = t2_102*t2_139
    t2_251 = 2*t2_250
    t2_252 = t2_102*t2_45
    t2_253 = t2_58*t2_60
    t2_254 = t2_13*t2_252
    t2_255 = t2_58*t2_68
    t2_256 = t2_133*t2_155
    t2_257 = t2_59*t2_98
    t2_258 = t2_112*t2_139
    t2_259 = 6*t2_258
    t2_260 = t2_112*t2_46
    t2_261 = t2_260*t2_60
    t2_262 = t2_260*t2_68
    t2_263 = t2_141*t2_177
    t2_264 = t2_102*t2_192
    t2_265 = 48*t2_252
    t2_266 = 16*t2_185
    t2_267 = 72*t2_209*t2_252
    cubic_re = (-t2_1*t2_4 - t2_100*t2_128*t2_216 + t2_100*t2_99 + t2_103*t2_170 + t2_103*t2_172 + t2_103*t2_219
        + t2_103*t2_90 + t2_103*t2_96 - t2_104*t2_105 + t2_104*t2_132 - t2_105*t2_106 + t2_106*t2_128 - t2_107*t2_59
        - t2_108*t2_33 - t2_108*t2_35 + t2_109*t2_110 + t2_109*t2_111 + t2_109*t2_59 - t2_110*t2_167 + t2_110*t2_168
        + t2_110*t2_184 - t2_110*t2_186 - t2_111*t2_167 + t2_111*t2_168 + t2_111*t2_184 - t2_111*t2_186 - t2_113*t2_114
        + t2_113*t2_55 - t2_113*t2_57 + t2_113*t2_87 + t2_119*t2_210 + t2_119*t2_62 + t2_119*t2_66 + t2_120*t2_210
        + t2_120*t2_62 + t2_120*t2_66 + t2_121*t2_123 + t2_121*t2_125 - 36*t2_125*t2_193 + t2_129*t2_131
        - t2_129*t2_154*t2_50 - t2_131*t2_16*t2_217 - t2_132*t2_216*t2_97 - t2_134*t2_135 - t2_134*t2_138
        + t2_135*t2_218 + 4*t2_137*t2_217 - t2_137*t2_46 + t2_138*t2_218 + t2_142*t2_202 + t2_142*t2_203 + t2_143*t2_37
        + t2_143*t2_44 - t2_144*t2_146 - t2_144*t2_148 - t2_146*t2_147 - t2_147*t2_148 - t2_150*t2_199 - t2_151*t2_37
        - t2_151*t2_44 + t2_153*t2_198 - t2_153*t2_50 + t2_154*t2_197*t2_204 + t2_155*t2_158*t2_17 + t2_155*t2_159*t2_16
        + t2_155*t2_160*t2_61 - t2_161*t2_196 + t2_162*t2_176 + t2_162*t2_64 + t2_163*t2_164 + t2_163*t2_165
        + t2_163*t2_166 - t2_164*t2_196 + t2_164*t2_205 - t2_165*t2_196 + t2_165*t2_205 - t2_166*t2_196 + t2_166*t2_205
        - t2_167*t2_59 + t2_168*t2_59 - t2_169*t2_33 - t2_169*t2_35 + t2_170*t2_171 + t2_171*t2_172 + t2_171*t2_219
        + t2_176*t2_211 + t2_176*t2_212 + t2_176*t2_63 + t2_176*t2_67 + t2_176*t2_69 + t2_176*t2_70 + t2_178*t2_179
        + t2_178*t2_183 + t2_179*t2_180 + t2_180*t2_183 - t2_181*t2_219 - t2_182*t2_33 - t2_182*t2_35 + t2_184*t2_59
        - t2_186*t2_59 + t2_187*t2_33 + t2_187*t2_35 + t2_188*t2_33 + t2_188*t2_35 - t2_189*t2_207 + t2_189*t2_223
        - t2_189*t2_74 - t2_190*t2_207 + t2_190*t2_223 - t2_190*t2_74 - t2_193*t2_199 - t2_194*t2_37 - t2_194*t2_44
        + t2_198*t2_37*t2_46 + t2_198*t2_44*t2_46 + t2_199*t2_81 - t2_200*t2_204*t2_41 + t2_201*t2_80 - t2_208*t2_37
        - t2_208*t2_44 + t2_211*t2_64 + t2_212*t2_64 + t2_213*t2_214 + t2_213*t2_215 + t2_213*t2_225 + t2_213*t2_226
        - t2_219*t2_95 + t2_220*t2_221 + t2_221*t2_222 - t2_224*t2_60 - t2_224*t2_68 + t2_23*t2_24 + t2_23*t2_59
        + t2_23*t2_8 - t2_24*t2_26 + t2_25*t2_56 - t2_26*t2_59 - t2_26*t2_8 + t2_28*t2_30 + t2_28*t2_32 + t2_29*t2_89
        + t2_33*t2_34 - t2_33*t2_36 + t2_34*t2_35 - t2_35*t2_36 + t2_37*t2_43 - t2_37*t2_51 - t2_37*t2_75 - t2_4*t2_5
        + t2_43*t2_44 - t2_44*t2_51 - t2_44*t2_75 - t2_54*t2_55 + t2_54*t2_57 - t2_55*t2_86 - t2_56*t2_9 + t2_57*t2_86
        + t2_63*t2_64 + t2_64*t2_67 + t2_64*t2_69 + t2_64*t2_70 + t2_76*t2_81 + t2_81*t2_82 - t2_86*t2_87 - t2_90*t2_95
        - t2_95*t2_96 + t2_97*t2_99)
    cubic_im = (12*A*D*F*cos_1Omega*k_f*t2_0*t2_10*t2_116*t2_13*t2_20*t2_72
        + 12*A*D*F*cos_1Omega*k_t*t2_0*t2_10*t2_116*t2_20*t2_6*t2_72
        + 36*A*D*F*cos_1Omega*t2_0*t2_10*t2_116*t2_14*t2_17*t2_20*t2_72
        + 36*A*D*F*cos_1Omega*t2_0*t2_10*t2_116*t2_16*t2_18*t2_20*t2_72
        + 16*A*D*P*k_f*t2_0*t2_10*t2_116*t2_14*t2_20*t2_25 + 16*A*D*P*k_t*t2_0*t2_10*t2_116*t2_16*t2_20*t2_25
        + 4*A*D*P*t2_0*t2_10*t2_116*t2_13*t2_20*t2_25 + 24*A*D*P*t2_0*t2_10*t2_116*t2_17*t2_18*t2_20*t2_25
        + 4*A*D*P*t2_0*t2_10*t2_116*t2_20*t2_25*t2_6 + 20*A*F*P*k_f*sin_1Omega*t2_0*t2_10*t2_13*t2_20*t2_78*t2_93
        + 4*A*F*P*k_f*t2_0*t2_10*t2_13*t2_20*t2_48*t2_93 + 20*A*F*P*k_t*sin_1Omega*t2_0*t2_10*t2_20*t2_6*t2_78*t2_93
        + 4*A*F*P*k_t*t2_0*t2_10*t2_20*t2_48*t2_6*t2_93 + 60*A*F*P*sin_1Omega*t2_0*t2_10*t2_14*t2_17*t2_20*t2_78*t2_93
        + 60*A*F*P*sin_1Omega*t2_0*t2_10*t2_16*t2_18*t2_20*t2_78*t2_93
        + 12*A*F*P*t2_0*t2_10*t2_14*t2_17*t2_20*t2_48*t2_93 + 12*A*F*P*t2_0*t2_10*t2_16*t2_18*t2_20*t2_48*t2_93
        + 48*A*cos_1Omega*k_f*t2_0*t2_10*t2_14*t2_20*t2_38*t2_48*t2_93
        + 16*A*cos_1Omega*k_f*t2_0*t2_10*t2_14*t2_20*t2_48*t2_83*t2_84
        + 48*A*cos_1Omega*k_t*t2_0*t2_10*t2_16*t2_20*t2_38*t2_48*t2_93
        + 16*A*cos_1Omega*k_t*t2_0*t2_10*t2_16*t2_20*t2_48*t2_83*t2_84
        + 8*A*cos_1Omega*sin_1Omega*t2_0*t2_10*t2_126*t2_13*t2_17*t2_20*t2_93
        + 16*A*cos_1Omega*sin_1Omega*t2_0*t2_10*t2_126*t2_14*t2_16*t2_20*t2_93
        + 8*A*cos_1Omega*sin_1Omega*t2_0*t2_10*t2_126*t2_18*t2_20*t2_6*t2_93
        + 12*A*cos_1Omega*t2_0*t2_10*t2_13*t2_20*t2_38*t2_48*t2_93
        + 4*A*cos_1Omega*t2_0*t2_10*t2_13*t2_20*t2_48*t2_83*t2_84
        + 72*A*cos_1Omega*t2_0*t2_10*t2_17*t2_18*t2_20*t2_38*t2_48*t2_93
        + 24*A*cos_1Omega*t2_0*t2_10*t2_17*t2_18*t2_20*t2_48*t2_83*t2_84
        + 12*A*cos_1Omega*t2_0*t2_10*t2_20*t2_38*t2_48*t2_6*t2_93
        + 4*A*cos_1Omega*t2_0*t2_10*t2_20*t2_48*t2_6*t2_83*t2_84
        + 48*A*k_f*sin_1Omega*t2_0*t2_10*t2_14*t2_20*t2_38*t2_40*t2_93
        + 16*A*k_f*sin_1Omega*t2_0*t2_10*t2_14*t2_20*t2_40*t2_83*t2_84
        + 48*A*k_t*sin_1Omega*t2_0*t2_10*t2_16*t2_20*t2_38*t2_40*t2_93
        + 16*A*k_t*sin_1Omega*t2_0*t2_10*t2_16*t2_20*t2_40*t2_83*t2_84
        + 12*A*sin_1Omega*t2_0*t2_10*t2_13*t2_20*t2_38*t2_40*t2_93
        + 4*A*sin_1Omega*t2_0*t2_10*t2_13*t2_20*t2_40*t2_83*t2_84
        + 72*A*sin_1Omega*t2_0*t2_10*t2_17*t2_18*t2_20*t2_38*t2_40*t2_93
        + 24*A*sin_1Omega*t2_0*t2_10*t2_17*t2_18*t2_20*t2_40*t2_83*t2_84
        + 12*A*sin_1Omega*t2_0*t2_10*t2_20*t2_38*t2_40*t2_6*t2_93
        + 4*A*sin_1Omega*t2_0*t2_10*t2_20*t2_40*t2_6*t2_83*t2_84 + 4*D*F*P*k_f*omega_c*t2_0*t2_10*t2_13*t2_20*t2_40
        + 4*D*F*P*k_t*omega_c*t2_0*t2_10*t2_20*t2_40*t2_6 + 12*D*F*P*omega_c*t2_0*t2_10*t2_14*t2_17*t2_20*t2_40
        + 12*D*F*P*omega_c*t2_0*t2_10*t2_16*t2_18*t2_20*t2_40 + 8*D*k_f*omega_c*t2_0*t2_10*t2_14*t2_20*t2_38*t2_9
        + 8*D*k_f*t2_0*t2_10*t2_101*t2_14*t2_173*t2_20*t2_9 + 8*D*k_t*omega_c*t2_0*t2_10*t2_16*t2_20*t2_38*t2_9
        + 8*D*k_t*t2_0*t2_10*t2_101*t2_16*t2_173*t2_20*t2_9 + 2*D*omega_c*t2_0*t2_10*t2_126*t2_13*t2_17*t2_20*t2_78
        + 4*D*omega_c*t2_0*t2_10*t2_126*t2_14*t2_16*t2_20*t2_78 + 2*D*omega_c*t2_0*t2_10*t2_126*t2_18*t2_20*t2_6*t2_78
        + 2*D*omega_c*t2_0*t2_10*t2_13*t2_20*t2_38*t2_9 + 12*D*omega_c*t2_0*t2_10*t2_17*t2_18*t2_20*t2_38*t2_9
        + 2*D*omega_c*t2_0*t2_10*t2_20*t2_38*t2_6*t2_9 + 2*D*t2_0*t2_10*t2_101*t2_13*t2_173*t2_20*t2_9
        + 12*D*t2_0*t2_10*t2_101*t2_17*t2_173*t2_18*t2_20*t2_9 + 2*D*t2_0*t2_10*t2_101*t2_173*t2_20*t2_6*t2_9
        + 2*F*k_f*sin_1Omega*t2_0*t2_10*t2_13*t2_20*t2_78*t2_84*t2_93
        + 2*F*k_t*sin_1Omega*t2_0*t2_10*t2_20*t2_6*t2_78*t2_84*t2_93
        + 6*F*sin_1Omega*t2_0*t2_10*t2_14*t2_17*t2_20*t2_78*t2_84*t2_93
        + 6*F*sin_1Omega*t2_0*t2_10*t2_16*t2_18*t2_20*t2_78*t2_84*t2_93
        + 16*cos_1Omega*k_f*t2_0*t2_10*t2_14*t2_20*t2_48*t2_52*t2_53
        + 16*cos_1Omega*k_t*t2_0*t2_10*t2_16*t2_20*t2_48*t2_52*t2_53
        + 4*cos_1Omega*t2_0*t2_10*t2_13*t2_20*t2_48*t2_52*t2_53
        + 24*cos_1Omega*t2_0*t2_10*t2_17*t2_18*t2_20*t2_48*t2_52*t2_53
        + 4*cos_1Omega*t2_0*t2_10*t2_20*t2_48*t2_52*t2_53*t2_6
        + 16*k_f*sin_1Omega*t2_0*t2_10*t2_14*t2_20*t2_40*t2_52*t2_53 + 8*k_f*t2_0*t2_10*t2_115*t2_116*t2_14*t2_20*t2_9
        + 16*k_t*sin_1Omega*t2_0*t2_10*t2_16*t2_20*t2_40*t2_52*t2_53 + 8*k_t*t2_0*t2_10*t2_115*t2_116*t2_16*t2_20*t2_9
        + 4*sin_1Omega*t2_0*t2_10*t2_13*t2_20*t2_40*t2_52*t2_53
        + 24*sin_1Omega*t2_0*t2_10*t2_17*t2_18*t2_20*t2_40*t2_52*t2_53
        + 4*sin_1Omega*t2_0*t2_10*t2_20*t2_40*t2_52*t2_53*t2_6 + 2*t2_0*t2_10*t2_115*t2_116*t2_13*t2_20*t2_9
        + 12*t2_0*t2_10*t2_115*t2_116*t2_17*t2_18*t2_20*t2_9 + 2*t2_0*t2_10*t2_115*t2_116*t2_20*t2_6*t2_9
        - t2_110*t2_247 - t2_111*t2_247 - t2_117*t2_25*t2_29 - t2_117*t2_57 - t2_129*t2_159 - t2_130*t2_136*t2_155
        - t2_144*t2_160 - t2_152*t2_158 - t2_161*t2_265 - t2_162*t2_185 - t2_164*t2_265 - t2_164*t2_266 - t2_165*t2_265
        - t2_165*t2_266 - t2_166*t2_265 - t2_166*t2_266 - t2_17*t2_256*t2_96 - t2_174*t2_231 - t2_174*t2_233
        - t2_175*t2_242 - t2_175*t2_243 - t2_175*t2_257 - t2_178*t2_248 - t2_18*t2_256*t2_90 - t2_180*t2_248
        - t2_185*t2_211 - t2_185*t2_212 - t2_189*t2_234 - t2_189*t2_250 - t2_190*t2_234 - t2_190*t2_250 - t2_197*t2_201
        - t2_199*t2_246 - t2_202*t2_263 - t2_203*t2_263 - t2_210*t2_236 - t2_210*t2_238 - t2_210*t2_240 - t2_214*t2_264
        - t2_215*t2_264 - t2_220*t2_258 - t2_222*t2_258 - t2_225*t2_244 - t2_225*t2_264 - t2_226*t2_244 - t2_226*t2_264
        - t2_227*t2_30 - t2_227*t2_32 - t2_229*t2_60 - t2_229*t2_68 - t2_230*t2_60 - t2_230*t2_68 - t2_231*t2_232
        - t2_232*t2_233 - t2_235*t2_37 - t2_235*t2_44 - t2_237*t2_33 - t2_237*t2_35 - t2_239*t2_33 - t2_239*t2_35
        - t2_240*t2_62 - t2_240*t2_66 - t2_241*t2_242 - t2_241*t2_243 - t2_241*t2_257 - t2_245*t2_37 - t2_245*t2_44
        - t2_246*t2_76 - t2_246*t2_82 - t2_247*t2_59 - t2_249*t2_33 - t2_249*t2_35 - t2_251*t2_37 - t2_251*t2_44
        - t2_252*t2_253*t2_6 - t2_252*t2_255*t2_6 - t2_253*t2_254 - t2_254*t2_255 - t2_259*t2_37 - t2_259*t2_44
        - t2_261*t2_61 - t2_261*t2_65 - t2_262*t2_61 - t2_262*t2_65 - t2_267*t2_60 - t2_267*t2_68)
    # projection denominator 2 chi'(i Omega): 35 intermediate terms
    t3_0 = J_A*k_f
    t3_1 = J_A*k_t
    t3_2 = 1/(t3_0 + t3_1)
    t3_3 = cos_2Omega*t3_2
    t3_4 = t3_0*t3_3
    t3_5 = D*t3_4
    t3_6 = 2*tau_c
    t3_7 = t3_1*t3_3
    t3_8 = D*t3_6
    t3_9 = sin_2Omega*t3_2
    t3_10 = omega_c*t3_0
    t3_11 = t3_10*t3_9
    t3_12 = 4*tau_c
    t3_13 = A*t3_12
    t3_14 = omega_c*t3_1
    t3_15 = t3_14*t3_9
    t3_16 = tau_c**2
    t3_17 = 4*t3_16
    t3_18 = P*t3_17
    t3_19 = D*t3_17
    t3_20 = 2*F*k_t*t3_16
    t3_21 = t3_20*t3_4
    t3_22 = t3_0*t3_20*t3_9
    t3_23 = A*t3_4
    t3_24 = omega_c**2*t3_17
    t3_25 = A*t3_24
    t3_26 = t3_8*t3_9
    t3_27 = omega_c*t3_7
    t3_28 = t3_18*t3_9
    t3_29 = cos_2Omega**2
    t3_30 = t3_12*t3_2
    t3_31 = t3_10*t3_30
    t3_32 = t3_14*t3_30
    t3_33 = sin_2Omega**2
    t3_34 = t3_25*t3_9
    denominator_re = (-cos_1Omega*t3_21 - sin_1Omega*t3_22 + t3_11*t3_13 - t3_11*t3_19 + t3_13*t3_15 - t3_15*t3_19
        - t3_18*t3_4 - t3_18*t3_7 + t3_23*t3_24 + t3_25*t3_7 + t3_5*t3_6 + t3_7*t3_8)
    denominator_im = (cos_1Omega*t3_22 + omega_c*t3_12*t3_23 - omega_c*t3_17*t3_5 - sin_1Omega*t3_21 - t3_0*t3_26
        + t3_0*t3_28 - t3_0*t3_34 - t3_1*t3_26 + t3_1*t3_28 - t3_1*t3_34 + t3_13*t3_27 - t3_19*t3_27 + t3_29*t3_31
        + t3_29*t3_32 + t3_31*t3_33 + t3_32*t3_33)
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

    Inputs: p, A, M_f_1, phi_2, dphi_2, ddphi_2.  Outputs: Q.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    M_f_1 = ca.SX.sym("M_f_1")
    phi_2 = ca.SX.sym("phi_2")
    dphi_2 = ca.SX.sym("dphi_2")
    ddphi_2 = ca.SX.sym("ddphi_2")
    J_A = p[3]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 0 intermediate terms
    r_Q = alpha*ca.tanh(J_A*(A*ddphi_2 + D*dphi_2 + F*M_f_1 + P*phi_2)/alpha)
    return ca.Function(
        "control_torque",
        [p, A, M_f_1, phi_2, dphi_2, ddphi_2],
        [r_Q],
        ["p", "A", "M_f_1", "phi_2", "dphi_2", "ddphi_2"],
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

    Inputs: p, A, phi_0, phi_1, phi_2, dphi_2, ddphi_2.  Outputs: phi_ddot.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    phi_0 = ca.SX.sym("phi_0")
    phi_1 = ca.SX.sym("phi_1")
    phi_2 = ca.SX.sym("phi_2")
    dphi_2 = ca.SX.sym("dphi_2")
    ddphi_2 = ca.SX.sym("ddphi_2")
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
    u3 = alpha*ca.tanh(J_A*(A*ddphi_2 + D*dphi_2 + F*phi_1*u0*u1 + P*phi_2)/alpha)
    r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A
    return ca.Function(
        "rhs",
        [p, A, phi_0, phi_1, phi_2, dphi_2, ddphi_2],
        [r_phi_ddot],
        ["p", "A", "phi_0", "phi_1", "phi_2", "dphi_2", "ddphi_2"],
        ["phi_ddot"],
    )


def rhs_jacobian() -> ca.Function:
    """phi'' and its Jacobian in the current and delayed states.

    Equation: analogue of (3) with (4), (5).
    The value and its exact partial derivatives (SymPy).

    Inputs: p, A, phi_0, phi_1, phi_2, dphi_2, ddphi_2.  Outputs: phi_ddot, d_phi_0, d_phi_1, d_phi_2, d_dphi_2,
    d_ddphi_2.
    """
    p = ca.SX.sym("p", 9)
    A = ca.SX.sym("A")
    phi_0 = ca.SX.sym("phi_0")
    phi_1 = ca.SX.sym("phi_1")
    phi_2 = ca.SX.sym("phi_2")
    dphi_2 = ca.SX.sym("dphi_2")
    ddphi_2 = ca.SX.sym("ddphi_2")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 13 intermediate terms
    u0 = k_f*k_t
    u1 = ca.sin(phi_0)
    u2 = 1/(k_f + k_t)
    u3 = F*u2
    u4 = ca.tanh(J_A*(A*ddphi_2 + D*dphi_2 + P*phi_2 + phi_1*u0*u3)/alpha)
    u5 = alpha*u4
    u6 = u2/J_A
    u7 = l*mg*ca.cos(phi_0)
    u8 = J_A*(1 - u4**2)
    u9 = u3*u8
    u10 = P*u8
    u11 = D*u8
    u12 = A*u8
    r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0)
    r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0)
    r_d_phi_1 = u6*(-k_f**2*k_t*u9 - k_f*k_t**2*u9)
    r_d_phi_2 = u6*(-k_f*u10 - k_t*u10)
    r_d_dphi_2 = u6*(-k_f*u11 - k_t*u11)
    r_d_ddphi_2 = u6*(-k_f*u12 - k_t*u12)
    return ca.Function(
        "rhs_jacobian",
        [p, A, phi_0, phi_1, phi_2, dphi_2, ddphi_2],
        [r_phi_ddot, r_d_phi_0, r_d_phi_1, r_d_phi_2, r_d_dphi_2, r_d_ddphi_2],
        ["p", "A", "phi_0", "phi_1", "phi_2", "dphi_2", "ddphi_2"],
        ["phi_ddot", "d_phi_0", "d_phi_1", "d_phi_2", "d_dphi_2", "d_ddphi_2"],
    )


def scaled_rhs() -> ca.Function:
    """Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time T = t/tau.

    Equation: analogue of (22).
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


def scaled_rhs_jacobian() -> ca.Function:
    """d^2phi/dT^2 in scaled time and its Jacobian in the states and tau.

    Equation: analogue of (22).
    The value and its exact partial derivatives (SymPy).

    Inputs: p, A, x_0, x_1, x_2, v_2, w_2, tau.  Outputs: x_ddot, d_x_0, d_x_1, d_x_2, d_v_2, d_w_2, d_tau.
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
    # output terms: 30 intermediate terms
    u0 = k_f*k_t
    u1 = l*mg
    u2 = u1*ca.sin(x_0)
    u3 = k_f + k_t
    u4 = D*u3*v_2
    u5 = tau**2
    u6 = F*u0*x_1
    u7 = P*u3*x_2
    u8 = A*u3*w_2 + tau*u4 + u5*u6 + u5*u7
    u9 = 1/u3
    u10 = 1/alpha
    u11 = J_A/u5
    u12 = u10*u11*u9
    u13 = ca.tanh(u12*u8)
    u14 = alpha*u13
    u15 = k_f*u14 - k_f*u2 + k_t*u14 - k_t*u2 + u0*x_0
    u16 = 1/J_A
    u17 = u16*u5*u9
    u18 = u1*ca.cos(x_0)
    u19 = 1 - u13**2
    u20 = k_f*u19
    u21 = J_A*u20
    u22 = F*u9
    u23 = k_t*u19
    u24 = J_A*u23
    u25 = J_A*P
    u26 = D/tau
    u27 = A*u11
    u28 = 2*tau
    u29 = alpha*(-2*J_A*u10*u8*u9/tau**3 + u12*(u28*u6 + u28*u7 + u4))
    r_x_ddot = -u15*u17
    r_d_x_0 = -u17*(k_f*k_t - k_f*u18 - k_t*u18)
    r_d_x_1 = -u17*(k_f**2*u22*u24 + k_t**2*u21*u22)
    r_d_x_2 = -u17*(u20*u25 + u23*u25)
    r_d_v_2 = -u17*(u21*u26 + u24*u26)
    r_d_w_2 = -u17*(u20*u27 + u23*u27)
    r_d_tau = -u15*u16*u28*u9 - u17*(u20*u29 + u23*u29)
    return ca.Function(
        "scaled_rhs_jacobian",
        [p, A, x_0, x_1, x_2, v_2, w_2, tau],
        [r_x_ddot, r_d_x_0, r_d_x_1, r_d_x_2, r_d_v_2, r_d_w_2, r_d_tau],
        ["p", "A", "x_0", "x_1", "x_2", "v_2", "w_2", "tau"],
        ["x_ddot", "d_x_0", "d_x_1", "d_x_2", "d_v_2", "d_w_2", "d_tau"],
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
