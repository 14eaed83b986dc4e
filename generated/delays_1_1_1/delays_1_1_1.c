/* generated from templates/model/MODEL.c.jinja — do not edit */
/**
 * @file delays_1_1_1.c
 * @brief Closed forms of the balance model "delays_1_1_1", printed from SymPy after CSE.
 */
#include "delays_1_1_1.h"

#include <math.h>
#include <stddef.h>

delays_1_1_1_status delays_1_1_1_check_parameters(const delays_1_1_1_params *p)
{
    if (p == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return DELAYS_1_1_1_INVALID_PARAMETER;
    }
    return DELAYS_1_1_1_OK;
}

const char *delays_1_1_1_status_message(delays_1_1_1_status status)
{
    switch (status) {
    case DELAYS_1_1_1_OK:
        return "success; every output is finite";
    case DELAYS_1_1_1_INVALID_ARGUMENT:
        return "a NULL pointer, or a scalar argument outside its domain";
    case DELAYS_1_1_1_INVALID_PARAMETER:
        return "the physical parameters have no meaning (delays_1_1_1_check_parameters)";
    case DELAYS_1_1_1_NONFINITE:
        return "the result overflowed or is undefined (division by zero) at this point";
    case DELAYS_1_1_1_NO_SOLUTION:
        return "the requested quantity does not exist here (e.g. (36) below tau_c)";
    case DELAYS_1_1_1_NO_CROSSING:
        return "no loss of stability for 0 < tau <= tau_max";
    case DELAYS_1_1_1_BUFFER_TOO_SMALL:
        return "more crossings than the buffer holds (count says how many)";
    case DELAYS_1_1_1_LIMIT_REACHED:
        return "more than DELAYS_1_1_1_MAX_CROSSINGS crossings below tau_max";
    }
    return "unknown status";
}

