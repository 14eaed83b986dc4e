/* generated from templates/model/MODEL.c.jinja — do not edit */
/**
 * @file paper.c
 * @brief Closed forms of the balance model "paper", printed from SymPy after CSE.
 */
#include "paper.h"

#include <math.h>
#include <stddef.h>

paper_status paper_check_parameters(const paper_params *p)
{
    if (p == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return PAPER_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return PAPER_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return PAPER_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return PAPER_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return PAPER_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return PAPER_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return PAPER_INVALID_PARAMETER;
    }
    return PAPER_OK;
}

const char *paper_status_message(paper_status status)
{
    switch (status) {
    case PAPER_OK:
        return "success; every output is finite";
    case PAPER_INVALID_ARGUMENT:
        return "a NULL pointer, or a scalar argument outside its domain";
    case PAPER_INVALID_PARAMETER:
        return "the physical parameters have no meaning (paper_check_parameters)";
    case PAPER_NONFINITE:
        return "the result overflowed or is undefined (division by zero) at this point";
    case PAPER_NO_SOLUTION:
        return "the requested quantity does not exist here (e.g. (36) below tau_c)";
    case PAPER_NO_CROSSING:
        return "no loss of stability for 0 < tau <= tau_max";
    case PAPER_BUFFER_TOO_SMALL:
        return "more crossings than the buffer holds (count says how many)";
    case PAPER_LIMIT_REACHED:
        return "more than PAPER_MAX_CROSSINGS crossings below tau_max";
    }
    return "unknown status";
}

paper_status paper_derived_parameters(const paper_params *p, paper_derived *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
        return PAPER_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->F_r = r_F_r;
    return PAPER_OK;
}

paper_status paper_frequency_coefficients(const paper_params *p, double coefficients[9])
{
    paper_status status;
    if (p == NULL || coefficients == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
    const double u0 = (D*D);
    const double u1 = 2.0*u0;
    const double u2 = (F_r*F_r);
    const double u3 = (P*P);
    const double u4 = 2.0*u3;
    const double u5 = (c_ab*c_ab);
    const double u6 = 4.0*c_ab;
    const double u7 = 2.0*u2;
    const double u8 = P*u7;
    const double r_c_0 = 1.0;
    const double r_c_1 = 0.0;
    const double r_c_2 = 4.0*c_ab - u1;
    const double r_c_3 = 0.0;
    const double r_c_4 = (D*D*D*D) - u0*u6 - u2 - u4 + 6.0*u5;
    const double r_c_5 = 0.0;
    const double r_c_6 = 4.0*(c_ab*c_ab*c_ab) - c_ab*u7 - u0*u2 + 2.0*u0*u3 - u1*u5 - u3*u6 - u8;
    const double r_c_7 = 0.0;
    const double r_c_8 = (P*P*P*P) + (c_ab*c_ab*c_ab*c_ab) - c_ab*u8 - u2*u3 - u2*u5 - u4*u5;
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4) && isfinite(r_c_5) && isfinite(r_c_6) && isfinite(r_c_7) && isfinite(r_c_8))) {
        return PAPER_NONFINITE;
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
    return PAPER_OK;
}

