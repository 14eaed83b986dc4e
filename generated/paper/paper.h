/* generated from derive/codegen/templates/model/MODEL.h.jinja — do not edit */
/**
 * @file paper.h
 * @brief Delayed balance model "paper": closed forms and Hopf analysis in C99.
 *
 * Feedback channels of the control torque (delay in units of the base delay tau):
 *   foot at 1 tau
 *   position at 2 tau
 *   velocity at 2 tau
 * Saturation: tanh.
 *
 * Every function takes const inputs, writes its outputs through pointers only on success,
 * returns an hb_status (hb_runtime.h; HB_OK means every output is finite), allocates no
 * memory, has no global state and does no I/O: all are reentrant.  The closed forms run in
 * constant time (no loop) and are fit for an ISR; the root solvers are not (see below).
 * errno: libm may set it (sin, cos, exp, tanh, sqrt): build with -fno-math-errno where errno
 * is shared.  IEEE semantics are required: the .c stops with #error under -ffast-math (the
 * control fast path, paper_control*.h, does not need them).  The root solving is
 * the hand-written runtime (hb_runtime.c), bound to this model's closed forms by
 * paper_model.
 * Build from generated/:
 *   cc -std=c99 -Iruntime -Ipaper paper/paper.c runtime/hb_runtime.c -lm
 */
#ifndef PAPER_H
#define PAPER_H

#include "hb_runtime.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Degree of the frequency polynomial in omega (paper_frequency_coefficients). */
#define PAPER_FREQUENCY_DEGREE 8
/** Degree of E1 in x = cos(omega tau) (paper_elimination_coefficients). */
#define PAPER_ELIMINATION_DEGREE 3
/** Largest delay multiple N: degree of D(i omega) in z = e^{-i omega tau}
 *  (paper_delay_coefficients). */
#define PAPER_DELAY_DEGREE 2
/** Most crossing frequencies: positive roots of the frequency polynomial in s = omega^2. */
#define PAPER_MAX_FREQUENCIES 4

#if HB_MAX_DEGREE < 4
#error "this model needs a runtime built with HB_MAX_DEGREE >= 4"
#endif
#if HB_MAX_BRANCHES < 24
#error "this model needs a runtime built with HB_MAX_BRANCHES >= 24"
#endif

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

