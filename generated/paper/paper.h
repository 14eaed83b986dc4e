/* generated from templates/model/MODEL.h.jinja — do not edit */
/**
 * @file paper.h
 * @brief Delayed balance model "paper": closed forms and Hopf analysis in C99.
 *
 * foot-pressure feedback at tau, position and velocity feedback at 2 tau (the paper).
 * Feedback channels (delay in units of the base delay tau):
 *   foot at 1 tau
 *   position at 2 tau
 *   velocity at 2 tau
 * Saturation: tanh.
 *
 * Every function takes const inputs, writes its outputs through pointers only on success,
 * returns a paper_status, allocates no memory, has no global state and does no I/O.
 * Link with -lm.
 */
#ifndef PAPER_H
#define PAPER_H

#ifdef __cplusplus
extern "C" {
#endif

/** Status returned by every function of the library. */
typedef enum paper_status {
    PAPER_OK = 0, /**< success; every output is finite */
    PAPER_INVALID_ARGUMENT = 1, /**< a NULL pointer, or a scalar argument outside its domain */
    PAPER_INVALID_PARAMETER = 2, /**< the physical parameters have no meaning (paper_check_parameters) */
    PAPER_NONFINITE = 3, /**< the result overflowed or is undefined (division by zero) at this point */
    PAPER_NO_SOLUTION = 4, /**< the requested quantity does not exist here (e.g. (36) below tau_c) */
    PAPER_NO_CROSSING = 5, /**< no loss of stability for 0 < tau <= tau_max */
    PAPER_BUFFER_TOO_SMALL = 6, /**< more crossings than the buffer holds (count says how many) */
    PAPER_LIMIT_REACHED = 7 /**< more than PAPER_MAX_CROSSINGS crossings below tau_max */
} paper_status;

/** Upper bound on the number of crossings the root solvers scan below tau_max. */
#define PAPER_MAX_CROSSINGS 100000
/** Degree of the frequency polynomial in omega (paper_frequency_coefficients). */
#define PAPER_FREQUENCY_DEGREE 8
/** Degree of E1 in x = cos(omega tau) (paper_elimination_coefficients). */
#define PAPER_ELIMINATION_DEGREE 3
/** Most crossing frequencies: positive roots of the frequency polynomial in s = omega^2. */
#define PAPER_MAX_FREQUENCIES 4

/** Physical parameters of the model. */
typedef struct paper_params {
    double k_t; /**< ankle stiffness k_t (Nm) */
    double mg; /**< body weight m g (N) */
    double l; /**< heel to centre-of-mass distance l (m) */
    double J_A; /**< inertia about the ankle J_A (kg m^2) */
    double k_f; /**< foot torsional stiffness k_f (Nm) */
    double F; /**< foot-pressure gain F = K_f/J_A (kg^-1 m^-2) */
    double P; /**< position gain P = K_p/J_A (s^-2) */
    double D; /**< velocity gain D = K_d/J_A (s^-1) */
    double alpha; /**< active torque limit alpha (Nm) */
} paper_params;

/** Derived parameters a, b and F_r of the normalised equation. */
typedef struct paper_derived {
    double a; /**< a = (m g l - k_t)/J_A, after (7) (s^-2) */
    double b; /**< b = k_t^2/(J_A (k_f + k_t)), after (7) (s^-2) */
    double F_r; /**< F_r = F k_f r_0, after (23) (s^-2) */
} paper_derived;

/** Characteristic function D(lambda; tau) and its lambda- and tau-derivatives at complex lambda. */
typedef struct paper_characteristic {
    double value_re; /**< Re D(lambda) */
    double value_im; /**< Im D(lambda) */
    double d_lambda_re; /**< Re dD/dlambda */
    double d_lambda_im; /**< Im dD/dlambda */
    double d_tau_re; /**< Re dD/dtau */
    double d_tau_im; /**< Im dD/dtau */
} paper_characteristic;

/** D(i omega; tau) split into real and imaginary parts, with their omega- and tau-derivatives (the Jacobian of Newton's method on D = 0). */
typedef struct paper_on_axis {
    double value_re; /**< Re D(i omega) */
    double value_im; /**< Im D(i omega) */
    double d_omega_re; /**< Re dD(i omega)/d omega */
    double d_omega_im; /**< Im dD(i omega)/d omega */
    double d_tau_re; /**< Re dD(i omega)/d tau */
    double d_tau_im; /**< Im dD(i omega)/d tau */
} paper_on_axis;

/** D at tau = 0: c_2 lambda^2 + c_1 lambda + c_0. */
typedef struct paper_quadratic {
    double c_2; /**< coefficient of lambda^2 */
    double c_1; /**< coefficient of lambda */
    double c_0; /**< constant term */
} paper_quadratic;

/** D-subdivision point: (P, D) for which lambda = i omega is a root. */
typedef struct paper_pd_point {
    double P_boundary; /**< P(omega, tau) (s^-2) */
    double D_boundary; /**< D(omega, tau) (s^-1) */
} paper_pd_point;

/** gamma and Delta of the amplitude equation, scaled time T = t/tau, by multiple scales ((24)-(32) on the model's equation). */
typedef struct paper_hopf {
    double re_gamma; /**< Re gamma (per unit of mu, s^-1) */
    double im_gamma; /**< Im gamma */
    double re_delta; /**< Re Delta */
    double im_delta; /**< Im Delta */
} paper_hopf;

/** gamma and Delta of the amplitude equation, scaled time T = t/tau, by the direct route (implicit differentiation, centre-manifold projection). */
typedef struct paper_hopf_direct {
    double re_gamma; /**< Re gamma (per unit of mu, s^-1) */
    double im_gamma; /**< Im gamma */
    double re_delta; /**< Re Delta */
    double im_delta; /**< Im Delta */
} paper_hopf_direct;

/** A pair of roots +-i omega of D at delay tau. */
typedef struct paper_crossing {
    double tau; /**< delay tau at which +-i omega is a root (s) */
    double omega; /**< frequency omega (rad/s) */
    double re_dlambda_dtau; /**< Re d lambda/d tau there (s^-2) */
    int direction; /**< sign of Re d lambda/d tau: +1 into the right half-plane */
    int branch; /**< k: tau = (theta + 2 k pi)/omega, theta in [0, 2 pi) */
} paper_crossing;

/** The first loss of stability and its Hopf coefficients. */
typedef struct paper_hopf_result {
    double tau_c; /**< critical delay tau_c (s) */
    double omega_c; /**< critical frequency omega_c (rad/s) */
    double re_gamma; /**< Re gamma (multiple scales, scaled time) */
    double im_gamma; /**< Im gamma (multiple scales) */
    double re_delta; /**< Re Delta (multiple scales, scaled time) */
    double im_delta; /**< Im Delta (multiple scales) */
    double re_gamma_direct; /**< Re gamma (direct route) */
    double im_gamma_direct; /**< Im gamma (direct route) */
    double re_delta_direct; /**< Re Delta (direct route) */
    double im_delta_direct; /**< Im Delta (direct route) */
    int supercritical; /**< 1 if Re Delta < 0 (supercritical), else 0 */
    int branch; /**< k of the critical crossing: tau = (theta + 2 k pi)/omega */
    int unstable_roots_at_zero_delay; /**< roots of D with Re > 0 just above tau = 0 */
} paper_hopf_result;

/**
 * @brief Check a parameter set: every field finite,
 *        J_A > 0,
 *        alpha > 0,
 *        m g > 0,
 *        l > 0,
 *        k_t >= 0 and k_f >= 0,
 *        k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined).
 * @return PAPER_OK, PAPER_INVALID_ARGUMENT (NULL) or PAPER_INVALID_PARAMETER.
 */
paper_status paper_check_parameters(const paper_params *p);

/** @brief A static, human-readable description of a status code (never NULL). */
const char *paper_status_message(paper_status status);

/**
 * @brief Derived parameters a, b and F_r of the normalised equation.
 *
 * Paper equation after (7), (23).
 *
 * Derived by SymPy (12 operations after CSE):
 *   a (after (7)), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] out a, b, F_r (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_derived_parameters(const paper_params *p, paper_derived *out);

/**
 * @brief Coefficients of the frequency polynomial (degree 8 in omega, even).
 *
 * Paper equation analogue of (17).
 * sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;
 * odd powers vanish identically: a polynomial in s = omega^2.
 *
 * Derived by SymPy (56 operations after CSE):
 *   coefficient 0 of the frequency polynomial ((17)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] coefficients 9 entries (written only on success):
 *             [0] coefficient of omega^8
 *             [1] coefficient of omega^7
 *             [2] coefficient of omega^6
 *             [3] coefficient of omega^5
 *             [4] coefficient of omega^4
 *             [5] coefficient of omega^3
 *             [6] coefficient of omega^2
 *             [7] coefficient of omega^1
 *             [8] coefficient of omega^0
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_frequency_coefficients(const paper_params *p, double coefficients[9]);

/**
 * @brief Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) (degree 3).
 *
 * Paper equation E1 of the elimination.
 * D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing
 * x is a real root of E1 in [-1, 1].
 *
 * Derived by SymPy (38 operations after CSE):
 *   R0 I1 - I0 R1 (elimination), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[out] coefficients 4 entries (written only on success):
 *             [0] coefficient of x^3
 *             [1] coefficient of x^2
 *             [2] coefficient of x^1
 *             [3] coefficient of x^0
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_elimination_coefficients(
    const paper_params *p,
    double omega,
    double coefficients[4]);

/**
 * @brief Characteristic function D(lambda; tau) and its lambda- and tau-derivatives at complex lambda.
 *
 * Paper equation analogue of (8).
 *
 * Derived by SymPy (102 operations after CSE):
 *   D(lambda) ((8)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] tau delay tau (s); must be positive
 * @param[in] lambda_re Re lambda (s^-1); must be finite
 * @param[in] lambda_im Im lambda (s^-1); must be finite
 * @param[out] out value_re, value_im, d_lambda_re, d_lambda_im, d_tau_re, d_tau_im (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_characteristic_function(
    const paper_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    paper_characteristic *out);

/**
 * @brief D(i omega; tau) split into real and imaginary parts, with their omega- and tau-derivatives (the Jacobian of Newton's method on D = 0).
 *
 * Paper equation analogue of (8), (10), (11).
 *
 * Derived by SymPy (68 operations after CSE):
 *   D(lambda) ((8)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out value_re, value_im, d_omega_re, d_omega_im, d_tau_re, d_tau_im (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_characteristic_on_axis(
    const paper_params *p,
    double omega,
    double tau,
    paper_on_axis *out);

/**
 * @brief d lambda/d tau of a simple root lambda of D at delay tau.
 *
 * Paper equation analogue of (19).
 * At lambda = i omega: Re > 0 means the pair moves into the right half-plane as tau grows.
 *
 * Derived by SymPy (64 operations after CSE):
 *   d lambda / d tau ((19)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] tau delay tau (s); must be nonnegative
 * @param[in] lambda_re Re lambda (s^-1); must be finite
 * @param[in] lambda_im Im lambda (s^-1); must be finite
 * @param[out] re_dlambda_dtau Re d lambda/d tau (s^-2) (written only on success)
 * @param[out] im_dlambda_dtau Im d lambda/d tau (s^-2) (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_root_sensitivity(
    const paper_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau);

/**
 * @brief D at tau = 0: c_2 lambda^2 + c_1 lambda + c_0.
 *
 * Paper equation analogue of (8).
 *
 * Derived by SymPy (17 operations after CSE):
 *   D(lambda) ((8)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] out c_2, c_1, c_0 (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_zero_delay_polynomial(const paper_params *p, paper_quadratic *out);

/**
 * @brief Static boundary: the P at which lambda = 0 is a root (any D).
 *
 * Paper equation analogue of (12).
 *
 * Derived by SymPy (14 operations after CSE):
 *   P of the static boundary ((12)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] P_static P of the static boundary (s^-2) (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_static_boundary(const paper_params *p, double *P_static);

/**
 * @brief D-subdivision point: (P, D) for which lambda = i omega is a root.
 *
 * Paper equation analogue of (13), (14).
 *
 * Derived by SymPy (41 operations after CSE):
 *   P(omega) ((13), (14)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out P_boundary, D_boundary (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_d_subdivision(
    const paper_params *p,
    double omega,
    double tau,
    paper_pd_point *out);

/**
 * @brief gamma and Delta of the amplitude equation, scaled time T = t/tau, by multiple scales ((24)-(32) on the model's equation).
 *
 * Paper equation analogue of (33).
 * R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.
 *
 * Derived by SymPy (1007 operations after CSE):
 *   gamma (multiple scales) ((33)), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega_c critical frequency omega_c (rad/s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out re_gamma, im_gamma, re_delta, im_delta (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_hopf_coefficients(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_hopf *out);

/**
 * @brief gamma and Delta of the amplitude equation, scaled time T = t/tau, by the direct route (implicit differentiation, centre-manifold projection).
 *
 * Paper equation (19), (8)-like.
 * R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.
 *
 * Derived by SymPy (175 operations after CSE):
 *   gamma ((19)), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega_c critical frequency omega_c (rad/s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out re_gamma, im_gamma, re_delta, im_delta (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_hopf_coefficients_direct(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_hopf_direct *out);

/**
 * @brief Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time T = t/tau.
 *
 * Paper equation full model in scaled time.
 * x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n).
 *
 * Derived by SymPy (36 operations after CSE):
 *   d^2 phi/dT^2 of the full model, scaled time T = t/tau ((3)-like), from generalised.quantities of paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] x_0 phi(T - 0) (rad); must be finite
 * @param[in] x_1 phi(T - 1) (rad); must be finite
 * @param[in] x_2 phi(T - 2) (rad); must be finite
 * @param[in] v_2 dphi/dT (T - 2) (rad); must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[out] x_ddot d^2phi/dT^2 (rad) (written only on success)
 * @return PAPER_OK; PAPER_INVALID_ARGUMENT, PAPER_INVALID_PARAMETER,
 *         PAPER_NONFINITE if a result is not finite.
 */
paper_status paper_scaled_rhs(
    const paper_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    double *x_ddot);

/* ---- root solving: crossings of the imaginary axis and the first loss of stability ---- */

/**
 * @brief Positive roots omega of the frequency polynomial, ascending.
 *
 * Positive real roots s = omega^2 of the polynomial in s (degree 4), isolated by
 * the real roots of its derivatives (recursively) and refined by safeguarded Newton/bisection.
 * @param[out] omega up to PAPER_MAX_FREQUENCIES frequencies (rad/s)
 * @param[out] count how many were found
 */
paper_status paper_frequency_roots(const paper_params *p,
    double omega[PAPER_MAX_FREQUENCIES], int *count);

/**
 * @brief Number of roots of D with Re lambda > 0 just above tau = 0.
 *
 * At tau = 0, D is c_2 lambda^2 + c_1 lambda + c_0 (paper_zero_delay_polynomial); a
 * pair on the imaginary axis counts as unstable if d lambda/d tau moves it to the right.
 */
paper_status paper_unstable_roots_at_zero_delay(const paper_params *p,
    int *count);

/**
 * @brief Every crossing (tau, omega, direction) of the imaginary axis with 0 < tau <= tau_max.
 *
 * For each root omega of the frequency polynomial: cos(omega tau) = x from the real roots
 * of E1(x; omega) in [-1, 1], the sign of sin(omega tau) from D itself, theta = atan2 in
 * [0, 2 pi), tau_k = (theta + 2 k pi)/omega; (omega, tau) polished by Newton on D(i omega;
 * tau) = 0 and verified; the direction is the sign of Re d lambda/d tau.  Sorted by tau.
 * @param[out] out buffer of capacity entries (scratch: entries may change also on failure)
 * @param[out] count number of crossings (may exceed capacity: then PAPER_BUFFER_TOO_SMALL;
 *             with PAPER_LIMIT_REACHED the number scanned); not written on other failures
 */
paper_status paper_crossings(const paper_params *p, double tau_max,
    paper_crossing *out, int capacity, int *count);

/**
 * @brief The first loss of stability: the first crossing at which the number of unstable
 *        roots (counted from tau -> 0+, changed by 2 x direction at every crossing) goes
 *        from zero to positive.
 * @return PAPER_NO_CROSSING if stability is not lost for 0 < tau <= tau_max.
 */
paper_status paper_critical_delay(const paper_params *p, double tau_max,
    paper_crossing *critical);

/**
 * @brief tau_c, omega_c and gamma, Delta (both routes) at the first loss of stability.
 * @return PAPER_NO_CROSSING if stability is not lost for 0 < tau <= tau_max.
 */
paper_status paper_hopf_point(const paper_params *p, double tau_max,
    paper_hopf_result *out);

#ifdef __cplusplus
}
#endif

#endif /* PAPER_H */
