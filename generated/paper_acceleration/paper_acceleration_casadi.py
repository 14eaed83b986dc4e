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
    # |E| = e^{-Re lambda tau}: 0 intermediate terms
    E_mod = ca.exp(-lambda_re*tau)
    # E = e^{-lambda tau} = E_re + i E_im: 1 intermediate terms
    t1_0 = lambda_im*tau
    E_re = E_mod*ca.cos(t1_0)
    E_im = -E_mod*ca.sin(t1_0)
    # output terms: 25 intermediate terms
    u0 = 2*D
    u1 = lambda_im*u0
    u2 = 4*A*lambda_im*lambda_re
    u3 = 1/(k_f + k_t)
    u4 = E_im**2
    u5 = E_re**2
    u6 = 1/(u4 + u5)
    u7 = E_im*F*k_f*k_t*u3*u6 - u1 - u2
    u8 = 2*A
    u9 = F*k_f*k_t*u3*u6
    u10 = -u4 + u5
    u11 = 1/(u10**2 + 4*u4*u5)
    u12 = lambda_re*u11
    u13 = 4*E_im*E_re
    u14 = lambda_im*u11
    u15 = 2*u10
    u16 = -E_im*tau*u9 - lambda_im*u8 + tau*u1 + tau*u2 + u12*u13 - u14*u15
    u17 = -lambda_im**2 + lambda_re**2
    u18 = 2*A*tau*u17 + 2*D*lambda_re*tau - D + E_re*F*k_f*k_t*tau*u3*u6 + 2*P*tau - lambda_re*u8 - u12*u15 - u13*u14
    u19 = 1/(u16**2 + u18**2)
    u20 = lambda_re*u19
    u21 = lambda_im*u19
    u22 = -u16*u20 + u18*u21
    u23 = -E_re*u9 - 2*P - lambda_re*u0 - u17*u8
    u24 = u16*u21 + u18*u20
    r_re_dlambda_dtau = -u22*u7 + u23*u24
    r_im_dlambda_dtau = u22*u23 + u24*u7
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
    # k_sum = k_f + k_t: 0 intermediate terms
    k_sum = k_f + k_t
    # cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms
    t1_0 = omega_c*tau_c
    cos_1Omega = ca.cos(t1_0)
    sin_1Omega = ca.sin(t1_0)
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms
    cos_2Omega = cos_1Omega**2 - sin_1Omega**2
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    # coefficient of R'(T_1) in the secular terms (31): 13 intermediate terms
    t3_0 = D*tau_c
    t3_1 = 2*omega_c
    t3_2 = t3_1*tau_c
    t3_3 = A*sin_2Omega
    t3_4 = tau_c**2
    t3_5 = 2*t3_4
    t3_6 = P*t3_5
    t3_7 = D*t3_1*t3_4
    t3_8 = F*t3_4
    t3_9 = k_t*t3_8
    t3_10 = A*cos_2Omega
    t3_11 = omega_c**2*t3_5
    t3_12 = k_t**2*t3_8/k_sum
    rdot_re = (cos_1Omega*t3_12 - cos_1Omega*t3_9 + cos_2Omega*t3_0 - cos_2Omega*t3_6 - sin_2Omega*t3_7 + t3_10*t3_11
        + t3_2*t3_3)
    rdot_im = (-cos_2Omega*t3_7 - sin_1Omega*t3_12 + sin_1Omega*t3_9 - sin_2Omega*t3_0 + sin_2Omega*t3_6 + t3_10*t3_2
        - t3_11*t3_3 + t3_2)
    # coefficient of mu_1 R (the linear part): 8 intermediate terms
    t4_0 = 2*tau_c
    t4_1 = P*t4_0
    t4_2 = D*omega_c*tau_c
    t4_3 = F*t4_0
    t4_4 = k_t*t4_3
    t4_5 = t4_0/J_A
    t4_6 = k_t**2/k_sum
    t4_7 = t4_3*t4_6
    mu_re = cos_1Omega*t4_4 - cos_1Omega*t4_7 + cos_2Omega*t4_1 + k_t*t4_5 - l*mg*t4_5 + sin_2Omega*t4_2 - t4_5*t4_6
    mu_im = cos_2Omega*t4_2 - sin_1Omega*t4_4 + sin_1Omega*t4_7 - sin_2Omega*t4_1
    # R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 11 intermediate terms
    t5_0 = tau_c**2
    t5_1 = D*omega_c
    t5_2 = A*omega_c**2
    t5_3 = -P*sin_1Omega + cos_1Omega*t5_1 + sin_1Omega*t5_2
    t5_4 = -t5_3
    t5_5 = F*k_t*(k_sum - k_t)/k_sum + P*cos_1Omega - cos_1Omega*t5_2 + sin_1Omega*t5_1
    t5_6 = 2*t5_3*t5_5
    t5_7 = -t5_3**2 + t5_5**2
    t5_8 = cos_1Omega*t5_6 - sin_1Omega*t5_7
    t5_9 = cos_1Omega*t5_7 + sin_1Omega*t5_6
    t5_10 = J_A**2*t5_0
    cubic_g_re = (1/2)*l*mg*t5_0/J_A
    cubic_g_im = 0
    cubic_s_re = -t5_10*(-t5_4*t5_8 + t5_5*t5_9)
    cubic_s_im = -t5_10*(t5_4*t5_9 + t5_5*t5_8)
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
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms
    cos_2Omega = cos_1Omega**2 - sin_1Omega**2
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    # dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 25 intermediate terms
    t3_0 = D*cos_2Omega
    t3_1 = 2*omega_c
    t3_2 = A*t3_1
    t3_3 = 2*tau_c
    t3_4 = P*t3_3
    t3_5 = D*sin_2Omega
    t3_6 = t3_1*tau_c
    t3_7 = F*k_t
    t3_8 = t3_7*tau_c
    t3_9 = omega_c**2
    t3_10 = A*t3_3*t3_9
    t3_11 = k_t**2
    t3_12 = 1/k_sum
    t3_13 = F*t3_11*t3_12
    t3_14 = t3_13*tau_c
    t3_15 = omega_c*t3_7
    t3_16 = omega_c*sin_1Omega
    t3_17 = 4*cos_1Omega
    t3_18 = omega_c**3
    t3_19 = A*t3_18
    t3_20 = sin_1Omega*t3_17
    t3_21 = D*t3_9
    t3_22 = cos_1Omega**2
    t3_23 = sin_1Omega**2
    t3_24 = 2*t3_23
    D_lambda_re = (cos_1Omega*t3_14 - cos_1Omega*t3_8 + cos_2Omega*t3_10 - cos_2Omega*t3_4 + sin_2Omega*t3_2 + t3_0
        - t3_5*t3_6)
    D_lambda_im = (cos_2Omega*t3_2 - sin_1Omega*t3_14 + sin_1Omega*t3_8 - sin_2Omega*t3_10 + sin_2Omega*t3_4 - t3_0*t3_6
        + t3_1 - t3_5)
    D_tau_re = -P*t3_16*t3_17 - sin_1Omega*t3_15 + t3_13*t3_16 + t3_19*t3_20 + 2*t3_21*t3_22 - t3_21*t3_24
    D_tau_im = (2*A*t3_18*t3_22 + F*cos_1Omega*omega_c*t3_11*t3_12 + 2*P*omega_c*t3_23 - P*t3_1*t3_22 - cos_1Omega*t3_15
        - t3_19*t3_24 - t3_20*t3_21)
    # resonant cubic C(q, q, conj q), q the critical eigenfunction: 141 intermediate terms
    t4_0 = tau_c**2
    t4_1 = cos_1Omega**4
    t4_2 = P**3
    t4_3 = J_A**2*t4_0/alpha**2
    t4_4 = 2*t4_3
    t4_5 = t4_2*t4_4
    t4_6 = sin_1Omega**4
    t4_7 = F**3
    t4_8 = cos_1Omega*t4_7
    t4_9 = k_t**3
    t4_10 = t4_4*t4_9
    t4_11 = F*k_t
    t4_12 = cos_1Omega**3
    t4_13 = P**2
    t4_14 = 6*t4_3
    t4_15 = t4_13*t4_14
    t4_16 = t4_12*t4_15
    t4_17 = sin_1Omega**3
    t4_18 = t4_11*t4_17
    t4_19 = 4*t4_3
    t4_20 = D*t4_19
    t4_21 = P*t4_20
    t4_22 = omega_c*t4_21
    t4_23 = t4_1*t4_4
    t4_24 = A**3*omega_c**6
    t4_25 = t4_4*t4_6
    t4_26 = omega_c*t4_13
    t4_27 = cos_1Omega*t4_17
    t4_28 = t4_20*t4_27
    t4_29 = sin_1Omega*t4_12
    t4_30 = t4_20*t4_29
    t4_31 = t4_11*t4_13
    t4_32 = sin_1Omega**2
    t4_33 = t4_32*t4_4
    t4_34 = cos_1Omega*t4_33
    t4_35 = cos_1Omega**2
    t4_36 = t4_3*t4_35
    t4_37 = 12*t4_36
    t4_38 = sin_1Omega*t4_11
    t4_39 = t4_37*t4_38
    t4_40 = D*omega_c
    t4_41 = P*t4_40
    t4_42 = D**2
    t4_43 = t4_23*t4_42
    t4_44 = omega_c**4
    t4_45 = A*t4_44
    t4_46 = t4_25*t4_42
    t4_47 = omega_c**2
    t4_48 = A*t4_47
    t4_49 = t4_15*t4_48
    t4_50 = P*t4_14
    t4_51 = A**2
    t4_52 = t4_44*t4_51
    t4_53 = t4_50*t4_52
    t4_54 = P*t4_47
    t4_55 = omega_c**3
    t4_56 = D**3*t4_55
    t4_57 = t4_19*t4_56
    t4_58 = F**2
    t4_59 = k_t**2
    t4_60 = t4_58*t4_59
    t4_61 = t4_35*t4_60
    t4_62 = P*t4_60
    t4_63 = k_t**6*t4_4/k_sum**3
    t4_64 = t4_14*t4_8
    t4_65 = k_sum**(-2)
    t4_66 = k_t**5*t4_65
    t4_67 = k_t**4
    t4_68 = 1/k_sum
    t4_69 = t4_67*t4_68
    t4_70 = A*t4_55
    t4_71 = t4_20*t4_70
    t4_72 = 8*t4_3
    t4_73 = D*t4_70
    t4_74 = P*t4_72*t4_73
    t4_75 = t4_11*t4_12
    t4_76 = 12*t4_3
    t4_77 = P*t4_48
    t4_78 = t4_76*t4_77
    t4_79 = cos_1Omega*sin_1Omega
    t4_80 = t4_72*t4_79
    t4_81 = t4_40*t4_60
    t4_82 = omega_c**5*t4_51
    t4_83 = t4_14*t4_52
    t4_84 = t4_42*t4_47
    t4_85 = t4_4*t4_84
    t4_86 = cos_1Omega*t4_11
    t4_87 = t4_19*t4_32
    t4_88 = t4_77*t4_87
    t4_89 = t4_11*t4_52
    t4_90 = t4_32*t4_86
    t4_91 = 10*t4_3*t4_84
    t4_92 = t4_14*t4_48
    t4_93 = t4_48*t4_60
    t4_94 = F*t4_59*t4_68
    t4_95 = t4_65*t4_67
    t4_96 = t4_58*t4_95
    t4_97 = t4_35*t4_96
    t4_98 = P*t4_58
    t4_99 = t4_68*t4_9
    t4_100 = t4_98*t4_99
    t4_101 = t4_33*t4_95
    t4_102 = t4_17*t4_94
    t4_103 = t4_40*t4_96
    t4_104 = t4_58*t4_99
    t4_105 = t4_104*t4_40
    t4_106 = 16*t4_3*t4_79
    t4_107 = t4_13*t4_94
    t4_108 = sin_1Omega*t4_94
    t4_109 = t4_108*t4_37
    t4_110 = t4_12*t4_94
    t4_111 = t4_48*t4_58
    t4_112 = t4_111*t4_99
    t4_113 = cos_1Omega*t4_94
    t4_114 = t4_52*t4_94
    t4_115 = sin_1Omega*t4_7
    t4_116 = t4_19*t4_2
    t4_117 = D*t4_23
    t4_118 = D*t4_25
    t4_119 = t4_17*t4_4
    t4_120 = t4_21*t4_70
    t4_121 = sin_1Omega*t4_36
    t4_122 = 10*t4_121
    t4_123 = t4_76*t4_90
    t4_124 = t4_19*t4_24
    t4_125 = t4_115*t4_14
    t4_126 = t4_19*t4_77
    t4_127 = t4_19*t4_42
    t4_128 = t4_127*t4_45
    t4_129 = t4_27*t4_76
    t4_130 = t4_13*t4_48
    t4_131 = t4_29*t4_76
    t4_132 = P*t4_52
    t4_133 = t4_4*t4_40
    t4_134 = t4_14*t4_32
    t4_135 = t4_14*t4_84
    t4_136 = t4_127*t4_54
    t4_137 = 20*t4_121*t4_77
    t4_138 = t4_35*t4_85
    t4_139 = t4_32*t4_76
    t4_140 = t4_113*t4_139
    cubic_re = (-t4_1*t4_49 + t4_1*t4_5 + t4_1*t4_53 + t4_10*t4_8 - t4_100*t4_37 + t4_100*t4_87 + t4_101*t4_111
        - t4_101*t4_98 + t4_102*t4_22 - t4_102*t4_71 + t4_103*t4_80 - t4_105*t4_106 + t4_107*t4_34 - t4_109*t4_41
        + t4_109*t4_73 + t4_11*t4_16 + t4_110*t4_78 - t4_110*t4_83 - t4_110*t4_85 + t4_112*t4_37 - t4_112*t4_87
        - t4_113*t4_32*t4_91 - t4_113*t4_88 + t4_114*t4_34 - t4_16*t4_94 - t4_18*t4_22 + t4_18*t4_71 - t4_23*t4_24
        + t4_24*t4_25 + t4_26*t4_28 + t4_26*t4_30 + t4_27*t4_57 - t4_27*t4_74 + t4_28*t4_82 + t4_29*t4_57 - t4_29*t4_74
        + t4_30*t4_82 - t4_31*t4_34 - t4_33*t4_62 + t4_33*t4_93 - t4_34*t4_89 + t4_39*t4_41 - t4_39*t4_73 - t4_43*t4_45
        + t4_43*t4_54 + t4_45*t4_46 - t4_46*t4_54 + t4_49*t4_6 - t4_5*t4_6 + t4_50*t4_61 + t4_50*t4_97 - t4_53*t4_6
        - t4_61*t4_92 - t4_63*t4_8 + t4_64*t4_66 - t4_64*t4_69 - t4_75*t4_78 + t4_75*t4_83 + t4_75*t4_85 + t4_80*t4_81
        + t4_86*t4_88 + t4_90*t4_91 - t4_92*t4_97 - l*mg*t4_0/J_A)
    cubic_im = (-omega_c*t4_104*t4_20*t4_35 - t4_1*t4_120 - t4_10*t4_115 + t4_100*t4_106 - t4_102*t4_126 + t4_102*t4_135
        - t4_103*t4_134 + t4_105*t4_139 - t4_106*t4_112 + t4_107*t4_119 + t4_107*t4_122 - t4_108*t4_138 + t4_11*t4_137
        - t4_110*t4_22 + t4_110*t4_71 + t4_114*t4_119 + t4_114*t4_122 + t4_115*t4_63 - t4_116*t4_27 - t4_116*t4_29
        + t4_117*t4_26 + t4_117*t4_82 - t4_118*t4_26 - t4_118*t4_82 - t4_119*t4_31 - t4_119*t4_89 + t4_120*t4_6
        - t4_122*t4_31 - t4_122*t4_89 - t4_123*t4_41 + t4_123*t4_73 + t4_124*t4_27 + t4_124*t4_29 - t4_125*t4_66
        + t4_125*t4_69 + t4_126*t4_18 + t4_128*t4_27 + t4_128*t4_29 + t4_129*t4_130 - t4_129*t4_132 + t4_130*t4_131
        - t4_131*t4_132 + t4_133*t4_61 + t4_133*t4_97 - t4_134*t4_81 - t4_135*t4_18 - t4_136*t4_27 - t4_136*t4_29
        - t4_137*t4_94 + t4_138*t4_38 + t4_140*t4_41 - t4_140*t4_73 + t4_22*t4_75 + t4_23*t4_56 - t4_25*t4_56
        + t4_48*t4_80*t4_96 - t4_62*t4_80 - t4_71*t4_75 + t4_80*t4_93 - t4_80*t4_95*t4_98)
    # projection denominator 2 chi'(i Omega): 18 intermediate terms
    t5_0 = D*cos_2Omega
    t5_1 = 2*tau_c
    t5_2 = 4*omega_c*tau_c
    t5_3 = A*sin_2Omega
    t5_4 = tau_c**2
    t5_5 = 4*t5_4
    t5_6 = P*t5_5
    t5_7 = D*sin_2Omega
    t5_8 = omega_c*t5_5
    t5_9 = 2*F*t5_4
    t5_10 = k_t*t5_9
    t5_11 = cos_2Omega*t5_10
    t5_12 = sin_2Omega*t5_10
    t5_13 = A*cos_2Omega
    t5_14 = omega_c**2*t5_5
    t5_15 = k_t**2*t5_9/k_sum
    t5_16 = cos_1Omega*t5_15
    t5_17 = sin_1Omega*t5_15
    denominator_re = (-cos_1Omega*t5_11 + cos_2Omega*t5_16 - cos_2Omega*t5_6 - sin_1Omega*t5_12 + sin_2Omega*t5_17
        + t5_0*t5_1 + t5_13*t5_14 + t5_2*t5_3 - t5_7*t5_8)
    denominator_im = (cos_1Omega*t5_12 + cos_2Omega**2*t5_2 + cos_2Omega*t5_17 - sin_1Omega*t5_11 + sin_2Omega**2*t5_2
        - sin_2Omega*t5_16 + sin_2Omega*t5_6 - t5_0*t5_8 - t5_1*t5_7 + t5_13*t5_2 - t5_14*t5_3)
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
    # harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms
    cos_2Omega = cos_1Omega**2 - sin_1Omega**2
    sin_2Omega = 2*cos_1Omega*sin_1Omega
    # coefficient of R'(T_1) in the secular terms (31): 13 intermediate terms
    t3_0 = D*tau_c
    t3_1 = 2*omega_c
    t3_2 = t3_1*tau_c
    t3_3 = A*sin_2Omega
    t3_4 = tau_c**2
    t3_5 = 2*t3_4
    t3_6 = P*t3_5
    t3_7 = D*t3_1*t3_4
    t3_8 = F*t3_4
    t3_9 = k_t*t3_8
    t3_10 = A*cos_2Omega
    t3_11 = omega_c**2*t3_5
    t3_12 = k_t**2*t3_8/k_sum
    rdot_re = (cos_1Omega*t3_12 - cos_1Omega*t3_9 + cos_2Omega*t3_0 - cos_2Omega*t3_6 - sin_2Omega*t3_7 + t3_10*t3_11
        + t3_2*t3_3)
    rdot_im = (-cos_2Omega*t3_7 - sin_1Omega*t3_12 + sin_1Omega*t3_9 - sin_2Omega*t3_0 + sin_2Omega*t3_6 + t3_10*t3_2
        - t3_11*t3_3 + t3_2)
    # R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 11 intermediate terms
    t4_0 = tau_c**2
    t4_1 = D*omega_c
    t4_2 = A*omega_c**2
    t4_3 = -P*sin_1Omega + cos_1Omega*t4_1 + sin_1Omega*t4_2
    t4_4 = -t4_3
    t4_5 = F*k_t*(k_sum - k_t)/k_sum + P*cos_1Omega - cos_1Omega*t4_2 + sin_1Omega*t4_1
    t4_6 = 2*t4_3*t4_5
    t4_7 = -t4_3**2 + t4_5**2
    t4_8 = cos_1Omega*t4_6 - sin_1Omega*t4_7
    t4_9 = cos_1Omega*t4_7 + sin_1Omega*t4_6
    t4_10 = J_A**2*t4_0
    cubic_g_re = (1/2)*l*mg*t4_0/J_A
    cubic_g_im = 0
    cubic_s_re = -t4_10*(-t4_4*t4_8 + t4_5*t4_9)
    cubic_s_im = -t4_10*(t4_4*t4_9 + t4_5*t4_8)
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
    alpha_B = sqrt(-B/A) (Nm), A and B from paper_acceleration_delta_split; it exists only where A B < 0.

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