/** Derived parameters a, b, r_0 and F_r of the normalised equation. */
typedef struct paper_derived {
    double a; /**< a = (m g l - k_t)/J_A, after (7) (s^-2) */
    double b; /**< b = k_t^2/(J_A (k_f + k_t)), after (7) (s^-2) */
    double r_0; /**< r_0 = k_t/(k_f + k_t), after (3) */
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

/** D at tau = 0: c_2 lambda^2 + c_1 lambda + c_0. */
typedef struct paper_quadratic {
    double c_2; /**< coefficient of lambda^2 */
    double c_1; /**< coefficient of lambda^1 */
    double c_0; /**< coefficient of lambda^0 */
} paper_quadratic;

/** D-subdivision point: (P, D) for which lambda = i omega is a root. */
typedef struct paper_pd_point {
    double P_boundary; /**< P(omega, tau) (s^-2) */
    double D_boundary; /**< D(omega, tau) (s^-1) */
} paper_pd_point;

/** gamma and Delta of the amplitude equation, scaled time T = t/tau, by multiple scales ((24)-(32) on
 * the model's equation). */
typedef struct paper_hopf {
    double re_gamma; /**< Re gamma (per unit of mu, s^-1) */
    double im_gamma; /**< Im gamma */
    double re_delta; /**< Re Delta */
    double im_delta; /**< Im Delta */
} paper_hopf;

/** Delta = Delta_g + Delta_s/alpha^2 (multiple scales, scaled time): the parts of the geometric and of
 * the saturation nonlinearity. */
typedef struct paper_delta_parts {
    double re_delta_g; /**< A = Re Delta_g (geometric part) */
    double im_delta_g; /**< Im Delta_g */
    double re_delta_s; /**< B = Re Delta_s (saturation part times alpha^2, Nm^2) */
    double im_delta_s; /**< Im Delta_s (Nm^2) */
} paper_delta_parts;

/** phi'' and its Jacobian in the current and delayed states. */
typedef struct paper_rhs_derivatives {
    double phi_ddot; /**< phi''(t) (rad/s^2) */
    double d_phi_0; /**< d phi_ddot / d phi_0 */
    double d_phi_1; /**< d phi_ddot / d phi_1 */
    double d_phi_2; /**< d phi_ddot / d phi_2 */
    double d_dphi_2; /**< d phi_ddot / d dphi_2 */
} paper_rhs_derivatives;

/** d^2phi/dT^2 in scaled time and its Jacobian in the states and tau. */
typedef struct paper_scaled_rhs_derivatives {
    double x_ddot; /**< d^2phi/dT^2 (rad) */
    double d_x_0; /**< d x_ddot / d x_0 */
    double d_x_1; /**< d x_ddot / d x_1 */
    double d_x_2; /**< d x_ddot / d x_2 */
    double d_v_2; /**< d x_ddot / d v_2 */
    double d_tau; /**< d x_ddot / d tau */
} paper_scaled_rhs_derivatives;

/** The first loss of stability and its Hopf coefficients. */
typedef struct paper_hopf_result {
    double tau_c; /**< critical delay tau_c (s) */
    double omega_c; /**< critical frequency omega_c (rad/s) */
    double re_gamma; /**< Re gamma (multiple scales, scaled time) */
    double im_gamma; /**< Im gamma (multiple scales) */
    double re_delta; /**< Re Delta (multiple scales, scaled time) */
    double im_delta; /**< Im Delta (multiple scales) */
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
 * @return HB_OK, HB_INVALID_ARGUMENT (NULL) or HB_INVALID_PARAMETER.
 */
hb_status paper_check_parameters(const paper_params *p);

/**
 * @brief Derived parameters a, b, r_0 and F_r of the normalised equation.
 *
 * Paper equation after (3), (7), (23).
 *
 * Derived by SymPy (12 operations after CSE):
 *   a (after (3), (7), (23)), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] out a, b, r_0, F_r (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_derived_parameters(const paper_params *p, paper_derived *out);

/**
 * @brief Coefficients of the frequency polynomial (degree 8 in omega, even).
 *
 * Paper equation analogue of (17).
 * sum_i coefficients[i] omega^(degree - i) = 0 at every crossing frequency;
 * odd powers vanish identically: a polynomial in s = omega^2.
 *
 * Derived by SymPy (56 operations after CSE):
 *   coefficient 0 of the frequency polynomial ((17)-like), derivation of model paper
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
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_frequency_coefficients(const paper_params *p, double coefficients[9]);

/**
 * @brief Coefficients of E1(x; omega) = R0 I1 - I0 R1 in x = cos(omega tau) (degree 3).
 *
 * Paper equation E1 of the elimination.
 * D(i omega) = R0 + y R1 + i (I0 + y I1), y = sin(omega tau): at a crossing
 * x is a real root of E1 in [-1, 1].
 *
 * Derived by SymPy (38 operations after CSE):
 *   coefficient 0 of E1 in x (elimination), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[out] coefficients 4 entries (written only on success):
 *             [0] coefficient of x^3
 *             [1] coefficient of x^2
 *             [2] coefficient of x^1
 *             [3] coefficient of x^0
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_elimination_coefficients(
    const paper_params *p,
    double omega,
    double coefficients[4]);

/**
 * @brief D(i omega) = sum_n a_n(omega) z^n, z = e^{-i omega tau} (degree 2): the coefficients a_n at omega.
 *
 * Paper equation analogue of (8) on the axis.
 * coefficients[2 n] = Re a_n, coefficients[2 n + 1] = Im a_n; at a crossing
 * z = e^{-i omega tau} is a root on the unit circle.
 *
 * Derived by SymPy (17 operations after CSE):
 *   a_0 of D(i omega) = sum a_n z^n ((8)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[out] coefficients 6 entries (written only on success):
 *             [0] Re a_0, the coefficient of z^0
 *             [1] Im a_0, the coefficient of z^0
 *             [2] Re a_1, the coefficient of z^1
 *             [3] Im a_1, the coefficient of z^1
 *             [4] Re a_2, the coefficient of z^2
 *             [5] Im a_2, the coefficient of z^2
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_delay_coefficients(
    const paper_params *p,
    double omega,
    double coefficients[6]);

/**
 * @brief D(i omega) = R0 + y R1 + i (I0 + y I1) with x = cos(omega tau), y = sin(omega tau): the polynomials
 *        R0, R1, I0, I1 at (omega, x).
 *
 * Paper equation analogue of (10), (11).
 * At a crossing y = -R0/R1 = -I0/I1 (the phase from a root x of E1).
 *
 * Derived by SymPy (31 operations after CSE):
 *   R0 of D(i omega) = R0 + y R1 + i (I0 + y I1) ((10), (11)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] x x = cos(omega tau); must be finite
 * @param[out] parts 4 entries (written only on success):
 *             [0] R0(omega, x)
 *             [1] R1(omega, x)
 *             [2] I0(omega, x)
 *             [3] I1(omega, x)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_axis_polynomials(
    const paper_params *p,
    double omega,
    double x,
    double parts[4]);

/**
 * @brief Characteristic function D(lambda; tau) and its lambda- and tau-derivatives at complex lambda.
 *
 * Paper equation analogue of (8).
 *
 * Derived by SymPy (102 operations after CSE):
 *   D(lambda) ((8)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] tau delay tau (s); must be positive
 * @param[in] lambda_re Re lambda (s^-1); must be finite
 * @param[in] lambda_im Im lambda (s^-1); must be finite
 * @param[out] out value_re, value_im, d_lambda_re, d_lambda_im, d_tau_re, d_tau_im (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_characteristic_function(
    const paper_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    paper_characteristic *out);

/**
 * @brief D(i omega; tau) split into real and imaginary parts, with their omega- and tau-derivatives (the
 *        Jacobian of Newton's method on D = 0).
 *
 * Paper equation analogue of (8), (10), (11).
 *
 * Derived by SymPy (75 operations after CSE):
 *   D(lambda) ((8)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out value_re, value_im, d_omega_re, d_omega_im, d_tau_re, d_tau_im (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_characteristic_on_axis(
    const paper_params *p,
    double omega,
    double tau,
    hb_on_axis *out);

/**
 * @brief d lambda/d tau of a simple root lambda of D at delay tau.
 *
 * Paper equation analogue of (19).
 * At lambda = i omega: Re > 0 means the pair moves into the right half-plane as tau grows.
 *
 * Derived by SymPy (80 operations after CSE):
 *   d lambda / d tau ((19)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] tau delay tau (s); must be nonnegative
 * @param[in] lambda_re Re lambda (s^-1); must be finite
 * @param[in] lambda_im Im lambda (s^-1); must be finite
 * @param[out] re_dlambda_dtau Re d lambda/d tau (s^-2) (written only on success)
 * @param[out] im_dlambda_dtau Im d lambda/d tau (s^-2) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_root_sensitivity(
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
 *   coefficient of lambda^2 of D at tau = 0 ((8)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] out c_2, c_1, c_0 (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_zero_delay_polynomial(const paper_params *p, paper_quadratic *out);

/**
 * @brief Static boundary: the P at which lambda = 0 is a root (any D).
 *
 * Paper equation analogue of (12).
 *
 * Derived by SymPy (14 operations after CSE):
 *   P of the static boundary ((12)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[out] P_static P of the static boundary (s^-2) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_static_boundary(const paper_params *p, double *P_static);

/**
 * @brief D-subdivision point: (P, D) for which lambda = i omega is a root.
 *
 * Paper equation analogue of (13), (14).
 *
 * Derived by SymPy (41 operations after CSE):
 *   P(omega) ((13), (14)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega frequency omega (rad/s); must be positive
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out P_boundary, D_boundary (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_d_subdivision(
    const paper_params *p,
    double omega,
    double tau,
    paper_pd_point *out);

/**
 * @brief gamma and Delta of the amplitude equation, scaled time T = t/tau, by multiple scales ((24)-(32) on
 *        the model's equation).
 *
 * Paper equation analogue of (32), (33).
 * R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.
 *
 * Derived by SymPy (151 operations after CSE):
 *   coefficient of R'(T_1) ((31)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega_c critical frequency omega_c (rad/s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out re_gamma, im_gamma, re_delta, im_delta (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_hopf_coefficients(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_hopf *out);

/**
 * @brief gamma and Delta of the amplitude equation, scaled time T = t/tau, by the direct route (implicit
 *        differentiation, centre-manifold projection).
 *
 * Paper equation (19) and the centre-manifold projection.
 * R'(T_1) = gamma R mu_1 + Delta R^2 conj(R); Re Delta < 0: supercritical.
 *
 * Derived by SymPy (518 operations after CSE):
 *   C(q, q, conj q) (centre manifold), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega_c critical frequency omega_c (rad/s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out re_gamma, im_gamma, re_delta, im_delta (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_hopf_coefficients_direct(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_hopf *out);

/**
 * @brief Steady amplitude (36) of the bifurcating periodic solution.
 *
 * Paper equation (36).
 * rho = 2 sqrt(-Re gamma (tau - tau_c)/Re Delta) (rad).
 *
 * Derived by SymPy (7 operations after CSE):
 *   steady amplitude rho of phi (rad) ((36)), derivation of model paper
 *
 * @param[in] Re_gamma Re gamma; must be finite
 * @param[in] Re_Delta Re Delta; must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] rho amplitude rho of phi (rad) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT,
 *         HB_INVALID_ARGUMENT (Re Delta = 0: degenerate Hopf point),
 *         HB_NO_SOLUTION (no periodic solution on this side of tau_c),
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_steady_amplitude(
    double Re_gamma,
    double Re_Delta,
    double tau,
    double tau_c,
    double *rho);

/**
 * @brief Delta = Delta_g + Delta_s/alpha^2 (multiple scales, scaled time): the parts of the geometric and of
 *        the saturation nonlinearity.
 *
 * Paper equation Re Delta = A + B/alpha^2.
 * alpha enters only the cubic saturation term, so the split is exact;
 * A = re_delta_g, B = re_delta_s (Nm^2).
 *
 * Derived by SymPy (114 operations after CSE):
 *   R^2 Rbar coefficient, sin phi part ((31)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] omega_c critical frequency omega_c (rad/s); must be positive
 * @param[in] tau_c critical delay tau_c (s); must be positive
 * @param[out] out re_delta_g, im_delta_g, re_delta_s, im_delta_s (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_delta_split(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_delta_parts *out);

/**
 * @brief Torque limit alpha_B at which Re Delta vanishes (a Bautin point): the Hopf point is supercritical on
 *        one side of it, subcritical on the other.
 *
 * Paper equation Re Delta = A + B/alpha^2 = 0.
 * alpha_B = sqrt(-B/A) (Nm), A and B from paper_delta_split; it exists only where A B < 0.
 *
 * Derived by SymPy (4 operations after CSE):
 *   alpha_B = sqrt(-B/A) (Nm) (Re Delta = A + B/alpha^2 = 0), derivation of model paper
 *
 * @param[in] Re_Delta_geometric A = Re Delta_geometric; must be finite
 * @param[in] Re_Delta_saturation B = Re Delta_saturation (Nm^2); must be finite
 * @param[out] alpha_B torque limit alpha_B (Nm) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT,
 *         HB_NO_SOLUTION (A B >= 0: Re Delta has one sign for every alpha),
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_alpha_bautin(
    double Re_Delta_geometric,
    double Re_Delta_saturation,
    double *alpha_B);

/**
 * @brief Delayed control torque Q of the model (saturated: tanh).
 *
 * Paper equation analogue of (5).
 * The delayed signals in, Q out: the control law of a sampled controller.
 *
 * Derived by SymPy (9 operations after CSE):
 *   control torque Q ((5)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] M_f_1 M_f(t - 1 tau) (Nm); must be finite
 * @param[in] phi_2 phi(t - 2 tau) (rad); must be finite
 * @param[in] dphi_2 phi'(t - 2 tau) (rad/s); must be finite
 * @param[out] Q control torque Q (Nm) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_control_torque(
    const paper_params *p,
    double M_f_1,
    double phi_2,
    double dphi_2,
    double *Q);

/**
 * @brief Foot spring moment M_f = k_f r_0 phi of (4), the foot-pressure signal.
 *
 * Paper equation (4).
 *
 * Derived by SymPy (4 operations after CSE):
 *   foot moment M_f ((4)), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] varphi phi(t) (rad); must be finite
 * @param[out] M_f M_f(t) (Nm) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_foot_moment(const paper_params *p, double varphi, double *M_f);

/**
 * @brief phi'' of the pendulum (3) for a given active torque Q (the plant alone).
 *
 * Paper equation (3).
 * For a sampled controller that computes Q itself.
 *
 * Derived by SymPy (18 operations after CSE):
 *   phi'' of the plant for a torque Q ((3)), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] varphi phi(t) (rad); must be finite
 * @param[in] Q active control torque Q(t) (Nm); must be finite
 * @param[out] phi_ddot phi''(t) (rad/s^2) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_plant_acceleration(
    const paper_params *p,
    double varphi,
    double Q,
    double *phi_ddot);

/**
 * @brief Right-hand side phi'' of the full nonlinear model in original time t.
 *
 * Paper equation analogue of (3) with (4), (5).
 * For simulation: current and delayed states in, phi'' out.
 *
 * Derived by SymPy (30 operations after CSE):
 *   phi'' of the full model, original time t ((3)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] phi_0 phi(t - 0 tau) (rad); must be finite
 * @param[in] phi_1 phi(t - 1 tau) (rad); must be finite
 * @param[in] phi_2 phi(t - 2 tau) (rad); must be finite
 * @param[in] dphi_2 phi'(t - 2 tau) (rad/s); must be finite
 * @param[out] phi_ddot phi''(t) (rad/s^2) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_rhs(
    const paper_params *p,
    double phi_0,
    double phi_1,
    double phi_2,
    double dphi_2,
    double *phi_ddot);

/**
 * @brief phi'' and its Jacobian in the current and delayed states.
 *
 * Paper equation analogue of (3) with (4), (5).
 * The value and its exact partial derivatives (SymPy).
 *
 * Derived by SymPy (63 operations after CSE):
 *   phi'' of the full model, original time t ((3)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] phi_0 phi(t - 0 tau) (rad); must be finite
 * @param[in] phi_1 phi(t - 1 tau) (rad); must be finite
 * @param[in] phi_2 phi(t - 2 tau) (rad); must be finite
 * @param[in] dphi_2 phi'(t - 2 tau) (rad/s); must be finite
 * @param[out] out phi_ddot, d_phi_0, d_phi_1, d_phi_2, d_dphi_2 (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_rhs_jacobian(
    const paper_params *p,
    double phi_0,
    double phi_1,
    double phi_2,
    double dphi_2,
    paper_rhs_derivatives *out);

/**
 * @brief Right-hand side d^2phi/dT^2 of the full nonlinear model in scaled time T = t/tau.
 *
 * Paper equation analogue of (22).
 * x_n = phi(T - n), v_n = dphi/dT(T - n), w_n = d^2phi/dT^2(T - n).
 *
 * Derived by SymPy (36 operations after CSE):
 *   d^2 phi/dT^2 of the full model, scaled time T = t/tau ((22)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] x_0 phi(T - 0) (rad); must be finite
 * @param[in] x_1 phi(T - 1) (rad); must be finite
 * @param[in] x_2 phi(T - 2) (rad); must be finite
 * @param[in] v_2 dphi/dT (T - 2) (rad); must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[out] x_ddot d^2phi/dT^2 (rad) (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_scaled_rhs(
    const paper_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    double *x_ddot);

/**
 * @brief d^2phi/dT^2 in scaled time and its Jacobian in the states and tau.
 *
 * Paper equation analogue of (22).
 * The value and its exact partial derivatives (SymPy).
 *
 * Derived by SymPy (91 operations after CSE):
 *   d^2 phi/dT^2 of the full model, scaled time T = t/tau ((22)-like), derivation of model paper
 *
 * @param[in] p physical parameters (checked by paper_check_parameters)
 * @param[in] x_0 phi(T - 0) (rad); must be finite
 * @param[in] x_1 phi(T - 1) (rad); must be finite
 * @param[in] x_2 phi(T - 2) (rad); must be finite
 * @param[in] v_2 dphi/dT (T - 2) (rad); must be finite
 * @param[in] tau delay tau (s); must be positive
 * @param[out] out x_ddot, d_x_0, d_x_1, d_x_2, d_v_2, d_tau (written only on success)
 * @return HB_OK; HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER,
 *         HB_NONFINITE if a result is not finite.
 */
hb_status paper_scaled_rhs_jacobian(
    const paper_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    paper_scaled_rhs_derivatives *out);

/* ---- root solving: the runtime (hb_runtime.c) on this model's closed forms ---- */

/**
 * @brief Bind the runtime's model interface to this model and one parameter set.
 * @param[in] p parameters (not copied: they must outlive m); the bound closed forms do not
 *            check them: pass only parameters for which paper_check_parameters gives
 *            HB_OK (the functions below do so)
 * @param[out] m the closed forms of this file as the runtime calls them
 */
void paper_model(const paper_params *p, hb_model *m);

/*
 * The root solvers below check the parameters (paper_check_parameters: HB_INVALID_PARAMETER
 * when it fails; negative gains P, D, F are accepted, the crossing walk stays bounded) and their
 * pointers (HB_INVALID_ARGUMENT) first.  Delays are in seconds: tau_max is the upper end of the
 * scan, finite and > 0 (a NaN, infinite or non-positive tau_max gives HB_INVALID_ARGUMENT).  The
 * walk of _crossings ends when its buffer is full (the rest is counted, not walked: its work
 * grows with capacity, not tau_max); _critical_delay and _hopf_point end at the first loss of
 * stability, or once the system is unstable with no stabilising crossing left below tau_max,
 * and after HB_MAX_CROSSINGS candidates at most (HB_LIMIT_REACHED, also when a root or a
 * polish reaches HB_BRACKET_ITERATIONS or HB_POLISH_ITERATIONS without converging).
 * They are reentrant (no global state) but not for an ISR: up to
 * HB_MAX_CROSSINGS candidates and several KiB of stack (measured: the table below).  HB_OK
 * means every output is finite.
 * HB_PRECISION_LOST (the float library only): the float runtime checks its crossing
 * frequencies against the zeros of the delay polynomial inside the unit circle, recovers a
 * missed one by bisection, and returns this status where it cannot (clustered roots of the
 * frequency polynomial), instead of a later tau_c: use the double library there.
 */

/*
 * Worst case of one call measured on the emulated Cortex-M7 (double): QEMU -icount executed
 * instructions (not cycles) and the deepest stack written (bytes, painted), over 100
 * random parameter sets around point M and the edge cases of embedded/qemu_driver.c (D = -1,
 * P = 1e6 and 1e12 with tau_max = 10 s, tau_max near FLT_MAX, ...), gcc -O2, newlib
 * (derive/bench/bench_embedded.py --write-costs; tests/embedded/test_qemu.py checks that a
 * fresh measurement stays within these).  The root solvers' figures hold for the capacity the
 * driver passes (64 crossings): the walk of _crossings grows with its capacity.
 *
 *   function                                       instructions   stack (B)
 *   paper_check_parameters                                   79          32
 *   paper_derived_parameters                                127          32
 *   paper_frequency_coefficients                            176          72
 *   paper_elimination_coefficients                          164          56
 *   paper_delay_coefficients                                149          32
 *   paper_axis_polynomials                                  161          32
 *   paper_characteristic_function                           811         248
 *   paper_characteristic_on_axis                            436         144
 *   paper_root_sensitivity                                  446         168
 *   paper_zero_delay_polynomial                             124          32
 *   paper_static_boundary                                   110          32
 *   paper_d_subdivision                                     485         136
 *   paper_hopf_coefficients                                 515         224
 *   paper_hopf_coefficients_direct                        1,115         552
 *   paper_steady_amplitude                                   49          32
 *   paper_control_torque                                    245         104
 *   paper_foot_moment                                       102          32
 *   paper_plant_acceleration                                157          52
 *   paper_rhs                                               315         176
 *   paper_rhs_jacobian                                      407         200
 *   paper_scaled_rhs                                        330         168
 *   paper_scaled_rhs_jacobian                               475         256
 *   paper_frequency_roots                                 2,927       4,080
 *   paper_unstable_roots_at_zero_delay                      271         192
 *   paper_crossings                                      41,056      11,464
 *   paper_critical_delay                                 10,989      11,512
 *   paper_hopf_point                                     11,287      11,584
 *   paper_unstable_root_count                            11,374      11,400
 *   paper_unstable_root_count_batch                      22,764      11,432
 *   paper_hopf_point_batch                               22,616      11,624
 */

/**
 * @brief Positive roots omega of the frequency polynomial, ascending (rad/s).
 * @param[in] p parameters
 * @param[out] omega room for PAPER_MAX_FREQUENCIES values, omega[0 .. *count - 1]
 * @param[out] count number of roots (0 ... PAPER_MAX_FREQUENCIES)
 * @return HB_OK; HB_INVALID_ARGUMENT; HB_INVALID_PARAMETER; HB_NONFINITE (a coefficient
 *         overflowed); HB_LIMIT_REACHED (a root did not converge within
 *         HB_BRACKET_ITERATIONS steps, e.g. |D| = 1e20).  Outputs written only on HB_OK.
 */
hb_status paper_frequency_roots(const paper_params *p,
    double omega[PAPER_MAX_FREQUENCIES], int *count);

/**
 * @brief Roots of D with Re lambda > 0 just above tau = 0 (hb_unstable_roots_at_zero_delay).
 * @param[out] count 0, 1 or 2, written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT; HB_INVALID_PARAMETER; HB_NONFINITE.
 */
hb_status paper_unstable_roots_at_zero_delay(const paper_params *p, int *count);

/**
 * @brief Every crossing of the imaginary axis with 0 < tau <= tau_max, in increasing tau
 *        (hb_crossings).
 * @param[in] tau_max upper end of the scan (s), finite, > 0
 * @param[out] out room for capacity crossings (may be NULL if capacity == 0)
 * @param[in] capacity entries of out, >= 0
 * @param[out] count crossings found (may exceed capacity)
 * @return HB_OK; HB_BUFFER_TOO_SMALL (out holds the first capacity, count says how many:
 *         the crossings past capacity are counted per branch, not computed, so a call with
 *         room for count may still end in HB_NONFINITE, HB_LIMIT_REACHED or
 *         HB_PRECISION_LOST on one of them);
 *         HB_LIMIT_REACHED (more than HB_MAX_CROSSINGS crossings: count = HB_MAX_CROSSINGS, out
 *         holds the first ones; or an iteration cap);
 *         HB_PRECISION_LOST (float); HB_INVALID_ARGUMENT; HB_INVALID_PARAMETER; HB_NONFINITE.
 */
hb_status paper_crossings(const paper_params *p, double tau_max,
    hb_crossing *out, int capacity, int *count);

/**
 * @brief The first loss of stability up to tau_max (hb_critical_delay).
 * @param[in] tau_max upper end of the scan (s), finite, > 0
 * @param[out] critical the crossing, written only on HB_OK
 * @return HB_OK; HB_NO_CROSSING (stable up to tau_max, or unstable from tau = 0+ on);
 *         HB_LIMIT_REACHED; HB_PRECISION_LOST (float); HB_INVALID_ARGUMENT; HB_INVALID_PARAMETER; HB_NONFINITE.
 */
hb_status paper_critical_delay(const paper_params *p, double tau_max,
    hb_crossing *critical);

/**
 * @brief tau_c, omega_c and gamma, Delta (multiple scales) at the first loss of stability; the
 * direct route is paper_hopf_coefficients_direct(omega_c, tau_c).
 * @param[in] tau_max upper end of the scan (s), finite, > 0
 * @param[out] out written only on HB_OK
 * @return HB_OK; HB_NO_CROSSING if stability is not lost for 0 < tau <= tau_max;
 *         HB_LIMIT_REACHED; HB_PRECISION_LOST (float); HB_INVALID_ARGUMENT; HB_INVALID_PARAMETER; HB_NONFINITE.
 */
hb_status paper_hopf_point(const paper_params *p, double tau_max,
    paper_hopf_result *out);

/**
 * @brief Number of roots of D with Re lambda > 0 at delay tau (hb_unstable_root_count).
 * @param[in] tau delay (s), finite, > 0; any size: no walk, and a count that would need more
 *            than HB_MAX_CROSSINGS crossings of one branch gives HB_LIMIT_REACHED, never a
 *            wrapped integer
 * @param[out] count the number of unstable roots (>= 0), written only on HB_OK
 * @return HB_OK; HB_LIMIT_REACHED; HB_NO_SOLUTION (a crossing frequency was missed: the
 *         count would be negative); HB_PRECISION_LOST (float); HB_INVALID_ARGUMENT;
 *         HB_INVALID_PARAMETER; HB_NONFINITE.
 */
hb_status paper_unstable_root_count(const paper_params *p, double tau, int *count);

/**
 * @brief paper_unstable_root_count for n (parameter set, delay) pairs.
 * @param[in] p n parameter sets; tau n delays (s)
 * @param[in] n pairs, >= 0 (p, tau, count, status may be NULL only if n == 0)
 * @param[out] count count[i] written only where status[i] == HB_OK
 * @param[out] status status[i] of pair i (any status of paper_unstable_root_count)
 * @return HB_OK if every pair succeeded; HB_INVALID_PARAMETER if at least one failed, for any
 *         reason (see status); HB_INVALID_ARGUMENT (n < 0 or a NULL array; nothing written).
 */
hb_status paper_unstable_root_count_batch(const paper_params *p, const double *tau,
    int n, int *count, hb_status *status);

/**
 * @brief paper_hopf_point for n parameter sets.
 * @param[in] n sets, >= 0 (p, out, status may be NULL only if n == 0)
 * @param[in] tau_max upper end of the scan (s), finite, > 0
 * @param[out] out out[i] written only where status[i] == HB_OK
 * @param[out] status status[i] of set i (any status of paper_hopf_point)
 * @return HB_OK if every set has a Hopf point; HB_NO_CROSSING if at least one has not, for
 *         any reason (see status); HB_INVALID_ARGUMENT (n < 0 or a NULL array; nothing
 *         written).
 */
hb_status paper_hopf_point_batch(const paper_params *p, int n, double tau_max,
    paper_hopf_result *out, hb_status *status);

#ifdef __cplusplus
}
#endif

#endif /* PAPER_H */
