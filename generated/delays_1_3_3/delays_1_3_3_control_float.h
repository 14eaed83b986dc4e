/* generated from derive/codegen/templates/model/MODEL_control.h.jinja — do not edit */
/**
 * @file delays_1_3_3_control_float.h
 * @brief Control-law fast path of the balance model "delays_1_3_3" (float): the delayed
 *        saturated control torque Q and the foot moment M_f of a sampled
 *        controller, with the parameters validated once.
 *
 * delays_1_3_3_float_controller_init() checks a parameter set once (the checks of
 * delays_1_3_3_float_check_parameters) and precomputes what the law needs: J_A times each
 * gain, alpha, 1/alpha, the foot gain k_f r_0.
 * delays_1_3_3_float_controller_torque() is then the per-tick call: no parameter check, a
 * handful of multiply-adds and one tanhf.  The delayed inputs come from delay
 * lines (hbf_delay_init/push/read of hb_runtime.h, runtime/hb_delay.c), one per
 * signal:
 *   M_f_1: M_f(t - 1 tau) (Nm), the foot channel, delay 1 tau
 *   phi_3: phi(t - 3 tau) (rad), the position channel, delay 3 tau
 *   dphi_3: phi'(t - 3 tau) (rad/s), the velocity channel, delay 3 tau
 * With a tick period T and a base delay of n ticks (tau = n T, zero-order hold), the input of
 * delay k tau is the sample of age k n.
 *
 * Every function is reentrant (no global or static state, no I/O, no heap, no loop);
 * delays_1_3_3_float_controller_torque() and
 * delays_1_3_3_float_controller_foot_moment() run in constant time and are fit for an ISR.
 * Finiteness is tested on the bits of each value (exponent all ones), which -ffast-math
 * cannot remove: HB_OK always means finite outputs.  Outputs are written only on
 * HB_OK.  Build from generated/ (this file needs no other source; the delay lines are
 * runtime/hb_delay.c compiled with -DHB_FLOAT=1):
 *   cc -std=c99 -DHB_FLOAT=1 -Iruntime -Idelays_1_3_3 -c
 *      delays_1_3_3/delays_1_3_3_control_float.c
 */
#ifndef DELAYS_1_3_3_FLOAT_CONTROL_H
#define DELAYS_1_3_3_FLOAT_CONTROL_H

#include "delays_1_3_3_float.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The largest delay multiple of the law's inputs (delay lines need 3 n + 1 slots). */
#define DELAYS_1_3_3_FLOAT_CONTROL_MAX_DELAY 3

/** The prepared constants of the law (written by delays_1_3_3_float_controller_init()). */
typedef struct delays_1_3_3_float_controller {
    float gain_M_f_1; /**< J_A times the gain of M_f_1 (Nm per unit) */
    float gain_phi_3; /**< J_A times the gain of phi_3 (Nm per unit) */
    float gain_dphi_3; /**< J_A times the gain of dphi_3 (Nm per unit) */
    float alpha; /**< alpha, the torque limit (Nm) */
    float inv_alpha; /**< 1/alpha (1/Nm) */
    float foot_gain; /**< k_f r_0 = k_f k_t/(k_f + k_t), M_f = foot_gain phi (4) (Nm) */
} delays_1_3_3_float_controller;

/**
 * @brief Validate a parameter set once and prepare the law.
 * @param[in] p parameters (units of delays_1_3_3_float_params); every field finite,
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
hb_status delays_1_3_3_float_controller_init(const delays_1_3_3_float_params *p,
    delays_1_3_3_float_controller *c);

/**
 * @brief The control torque Q from the delayed signals (the analogue of (5)), per tick.
 * @param[in] c a law prepared by delays_1_3_3_float_controller_init() (not checked again)
 * @param[in] M_f_1 M_f(t - 1 tau) (Nm), finite
 * @param[in] phi_3 phi(t - 3 tau) (rad), finite
 * @param[in] dphi_3 phi'(t - 3 tau) (rad/s), finite
 * @param[out] Q control torque (Nm), |Q| <= alpha, written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT for a NULL pointer or a non-finite input; HB_NONFINITE
 *         if Q overflowed.
 */
hb_status delays_1_3_3_float_controller_torque(const delays_1_3_3_float_controller *c,
    float M_f_1,
    float phi_3,
    float dphi_3,
    float *Q);

/**
 * @brief The foot moment M_f = k_f r_0 phi of (4): the foot-pressure signal, per tick.
 * @param[in] c a prepared law
 * @param[in] phi phi(t) (rad), finite
 * @param[out] M_f M_f(t) (Nm), written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT for a NULL pointer or a non-finite phi; HB_NONFINITE.
 */
hb_status delays_1_3_3_float_controller_foot_moment(const delays_1_3_3_float_controller *c, float phi,
    float *M_f);

#ifdef __cplusplus
}
#endif

#endif /* DELAYS_1_3_3_FLOAT_CONTROL_H */
