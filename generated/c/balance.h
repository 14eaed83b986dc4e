/* generated from templates/c/balance.h.jinja — do not edit */
/**
 * @file balance.h
 * @brief Delayed human-balance model: closed forms and Hopf analysis in C99.
 *
 * Inverted pendulum on a compliant foot with delayed, saturated PD + foot-pressure feedback.
 * Every function takes const inputs, writes its outputs through pointers only on success,
 * returns a balance_status, allocates no memory, has no global state and does no I/O.
 * Link with -lm.
 */
#ifndef BALANCE_H
#define BALANCE_H

#ifdef __cplusplus
extern "C" {
#endif

/** Status returned by every function of the library. */
typedef enum balance_status {
    BALANCE_OK = 0, /**< success; every output is finite */
    BALANCE_INVALID_ARGUMENT = 1, /**< a NULL pointer, or a scalar argument outside its domain */
    BALANCE_INVALID_PARAMETER = 2, /**< the physical parameters have no meaning (balance_check_parameters) */
    BALANCE_NONFINITE = 3, /**< the result overflowed or is undefined (division by zero) at this point */
    BALANCE_NO_SOLUTION = 4, /**< the requested quantity does not exist here (e.g. (36) below tau_c) */
    BALANCE_NO_CROSSING = 5, /**< no loss of stability for 0 < tau <= tau_max */
    BALANCE_BUFFER_TOO_SMALL = 6, /**< more crossings than the buffer holds (count says how many) */
    BALANCE_LIMIT_REACHED = 7 /**< more than BALANCE_MAX_CROSSINGS crossings below tau_max */
} balance_status;

/** Upper bound on the number of crossings the root solvers scan below tau_max. */
#define BALANCE_MAX_CROSSINGS 100000

/** Physical parameters of the model (Table 1 and point M of the paper). */
typedef struct balance_params {
    double k_t; /**< ankle stiffness k_t (Nm) */
    double mg; /**< body weight m g (N) */
    double l; /**< heel to centre-of-mass distance l (m) */
    double J_A; /**< inertia about the ankle J_A (kg m^2) */
    double k_f; /**< foot torsional stiffness k_f (Nm) */
    double F; /**< foot-pressure gain F = K_f/J_A (kg^-1 m^-2) */
    double P; /**< position gain P = K_p/J_A (s^-2) */
    double D; /**< velocity gain D = K_d/J_A (s^-1) */
    double alpha; /**< active torque limit alpha (Nm) */
} balance_params;

/** Derived parameters a, b, r_0 and F_r of the normalised equation (7). */
typedef struct balance_derived {
    double a; /**< a = (m g l - k_t)/J_A, after (7) (s^-2) */
    double b; /**< b = k_t^2/(J_A (k_f + k_t)), after (7) (s^-2) */
    double r_0; /**< r_0 = k_t/(k_f + k_t), after (3) */
    double F_r; /**< F_r = F k_f r_0, after (23) (s^-2) */
} balance_derived;

/** Characteristic function (8) and its lambda- and tau-derivatives at complex lambda. */
typedef struct balance_characteristic {
    double value_re; /**< Re D(lambda) */
    double value_im; /**< Im D(lambda) */
    double d_lambda_re; /**< Re dD/dlambda */
    double d_lambda_im; /**< Im dD/dlambda */
    double d_tau_re; /**< Re dD/dtau */
    double d_tau_im; /**< Im dD/dtau */
} balance_characteristic;

/** (8) at lambda = i omega split into real and imaginary parts, with their omega- and tau-derivatives (the Jacobian of Newton's method on (8)). */
typedef struct balance_on_axis {
    double value_re; /**< Re D(i omega) */
    double value_im; /**< Im D(i omega) */
    double d_omega_re; /**< d Re D(i omega) / d omega */
    double d_omega_im; /**< d Im D(i omega) / d omega */
    double d_tau_re; /**< d Re D(i omega) / d tau */
    double d_tau_im; /**< d Im D(i omega) / d tau */
} balance_on_axis;

/** (8) at tau = 0: lambda^2 + c_1 lambda + c_0. */
typedef struct balance_quadratic {
    double c_1; /**< coefficient of lambda */
    double c_0; /**< constant term */
} balance_quadratic;

/** alpha_1 ... alpha_4 of the frequency equation (17). */
typedef struct balance_octic {
    double alpha_1; /**< alpha_1 of (17) */
    double alpha_2; /**< alpha_2 of (17) */
    double alpha_3; /**< alpha_3 of (17) */
    double alpha_4; /**< alpha_4 of (17) */
} balance_octic;

/** rho_g and the ten p_ijk of the cubic equation (23) at tau = tau_c. */
typedef struct balance_cubic {
    double rho_g; /**< rho_g of (23), coefficient of x^3(T) */
    double p_300; /**< p_300 of (23) */
    double p_210; /**< p_210 of (23) */
    double p_201; /**< p_201 of (23) */
    double p_120; /**< p_120 of (23) */
    double p_111; /**< p_111 of (23) */
    double p_102; /**< p_102 of (23) */
    double p_030; /**< p_030 of (23) */
    double p_021; /**< p_021 of (23) */
    double p_012; /**< p_012 of (23) */
    double p_003; /**< p_003 of (23) */
} balance_cubic;

/** gamma and Delta of the amplitude equation (32), (33), scaled time T = t/tau. */
typedef struct balance_hopf {
    double re_gamma; /**< Re gamma (per unit of mu, s^-1) */
    double im_gamma; /**< Im gamma */
    double re_delta; /**< Re Delta */
    double im_delta; /**< Im Delta */
} balance_hopf;

/** phi'' of (3) and its Jacobian in the current and delayed states. */
typedef struct balance_rhs_derivatives {
    double phi_ddot; /**< phi''(t) (rad/s^2) */
    double d_phi; /**< d phi_ddot / d phi */
    double d_phi_tau3; /**< d phi_ddot / d phi_tau3 */
    double d_phi_tau1; /**< d phi_ddot / d phi_tau1 */
    double d_dphi_tau2; /**< d phi_ddot / d dphi_tau2 */
} balance_rhs_derivatives;

/** d^2x/dT^2 in scaled time (22) and its Jacobian in states and tau. */
typedef struct balance_scaled_rhs_derivatives {
    double x_ddot; /**< d^2x/dT^2 (rad) */
    double d_x_0; /**< d x_ddot / d x_0 */
    double d_x_1; /**< d x_ddot / d x_1 */
    double d_x_2; /**< d x_ddot / d x_2 */
    double d_v_2; /**< d x_ddot / d v_2 */
    double d_tau; /**< d x_ddot / d tau */
} balance_scaled_rhs_derivatives;

/** A pair of roots +-i omega of (8) at delay tau, (18), (19). */
typedef struct balance_crossing {
    double tau; /**< delay tau at which +-i omega is a root (s) */
    double omega; /**< frequency omega (rad/s) */
    double re_dlambda_dtau; /**< Re d lambda/d tau there, (19) (s^-2) */
    int direction; /**< sign of (19): +1 into the right half-plane, -1 out, 0 tangent */
    int branch; /**< k of (18): tau = (theta + 2 k pi)/omega */
} balance_crossing;

/** The first loss of stability and its Hopf coefficients (33). */
typedef struct balance_hopf_result {
    double tau_c; /**< critical delay tau_c (s) */
    double omega_c; /**< critical frequency omega_c (rad/s) */
    double re_gamma; /**< Re gamma (scaled time) */
    double im_gamma; /**< Im gamma */
    double re_delta; /**< Re Delta (scaled time) */
    double im_delta; /**< Im Delta */
    int supercritical; /**< 1 if Re Delta < 0 (supercritical), else 0 */
    int branch; /**< k of (18) of the critical crossing */
    int unstable_roots_at_zero_delay; /**< roots of (8) with Re > 0 at tau = 0 */
} balance_hopf_result;

/**
 * @brief Check a parameter set: every field finite,
 *        J_A > 0,
 *        alpha > 0,
 *        m g > 0,
 *        l > 0,
 *        k_t >= 0 and k_f >= 0,
 *        k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined).
 * @return BALANCE_OK, BALANCE_INVALID_ARGUMENT (NULL) or BALANCE_INVALID_PARAMETER.
 */
balance_status balance_check_parameters(const balance_params *p);

/** @brief A static, human-readable description of a status code (never NULL). */
const char *balance_status_message(balance_status status);

/**
 * @brief Derived parameters a, b, r_0 and F_r of the normalised equation (7).
 *
 * Paper equation (3), (7), (23).
 *
 * Derived by SymPy (12 operations after CSE):
 *   a, b (after (7)), r_0 (after (3)) and F_r = F k_f r_0 (after (23)).
 *   -(a + b) is the coefficient of phi in (7).  The split follows the paper: a is the part
 *   that does not depend on the foot, a = lim_{k_f -> oo} (a + b), and b is the rest.
 *   F_r is the coefficient of phi(t - tau) in (7).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[out] out a, b, r_0, F_r (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_derived_parameters(const balance_params *p, balance_derived *out);

/**
 * @brief Characteristic function (8) and its lambda- and tau-derivatives at complex lambda.
 *
 * Paper equation (8).
 * D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}
 *             + F k_f r_0 e^{-lambda tau}
 *
 * Derived by SymPy (105 operations after CSE):
 *   (8): D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}
 *   + F k_f r_0 e^{-lambda tau}.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] tau delay tau (s); must be positive
 * @param[in] lambda_re Re lambda (s^-1); must be finite
 * @param[in] lambda_im Im lambda (s^-1); must be finite
 * @param[out] out value_re, value_im, d_lambda_re, d_lambda_im, d_tau_re, d_tau_im (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_characteristic_function(
    const balance_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    balance_characteristic *out);

/**
 * @brief (8) at lambda = i omega split into real and imaginary parts, with their omega- and tau-derivatives (the Jacobian of Newton's method on (8)).
 *
 * Paper equation (8), (10), (11).
 *
 * Derived by SymPy (68 operations after CSE):
 *   (8): D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}
 *   + F k_f r_0 e^{-lambda tau}.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out value_re, value_im, d_omega_re, d_omega_im, d_tau_re, d_tau_im (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_characteristic_on_axis(
    const balance_params *p,
    double omega,
    double tau,
    balance_on_axis *out);

/**
 * @brief (8) at tau = 0: lambda^2 + c_1 lambda + c_0.
 *
 * Paper equation (8).
 *
 * Derived by SymPy (15 operations after CSE):
 *   (8): D(lambda) = lambda^2 - a - b + (P + D lambda) e^{-2 lambda tau}
 *   + F k_f r_0 e^{-lambda tau}.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[out] out c_1, c_0 (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_zero_delay_polynomial(const balance_params *p, balance_quadratic *out);

/**
 * @brief Static boundary (12): the P at which lambda = 0 is a root of (8) (any D).
 *
 * Paper equation (12).
 *
 * Derived by SymPy (14 operations after CSE):
 *   (12): the value of P at which lambda = 0 is a root (any D).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[out] P_boundary P on the static boundary (s^-2) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_static_boundary(const balance_params *p, double *P_boundary);

/**
 * @brief D-subdivision point (13), (14): (P, D) for which lambda = i omega is a root.
 *
 * Paper equation (13), (14).
 *
 * Derived by SymPy (38 operations after CSE):
 *   (13), (14): (P, D) on the boundary where lambda = i omega, omega != 0, is a root.
 *   (8) is linear in P and D; its real and imaginary parts at lambda = i omega are solved for
 *   them.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] P_boundary P(omega, tau), (13) (s^-2) (written only on success)
 * @param[out] D_boundary D(omega, tau), (14) (s^-1) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_d_subdivision(
    const balance_params *p,
    double omega,
    double tau,
    double *P_boundary,
    double *D_boundary);

/**
 * @brief alpha_1 ... alpha_4 of the frequency equation (17).
 *
 * Paper equation (17).
 * omega^8 + alpha_1 omega^6 + alpha_2 omega^4 + alpha_3 omega^2 + alpha_4 = 0,
 * a quartic in s = omega^2.
 *
 * Derived by SymPy (104 operations after CSE):
 *   alpha_1 ... alpha_4 of (17): coefficients of omega^6, omega^4, omega^2, omega^0.
 *   Raises if the polynomial has odd powers or is not of degree 8 (it is a quartic in omega^2).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[out] out alpha_1, alpha_2, alpha_3, alpha_4 (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_octic_coefficients(const balance_params *p, balance_octic *out);

/**
 * @brief cos(omega tau) (15) and sin(omega tau) (16) on the imaginary axis.
 *
 * Paper equation (15), (16).
 *
 * Derived by SymPy (38 operations after CSE):
 *   (15), (16): cos(omega tau) and sin(omega tau) solved from (10), (11).
 *   (10), (11) are linear in c = cos(omega tau), s = sin(omega tau); the solution is returned
 *   over the common denominator omega^4 - (D^2 - 2a - 2b) omega^2 - P^2 + (a + b)^2.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[out] cos_omega_tau cos(omega tau), (15) (written only on success)
 * @param[out] sin_omega_tau sin(omega tau), (16) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_harmonic_terms(
    const balance_params *p,
    double omega,
    double *cos_omega_tau,
    double *sin_omega_tau);

/**
 * @brief Crossing direction (19): d lambda/d tau at lambda = i omega.
 *
 * Paper equation (19).
 * Re > 0: the root pair moves into the right half-plane as tau grows.
 *
 * Derived by SymPy (51 operations after CSE):
 *   (19): Re d lambda/d tau at lambda = i omega -- positive when the root pair moves right.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] re_dlambda_dtau Re d lambda/d tau, (19) (s^-2) (written only on success)
 * @param[out] im_dlambda_dtau Im d lambda/d tau (s^-2) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_crossing_direction(
    const balance_params *p,
    double omega,
    double tau,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau);

/**
 * @brief rho_g and the ten p_ijk of the cubic equation (23) at tau = tau_c.
 *
 * Paper equation (23).
 * p_ijk multiplies x^i(T-2) x'^j(T-2) x^k(T-1), in scaled time T = t/tau.
 *
 * Derived by SymPy (40 operations after CSE):
 *   p_ijk of (23): coefficient of x^i(T-2) x'^j(T-2) x^k(T-1), from tanh (21), at tau_c.
 *   Written with F_r = F k_f r_0 where k_f, k_t appear only through it.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out rho_g, p_300, p_210, p_201, p_120, p_111, p_102, p_030, p_021, p_012, p_003 (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_cubic_coefficients(
    const balance_params *p,
    double tau_c,
    balance_cubic *out);

/**
 * @brief gamma and Delta of the amplitude equation (32), (33), scaled time T = t/tau.
 *
 * Paper equation (32), (33).
 * R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.
 *
 * Derived by SymPy (219 operations after CSE):
 *   (32), (33): gamma and Delta in R'(T_1) = gamma R mu_1 + Delta R^2 Rbar.
 *   Functions of omega_c, tau_c, a, b, P, D, F_r and the coefficient symbols rho_g, p_ijk.
 *   Both are in the scaled time T = t/tau of (22); gamma is per unit of mu (s).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] omega_c critical frequency omega_c (rad/s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out re_gamma, im_gamma, re_delta, im_delta (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_hopf_coefficients(
    const balance_params *p,
    double omega_c,
    double tau_c,
    balance_hopf *out);

/**
 * @brief Steady amplitude (36) of the bifurcating periodic solution.
 *
 * Paper equation (36).
 * rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta) (rad).
 *
 * Derived by SymPy (7 operations after CSE):
 *   (36): the non-trivial equilibrium of (35), rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta).
 *
 * @param[in] re_gamma Re gamma of (33); must be finite
 * @param[in] re_delta Re Delta of (33); must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] rho amplitude rho of phi (rad) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_INVALID_ARGUMENT (Re Delta = 0: degenerate Hopf point),
 *         BALANCE_NO_SOLUTION (no periodic solution on this side of tau_c),
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_steady_amplitude(
    double re_gamma,
    double re_delta,
    double tau,
    double tau_c,
    double *rho);

/**
 * @brief Saturated delayed control torque Q of (5).
 *
 * Paper equation (5).
 * Q = alpha tanh[(K_p phi(t-2tau) + K_d phi'(t-2tau) + K_f M_f(t-tau))/alpha],
 * K_p = J_A P, K_d = J_A D, K_f = J_A F.
 *
 * Derived by SymPy (11 operations after CSE):
 *   Saturated delayed control torque (5).
 *   Q = alpha tanh[(K_p phi_tau1 + K_d phi'_tau2 + K_f M_tau3) / alpha]
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] phi_tau1 phi(t - tau_1), tau_1 = 2 tau (rad); must be finite
 * @param[in] dphi_tau2 phi'(t - tau_2), tau_2 = 2 tau (rad/s); must be finite
 * @param[in] M_tau3 M_f(t - tau_3), tau_3 = tau (Nm); must be finite
 * @param[out] Q control torque Q (Nm) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_control_torque(
    const balance_params *p,
    double phi_tau1,
    double dphi_tau2,
    double M_tau3,
    double *Q);

/**
 * @brief Foot spring moment M_f = k_f r_0 phi of (4), the foot-pressure signal of (5).
 *
 * Paper equation (4).
 *
 * Derived by SymPy (4 operations after CSE):
 *   (4): M_f(t) = k_f r_0 phi(t), the foot spring moment with theta eliminated.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] phi phi(t) (rad); must be finite
 * @param[out] M_f M_f(t) (Nm) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_foot_moment(const balance_params *p, double phi, double *M_f);

/**
 * @brief phi'' of the pendulum (3) for a given active torque Q (the plant alone).
 *
 * Paper equation (3).
 * For a sampled controller that computes Q itself (balance_control_torque).
 *
 * Derived by SymPy (18 operations after CSE):
 *   (3): J_A phi'' + k_t (1 - r_0) phi - m g l sin(phi) + Q = 0 (r_0 written out).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] phi phi(t) (rad); must be finite
 * @param[in] Q active control torque Q(t) (Nm); must be finite
 * @param[out] phi_ddot phi''(t) (rad/s^2) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_plant_acceleration(
    const balance_params *p,
    double phi,
    double Q,
    double *phi_ddot);

/**
 * @brief Right-hand side phi'' of the full nonlinear model (3) with (4), (5).
 *
 * Paper equation (3), (4), (5).
 * For simulation on a controller: current and delayed states in, phi'' out.
 *
 * Derived by SymPy (31 operations after CSE):
 *   :func:`angular_acceleration` with M_tau3 replaced by (4) evaluated at t - tau.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] phi phi(t) (rad); must be finite
 * @param[in] phi_tau3 phi(t - tau) (rad); must be finite
 * @param[in] phi_tau1 phi(t - 2 tau) (rad); must be finite
 * @param[in] dphi_tau2 phi'(t - 2 tau) (rad/s); must be finite
 * @param[out] phi_ddot phi''(t) (rad/s^2) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_rhs(
    const balance_params *p,
    double phi,
    double phi_tau3,
    double phi_tau1,
    double dphi_tau2,
    double *phi_ddot);

/**
 * @brief phi'' of (3) and its Jacobian in the current and delayed states.
 *
 * Paper equation (3), (4), (5).
 * The value and its exact partial derivatives (SymPy).
 *
 * Derived by SymPy (64 operations after CSE):
 *   :func:`angular_acceleration` with M_tau3 replaced by (4) evaluated at t - tau.
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] phi phi(t) (rad); must be finite
 * @param[in] phi_tau3 phi(t - tau) (rad); must be finite
 * @param[in] phi_tau1 phi(t - 2 tau) (rad); must be finite
 * @param[in] dphi_tau2 phi'(t - 2 tau) (rad/s); must be finite
 * @param[out] out phi_ddot, d_phi, d_phi_tau3, d_phi_tau1, d_dphi_tau2 (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_rhs_jacobian(
    const balance_params *p,
    double phi,
    double phi_tau3,
    double phi_tau1,
    double dphi_tau2,
    balance_rhs_derivatives *out);

/**
 * @brief Right-hand side of the full model in scaled time T = t/tau (22).
 *
 * Paper equation (22).
 * Delays 1 (foot pressure) and 2 (position, velocity) in T.
 *
 * Derived by SymPy (36 operations after CSE):
 *   d^2 phi / dT^2 of the full model (3) + (5) in scaled time T = t/tau (22).
 *   With phi' = (dphi/dT)/tau and phi'' = (d^2phi/dT^2)/tau^2 the delays become 1 (foot
 *   pressure) and 2 (position and velocity); gains are the normalised P, D, F of (7).
 *   Expressed in x_0, x_1, x_2, v_2 and the physical parameters (exact: sin and tanh kept).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] x_0 x(T) (rad); must be finite
 * @param[in] x_1 x(T - 1) (rad); must be finite
 * @param[in] x_2 x(T - 2) (rad); must be finite
 * @param[in] v_2 dx/dT (T - 2) (rad); must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[out] x_ddot d^2x/dT^2 (rad) (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_scaled_rhs(
    const balance_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    double *x_ddot);

/**
 * @brief d^2x/dT^2 in scaled time (22) and its Jacobian in states and tau.
 *
 * Paper equation (22).
 * The value and its exact partial derivatives (SymPy).
 *
 * Derived by SymPy (91 operations after CSE):
 *   d^2 phi / dT^2 of the full model (3) + (5) in scaled time T = t/tau (22).
 *   With phi' = (dphi/dT)/tau and phi'' = (d^2phi/dT^2)/tau^2 the delays become 1 (foot
 *   pressure) and 2 (position and velocity); gains are the normalised P, D, F of (7).
 *   Expressed in x_0, x_1, x_2, v_2 and the physical parameters (exact: sin and tanh kept).
 *
 * @param[in] p physical parameters (checked by balance_check_parameters)
 * @param[in] x_0 x(T) (rad); must be finite
 * @param[in] x_1 x(T - 1) (rad); must be finite
 * @param[in] x_2 x(T - 2) (rad); must be finite
 * @param[in] v_2 dx/dT (T - 2) (rad); must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out x_ddot, d_x_0, d_x_1, d_x_2, d_v_2, d_tau (written only on success)
 * @return BALANCE_OK; BALANCE_INVALID_ARGUMENT, BALANCE_INVALID_PARAMETER,
 *         BALANCE_NONFINITE if a result is not finite.
 */
balance_status balance_scaled_rhs_jacobian(
    const balance_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    balance_scaled_rhs_derivatives *out);

/* ---- root solving: crossings of the imaginary axis and the first loss of stability ---- */

/**
 * @brief Positive roots omega of the frequency equation (17), ascending.
 *
 * Positive real roots s = omega^2 of the quartic (17) by sign analysis (the real roots of
 * the derivatives split (0, bound] into monotone pieces), each bracketed and refined by
 * safeguarded Newton/bisection.  No eigen-solver, no heap.
 * @param[out] omega up to 4 frequencies (rad/s)
 * @param[out] count how many were found (0..4)
 */
balance_status balance_frequency_roots(const balance_params *p, double omega[4], int *count);

/**
 * @brief Number of roots of (8) with Re lambda > 0 at tau = 0.
 *
 * At tau = 0, (8) is lambda^2 + D lambda + P + F_r - (a + b).
 */
balance_status balance_unstable_roots_at_zero_delay(const balance_params *p, int *count);

/**
 * @brief Every crossing (tau, omega, direction) of the imaginary axis with 0 < tau <= tau_max.
 *
 * For each root omega of (17): cos and sin of omega tau from (15), (16), the branch by atan2
 * (never acos), tau_k = (theta + 2 k pi)/omega (18); (omega, tau) polished by Newton on (8);
 * the direction is the sign of (19).  Sorted by tau.
 * @param[out] out buffer of capacity entries (scratch: entries may change also on failure)
 * @param[out] count number of crossings (may exceed capacity: then BALANCE_BUFFER_TOO_SMALL;
 *             with BALANCE_LIMIT_REACHED the number scanned); not written on other failures
 */
balance_status balance_crossings(const balance_params *p, double tau_max,
                                 balance_crossing *out, int capacity, int *count);

/**
 * @brief The first loss of stability: the first crossing at which the number of unstable
 *        roots goes from zero to positive (tau_c, omega_c of (18)).
 * @return BALANCE_NO_CROSSING if stability is not lost for 0 < tau <= tau_max.
 */
balance_status balance_critical_delay(const balance_params *p, double tau_max,
                                      balance_crossing *critical);

/**
 * @brief tau_c, omega_c and gamma, Delta (33) at the first loss of stability.
 * @return BALANCE_NO_CROSSING if stability is not lost for 0 < tau <= tau_max.
 */
balance_status balance_hopf_point(const balance_params *p, double tau_max,
                                  balance_hopf_result *out);

/**
 * @brief balance_hopf_point for n parameter sets (one call for a batch, e.g. from Python).
 * @param[out] out n results (valid where status[i] == BALANCE_OK)
 * @param[out] status n statuses
 * @return BALANCE_OK if every point succeeded, else the first non-OK status is in status[].
 *         BALANCE_NO_CROSSING is returned when any point failed.
 */
balance_status balance_hopf_point_batch(const balance_params *p, int n, double tau_max,
                                        balance_hopf_result *out, balance_status *status);

/**
 * @brief Number of roots of (8) with Re > 0 at delay tau: the delay-free count plus
 *        2 x (direction (19)) for every crossing (18) with tau_k <= tau (stability charts).
 */
balance_status balance_unstable_root_count(const balance_params *p, double tau, int *count);

/**
 * @brief balance_unstable_root_count for n (parameter set, delay) pairs, e.g. a (P, D) grid.
 * @param[out] count n counts (valid where status[i] == BALANCE_OK)
 * @param[out] status n statuses
 */
balance_status balance_unstable_root_count_batch(const balance_params *p, const double *tau,
                                                 int n, int *count, balance_status *status);

#ifdef __cplusplus
}
#endif

#endif /* BALANCE_H */
