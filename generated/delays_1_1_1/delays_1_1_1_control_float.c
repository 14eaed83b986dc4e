/* generated from derive/codegen/templates/model/MODEL_control.c.jinja — do not edit */
/**
 * @file delays_1_1_1_control_float.c
 * @brief Control-law fast path of the balance model "delays_1_1_1" (float), printed from the
 *        derivation's control torque and foot moment (see the header).
 */
#include "delays_1_1_1_control_float.h"

#include <math.h>
#include <stddef.h>

hb_status delays_1_1_1_float_controller_init(const delays_1_1_1_float_params *p,
    delays_1_1_1_float_controller *c)
{
    delays_1_1_1_float_controller k;
    if ((p == NULL) || (c == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if (hbf_finite_bits(p->k_t) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->mg) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->l) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->J_A) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->k_f) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->F) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->P) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->D) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hbf_finite_bits(p->alpha) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0f)) { /* J_A > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0f)) { /* alpha > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0f)) { /* m g > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0f)) { /* l > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0f && p->k_f >= 0.0f)) { /* k_t >= 0 and k_f >= 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0f)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return HB_INVALID_PARAMETER;
    }
    k.gain_M_f_1 = p->F*p->J_A;
    k.gain_phi_1 = p->J_A*p->P;
    k.gain_dphi_1 = p->D*p->J_A;
    k.alpha = p->alpha;
    k.inv_alpha = (1.0f/p->alpha);
    k.foot_gain = p->k_f*p->k_t/(p->k_f + p->k_t);
    if ((hbf_finite_bits(k.gain_M_f_1) == 0)
        || (hbf_finite_bits(k.gain_phi_1) == 0)
        || (hbf_finite_bits(k.gain_dphi_1) == 0)
        || (hbf_finite_bits(k.alpha) == 0)
        || (hbf_finite_bits(k.inv_alpha) == 0)
        || (hbf_finite_bits(k.foot_gain) == 0)) {
        return HB_NONFINITE;
    }
    *c = k;
    return HB_OK;
}

hb_status delays_1_1_1_float_controller_torque(const delays_1_1_1_float_controller *c,
    float M_f_1,
    float phi_1,
    float dphi_1,
    float *Q)
{
    float q;
    if ((c == NULL) || (Q == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if ((hbf_finite_bits(M_f_1) == 0)
        || (hbf_finite_bits(phi_1) == 0)
        || (hbf_finite_bits(dphi_1) == 0)) {
        return HB_INVALID_ARGUMENT;
    }
    q = c->alpha*tanhf(c->inv_alpha*(M_f_1*c->gain_M_f_1 + c->gain_dphi_1*dphi_1 + c->gain_phi_1*phi_1));
    if (hbf_finite_bits(q) == 0) {
        return HB_NONFINITE;
    }
    *Q = q;
    return HB_OK;
}

hb_status delays_1_1_1_float_controller_foot_moment(const delays_1_1_1_float_controller *c, float phi,
    float *M_f)
{
    float m;
    if ((c == NULL) || (M_f == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if (hbf_finite_bits(phi) == 0) {
        return HB_INVALID_ARGUMENT;
    }
    m = c->foot_gain*phi;
    if (hbf_finite_bits(m) == 0) {
        return HB_NONFINITE;
    }
    *M_f = m;
    return HB_OK;
}
