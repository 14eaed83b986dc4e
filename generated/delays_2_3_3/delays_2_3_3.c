/* generated from templates/model/MODEL.c.jinja — do not edit */
/**
 * @file delays_2_3_3.c
 * @brief Closed forms of the balance model "delays_2_3_3", printed from SymPy after CSE.
 */
#include "delays_2_3_3.h"

#include <math.h>
#include <stddef.h>

delays_2_3_3_status delays_2_3_3_check_parameters(const delays_2_3_3_params *p)
{
    if (p == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return DELAYS_2_3_3_INVALID_PARAMETER;
    }
    return DELAYS_2_3_3_OK;
}

const char *delays_2_3_3_status_message(delays_2_3_3_status status)
{
    switch (status) {
    case DELAYS_2_3_3_OK:
        return "success; every output is finite";
    case DELAYS_2_3_3_INVALID_ARGUMENT:
        return "a NULL pointer, or a scalar argument outside its domain";
    case DELAYS_2_3_3_INVALID_PARAMETER:
        return "the physical parameters have no meaning (delays_2_3_3_check_parameters)";
    case DELAYS_2_3_3_NONFINITE:
        return "the result overflowed or is undefined (division by zero) at this point";
    case DELAYS_2_3_3_NO_SOLUTION:
        return "the requested quantity does not exist here (e.g. (36) below tau_c)";
    case DELAYS_2_3_3_NO_CROSSING:
        return "no loss of stability for 0 < tau <= tau_max";
    case DELAYS_2_3_3_BUFFER_TOO_SMALL:
        return "more crossings than the buffer holds (count says how many)";
    case DELAYS_2_3_3_LIMIT_REACHED:
        return "more than DELAYS_2_3_3_MAX_CROSSINGS crossings below tau_max";
    }
    return "unknown status";
}

