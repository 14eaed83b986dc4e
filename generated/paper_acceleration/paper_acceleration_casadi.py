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
    # cos wt, sin wt, wt = omega*tau: 1 intermediate terms
    t0_0 = omega*tau
    cos_1wt = ca.cos(t0_0)
    sin_1wt = ca.sin(t0_0)
    # harmonics cos(k wt), sin(k wt): parts of (cos wt + i sin wt)^k: 0 intermediate terms
    cos_2wt = cos_1wt**2 - sin_1wt**2
    sin_2wt = 2*cos_1wt*sin_1wt
    # output terms: 16 intermediate terms
    u0 = omega**2
    u1 = A*u0
    u2 = cos_2wt*u1
    u3 = 1/J_A
    u4 = 1/(k_f + k_t)
    u5 = P*sin_2wt
    u6 = D*cos_2wt
    u7 = F*k_f*k_t*u4
    u8 = sin_1wt*u7
    u9 = 2*omega
    u10 = A*u9
    u11 = 2*tau
    u12 = 2*P
    u13 = D*u9
    u14 = cos_1wt*u13 + 2*sin_1wt*u1 - sin_1wt*u12
    u15 = 2*A*cos_1wt*u0 - cos_1wt*u12 - sin_1wt*u13 - u7
    r_value_re = D*omega*sin_2wt + F*cos_1wt*k_f*k_t*u4 + P*cos_2wt - k_t**2*u3*u4 - u0 - u2 - u3*(-k_t + l*mg)
    r_value_im = omega*u6 + sin_2wt*u1 - u5 - u8
    r_d_omega_re = 2*A*sin_2wt*tau*u0 + 2*D*cos_2wt*omega*tau + D*sin_2wt - cos_2wt*u10 - tau*u8 - u11*u5 - u9
    r_d_omega_im = -D*sin_2wt*tau*u9 - P*cos_2wt*u11 - cos_1wt*tau*u7 + sin_2wt*u10 + u11*u2 + u6
    r_d_tau_re = omega*(cos_1wt*u14 + sin_1wt*u15)
    r_d_tau_im = omega*(cos_1wt*u15 - sin_1wt*u14)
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
    # coefficient of R'(T_1) in the secular terms (31): 41 intermediate terms
    t2_0 = D*tau_c
    t2_1 = k_f**2
    t2_2 = k_t**2
    t2_3 = k_f*k_t
    t2_4 = 2*t2_3
    t2_5 = 1/(t2_1 + t2_2 + t2_4)
    t2_6 = cos_2Omega*t2_5
    t2_7 = t2_1*t2_6
    t2_8 = t2_0*t2_2
    t2_9 = t2_0*t2_4
    t2_10 = sin_2Omega*t2_5
    t2_11 = omega_c*t2_10
    t2_12 = 4*t2_3
    t2_13 = t2_12*tau_c
    t2_14 = t2_1*t2_10
    t2_15 = 2*omega_c
    t2_16 = t2_15*tau_c
    t2_17 = A*t2_16
    t2_18 = t2_17*t2_2
    t2_19 = tau_c**2
    t2_20 = P*t2_19
    t2_21 = t2_12*t2_20
    t2_22 = 2*t2_20
    t2_23 = t2_2*t2_22
    t2_24 = t2_12*t2_19
    t2_25 = D*t2_24
    t2_26 = D*t2_15
    t2_27 = t2_14*t2_19
    t2_28 = t2_19*t2_2
    t2_29 = t2_10*t2_28
    t2_30 = F*t2_5
    t2_31 = cos_1Omega*t2_30
    t2_32 = k_f*t2_28
    t2_33 = k_t*t2_1*t2_19
    t2_34 = A*t2_6
    t2_35 = omega_c**2
    t2_36 = t2_24*t2_35
    t2_37 = t2_19*t2_7
    t2_38 = 2*A*t2_35
    t2_39 = t2_28*t2_6
    t2_40 = sin_1Omega*t2_30
    rdot_re = (A*t2_11*t2_13 + t2_0*t2_7 + t2_10*t2_18 - t2_11*t2_25 + t2_14*t2_17 - t2_21*t2_6 - t2_22*t2_7
        - t2_23*t2_6 - t2_26*t2_27 - t2_26*t2_29 - t2_31*t2_32 - t2_31*t2_33 + t2_34*t2_36 + t2_37*t2_38 + t2_38*t2_39
        + t2_6*t2_8 + t2_6*t2_9)
    rdot_im = (-A*t2_10*t2_36 + omega_c*t2_13*t2_34 - omega_c*t2_25*t2_6 - t2_0*t2_14 + t2_10*t2_21 + t2_10*t2_23
        - t2_10*t2_8 - t2_10*t2_9 + t2_14*t2_22 + t2_16 + t2_17*t2_7 + t2_18*t2_6 - t2_26*t2_37 - t2_26*t2_39
        - t2_27*t2_38 - t2_29*t2_38 + t2_32*t2_40 + t2_33*t2_40)
    # coefficient of mu_1 R (the linear part): 50 intermediate terms
    t3_0 = 1/(J_A*k_f + J_A*k_t)
    t3_1 = 2*k_f
    t3_2 = l*mg*t3_0*tau_c
    t3_3 = k_f**2
    t3_4 = k_t**2
    t3_5 = 1/(k_t*t3_1 + t3_3 + t3_4)
    t3_6 = omega_c**2
    t3_7 = A*t3_6
    t3_8 = cos_2Omega*t3_7
    t3_9 = 4*t3_5
    t3_10 = k_f*tau_c
    t3_11 = t3_3*tau_c
    t3_12 = 2*t3_8
    t3_13 = t3_4*tau_c
    t3_14 = P*tau_c
    t3_15 = cos_2Omega*t3_14
    t3_16 = k_f**4
    t3_17 = k_t**4
    t3_18 = k_t**3
    t3_19 = k_f*t3_18
    t3_20 = k_f**3
    t3_21 = k_t*t3_20
    t3_22 = t3_3*t3_4
    t3_23 = 1/(t3_16 + t3_17 + 4*t3_19 + 4*t3_21 + 6*t3_22)
    t3_24 = 2*t3_23
    t3_25 = t3_16*t3_24
    t3_26 = t3_17*t3_24
    t3_27 = t3_25*tau_c
    t3_28 = D*omega_c
    t3_29 = sin_2Omega*t3_28
    t3_30 = t3_26*tau_c
    t3_31 = F*cos_1Omega
    t3_32 = t3_23*t3_31
    t3_33 = t3_15*t3_23
    t3_34 = 8*t3_33
    t3_35 = t3_23*tau_c
    t3_36 = t3_29*t3_35
    t3_37 = 8*t3_36
    t3_38 = 6*t3_32
    t3_39 = 12*t3_22
    t3_40 = sin_2Omega*t3_14
    t3_41 = t3_3*t3_9
    t3_42 = t3_4*t3_9
    t3_43 = F*sin_1Omega
    t3_44 = cos_2Omega*t3_28
    t3_45 = 8*t3_35
    t3_46 = t3_44*t3_45
    t3_47 = sin_2Omega*t3_7
    t3_48 = t3_45*t3_47
    t3_49 = t3_35*t3_39
    mu_re = (8*A*cos_2Omega*k_f*t3_18*t3_23*t3_6*tau_c + 8*A*cos_2Omega*k_t*t3_20*t3_23*t3_6*tau_c
        + 2*A*cos_2Omega*t3_16*t3_23*t3_6*tau_c + 2*A*cos_2Omega*t3_17*t3_23*t3_6*tau_c
        + 12*A*cos_2Omega*t3_23*t3_3*t3_4*t3_6*tau_c + 6*D*k_f*k_t*omega_c*sin_2Omega*t3_5*tau_c
        + 3*D*omega_c*sin_2Omega*t3_3*t3_5*tau_c + 3*D*omega_c*sin_2Omega*t3_4*t3_5*tau_c
        + 4*F*cos_1Omega*k_f*t3_4*t3_5*tau_c + 4*F*cos_1Omega*k_t*t3_3*t3_5*tau_c + 8*P*cos_2Omega*k_f*k_t*t3_5*tau_c
        + 4*P*cos_2Omega*t3_3*t3_5*tau_c + 4*P*cos_2Omega*t3_4*t3_5*tau_c + 2*k_f*k_t*t3_0*tau_c - k_t*t3_10*t3_8*t3_9
        - 2*k_t*t3_2 - k_t*t3_27*t3_31 - t3_1*t3_17*t3_32*tau_c - t3_1*t3_2 - t3_11*t3_12*t3_5 - t3_11*t3_18*t3_38
        - t3_12*t3_13*t3_5 - t3_13*t3_20*t3_38 - t3_15*t3_25 - t3_15*t3_26 - t3_19*t3_34 - t3_19*t3_37 - t3_21*t3_34
        - t3_21*t3_37 - t3_27*t3_29 - t3_29*t3_30 - t3_33*t3_39 - t3_36*t3_39)
    mu_im = (4*A*k_f*k_t*sin_2Omega*t3_5*t3_6*tau_c + 2*A*sin_2Omega*t3_3*t3_5*t3_6*tau_c
        + 2*A*sin_2Omega*t3_4*t3_5*t3_6*tau_c + 6*D*cos_2Omega*k_f*k_t*omega_c*t3_5*tau_c
        + 3*D*cos_2Omega*omega_c*t3_3*t3_5*tau_c + 3*D*cos_2Omega*omega_c*t3_4*t3_5*tau_c
        + 2*F*k_f*sin_1Omega*t3_17*t3_23*tau_c + 2*F*k_t*sin_1Omega*t3_16*t3_23*tau_c
        + 6*F*sin_1Omega*t3_18*t3_23*t3_3*tau_c + 6*F*sin_1Omega*t3_20*t3_23*t3_4*tau_c
        + 8*P*k_f*sin_2Omega*t3_18*t3_23*tau_c + 8*P*k_t*sin_2Omega*t3_20*t3_23*tau_c + 2*P*sin_2Omega*t3_16*t3_23*tau_c
        + 2*P*sin_2Omega*t3_17*t3_23*tau_c + 12*P*sin_2Omega*t3_23*t3_3*t3_4*tau_c - 8*k_f*k_t*t3_40*t3_5
        - k_t*t3_41*t3_43*tau_c - t3_10*t3_42*t3_43 - t3_19*t3_46 - t3_19*t3_48 - t3_21*t3_46 - t3_21*t3_48
        - t3_27*t3_44 - t3_27*t3_47 - t3_30*t3_44 - t3_30*t3_47 - t3_40*t3_41 - t3_40*t3_42 - t3_44*t3_49 - t3_47*t3_49)
    # coefficient of R^2 conj(R) (the cubic form): 133 intermediate terms
    t4_0 = tau_c**2
    t4_1 = 2*J_A
    t4_2 = 1/(k_f*t4_1 + k_t*t4_1)
    t4_3 = k_f**4
    t4_4 = P**3
    t4_5 = J_A**2
    t4_6 = alpha**2
    t4_7 = k_t**4
    t4_8 = 4*t4_6
    t4_9 = k_t**3
    t4_10 = k_f*t4_9
    t4_11 = k_f**3
    t4_12 = k_t*t4_11
    t4_13 = k_t**2
    t4_14 = k_f**2
    t4_15 = 6*t4_14
    t4_16 = t4_13*t4_15
    t4_17 = 1/(t4_10*t4_8 + t4_12*t4_8 + t4_16*t4_6 + t4_3*t4_6 + t4_6*t4_7)
    t4_18 = t4_17*t4_5
    t4_19 = t4_0*t4_18
    t4_20 = cos_2Omega*t4_19*t4_4
    t4_21 = 4*t4_20
    t4_22 = t4_19*t4_3
    t4_23 = sin_2Omega*t4_22
    t4_24 = D*t4_23
    t4_25 = P**2
    t4_26 = omega_c*t4_25
    t4_27 = t4_19*t4_7
    t4_28 = sin_2Omega*t4_27
    t4_29 = D*t4_28
    t4_30 = F*t4_25
    t4_31 = t4_18*t4_30
    t4_32 = cos_3Omega*t4_31
    t4_33 = k_f*t4_0*t4_7
    t4_34 = k_t*t4_0*t4_3
    t4_35 = omega_c**3
    t4_36 = D**3*t4_35
    t4_37 = F**2
    t4_38 = P*t4_37
    t4_39 = t4_14*t4_27
    t4_40 = t4_13*t4_22
    t4_41 = F**3
    t4_42 = cos_1Omega*t4_41
    t4_43 = 2*t4_31
    t4_44 = cos_1Omega*t4_33
    t4_45 = F*t4_18
    t4_46 = sin_3Omega*t4_45
    t4_47 = t4_33*t4_46
    t4_48 = D*omega_c
    t4_49 = 2*P*t4_48
    t4_50 = t4_34*t4_46
    t4_51 = A**3
    t4_52 = omega_c**6
    t4_53 = 2*t4_38
    t4_54 = t4_19*t4_9
    t4_55 = t4_11*t4_54
    t4_56 = A**2
    t4_57 = omega_c**5*t4_56
    t4_58 = D**2
    t4_59 = cos_2Omega*t4_22
    t4_60 = omega_c**2
    t4_61 = P*t4_60
    t4_62 = cos_2Omega*t4_27
    t4_63 = D*t4_26
    t4_64 = t4_10*t4_19
    t4_65 = 4*sin_2Omega
    t4_66 = t4_64*t4_65
    t4_67 = t4_12*t4_19
    t4_68 = t4_65*t4_67
    t4_69 = omega_c**4
    t4_70 = t4_56*t4_69
    t4_71 = P*t4_70
    t4_72 = sin_2Omega*t4_36
    t4_73 = 4*t4_72
    t4_74 = cos_1Omega*t4_30
    t4_75 = t4_15*t4_54
    t4_76 = t4_13*t4_19
    t4_77 = t4_11*t4_76
    t4_78 = 6*t4_77
    t4_79 = t4_14*t4_54
    t4_80 = 3*cos_3Omega*t4_30
    t4_81 = t4_14*t4_62
    t4_82 = 4*cos_2Omega
    t4_83 = t4_13*t4_59
    t4_84 = cos_3Omega*t4_45
    t4_85 = t4_33*t4_84
    t4_86 = t4_34*t4_84
    t4_87 = F*sin_3Omega
    t4_88 = t4_75*t4_87
    t4_89 = P*t4_48
    t4_90 = t4_78*t4_87
    t4_91 = D*t4_57
    t4_92 = 2*t4_45
    t4_93 = t4_44*t4_92
    t4_94 = cos_1Omega*t4_34
    t4_95 = cos_2Omega*t4_71
    t4_96 = 12*t4_95
    t4_97 = t4_37*t4_39
    t4_98 = 2*sin_2Omega
    t4_99 = t4_37*t4_55
    t4_100 = t4_48*t4_99
    t4_101 = t4_37*t4_40
    t4_102 = t4_16*t4_19
    t4_103 = sin_2Omega*t4_102
    t4_104 = t4_58*t4_60
    t4_105 = t4_58*t4_61
    t4_106 = t4_105*t4_82
    t4_107 = F*cos_1Omega
    t4_108 = t4_107*t4_70
    t4_109 = 3*F
    t4_110 = cos_3Omega*t4_109*t4_70
    t4_111 = 18*t4_14*t4_76
    t4_112 = t4_104*t4_107
    t4_113 = cos_2Omega*t4_102
    t4_114 = t4_51*t4_52
    t4_115 = A*t4_58*t4_69
    t4_116 = t4_64*t4_82
    t4_117 = t4_67*t4_82
    t4_118 = A*t4_60
    t4_119 = t4_118*t4_25
    t4_120 = 3*t4_119
    t4_121 = sin_2Omega*t4_114
    t4_122 = 4*t4_121
    t4_123 = t4_36*t4_82
    t4_124 = t4_104*t4_46
    t4_125 = P*t4_118
    t4_126 = 4*t4_125*t4_45
    t4_127 = 2*P*t4_118
    t4_128 = F*cos_3Omega*t4_89
    t4_129 = sin_2Omega*t4_119
    t4_130 = 2*t4_37*t4_48
    t4_131 = 12*F*sin_1Omega*t4_125
    t4_132 = sin_3Omega*t4_104*t4_109
    cubic_re = (2*A*D*F*k_f*sin_3Omega*t4_0*t4_17*t4_35*t4_5*t4_7 + 2*A*D*F*k_t*sin_3Omega*t4_0*t4_17*t4_3*t4_35*t4_5
        + 6*A*D*F*sin_3Omega*t4_0*t4_11*t4_13*t4_17*t4_35*t4_5 + 6*A*D*F*sin_3Omega*t4_0*t4_14*t4_17*t4_35*t4_5*t4_9
        + 8*A*D*P*k_f*sin_2Omega*t4_0*t4_17*t4_35*t4_5*t4_9 + 8*A*D*P*k_t*sin_2Omega*t4_0*t4_11*t4_17*t4_35*t4_5
        + 12*A*D*P*sin_2Omega*t4_0*t4_13*t4_14*t4_17*t4_35*t4_5 + 2*A*D*P*sin_2Omega*t4_0*t4_17*t4_3*t4_35*t4_5
        + 2*A*D*P*sin_2Omega*t4_0*t4_17*t4_35*t4_5*t4_7 + 4*A*F*P*cos_1Omega*k_f*t4_0*t4_17*t4_5*t4_60*t4_7
        + 4*A*F*P*cos_1Omega*k_t*t4_0*t4_17*t4_3*t4_5*t4_60 + 12*A*F*P*cos_1Omega*t4_0*t4_11*t4_13*t4_17*t4_5*t4_60
        + 12*A*F*P*cos_1Omega*t4_0*t4_14*t4_17*t4_5*t4_60*t4_9 + 2*A*F*P*cos_3Omega*k_f*t4_0*t4_17*t4_5*t4_60*t4_7
        + 2*A*F*P*cos_3Omega*k_t*t4_0*t4_17*t4_3*t4_5*t4_60 + 6*A*F*P*cos_3Omega*t4_0*t4_11*t4_13*t4_17*t4_5*t4_60
        + 6*A*F*P*cos_3Omega*t4_0*t4_14*t4_17*t4_5*t4_60*t4_9 + 12*A*cos_2Omega*k_f*t4_0*t4_17*t4_25*t4_5*t4_60*t4_9
        + 4*A*cos_2Omega*k_f*t4_0*t4_17*t4_5*t4_58*t4_69*t4_9 + 12*A*cos_2Omega*k_t*t4_0*t4_11*t4_17*t4_25*t4_5*t4_60
        + 4*A*cos_2Omega*k_t*t4_0*t4_11*t4_17*t4_5*t4_58*t4_69 + 4*A*cos_2Omega*t4_0*t4_11*t4_17*t4_37*t4_5*t4_60*t4_9
        + 18*A*cos_2Omega*t4_0*t4_13*t4_14*t4_17*t4_25*t4_5*t4_60
        + 6*A*cos_2Omega*t4_0*t4_13*t4_14*t4_17*t4_5*t4_58*t4_69 + 2*A*cos_2Omega*t4_0*t4_13*t4_17*t4_3*t4_37*t4_5*t4_60
        + 2*A*cos_2Omega*t4_0*t4_14*t4_17*t4_37*t4_5*t4_60*t4_7 + 3*A*cos_2Omega*t4_0*t4_17*t4_25*t4_3*t4_5*t4_60
        + 3*A*cos_2Omega*t4_0*t4_17*t4_25*t4_5*t4_60*t4_7 + A*cos_2Omega*t4_0*t4_17*t4_3*t4_5*t4_58*t4_69
        + A*cos_2Omega*t4_0*t4_17*t4_5*t4_58*t4_69*t4_7 + 2*A*t4_0*t4_11*t4_17*t4_37*t4_5*t4_60*t4_9
        + A*t4_0*t4_13*t4_17*t4_3*t4_37*t4_5*t4_60 + A*t4_0*t4_14*t4_17*t4_37*t4_5*t4_60*t4_7
        + F*cos_3Omega*k_f*t4_0*t4_17*t4_5*t4_58*t4_60*t4_7 + F*cos_3Omega*k_t*t4_0*t4_17*t4_3*t4_5*t4_58*t4_60
        + 3*F*cos_3Omega*t4_0*t4_11*t4_13*t4_17*t4_5*t4_58*t4_60 + 3*F*cos_3Omega*t4_0*t4_14*t4_17*t4_5*t4_58*t4_60*t4_9
        - cos_1Omega*t4_34*t4_43 + 4*cos_2Omega*k_f*t4_0*t4_17*t4_5*t4_51*t4_52*t4_9
        + 4*cos_2Omega*k_t*t4_0*t4_11*t4_17*t4_5*t4_51*t4_52 + 6*cos_2Omega*t4_0*t4_13*t4_14*t4_17*t4_5*t4_51*t4_52
        + cos_2Omega*t4_0*t4_17*t4_3*t4_5*t4_51*t4_52 + cos_2Omega*t4_0*t4_17*t4_5*t4_51*t4_52*t4_7 + k_f*l*mg*t4_0*t4_2
        + k_t*l*mg*t4_0*t4_2 - t4_10*t4_21 - t4_100*t4_65 - t4_101*t4_48*t4_98 - t4_102*t4_72 - t4_103*t4_63
        - t4_103*t4_91 - t4_104*t4_92*t4_94 - t4_104*t4_93 - t4_105*t4_113 - t4_106*t4_64 - t4_106*t4_67 - t4_108*t4_75
        - t4_108*t4_78 - t4_11*t4_27*t4_42 - t4_110*t4_77 - t4_110*t4_79 - t4_111*t4_95 - t4_112*t4_75 - t4_112*t4_78
        - t4_12*t4_21 - t4_16*t4_20 - t4_20*t4_3 - t4_20*t4_7 - t4_22*t4_42*t4_9 - t4_23*t4_36 - t4_24*t4_26
        - t4_24*t4_57 - t4_26*t4_29 - t4_28*t4_36 - t4_29*t4_57 - t4_32*t4_33 - t4_32*t4_34 - t4_38*t4_39 - t4_38*t4_40
        - t4_38*t4_55*t4_82 - t4_43*t4_44 - t4_47*t4_49 - t4_48*t4_97*t4_98 - t4_49*t4_50 - t4_53*t4_55 - t4_53*t4_81
        - t4_53*t4_83 - t4_58*t4_59*t4_61 - t4_58*t4_61*t4_62 - 3*t4_59*t4_71 - 3*t4_62*t4_71 - t4_63*t4_66
        - t4_63*t4_68 - t4_64*t4_73 - t4_64*t4_96 - t4_66*t4_91 - t4_67*t4_73 - t4_67*t4_96 - t4_68*t4_91 - t4_70*t4_85
        - t4_70*t4_86 - t4_70*t4_92*t4_94 - t4_70*t4_93 - t4_74*t4_75 - t4_74*t4_78 - t4_77*t4_80 - t4_79*t4_80
        - t4_88*t4_89 - t4_89*t4_90)
    cubic_im = (2*A*D*F*cos_3Omega*k_f*t4_0*t4_17*t4_35*t4_5*t4_7 + 2*A*D*F*cos_3Omega*k_t*t4_0*t4_17*t4_3*t4_35*t4_5
        + 6*A*D*F*cos_3Omega*t4_0*t4_11*t4_13*t4_17*t4_35*t4_5 + 6*A*D*F*cos_3Omega*t4_0*t4_14*t4_17*t4_35*t4_5*t4_9
        + 8*A*D*P*cos_2Omega*k_f*t4_0*t4_17*t4_35*t4_5*t4_9 + 8*A*D*P*cos_2Omega*k_t*t4_0*t4_11*t4_17*t4_35*t4_5
        + 12*A*D*P*cos_2Omega*t4_0*t4_13*t4_14*t4_17*t4_35*t4_5 + 2*A*D*P*cos_2Omega*t4_0*t4_17*t4_3*t4_35*t4_5
        + 2*A*D*P*cos_2Omega*t4_0*t4_17*t4_35*t4_5*t4_7 + 2*D*omega_c*t4_0*t4_11*t4_17*t4_37*t4_5*t4_9
        + D*omega_c*t4_0*t4_13*t4_17*t4_3*t4_37*t4_5 + D*omega_c*t4_0*t4_14*t4_17*t4_37*t4_5*t4_7
        + 2*F*k_f*sin_1Omega*t4_0*t4_17*t4_25*t4_5*t4_7 + 2*F*k_f*sin_1Omega*t4_0*t4_17*t4_5*t4_56*t4_69*t4_7
        + 2*F*k_f*sin_1Omega*t4_0*t4_17*t4_5*t4_58*t4_60*t4_7 + F*k_f*sin_3Omega*t4_0*t4_17*t4_25*t4_5*t4_7
        + F*k_f*sin_3Omega*t4_0*t4_17*t4_5*t4_56*t4_69*t4_7 + 2*F*k_t*sin_1Omega*t4_0*t4_17*t4_25*t4_3*t4_5
        + 2*F*k_t*sin_1Omega*t4_0*t4_17*t4_3*t4_5*t4_56*t4_69 + 2*F*k_t*sin_1Omega*t4_0*t4_17*t4_3*t4_5*t4_58*t4_60
        + F*k_t*sin_3Omega*t4_0*t4_17*t4_25*t4_3*t4_5 + F*k_t*sin_3Omega*t4_0*t4_17*t4_3*t4_5*t4_56*t4_69
        + 6*F*sin_1Omega*t4_0*t4_11*t4_13*t4_17*t4_25*t4_5 + 6*F*sin_1Omega*t4_0*t4_11*t4_13*t4_17*t4_5*t4_56*t4_69
        + 6*F*sin_1Omega*t4_0*t4_11*t4_13*t4_17*t4_5*t4_58*t4_60 + 6*F*sin_1Omega*t4_0*t4_14*t4_17*t4_25*t4_5*t4_9
        + 6*F*sin_1Omega*t4_0*t4_14*t4_17*t4_5*t4_56*t4_69*t4_9 + 6*F*sin_1Omega*t4_0*t4_14*t4_17*t4_5*t4_58*t4_60*t4_9
        + 3*F*sin_3Omega*t4_0*t4_11*t4_13*t4_17*t4_25*t4_5 + 3*F*sin_3Omega*t4_0*t4_11*t4_13*t4_17*t4_5*t4_56*t4_69
        + 3*F*sin_3Omega*t4_0*t4_14*t4_17*t4_25*t4_5*t4_9 + 3*F*sin_3Omega*t4_0*t4_14*t4_17*t4_5*t4_56*t4_69*t4_9
        + 12*P*k_f*sin_2Omega*t4_0*t4_17*t4_5*t4_56*t4_69*t4_9 + 4*P*k_f*sin_2Omega*t4_0*t4_17*t4_5*t4_58*t4_60*t4_9
        + 12*P*k_t*sin_2Omega*t4_0*t4_11*t4_17*t4_5*t4_56*t4_69 + 4*P*k_t*sin_2Omega*t4_0*t4_11*t4_17*t4_5*t4_58*t4_60
        + 4*P*sin_2Omega*t4_0*t4_11*t4_17*t4_37*t4_5*t4_9 + 18*P*sin_2Omega*t4_0*t4_13*t4_14*t4_17*t4_5*t4_56*t4_69
        + 6*P*sin_2Omega*t4_0*t4_13*t4_14*t4_17*t4_5*t4_58*t4_60 + 2*P*sin_2Omega*t4_0*t4_13*t4_17*t4_3*t4_37*t4_5
        + 2*P*sin_2Omega*t4_0*t4_14*t4_17*t4_37*t4_5*t4_7 + 3*P*sin_2Omega*t4_0*t4_17*t4_3*t4_5*t4_56*t4_69
        + P*sin_2Omega*t4_0*t4_17*t4_3*t4_5*t4_58*t4_60 + 3*P*sin_2Omega*t4_0*t4_17*t4_5*t4_56*t4_69*t4_7
        + P*sin_2Omega*t4_0*t4_17*t4_5*t4_58*t4_60*t4_7 + 4*k_f*sin_2Omega*t4_0*t4_17*t4_4*t4_5*t4_9
        + 4*k_t*sin_2Omega*t4_0*t4_11*t4_17*t4_4*t4_5 + sin_1Omega*t4_0*t4_11*t4_17*t4_41*t4_5*t4_7
        + sin_1Omega*t4_0*t4_17*t4_3*t4_41*t4_5*t4_9 - sin_1Omega*t4_126*t4_33 - sin_1Omega*t4_126*t4_34
        + 6*sin_2Omega*t4_0*t4_13*t4_14*t4_17*t4_4*t4_5 + sin_2Omega*t4_0*t4_17*t4_3*t4_4*t4_5
        + sin_2Omega*t4_0*t4_17*t4_4*t4_5*t4_7 - t4_100*t4_82 - t4_101*t4_118*t4_98 - t4_102*t4_121 - t4_103*t4_115
        - t4_111*t4_129 - t4_113*t4_36 - t4_113*t4_63 - t4_113*t4_91 - t4_114*t4_23 - t4_114*t4_28 - t4_115*t4_23
        - t4_115*t4_28 - t4_115*t4_66 - t4_115*t4_68 - t4_116*t4_63 - t4_116*t4_91 - t4_117*t4_63 - t4_117*t4_91
        - t4_118*t4_65*t4_99 - t4_118*t4_97*t4_98 - t4_120*t4_23 - t4_120*t4_28 - t4_122*t4_64 - t4_122*t4_67
        - t4_123*t4_64 - t4_123*t4_67 - t4_124*t4_33 - t4_124*t4_34 - t4_125*t4_88 - t4_125*t4_90 - t4_127*t4_47
        - t4_127*t4_50 - t4_128*t4_75 - t4_128*t4_78 - 12*t4_129*t4_64 - 12*t4_129*t4_67 - t4_130*t4_81 - t4_130*t4_83
        - t4_131*t4_77 - t4_131*t4_79 - t4_132*t4_77 - t4_132*t4_79 - t4_36*t4_59 - t4_36*t4_62 - t4_49*t4_85
        - t4_49*t4_86 - t4_59*t4_63 - t4_59*t4_91 - t4_62*t4_63 - t4_62*t4_91)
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
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms
    cos_2Omega = cos_1Omega**2 - sin_1Omega**2
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    # dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 18 intermediate terms
    t2_0 = D*cos_2Omega
    t2_1 = 2*omega_c
    t2_2 = A*t2_1
    t2_3 = 2*tau_c
    t2_4 = P*t2_3
    t2_5 = D*sin_2Omega
    t2_6 = t2_1*tau_c
    t2_7 = omega_c**2
    t2_8 = A*t2_3*t2_7
    t2_9 = F*k_f*k_t/(k_f + k_t)
    t2_10 = t2_9*tau_c
    t2_11 = omega_c*sin_1Omega
    t2_12 = 4*cos_1Omega
    t2_13 = omega_c**3
    t2_14 = cos_1Omega**2
    t2_15 = sin_1Omega**2
    t2_16 = 2*t2_15
    t2_17 = D*t2_7
    D_lambda_re = -cos_1Omega*t2_10 - cos_2Omega*t2_4 + cos_2Omega*t2_8 + sin_2Omega*t2_2 + t2_0 - t2_5*t2_6
    D_lambda_im = cos_2Omega*t2_2 + sin_1Omega*t2_10 + sin_2Omega*t2_4 - sin_2Omega*t2_8 - t2_0*t2_6 + t2_1 - t2_5
    D_tau_re = 4*A*cos_1Omega*sin_1Omega*t2_13 + 2*D*t2_14*t2_7 - P*t2_11*t2_12 - t2_11*t2_9 - t2_16*t2_17
    D_tau_im = (2*A*t2_13*t2_14 - A*t2_13*t2_16 + 2*P*omega_c*t2_15 - P*t2_1*t2_14 - cos_1Omega*omega_c*t2_9
        - sin_1Omega*t2_12*t2_17)
    # resonant cubic C(q, q, conj q), q the critical eigenfunction: 268 intermediate terms
    t3_0 = tau_c**2
    t3_1 = k_f*t3_0
    t3_2 = J_A*k_f
    t3_3 = J_A*k_t
    t3_4 = l*mg/(t3_2 + t3_3)
    t3_5 = k_t*t3_0
    t3_6 = k_f**4
    t3_7 = 2*t3_0
    t3_8 = t3_6*t3_7
    t3_9 = cos_1Omega**4
    t3_10 = J_A**3
    t3_11 = alpha**2
    t3_12 = J_A*t3_11
    t3_13 = k_t**4
    t3_14 = k_t**3
    t3_15 = 4*t3_11
    t3_16 = k_f**3
    t3_17 = k_f**2
    t3_18 = k_t**2
    t3_19 = t3_17*t3_18
    t3_20 = 1/(t3_12*t3_13 + 6*t3_12*t3_19 + t3_12*t3_6 + t3_14*t3_15*t3_2 + t3_15*t3_16*t3_3)
    t3_21 = t3_10*t3_20
    t3_22 = P**3*t3_21
    t3_23 = t3_22*t3_9
    t3_24 = t3_13*t3_7
    t3_25 = sin_1Omega**4
    t3_26 = t3_22*t3_25
    t3_27 = F**3
    t3_28 = cos_1Omega*t3_27
    t3_29 = t3_21*t3_24
    t3_30 = t3_16*t3_29
    t3_31 = t3_21*t3_8
    t3_32 = t3_14*t3_31
    t3_33 = t3_1*t3_14
    t3_34 = 8*t3_23
    t3_35 = t3_16*t3_5
    t3_36 = 8*t3_26
    t3_37 = t3_1*t3_13
    t3_38 = P**2
    t3_39 = t3_21*t3_38
    t3_40 = cos_1Omega**3
    t3_41 = F*t3_40
    t3_42 = t3_39*t3_41
    t3_43 = 6*t3_42
    t3_44 = t3_5*t3_6
    t3_45 = P*t3_21
    t3_46 = 4*t3_45
    t3_47 = D*omega_c
    t3_48 = sin_1Omega**3
    t3_49 = F*t3_48
    t3_50 = t3_47*t3_49
    t3_51 = t3_46*t3_50
    t3_52 = A**3
    t3_53 = omega_c**6
    t3_54 = t3_52*t3_53
    t3_55 = t3_31*t3_9
    t3_56 = t3_29*t3_54
    t3_57 = t3_25*t3_31
    t3_58 = 12*t3_0
    t3_59 = t3_19*t3_58
    t3_60 = cos_1Omega*t3_48
    t3_61 = t3_0*t3_6
    t3_62 = 4*t3_61
    t3_63 = t3_60*t3_62
    t3_64 = t3_39*t3_47
    t3_65 = t3_0*t3_13
    t3_66 = 4*t3_65
    t3_67 = t3_60*t3_66
    t3_68 = sin_1Omega*t3_40
    t3_69 = t3_62*t3_68
    t3_70 = t3_66*t3_68
    t3_71 = F*t3_39
    t3_72 = sin_1Omega**2
    t3_73 = cos_1Omega*t3_72
    t3_74 = t3_71*t3_73
    t3_75 = 2*t3_74
    t3_76 = 12*t3_37
    t3_77 = t3_45*t3_47
    t3_78 = cos_1Omega**2
    t3_79 = sin_1Omega*t3_78
    t3_80 = F*t3_79
    t3_81 = t3_77*t3_80
    t3_82 = 12*t3_44
    t3_83 = omega_c**4
    t3_84 = D**2
    t3_85 = A*t3_84
    t3_86 = t3_83*t3_85
    t3_87 = t3_29*t3_9
    t3_88 = t3_25*t3_83
    t3_89 = t3_85*t3_88
    t3_90 = 6*t3_61
    t3_91 = t3_21*t3_9
    t3_92 = A*t3_91
    t3_93 = omega_c**2
    t3_94 = t3_38*t3_93
    t3_95 = t3_92*t3_94
    t3_96 = 6*t3_65
    t3_97 = A*t3_90
    t3_98 = t3_21*t3_25
    t3_99 = t3_94*t3_98
    t3_100 = A*t3_96
    t3_101 = A**2
    t3_102 = t3_101*t3_83
    t3_103 = P*t3_102*t3_91
    t3_104 = t3_45*t3_90
    t3_105 = t3_101*t3_88
    t3_106 = t3_45*t3_96
    t3_107 = t3_54*t3_91
    t3_108 = 8*t3_107
    t3_109 = t3_54*t3_98
    t3_110 = 8*t3_33
    t3_111 = 8*t3_35
    t3_112 = t3_84*t3_93
    t3_113 = P*t3_112
    t3_114 = t3_25*t3_29
    t3_115 = D**3
    t3_116 = omega_c**3
    t3_117 = t3_115*t3_116
    t3_118 = t3_117*t3_21
    t3_119 = t3_118*t3_60
    t3_120 = t3_118*t3_68
    t3_121 = 18*t3_42
    t3_122 = t3_0*t3_14
    t3_123 = t3_122*t3_17
    t3_124 = t3_0*t3_18
    t3_125 = t3_124*t3_16
    t3_126 = F**2
    t3_127 = t3_126*t3_78
    t3_128 = t3_127*t3_17
    t3_129 = t3_16*t3_45
    t3_130 = t3_14*t3_58
    t3_131 = t3_127*t3_130
    t3_132 = t3_127*t3_18
    t3_133 = t3_126*t3_72
    t3_134 = P*t3_133
    t3_135 = t3_17*t3_29
    t3_136 = t3_133*t3_16
    t3_137 = t3_122*t3_136
    t3_138 = t3_18*t3_31
    t3_139 = t3_21*t3_49
    t3_140 = D*t3_116
    t3_141 = A*t3_140
    t3_142 = t3_139*t3_141
    t3_143 = 4*t3_142
    t3_144 = t3_45*t3_61
    t3_145 = 8*t3_141
    t3_146 = t3_145*t3_60
    t3_147 = t3_45*t3_65
    t3_148 = t3_145*t3_68
    t3_149 = A*t3_93
    t3_150 = t3_149*t3_41*t3_45
    t3_151 = 12*t3_150
    t3_152 = t3_17*t3_45
    t3_153 = t3_130*t3_152
    t3_154 = t3_18*t3_58
    t3_155 = t3_21*t3_47
    t3_156 = cos_1Omega*sin_1Omega*t3_126
    t3_157 = 8*t3_156
    t3_158 = t3_157*t3_65
    t3_159 = 16*t3_122*t3_156
    t3_160 = t3_157*t3_18
    t3_161 = t3_33*t3_60
    t3_162 = 16*t3_161
    t3_163 = 16*t3_64
    t3_164 = t3_35*t3_60
    t3_165 = t3_33*t3_68
    t3_166 = t3_35*t3_68
    t3_167 = t3_83*t3_84*t3_92
    t3_168 = t3_21*t3_89
    t3_169 = 24*t3_95
    t3_170 = 24*t3_33
    t3_171 = A*t3_99
    t3_172 = 24*t3_35
    t3_173 = omega_c**5
    t3_174 = t3_101*t3_173
    t3_175 = D*t3_174
    t3_176 = t3_175*t3_21
    t3_177 = t3_21*t3_41
    t3_178 = t3_177*t3_37
    t3_179 = 6*t3_102
    t3_180 = t3_177*t3_44
    t3_181 = t3_105*t3_45
    t3_182 = 24*t3_181
    t3_183 = 2*t3_112
    t3_184 = t3_113*t3_91
    t3_185 = t3_112*t3_45
    t3_186 = t3_185*t3_25
    t3_187 = 16*t3_119
    t3_188 = 16*t3_120
    t3_189 = 6*t3_123
    t3_190 = 6*t3_125
    t3_191 = F*t3_21
    t3_192 = t3_191*t3_79
    t3_193 = t3_141*t3_192
    t3_194 = 12*t3_193
    t3_195 = t3_141*t3_45
    t3_196 = 32*t3_195
    t3_197 = F*t3_73
    t3_198 = t3_149*t3_197
    t3_199 = 36*t3_123
    t3_200 = 36*t3_124
    t3_201 = t3_129*t3_200*t3_47
    t3_202 = t3_130*t3_17
    t3_203 = t3_154*t3_16
    t3_204 = t3_129*t3_149
    t3_205 = 16*t3_176
    t3_206 = t3_191*t3_73
    t3_207 = t3_102*t3_206
    t3_208 = 2*t3_207
    t3_209 = t3_0*t3_19
    t3_210 = 24*t3_209
    t3_211 = t3_210*t3_60
    t3_212 = t3_210*t3_68
    t3_213 = t3_112*t3_206
    t3_214 = 10*t3_37
    t3_215 = 10*t3_44
    t3_216 = t3_21*t3_93
    t3_217 = A*t3_216
    t3_218 = t3_133*t3_149
    t3_219 = 36*t3_209
    t3_220 = 18*t3_123
    t3_221 = t3_102*t3_177
    t3_222 = 18*t3_125
    t3_223 = t3_112*t3_177
    t3_224 = 48*t3_195*t3_209
    t3_225 = 30*t3_123
    t3_226 = 30*t3_125
    t3_227 = sin_1Omega*t3_27
    t3_228 = 4*t3_22
    t3_229 = t3_228*t3_61
    t3_230 = t3_228*t3_65
    t3_231 = D*t3_57
    t3_232 = omega_c*t3_38
    t3_233 = D*t3_114
    t3_234 = t3_48*t3_71
    t3_235 = 2*t3_234
    t3_236 = t3_22*t3_60
    t3_237 = 16*t3_236
    t3_238 = t3_22*t3_68
    t3_239 = 16*t3_238
    t3_240 = P*t3_140*t3_92
    t3_241 = D*t3_232
    t3_242 = t3_110*t3_98
    t3_243 = t3_111*t3_98
    t3_244 = t3_71*t3_79
    t3_245 = 10*t3_244
    t3_246 = t3_197*t3_77
    t3_247 = t3_118*t3_25
    t3_248 = 4*t3_141
    t3_249 = 16*t3_240
    t3_250 = t3_102*t3_139
    t3_251 = 2*t3_250
    t3_252 = t3_102*t3_45
    t3_253 = t3_58*t3_60
    t3_254 = t3_13*t3_252
    t3_255 = t3_58*t3_68
    t3_256 = t3_133*t3_155
    t3_257 = t3_59*t3_98
    t3_258 = t3_112*t3_139
    t3_259 = 6*t3_258
    t3_260 = t3_112*t3_46
    t3_261 = t3_260*t3_60
    t3_262 = t3_260*t3_68
    t3_263 = t3_141*t3_177
    t3_264 = t3_102*t3_192
    t3_265 = 48*t3_252
    t3_266 = 16*t3_185
    t3_267 = 72*t3_209*t3_252
    cubic_re = (-t3_1*t3_4 - t3_100*t3_128*t3_216 + t3_100*t3_99 + t3_103*t3_170 + t3_103*t3_172 + t3_103*t3_219
        + t3_103*t3_90 + t3_103*t3_96 - t3_104*t3_105 + t3_104*t3_132 - t3_105*t3_106 + t3_106*t3_128 - t3_107*t3_59
        - t3_108*t3_33 - t3_108*t3_35 + t3_109*t3_110 + t3_109*t3_111 + t3_109*t3_59 - t3_110*t3_167 + t3_110*t3_168
        + t3_110*t3_184 - t3_110*t3_186 - t3_111*t3_167 + t3_111*t3_168 + t3_111*t3_184 - t3_111*t3_186 - t3_113*t3_114
        + t3_113*t3_55 - t3_113*t3_57 + t3_113*t3_87 + t3_119*t3_210 + t3_119*t3_62 + t3_119*t3_66 + t3_120*t3_210
        + t3_120*t3_62 + t3_120*t3_66 + t3_121*t3_123 + t3_121*t3_125 - 36*t3_125*t3_193 + t3_129*t3_131
        - t3_129*t3_154*t3_50 - t3_131*t3_16*t3_217 - t3_132*t3_216*t3_97 - t3_134*t3_135 - t3_134*t3_138
        + t3_135*t3_218 + 4*t3_137*t3_217 - t3_137*t3_46 + t3_138*t3_218 + t3_142*t3_202 + t3_142*t3_203 + t3_143*t3_37
        + t3_143*t3_44 - t3_144*t3_146 - t3_144*t3_148 - t3_146*t3_147 - t3_147*t3_148 - t3_150*t3_199 - t3_151*t3_37
        - t3_151*t3_44 + t3_153*t3_198 - t3_153*t3_50 + t3_154*t3_197*t3_204 + t3_155*t3_158*t3_17 + t3_155*t3_159*t3_16
        + t3_155*t3_160*t3_61 - t3_161*t3_196 + t3_162*t3_176 + t3_162*t3_64 + t3_163*t3_164 + t3_163*t3_165
        + t3_163*t3_166 - t3_164*t3_196 + t3_164*t3_205 - t3_165*t3_196 + t3_165*t3_205 - t3_166*t3_196 + t3_166*t3_205
        - t3_167*t3_59 + t3_168*t3_59 - t3_169*t3_33 - t3_169*t3_35 + t3_170*t3_171 + t3_171*t3_172 + t3_171*t3_219
        + t3_176*t3_211 + t3_176*t3_212 + t3_176*t3_63 + t3_176*t3_67 + t3_176*t3_69 + t3_176*t3_70 + t3_178*t3_179
        + t3_178*t3_183 + t3_179*t3_180 + t3_180*t3_183 - t3_181*t3_219 - t3_182*t3_33 - t3_182*t3_35 + t3_184*t3_59
        - t3_186*t3_59 + t3_187*t3_33 + t3_187*t3_35 + t3_188*t3_33 + t3_188*t3_35 - t3_189*t3_207 + t3_189*t3_223
        - t3_189*t3_74 - t3_190*t3_207 + t3_190*t3_223 - t3_190*t3_74 - t3_193*t3_199 - t3_194*t3_37 - t3_194*t3_44
        + t3_198*t3_37*t3_46 + t3_198*t3_44*t3_46 + t3_199*t3_81 - t3_200*t3_204*t3_41 + t3_201*t3_80 - t3_208*t3_37
        - t3_208*t3_44 + t3_211*t3_64 + t3_212*t3_64 + t3_213*t3_214 + t3_213*t3_215 + t3_213*t3_225 + t3_213*t3_226
        - t3_219*t3_95 + t3_220*t3_221 + t3_221*t3_222 - t3_224*t3_60 - t3_224*t3_68 + t3_23*t3_24 + t3_23*t3_59
        + t3_23*t3_8 - t3_24*t3_26 + t3_25*t3_56 - t3_26*t3_59 - t3_26*t3_8 + t3_28*t3_30 + t3_28*t3_32 + t3_29*t3_89
        + t3_33*t3_34 - t3_33*t3_36 + t3_34*t3_35 - t3_35*t3_36 + t3_37*t3_43 - t3_37*t3_51 - t3_37*t3_75 - t3_4*t3_5
        + t3_43*t3_44 - t3_44*t3_51 - t3_44*t3_75 - t3_54*t3_55 + t3_54*t3_57 - t3_55*t3_86 - t3_56*t3_9 + t3_57*t3_86
        + t3_63*t3_64 + t3_64*t3_67 + t3_64*t3_69 + t3_64*t3_70 + t3_76*t3_81 + t3_81*t3_82 - t3_86*t3_87 - t3_90*t3_95
        - t3_95*t3_96 + t3_97*t3_99)
    cubic_im = (12*A*D*F*cos_1Omega*k_f*t3_0*t3_10*t3_116*t3_13*t3_20*t3_72
        + 12*A*D*F*cos_1Omega*k_t*t3_0*t3_10*t3_116*t3_20*t3_6*t3_72
        + 36*A*D*F*cos_1Omega*t3_0*t3_10*t3_116*t3_14*t3_17*t3_20*t3_72
        + 36*A*D*F*cos_1Omega*t3_0*t3_10*t3_116*t3_16*t3_18*t3_20*t3_72
        + 16*A*D*P*k_f*t3_0*t3_10*t3_116*t3_14*t3_20*t3_25 + 16*A*D*P*k_t*t3_0*t3_10*t3_116*t3_16*t3_20*t3_25
        + 4*A*D*P*t3_0*t3_10*t3_116*t3_13*t3_20*t3_25 + 24*A*D*P*t3_0*t3_10*t3_116*t3_17*t3_18*t3_20*t3_25
        + 4*A*D*P*t3_0*t3_10*t3_116*t3_20*t3_25*t3_6 + 20*A*F*P*k_f*sin_1Omega*t3_0*t3_10*t3_13*t3_20*t3_78*t3_93
        + 4*A*F*P*k_f*t3_0*t3_10*t3_13*t3_20*t3_48*t3_93 + 20*A*F*P*k_t*sin_1Omega*t3_0*t3_10*t3_20*t3_6*t3_78*t3_93
        + 4*A*F*P*k_t*t3_0*t3_10*t3_20*t3_48*t3_6*t3_93 + 60*A*F*P*sin_1Omega*t3_0*t3_10*t3_14*t3_17*t3_20*t3_78*t3_93
        + 60*A*F*P*sin_1Omega*t3_0*t3_10*t3_16*t3_18*t3_20*t3_78*t3_93
        + 12*A*F*P*t3_0*t3_10*t3_14*t3_17*t3_20*t3_48*t3_93 + 12*A*F*P*t3_0*t3_10*t3_16*t3_18*t3_20*t3_48*t3_93
        + 48*A*cos_1Omega*k_f*t3_0*t3_10*t3_14*t3_20*t3_38*t3_48*t3_93
        + 16*A*cos_1Omega*k_f*t3_0*t3_10*t3_14*t3_20*t3_48*t3_83*t3_84
        + 48*A*cos_1Omega*k_t*t3_0*t3_10*t3_16*t3_20*t3_38*t3_48*t3_93
        + 16*A*cos_1Omega*k_t*t3_0*t3_10*t3_16*t3_20*t3_48*t3_83*t3_84
        + 8*A*cos_1Omega*sin_1Omega*t3_0*t3_10*t3_126*t3_13*t3_17*t3_20*t3_93
        + 16*A*cos_1Omega*sin_1Omega*t3_0*t3_10*t3_126*t3_14*t3_16*t3_20*t3_93
        + 8*A*cos_1Omega*sin_1Omega*t3_0*t3_10*t3_126*t3_18*t3_20*t3_6*t3_93
        + 12*A*cos_1Omega*t3_0*t3_10*t3_13*t3_20*t3_38*t3_48*t3_93
        + 4*A*cos_1Omega*t3_0*t3_10*t3_13*t3_20*t3_48*t3_83*t3_84
        + 72*A*cos_1Omega*t3_0*t3_10*t3_17*t3_18*t3_20*t3_38*t3_48*t3_93
        + 24*A*cos_1Omega*t3_0*t3_10*t3_17*t3_18*t3_20*t3_48*t3_83*t3_84
        + 12*A*cos_1Omega*t3_0*t3_10*t3_20*t3_38*t3_48*t3_6*t3_93
        + 4*A*cos_1Omega*t3_0*t3_10*t3_20*t3_48*t3_6*t3_83*t3_84
        + 48*A*k_f*sin_1Omega*t3_0*t3_10*t3_14*t3_20*t3_38*t3_40*t3_93
        + 16*A*k_f*sin_1Omega*t3_0*t3_10*t3_14*t3_20*t3_40*t3_83*t3_84
        + 48*A*k_t*sin_1Omega*t3_0*t3_10*t3_16*t3_20*t3_38*t3_40*t3_93
        + 16*A*k_t*sin_1Omega*t3_0*t3_10*t3_16*t3_20*t3_40*t3_83*t3_84
        + 12*A*sin_1Omega*t3_0*t3_10*t3_13*t3_20*t3_38*t3_40*t3_93
        + 4*A*sin_1Omega*t3_0*t3_10*t3_13*t3_20*t3_40*t3_83*t3_84
        + 72*A*sin_1Omega*t3_0*t3_10*t3_17*t3_18*t3_20*t3_38*t3_40*t3_93
        + 24*A*sin_1Omega*t3_0*t3_10*t3_17*t3_18*t3_20*t3_40*t3_83*t3_84
        + 12*A*sin_1Omega*t3_0*t3_10*t3_20*t3_38*t3_40*t3_6*t3_93
        + 4*A*sin_1Omega*t3_0*t3_10*t3_20*t3_40*t3_6*t3_83*t3_84 + 4*D*F*P*k_f*omega_c*t3_0*t3_10*t3_13*t3_20*t3_40
        + 4*D*F*P*k_t*omega_c*t3_0*t3_10*t3_20*t3_40*t3_6 + 12*D*F*P*omega_c*t3_0*t3_10*t3_14*t3_17*t3_20*t3_40
        + 12*D*F*P*omega_c*t3_0*t3_10*t3_16*t3_18*t3_20*t3_40 + 8*D*k_f*omega_c*t3_0*t3_10*t3_14*t3_20*t3_38*t3_9
        + 8*D*k_f*t3_0*t3_10*t3_101*t3_14*t3_173*t3_20*t3_9 + 8*D*k_t*omega_c*t3_0*t3_10*t3_16*t3_20*t3_38*t3_9
        + 8*D*k_t*t3_0*t3_10*t3_101*t3_16*t3_173*t3_20*t3_9 + 2*D*omega_c*t3_0*t3_10*t3_126*t3_13*t3_17*t3_20*t3_78
        + 4*D*omega_c*t3_0*t3_10*t3_126*t3_14*t3_16*t3_20*t3_78 + 2*D*omega_c*t3_0*t3_10*t3_126*t3_18*t3_20*t3_6*t3_78
        + 2*D*omega_c*t3_0*t3_10*t3_13*t3_20*t3_38*t3_9 + 12*D*omega_c*t3_0*t3_10*t3_17*t3_18*t3_20*t3_38*t3_9
        + 2*D*omega_c*t3_0*t3_10*t3_20*t3_38*t3_6*t3_9 + 2*D*t3_0*t3_10*t3_101*t3_13*t3_173*t3_20*t3_9
        + 12*D*t3_0*t3_10*t3_101*t3_17*t3_173*t3_18*t3_20*t3_9 + 2*D*t3_0*t3_10*t3_101*t3_173*t3_20*t3_6*t3_9
        + 2*F*k_f*sin_1Omega*t3_0*t3_10*t3_13*t3_20*t3_78*t3_84*t3_93
        + 2*F*k_t*sin_1Omega*t3_0*t3_10*t3_20*t3_6*t3_78*t3_84*t3_93
        + 6*F*sin_1Omega*t3_0*t3_10*t3_14*t3_17*t3_20*t3_78*t3_84*t3_93
        + 6*F*sin_1Omega*t3_0*t3_10*t3_16*t3_18*t3_20*t3_78*t3_84*t3_93
        + 16*cos_1Omega*k_f*t3_0*t3_10*t3_14*t3_20*t3_48*t3_52*t3_53
        + 16*cos_1Omega*k_t*t3_0*t3_10*t3_16*t3_20*t3_48*t3_52*t3_53
        + 4*cos_1Omega*t3_0*t3_10*t3_13*t3_20*t3_48*t3_52*t3_53
        + 24*cos_1Omega*t3_0*t3_10*t3_17*t3_18*t3_20*t3_48*t3_52*t3_53
        + 4*cos_1Omega*t3_0*t3_10*t3_20*t3_48*t3_52*t3_53*t3_6
        + 16*k_f*sin_1Omega*t3_0*t3_10*t3_14*t3_20*t3_40*t3_52*t3_53 + 8*k_f*t3_0*t3_10*t3_115*t3_116*t3_14*t3_20*t3_9
        + 16*k_t*sin_1Omega*t3_0*t3_10*t3_16*t3_20*t3_40*t3_52*t3_53 + 8*k_t*t3_0*t3_10*t3_115*t3_116*t3_16*t3_20*t3_9
        + 4*sin_1Omega*t3_0*t3_10*t3_13*t3_20*t3_40*t3_52*t3_53
        + 24*sin_1Omega*t3_0*t3_10*t3_17*t3_18*t3_20*t3_40*t3_52*t3_53
        + 4*sin_1Omega*t3_0*t3_10*t3_20*t3_40*t3_52*t3_53*t3_6 + 2*t3_0*t3_10*t3_115*t3_116*t3_13*t3_20*t3_9
        + 12*t3_0*t3_10*t3_115*t3_116*t3_17*t3_18*t3_20*t3_9 + 2*t3_0*t3_10*t3_115*t3_116*t3_20*t3_6*t3_9
        - t3_110*t3_247 - t3_111*t3_247 - t3_117*t3_25*t3_29 - t3_117*t3_57 - t3_129*t3_159 - t3_130*t3_136*t3_155
        - t3_144*t3_160 - t3_152*t3_158 - t3_161*t3_265 - t3_162*t3_185 - t3_164*t3_265 - t3_164*t3_266 - t3_165*t3_265
        - t3_165*t3_266 - t3_166*t3_265 - t3_166*t3_266 - t3_17*t3_256*t3_96 - t3_174*t3_231 - t3_174*t3_233
        - t3_175*t3_242 - t3_175*t3_243 - t3_175*t3_257 - t3_178*t3_248 - t3_18*t3_256*t3_90 - t3_180*t3_248
        - t3_185*t3_211 - t3_185*t3_212 - t3_189*t3_234 - t3_189*t3_250 - t3_190*t3_234 - t3_190*t3_250 - t3_197*t3_201
        - t3_199*t3_246 - t3_202*t3_263 - t3_203*t3_263 - t3_210*t3_236 - t3_210*t3_238 - t3_210*t3_240 - t3_214*t3_264
        - t3_215*t3_264 - t3_220*t3_258 - t3_222*t3_258 - t3_225*t3_244 - t3_225*t3_264 - t3_226*t3_244 - t3_226*t3_264
        - t3_227*t3_30 - t3_227*t3_32 - t3_229*t3_60 - t3_229*t3_68 - t3_230*t3_60 - t3_230*t3_68 - t3_231*t3_232
        - t3_232*t3_233 - t3_235*t3_37 - t3_235*t3_44 - t3_237*t3_33 - t3_237*t3_35 - t3_239*t3_33 - t3_239*t3_35
        - t3_240*t3_62 - t3_240*t3_66 - t3_241*t3_242 - t3_241*t3_243 - t3_241*t3_257 - t3_245*t3_37 - t3_245*t3_44
        - t3_246*t3_76 - t3_246*t3_82 - t3_247*t3_59 - t3_249*t3_33 - t3_249*t3_35 - t3_251*t3_37 - t3_251*t3_44
        - t3_252*t3_253*t3_6 - t3_252*t3_255*t3_6 - t3_253*t3_254 - t3_254*t3_255 - t3_259*t3_37 - t3_259*t3_44
        - t3_261*t3_61 - t3_261*t3_65 - t3_262*t3_61 - t3_262*t3_65 - t3_267*t3_60 - t3_267*t3_68)
    # projection denominator 2 chi'(i Omega): 35 intermediate terms
    t4_0 = J_A*k_f
    t4_1 = J_A*k_t
    t4_2 = 1/(t4_0 + t4_1)
    t4_3 = cos_2Omega*t4_2
    t4_4 = t4_0*t4_3
    t4_5 = D*t4_4
    t4_6 = 2*tau_c
    t4_7 = t4_1*t4_3
    t4_8 = D*t4_6
    t4_9 = sin_2Omega*t4_2
    t4_10 = omega_c*t4_0
    t4_11 = t4_10*t4_9
    t4_12 = 4*tau_c
    t4_13 = A*t4_12
    t4_14 = omega_c*t4_1
    t4_15 = t4_14*t4_9
    t4_16 = tau_c**2
    t4_17 = 4*t4_16
    t4_18 = P*t4_17
    t4_19 = D*t4_17
    t4_20 = 2*F*k_t*t4_16
    t4_21 = t4_20*t4_4
    t4_22 = t4_0*t4_20*t4_9
    t4_23 = A*t4_4
    t4_24 = omega_c**2*t4_17
    t4_25 = A*t4_24
    t4_26 = t4_8*t4_9
    t4_27 = omega_c*t4_7
    t4_28 = t4_18*t4_9
    t4_29 = cos_2Omega**2
    t4_30 = t4_12*t4_2
    t4_31 = t4_10*t4_30
    t4_32 = t4_14*t4_30
    t4_33 = sin_2Omega**2
    t4_34 = t4_25*t4_9
    denominator_re = (-cos_1Omega*t4_21 - sin_1Omega*t4_22 + t4_11*t4_13 - t4_11*t4_19 + t4_13*t4_15 - t4_15*t4_19
        - t4_18*t4_4 - t4_18*t4_7 + t4_23*t4_24 + t4_25*t4_7 + t4_5*t4_6 + t4_7*t4_8)
    denominator_im = (cos_1Omega*t4_22 + omega_c*t4_12*t4_23 - omega_c*t4_17*t4_5 - sin_1Omega*t4_21 - t4_0*t4_26
        + t4_0*t4_28 - t4_0*t4_34 - t4_1*t4_26 + t4_1*t4_28 - t4_1*t4_34 + t4_13*t4_27 - t4_19*t4_27 + t4_29*t4_31
        + t4_29*t4_32 + t4_31*t4_33 + t4_32*t4_33)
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
