/* generated from templates/c/balance.c.jinja — do not edit */
/**
 * @file balance.c
 * @brief Closed forms of the delayed human-balance model, printed from SymPy after CSE.
 */
#include "balance.h"

#include <math.h>
#include <stddef.h>

balance_status balance_check_parameters(const balance_params *p)
{
    if (p == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return BALANCE_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return BALANCE_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return BALANCE_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return BALANCE_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return BALANCE_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return BALANCE_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return BALANCE_INVALID_PARAMETER;
    }
    return BALANCE_OK;
}

const char *balance_status_message(balance_status status)
{
    switch (status) {
    case BALANCE_OK:
        return "success; every output is finite";
    case BALANCE_INVALID_ARGUMENT:
        return "a NULL pointer, or a scalar argument outside its domain";
    case BALANCE_INVALID_PARAMETER:
        return "the physical parameters have no meaning (balance_check_parameters)";
    case BALANCE_NONFINITE:
        return "the result overflowed or is undefined (division by zero) at this point";
    case BALANCE_NO_SOLUTION:
        return "the requested quantity does not exist here (e.g. (36) below tau_c)";
    case BALANCE_NO_CROSSING:
        return "no loss of stability for 0 < tau <= tau_max";
    case BALANCE_BUFFER_TOO_SMALL:
        return "more crossings than the buffer holds (count says how many)";
    case BALANCE_LIMIT_REACHED:
        return "more than BALANCE_MAX_CROSSINGS crossings below tau_max";
    }
    return "unknown status";
}

