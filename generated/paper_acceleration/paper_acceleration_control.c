/* generated from derive/codegen/templates/model/MODEL_control.c.jinja — do not edit */
/**
 * @file paper_acceleration_control.c
 * @brief Control-law fast path of the balance model "paper_acceleration" (double), printed from the
 *        derivation's control torque and foot moment (see the header).
 */
#include "paper_acceleration_control.h"

#include <math.h>
#include <stddef.h>

hb_status paper_acceleration_controller_init(const paper_acceleration_params *p,
    paper_acceleration_controller *c)
{
    paper_acceleration_controller k;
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
    if (hb_finite_bits(p->A) == 0) {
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
    if (!(fabs(p->A) < 1.0)) { /* |A| < 1 (stable essential spectrum) */
        return HB_INVALID_PARAMETER;
    }
    k.gain_M_f_1 = p->F*p->J_A;
    k.gain_phi_2 = p->J_A*p->P;
    k.gain_dphi_2 = p->D*p->J_A;
    k.gain_ddphi_2 = p->A*p->J_A;
    k.alpha = p->alpha;
    k.inv_alpha = (1.0/p->alpha);
    k.foot_gain = p->k_f*p->k_t/(p->k_f + p->k_t);
    if ((hb_finite_bits(k.gain_M_f_1) == 0)
        || (hb_finite_bits(k.gain_phi_2) == 0)
        || (hb_finite_bits(k.gain_dphi_2) == 0)
        || (hb_finite_bits(k.gain_ddphi_2) == 0)
        || (hb_finite_bits(k.alpha) == 0)
        || (hb_finite_bits(k.inv_alpha) == 0)
        || (hb_finite_bits(k.foot_gain) == 0)) {
        return HB_NONFINITE;
    }
    *c = k;
    return HB_OK;
}

hb_status paper_acceleration_controller_torque(const paper_acceleration_controller *c,
    double M_f_1,
    double phi_2,
    double dphi_2,
    double ddphi_2,
    double *Q)
{
    double q;
    if ((c == NULL) || (Q == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    if ((hb_finite_bits(M_f_1) == 0)
        || (hb_finite_bits(phi_2) == 0)
        || (hb_finite_bits(dphi_2) == 0)
        || (hb_finite_bits(ddphi_2) == 0)) {
        return HB_INVALID_ARGUMENT;
    }
    q = c->alpha*tanh(c->inv_alpha*(M_f_1*c->gain_M_f_1 + c->gain_ddphi_2*ddphi_2 + c->gain_dphi_2*dphi_2
    + c->gain_phi_2*phi_2));
    if (hb_finite_bits(q) == 0) {
        return HB_NONFINITE;
    }
    *Q = q;
    return HB_OK;
}

hb_status paper_acceleration_controller_foot_moment(const paper_acceleration_controller *c, double phi,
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