delays_1_1_1_status delays_1_1_1_derived_parameters(
    const delays_1_1_1_params *p,
    delays_1_1_1_derived *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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
        return DELAYS_1_1_1_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->F_r = r_F_r;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_frequency_coefficients(
    const delays_1_1_1_params *p,
    double coefficients[5])
{
    delays_1_1_1_status status;
    if (p == NULL || coefficients == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 0 intermediate terms */
    const double r_c_0 = 1.0;
    const double r_c_1 = 0.0;
    const double r_c_2 = -(D*D) + 2.0*c_ab;
    const double r_c_3 = 0.0;
    const double r_c_4 = -(F_r*F_r) - 2.0*F_r*P - (P*P) + (c_ab*c_ab);
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    coefficients[0] = r_c_0;
    coefficients[1] = r_c_1;
    coefficients[2] = r_c_2;
    coefficients[3] = r_c_3;
    coefficients[4] = r_c_4;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_elimination_coefficients(
    const delays_1_1_1_params *p,
    double omega,
    double coefficients[2])
{
    delays_1_1_1_status status;
    if (p == NULL || coefficients == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 1 intermediate terms */
    const double u0 = (omega*omega);
    const double r_e_0 = -(D*D)*u0 - (F_r*F_r) - 2.0*F_r*P - (P*P);
    const double r_e_1 = F_r*c_ab + F_r*u0 + P*c_ab + P*u0;
    if (!(isfinite(r_e_0) && isfinite(r_e_1))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_characteristic_function(
    const delays_1_1_1_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    delays_1_1_1_characteristic *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 24 intermediate terms */
    const double u0 = (lambda_re*lambda_re);
    const double u1 = (lambda_im*lambda_im);
    const double u2 = exp(-lambda_re*tau);
    const double u3 = lambda_im*tau;
    const double u4 = cos(u3);
    const double u5 = u2*u4;
    const double u6 = P*u5;
    const double u7 = (1.0/J_A);
    const double u8 = (1.0/(k_f + k_t));
    const double u9 = F*k_f*k_t*u8;
    const double u10 = u5*u9;
    const double u11 = sin(u3);
    const double u12 = lambda_im*u2;
    const double u13 = u11*u12;
    const double u14 = lambda_re*u5 + u13;
    const double u15 = D*u14;
    const double u16 = 2.0*lambda_re;
    const double u17 = u11*u2;
    const double u18 = P*u17;
    const double u19 = u17*u9;
    const double u20 = u12*u4;
    const double u21 = -lambda_re*u17 + u20;
    const double u22 = D*u21;
    const double u23 = u0 - u1;
    const double r_value_re = -(k_t*k_t)*u7*u8 + u0 - u1 + u10 + u15 + u6 - u7*(-k_t + l*mg);
    const double r_value_im = lambda_im*u16 - u18 - u19 + u22;
    const double r_d_lambda_re = D*u2*u4 + 2.0*lambda_re - tau*u10 - tau*u15 - tau*u6;
    const double r_d_lambda_im = -D*u17 + 2.0*lambda_im + tau*u18 + tau*u19 - tau*u22;
    const double r_d_tau_re = -D*(u13*u16 + u23*u5) - P*u14 - u14*u9;
    const double r_d_tau_im = -D*(u16*u20 - u17*u23) - P*u21 - u21*u9;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_characteristic_on_axis(
    const delays_1_1_1_params *p,
    double omega,
    double tau,
    delays_1_1_1_on_axis *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 12 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = cos(u1);
    const double u3 = P*u2;
    const double u4 = sin(u1);
    const double u5 = D*u4;
    const double u6 = (1.0/J_A);
    const double u7 = (1.0/(k_f + k_t));
    const double u8 = F*k_f*k_t*u7;
    const double u9 = u2*u8;
    const double u10 = P*u4;
    const double u11 = u4*u8;
    const double r_value_re = -(k_t*k_t)*u6*u7 + omega*u5 - u0 + u3 - u6*(-k_t + l*mg) + u9;
    const double r_value_im = D*omega*u2 - u10 - u11;
    const double r_d_omega_re = D*omega*tau*u2 + D*u4 - 2.0*omega - tau*u10 - tau*u11;
    const double r_d_omega_im = D*u2 - tau*u3 - tau*u9 - u1*u5;
    const double r_d_tau_re = D*u0*u2 - omega*u10 - omega*u11;
    const double r_d_tau_im = -omega*u3 - omega*u9 - u0*u5;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_root_sensitivity(
    const delays_1_1_1_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    delays_1_1_1_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 15 intermediate terms */
    const double u0 = lambda_im*tau;
    const double u1 = lambda_re*tau;
    const double u2 = 2.0*exp(u1);
    const double u3 = u2*cos(u0);
    const double u4 = u2*sin(u0);
    const double u5 = D*lambda_im*tau - lambda_im*u3 - lambda_re*u4;
    const double u6 = F*k_f*k_t/(k_f + k_t);
    const double u7 = D*u1 - D + P*tau + lambda_im*u4 - lambda_re*u3 + tau*u6;
    const double u8 = (1.0/((u5*u5) + (u7*u7)));
    const double u9 = lambda_re*u8;
    const double u10 = lambda_im*u8;
    const double u11 = u10*u7 - u5*u9;
    const double u12 = D*lambda_im;
    const double u13 = -D*lambda_re - P - u6;
    const double u14 = u10*u5 + u7*u9;
    const double r_re_dlambda_dtau = u11*u12 + u13*u14;
    const double r_im_dlambda_dtau = u11*u13 - u12*u14;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_zero_delay_polynomial(
    const delays_1_1_1_params *p,
    delays_1_1_1_quadratic *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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
        return DELAYS_1_1_1_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_static_boundary(const delays_1_1_1_params *p, double *P_static)
{
    delays_1_1_1_status status;
    if (p == NULL || P_static == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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
        return DELAYS_1_1_1_NONFINITE;
    }
    *P_static = r_P_static;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_d_subdivision(
    const delays_1_1_1_params *p,
    double omega,
    double tau,
    delays_1_1_1_pd_point *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 7 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = cos(u1);
    const double u3 = (1.0/(k_f + k_t));
    const double u4 = (1.0/J_A);
    const double u5 = u4*(-k_t + l*mg);
    const double u6 = (k_t*k_t)*u3*u4;
    const double r_P_boundary = -F*k_f*k_t*u3 + u0*u2 + u2*u5 + u2*u6;
    const double r_D_boundary = (u0 + u5 + u6)*sin(u1)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_hopf_coefficients(
    const delays_1_1_1_params *p,
    double omega_c,
    double tau_c,
    delays_1_1_1_hopf *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 192 intermediate terms */
    const double u0 = (tau_c*tau_c);
    const double u1 = J_A*tau_c;
    const double u2 = (k_f*k_f);
    const double u3 = omega_c*tau_c;
    const double u4 = sin(u3);
    const double u5 = u2*u4;
    const double u6 = (k_t*k_t);
    const double u7 = u1*u6;
    const double u8 = J_A*k_f;
    const double u9 = 2.0*k_t;
    const double u10 = tau_c*u9;
    const double u11 = u10*u8;
    const double u12 = u1*u5 + u11*u4 + u4*u7;
    const double u13 = cos(u3);
    const double u14 = u13*u2;
    const double u15 = u1*u14 + u11*u13 + u13*u7;
    const double u16 = (1.0/((u12*u12) + (u15*u15)));
    const double u17 = u16*u8;
    const double u18 = u15*u17;
    const double u19 = D*u0;
    const double u20 = 4.0*k_t*omega_c*u19;
    const double u21 = D*u2;
    const double u22 = J_A*u16;
    const double u23 = u15*u22;
    const double u24 = u0*u23;
    const double u25 = 2.0*omega_c;
    const double u26 = D*u6;
    const double u27 = (k_f*k_f*k_f*k_f);
    const double u28 = (J_A*J_A);
    const double u29 = u0*u28;
    const double u30 = u29*u4;
    const double u31 = (k_t*k_t*k_t*k_t);
    const double u32 = u29*u31;
    const double u33 = 4.0*u30;
    const double u34 = (k_t*k_t*k_t);
    const double u35 = k_f*u34;
    const double u36 = (k_f*k_f*k_f);
    const double u37 = k_t*u36;
    const double u38 = 6.0*u29;
    const double u39 = u5*u6;
    const double u40 = u27*u30 + u32*u4 + u33*u35 + u33*u37 + u38*u39;
    const double u41 = (tau_c*tau_c*tau_c);
    const double u42 = P*u41;
    const double u43 = u13*u27;
    const double u44 = u13*u34;
    const double u45 = 4.0*u29;
    const double u46 = u14*u6;
    const double u47 = k_f*u44*u45 + u13*u32 + u13*u37*u45 + u29*u43 + u38*u46;
    const double u48 = (1.0/((u40*u40) + (u47*u47)));
    const double u49 = u28*u48;
    const double u50 = u42*u49;
    const double u51 = u40*u50;
    const double u52 = F*u41;
    const double u53 = u31*u49;
    const double u54 = k_f*u53;
    const double u55 = u27*u49;
    const double u56 = u40*u55;
    const double u57 = 4.0*u51;
    const double u58 = u2*u52;
    const double u59 = u34*u58;
    const double u60 = u40*u49;
    const double u61 = 3.0*u60;
    const double u62 = u52*u6;
    const double u63 = u36*u62;
    const double u64 = 6.0*u6;
    const double u65 = u2*u42*u64;
    const double u66 = 4.0*D*k_f*omega_c*u28*u34*u41*u47*u48 + 4.0*D*k_t*omega_c*u28*u36*u41*u47*u48 + 6.0*D*omega_c*u2*u28*u41*u47*u48*u6 + D*omega_c*u27*u28*u41*u47*u48 + D*omega_c*u28*u31*u41*u47*u48 + 3.0*F*J_A*k_f*u0*u12*u16*u6 + 3.0*F*J_A*k_t*u0*u12*u16*u2 + 6.0*J_A*P*k_f*k_t*u0*u12*u16 + 3.0*J_A*P*u0*u12*u16*u2 + 3.0*J_A*P*u0*u12*u16*u6 - k_t*u52*u56 - u18*u20 - u21*u24*u25 - u24*u25*u26 - u27*u51 - u31*u51 - u35*u57 - u37*u57 - u40*u52*u54 - u59*u61 - u60*u65 - u61*u63;
    const double u67 = u23*u42;
    const double u68 = u18*u9;
    const double u69 = u12*u22;
    const double u70 = omega_c*u41;
    const double u71 = u69*u70;
    const double u72 = u15*u16;
    const double u73 = J_A*k_t;
    const double u74 = D*u70;
    const double u75 = u12*u17;
    const double u76 = u75*u9;
    const double u77 = 2.0*D*J_A*k_f*k_t*u0*u15*u16 + D*J_A*u0*u15*u16*u2 + D*J_A*u0*u15*u16*u6 - u18*u62 - u2*u67 - u21*u71 - u26*u71 - u42*u68 - u58*u72*u73 - u6*u67 - u74*u76;
    const double u78 = u0*u69;
    const double u79 = u21*u78;
    const double u80 = u26*u78;
    const double u81 = u23*u70;
    const double u82 = F*J_A*k_f*u12*u16*u41*u6 + F*J_A*k_t*u12*u16*u2*u41 + 2.0*J_A*P*k_f*k_t*u12*u16*u41 + J_A*P*u12*u16*u2*u41 + J_A*P*u12*u16*u41*u6 + 2.0*omega_c*tau_c - u19*u76 - u21*u81 - u26*u81 - u68*u74 - u79 - u80;
    const double u83 = (1.0/((u77*u77) + (u82*u82)));
    const double u84 = u82*u83;
    const double u85 = (1.0/(u73 + u8));
    const double u86 = k_f*u85;
    const double u87 = l*mg;
    const double u88 = 6.0*u8;
    const double u89 = P*k_t;
    const double u90 = P*u2;
    const double u91 = 3.0*u24;
    const double u92 = P*u6;
    const double u93 = 3.0*u0;
    const double u94 = F*u93;
    const double u95 = u47*u50;
    const double u96 = u47*u52;
    const double u97 = 4.0*u95;
    const double u98 = u60*u74;
    const double u99 = u47*u49;
    const double u100 = 3.0*u99;
    const double u101 = k_t*u55*u96 + 2.0*tau_c*u86*u87 - u0*u72*u88*u89 + u10*u85*u87 - u10*u86 + u100*u59 + u100*u63 - u18*u6*u94 - u2*u72*u73*u94 - u20*u75 + u21*u60*u64*u70 - u25*u79 - u25*u80 + u27*u95 + u31*u95 + u35*u97 + 4.0*u35*u98 + u37*u97 + 4.0*u37*u98 + u40*u53*u74 + u54*u96 + u56*u74 + u65*u99 - u90*u91 - u91*u92;
    const double u102 = u77*u83;
    const double u103 = (P*P*P);
    const double u104 = (J_A*J_A*J_A);
    const double u105 = (tau_c*tau_c*tau_c*tau_c*tau_c);
    const double u106 = (alpha*alpha)*u41;
    const double u107 = J_A*u106;
    const double u108 = 6.0*u107;
    const double u109 = u108*u31;
    const double u110 = 24.0*u106;
    const double u111 = u110*u8;
    const double u112 = u110*u36*u73;
    const double u113 = 36.0*u107;
    const double u114 = u108*u27*u4 + u109*u4 + u111*u34*u4 + u112*u4 + u113*u39;
    const double u115 = u108*u43 + u109*u13 + u111*u44 + u112*u13 + u113*u46;
    const double u116 = (1.0/((u114*u114) + (u115*u115)));
    const double u117 = u104*u105*u116;
    const double u118 = 6.0*u117;
    const double u119 = u103*u118;
    const double u120 = u114*u27;
    const double u121 = u119*u31;
    const double u122 = 24.0*u35;
    const double u123 = u103*u117;
    const double u124 = u114*u123;
    const double u125 = 24.0*u37;
    const double u126 = (P*P);
    const double u127 = F*k_f;
    const double u128 = 18.0*u117;
    const double u129 = u128*u31;
    const double u130 = u127*u129;
    const double u131 = F*u126;
    const double u132 = k_t*u131;
    const double u133 = u120*u128;
    const double u134 = (D*D*D);
    const double u135 = (omega_c*omega_c*omega_c);
    const double u136 = (F*F*F);
    const double u137 = u136*u36;
    const double u138 = u118*u31;
    const double u139 = u114*u138;
    const double u140 = u118*u120;
    const double u141 = u136*u34;
    const double u142 = 36.0*u6;
    const double u143 = u142*u2;
    const double u144 = (D*D)*(omega_c*omega_c);
    const double u145 = P*u144;
    const double u146 = u117*u34;
    const double u147 = u114*u146;
    const double u148 = 54.0*u131;
    const double u149 = u36*u6;
    const double u150 = u114*u117;
    const double u151 = u129*u90;
    const double u152 = (F*F);
    const double u153 = u114*u152;
    const double u154 = 36.0*P;
    const double u155 = u146*u36;
    const double u156 = u153*u155;
    const double u157 = u152*u92;
    const double u158 = u127*u144;
    const double u159 = F*u144;
    const double u160 = k_t*u159;
    const double u161 = u145*u150;
    const double u162 = F*u2;
    const double u163 = u144*u162*u34;
    const double u164 = u114*u128;
    const double u165 = u149*u159;
    const double u166 = u142*u150;
    const double u167 = u144*u90;
    const double u168 = 12.0*D*F*P*k_f*omega_c*u104*u105*u115*u116*u31 + 12.0*D*F*P*k_t*omega_c*u104*u105*u115*u116*u27 + 36.0*D*F*P*omega_c*u104*u105*u115*u116*u2*u34 + 36.0*D*F*P*omega_c*u104*u105*u115*u116*u36*u6 + 24.0*D*k_f*omega_c*u104*u105*u115*u116*u126*u34 + 24.0*D*k_t*omega_c*u104*u105*u115*u116*u126*u36 + 36.0*D*omega_c*u104*u105*u115*u116*u126*u2*u6 + 6.0*D*omega_c*u104*u105*u115*u116*u126*u27 + 6.0*D*omega_c*u104*u105*u115*u116*u126*u31 + 6.0*D*omega_c*u104*u105*u115*u116*u152*u2*u31 + 6.0*D*omega_c*u104*u105*u115*u116*u152*u27*u6 + 12.0*D*omega_c*u104*u105*u115*u116*u152*u34*u36 + 24.0*k_f*u104*u105*u115*u116*u134*u135*u34 + 24.0*k_t*u104*u105*u115*u116*u134*u135*u36 + 36.0*u104*u105*u115*u116*u134*u135*u2*u6 + 6.0*u104*u105*u115*u116*u134*u135*u27 + 6.0*u104*u105*u115*u116*u134*u135*u31 - u114*u121 - u114*u126*u130 - u119*u120 - u122*u124 - u122*u161 - u124*u125 - u124*u143 - u125*u161 - u132*u133 - u133*u157 - u137*u139 - u139*u145 - u139*u158 - u140*u141 - u140*u145 - u140*u160 - u147*u148*u2 - u148*u149*u150 - u151*u153 - u154*u156 - u163*u164 - u164*u165 - u166*u167;
    const double u169 = u87*u93/(6.0*u73 + u88);
    const double u170 = u115*u27;
    const double u171 = u115*u123;
    const double u172 = omega_c*u140;
    const double u173 = D*u126;
    const double u174 = omega_c*u173;
    const double u175 = u115*u126;
    const double u176 = u128*u170;
    const double u177 = 12.0*D*omega_c;
    const double u178 = F*u117;
    const double u179 = u134*u135;
    const double u180 = u114*u179;
    const double u181 = u115*u138;
    const double u182 = u118*u170;
    const double u183 = u150*u174;
    const double u184 = u117*u180;
    const double u185 = 54.0*u175;
    const double u186 = u115*u152;
    const double u187 = omega_c*u21;
    const double u188 = u115*u117;
    const double u189 = u145*u188;
    const double u190 = u115*u128;
    const double u191 = F*u147*u154*u187 + P*u127*u150*u177*u31 - k_f*u169 - k_t*u169 + omega_c*u114*u154*u178*u26*u36 + u115*u121 + u119*u170 + u120*u177*u178*u89 + u122*u171 + u122*u183 + u122*u184 + u122*u189 + u125*u171 + u125*u183 + u125*u184 + u125*u189 + u126*u166*u187 + u130*u175 + u132*u176 + u137*u181 + u138*u180 + u139*u152*u187 + u139*u174 + u140*u179 + u141*u182 + u142*u167*u188 + u143*u171 + u143*u184 + u145*u181 + u145*u182 + u146*u162*u185 + u149*u178*u185 + u151*u186 + u152*u172*u26 + u154*u155*u186 + u156*u177 + u157*u176 + u158*u181 + u160*u182 + u163*u190 + u165*u190 + u172*u173;
    const double r_re_gamma = u101*u102 + u66*u84;
    const double r_im_gamma = -u101*u84 + u102*u66;
    const double r_re_delta = u102*u191 + u168*u84;
    const double r_im_delta = u102*u168 - u191*u84;
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_hopf_coefficients_direct(
    const delays_1_1_1_params *p,
    double omega_c,
    double tau_c,
    delays_1_1_1_hopf_direct *out)
{
    delays_1_1_1_status status;
    if (p == NULL || out == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 52 intermediate terms */
    const double u0 = omega_c*tau_c;
    const double u1 = cos(u0);
    const double u2 = 2.0*omega_c;
    const double u3 = D*u0 - u1*u2;
    const double u4 = sin(u0);
    const double u5 = k_f + k_t;
    const double u6 = (1.0/u5);
    const double u7 = F*k_f*k_t;
    const double u8 = u6*u7;
    const double u9 = -D + P*tau_c + tau_c*u8 + u2*u4;
    const double u10 = (1.0/((u3*u3) + (u9*u9)));
    const double u11 = -P - u8;
    const double u12 = D*omega_c;
    const double u13 = u10*u12;
    const double u14 = P*u5 + u7;
    const double u15 = (u14*u14);
    const double u16 = (omega_c*omega_c);
    const double u17 = (D*D)*u16*(u5*u5);
    const double u18 = u15 - u17;
    const double u19 = u12*u5;
    const double u20 = 2.0*D*omega_c*u15*u5 - u18*u19;
    const double u21 = 2.0*u14*u17 + u14*u18;
    const double u22 = 2.0*(J_A*J_A*J_A)/((alpha*alpha)*(u5*u5*u5));
    const double u23 = u22*(u1*u20 - u21*u4);
    const double u24 = k_f*u23 + k_t*u23;
    const double u25 = (tau_c*tau_c);
    const double u26 = J_A*u25;
    const double u27 = l*mg;
    const double u28 = k_f*u27;
    const double u29 = k_t*u27;
    const double u30 = u25*(k_f*k_t - u28 - u29);
    const double u31 = u16*u26;
    const double u32 = u4*u5;
    const double u33 = u30*u4 - u31*u32;
    const double u34 = u19*u26 + u33;
    const double u35 = u1*u5;
    const double u36 = u1*u30 - u31*u35;
    const double u37 = u14*u26 + u36;
    const double u38 = (1.0/J_A);
    const double u39 = u38*u6;
    const double u40 = 2.0*u39;
    const double u41 = 2.0*J_A*u0;
    const double u42 = u33 + u35*u41;
    const double u43 = D*J_A*tau_c*u5 - u32*u41 + u36;
    const double u44 = 2.0*u38*u6*(u1*u43 + u4*u42) - u40*(u1*u37 + u34*u4);
    const double u45 = 2.0*u38*u6*(u1*u42 - u4*u43) - u40*(u1*u34 - u37*u4);
    const double u46 = (1.0/((u44*u44) + (u45*u45)));
    const double u47 = u45*u46;
    const double u48 = u22*(u1*u21 + u20*u4);
    const double u49 = k_f*u48 + k_t*u48 - u28 - u29;
    const double u50 = u44*u46;
    const double u51 = u25*u39;
    const double r_re_gamma = u0*(u10*u11*u3 + u13*u9);
    const double r_im_gamma = omega_c + u0*(u10*u11*u9 - u13*u3);
    const double r_re_delta = u51*(u24*u47 + u49*u50);
    const double r_im_delta = u51*(u24*u50 - u47*u49);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return DELAYS_1_1_1_OK;
}

delays_1_1_1_status delays_1_1_1_scaled_rhs(
    const delays_1_1_1_params *p,
    double x_0,
    double x_1,
    double v_1,
    double tau,
    double *x_ddot)
{
    delays_1_1_1_status status;
    if (p == NULL || x_ddot == NULL) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!isfinite(v_1)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return DELAYS_1_1_1_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_check_parameters(p);
    if (status != DELAYS_1_1_1_OK) {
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

    /* output terms: 6 intermediate terms */
    const double u0 = k_f + k_t;
    const double u1 = (1.0/u0);
    const double u2 = k_f*k_t;
    const double u3 = l*mg*sin(x_0);
    const double u4 = tau*x_1;
    const double u5 = alpha*tanh(J_A*u1*(D*u0*v_1 + F*u2*u4 + P*u0*u4)/(alpha*tau));
    const double r_x_ddot = -(tau*tau)*u1*(-k_f*u3 + k_f*u5 - k_t*u3 + k_t*u5 + u2*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return DELAYS_1_1_1_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return DELAYS_1_1_1_OK;
}
