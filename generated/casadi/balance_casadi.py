# generated from templates/casadi/balance_casadi.py.jinja — do not edit
"""CasADi (SX) functions of the delayed human-balance model, for optimisation and continuation.

Every builder returns a ``casadi.Function``.  Physical parameters come in one 9-vector ``p`` in
the order of :data:`PARAMETERS`; the other inputs are scalars named as in the C library
(generated/c/balance.h).  Complex quantities are split into real and imaginary parts.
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


def derived_parameters() -> ca.Function:
    """Derived parameters a, b, r_0 and F_r of the normalised equation (7).

    Paper equation (3), (7), (23).

    Inputs: p.  Outputs: a, b, r_0, F_r.
    """
    p = ca.SX.sym("p", 9)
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
        [p],
        [r_a, r_b, r_r_0, r_F_r],
        ["p"],
        ["a", "b", "r_0", "F_r"],
    )


def characteristic_function() -> ca.Function:
    """Characteristic function (8) at complex lambda; lambda- and tau-derivatives by CasADi AD.

    Paper equation (8).
    D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}
                + F k_f r_0 e^{-lambda tau}

    Inputs: p, tau, lambda_re, lambda_im.  Outputs: value_re, value_im, d_lambda_re, d_lambda_im, d_tau_re, d_tau_im.
    """
    p = ca.SX.sym("p", 9)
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
    # derived parameters (after (3), (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    a = t0_0*(-k_t + l*mg)
    b = k_t**2*t0_0*t0_1
    r_0 = k_t*t0_1
    # output terms: 10 intermediate terms
    u0 = lambda_re*tau
    u1 = ca.exp(-2*u0)
    u2 = lambda_im*tau
    u3 = 2*u2
    u4 = ca.cos(u3)
    u5 = u1*u4
    u6 = F*k_f*r_0*ca.exp(-u0)
    u7 = ca.sin(u3)
    u8 = lambda_im*u1
    u9 = u1*u7
    r_value_re = D*(lambda_re*u5 + u7*u8) + P*u5 - a - b - lambda_im**2 + lambda_re**2 + u6*ca.cos(u2)
    r_value_im = D*(-lambda_re*u9 + u4*u8) - P*u9 + 2*lambda_im*lambda_re - u6*ca.sin(u2)
    r_d_lambda_re = ca.jacobian(r_value_re, lambda_re)
    r_d_lambda_im = ca.jacobian(r_value_im, lambda_re)
    r_d_tau_re = ca.jacobian(r_value_re, tau)
    r_d_tau_im = ca.jacobian(r_value_im, tau)
    return ca.Function(
        "characteristic_function",
        [p, tau, lambda_re, lambda_im],
        [r_value_re, r_value_im, r_d_lambda_re, r_d_lambda_im, r_d_tau_re, r_d_tau_im],
        ["p", "tau", "lambda_re", "lambda_im"],
        ["value_re", "value_im", "d_lambda_re", "d_lambda_im", "d_tau_re", "d_tau_im"],
    )


def static_boundary() -> ca.Function:
    """Static boundary (12): the P at which lambda = 0 is a root of (8) (any D).

    Paper equation (12).

    Inputs: p.  Outputs: P_boundary.
    """
    p = ca.SX.sym("p", 9)
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    # derived parameters (after (3), (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    a = t0_0*(-k_t + l*mg)
    b = k_t**2*t0_0*t0_1
    r_0 = k_t*t0_1
    # output terms: 0 intermediate terms
    r_P_boundary = -F*k_f*r_0 + a + b
    return ca.Function(
        "static_boundary",
        [p],
        [r_P_boundary],
        ["p"],
        ["P_boundary"],
    )


def d_subdivision() -> ca.Function:
    """D-subdivision point (13), (14): (P, D) for which lambda = i omega is a root.

    Paper equation (13), (14).

    Inputs: p, omega, tau.  Outputs: P_boundary, D_boundary.
    """
    p = ca.SX.sym("p", 9)
    omega = ca.SX.sym("omega")
    tau = ca.SX.sym("tau")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    # derived parameters (after (3), (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    a = t0_0*(-k_t + l*mg)
    b = k_t**2*t0_0*t0_1
    r_0 = k_t*t0_1
    # output terms: 6 intermediate terms
    u0 = omega**2
    u1 = omega*tau
    u2 = F*k_f*r_0
    u3 = ca.sin(u1)
    u4 = 2*u3**2
    u5 = ca.sin(2*u1)
    r_P_boundary = -a*u4 + a - b*u4 + b - u0*u4 + u0 - u2*ca.cos(u1)
    r_D_boundary = (a*u5 + b*u5 + u0*u5 - u2*u3)/omega
    return ca.Function(
        "d_subdivision",
        [p, omega, tau],
        [r_P_boundary, r_D_boundary],
        ["p", "omega", "tau"],
        ["P_boundary", "D_boundary"],
    )


def octic_coefficients() -> ca.Function:
    """alpha_1 ... alpha_4 of the frequency equation (17).

    Paper equation (17).
    omega^8 + alpha_1 omega^6 + alpha_2 omega^4 + alpha_3 omega^2 + alpha_4 = 0,
    a quartic in s = omega^2.

    Inputs: p.  Outputs: alpha_1, alpha_2, alpha_3, alpha_4.
    """
    p = ca.SX.sym("p", 9)
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # derived parameters (after (3), (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    a = t0_0*(-k_t + l*mg)
    b = k_t**2*t0_0*t0_1
    r_0 = k_t*t0_1
    # output terms: 16 intermediate terms
    u0 = 4*a
    u1 = 4*b
    u2 = D**2
    u3 = 2*u2
    u4 = P**2
    u5 = 2*u4
    u6 = a**2
    u7 = b**2
    u8 = u0*u2
    u9 = F**2*k_f**2*r_0**2
    u10 = a**3
    u11 = b**3
    u12 = u0*u4
    u13 = 2*u9
    u14 = P*u13
    u15 = a*u13
    r_alpha_1 = u0 + u1 - u3
    r_alpha_2 = D**4 + 12*a*b - u1*u2 - u5 + 6*u6 + 6*u7 - u8 - u9
    r_alpha_3 = 12*a*u7 - b*u13 + 12*b*u6 - b*u8 - u1*u4 + 4*u10 + 4*u11 - u12 - u14 - u15 + 2*u2*u4 - u2*u9 - u3*u6 - u3*u7
    r_alpha_4 = P**4 + a**4 + 4*a*u11 - a*u14 + b**4 + 4*b*u10 - b*u12 - b*u14 - b*u15 - u4*u9 - u5*u6 - u5*u7 + 6*u6*u7 - u6*u9 - u7*u9
    return ca.Function(
        "octic_coefficients",
        [p],
        [r_alpha_1, r_alpha_2, r_alpha_3, r_alpha_4],
        ["p"],
        ["alpha_1", "alpha_2", "alpha_3", "alpha_4"],
    )


def harmonic_terms() -> ca.Function:
    """cos(omega tau) (15) and sin(omega tau) (16) on the imaginary axis.

    Paper equation (15), (16).

    Inputs: p, omega.  Outputs: cos_omega_tau, sin_omega_tau.
    """
    p = ca.SX.sym("p", 9)
    omega = ca.SX.sym("omega")
    k_t = p[0]
    mg = p[1]
    l = p[2]
    J_A = p[3]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # derived parameters (after (3), (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    a = t0_0*(-k_t + l*mg)
    b = k_t**2*t0_0*t0_1
    r_0 = k_t*t0_1
    # output terms: 3 intermediate terms
    u0 = omega**2
    u1 = 2*a
    u2 = F*k_f*r_0/(-D**2*u0 - P**2 + a**2 + b**2 + 2*b*u0 + b*u1 + omega**4 + u0*u1)
    r_cos_omega_tau = u2*(P + a + b + u0)
    r_sin_omega_tau = D*omega*u2
    return ca.Function(
        "harmonic_terms",
        [p, omega],
        [r_cos_omega_tau, r_sin_omega_tau],
        ["p", "omega"],
        ["cos_omega_tau", "sin_omega_tau"],
    )


def crossing_direction() -> ca.Function:
    """Crossing direction (19): d lambda/d tau at lambda = i omega.

    Paper equation (19).
    Re > 0: the root pair moves into the right half-plane as tau grows.

    Inputs: p, omega, tau.  Outputs: re_dlambda_dtau, im_dlambda_dtau.
    """
    p = ca.SX.sym("p", 9)
    omega = ca.SX.sym("omega")
    tau = ca.SX.sym("tau")
    k_t = p[0]
    k_f = p[4]
    F = p[5]
    P = p[6]
    D = p[7]
    # derived parameters (after (3), (7), (23)): 0 intermediate terms
    r_0 = k_t/(k_f + k_t)
    # output terms: 14 intermediate terms
    u0 = omega*tau
    u1 = 2*u0
    u2 = 2*omega
    u3 = F*k_f*r_0
    u4 = u3*ca.sin(u0)
    u5 = D*u1 + tau*u4 - u2*ca.cos(u1)
    u6 = -u5
    u7 = 2*P
    u8 = u3*ca.cos(u0)
    u9 = -D + tau*u7 + tau*u8 + u2*ca.sin(u1)
    u10 = 1/(u5**2 + u9**2)
    u11 = u10*u7
    u12 = u10*u8
    u13 = -D*u2 - u4
    r_re_dlambda_dtau = -omega*(u10*u13*u9 - u11*u6 - u12*u6)
    r_im_dlambda_dtau = omega*(-u10*u13*u6 - u11*u9 - u12*u9)
    return ca.Function(
        "crossing_direction",
        [p, omega, tau],
        [r_re_dlambda_dtau, r_im_dlambda_dtau],
        ["p", "omega", "tau"],
        ["re_dlambda_dtau", "im_dlambda_dtau"],
    )


def cubic_coefficients() -> ca.Function:
    """rho_g and the ten p_ijk of the cubic equation (23) at tau = tau_c.

    Paper equation (23).
    p_ijk multiplies x^i(T-2) x'^j(T-2) x^k(T-1), in scaled time T = t/tau.

    Inputs: p, tau_c.  Outputs: rho_g, p_300, p_210, p_201, p_120, p_111, p_102, p_030, p_021, p_012, p_003.
    """
    p = ca.SX.sym("p", 9)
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
    # derived parameters (after (3), (7), (23)): 0 intermediate terms
    F_r = F*k_f*k_t/(k_f + k_t)
    # output terms: 8 intermediate terms
    u0 = tau_c**2
    u1 = J_A**2/alpha**2
    u2 = u0*u1
    u3 = (1/3)*u2
    u4 = P**2
    u5 = D*tau_c*u1
    u6 = D**2*u1
    u7 = F_r**2
    r_rho_g = -1/6*l*mg*u0/J_A
    r_p_300 = P**3*u3
    r_p_210 = u4*u5
    r_p_201 = F_r*u2*u4
    r_p_120 = P*u6
    r_p_111 = 2*F_r*P*u5
    r_p_102 = P*u2*u7
    r_p_030 = (1/3)*D**3*u1/tau_c
    r_p_021 = F_r*u6
    r_p_012 = u5*u7
    r_p_003 = F_r**3*u3
    return ca.Function(
        "cubic_coefficients",
        [p, tau_c],
        [r_rho_g, r_p_300, r_p_210, r_p_201, r_p_120, r_p_111, r_p_102, r_p_030, r_p_021, r_p_012, r_p_003],
        ["p", "tau_c"],
        ["rho_g", "p_300", "p_210", "p_201", "p_120", "p_111", "p_102", "p_030", "p_021", "p_012", "p_003"],
    )


def hopf_coefficients() -> ca.Function:
    """gamma and Delta of the amplitude equation (32), (33), scaled time T = t/tau.

    Paper equation (32), (33).
    R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.

    Inputs: p, omega_c, tau_c.  Outputs: re_gamma, im_gamma, re_delta, im_delta.
    """
    p = ca.SX.sym("p", 9)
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
    # derived parameters (after (3), (7), (23)): 2 intermediate terms
    t0_0 = 1/J_A
    t0_1 = 1/(k_f + k_t)
    a = t0_0*(-k_t + l*mg)
    b = k_t**2*t0_0*t0_1
    F_r = F*k_f*k_t*t0_1
    # cubic coefficients rho_g and p_ijk of (23): 8 intermediate terms
    t1_0 = tau_c**2
    t1_1 = J_A**2/alpha**2
    t1_2 = t1_0*t1_1
    t1_3 = (1/3)*t1_2
    t1_4 = P**2
    t1_5 = D*t1_1*tau_c
    t1_6 = D**2*t1_1
    t1_7 = F_r**2
    rho_g = -1/6*l*mg*t1_0/J_A
    p_300 = P**3*t1_3
    p_210 = t1_4*t1_5
    p_201 = F_r*t1_2*t1_4
    p_120 = P*t1_6
    p_111 = 2*F_r*P*t1_5
    p_102 = P*t1_2*t1_7
    p_030 = (1/3)*D**3*t1_1/tau_c
    p_021 = F_r*t1_6
    p_012 = t1_5*t1_7
    p_003 = F_r**3*t1_3
    # gamma: numerator and denominator split into real and imaginary parts: 9 intermediate terms
    t2_0 = 2*P
    t2_1 = omega_c*tau_c
    t2_2 = ca.cos(t2_1)
    t2_3 = 2*F_r
    t2_4 = 2*t2_1
    t2_5 = ca.cos(t2_4)
    t2_6 = ca.sin(t2_1)
    t2_7 = ca.sin(t2_4)
    t2_8 = F_r*tau_c
    gamma_num_re = 2*a*t2_5 + 2*b*t2_5 - t2_0 - t2_2*t2_3
    gamma_num_im = -D*omega_c + 2*a*t2_7 + 2*b*t2_7 - t2_3*t2_6
    gamma_den_re = D - 2*omega_c*t2_7 - t2_0*tau_c - t2_2*t2_8
    gamma_den_im = -D*t2_4 + 2*omega_c*t2_5 - t2_6*t2_8
    # Delta: numerator and denominator split into real and imaginary parts: 26 intermediate terms
    t3_0 = omega_c*tau_c
    t3_1 = ca.cos(t3_0)
    t3_2 = 2*p_102
    t3_3 = 3*t3_0
    t3_4 = ca.cos(t3_3)
    t3_5 = 3*p_300
    t3_6 = 2*t3_0
    t3_7 = ca.cos(t3_6)
    t3_8 = 3*p_003
    t3_9 = 2*p_201
    t3_10 = 3*rho_g
    t3_11 = tau_c**2
    t3_12 = omega_c**2*t3_11
    t3_13 = p_021*t3_12
    t3_14 = ca.sin(t3_0)
    t3_15 = p_012*t3_6
    t3_16 = ca.sin(t3_3)
    t3_17 = p_012*t3_0
    t3_18 = p_210*t3_0
    t3_19 = p_120*t3_12
    t3_20 = 3*omega_c**3*p_030*tau_c**3
    t3_21 = 2*t3_13
    t3_22 = ca.sin(t3_6)
    t3_23 = F_r*t3_11
    t3_24 = 2*t3_11
    t3_25 = P*t3_24
    Delta_num_re = p_102*t3_4 + p_201 + t3_1*t3_19 + t3_1*t3_2 + t3_1*t3_5 + t3_10*t3_4 - t3_13 - t3_14*t3_15 - t3_14*t3_18 - t3_14*t3_20 + t3_16*t3_17 + t3_21*t3_7 + t3_7*t3_8 + t3_7*t3_9
    Delta_num_im = p_102*t3_16 + p_111*t3_0 + t3_1*t3_15 + t3_1*t3_18 + t3_1*t3_20 + t3_10*t3_16 + t3_14*t3_19 + t3_14*t3_2 + t3_14*t3_5 - t3_17*t3_4 + t3_21*t3_22 + t3_22*t3_8 + t3_22*t3_9
    Delta_den_re = 2*D*omega_c*t3_11*t3_14 + D*t3_1*tau_c - t3_1*t3_25 - t3_16*t3_6 - t3_23*t3_7
    Delta_den_im = -D*omega_c*t3_1*t3_24 + D*t3_14*tau_c + 2*omega_c*t3_4*tau_c - t3_14*t3_25 - t3_22*t3_23
    # output terms: 2 intermediate terms
    u0 = 1/(gamma_den_im**2 + gamma_den_re**2)
    u1 = 1/(Delta_den_im**2 + Delta_den_re**2)
    r_re_gamma = u0*(gamma_den_im*gamma_num_im + gamma_den_re*gamma_num_re)
    r_im_gamma = u0*(-gamma_den_im*gamma_num_re + gamma_den_re*gamma_num_im)
    r_re_delta = u1*(Delta_den_im*Delta_num_im + Delta_den_re*Delta_num_re)
    r_im_delta = u1*(-Delta_den_im*Delta_num_re + Delta_den_re*Delta_num_im)
    return ca.Function(
        "hopf_coefficients",
        [p, omega_c, tau_c],
        [r_re_gamma, r_im_gamma, r_re_delta, r_im_delta],
        ["p", "omega_c", "tau_c"],
        ["re_gamma", "im_gamma", "re_delta", "im_delta"],
    )


def steady_amplitude() -> ca.Function:
    """Steady amplitude (36) of the bifurcating periodic solution.

    Paper equation (36).
    rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta) (rad).

    Inputs: re_gamma, re_delta, tau, tau_c.  Outputs: rho.
    """
    re_gamma = ca.SX.sym("re_gamma")
    re_delta = ca.SX.sym("re_delta")
    tau = ca.SX.sym("tau")
    tau_c = ca.SX.sym("tau_c")
    # output terms: 0 intermediate terms
    r_rho = 2*ca.sqrt(-re_gamma*(tau - tau_c)/re_delta)
    return ca.Function(
        "steady_amplitude",
        [re_gamma, re_delta, tau, tau_c],
        [r_rho],
        ["re_gamma", "re_delta", "tau", "tau_c"],
        ["rho"],
    )


def control_torque() -> ca.Function:
    """Saturated delayed control torque Q of (5).

    Paper equation (5).
    Q = alpha tanh[(K_p phi(t-2tau) + K_d phi'(t-2tau) + K_f M_f(t-tau))/alpha],
    K_p = J_A P, K_d = J_A D, K_f = J_A F.

    Inputs: p, phi_tau1, dphi_tau2, M_tau3.  Outputs: Q.
    """
    p = ca.SX.sym("p", 9)
    phi_tau1 = ca.SX.sym("phi_tau1")
    dphi_tau2 = ca.SX.sym("dphi_tau2")
    M_tau3 = ca.SX.sym("M_tau3")
    J_A = p[3]
    F = p[5]
    P = p[6]
    D = p[7]
    alpha = p[8]
    # output terms: 0 intermediate terms
    r_Q = alpha*ca.tanh((D*J_A*dphi_tau2 + F*J_A*M_tau3 + J_A*P*phi_tau1)/alpha)
    return ca.Function(
        "control_torque",
        [p, phi_tau1, dphi_tau2, M_tau3],
        [r_Q],
        ["p", "phi_tau1", "dphi_tau2", "M_tau3"],
        ["Q"],
    )


def rhs() -> ca.Function:
    """Right-hand side phi'' of the full nonlinear model (3) with (4), (5).

    Paper equation (3), (4), (5).
    For simulation on a controller: current and delayed states in, phi'' out.

    Inputs: p, phi, phi_tau3, phi_tau1, dphi_tau2.  Outputs: phi_ddot.
    """
    p = ca.SX.sym("p", 9)
    phi = ca.SX.sym("phi")
    phi_tau3 = ca.SX.sym("phi_tau3")
    phi_tau1 = ca.SX.sym("phi_tau1")
    dphi_tau2 = ca.SX.sym("dphi_tau2")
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
    u2 = l*mg*ca.sin(phi)
    u3 = alpha*ca.tanh((D*J_A*dphi_tau2 + F*J_A*phi_tau3*u0*u1 + J_A*P*phi_tau1)/alpha)
    r_phi_ddot = -u0*(-k_f*u2 + k_f*u3 - k_t*u2 + k_t*u3 + phi*u1)/J_A
    return ca.Function(
        "rhs",
        [p, phi, phi_tau3, phi_tau1, dphi_tau2],
        [r_phi_ddot],
        ["p", "phi", "phi_tau3", "phi_tau1", "dphi_tau2"],
        ["phi_ddot"],
    )


def rhs_jacobian() -> ca.Function:
    """Right-hand side phi'' of the full nonlinear model (3) with (4), (5).

    Paper equation (3), (4), (5).
    For simulation on a controller: current and delayed states in, phi'' out.

    Inputs: p, phi, phi_tau3, phi_tau1, dphi_tau2.  Outputs: phi_ddot, jacobian (1 x 4: d/d phi, phi_tau3, phi_tau1, dphi_tau2).
    """
    p = ca.SX.sym("p", 9)
    phi = ca.SX.sym("phi")
    phi_tau3 = ca.SX.sym("phi_tau3")
    phi_tau1 = ca.SX.sym("phi_tau1")
    dphi_tau2 = ca.SX.sym("dphi_tau2")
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
    u2 = l*mg*ca.sin(phi)
    u3 = alpha*ca.tanh((D*J_A*dphi_tau2 + F*J_A*phi_tau3*u0*u1 + J_A*P*phi_tau1)/alpha)
    r_phi_ddot = -u0*(-k_f*u2 + k_f*u3 - k_t*u2 + k_t*u3 + phi*u1)/J_A
    jacobian = ca.jacobian(ca.vertcat(r_phi_ddot),
                           ca.vertcat(phi, phi_tau3, phi_tau1, dphi_tau2))
    return ca.Function(
        "rhs_jacobian",
        [p, phi, phi_tau3, phi_tau1, dphi_tau2],
        [r_phi_ddot, jacobian],
        ["p", "phi", "phi_tau3", "phi_tau1", "dphi_tau2"],
        ["phi_ddot", "jacobian"],
    )


def scaled_rhs() -> ca.Function:
    """Right-hand side of the full model in scaled time T = t/tau (22).

    Paper equation (22).
    Delays 1 (foot pressure) and 2 (position, velocity) in T.

    Inputs: p, x_0, x_1, x_2, v_2, tau.  Outputs: x_ddot.
    """
    p = ca.SX.sym("p", 9)
    x_0 = ca.SX.sym("x_0")
    x_1 = ca.SX.sym("x_1")
    x_2 = ca.SX.sym("x_2")
    v_2 = ca.SX.sym("v_2")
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
    u4 = alpha*ca.tanh(J_A*u1*(D*u0*v_2 + F*tau*u2*x_1 + P*tau*u0*x_2)/(alpha*tau))
    r_x_ddot = -tau**2*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A
    return ca.Function(
        "scaled_rhs",
        [p, x_0, x_1, x_2, v_2, tau],
        [r_x_ddot],
        ["p", "x_0", "x_1", "x_2", "v_2", "tau"],
        ["x_ddot"],
    )


def scaled_rhs_jacobian() -> ca.Function:
    """Right-hand side of the full model in scaled time T = t/tau (22).

    Paper equation (22).
    Delays 1 (foot pressure) and 2 (position, velocity) in T.

    Inputs: p, x_0, x_1, x_2, v_2, tau.  Outputs: x_ddot, jacobian (1 x 5: d/d x_0, x_1, x_2, v_2, tau).
    """
    p = ca.SX.sym("p", 9)
    x_0 = ca.SX.sym("x_0")
    x_1 = ca.SX.sym("x_1")
    x_2 = ca.SX.sym("x_2")
    v_2 = ca.SX.sym("v_2")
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
    u4 = alpha*ca.tanh(J_A*u1*(D*u0*v_2 + F*tau*u2*x_1 + P*tau*u0*x_2)/(alpha*tau))
    r_x_ddot = -tau**2*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A
    jacobian = ca.jacobian(ca.vertcat(r_x_ddot),
                           ca.vertcat(x_0, x_1, x_2, v_2, tau))
    return ca.Function(
        "scaled_rhs_jacobian",
        [p, x_0, x_1, x_2, v_2, tau],
        [r_x_ddot, jacobian],
        ["p", "x_0", "x_1", "x_2", "v_2", "tau"],
        ["x_ddot", "jacobian"],
    )


#: every builder by name
BUILDERS = {
    "derived_parameters": derived_parameters,
    "characteristic_function": characteristic_function,
    "static_boundary": static_boundary,
    "d_subdivision": d_subdivision,
    "octic_coefficients": octic_coefficients,
    "harmonic_terms": harmonic_terms,
    "crossing_direction": crossing_direction,
    "cubic_coefficients": cubic_coefficients,
    "hopf_coefficients": hopf_coefficients,
    "steady_amplitude": steady_amplitude,
    "control_torque": control_torque,
    "rhs": rhs,
    "rhs_jacobian": rhs_jacobian,
    "scaled_rhs": scaled_rhs,
    "scaled_rhs_jacobian": scaled_rhs_jacobian,
}