balance_status balance_derived_parameters(const balance_params *p, balance_derived *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 3 intermediate terms */
    const double u0 = (1.0/J_A);
    const double u1 = (1.0/(k_f + k_t));
    const double u2 = k_t*u1;
    const double r_a = u0*(-k_t + l*mg);
    const double r_b = (k_t*k_t)*u0*u1;
    const double r_r_0 = u2;
    const double r_F_r = F*k_f*u2;
    if (!(isfinite(r_a) && isfinite(r_b) && isfinite(r_r_0) && isfinite(r_F_r))) {
        return BALANCE_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->r_0 = r_r_0;
    out->F_r = r_F_r;
    return BALANCE_OK;
}

balance_status balance_characteristic_function(
    const balance_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    balance_characteristic *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 32 intermediate terms */
    const double u0 = (lambda_re*lambda_re);
    const double u1 = (lambda_im*lambda_im);
    const double u2 = lambda_re*tau;
    const double u3 = exp(-2.0*u2);
    const double u4 = lambda_im*tau;
    const double u5 = 2.0*u4;
    const double u6 = cos(u5);
    const double u7 = u3*u6;
    const double u8 = P*u7;
    const double u9 = cos(u4);
    const double u10 = exp(-u2);
    const double u11 = F*k_f*r_0;
    const double u12 = u10*u11;
    const double u13 = u12*u9;
    const double u14 = sin(u5);
    const double u15 = lambda_im*u3;
    const double u16 = u14*u15;
    const double u17 = lambda_re*u7 + u16;
    const double u18 = D*u17;
    const double u19 = 2.0*lambda_re;
    const double u20 = u14*u3;
    const double u21 = P*u20;
    const double u22 = sin(u4);
    const double u23 = u12*u22;
    const double u24 = u15*u6;
    const double u25 = -lambda_re*u20 + u24;
    const double u26 = D*u25;
    const double u27 = 2.0*tau;
    const double u28 = lambda_im*u10;
    const double u29 = lambda_re*u10;
    const double u30 = 2.0*P;
    const double u31 = 2.0*D;
    const double r_value_re = -a - b + u0 - u1 + u13 + u18 + u8;
    const double r_value_im = lambda_im*u19 - u21 - u23 + u26;
    const double r_d_lambda_re = D*u3*u6 + 2.0*lambda_re - tau*u13 - u18*u27 - u27*u8;
    const double r_d_lambda_im = -D*u20 + 2.0*lambda_im + tau*u23 + u21*u27 - u26*u27;
    const double r_d_tau_re = -u11*(u22*u28 + u29*u9) - u17*u30 - u31*(u0*u7 - u1*u7 + u16*u19);
    const double r_d_tau_im = -u11*(-u22*u29 + u28*u9) - u25*u30 - u31*(-u0*u20 + u1*u20 + u19*u24);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return BALANCE_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return BALANCE_OK;
}

balance_status balance_characteristic_on_axis(
    const balance_params *p,
    double omega,
    double tau,
    balance_on_axis *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 13 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = 2.0*u1;
    const double u3 = cos(u2);
    const double u4 = P*u3;
    const double u5 = sin(u2);
    const double u6 = D*u5;
    const double u7 = F*k_f*r_0;
    const double u8 = u7*cos(u1);
    const double u9 = P*u5;
    const double u10 = u7*sin(u1);
    const double u11 = 2.0*omega;
    const double u12 = 2.0*tau;
    const double r_value_re = -a - b + omega*u6 - u0 + u4 + u8;
    const double r_value_im = D*omega*u3 - u10 - u9;
    const double r_d_omega_re = 2.0*D*omega*tau*u3 + D*u5 - tau*u10 - u11 - u12*u9;
    const double r_d_omega_im = D*u3 - tau*u8 - u12*u4 - u2*u6;
    const double r_d_tau_re = 2.0*D*u0*u3 - omega*u10 - u11*u9;
    const double r_d_tau_im = -omega*u8 - 2.0*u0*u6 - u11*u4;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return BALANCE_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return BALANCE_OK;
}

balance_status balance_zero_delay_polynomial(const balance_params *p, balance_quadratic *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 0 intermediate terms */
    const double r_c_1 = D;
    const double r_c_0 = F*k_f*r_0 + P - a - b;
    if (!(isfinite(r_c_1) && isfinite(r_c_0))) {
        return BALANCE_NONFINITE;
    }
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return BALANCE_OK;
}

balance_status balance_static_boundary(const balance_params *p, double *P_boundary)
{
    balance_status status;
    if (p == NULL || P_boundary == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 0 intermediate terms */
    const double r_P_boundary = -F*k_f*r_0 + a + b;
    if (!(isfinite(r_P_boundary))) {
        return BALANCE_NONFINITE;
    }
    *P_boundary = r_P_boundary;
    return BALANCE_OK;
}

balance_status balance_d_subdivision(
    const balance_params *p,
    double omega,
    double tau,
    double *P_boundary,
    double *D_boundary)
{
    balance_status status;
    if (p == NULL || P_boundary == NULL || D_boundary == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 6 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = F*k_f*r_0;
    const double u3 = sin(u1);
    const double u4 = 2.0*(u3*u3);
    const double u5 = sin(2.0*u1);
    const double r_P_boundary = -a*u4 + a - b*u4 + b - u0*u4 + u0 - u2*cos(u1);
    const double r_D_boundary = (a*u5 + b*u5 + u0*u5 - u2*u3)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return BALANCE_NONFINITE;
    }
    *P_boundary = r_P_boundary;
    *D_boundary = r_D_boundary;
    return BALANCE_OK;
}

balance_status balance_octic_coefficients(const balance_params *p, balance_octic *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 16 intermediate terms */
    const double u0 = 4.0*a;
    const double u1 = 4.0*b;
    const double u2 = (D*D);
    const double u3 = 2.0*u2;
    const double u4 = (P*P);
    const double u5 = 2.0*u4;
    const double u6 = (a*a);
    const double u7 = (b*b);
    const double u8 = u0*u2;
    const double u9 = (F*F)*(k_f*k_f)*(r_0*r_0);
    const double u10 = (a*a*a);
    const double u11 = (b*b*b);
    const double u12 = u0*u4;
    const double u13 = 2.0*u9;
    const double u14 = P*u13;
    const double u15 = a*u13;
    const double r_alpha_1 = u0 + u1 - u3;
    const double r_alpha_2 = (D*D*D*D) + 12.0*a*b - u1*u2 - u5 + 6.0*u6 + 6.0*u7 - u8 - u9;
    const double r_alpha_3 = 12.0*a*u7 - b*u13 + 12.0*b*u6 - b*u8 - u1*u4 + 4.0*u10 + 4.0*u11 - u12 - u14 - u15 + 2.0*u2*u4 - u2*u9 - u3*u6 - u3*u7;
    const double r_alpha_4 = (P*P*P*P) + (a*a*a*a) + 4.0*a*u11 - a*u14 + (b*b*b*b) + 4.0*b*u10 - b*u12 - b*u14 - b*u15 - u4*u9 - u5*u6 - u5*u7 + 6.0*u6*u7 - u6*u9 - u7*u9;
    if (!(isfinite(r_alpha_1) && isfinite(r_alpha_2) && isfinite(r_alpha_3) && isfinite(r_alpha_4))) {
        return BALANCE_NONFINITE;
    }
    out->alpha_1 = r_alpha_1;
    out->alpha_2 = r_alpha_2;
    out->alpha_3 = r_alpha_3;
    out->alpha_4 = r_alpha_4;
    return BALANCE_OK;
}

balance_status balance_harmonic_terms(
    const balance_params *p,
    double omega,
    double *cos_omega_tau,
    double *sin_omega_tau)
{
    balance_status status;
    if (p == NULL || cos_omega_tau == NULL || sin_omega_tau == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double r_0 = k_t*t0_1;

    /* output terms: 3 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = 2.0*a;
    const double u2 = F*k_f*r_0/(-(D*D)*u0 - (P*P) + (a*a) + (b*b) + 2.0*b*u0 + b*u1 + (omega*omega*omega*omega) + u0*u1);
    const double r_cos_omega_tau = u2*(P + a + b + u0);
    const double r_sin_omega_tau = D*omega*u2;
    if (!(isfinite(r_cos_omega_tau) && isfinite(r_sin_omega_tau))) {
        return BALANCE_NONFINITE;
    }
    *cos_omega_tau = r_cos_omega_tau;
    *sin_omega_tau = r_sin_omega_tau;
    return BALANCE_OK;
}

balance_status balance_crossing_direction(
    const balance_params *p,
    double omega,
    double tau,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    balance_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* derived parameters (after (3), (7), (23)): 0 intermediate terms */
    const double r_0 = k_t/(k_f + k_t);

    /* output terms: 14 intermediate terms */
    const double u0 = omega*tau;
    const double u1 = 2.0*u0;
    const double u2 = 2.0*omega;
    const double u3 = F*k_f*r_0;
    const double u4 = u3*sin(u0);
    const double u5 = D*u1 + tau*u4 - u2*cos(u1);
    const double u6 = -u5;
    const double u7 = 2.0*P;
    const double u8 = u3*cos(u0);
    const double u9 = -D + tau*u7 + tau*u8 + u2*sin(u1);
    const double u10 = (1.0/((u5*u5) + (u9*u9)));
    const double u11 = u10*u7;
    const double u12 = u10*u8;
    const double u13 = -D*u2 - u4;
    const double r_re_dlambda_dtau = -omega*(u10*u13*u9 - u11*u6 - u12*u6);
    const double r_im_dlambda_dtau = omega*(-u10*u13*u6 - u11*u9 - u12*u9);
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return BALANCE_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return BALANCE_OK;
}

balance_status balance_cubic_coefficients(
    const balance_params *p,
    double tau_c,
    balance_cubic *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 0 intermediate terms */
    const double F_r = F*k_f*k_t/(k_f + k_t);

    /* output terms: 8 intermediate terms */
    const double u0 = (tau_c*tau_c);
    const double u1 = (J_A*J_A)/(alpha*alpha);
    const double u2 = u0*u1;
    const double u3 = (1.0/3.0)*u2;
    const double u4 = (P*P);
    const double u5 = D*tau_c*u1;
    const double u6 = (D*D)*u1;
    const double u7 = (F_r*F_r);
    const double r_rho_g = -1.0/6.0*l*mg*u0/J_A;
    const double r_p_300 = (P*P*P)*u3;
    const double r_p_210 = u4*u5;
    const double r_p_201 = F_r*u2*u4;
    const double r_p_120 = P*u6;
    const double r_p_111 = 2.0*F_r*P*u5;
    const double r_p_102 = P*u2*u7;
    const double r_p_030 = (1.0/3.0)*(D*D*D)*u1/tau_c;
    const double r_p_021 = F_r*u6;
    const double r_p_012 = u5*u7;
    const double r_p_003 = (F_r*F_r*F_r)*u3;
    if (!(isfinite(r_rho_g) && isfinite(r_p_300) && isfinite(r_p_210) && isfinite(r_p_201) && isfinite(r_p_120) && isfinite(r_p_111) && isfinite(r_p_102) && isfinite(r_p_030) && isfinite(r_p_021) && isfinite(r_p_012) && isfinite(r_p_003))) {
        return BALANCE_NONFINITE;
    }
    out->rho_g = r_rho_g;
    out->p_300 = r_p_300;
    out->p_210 = r_p_210;
    out->p_201 = r_p_201;
    out->p_120 = r_p_120;
    out->p_111 = r_p_111;
    out->p_102 = r_p_102;
    out->p_030 = r_p_030;
    out->p_021 = r_p_021;
    out->p_012 = r_p_012;
    out->p_003 = r_p_003;
    return BALANCE_OK;
}

balance_status balance_hopf_coefficients(
    const balance_params *p,
    double omega_c,
    double tau_c,
    balance_hopf *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* derived parameters (after (3), (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double a = t0_0*(-k_t + l*mg);
    const double b = (k_t*k_t)*t0_0*t0_1;
    const double F_r = F*k_f*k_t*t0_1;

    /* cubic coefficients rho_g and p_ijk of (23): 8 intermediate terms */
    const double t1_0 = (tau_c*tau_c);
    const double t1_1 = (J_A*J_A)/(alpha*alpha);
    const double t1_2 = t1_0*t1_1;
    const double t1_3 = (1.0/3.0)*t1_2;
    const double t1_4 = (P*P);
    const double t1_5 = D*t1_1*tau_c;
    const double t1_6 = (D*D)*t1_1;
    const double t1_7 = (F_r*F_r);
    const double rho_g = -1.0/6.0*l*mg*t1_0/J_A;
    const double p_300 = (P*P*P)*t1_3;
    const double p_210 = t1_4*t1_5;
    const double p_201 = F_r*t1_2*t1_4;
    const double p_120 = P*t1_6;
    const double p_111 = 2.0*F_r*P*t1_5;
    const double p_102 = P*t1_2*t1_7;
    const double p_030 = (1.0/3.0)*(D*D*D)*t1_1/tau_c;
    const double p_021 = F_r*t1_6;
    const double p_012 = t1_5*t1_7;
    const double p_003 = (F_r*F_r*F_r)*t1_3;

    /* gamma: numerator and denominator split into real and imaginary parts: 9 intermediate terms */
    const double t2_0 = 2.0*P;
    const double t2_1 = omega_c*tau_c;
    const double t2_2 = cos(t2_1);
    const double t2_3 = 2.0*F_r;
    const double t2_4 = 2.0*t2_1;
    const double t2_5 = cos(t2_4);
    const double t2_6 = sin(t2_1);
    const double t2_7 = sin(t2_4);
    const double t2_8 = F_r*tau_c;
    const double gamma_num_re = 2.0*a*t2_5 + 2.0*b*t2_5 - t2_0 - t2_2*t2_3;
    const double gamma_num_im = -D*omega_c + 2.0*a*t2_7 + 2.0*b*t2_7 - t2_3*t2_6;
    const double gamma_den_re = D - 2.0*omega_c*t2_7 - t2_0*tau_c - t2_2*t2_8;
    const double gamma_den_im = -D*t2_4 + 2.0*omega_c*t2_5 - t2_6*t2_8;

    /* Delta: numerator and denominator split into real and imaginary parts: 26 intermediate terms */
    const double t3_0 = omega_c*tau_c;
    const double t3_1 = cos(t3_0);
    const double t3_2 = 2.0*p_102;
    const double t3_3 = 3.0*t3_0;
    const double t3_4 = cos(t3_3);
    const double t3_5 = 3.0*p_300;
    const double t3_6 = 2.0*t3_0;
    const double t3_7 = cos(t3_6);
    const double t3_8 = 3.0*p_003;
    const double t3_9 = 2.0*p_201;
    const double t3_10 = 3.0*rho_g;
    const double t3_11 = (tau_c*tau_c);
    const double t3_12 = (omega_c*omega_c)*t3_11;
    const double t3_13 = p_021*t3_12;
    const double t3_14 = sin(t3_0);
    const double t3_15 = p_012*t3_6;
    const double t3_16 = sin(t3_3);
    const double t3_17 = p_012*t3_0;
    const double t3_18 = p_210*t3_0;
    const double t3_19 = p_120*t3_12;
    const double t3_20 = 3.0*(omega_c*omega_c*omega_c)*p_030*(tau_c*tau_c*tau_c);
    const double t3_21 = 2.0*t3_13;
    const double t3_22 = sin(t3_6);
    const double t3_23 = F_r*t3_11;
    const double t3_24 = 2.0*t3_11;
    const double t3_25 = P*t3_24;
    const double Delta_num_re = p_102*t3_4 + p_201 + t3_1*t3_19 + t3_1*t3_2 + t3_1*t3_5 + t3_10*t3_4 - t3_13 - t3_14*t3_15 - t3_14*t3_18 - t3_14*t3_20 + t3_16*t3_17 + t3_21*t3_7 + t3_7*t3_8 + t3_7*t3_9;
    const double Delta_num_im = p_102*t3_16 + p_111*t3_0 + t3_1*t3_15 + t3_1*t3_18 + t3_1*t3_20 + t3_10*t3_16 + t3_14*t3_19 + t3_14*t3_2 + t3_14*t3_5 - t3_17*t3_4 + t3_21*t3_22 + t3_22*t3_8 + t3_22*t3_9;
    const double Delta_den_re = 2.0*D*omega_c*t3_11*t3_14 + D*t3_1*tau_c - t3_1*t3_25 - t3_16*t3_6 - t3_23*t3_7;
    const double Delta_den_im = -D*omega_c*t3_1*t3_24 + D*t3_14*tau_c + 2.0*omega_c*t3_4*tau_c - t3_14*t3_25 - t3_22*t3_23;

    /* output terms: 2 intermediate terms */
    const double u0 = (1.0/((gamma_den_im*gamma_den_im) + (gamma_den_re*gamma_den_re)));
    const double u1 = (1.0/((Delta_den_im*Delta_den_im) + (Delta_den_re*Delta_den_re)));
    const double r_re_gamma = u0*(gamma_den_im*gamma_num_im + gamma_den_re*gamma_num_re);
    const double r_im_gamma = u0*(-gamma_den_im*gamma_num_re + gamma_den_re*gamma_num_im);
    const double r_re_delta = u1*(Delta_den_im*Delta_num_im + Delta_den_re*Delta_num_re);
    const double r_im_delta = u1*(-Delta_den_im*Delta_num_re + Delta_den_re*Delta_num_im);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return BALANCE_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return BALANCE_OK;
}

balance_status balance_steady_amplitude(
    double re_gamma,
    double re_delta,
    double tau,
    double tau_c,
    double *rho)
{
    if (rho == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(re_gamma)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(re_delta)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }

    if (!(re_delta != 0.0)) { /* Re Delta = 0: degenerate Hopf point */
        return BALANCE_INVALID_ARGUMENT;
    }

    if (!(-re_gamma*(tau - tau_c)/re_delta >= 0.0)) { /* no periodic solution on this side of tau_c */
        return BALANCE_NO_SOLUTION;
    }

    /* output terms: 0 intermediate terms */
    const double r_rho = 2.0*sqrt(-re_gamma*(tau - tau_c)/re_delta);
    if (!(isfinite(r_rho))) {
        return BALANCE_NONFINITE;
    }
    *rho = r_rho;
    return BALANCE_OK;
}

balance_status balance_control_torque(
    const balance_params *p,
    double phi_tau1,
    double dphi_tau2,
    double M_tau3,
    double *Q)
{
    balance_status status;
    if (p == NULL || Q == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_tau1)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_tau2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(M_tau3)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double J_A = p->J_A;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* output terms: 0 intermediate terms */
    const double r_Q = alpha*tanh((D*J_A*dphi_tau2 + F*J_A*M_tau3 + J_A*P*phi_tau1)/alpha);
    if (!(isfinite(r_Q))) {
        return BALANCE_NONFINITE;
    }
    *Q = r_Q;
    return BALANCE_OK;
}

balance_status balance_foot_moment(const balance_params *p, double phi, double *M_f)
{
    balance_status status;
    if (p == NULL || M_f == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;

    /* output terms: 0 intermediate terms */
    const double r_M_f = k_f*k_t*phi/(k_f + k_t);
    if (!(isfinite(r_M_f))) {
        return BALANCE_NONFINITE;
    }
    *M_f = r_M_f;
    return BALANCE_OK;
}

balance_status balance_plant_acceleration(
    const balance_params *p,
    double phi,
    double Q,
    double *phi_ddot)
{
    balance_status status;
    if (p == NULL || phi_ddot == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(Q)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;

    /* output terms: 1 intermediate terms */
    const double u0 = sin(phi);
    const double r_phi_ddot = (-Q*k_f - Q*k_t - k_f*k_t*phi + k_f*l*mg*u0 + k_t*l*mg*u0)/(J_A*(k_f + k_t));
    if (!(isfinite(r_phi_ddot))) {
        return BALANCE_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return BALANCE_OK;
}

balance_status balance_rhs(
    const balance_params *p,
    double phi,
    double phi_tau3,
    double phi_tau1,
    double dphi_tau2,
    double *phi_ddot)
{
    balance_status status;
    if (p == NULL || phi_ddot == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_tau3)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_tau1)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_tau2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* output terms: 4 intermediate terms */
    const double u0 = (1.0/(k_f + k_t));
    const double u1 = k_f*k_t;
    const double u2 = l*mg*sin(phi);
    const double u3 = alpha*tanh((D*J_A*dphi_tau2 + F*J_A*phi_tau3*u0*u1 + J_A*P*phi_tau1)/alpha);
    const double r_phi_ddot = -u0*(-k_f*u2 + k_f*u3 - k_t*u2 + k_t*u3 + phi*u1)/J_A;
    if (!(isfinite(r_phi_ddot))) {
        return BALANCE_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return BALANCE_OK;
}

balance_status balance_rhs_jacobian(
    const balance_params *p,
    double phi,
    double phi_tau3,
    double phi_tau1,
    double dphi_tau2,
    balance_rhs_derivatives *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_tau3)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_tau1)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_tau2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* output terms: 15 intermediate terms */
    const double u0 = k_f*k_t;
    const double u1 = l*mg;
    const double u2 = u1*sin(phi);
    const double u3 = D*J_A;
    const double u4 = J_A*P;
    const double u5 = (1.0/(k_f + k_t));
    const double u6 = F*J_A*u5;
    const double u7 = tanh((dphi_tau2*u3 + phi_tau1*u4 + phi_tau3*u0*u6)/alpha);
    const double u8 = alpha*u7;
    const double u9 = u5/J_A;
    const double u10 = u1*cos(phi);
    const double u11 = 1.0 - (u7*u7);
    const double u12 = u11*u6;
    const double u13 = u11*u4;
    const double u14 = u11*u3;
    const double r_phi_ddot = -u9*(-k_f*u2 + k_f*u8 - k_t*u2 + k_t*u8 + phi*u0);
    const double r_d_phi = -u9*(k_f*k_t - k_f*u10 - k_t*u10);
    const double r_d_phi_tau3 = -u9*((k_f*k_f)*k_t*u12 + k_f*(k_t*k_t)*u12);
    const double r_d_phi_tau1 = -u9*(k_f*u13 + k_t*u13);
    const double r_d_dphi_tau2 = -u9*(k_f*u14 + k_t*u14);
    if (!(isfinite(r_phi_ddot) && isfinite(r_d_phi) && isfinite(r_d_phi_tau3) && isfinite(r_d_phi_tau1) && isfinite(r_d_dphi_tau2))) {
        return BALANCE_NONFINITE;
    }
    out->phi_ddot = r_phi_ddot;
    out->d_phi = r_d_phi;
    out->d_phi_tau3 = r_d_phi_tau3;
    out->d_phi_tau1 = r_d_phi_tau1;
    out->d_dphi_tau2 = r_d_dphi_tau2;
    return BALANCE_OK;
}

balance_status balance_scaled_rhs(
    const balance_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    double *x_ddot)
{
    balance_status status;
    if (p == NULL || x_ddot == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(v_2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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
    const double u4 = alpha*tanh(J_A*u1*(D*u0*v_2 + F*tau*u2*x_1 + P*tau*u0*x_2)/(alpha*tau));
    const double r_x_ddot = -(tau*tau)*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return BALANCE_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return BALANCE_OK;
}

balance_status balance_scaled_rhs_jacobian(
    const balance_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    balance_scaled_rhs_derivatives *out)
{
    balance_status status;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!isfinite(v_2)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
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

    /* output terms: 26 intermediate terms */
    const double u0 = k_f*k_t;
    const double u1 = l*mg;
    const double u2 = u1*sin(x_0);
    const double u3 = k_f + k_t;
    const double u4 = F*u0*x_1;
    const double u5 = P*u3*x_2;
    const double u6 = D*u3*v_2 + tau*u4 + tau*u5;
    const double u7 = (1.0/u3);
    const double u8 = (1.0/alpha);
    const double u9 = J_A/tau;
    const double u10 = u7*u8*u9;
    const double u11 = tanh(u10*u6);
    const double u12 = alpha*u11;
    const double u13 = k_f*u12 - k_f*u2 + k_t*u12 - k_t*u2 + u0*x_0;
    const double u14 = (1.0/J_A);
    const double u15 = (tau*tau);
    const double u16 = u14*u15*u7;
    const double u17 = u1*cos(x_0);
    const double u18 = 1.0 - (u11*u11);
    const double u19 = k_f*u18;
    const double u20 = J_A*u7;
    const double u21 = F*u20;
    const double u22 = k_t*u18;
    const double u23 = J_A*P;
    const double u24 = D*u9;
    const double u25 = alpha*(u10*(u4 + u5) - u20*u6*u8/u15);
    const double r_x_ddot = -u13*u16;
    const double r_d_x_0 = -u16*(k_f*k_t - k_f*u17 - k_t*u17);
    const double r_d_x_1 = -u16*((k_f*k_f)*u21*u22 + (k_t*k_t)*u19*u21);
    const double r_d_x_2 = -u16*(u19*u23 + u22*u23);
    const double r_d_v_2 = -u16*(u19*u24 + u22*u24);
    const double r_d_tau = -2.0*tau*u13*u14*u7 - u16*(u19*u25 + u22*u25);
    if (!(isfinite(r_x_ddot) && isfinite(r_d_x_0) && isfinite(r_d_x_1) && isfinite(r_d_x_2) && isfinite(r_d_v_2) && isfinite(r_d_tau))) {
        return BALANCE_NONFINITE;
    }
    out->x_ddot = r_x_ddot;
    out->d_x_0 = r_d_x_0;
    out->d_x_1 = r_d_x_1;
    out->d_x_2 = r_d_x_2;
    out->d_v_2 = r_d_v_2;
    out->d_tau = r_d_tau;
    return BALANCE_OK;
}
