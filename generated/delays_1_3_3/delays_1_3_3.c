/* generated from templates/model/MODEL.c.jinja — do not edit */
/**
 * @file delays_1_3_3.c
 * @brief Closed forms of the balance model "delays_1_3_3", printed from SymPy after CSE.
 */
#include "delays_1_3_3.h"

#include <math.h>
#include <stddef.h>

delays_1_3_3_status delays_1_3_3_check_parameters(const delays_1_3_3_params *p)
{
    if (p == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    return DELAYS_1_3_3_OK;
}

const char *delays_1_3_3_status_message(delays_1_3_3_status status)
{
    switch (status) {
    case DELAYS_1_3_3_OK:
        return "success; every output is finite";
    case DELAYS_1_3_3_INVALID_ARGUMENT:
        return "a NULL pointer, or a scalar argument outside its domain";
    case DELAYS_1_3_3_INVALID_PARAMETER:
        return "the physical parameters have no meaning (delays_1_3_3_check_parameters)";
    case DELAYS_1_3_3_NONFINITE:
        return "the result overflowed or is undefined (division by zero) at this point";
    case DELAYS_1_3_3_NO_SOLUTION:
        return "the requested quantity does not exist here (e.g. (36) below tau_c)";
    case DELAYS_1_3_3_NO_CROSSING:
        return "no loss of stability for 0 < tau <= tau_max";
    case DELAYS_1_3_3_BUFFER_TOO_SMALL:
        return "more crossings than the buffer holds (count says how many)";
    case DELAYS_1_3_3_LIMIT_REACHED:
        return "more than DELAYS_1_3_3_MAX_CROSSINGS crossings below tau_max";
    }
    return "unknown status";
}

delays_1_3_3_status delays_1_3_3_derived_parameters(
    const delays_1_3_3_params *p,
    delays_1_3_3_derived *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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
        return DELAYS_1_3_3_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->F_r = r_F_r;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_frequency_coefficients(
    const delays_1_3_3_params *p,
    double coefficients[13])
{
    delays_1_3_3_status status;
    if (p == NULL || coefficients == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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

    /* output terms: 20 intermediate terms */
    const double u0 = (D*D);
    const double u1 = 3.0*u0;
    const double u2 = (F_r*F_r);
    const double u3 = (D*D*D*D);
    const double u4 = (P*P);
    const double u5 = 3.0*u4;
    const double u6 = (c_ab*c_ab);
    const double u7 = 12.0*c_ab;
    const double u8 = (c_ab*c_ab*c_ab);
    const double u9 = 4.0*u2;
    const double u10 = u0*u2;
    const double u11 = 18.0*u6;
    const double u12 = (P*P*P*P);
    const double u13 = (c_ab*c_ab*c_ab*c_ab);
    const double u14 = (F_r*F_r*F_r)*P;
    const double u15 = 2.0*u14;
    const double u16 = u2*u4;
    const double u17 = 12.0*u8;
    const double u18 = 2.0*c_ab;
    const double u19 = (F_r*F_r*F_r*F_r);
    const double r_c_0 = 1.0;
    const double r_c_1 = 0.0;
    const double r_c_2 = 6.0*c_ab - u1;
    const double r_c_3 = 0.0;
    const double r_c_4 = -u0*u7 - u2 + 3.0*u3 - u5 + 15.0*u6;
    const double r_c_5 = 0.0;
    const double r_c_6 = -(D*D*D*D*D*D) + 6.0*c_ab*u3 - c_ab*u9 - u0*u11 + 6.0*u0*u4 - u10 - u4*u7 + 20.0*u8;
    const double r_c_7 = 0.0;
    const double r_c_8 = 12.0*c_ab*u0*u4 - u0*u17 - u10*u18 - u11*u4 + 3.0*u12 + 15.0*u13 - u15 - u16 + 2.0*u2*u3 - 6.0*u2*u6 - u3*u5 + 3.0*u3*u6;
    const double r_c_9 = 0.0;
    const double r_c_10 = 6.0*(c_ab*c_ab*c_ab*c_ab*c_ab) + 6.0*c_ab*u12 - 4.0*c_ab*u14 - u0*u19 + 4.0*u0*u2*u4 + 6.0*u0*u4*u6 - u1*u12 - u1*u13 - u10*u6 - u16*u18 - u17*u4 - u8*u9;
    const double r_c_11 = 0.0;
    const double r_c_12 = -(P*P*P*P*P*P) + (c_ab*c_ab*c_ab*c_ab*c_ab*c_ab) + 2.0*u12*u2 + 3.0*u12*u6 - u13*u2 - u13*u5 - u15*u6 - u16*u6 - u19*u4;
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4) && isfinite(r_c_5) && isfinite(r_c_6) && isfinite(r_c_7) && isfinite(r_c_8) && isfinite(r_c_9) && isfinite(r_c_10) && isfinite(r_c_11) && isfinite(r_c_12))) {
        return DELAYS_1_3_3_NONFINITE;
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
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_elimination_coefficients(
    const delays_1_3_3_params *p,
    double omega,
    double coefficients[6])
{
    delays_1_3_3_status status;
    if (p == NULL || coefficients == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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

    /* output terms: 6 intermediate terms */
    const double u0 = (P*P);
    const double u1 = (omega*omega);
    const double u2 = (D*D)*u1;
    const double u3 = 16.0*u0 + 16.0*u2;
    const double u4 = P*c_ab;
    const double u5 = P*u1;
    const double r_e_0 = -u3;
    const double r_e_1 = 0.0;
    const double r_e_2 = -8.0*F_r*P + u3;
    const double r_e_3 = 4.0*u4 + 4.0*u5;
    const double r_e_4 = -(F_r*F_r) + 4.0*F_r*P - 3.0*u0 - 3.0*u2;
    const double r_e_5 = F_r*c_ab + F_r*u1 - u4 - u5;
    if (!(isfinite(r_e_0) && isfinite(r_e_1) && isfinite(r_e_2) && isfinite(r_e_3) && isfinite(r_e_4) && isfinite(r_e_5))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    coefficients[2] = r_e_2;
    coefficients[3] = r_e_3;
    coefficients[4] = r_e_4;
    coefficients[5] = r_e_5;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_characteristic_function(
    const delays_1_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    delays_1_3_3_characteristic *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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

    /* output terms: 35 intermediate terms */
    const double u0 = (lambda_re*lambda_re);
    const double u1 = (lambda_im*lambda_im);
    const double u2 = (1.0/J_A);
    const double u3 = lambda_re*tau;
    const double u4 = exp(-3.0*u3);
    const double u5 = lambda_im*tau;
    const double u6 = 3.0*u5;
    const double u7 = cos(u6);
    const double u8 = u4*u7;
    const double u9 = P*u8;
    const double u10 = (1.0/(k_f + k_t));
    const double u11 = cos(u5);
    const double u12 = exp(-u3);
    const double u13 = F*k_f*k_t*u10;
    const double u14 = u12*u13;
    const double u15 = u11*u14;
    const double u16 = sin(u6);
    const double u17 = lambda_im*u4;
    const double u18 = u16*u17;
    const double u19 = lambda_re*u8 + u18;
    const double u20 = D*u19;
    const double u21 = 2.0*lambda_re;
    const double u22 = u16*u4;
    const double u23 = P*u22;
    const double u24 = sin(u5);
    const double u25 = u14*u24;
    const double u26 = u17*u7;
    const double u27 = -lambda_re*u22 + u26;
    const double u28 = D*u27;
    const double u29 = 3.0*tau;
    const double u30 = 3.0*P;
    const double u31 = lambda_im*u12;
    const double u32 = lambda_re*u12;
    const double u33 = u0 - u1;
    const double u34 = 3.0*D;
    const double r_value_re = -(k_t*k_t)*u10*u2 + u0 - u1 + u15 - u2*(-k_t + l*mg) + u20 + u9;
    const double r_value_im = lambda_im*u21 - u23 - u25 + u28;
    const double r_d_lambda_re = D*u4*u7 + 2.0*lambda_re - tau*u15 - u20*u29 - u29*u9;
    const double r_d_lambda_im = -D*u22 + 2.0*lambda_im + tau*u25 + u23*u29 - u28*u29;
    const double r_d_tau_re = -u13*(u11*u32 + u24*u31) - u19*u30 - u34*(u18*u21 + u33*u8);
    const double r_d_tau_im = -u13*(u11*u31 - u24*u32) - u27*u30 - u34*(u21*u26 - u22*u33);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_characteristic_on_axis(
    const delays_1_3_3_params *p,
    double omega,
    double tau,
    delays_1_3_3_on_axis *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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

    /* output terms: 15 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = 3.0*u1;
    const double u3 = cos(u2);
    const double u4 = P*u3;
    const double u5 = sin(u2);
    const double u6 = D*u5;
    const double u7 = (1.0/J_A);
    const double u8 = (1.0/(k_f + k_t));
    const double u9 = F*k_f*k_t*u8;
    const double u10 = u9*cos(u1);
    const double u11 = P*u5;
    const double u12 = u9*sin(u1);
    const double u13 = 3.0*tau;
    const double u14 = 3.0*omega;
    const double r_value_re = -(k_t*k_t)*u7*u8 + omega*u6 - u0 + u10 + u4 - u7*(-k_t + l*mg);
    const double r_value_im = D*omega*u3 - u11 - u12;
    const double r_d_omega_re = 3.0*D*omega*tau*u3 + D*u5 - 2.0*omega - tau*u12 - u11*u13;
    const double r_d_omega_im = D*u3 - tau*u10 - u13*u4 - u2*u6;
    const double r_d_tau_re = 3.0*D*u0*u3 - omega*u12 - u11*u14;
    const double r_d_tau_im = -omega*u10 - 3.0*u0*u6 - u14*u4;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_root_sensitivity(
    const delays_1_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    delays_1_3_3_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 22 intermediate terms */
    const double u0 = 3.0*D;
    const double u1 = 2.0*tau;
    const double u2 = lambda_im*u1;
    const double u3 = F*k_f*k_t*exp(lambda_re*u1)/(k_f + k_t);
    const double u4 = u3*sin(u2);
    const double u5 = -lambda_im*u0 - u4;
    const double u6 = 3.0*tau;
    const double u7 = lambda_im*u6;
    const double u8 = lambda_re*u6;
    const double u9 = 2.0*exp(u8);
    const double u10 = u9*cos(u7);
    const double u11 = u9*sin(u7);
    const double u12 = D*u7 - lambda_im*u10 - lambda_re*u11 + tau*u4;
    const double u13 = 3.0*P;
    const double u14 = u3*cos(u2);
    const double u15 = D*u8 - D + lambda_im*u11 - lambda_re*u10 + tau*u13 + tau*u14;
    const double u16 = (1.0/((u12*u12) + (u15*u15)));
    const double u17 = lambda_re*u16;
    const double u18 = lambda_im*u16;
    const double u19 = -u12*u17 + u15*u18;
    const double u20 = -lambda_re*u0 - u13 - u14;
    const double u21 = u12*u18 + u15*u17;
    const double r_re_dlambda_dtau = -u19*u5 + u20*u21;
    const double r_im_dlambda_dtau = u19*u20 + u21*u5;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_zero_delay_polynomial(
    const delays_1_3_3_params *p,
    delays_1_3_3_quadratic *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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
        return DELAYS_1_3_3_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_static_boundary(const delays_1_3_3_params *p, double *P_static)
{
    delays_1_3_3_status status;
    if (p == NULL || P_static == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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
        return DELAYS_1_3_3_NONFINITE;
    }
    *P_static = r_P_static;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_d_subdivision(
    const delays_1_3_3_params *p,
    double omega,
    double tau,
    delays_1_3_3_pd_point *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 11 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = 3.0*u1;
    const double u3 = cos(u2);
    const double u4 = 2.0*u1;
    const double u5 = (1.0/(k_f + k_t));
    const double u6 = F*k_f*k_t*u5;
    const double u7 = (1.0/J_A);
    const double u8 = u7*(-k_t + l*mg);
    const double u9 = (k_t*k_t)*u5*u7;
    const double u10 = sin(u2);
    const double r_P_boundary = u0*u3 + u3*u8 + u3*u9 - u6*cos(u4);
    const double r_D_boundary = (u0*u10 + u10*u8 + u10*u9 - u6*sin(u4))/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_hopf_coefficients(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_hopf *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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

    /* output terms: 241 intermediate terms */
    const double u0 = (k_t*k_t);
    const double u1 = (tau_c*tau_c);
    const double u2 = omega_c*tau_c;
    const double u3 = sin(u2);
    const double u4 = (k_f*k_f);
    const double u5 = J_A*tau_c;
    const double u6 = u4*u5;
    const double u7 = u0*u5;
    const double u8 = J_A*k_f;
    const double u9 = 2.0*k_t;
    const double u10 = tau_c*u9;
    const double u11 = u10*u8;
    const double u12 = u11*u3 + u3*u6 + u3*u7;
    const double u13 = cos(u2);
    const double u14 = u11*u13 + u13*u6 + u13*u7;
    const double u15 = (1.0/((u12*u12) + (u14*u14)));
    const double u16 = 3.0*u2;
    const double u17 = sin(u16);
    const double u18 = u11*u17 + u17*u6 + u17*u7;
    const double u19 = cos(u16);
    const double u20 = u19*u4;
    const double u21 = u11*u19 + u19*u7 + u20*u5;
    const double u22 = (1.0/((u18*u18) + (u21*u21)));
    const double u23 = u21*u22;
    const double u24 = u1*u23;
    const double u25 = D*omega_c;
    const double u26 = k_t*u25;
    const double u27 = 4.0*u26;
    const double u28 = u1*u4;
    const double u29 = J_A*u22;
    const double u30 = u21*u29;
    const double u31 = D*u30;
    const double u32 = 2.0*omega_c;
    const double u33 = u0*u1;
    const double u34 = (k_t*k_t*k_t*k_t);
    const double u35 = (tau_c*tau_c*tau_c);
    const double u36 = u34*u35;
    const double u37 = F*k_f;
    const double u38 = u36*u37;
    const double u39 = (k_f*k_f*k_f*k_f);
    const double u40 = (J_A*J_A);
    const double u41 = u1*u40;
    const double u42 = u39*u41;
    const double u43 = u34*u41;
    const double u44 = (k_t*k_t*k_t);
    const double u45 = 4.0*u41;
    const double u46 = k_f*u45;
    const double u47 = u44*u46;
    const double u48 = (k_f*k_f*k_f);
    const double u49 = k_t*u45;
    const double u50 = u48*u49;
    const double u51 = 6.0*u41;
    const double u52 = u0*u4;
    const double u53 = u51*u52;
    const double u54 = u3*u42 + u3*u43 + u3*u47 + u3*u50 + u3*u53;
    const double u55 = u13*u42 + u13*u43 + u13*u47 + u13*u50 + u13*u53;
    const double u56 = u40/((u54*u54) + (u55*u55));
    const double u57 = u54*u56;
    const double u58 = u35*u39;
    const double u59 = k_t*u58;
    const double u60 = F*u57;
    const double u61 = u4*u44;
    const double u62 = 3.0*u35;
    const double u63 = u60*u62;
    const double u64 = u0*u48;
    const double u65 = u17*u42 + u17*u43 + u17*u47 + u17*u50 + u17*u53;
    const double u66 = u19*u39;
    const double u67 = u19*u44;
    const double u68 = u19*u48;
    const double u69 = u0*u20;
    const double u70 = u19*u43 + u41*u66 + u46*u67 + u49*u68 + u51*u69;
    const double u71 = (1.0/((u65*u65) + (u70*u70)));
    const double u72 = u40*u71;
    const double u73 = P*u72;
    const double u74 = u65*u73;
    const double u75 = k_f*u35*u44;
    const double u76 = 4.0*u74;
    const double u77 = k_t*u35;
    const double u78 = u48*u77;
    const double u79 = u35*u52;
    const double u80 = 6.0*u79;
    const double u81 = 4.0*D*k_f*omega_c*u35*u40*u44*u70*u71 + 4.0*D*k_t*omega_c*u35*u40*u48*u70*u71 + 6.0*D*omega_c*u0*u35*u4*u40*u70*u71 + D*omega_c*u34*u35*u40*u70*u71 + D*omega_c*u35*u39*u40*u70*u71 + 3.0*F*J_A*k_f*u0*u1*u12*u15 + 3.0*F*J_A*k_t*u1*u12*u15*u4 + 6.0*J_A*P*k_f*k_t*u1*u18*u22 + 3.0*J_A*P*u0*u1*u18*u22 + 3.0*J_A*P*u1*u18*u22*u4 - u24*u27*u8 - u28*u31*u32 - u31*u32*u33 - u36*u74 - u38*u57 - u58*u74 - u59*u60 - u61*u63 - u63*u64 - u74*u80 - u75*u76 - u76*u78;
    const double u82 = F*u14*u15;
    const double u83 = u35*u8;
    const double u84 = J_A*k_t;
    const double u85 = u35*u84;
    const double u86 = 6.0*u8;
    const double u87 = P*u86;
    const double u88 = 3.0*P;
    const double u89 = u30*u35*u88;
    const double u90 = u18*u22;
    const double u91 = u25*u77*u86;
    const double u92 = D*u18*u29;
    const double u93 = omega_c*u62;
    const double u94 = u92*u93;
    const double u95 = 2.0*D*J_A*k_f*k_t*u1*u21*u22 + D*J_A*u0*u1*u21*u22 + D*J_A*u1*u21*u22*u4 - u0*u82*u83 - u0*u89 - u0*u94 - u23*u77*u87 - u4*u82*u85 - u4*u89 - u4*u94 - u90*u91;
    const double u96 = u28*u92;
    const double u97 = u33*u92;
    const double u98 = u1*u8*u90;
    const double u99 = u31*u93;
    const double u100 = -D*u9*u98 + F*J_A*k_f*u0*u12*u15*u35 + F*J_A*k_t*u12*u15*u35*u4 + 6.0*J_A*P*k_f*k_t*u18*u22*u35 + 3.0*J_A*P*u0*u18*u22*u35 + 3.0*J_A*P*u18*u22*u35*u4 + 2.0*omega_c*tau_c - u0*u99 - u23*u91 - u4*u99 - u96 - u97;
    const double u101 = (1.0/((u100*u100) + (u95*u95)));
    const double u102 = u100*u101;
    const double u103 = (1.0/(u8 + u84));
    const double u104 = k_f*u103;
    const double u105 = l*mg;
    const double u106 = 3.0*u82;
    const double u107 = u30*u88;
    const double u108 = u55*u56;
    const double u109 = F*u108;
    const double u110 = u109*u62;
    const double u111 = u70*u73;
    const double u112 = u25*u65*u72;
    const double u113 = 4.0*u111;
    const double u114 = 4.0*u112;
    const double u115 = -k_t*u24*u87 + 2.0*tau_c*u104*u105 + u10*u103*u105 - u10*u104 - u106*u28*u84 - u106*u33*u8 - u107*u28 - u107*u33 + u108*u38 + u109*u59 + u110*u61 + u110*u64 + u111*u36 + u111*u58 + u111*u80 + u112*u36 + u112*u58 + u112*u80 + u113*u75 + u113*u78 + u114*u75 + u114*u78 - u27*u98 - u32*u96 - u32*u97;
    const double u116 = u101*u95;
    const double u117 = (F*F);
    const double u118 = (J_A*J_A*J_A);
    const double u119 = (tau_c*tau_c*tau_c*tau_c*tau_c);
    const double u120 = (alpha*alpha);
    const double u121 = J_A*u120;
    const double u122 = 6.0*u121;
    const double u123 = u122*u58;
    const double u124 = u122*u36;
    const double u125 = 24.0*u44;
    const double u126 = u120*u83;
    const double u127 = u125*u126;
    const double u128 = 24.0*u48;
    const double u129 = u120*u85;
    const double u130 = u128*u129;
    const double u131 = 36.0*u121;
    const double u132 = u131*u79;
    const double u133 = (1.0/(u123 + u124 + u127 + u130 + u132));
    const double u134 = u118*u119;
    const double u135 = 6.0*u134;
    const double u136 = u135*u34;
    const double u137 = u117*u4;
    const double u138 = u136*u137;
    const double u139 = u13*u133;
    const double u140 = u139*u25;
    const double u141 = 12.0*u134;
    const double u142 = u117*u48;
    const double u143 = u141*u142*u44;
    const double u144 = u135*u39;
    const double u145 = u0*u117;
    const double u146 = u144*u145;
    const double u147 = (P*P);
    const double u148 = u147*u37;
    const double u149 = u148*u34;
    const double u150 = u123*u3 + u124*u3 + u127*u3 + u130*u3 + u132*u3;
    const double u151 = u123*u13 + u124*u13 + u127*u13 + u13*u130 + u13*u132;
    const double u152 = (1.0/((u150*u150) + (u151*u151)));
    const double u153 = u150*u152;
    const double u154 = u141*u153;
    const double u155 = F*u147;
    const double u156 = k_t*u155;
    const double u157 = u156*u39;
    const double u158 = u136*u48;
    const double u159 = (F*F*F);
    const double u160 = u153*u159;
    const double u161 = u144*u44;
    const double u162 = u134*u155;
    const double u163 = u162*u61;
    const double u164 = 36.0*u153;
    const double u165 = u162*u64;
    const double u166 = (D*D);
    const double u167 = (omega_c*omega_c);
    const double u168 = u166*u167;
    const double u169 = u168*u37;
    const double u170 = u169*u34;
    const double u171 = F*u168;
    const double u172 = k_t*u171;
    const double u173 = u172*u39;
    const double u174 = u134*u171;
    const double u175 = u164*u174;
    const double u176 = (P*P*P);
    const double u177 = u123*u17 + u124*u17 + u127*u17 + u130*u17 + u132*u17;
    const double u178 = u122*u35*u66 + u124*u19 + 24.0*u126*u67 + 24.0*u129*u68 + u131*u35*u69;
    const double u179 = (1.0/((u177*u177) + (u178*u178)));
    const double u180 = u135*u179;
    const double u181 = u176*u180;
    const double u182 = u177*u39;
    const double u183 = u181*u34;
    const double u184 = k_f*u125;
    const double u185 = u134*u179;
    const double u186 = u176*u185;
    const double u187 = u177*u186;
    const double u188 = k_t*u128;
    const double u189 = u136*u148;
    const double u190 = 5.0*u2;
    const double u191 = sin(u190);
    const double u192 = u123*u191 + u124*u191 + u127*u191 + u130*u191 + u132*u191;
    const double u193 = cos(u190);
    const double u194 = u123*u193 + u124*u193 + u127*u193 + u130*u193 + u132*u193;
    const double u195 = (1.0/((u192*u192) + (u194*u194)));
    const double u196 = u192*u195;
    const double u197 = u144*u156;
    const double u198 = (D*D*D);
    const double u199 = (omega_c*omega_c*omega_c);
    const double u200 = 36.0*u52;
    const double u201 = u180*u182;
    const double u202 = P*u168;
    const double u203 = u177*u34;
    const double u204 = u180*u203;
    const double u205 = 18.0*u196;
    const double u206 = P*u137;
    const double u207 = 12.0*u185;
    const double u208 = u125*u142;
    const double u209 = u177*u185;
    const double u210 = u208*u209;
    const double u211 = u145*u207;
    const double u212 = u182*u211;
    const double u213 = u202*u209;
    const double u214 = 12.0*D*F*P*k_f*omega_c*u118*u119*u194*u195*u34 + 12.0*D*F*P*k_t*omega_c*u118*u119*u194*u195*u39 + 36.0*D*F*P*omega_c*u0*u118*u119*u194*u195*u48 + 36.0*D*F*P*omega_c*u118*u119*u194*u195*u4*u44 + 24.0*D*k_f*omega_c*u118*u119*u147*u178*u179*u44 + 24.0*D*k_t*omega_c*u118*u119*u147*u178*u179*u48 + 12.0*D*omega_c*u0*u117*u118*u119*u178*u179*u39 + 36.0*D*omega_c*u0*u118*u119*u147*u178*u179*u4 + 12.0*D*omega_c*u117*u118*u119*u178*u179*u34*u4 + 24.0*D*omega_c*u117*u118*u119*u178*u179*u44*u48 + 6.0*D*omega_c*u118*u119*u147*u178*u179*u34 + 6.0*D*omega_c*u118*u119*u147*u178*u179*u39 + 6.0*F*k_f*u118*u119*u166*u167*u192*u195*u34 + 6.0*F*k_t*u118*u119*u166*u167*u192*u195*u39 + 18.0*F*u0*u118*u119*u166*u167*u192*u195*u48 + 18.0*F*u118*u119*u166*u167*u192*u195*u4*u44 + 6.0*P*u0*u117*u118*u119*u133*u3*u39 + 6.0*P*u117*u118*u119*u133*u3*u34*u4 + 12.0*P*u117*u118*u119*u133*u3*u44*u48 - P*u210 - P*u212 + 24.0*k_f*u118*u119*u178*u179*u198*u199*u44 + 24.0*k_t*u118*u119*u178*u179*u198*u199*u48 + 36.0*u0*u118*u119*u178*u179*u198*u199*u4 + 6.0*u118*u119*u178*u179*u198*u199*u34 + 6.0*u118*u119*u178*u179*u198*u199*u39 - u138*u140 - u140*u143 - u140*u146 - u149*u154 - u154*u157 - u154*u170 - u154*u173 - u158*u160 - u160*u161 - u163*u164 - u163*u205 - u164*u165 - u165*u205 - u175*u61 - u175*u64 - u177*u183 - u181*u182 - u184*u187 - u184*u213 - u187*u188 - u187*u200 - u188*u213 - u189*u196 - u196*u197 - u200*u213 - u201*u202 - u202*u204 - u203*u206*u207;
    const double u215 = 3.0*u1*u105/(6.0*u84 + u86);
    const double u216 = P*u139;
    const double u217 = u133*u25*u3;
    const double u218 = u151*u152;
    const double u219 = u141*u218;
    const double u220 = u159*u218;
    const double u221 = 36.0*u218;
    const double u222 = u174*u221;
    const double u223 = u178*u39;
    const double u224 = u178*u186;
    const double u225 = u147*u25;
    const double u226 = u194*u195;
    const double u227 = P*u141*u196;
    const double u228 = u198*u199;
    const double u229 = u209*u225;
    const double u230 = P*u223;
    const double u231 = u168*u180;
    const double u232 = P*u178*u34;
    const double u233 = u209*u228;
    const double u234 = 18.0*u226;
    const double u235 = u137*u207;
    const double u236 = P*u178*u185;
    const double u237 = 36.0*F*P*u134*u196*u25;
    const double u238 = u168*u236;
    const double u239 = u174*u234;
    const double u240 = F*u227*u26*u39 - k_f*u215 - k_t*u215 + u136*u139*u206 - u136*u169*u226 + u138*u217 + u143*u216 + u143*u217 - u144*u172*u226 + u146*u216 + u146*u217 + u149*u219 + u157*u219 + u158*u220 + u161*u220 + u163*u221 + u163*u234 + u165*u221 + u165*u234 + u170*u219 + u173*u219 + u178*u183 + u180*u203*u228 + u181*u223 + u184*u209*u228 + u184*u224 + u184*u229 + u184*u238 + u188*u224 + u188*u229 + u188*u233 + u188*u238 + u189*u226 + u197*u226 + u200*u224 + u200*u229 + u200*u233 + u200*u238 + u201*u225 + u201*u228 + u203*u235*u25 + u204*u225 + u208*u236 + u210*u25 + u211*u230 + u212*u25 + u222*u61 + u222*u64 + u227*u25*u34*u37 + u230*u231 + u231*u232 + u232*u235 + u237*u61 + u237*u64 - u239*u61 - u239*u64;
    const double r_re_gamma = u102*u81 + u115*u116;
    const double r_im_gamma = -u102*u115 + u116*u81;
    const double r_re_delta = u102*u214 + u116*u240;
    const double r_im_delta = -u102*u240 + u116*u214;
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_hopf_coefficients_direct(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_hopf_direct *out)
{
    delays_1_3_3_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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

    /* output terms: 67 intermediate terms */
    const double u0 = 3.0*P;
    const double u1 = omega_c*tau_c;
    const double u2 = 2.0*u1;
    const double u3 = cos(u2);
    const double u4 = k_f + k_t;
    const double u5 = (1.0/u4);
    const double u6 = F*k_f*k_t;
    const double u7 = u5*u6;
    const double u8 = u3*u7;
    const double u9 = -u0 - u8;
    const double u10 = 3.0*u1;
    const double u11 = cos(u10);
    const double u12 = 2.0*omega_c;
    const double u13 = sin(u2);
    const double u14 = u13*u7;
    const double u15 = D*u10 + tau_c*u14 - u11*u12;
    const double u16 = sin(u10);
    const double u17 = -D + tau_c*u0 + tau_c*u8 + u12*u16;
    const double u18 = (1.0/((u15*u15) + (u17*u17)));
    const double u19 = D*omega_c;
    const double u20 = u18*(-u14 - 3.0*u19);
    const double u21 = cos(u1);
    const double u22 = P*u4;
    const double u23 = u19*u4;
    const double u24 = u13*u23 + u22*u3 + u6;
    const double u25 = (u24*u24);
    const double u26 = -u13*u22 + u23*u3;
    const double u27 = 2.0*u26;
    const double u28 = -u26;
    const double u29 = u25 - (u26*u26);
    const double u30 = u25*u27 + u28*u29;
    const double u31 = sin(u1);
    const double u32 = -u24*u27*u28 + u24*u29;
    const double u33 = 2.0*(J_A*J_A*J_A)/((alpha*alpha)*(u4*u4*u4));
    const double u34 = u33*(u21*u30 - u31*u32);
    const double u35 = k_f*u34 + k_t*u34;
    const double u36 = (tau_c*tau_c);
    const double u37 = J_A*u36;
    const double u38 = u37*u6;
    const double u39 = u3*u38;
    const double u40 = (omega_c*omega_c)*u37*u4;
    const double u41 = u11*u40;
    const double u42 = l*mg;
    const double u43 = k_f*u42;
    const double u44 = k_t*u42;
    const double u45 = u36*(k_f*k_t - u43 - u44);
    const double u46 = u11*u45;
    const double u47 = u22*u37 + u39 - u41 + u46;
    const double u48 = u13*u38;
    const double u49 = u16*u40;
    const double u50 = u16*u45;
    const double u51 = u23*u37 + u48 - u49 + u50;
    const double u52 = (1.0/J_A);
    const double u53 = u5*u52;
    const double u54 = 6.0*u53;
    const double u55 = J_A*u4;
    const double u56 = u2*u55;
    const double u57 = u11*u56 + 2.0*u48 - 3.0*u49 + 3.0*u50;
    const double u58 = D*tau_c*u55 - u16*u56 + 2.0*u39 - 3.0*u41 + 3.0*u46;
    const double u59 = 2.0*u5*u52*(u11*u58 + u16*u57) - u54*(u11*u47 + u16*u51);
    const double u60 = 2.0*u5*u52*(u11*u57 - u16*u58) - u54*(u11*u51 - u16*u47);
    const double u61 = (1.0/((u59*u59) + (u60*u60)));
    const double u62 = u60*u61;
    const double u63 = u33*(u21*u32 + u30*u31);
    const double u64 = k_f*u63 + k_t*u63 - u43 - u44;
    const double u65 = u59*u61;
    const double u66 = u36*u53;
    const double r_re_gamma = u1*(u15*u18*u9 - u17*u20);
    const double r_im_gamma = omega_c + u1*(u15*u20 + u17*u18*u9);
    const double r_re_delta = u66*(u35*u62 + u64*u65);
    const double r_im_delta = u66*(u35*u65 - u62*u64);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_scaled_rhs(
    const delays_1_3_3_params *p,
    double x_0,
    double x_1,
    double x_3,
    double v_3,
    double tau,
    double *x_ddot)
{
    delays_1_3_3_status status;
    if (p == NULL || x_ddot == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(x_3)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!isfinite(v_3)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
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
    const double u4 = alpha*tanh(J_A*u1*(D*u0*v_3 + F*tau*u2*x_1 + P*tau*u0*x_3)/(alpha*tau));
    const double r_x_ddot = -(tau*tau)*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return DELAYS_1_3_3_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return DELAYS_1_3_3_OK;
}
