/* generated from derive/codegen/templates/model/MODEL_control.h.jinja — do not edit */
/**
 * @file delays_1_1_1_control.h
 * @brief Control-law fast path of the balance model "delays_1_1_1" (double): the delayed
 *        saturated control torque Q and the foot moment M_f of a sampled
 *        controller, with the parameters validated once.
 *
 * delays_1_1_1_controller_init() checks a parameter set once (the checks of
 * delays_1_1_1_check_parameters) and precomputes what the law needs: J_A times each
 * gain, alpha, 1/alpha, the foot gain k_f r_0.
 * delays_1_1_1_controller_torque() is then the per-tick call: no parameter check, a
 * handful of multiply-adds and one tanh.  The delayed inputs come from delay
 * lines (hb_delay_init/push/read of hb_runtime.h, runtime/hb_delay.c), one per
 * signal:
 *   M_f_1: M_f(t - 1 tau) (Nm), the foot channel, delay 1 tau
 *   phi_1: phi(t - 1 tau) (rad), the position channel, delay 1 tau
 *   dphi_1: phi'(t - 1 tau) (rad/s), the velocity channel, delay 1 tau
 * With a tick period T and a base delay of n ticks (tau = n T, zero-order hold), the input of
 * delay k tau is the sample of age k n.
 *
 * Every function is reentrant (no global or static state, no I/O, no heap, no loop);
 * delays_1_1_1_controller_torque() and
 * delays_1_1_1_controller_foot_moment() run in constant time and are fit for an ISR.
 * Finiteness is tested on the bits of each value (exponent all ones), which -ffast-math
 * cannot remove: HB_OK always means finite outputs.  Outputs are written only on
 * HB_OK.  Build from generated/ (this file needs no other source; the delay lines are
 * runtime/hb_delay.c):
 *   cc -std=c99 -Iruntime -Idelays_1_1_1 -c
 *      delays_1_1_1/delays_1_1_1_control.c
 */
#ifndef DELAYS_1_1_1_CONTROL_H
#define DELAYS_1_1_1_CONTROL_H

#include "delays_1_1_1.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The largest delay multiple of the law's inputs (delay lines need 1 n + 1 slots). */
#define DELAYS_1_1_1_CONTROL_MAX_DELAY 1

/** The prepared constants of the law (written by delays_1_1_1_controller_init()). */
typedef struct delays_1_1_1_controller {
    double gain_M_f_1; /**< J_A times the gain of M_f_1 (Nm per unit) */
    double gain_phi_1; /**< J_A times the gain of phi_1 (Nm per unit) */
    double gain_dphi_1; /**< J_A times the gain of dphi_1 (Nm per unit) */
    double alpha; /**< alpha, the torque limit (Nm) */
    double inv_alpha; /**< 1/alpha (1/Nm) */
    double foot_gain; /**< k_f r_0 = k_f k_t/(k_f + k_t), M_f = foot_gain phi (4) (Nm) */
} delays_1_1_1_controller;

/**
 * @brief Validate a parameter set once and prepare the law.
 * @param[in] p parameters (units of delays_1_1_1_params); every field finite,
 *            J_A > 0,
 *            alpha > 0,
 *            m g > 0,
 *            l > 0,
 *            k_t >= 0 and k_f >= 0,
 *            k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined)
 * @param[out] c the prepared law, written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT (NULL); HB_INVALID_PARAMETER (a check fails);
 *         HB_NONFINITE (a prepared constant overflowed, e.g. J_A P above the range).
 */
hb_status delays_1_1_1_controller_init(const delays_1_1_1_params *p,
    delays_1_1_1_controller *c);

/**
 * @brief The control torque Q from the delayed signals (the analogue of (5)), per tick.
 * @param[in] c a law prepared by delays_1_1_1_controller_init() (not checked again)
 * @param[in] M_f_1 M_f(t - 1 tau) (Nm), finite
 * @param[in] phi_1 phi(t - 1 tau) (rad), finite
 * @param[in] dphi_1 phi'(t - 1 tau) (rad/s), finite
 * @param[out] Q control torque (Nm), |Q| <= alpha, written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT for a NULL pointer or a non-finite input; HB_NONFINITE
 *         if Q overflowed.
 */
hb_status delays_1_1_1_controller_torque(const delays_1_1_1_controller *c,
    double M_f_1,
    double phi_1,
    double dphi_1,
    double *Q);

/**
 * @brief The foot moment M_f = k_f r_0 phi of (4): the foot-pressure signal, per tick.
 * @param[in] c a prepared law
 * @param[in] phi phi(t) (rad), finite
 * @param[out] M_f M_f(t) (Nm), written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT for a NULL pointer or a non-finite phi; HB_NONFINITE.
 */
hb_status delays_1_1_1_controller_foot_moment(const delays_1_1_1_controller *c, double phi,
    double *M_f);

#ifdef __cplusplus
}
#endif

#endif /* DELAYS_1_1_1_CONTROL_H */