paper_status paper_elimination_coefficients(
    const paper_params *p,
    double omega,
    double coefficients[4])
{
    paper_status status;
    if (p == NULL || coefficients == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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

    /* output terms: 5 intermediate terms */
    const double u0 = (P*P);
    const double u1 = (omega*omega);
    const double u2 = (D*D)*u1;
    const double u3 = F_r*P;
    const double u4 = 2.0*P;
    const double r_e_0 = -4.0*u0 - 4.0*u2;
    const double r_e_1 = -4.0*u3;
    const double r_e_2 = -(F_r*F_r) + c_ab*u4 + 2.0*u0 + u1*u4 + 2.0*u2;
    const double r_e_3 = F_r*c_ab + F_r*u1 + u3;
    if (!(isfinite(r_e_0) && isfinite(r_e_1) && isfinite(r_e_2) && isfinite(r_e_3))) {
        return PAPER_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    coefficients[2] = r_e_2;
    coefficients[3] = r_e_3;
    return PAPER_OK;
}

paper_status paper_characteristic_function(
    const paper_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    paper_characteristic *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
    const double u4 = exp(-2.0*u3);
    const double u5 = lambda_im*tau;
    const double u6 = 2.0*u5;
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
    const double u29 = 2.0*tau;
    const double u30 = 2.0*P;
    const double u31 = lambda_im*u12;
    const double u32 = lambda_re*u12;
    const double u33 = u0 - u1;
    const double u34 = 2.0*D;
    const double r_value_re = -(k_t*k_t)*u10*u2 + u0 - u1 + u15 - u2*(-k_t + l*mg) + u20 + u9;
    const double r_value_im = lambda_im*u21 - u23 - u25 + u28;
    const double r_d_lambda_re = D*u4*u7 + 2.0*lambda_re - tau*u15 - u20*u29 - u29*u9;
    const double r_d_lambda_im = -D*u22 + 2.0*lambda_im + tau*u25 + u23*u29 - u28*u29;
    const double r_d_tau_re = -u13*(u11*u32 + u24*u31) - u19*u30 - u34*(u18*u21 + u33*u8);
    const double r_d_tau_im = -u13*(u11*u31 - u24*u32) - u27*u30 - u34*(u21*u26 - u22*u33);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return PAPER_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return PAPER_OK;
}

paper_status paper_characteristic_on_axis(
    const paper_params *p,
    double omega,
    double tau,
    paper_on_axis *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
    const double u2 = 2.0*u1;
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
    const double u13 = 2.0*omega;
    const double u14 = 2.0*tau;
    const double r_value_re = -(k_t*k_t)*u7*u8 + omega*u6 - u0 + u10 + u4 - u7*(-k_t + l*mg);
    const double r_value_im = D*omega*u3 - u11 - u12;
    const double r_d_omega_re = 2.0*D*omega*tau*u3 + D*u5 - tau*u12 - u11*u14 - u13;
    const double r_d_omega_im = D*u3 - tau*u10 - u14*u4 - u2*u6;
    const double r_d_tau_re = 2.0*D*u0*u3 - omega*u12 - u11*u13;
    const double r_d_tau_im = -omega*u10 - 2.0*u0*u6 - u13*u4;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return PAPER_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return PAPER_OK;
}

paper_status paper_root_sensitivity(
    const paper_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    paper_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* output terms: 21 intermediate terms */
    const double u0 = 2.0*D;
    const double u1 = lambda_im*tau;
    const double u2 = lambda_re*tau;
    const double u3 = F*k_f*k_t*exp(u2)/(k_f + k_t);
    const double u4 = u3*sin(u1);
    const double u5 = -lambda_im*u0 - u4;
    const double u6 = 2.0*u1;
    const double u7 = 2.0*u2;
    const double u8 = 2.0*exp(u7);
    const double u9 = u8*cos(u6);
    const double u10 = u8*sin(u6);
    const double u11 = D*u6 - lambda_im*u9 - lambda_re*u10 + tau*u4;
    const double u12 = 2.0*P;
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
        return PAPER_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return PAPER_OK;
}

paper_status paper_zero_delay_polynomial(const paper_params *p, paper_quadratic *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
        return PAPER_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return PAPER_OK;
}

paper_status paper_static_boundary(const paper_params *p, double *P_static)
{
    paper_status status;
    if (p == NULL || P_static == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
        return PAPER_NONFINITE;
    }
    *P_static = r_P_static;
    return PAPER_OK;
}

paper_status paper_d_subdivision(
    const paper_params *p,
    double omega,
    double tau,
    paper_pd_point *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;

    /* output terms: 12 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = sin(u1);
    const double u3 = 2.0*(u2*u2);
    const double u4 = (1.0/J_A);
    const double u5 = -k_t + l*mg;
    const double u6 = (k_t*k_t);
    const double u7 = (1.0/(k_f + k_t));
    const double u8 = F*k_f*k_t*u7;
    const double u9 = u4*u5;
    const double u10 = u4*u6*u7;
    const double u11 = sin(2.0*u1);
    const double r_P_boundary = -u0*u3 + u0 - u10*u3 - u3*u9 + u4*u5 + u4*u6*u7 - u8*cos(u1);
    const double r_D_boundary = (u0*u11 + u10*u11 + u11*u9 - u2*u8)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return PAPER_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return PAPER_OK;
}

paper_status paper_hopf_coefficients(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_hopf *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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

    /* output terms: 235 intermediate terms */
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
    const double u16 = 2.0*u2;
    const double u17 = sin(u16);
    const double u18 = u11*u17 + u17*u6 + u17*u7;
    const double u19 = cos(u16);
    const double u20 = u19*u4;
    const double u21 = u11*u19 + u19*u7 + u20*u5;
    const double u22 = (1.0/((u18*u18) + (u21*u21)));
    const double u23 = u21*u22;
    const double u24 = u1*u8;
    const double u25 = D*omega_c;
    const double u26 = 4.0*k_t;
    const double u27 = u25*u26;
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
    const double u61 = u35*u44;
    const double u62 = u4*u61;
    const double u63 = 3.0*u60;
    const double u64 = u35*u48;
    const double u65 = u0*u64;
    const double u66 = u17*u42 + u17*u43 + u17*u47 + u17*u50 + u17*u53;
    const double u67 = u19*u39;
    const double u68 = u19*u44;
    const double u69 = u19*u48;
    const double u70 = u0*u20;
    const double u71 = u19*u43 + u41*u67 + u46*u68 + u49*u69 + u51*u70;
    const double u72 = (1.0/((u66*u66) + (u71*u71)));
    const double u73 = u40*u72;
    const double u74 = P*u73;
    const double u75 = u66*u74;
    const double u76 = 4.0*k_f*u61;
    const double u77 = u26*u64;
    const double u78 = u35*u52;
    const double u79 = 6.0*u78;
    const double u80 = 4.0*D*k_f*omega_c*u35*u40*u44*u71*u72 + 4.0*D*k_t*omega_c*u35*u40*u48*u71*u72 + 6.0*D*omega_c*u0*u35*u4*u40*u71*u72 + D*omega_c*u34*u35*u40*u71*u72 + D*omega_c*u35*u39*u40*u71*u72 + 3.0*F*J_A*k_f*u0*u1*u12*u15 + 3.0*F*J_A*k_t*u1*u12*u15*u4 + 6.0*J_A*P*k_f*k_t*u1*u18*u22 + 3.0*J_A*P*u0*u1*u18*u22 + 3.0*J_A*P*u1*u18*u22*u4 - u23*u24*u27 - u28*u31*u32 - u31*u32*u33 - u36*u75 - u38*u57 - u58*u75 - u59*u60 - u62*u63 - u63*u65 - u75*u76 - u75*u77 - u75*u79;
    const double u81 = F*u14*u15;
    const double u82 = u35*u8;
    const double u83 = J_A*k_t;
    const double u84 = u35*u83;
    const double u85 = P*u23;
    const double u86 = u26*u82;
    const double u87 = P*u30;
    const double u88 = 2.0*u35;
    const double u89 = u4*u88;
    const double u90 = u0*u88;
    const double u91 = u18*u22;
    const double u92 = u25*u86;
    const double u93 = D*u18*u29;
    const double u94 = omega_c*u93;
    const double u95 = 2.0*D*J_A*k_f*k_t*u1*u21*u22 + D*J_A*u0*u1*u21*u22 + D*J_A*u1*u21*u22*u4 - u0*u81*u82 - u4*u81*u84 - u85*u86 - u87*u89 - u87*u90 - u89*u94 - u90*u94 - u91*u92;
    const double u96 = u28*u93;
    const double u97 = u33*u93;
    const double u98 = u24*u91;
    const double u99 = omega_c*u31;
    const double u100 = -D*u9*u98 + F*J_A*k_f*u0*u12*u15*u35 + F*J_A*k_t*u12*u15*u35*u4 + 4.0*J_A*P*k_f*k_t*u18*u22*u35 + 2.0*J_A*P*u0*u18*u22*u35 + 2.0*J_A*P*u18*u22*u35*u4 + 2.0*omega_c*tau_c - u23*u92 - u89*u99 - u90*u99 - u96 - u97;
    const double u101 = (1.0/((u100*u100) + (u95*u95)));
    const double u102 = u100*u101;
    const double u103 = (1.0/(u8 + u83));
    const double u104 = k_f*u103;
    const double u105 = l*mg;
    const double u106 = 3.0*u81;
    const double u107 = 6.0*u8;
    const double u108 = 3.0*u87;
    const double u109 = u55*u56;
    const double u110 = F*u109;
    const double u111 = 3.0*u110;
    const double u112 = u71*u74;
    const double u113 = u25*u66*u73;
    const double u114 = -k_t*u1*u107*u85 + 2.0*tau_c*u104*u105 + u10*u103*u105 - u10*u104 - u106*u28*u83 - u106*u33*u8 - u108*u28 - u108*u33 + u109*u38 + u110*u59 + u111*u62 + u111*u65 + u112*u36 + u112*u58 + u112*u76 + u112*u77 + u112*u79 + u113*u36 + u113*u58 + u113*u76 + u113*u77 + u113*u79 - u27*u98 - u32*u96 - u32*u97;
    const double u115 = u101*u95;
    const double u116 = (J_A*J_A*J_A);
    const double u117 = (tau_c*tau_c*tau_c*tau_c*tau_c);
    const double u118 = u116*u117;
    const double u119 = 6.0*u118;
    const double u120 = u119*u34;
    const double u121 = (F*F);
    const double u122 = (alpha*alpha);
    const double u123 = J_A*u122;
    const double u124 = 6.0*u123;
    const double u125 = u124*u58;
    const double u126 = u124*u36;
    const double u127 = 24.0*u44;
    const double u128 = u122*u82;
    const double u129 = u127*u128;
    const double u130 = 24.0*u48;
    const double u131 = u122*u84;
    const double u132 = u130*u131;
    const double u133 = 36.0*u123;
    const double u134 = u133*u78;
    const double u135 = u121/(u125 + u126 + u129 + u132 + u134);
    const double u136 = u135*u4;
    const double u137 = 12.0*u118;
    const double u138 = u137*u44*u48;
    const double u139 = u135*u25;
    const double u140 = u119*u39;
    const double u141 = u0*u140;
    const double u142 = (P*P);
    const double u143 = u142*u37;
    const double u144 = u137*u34;
    const double u145 = u143*u144;
    const double u146 = u125*u3 + u126*u3 + u129*u3 + u132*u3 + u134*u3;
    const double u147 = u125*u13 + u126*u13 + u129*u13 + u13*u132 + u13*u134;
    const double u148 = (1.0/((u146*u146) + (u147*u147)));
    const double u149 = u146*u148;
    const double u150 = F*u142;
    const double u151 = k_t*u150;
    const double u152 = u137*u39;
    const double u153 = u151*u152;
    const double u154 = u120*u48;
    const double u155 = (F*F*F)*u148;
    const double u156 = u146*u155;
    const double u157 = u140*u44;
    const double u158 = u4*u44;
    const double u159 = u118*u150;
    const double u160 = 36.0*u159;
    const double u161 = u149*u160;
    const double u162 = u0*u48;
    const double u163 = u144*u37;
    const double u164 = (D*D);
    const double u165 = (omega_c*omega_c);
    const double u166 = u164*u165;
    const double u167 = u149*u166;
    const double u168 = F*k_t;
    const double u169 = u152*u168;
    const double u170 = F*u118;
    const double u171 = u158*u170;
    const double u172 = 36.0*u171;
    const double u173 = u162*u170;
    const double u174 = 36.0*u173;
    const double u175 = u125*u17 + u126*u17 + u129*u17 + u132*u17 + u134*u17;
    const double u176 = u124*u35*u67 + u126*u19 + 24.0*u128*u68 + 24.0*u131*u69 + u133*u35*u70;
    const double u177 = (1.0/((u175*u175) + (u176*u176)));
    const double u178 = (P*P*P)*u177;
    const double u179 = u175*u178;
    const double u180 = k_f*u127;
    const double u181 = u118*u179;
    const double u182 = k_t*u130;
    const double u183 = u120*u143;
    const double u184 = 3.0*u2;
    const double u185 = sin(u184);
    const double u186 = u125*u185 + u126*u185 + u129*u185 + u132*u185 + u134*u185;
    const double u187 = cos(u184);
    const double u188 = u125*u187 + u126*u187 + u129*u187 + u132*u187 + u134*u187;
    const double u189 = (1.0/((u186*u186) + (u188*u188)));
    const double u190 = u186*u189;
    const double u191 = u140*u151;
    const double u192 = (D*D*D);
    const double u193 = (omega_c*omega_c*omega_c);
    const double u194 = 36.0*u52;
    const double u195 = u175*u177;
    const double u196 = u140*u195;
    const double u197 = P*u166;
    const double u198 = P*u120;
    const double u199 = u166*u198;
    const double u200 = 18.0*u159;
    const double u201 = u190*u200;
    const double u202 = u144*u4;
    const double u203 = P*u121;
    const double u204 = u195*u203;
    const double u205 = u118*u127*u48;
    const double u206 = u0*u152;
    const double u207 = u118*u180;
    const double u208 = u195*u197;
    const double u209 = u118*u182;
    const double u210 = u118*u194;
    const double u211 = 12.0*D*F*P*k_f*omega_c*u116*u117*u188*u189*u34 + 12.0*D*F*P*k_t*omega_c*u116*u117*u188*u189*u39 + 36.0*D*F*P*omega_c*u0*u116*u117*u188*u189*u48 + 36.0*D*F*P*omega_c*u116*u117*u188*u189*u4*u44 + 24.0*D*k_f*omega_c*u116*u117*u142*u176*u177*u44 + 24.0*D*k_t*omega_c*u116*u117*u142*u176*u177*u48 + 12.0*D*omega_c*u0*u116*u117*u121*u176*u177*u39 + 36.0*D*omega_c*u0*u116*u117*u142*u176*u177*u4 + 12.0*D*omega_c*u116*u117*u121*u176*u177*u34*u4 + 24.0*D*omega_c*u116*u117*u121*u176*u177*u44*u48 + 6.0*D*omega_c*u116*u117*u142*u176*u177*u34 + 6.0*D*omega_c*u116*u117*u142*u176*u177*u39 + 6.0*F*k_f*u116*u117*u164*u165*u186*u189*u34 + 6.0*F*k_t*u116*u117*u164*u165*u186*u189*u39 + 18.0*F*u0*u116*u117*u164*u165*u186*u189*u48 + 18.0*F*u116*u117*u164*u165*u186*u189*u4*u44 + 24.0*k_f*u116*u117*u176*u177*u192*u193*u44 + 24.0*k_t*u116*u117*u176*u177*u192*u193*u48 + 36.0*u0*u116*u117*u176*u177*u192*u193*u4 + 6.0*u116*u117*u176*u177*u192*u193*u34 + 6.0*u116*u117*u176*u177*u192*u193*u39 - u120*u136*u25 - u120*u179 - u138*u139 - u139*u141 - u140*u179 - u145*u149 - u149*u153 - u154*u156 - u156*u157 - u158*u161 - u158*u201 - u161*u162 - u162*u201 - u163*u167 - u167*u169 - u167*u172 - u167*u174 - u180*u181 - u181*u182 - u181*u194 - u183*u190 - u190*u191 - u195*u199 - u196*u197 - u202*u204 - u204*u205 - u204*u206 - u207*u208 - u208*u209 - u208*u210;
    const double u212 = 3.0*u1*u105/(u107 + 6.0*u83);
    const double u213 = P*u135;
    const double u214 = u147*u148;
    const double u215 = u147*u155;
    const double u216 = u160*u214;
    const double u217 = u166*u214;
    const double u218 = 36.0*u217;
    const double u219 = u176*u178;
    const double u220 = u118*u219;
    const double u221 = u142*u25;
    const double u222 = u188*u189;
    const double u223 = P*u190*u25;
    const double u224 = u192*u193;
    const double u225 = u195*u221;
    const double u226 = u176*u177;
    const double u227 = u118*u195*u224;
    const double u228 = u200*u222;
    const double u229 = u203*u226;
    const double u230 = u121*u195*u25;
    const double u231 = u166*u222;
    const double u232 = u197*u226;
    const double u233 = 18.0*u231;
    const double u234 = -k_f*u212 - k_t*u212 + u120*u195*u221 + u120*u195*u224 + u120*u219 - u120*u231*u37 + u136*u198 + u138*u213 - u140*u168*u231 + u140*u197*u226 + u140*u219 + u141*u213 + u145*u214 + u153*u214 + u154*u215 + u157*u215 + u158*u216 + u158*u228 + u162*u216 + u162*u228 + u163*u217 + u163*u223 + u169*u217 + u169*u223 + u171*u218 - u171*u233 + u172*u223 + u173*u218 - u173*u233 + u174*u223 + u180*u220 + u180*u227 + u182*u220 + u182*u227 + u183*u222 + u191*u222 + u194*u220 + u194*u227 + u196*u221 + u196*u224 + u199*u226 + u202*u229 + u202*u230 + u205*u229 + u205*u230 + u206*u229 + u206*u230 + u207*u225 + u207*u232 + u209*u225 + u209*u232 + u210*u225 + u210*u232;
    const double r_re_gamma = u102*u80 + u114*u115;
    const double r_im_gamma = -u102*u114 + u115*u80;
    const double r_re_delta = u102*u211 + u115*u234;
    const double r_im_delta = -u102*u234 + u115*u211;
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return PAPER_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return PAPER_OK;
}

paper_status paper_hopf_coefficients_direct(
    const paper_params *p,
    double omega_c,
    double tau_c,
    paper_hopf_direct *out)
{
    paper_status status;
    if (p == NULL || out == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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

    /* output terms: 65 intermediate terms */
    const double u0 = 2.0*P;
    const double u1 = omega_c*tau_c;
    const double u2 = cos(u1);
    const double u3 = k_f + k_t;
    const double u4 = (1.0/u3);
    const double u5 = F*k_f*k_t;
    const double u6 = u4*u5;
    const double u7 = u2*u6;
    const double u8 = -u0 - u7;
    const double u9 = 2.0*u1;
    const double u10 = cos(u9);
    const double u11 = 2.0*omega_c;
    const double u12 = sin(u1);
    const double u13 = u12*u6;
    const double u14 = D*u9 + tau_c*u13 - u10*u11;
    const double u15 = sin(u9);
    const double u16 = -D + tau_c*u0 + tau_c*u7 + u11*u15;
    const double u17 = (1.0/((u14*u14) + (u16*u16)));
    const double u18 = u17*(-D*u11 - u13);
    const double u19 = P*u3;
    const double u20 = D*u3;
    const double u21 = omega_c*u20;
    const double u22 = u12*u21 + u19*u2 + u5;
    const double u23 = (u22*u22);
    const double u24 = -u12*u19 + u2*u21;
    const double u25 = 2.0*u24;
    const double u26 = -u24;
    const double u27 = u23 - (u24*u24);
    const double u28 = u23*u25 + u26*u27;
    const double u29 = -u22*u25*u26 + u22*u27;
    const double u30 = 2.0*(J_A*J_A*J_A)/((alpha*alpha)*(u3*u3*u3));
    const double u31 = u30*(-u12*u29 + u2*u28);
    const double u32 = k_f*u31 + k_t*u31;
    const double u33 = (tau_c*tau_c);
    const double u34 = J_A*u33;
    const double u35 = u34*u5;
    const double u36 = u2*u35;
    const double u37 = u10*u3;
    const double u38 = (omega_c*omega_c)*u34;
    const double u39 = u37*u38;
    const double u40 = l*mg;
    const double u41 = k_f*u40;
    const double u42 = k_t*u40;
    const double u43 = u33*(k_f*k_t - u41 - u42);
    const double u44 = u10*u43;
    const double u45 = u19*u34 + u36 - u39 + u44;
    const double u46 = u12*u35;
    const double u47 = u15*u3;
    const double u48 = u38*u47;
    const double u49 = u15*u43;
    const double u50 = u21*u34 + u46 - u48 + u49;
    const double u51 = (1.0/J_A);
    const double u52 = u4*u51;
    const double u53 = 4.0*u52;
    const double u54 = J_A*u9;
    const double u55 = u37*u54 + u46 - 2.0*u48 + 2.0*u49;
    const double u56 = J_A*tau_c*u20 + u36 - 2.0*u39 + 2.0*u44 - u47*u54;
    const double u57 = 2.0*u4*u51*(u10*u56 + u15*u55) - u53*(u10*u45 + u15*u50);
    const double u58 = 2.0*u4*u51*(u10*u55 - u15*u56) - u53*(u10*u50 - u15*u45);
    const double u59 = (1.0/((u57*u57) + (u58*u58)));
    const double u60 = u58*u59;
    const double u61 = u30*(u12*u28 + u2*u29);
    const double u62 = k_f*u61 + k_t*u61 - u41 - u42;
    const double u63 = u57*u59;
    const double u64 = u33*u52;
    const double r_re_gamma = u1*(u14*u17*u8 - u16*u18);
    const double r_im_gamma = omega_c + u1*(u14*u18 + u16*u17*u8);
    const double r_re_delta = u64*(u32*u60 + u62*u63);
    const double r_im_delta = u64*(u32*u63 - u60*u62);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return PAPER_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return PAPER_OK;
}

paper_status paper_scaled_rhs(
    const paper_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double tau,
    double *x_ddot)
{
    paper_status status;
    if (p == NULL || x_ddot == NULL) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!isfinite(v_2)) {
        return PAPER_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_INVALID_ARGUMENT;
    }
    status = paper_check_parameters(p);
    if (status != PAPER_OK) {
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
        return PAPER_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return PAPER_OK;
}