delays_2_3_3_status delays_2_3_3_derived_parameters(
    const delays_2_3_3_params *p,
    delays_2_3_3_derived *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 2 intermediate terms */
    const double u0 = (1.0/J_A);
    const double u1 = (1.0/(k_f + k_t));
    const double r_a = u0*(-k_t + l*mg);
    const double r_b = (k_t*k_t)*u0*u1;
    const double r_F_r = F*k_f*k_t*u1;
    if (!(isfinite(r_a) && isfinite(r_b) && isfinite(r_F_r))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->F_r = r_F_r;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_frequency_coefficients(
    const delays_2_3_3_params *p,
    double coefficients[13])
{
    delays_2_3_3_status status;
    if (p == NULL || coefficients == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const double F_r = F*k_f*k_t*t0_1;

    /* output terms: 24 intermediate terms */
    const double u0 = (D*D);
    const double u1 = 3.0*u0;
    const double u2 = (D*D*D*D);
    const double u3 = (F_r*F_r);
    const double u4 = 2.0*u3;
    const double u5 = (P*P);
    const double u6 = 3.0*u5;
    const double u7 = (c_ab*c_ab);
    const double u8 = 12.0*c_ab;
    const double u9 = u0*u8;
    const double u10 = (c_ab*c_ab*c_ab);
    const double u11 = 8.0*u3;
    const double u12 = 18.0*u7;
    const double u13 = (F_r*F_r*F_r*F_r);
    const double u14 = (P*P*P*P);
    const double u15 = 3.0*u14;
    const double u16 = (c_ab*c_ab*c_ab*c_ab);
    const double u17 = u3*u5;
    const double u18 = 2.0*(F_r*F_r*F_r);
    const double u19 = u0*u18;
    const double u20 = 12.0*u10;
    const double u21 = c_ab*u4;
    const double u22 = u18*u5;
    const double u23 = u0*u5;
    const double r_c_0 = 1.0;
    const double r_c_1 = 0.0;
    const double r_c_2 = 6.0*c_ab - u1;
    const double r_c_3 = 0.0;
    const double r_c_4 = 3.0*u2 - u4 - u6 + 15.0*u7 - u9;
    const double r_c_5 = 0.0;
    const double r_c_6 = -(D*D*D*D*D*D) - c_ab*u11 + 6.0*c_ab*u2 - u0*u12 + u0*u3 + 6.0*u0*u5 + 20.0*u10 - u5*u8;
    const double r_c_7 = 0.0;
    const double r_c_8 = -u0*u20 + u0*u21 - u12*u5 + u13 + u15 + 15.0*u16 + u17 + u19 + u2*u3 - u2*u6 + 3.0*u2*u7 - 12.0*u3*u7 + u5*u9;
    const double r_c_9 = 0.0;
    const double r_c_10 = 6.0*(c_ab*c_ab*c_ab*c_ab*c_ab) + 2.0*c_ab*u13 + 6.0*c_ab*u14 + c_ab*u19 + u0*u3*u7 - u1*u14 - u1*u16 - u10*u11 - u20*u5 + u21*u5 - u22 + u23*u4 + 6.0*u23*u7;
    const double r_c_11 = 0.0;
    const double r_c_12 = -(P*P*P*P*P*P) + (c_ab*c_ab*c_ab*c_ab*c_ab*c_ab) - c_ab*u22 + u13*u7 + u14*u3 + u15*u7 - u16*u4 - u16*u6 + u17*u7;
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4) && isfinite(r_c_5) && isfinite(r_c_6) && isfinite(r_c_7) && isfinite(r_c_8) && isfinite(r_c_9) && isfinite(r_c_10) && isfinite(r_c_11) && isfinite(r_c_12))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    coefficients[0] = r_c_0;
    coefficients[1] = r_c_1;
    coefficients[2] = r_c_2;
    coefficients[3] = r_c_3;
    coefficients[4] = r_c_4;
    coefficients[5] = r_c_5;
    coefficients[6] = r_c_6;
    coefficients[7] = r_c_7;
    coefficients[8] = r_c_8;
    coefficients[9] = r_c_9;
    coefficients[10] = r_c_10;
    coefficients[11] = r_c_11;
    coefficients[12] = r_c_12;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_elimination_coefficients(
    const delays_2_3_3_params *p,
    double omega,
    double coefficients[6])
{
    delays_2_3_3_status status;
    if (p == NULL || coefficients == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const double F_r = F*k_f*k_t*t0_1;

    /* output terms: 9 intermediate terms */
    const double u0 = (P*P);
    const double u1 = (omega*omega);
    const double u2 = (D*D)*u1;
    const double u3 = 16.0*u0 + 16.0*u2;
    const double u4 = F_r*P;
    const double u5 = (F_r*F_r);
    const double u6 = P*c_ab;
    const double u7 = P*u1;
    const double u8 = 2.0*F_r;
    const double r_e_0 = -u3;
    const double r_e_1 = -16.0*u4;
    const double r_e_2 = u3 - 4.0*u5;
    const double r_e_3 = 12.0*u4 + 4.0*u6 + 4.0*u7;
    const double r_e_4 = c_ab*u8 - 3.0*u0 + u1*u8 - 3.0*u2 + 2.0*u5;
    const double r_e_5 = -u4 - u6 - u7;
    if (!(isfinite(r_e_0) && isfinite(r_e_1) && isfinite(r_e_2) && isfinite(r_e_3) && isfinite(r_e_4) && isfinite(r_e_5))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    coefficients[2] = r_e_2;
    coefficients[3] = r_e_3;
    coefficients[4] = r_e_4;
    coefficients[5] = r_e_5;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_characteristic_function(
    const delays_2_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    delays_2_3_3_characteristic *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 37 intermediate terms */
    const double u0 = (lambda_re*lambda_re);
    const double u1 = (lambda_im*lambda_im);
    const double u2 = (1.0/J_A);
    const double u3 = 3.0*tau;
    const double u4 = exp(-lambda_re*u3);
    const double u5 = lambda_im*u3;
    const double u6 = cos(u5);
    const double u7 = u4*u6;
    const double u8 = P*u7;
    const double u9 = (1.0/(k_f + k_t));
    const double u10 = 2.0*lambda_im;
    const double u11 = tau*u10;
    const double u12 = cos(u11);
    const double u13 = 2.0*lambda_re;
    const double u14 = exp(-tau*u13);
    const double u15 = F*k_f*k_t*u9;
    const double u16 = u14*u15;
    const double u17 = u12*u16;
    const double u18 = sin(u5);
    const double u19 = lambda_im*u4;
    const double u20 = u18*u19;
    const double u21 = lambda_re*u7 + u20;
    const double u22 = D*u21;
    const double u23 = u18*u4;
    const double u24 = P*u23;
    const double u25 = sin(u11);
    const double u26 = u16*u25;
    const double u27 = u19*u6;
    const double u28 = -lambda_re*u23 + u27;
    const double u29 = D*u28;
    const double u30 = 2.0*tau;
    const double u31 = 3.0*P;
    const double u32 = lambda_im*u14;
    const double u33 = lambda_re*u14;
    const double u34 = 2.0*u15;
    const double u35 = u0 - u1;
    const double u36 = 3.0*D;
    const double r_value_re = -(k_t*k_t)*u2*u9 + u0 - u1 + u17 - u2*(-k_t + l*mg) + u22 + u8;
    const double r_value_im = lambda_im*u13 - u24 - u26 + u29;
    const double r_d_lambda_re = D*u4*u6 + 2.0*lambda_re - u17*u30 - u22*u3 - u3*u8;
    const double r_d_lambda_im = -D*u23 + u10 + u24*u3 + u26*u30 - u29*u3;
    const double r_d_tau_re = -u21*u31 - u34*(u12*u33 + u25*u32) - u36*(u13*u20 + u35*u7);
    const double r_d_tau_im = -u28*u31 - u34*(u12*u32 - u25*u33) - u36*(u13*u27 - u23*u35);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_characteristic_on_axis(
    const delays_2_3_3_params *p,
    double omega,
    double tau,
    delays_2_3_3_on_axis *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 17 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = 3.0*tau;
    const double u2 = omega*u1;
    const double u3 = cos(u2);
    const double u4 = P*u3;
    const double u5 = sin(u2);
    const double u6 = D*u5;
    const double u7 = (1.0/J_A);
    const double u8 = (1.0/(k_f + k_t));
    const double u9 = 2.0*omega;
    const double u10 = tau*u9;
    const double u11 = F*k_f*k_t*u8;
    const double u12 = u11*cos(u10);
    const double u13 = P*u5;
    const double u14 = u11*sin(u10);
    const double u15 = 2.0*tau;
    const double u16 = 3.0*omega;
    const double r_value_re = -(k_t*k_t)*u7*u8 + omega*u6 - u0 + u12 + u4 - u7*(-k_t + l*mg);
    const double r_value_im = D*omega*u3 - u13 - u14;
    const double r_d_omega_re = 3.0*D*omega*tau*u3 + D*u5 - u1*u13 - u14*u15 - u9;
    const double r_d_omega_im = D*u3 - u1*u4 - u12*u15 - u2*u6;
    const double r_d_tau_re = 3.0*D*u0*u3 - u13*u16 - u14*u9;
    const double r_d_tau_im = -3.0*u0*u6 - u12*u9 - u16*u4;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_root_sensitivity(
    const delays_2_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    delays_2_3_3_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 21 intermediate terms */
    const double u0 = 3.0*D;
    const double u1 = lambda_im*tau;
    const double u2 = lambda_re*tau;
    const double u3 = 2.0*F*k_f*k_t*exp(u2)/(k_f + k_t);
    const double u4 = u3*sin(u1);
    const double u5 = -lambda_im*u0 - u4;
    const double u6 = 3.0*u1;
    const double u7 = 3.0*u2;
    const double u8 = 2.0*exp(u7);
    const double u9 = u8*cos(u6);
    const double u10 = u8*sin(u6);
    const double u11 = D*u6 - lambda_im*u9 - lambda_re*u10 + tau*u4;
    const double u12 = 3.0*P;
    const double u13 = u3*cos(u1);
    const double u14 = D*u7 - D + lambda_im*u10 - lambda_re*u9 + tau*u12 + tau*u13;
    const double u15 = (1.0/((u11*u11) + (u14*u14)));
    const double u16 = lambda_re*u15;
    const double u17 = lambda_im*u15;
    const double u18 = -u11*u16 + u14*u17;
    const double u19 = -lambda_re*u0 - u12 - u13;
    const double u20 = u11*u17 + u14*u16;
    const double r_re_dlambda_dtau = -u18*u5 + u19*u20;
    const double r_im_dlambda_dtau = u18*u19 + u20*u5;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_zero_delay_polynomial(
    const delays_2_3_3_params *p,
    delays_2_3_3_quadratic *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 3 intermediate terms */
    const double u0 = J_A*k_f;
    const double u1 = J_A*k_t;
    const double u2 = l*mg;
    const double r_c_2 = 1.0;
    const double r_c_1 = D;
    const double r_c_0 = (F*k_t*u0 + P*u0 + P*u1 + k_f*k_t - k_f*u2 - k_t*u2)/(u0 + u1);
    if (!(isfinite(r_c_2) && isfinite(r_c_1) && isfinite(r_c_0))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_static_boundary(const delays_2_3_3_params *p, double *P_static)
{
    delays_2_3_3_status status;
    if (p == NULL || P_static == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 2 intermediate terms */
    const double u0 = (1.0/(k_f + k_t));
    const double u1 = (1.0/J_A);
    const double r_P_static = -F*k_f*k_t*u0 + (k_t*k_t)*u0*u1 + u1*(-k_t + l*mg);
    if (!(isfinite(r_P_static))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    *P_static = r_P_static;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_d_subdivision(
    const delays_2_3_3_params *p,
    double omega,
    double tau,
    delays_2_3_3_pd_point *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 10 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = 3.0*u1;
    const double u3 = cos(u2);
    const double u4 = (1.0/(k_f + k_t));
    const double u5 = F*k_f*k_t*u4;
    const double u6 = (1.0/J_A);
    const double u7 = u6*(-k_t + l*mg);
    const double u8 = (k_t*k_t)*u4*u6;
    const double u9 = sin(u2);
    const double r_P_boundary = u0*u3 + u3*u7 + u3*u8 - u5*cos(u1);
    const double r_D_boundary = (u0*u9 - u5*sin(u1) + u7*u9 + u8*u9)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_hopf_coefficients(
    const delays_2_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_2_3_3_hopf *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* output terms: 255 intermediate terms */
    const double u0 = (tau_c*tau_c);
    const double u1 = omega_c*tau_c;
    const double u2 = 3.0*u1;
    const double u3 = sin(u2);
    const double u4 = (k_f*k_f);
    const double u5 = J_A*tau_c;
    const double u6 = u4*u5;
    const double u7 = (k_t*k_t);
    const double u8 = u5*u7;
    const double u9 = J_A*k_f;
    const double u10 = 2.0*k_t;
    const double u11 = tau_c*u10;
    const double u12 = u11*u9;
    const double u13 = u12*u3 + u3*u6 + u3*u8;
    const double u14 = cos(u2);
    const double u15 = u14*u4;
    const double u16 = u12*u14 + u14*u8 + u15*u5;
    const double u17 = (1.0/((u13*u13) + (u16*u16)));
    const double u18 = u16*u17;
    const double u19 = u0*u18;
    const double u20 = D*omega_c;
    const double u21 = k_t*u20;
    const double u22 = 4.0*u21;
    const double u23 = u0*u4;
    const double u24 = J_A*u17;
    const double u25 = u16*u24;
    const double u26 = D*u25;
    const double u27 = 2.0*omega_c;
    const double u28 = u0*u7;
    const double u29 = 2.0*u1;
    const double u30 = sin(u29);
    const double u31 = u12*u30 + u30*u6 + u30*u8;
    const double u32 = cos(u29);
    const double u33 = u12*u32 + u32*u6 + u32*u8;
    const double u34 = (1.0/((u31*u31) + (u33*u33)));
    const double u35 = (k_f*k_f*k_f*k_f);
    const double u36 = (tau_c*tau_c*tau_c);
    const double u37 = u35*u36;
    const double u38 = (J_A*J_A);
    const double u39 = u0*u38;
    const double u40 = u35*u39;
    const double u41 = (k_t*k_t*k_t*k_t);
    const double u42 = u39*u41;
    const double u43 = (k_t*k_t*k_t);
    const double u44 = 4.0*u39;
    const double u45 = k_f*u44;
    const double u46 = u43*u45;
    const double u47 = (k_f*k_f*k_f);
    const double u48 = k_t*u44;
    const double u49 = u47*u48;
    const double u50 = 6.0*u39;
    const double u51 = u4*u7;
    const double u52 = u50*u51;
    const double u53 = u3*u40 + u3*u42 + u3*u46 + u3*u49 + u3*u52;
    const double u54 = u14*u35;
    const double u55 = u14*u43;
    const double u56 = u14*u47;
    const double u57 = u15*u7;
    const double u58 = u14*u42 + u39*u54 + u45*u55 + u48*u56 + u50*u57;
    const double u59 = (1.0/((u53*u53) + (u58*u58)));
    const double u60 = u38*u59;
    const double u61 = P*u60;
    const double u62 = u53*u61;
    const double u63 = u36*u41;
    const double u64 = F*k_f;
    const double u65 = u63*u64;
    const double u66 = u30*u40 + u30*u42 + u30*u46 + u30*u49 + u30*u52;
    const double u67 = u32*u40 + u32*u42 + u32*u46 + u32*u49 + u32*u52;
    const double u68 = u38/((u66*u66) + (u67*u67));
    const double u69 = u66*u68;
    const double u70 = k_t*u37;
    const double u71 = F*u69;
    const double u72 = k_f*u43;
    const double u73 = u36*u72;
    const double u74 = 4.0*u62;
    const double u75 = k_t*u36;
    const double u76 = u47*u75;
    const double u77 = u36*u4;
    const double u78 = u43*u77;
    const double u79 = 3.0*u71;
    const double u80 = u36*u7;
    const double u81 = u47*u80;
    const double u82 = 6.0*u36*u51;
    const double u83 = 4.0*D*k_f*omega_c*u36*u38*u43*u58*u59 + 4.0*D*k_t*omega_c*u36*u38*u47*u58*u59 + D*omega_c*u35*u36*u38*u58*u59 + 6.0*D*omega_c*u36*u38*u4*u58*u59*u7 + D*omega_c*u36*u38*u41*u58*u59 + 3.0*F*J_A*k_f*u0*u31*u34*u7 + 3.0*F*J_A*k_t*u0*u31*u34*u4 + 6.0*J_A*P*k_f*k_t*u0*u13*u17 + 3.0*J_A*P*u0*u13*u17*u4 + 3.0*J_A*P*u0*u13*u17*u7 - u19*u22*u9 - u23*u26*u27 - u26*u27*u28 - u37*u62 - u62*u63 - u62*u82 - u65*u69 - u70*u71 - u73*u74 - u74*u76 - u78*u79 - u79*u81;
    const double u84 = 6.0*u9;
    const double u85 = P*u84;
    const double u86 = 3.0*P*u25;
    const double u87 = u13*u17;
    const double u88 = u20*u75*u84;
    const double u89 = D*u13*u24;
    const double u90 = 3.0*omega_c;
    const double u91 = u89*u90;
    const double u92 = F*u34;
    const double u93 = 2.0*u33*u92;
    const double u94 = J_A*k_t;
    const double u95 = 2.0*D*J_A*k_f*k_t*u0*u16*u17 + D*J_A*u0*u16*u17*u4 + D*J_A*u0*u16*u17*u7 - u18*u75*u85 - u77*u86 - u77*u91 - u77*u93*u94 - u80*u86 - u80*u9*u93 - u80*u91 - u87*u88;
    const double u96 = u23*u89;
    const double u97 = u28*u89;
    const double u98 = u0*u87*u9;
    const double u99 = u26*u90;
    const double u100 = -D*u10*u98 + 2.0*F*J_A*k_f*u31*u34*u36*u7 + 2.0*F*J_A*k_t*u31*u34*u36*u4 + 6.0*J_A*P*k_f*k_t*u13*u17*u36 + 3.0*J_A*P*u13*u17*u36*u4 + 3.0*J_A*P*u13*u17*u36*u7 + 2.0*omega_c*tau_c - u18*u88 - u77*u99 - u80*u99 - u96 - u97;
    const double u101 = (1.0/((u100*u100) + (u95*u95)));
    const double u102 = u100*u101;
    const double u103 = (1.0/(u9 + u94));
    const double u104 = k_f*u103;
    const double u105 = l*mg;
    const double u106 = 3.0*u33*u92;
    const double u107 = u58*u61;
    const double u108 = u20*u53*u60;
    const double u109 = u67*u68;
    const double u110 = F*u109;
    const double u111 = 4.0*u107;
    const double u112 = 4.0*u108;
    const double u113 = 3.0*u110;
    const double u114 = -k_t*u19*u85 + 2.0*tau_c*u104*u105 + u103*u105*u11 - u104*u11 - u106*u23*u94 - u106*u28*u9 + u107*u37 + u107*u63 + u107*u82 + u108*u37 + u108*u63 + u108*u82 + u109*u65 + u110*u70 + u111*u73 + u111*u76 + u112*u73 + u112*u76 + u113*u78 + u113*u81 - u22*u98 - u23*u86 - u27*u96 - u27*u97 - u28*u86;
    const double u115 = u101*u95;
    const double u116 = (J_A*J_A*J_A);
    const double u117 = (tau_c*tau_c*tau_c*tau_c*tau_c);
    const double u118 = u116*u117;
    const double u119 = 6.0*u118;
    const double u120 = u119*u41;
    const double u121 = (F*F);
    const double u122 = u121*u4;
    const double u123 = P*u122;
    const double u124 = u120*u123;
    const double u125 = sin(u1);
    const double u126 = (alpha*alpha);
    const double u127 = 6.0*J_A;
    const double u128 = u126*u127;
    const double u129 = u128*u37;
    const double u130 = u128*u63;
    const double u131 = u126*u36;
    const double u132 = 24.0*u131;
    const double u133 = u132*u9;
    const double u134 = u133*u43;
    const double u135 = u132*u94;
    const double u136 = u135*u47;
    const double u137 = 36.0*J_A*u131;
    const double u138 = u137*u51;
    const double u139 = u125*u129 + u125*u130 + u125*u134 + u125*u136 + u125*u138;
    const double u140 = cos(u1);
    const double u141 = u129*u140 + u130*u140 + u134*u140 + u136*u140 + u138*u140;
    const double u142 = (1.0/((u139*u139) + (u141*u141)));
    const double u143 = u139*u142;
    const double u144 = 12.0*u118;
    const double u145 = u121*u43;
    const double u146 = u144*u145*u47;
    const double u147 = P*u143;
    const double u148 = u119*u35;
    const double u149 = u121*u7;
    const double u150 = u148*u149;
    const double u151 = u120*u122;
    const double u152 = u141*u142;
    const double u153 = u152*u20;
    const double u154 = (P*P*P);
    const double u155 = u129*u3 + u130*u3 + u134*u3 + u136*u3 + u138*u3;
    const double u156 = u127*u131*u54 + u130*u14 + u133*u55 + u135*u56 + u137*u57;
    const double u157 = (1.0/((u155*u155) + (u156*u156)));
    const double u158 = u119*u157;
    const double u159 = u154*u158;
    const double u160 = u155*u35;
    const double u161 = u159*u41;
    const double u162 = 24.0*u72;
    const double u163 = u118*u157;
    const double u164 = u154*u163;
    const double u165 = u155*u164;
    const double u166 = 24.0*u47;
    const double u167 = k_t*u166;
    const double u168 = (P*P);
    const double u169 = u168*u64;
    const double u170 = u169*u41;
    const double u171 = u129*u30 + u130*u30 + u134*u30 + u136*u30 + u138*u30;
    const double u172 = u129*u32 + u130*u32 + u134*u32 + u136*u32 + u138*u32;
    const double u173 = (1.0/((u171*u171) + (u172*u172)));
    const double u174 = u171*u173;
    const double u175 = u144*u174;
    const double u176 = u120*u169;
    const double u177 = 4.0*u1;
    const double u178 = sin(u177);
    const double u179 = u129*u178 + u130*u178 + u134*u178 + u136*u178 + u138*u178;
    const double u180 = cos(u177);
    const double u181 = u129*u180 + u130*u180 + u134*u180 + u136*u180 + u138*u180;
    const double u182 = (1.0/((u179*u179) + (u181*u181)));
    const double u183 = u179*u182;
    const double u184 = F*u168;
    const double u185 = k_t*u184;
    const double u186 = u185*u35;
    const double u187 = u148*u185;
    const double u188 = (D*D*D);
    const double u189 = (omega_c*omega_c*omega_c);
    const double u190 = (F*F*F);
    const double u191 = u120*u190;
    const double u192 = u174*u47;
    const double u193 = u148*u190;
    const double u194 = u174*u43;
    const double u195 = 36.0*u51;
    const double u196 = u158*u160;
    const double u197 = (D*D);
    const double u198 = (omega_c*omega_c);
    const double u199 = u197*u198;
    const double u200 = P*u199;
    const double u201 = u155*u41;
    const double u202 = u158*u201;
    const double u203 = u118*u184;
    const double u204 = u203*u4;
    const double u205 = 36.0*u204;
    const double u206 = u204*u43;
    const double u207 = 18.0*u183;
    const double u208 = u203*u7;
    const double u209 = 36.0*u208;
    const double u210 = u208*u47;
    const double u211 = 12.0*u163;
    const double u212 = u145*u166;
    const double u213 = u155*u163;
    const double u214 = u212*u213;
    const double u215 = u149*u211;
    const double u216 = u160*u215;
    const double u217 = u199*u64;
    const double u218 = u217*u41;
    const double u219 = F*u199;
    const double u220 = k_t*u219;
    const double u221 = u220*u35;
    const double u222 = u200*u213;
    const double u223 = u118*u219;
    const double u224 = 36.0*u223;
    const double u225 = u224*u4;
    const double u226 = u224*u7;
    const double u227 = 12.0*D*F*P*k_f*omega_c*u116*u117*u181*u182*u41 + 12.0*D*F*P*k_t*omega_c*u116*u117*u181*u182*u35 + 36.0*D*F*P*omega_c*u116*u117*u181*u182*u4*u43 + 36.0*D*F*P*omega_c*u116*u117*u181*u182*u47*u7 + 24.0*D*k_f*omega_c*u116*u117*u156*u157*u168*u43 + 24.0*D*k_t*omega_c*u116*u117*u156*u157*u168*u47 + 12.0*D*omega_c*u116*u117*u121*u156*u157*u35*u7 + 12.0*D*omega_c*u116*u117*u121*u156*u157*u4*u41 + 24.0*D*omega_c*u116*u117*u121*u156*u157*u43*u47 + 6.0*D*omega_c*u116*u117*u156*u157*u168*u35 + 36.0*D*omega_c*u116*u117*u156*u157*u168*u4*u7 + 6.0*D*omega_c*u116*u117*u156*u157*u168*u41 + 6.0*F*k_f*u116*u117*u179*u182*u197*u198*u41 + 6.0*F*k_t*u116*u117*u179*u182*u197*u198*u35 + 18.0*F*u116*u117*u179*u182*u197*u198*u4*u43 + 18.0*F*u116*u117*u179*u182*u197*u198*u47*u7 - P*u214 - P*u216 + 24.0*k_f*u116*u117*u156*u157*u188*u189*u43 + 24.0*k_t*u116*u117*u156*u157*u188*u189*u47 + 6.0*u116*u117*u156*u157*u188*u189*u35 + 36.0*u116*u117*u156*u157*u188*u189*u4*u7 + 6.0*u116*u117*u156*u157*u188*u189*u41 - u123*u201*u211 - u124*u143 - u146*u147 - u146*u153 - u147*u150 - u150*u153 - u151*u153 - u155*u161 - u159*u160 - u162*u165 - u162*u222 - u165*u167 - u165*u195 - u167*u222 - u170*u175 - u175*u186 - u175*u218 - u175*u221 - u176*u183 - u183*u187 - u191*u192 - u192*u209 - u192*u226 - u193*u194 - u194*u205 - u194*u225 - u195*u222 - u196*u200 - u200*u202 - u206*u207 - u207*u210;
    const double u228 = 3.0*u0*u105/(u84 + 6.0*u94);
    const double u229 = P*u152;
    const double u230 = u143*u20;
    const double u231 = u156*u35;
    const double u232 = u156*u164;
    const double u233 = u168*u20;
    const double u234 = u172*u173;
    const double u235 = u144*u234;
    const double u236 = u181*u182;
    const double u237 = P*u144*u183;
    const double u238 = u188*u189;
    const double u239 = u234*u47;
    const double u240 = u234*u43;
    const double u241 = u213*u233;
    const double u242 = P*u231;
    const double u243 = u158*u199;
    const double u244 = P*u156*u41;
    const double u245 = u213*u238;
    const double u246 = 18.0*u236;
    const double u247 = u122*u211;
    const double u248 = P*u156*u163;
    const double u249 = u4*u43;
    const double u250 = 36.0*F*P*u118*u183*u20;
    const double u251 = u47*u7;
    const double u252 = u199*u248;
    const double u253 = u223*u246;
    const double u254 = F*u21*u237*u35 - k_f*u228 - k_t*u228 - u120*u217*u236 + u124*u152 + u146*u229 - u146*u230 - u148*u220*u236 + u150*u229 - u150*u230 - u151*u230 + u156*u161 + u158*u201*u238 + u159*u231 + u162*u213*u238 + u162*u232 + u162*u241 + u162*u252 + u167*u232 + u167*u241 + u167*u245 + u167*u252 + u170*u235 + u176*u236 + u186*u235 + u187*u236 + u191*u239 + u193*u240 + u195*u232 + u195*u241 + u195*u245 + u195*u252 + u196*u233 + u196*u238 + u20*u201*u247 + u20*u214 + u20*u216 + u20*u237*u41*u64 + u202*u233 + u205*u240 + u206*u246 + u209*u239 + u210*u246 + u212*u248 + u215*u242 + u218*u235 + u221*u235 + u225*u240 + u226*u239 + u242*u243 + u243*u244 + u244*u247 + u249*u250 - u249*u253 + u250*u251 - u251*u253;
    const double r_re_gamma = u102*u83 + u114*u115;
    const double r_im_gamma = -u102*u114 + u115*u83;
    const double r_re_delta = u102*u227 + u115*u254;
    const double r_im_delta = -u102*u254 + u115*u227;
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_hopf_coefficients_direct(
    const delays_2_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_2_3_3_hopf_direct *out)
{
    delays_2_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* output terms: 68 intermediate terms */
    const double u0 = 3.0*P;
    const double u1 = omega_c*tau_c;
    const double u2 = cos(u1);
    const double u3 = F*k_f*k_t;
    const double u4 = u2*u3;
    const double u5 = k_f + k_t;
    const double u6 = (1.0/u5);
    const double u7 = 2.0*u6;
    const double u8 = u4*u7;
    const double u9 = -u0 - u8;
    const double u10 = 3.0*u1;
    const double u11 = cos(u10);
    const double u12 = 2.0*omega_c;
    const double u13 = sin(u1);
    const double u14 = u13*u3;
    const double u15 = u14*u7;
    const double u16 = D*u10 + tau_c*u15 - u11*u12;
    const double u17 = sin(u10);
    const double u18 = -D + tau_c*u0 + tau_c*u8 + u12*u17;
    const double u19 = (1.0/((u16*u16) + (u18*u18)));
    const double u20 = D*omega_c;
    const double u21 = u19*(-u15 - 3.0*u20);
    const double u22 = 2.0*u1;
    const double u23 = cos(u22);
    const double u24 = P*u5;
    const double u25 = u20*u5;
    const double u26 = u13*u25 + u2*u24 + u3;
    const double u27 = (u26*u26);
    const double u28 = -u13*u24 + u2*u25;
    const double u29 = 2.0*u28;
    const double u30 = -u28;
    const double u31 = u27 - (u28*u28);
    const double u32 = u27*u29 + u30*u31;
    const double u33 = sin(u22);
    const double u34 = -u26*u29*u30 + u26*u31;
    const double u35 = 2.0*(J_A*J_A*J_A)/((alpha*alpha)*(u5*u5*u5));
    const double u36 = u35*(u23*u32 - u33*u34);
    const double u37 = k_f*u36 + k_t*u36;
    const double u38 = (tau_c*tau_c);
    const double u39 = J_A*u38;
    const double u40 = u39*u4;
    const double u41 = (omega_c*omega_c)*u39*u5;
    const double u42 = u11*u41;
    const double u43 = l*mg;
    const double u44 = k_f*u43;
    const double u45 = k_t*u43;
    const double u46 = u38*(k_f*k_t - u44 - u45);
    const double u47 = u11*u46;
    const double u48 = u24*u39 + u40 - u42 + u47;
    const double u49 = u14*u39;
    const double u50 = u17*u41;
    const double u51 = u17*u46;
    const double u52 = u25*u39 + u49 - u50 + u51;
    const double u53 = (1.0/J_A);
    const double u54 = u53*u6;
    const double u55 = 6.0*u54;
    const double u56 = J_A*u5;
    const double u57 = u22*u56;
    const double u58 = u11*u57 + u49 - 3.0*u50 + 3.0*u51;
    const double u59 = D*tau_c*u56 - u17*u57 + u40 - 3.0*u42 + 3.0*u47;
    const double u60 = 2.0*u53*u6*(u11*u59 + u17*u58) - u55*(u11*u48 + u17*u52);
    const double u61 = 2.0*u53*u6*(u11*u58 - u17*u59) - u55*(u11*u52 - u17*u48);
    const double u62 = (1.0/((u60*u60) + (u61*u61)));
    const double u63 = u61*u62;
    const double u64 = u35*(u23*u34 + u32*u33);
    const double u65 = k_f*u64 + k_t*u64 - u44 - u45;
    const double u66 = u60*u62;
    const double u67 = u38*u54;
    const double r_re_gamma = u1*(u16*u19*u9 - u18*u21);
    const double r_im_gamma = omega_c + u1*(u16*u21 + u18*u19*u9);
    const double r_re_delta = u67*(u37*u63 + u65*u66);
    const double r_im_delta = u67*(u37*u66 - u63*u65);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return DELAYS_2_3_3_OK;
}

delays_2_3_3_status delays_2_3_3_scaled_rhs(
    const delays_2_3_3_params *p,
    double x_0,
    double x_2,
    double x_3,
    double v_3,
    double tau,
    double *x_ddot)
{
    delays_2_3_3_status status;
    if (p == NULL || x_ddot == NULL) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(x_3)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(v_3)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_2_3_3_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_check_parameters(p);
    if (status != DELAYS_2_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* output terms: 5 intermediate terms */
    const double u0 = k_f + k_t;
    const double u1 = (1.0/u0);
    const double u2 = k_f*k_t;
    const double u3 = l*mg*sin(x_0);
    const double u4 = alpha*tanh(J_A*u1*(D*u0*v_3 + F*tau*u2*x_2 + P*tau*u0*x_3)/(alpha*tau));
    const double r_x_ddot = -(tau*tau)*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return DELAYS_2_3_3_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return DELAYS_2_3_3_OK;
}
