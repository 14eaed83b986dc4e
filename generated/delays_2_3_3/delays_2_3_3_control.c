/* generated from derive/codegen/templates/model/MODEL_control.c.jinja — do not edit */
/**
 * @file delays_2_3_3_control.c
 * @brief Control-law fast path of the balance model "delays_2_3_3" (double), printed from the
 *        derivation's control torque and foot moment (see the header).
 */
#include "delays_2_3_3_control.h"

#include <math.h>
#include <stddef.h>

hb_status delays_2_3_3_controller_init(const delays_2_3_3_params *p,
    delays_2_3_3_controller *c)
{
    delays_2_3_3_controller k;
    if ((p == NULL) || (c == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if (hb_finite_bits(p->k_t) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->mg) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->l) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->J_A) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->k_f) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->F) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->P) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->D) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (hb_finite_bits(p->alpha) == 0) {
        return HB_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return HB_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return HB_INVALID_PARAMETER;
    }
    k.gain_M_f_2 = p->F*p->J_A;
    k.gain_phi_3 = p->J_A*p->P;
    k.gain_dphi_3 = p->D*p->J_A;
    k.alpha = p->alpha;
    k.inv_alpha = (1.0/p->alpha);
    k.foot_gain = p->k_f*p->k_t/(p->k_f + p->k_t);
    if ((hb_finite_bits(k.gain_M_f_2) == 0)
        || (hb_finite_bits(k.gain_phi_3) == 0)
        || (hb_finite_bits(k.gain_dphi_3) == 0)
        || (hb_finite_bits(k.alpha) == 0)
        || (hb_finite_bits(k.inv_alpha) == 0)
        || (hb_finite_bits(k.foot_gain) == 0)) {
        return HB_NONFINITE;
    }
    *c = k;
    return HB_OK;
}

hb_status delays_2_3_3_controller_torque(const delays_2_3_3_controller *c,
    double M_f_2,
    double phi_3,
    double dphi_3,
    double *Q)
{
    double q;
    if ((c == NULL) || (Q == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if ((hb_finite_bits(M_f_2) == 0)
        || (hb_finite_bits(phi_3) == 0)
        || (hb_finite_bits(dphi_3) == 0)) {
        return HB_INVALID_ARGUMENT;
    }
    q = c->alpha*tanh(c->inv_alpha*(M_f_2*c->gain_M_f_2 + c->gain_dphi_3*dphi_3 + c->gain_phi_3*phi_3));
    if (hb_finite_bits(q) == 0) {
        return HB_NONFINITE;
    }
    *Q = q;
    return HB_OK;
}

hb_status delays_2_3_3_controller_foot_moment(const delays_2_3_3_controller *c, double phi,
    double *M_f)
{
    double m;
    if ((c == NULL) || (M_f == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if (hb_finite_bits(phi) == 0) {
        return HB_INVALID_ARGUMENT;
    }
    m = c->foot_gain*phi;
    if (hb_finite_bits(m) == 0) {
        return HB_NONFINITE;
    }
    *M_f = m;
    return HB_OK;
}
