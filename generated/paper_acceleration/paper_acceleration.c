/* generated from templates/model/MODEL.c.jinja — do not edit */
/**
 * @file paper_acceleration.c
 * @brief Closed forms of the balance model "paper_acceleration", printed from SymPy after CSE.
 */
#include "paper_acceleration.h"

#include <math.h>
#include <stddef.h>

paper_acceleration_status paper_acceleration_check_parameters(const paper_acceleration_params *p)
{
    if (p == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!isfinite(p->A)) {
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(p->J_A > 0.0)) { /* J_A > 0 */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(p->alpha > 0.0)) { /* alpha > 0 */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(p->mg > 0.0)) { /* m g > 0 */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(p->l > 0.0)) { /* l > 0 */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(p->k_t >= 0.0 && p->k_f >= 0.0)) { /* k_t >= 0 and k_f >= 0 */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(p->k_t + p->k_f > 0.0)) { /* k_t + k_f > 0 (r_0 = k_t/(k_f + k_t) defined) */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    if (!(fabs(p->A) < 1.0)) { /* |A| < 1 (stable essential spectrum) */
        return PAPER_ACCELERATION_INVALID_PARAMETER;
    }
    return PAPER_ACCELERATION_OK;
}

const char *paper_acceleration_status_message(paper_acceleration_status status)
{
    switch (status) {
    case PAPER_ACCELERATION_OK:
        return "success; every output is finite";
    case PAPER_ACCELERATION_INVALID_ARGUMENT:
        return "a NULL pointer, or a scalar argument outside its domain";
    case PAPER_ACCELERATION_INVALID_PARAMETER:
        return "the physical parameters have no meaning (paper_acceleration_check_parameters)";
    case PAPER_ACCELERATION_NONFINITE:
        return "the result overflowed or is undefined (division by zero) at this point";
    case PAPER_ACCELERATION_NO_SOLUTION:
        return "the requested quantity does not exist here (e.g. (36) below tau_c)";
    case PAPER_ACCELERATION_NO_CROSSING:
        return "no loss of stability for 0 < tau <= tau_max";
    case PAPER_ACCELERATION_BUFFER_TOO_SMALL:
        return "more crossings than the buffer holds (count says how many)";
    case PAPER_ACCELERATION_LIMIT_REACHED:
        return "more than PAPER_ACCELERATION_MAX_CROSSINGS crossings below tau_max";
    }
    return "unknown status";
}

paper_acceleration_status paper_acceleration_derived_parameters(
    const paper_acceleration_params *p,
    paper_acceleration_derived *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->F_r = r_F_r;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_frequency_coefficients(
    const paper_acceleration_params *p,
    double coefficients[9])
{
    paper_acceleration_status status;
    if (p == NULL || coefficients == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const double F_r = F*k_f*k_t*t0_1;

    /* output terms: 13 intermediate terms */
    const double u0 = (A*A);
    const double u1 = 4.0*c_ab;
    const double u2 = 4.0*A;
    const double u3 = P*u2;
    const double u4 = (D*D);
    const double u5 = 2.0*u0;
    const double u6 = (1.0/((A*A*A*A) - u5 + 1.0));
    const double u7 = (F_r*F_r);
    const double u8 = (P*P);
    const double u9 = 2.0*u8;
    const double u10 = (c_ab*c_ab);
    const double u11 = 2.0*u7;
    const double u12 = P*u11;
    const double r_c_0 = 1.0;
    const double r_c_1 = 0.0;
    const double r_c_2 = (-u1 - u3 + 2.0*u4)/(u0 - 1.0);
    const double r_c_3 = 0.0;
    const double r_c_4 = u6*(8.0*A*P*c_ab + 2.0*A*u7 + (D*D*D*D) - u0*u7 + 6.0*u0*u8 - u1*u4 - u10*u5 + 6.0*u10 - u3*u4 - u7 - u9);
    const double r_c_5 = 0.0;
    const double r_c_6 = u6*(4.0*A*P*u10 + 2.0*A*P*u7 + 2.0*A*c_ab*u7 - (P*P*P)*u2 + 4.0*(c_ab*c_ab*c_ab) - c_ab*u11 - u1*u8 - 2.0*u10*u4 - u12 - u4*u7 + 2.0*u4*u8);
    const double r_c_7 = 0.0;
    const double r_c_8 = u6*((P*P*P*P) + (c_ab*c_ab*c_ab*c_ab) - c_ab*u12 - u10*u7 - u10*u9 - u7*u8);
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4) && isfinite(r_c_5) && isfinite(r_c_6) && isfinite(r_c_7) && isfinite(r_c_8))) {
        return PAPER_ACCELERATION_NONFINITE;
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
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_elimination_coefficients(
    const paper_acceleration_params *p,
    double omega,
    double coefficients[4])
{
    paper_acceleration_status status;
    if (p == NULL || coefficients == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const double t0_0 = (1.0/J_A);
    const double t0_1 = (1.0/(k_f + k_t));
    const double c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const double F_r = F*k_f*k_t*t0_1;

    /* output terms: 10 intermediate terms */
    const double u0 = (P*P);
    const double u1 = (omega*omega);
    const double u2 = (omega*omega*omega*omega);
    const double u3 = (A*A)*u2;
    const double u4 = (D*D)*u1;
    const double u5 = F_r*P;
    const double u6 = F_r*u1;
    const double u7 = A*u6;
    const double u8 = 2.0*P;
    const double u9 = 2.0*A;
    const double r_e_0 = 8.0*A*P*u1 - 4.0*u0 - 4.0*u3 - 4.0*u4;
    const double r_e_1 = -4.0*u5 + 4.0*u7;
    const double r_e_2 = -4.0*A*P*u1 - (F_r*F_r) - c_ab*u1*u9 + c_ab*u8 + 2.0*u0 + u1*u8 - u2*u9 + 2.0*u3 + 2.0*u4;
    const double r_e_3 = F_r*c_ab + u5 + u6 - u7;
    if (!(isfinite(r_e_0) && isfinite(r_e_1) && isfinite(r_e_2) && isfinite(r_e_3))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    coefficients[2] = r_e_2;
    coefficients[3] = r_e_3;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_characteristic_function(
    const paper_acceleration_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    paper_acceleration_characteristic *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* output terms: 41 intermediate terms */
    const double u0 = (lambda_re*lambda_re);
    const double u1 = (lambda_im*lambda_im);
    const double u2 = (1.0/J_A);
    const double u3 = lambda_im*tau;
    const double u4 = 2.0*u3;
    const double u5 = cos(u4);
    const double u6 = lambda_re*tau;
    const double u7 = exp(-2.0*u6);
    const double u8 = u5*u7;
    const double u9 = P*u8;
    const double u10 = (1.0/(k_f + k_t));
    const double u11 = cos(u3);
    const double u12 = exp(-u6);
    const double u13 = F*k_f*k_t*u10;
    const double u14 = u12*u13;
    const double u15 = u11*u14;
    const double u16 = u7*sin(u4);
    const double u17 = lambda_im*u16;
    const double u18 = lambda_re*u8 + u17;
    const double u19 = D*u18;
    const double u20 = 2.0*lambda_re;
    const double u21 = u0 - u1;
    const double u22 = u17*u20 + u21*u8;
    const double u23 = A*u22;
    const double u24 = P*u16;
    const double u25 = sin(u3);
    const double u26 = u14*u25;
    const double u27 = lambda_im*u8;
    const double u28 = -lambda_re*u16 + u27;
    const double u29 = D*u28;
    const double u30 = -u16*u21 + u20*u27;
    const double u31 = A*u30;
    const double u32 = 2.0*tau;
    const double u33 = 2.0*lambda_im;
    const double u34 = 2.0*A;
    const double u35 = 2.0*P;
    const double u36 = lambda_im*u12;
    const double u37 = lambda_re*u12;
    const double u38 = 2.0*D;
    const double u39 = lambda_im*u21 + u0*u33;
    const double u40 = lambda_re*u21 - u1*u20;
    const double r_value_re = -(k_t*k_t)*u10*u2 + u0 - u1 + u15 + u19 - u2*(-k_t + l*mg) + u23 + u9;
    const double r_value_im = lambda_im*u20 - u24 - u26 + u29 + u31;
    const double r_d_lambda_re = 2.0*A*u18 + D*u5*u7 + 2.0*lambda_re - tau*u15 - u19*u32 - u23*u32 - u32*u9;
    const double r_d_lambda_im = -D*u16 + tau*u26 + u24*u32 + u28*u34 - u29*u32 - u31*u32 + u33;
    const double r_d_tau_re = -u13*(u11*u37 + u25*u36) - u18*u35 - u22*u38 - u34*(u16*u39 + u40*u8);
    const double r_d_tau_im = -u13*(u11*u36 - u25*u37) - u28*u35 - u30*u38 - u34*(-u16*u40 + u39*u8);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_characteristic_on_axis(
    const paper_acceleration_params *p,
    double omega,
    double tau,
    paper_acceleration_on_axis *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* output terms: 22 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = omega*tau;
    const double u2 = 2.0*u1;
    const double u3 = cos(u2);
    const double u4 = sin(u2);
    const double u5 = A*u0;
    const double u6 = u3*u5;
    const double u7 = (1.0/J_A);
    const double u8 = (1.0/(k_f + k_t));
    const double u9 = cos(u1);
    const double u10 = P*u4;
    const double u11 = D*u3;
    const double u12 = F*k_f*k_t*u8;
    const double u13 = u12*sin(u1);
    const double u14 = 2.0*omega;
    const double u15 = A*u14;
    const double u16 = 2.0*tau;
    const double u17 = P*u3;
    const double u18 = D*u4;
    const double u19 = u12*u9;
    const double u20 = (omega*omega*omega);
    const double u21 = 2.0*u0;
    const double r_value_re = D*omega*u4 + F*k_f*k_t*u8*u9 + P*u3 - (k_t*k_t)*u7*u8 - u0 - u6 - u7*(-k_t + l*mg);
    const double r_value_im = omega*u11 - u10 - u13 + u4*u5;
    const double r_d_omega_re = 2.0*A*tau*u0*u4 + 2.0*D*omega*tau*u3 + D*u4 - tau*u13 - u10*u16 - u14 - u15*u3;
    const double r_d_omega_im = -tau*u19 + u11 + u15*u4 - u16*u17 + u16*u6 - u18*u2;
    const double r_d_tau_re = 2.0*A*u20*u4 - omega*u13 - u10*u14 + u11*u21;
    const double r_d_tau_im = 2.0*A*u20*u3 - omega*u19 - u14*u17 - u18*u21;
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im) && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_root_sensitivity(
    const paper_acceleration_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    paper_acceleration_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double A = p->A;

    /* output terms: 24 intermediate terms */
    const double u0 = 2.0*D;
    const double u1 = 4.0*A*lambda_im;
    const double u2 = lambda_im*tau;
    const double u3 = lambda_re*tau;
    const double u4 = F*k_f*k_t*exp(u3)/(k_f + k_t);
    const double u5 = u4*sin(u2);
    const double u6 = -lambda_im*u0 - lambda_re*u1 - u5;
    const double u7 = 2.0*A;
    const double u8 = 2.0*u2;
    const double u9 = 2.0*u3;
    const double u10 = 2.0*exp(u9);
    const double u11 = u10*cos(u8);
    const double u12 = u10*sin(u8);
    const double u13 = D*u8 - lambda_im*u11 - lambda_im*u7 - lambda_re*u12 + tau*u5 + u1*u3;
    const double u14 = 2.0*P;
    const double u15 = u7*(-(lambda_im*lambda_im) + (lambda_re*lambda_re));
    const double u16 = u4*cos(u2);
    const double u17 = D*u9 - D + lambda_im*u12 - lambda_re*u11 - lambda_re*u7 + tau*u14 + tau*u15 + tau*u16;
    const double u18 = (1.0/((u13*u13) + (u17*u17)));
    const double u19 = lambda_re*u18;
    const double u20 = lambda_im*u18;
    const double u21 = -u13*u19 + u17*u20;
    const double u22 = -lambda_re*u0 - u14 - u15 - u16;
    const double u23 = u13*u20 + u17*u19;
    const double r_re_dlambda_dtau = -u21*u6 + u22*u23;
    const double r_im_dlambda_dtau = u21*u22 + u23*u6;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_zero_delay_polynomial(
    const paper_acceleration_params *p,
    paper_acceleration_quadratic *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* output terms: 3 intermediate terms */
    const double u0 = J_A*k_f;
    const double u1 = J_A*k_t;
    const double u2 = l*mg;
    const double r_c_2 = A + 1.0;
    const double r_c_1 = D;
    const double r_c_0 = (F*k_t*u0 + P*u0 + P*u1 + k_f*k_t - k_f*u2 - k_t*u2)/(u0 + u1);
    if (!(isfinite(r_c_2) && isfinite(r_c_1) && isfinite(r_c_0))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_static_boundary(
    const paper_acceleration_params *p,
    double *P_static)
{
    paper_acceleration_status status;
    if (p == NULL || P_static == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
        return PAPER_ACCELERATION_NONFINITE;
    }
    *P_static = r_P_static;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_d_subdivision(
    const paper_acceleration_params *p,
    double omega,
    double tau,
    paper_acceleration_pd_point *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
        return status;
    }
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double A = p->A;

    /* output terms: 10 intermediate terms */
    const double u0 = (omega*omega);
    const double u1 = (1.0/J_A);
    const double u2 = u1*(-k_t + l*mg);
    const double u3 = omega*tau;
    const double u4 = sin(u3);
    const double u5 = 2.0*(u4*u4);
    const double u6 = (1.0/(k_f + k_t));
    const double u7 = (k_t*k_t)*u1*u6;
    const double u8 = F*k_f*k_t*u6;
    const double u9 = sin(2.0*u3);
    const double r_P_boundary = A*u0 - u0*u5 + u0 - u2*u5 + u2 - u5*u7 + u7 - u8*cos(u3);
    const double r_D_boundary = (u0*u9 + u2*u9 - u4*u8 + u7*u9)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_hopf_coefficients(
    const paper_acceleration_params *p,
    double omega_c,
    double tau_c,
    paper_acceleration_hopf *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* output terms: 355 intermediate terms */
    const double u0 = J_A*k_f;
    const double u1 = (k_t*k_t);
    const double u2 = (tau_c*tau_c*tau_c);
    const double u3 = u1*u2;
    const double u4 = u0*u3;
    const double u5 = omega_c*tau_c;
    const double u6 = sin(u5);
    const double u7 = (k_f*k_f);
    const double u8 = (tau_c*tau_c);
    const double u9 = J_A*u8;
    const double u10 = u7*u9;
    const double u11 = u1*u9;
    const double u12 = 2.0*k_t;
    const double u13 = u12*u8;
    const double u14 = u0*u13;
    const double u15 = u10*u6 + u11*u6 + u14*u6;
    const double u16 = cos(u5);
    const double u17 = u10*u16 + u11*u16 + u14*u16;
    const double u18 = (1.0/((u15*u15) + (u17*u17)));
    const double u19 = F*u18;
    const double u20 = 4.0*u15*u19;
    const double u21 = J_A*k_t;
    const double u22 = u2*u7;
    const double u23 = u21*u22;
    const double u24 = P*k_t;
    const double u25 = 2.0*u5;
    const double u26 = sin(u25);
    const double u27 = u10*u26 + u11*u26 + u14*u26;
    const double u28 = cos(u25);
    const double u29 = u28*u7;
    const double u30 = u0*u28;
    const double u31 = u11*u28 + u13*u30 + u29*u9;
    const double u32 = (1.0/((u27*u27) + (u31*u31)));
    const double u33 = u0*u32;
    const double u34 = u27*u33;
    const double u35 = 8.0*u2;
    const double u36 = J_A*u32;
    const double u37 = u27*u36;
    const double u38 = 4.0*P*u37;
    const double u39 = 6.0*u0;
    const double u40 = D*omega_c;
    const double u41 = k_t*u40;
    const double u42 = u2*u32*u39*u41;
    const double u43 = u31*u36;
    const double u44 = D*u43;
    const double u45 = u22*u44;
    const double u46 = 3.0*omega_c;
    const double u47 = u3*u44;
    const double u48 = 4.0*u2;
    const double u49 = u34*u48;
    const double u50 = (omega_c*omega_c);
    const double u51 = A*u50;
    const double u52 = k_t*u51;
    const double u53 = A*u37;
    const double u54 = 2.0*u50;
    const double u55 = u53*u54;
    const double u56 = (J_A*J_A);
    const double u57 = (tau_c*tau_c*tau_c*tau_c*tau_c)*u56;
    const double u58 = 2.0*u57;
    const double u59 = (k_t*k_t*k_t*k_t);
    const double u60 = k_f*u59;
    const double u61 = u58*u60;
    const double u62 = (k_f*k_f*k_f*k_f);
    const double u63 = (tau_c*tau_c*tau_c*tau_c);
    const double u64 = u56*u63;
    const double u65 = u62*u64;
    const double u66 = u59*u64;
    const double u67 = (k_t*k_t*k_t);
    const double u68 = k_f*u67;
    const double u69 = 4.0*u64;
    const double u70 = u6*u69;
    const double u71 = (k_f*k_f*k_f);
    const double u72 = k_t*u71;
    const double u73 = 6.0*u64;
    const double u74 = u1*u7;
    const double u75 = u73*u74;
    const double u76 = u6*u65 + u6*u66 + u6*u75 + u68*u70 + u70*u72;
    const double u77 = u16*u69;
    const double u78 = u16*u65 + u16*u66 + u16*u75 + u68*u77 + u72*u77;
    const double u79 = F/((u76*u76) + (u78*u78));
    const double u80 = u76*u79;
    const double u81 = u12*u62;
    const double u82 = u57*u80;
    const double u83 = u67*u7;
    const double u84 = 6.0*u82;
    const double u85 = u1*u71;
    const double u86 = P*u62;
    const double u87 = u26*u69;
    const double u88 = u26*u65 + u26*u66 + u26*u75 + u68*u87 + u72*u87;
    const double u89 = u28*u62;
    const double u90 = u28*u69;
    const double u91 = u1*u29;
    const double u92 = u28*u66 + u64*u89 + u68*u90 + u72*u90 + u73*u91;
    const double u93 = (1.0/((u88*u88) + (u92*u92)));
    const double u94 = u58*u93;
    const double u95 = u88*u94;
    const double u96 = P*u59;
    const double u97 = u92*u94;
    const double u98 = u62*u97;
    const double u99 = u40*u59;
    const double u100 = P*u68;
    const double u101 = u57*u93;
    const double u102 = u101*u88;
    const double u103 = 8.0*u102;
    const double u104 = P*u72;
    const double u105 = u101*u92;
    const double u106 = 8.0*u105;
    const double u107 = u106*u40;
    const double u108 = u62*u95;
    const double u109 = u51*u59;
    const double u110 = 12.0*P;
    const double u111 = u110*u74;
    const double u112 = u103*u51;
    const double u113 = 12.0*u74;
    const double u114 = u113*u40;
    const double u115 = u113*u51;
    const double u116 = -u100*u103 - u102*u111 + u102*u115 - u103*u104 + u105*u114 + u107*u68 + u107*u72 + u108*u51 + u109*u95 + u112*u68 + u112*u72 + u20*u23 + u20*u4 + u22*u38 - u22*u55 + u24*u34*u35 + u3*u38 - u3*u55 - u31*u42 + u40*u98 - u45*u46 - u46*u47 - u49*u52 - u61*u80 - u81*u82 - u83*u84 - u84*u85 - u86*u95 - u95*u96 + u97*u99;
    const double u117 = u17*u19;
    const double u118 = u1*u63;
    const double u119 = u63*u7;
    const double u120 = u31*u33;
    const double u121 = D*u120;
    const double u122 = u12*u2;
    const double u123 = u120*u24;
    const double u124 = 4.0*u63;
    const double u125 = P*u43;
    const double u126 = 2.0*u119;
    const double u127 = 2.0*u118;
    const double u128 = k_t*omega_c;
    const double u129 = D*u34;
    const double u130 = u124*u128;
    const double u131 = 2.0*omega_c*u53;
    const double u132 = D*u37;
    const double u133 = omega_c*u132;
    const double u134 = u124*u52;
    const double u135 = u126*u50;
    const double u136 = A*u43;
    const double u137 = u127*u50;
    const double u138 = A*u128*u49 - u0*u117*u118 - u117*u119*u21 + u120*u134 + u121*u122 - u123*u124 - u125*u126 - u125*u127 - u126*u133 - u127*u133 - u129*u130 + u131*u22 + u131*u3 + u135*u136 + u136*u137 + u45 + u47;
    const double u139 = u132*u22;
    const double u140 = u132*u3;
    const double u141 = omega_c*u44;
    const double u142 = 4.0*A*J_A*k_f*k_t*omega_c*u2*u31*u32 + 2.0*A*J_A*omega_c*u1*u2*u31*u32 + 2.0*A*J_A*omega_c*u2*u31*u32*u7 + F*J_A*k_f*u1*u15*u18*u63 + F*J_A*k_t*u15*u18*u63*u7 + 4.0*J_A*P*k_f*k_t*u27*u32*u63 + 2.0*J_A*P*u1*u27*u32*u63 + 2.0*J_A*P*u27*u32*u63*u7 + 2.0*omega_c*tau_c - u121*u130 - u122*u129 - u126*u141 - u127*u141 - u134*u34 - u135*u53 - u137*u53 - u139 - u140;
    const double u143 = (1.0/((u138*u138) + (u142*u142)));
    const double u144 = u142*u143;
    const double u145 = (1.0/(u0 + u21));
    const double u146 = k_f*tau_c*u145;
    const double u147 = l*mg;
    const double u148 = 4.0*u117;
    const double u149 = 4.0*u125;
    const double u150 = u136*u54;
    const double u151 = u78*u79;
    const double u152 = u151*u57;
    const double u153 = 6.0*u152;
    const double u154 = u103*u40;
    const double u155 = u106*u51;
    const double u156 = tau_c*u12*u145*u147 + u100*u106 + u102*u114 + u104*u106 + u105*u111 - u105*u115 + u108*u40 - u109*u97 - u12*u146 + u120*u48*u52 - u123*u35 - u139*u46 - u140*u46 + 2.0*u146*u147 - u148*u23 - u148*u4 - u149*u22 - u149*u3 + u150*u22 + u150*u3 + u151*u61 + u152*u81 + u153*u83 + u153*u85 + u154*u68 + u154*u72 - u155*u68 - u155*u72 - u27*u42 - u51*u98 + u86*u97 + u95*u99 + u96*u97;
    const double u157 = u138*u143;
    const double u158 = (J_A*J_A*J_A)*(tau_c*tau_c*tau_c*tau_c*tau_c*tau_c*tau_c*tau_c);
    const double u159 = 6.0*u158;
    const double u160 = u159*u59;
    const double u161 = (F*F);
    const double u162 = 6.0*u62;
    const double u163 = (alpha*alpha)*(tau_c*tau_c*tau_c*tau_c*tau_c*tau_c);
    const double u164 = J_A*u163;
    const double u165 = u162*u164;
    const double u166 = 6.0*u164;
    const double u167 = u166*u59;
    const double u168 = 24.0*u163;
    const double u169 = u168*u67;
    const double u170 = u0*u169;
    const double u171 = u168*u21*u71;
    const double u172 = 36.0*u164;
    const double u173 = u172*u74;
    const double u174 = u161/(u165 + u167 + u170 + u171 + u173);
    const double u175 = u174*u7;
    const double u176 = u160*u175;
    const double u177 = u158*u67*u71;
    const double u178 = u174*u177;
    const double u179 = 12.0*u178;
    const double u180 = u158*u162;
    const double u181 = u1*u174*u180;
    const double u182 = 12.0*u158;
    const double u183 = u182*u60;
    const double u184 = u165*u6 + u167*u6 + u170*u6 + u171*u6 + u173*u6;
    const double u185 = u16*u165 + u16*u167 + u16*u170 + u16*u171 + u16*u173;
    const double u186 = (1.0/((u184*u184) + (u185*u185)));
    const double u187 = (P*P);
    const double u188 = F*u187;
    const double u189 = u186*u188;
    const double u190 = u184*u189;
    const double u191 = u187*u62;
    const double u192 = k_t*u182;
    const double u193 = u191*u192;
    const double u194 = F*u186;
    const double u195 = u184*u194;
    const double u196 = u160*u71;
    const double u197 = (F*F*F)*u186;
    const double u198 = u184*u197;
    const double u199 = u180*u67;
    const double u200 = u158*u83;
    const double u201 = 36.0*u200;
    const double u202 = u158*u85;
    const double u203 = 36.0*u202;
    const double u204 = k_f*u96;
    const double u205 = u204*u51;
    const double u206 = 24.0*u158;
    const double u207 = u195*u206;
    const double u208 = u52*u86;
    const double u209 = (omega_c*omega_c*omega_c*omega_c);
    const double u210 = (A*A);
    const double u211 = u209*u210;
    const double u212 = u195*u211;
    const double u213 = u192*u62;
    const double u214 = (D*D);
    const double u215 = u214*u50;
    const double u216 = u195*u215;
    const double u217 = P*u51;
    const double u218 = 72.0*u217;
    const double u219 = u195*u218;
    const double u220 = u165*u26 + u167*u26 + u170*u26 + u171*u26 + u173*u26;
    const double u221 = u166*u89 + u167*u28 + u169*u30 + u171*u28 + u172*u91;
    const double u222 = (1.0/((u220*u220) + (u221*u221)));
    const double u223 = (P*P*P)*u222;
    const double u224 = u220*u223;
    const double u225 = u158*u224;
    const double u226 = 24.0*u225;
    const double u227 = u180*u222;
    const double u228 = u221*u227;
    const double u229 = u187*u40;
    const double u230 = u160*u222;
    const double u231 = u221*u230;
    const double u232 = k_f*u160;
    const double u233 = 3.0*u5;
    const double u234 = sin(u233);
    const double u235 = u165*u234 + u167*u234 + u170*u234 + u171*u234 + u173*u234;
    const double u236 = cos(u233);
    const double u237 = u165*u236 + u167*u236 + u170*u236 + u171*u236 + u173*u236;
    const double u238 = (1.0/((u235*u235) + (u237*u237)));
    const double u239 = u188*u238;
    const double u240 = u235*u239;
    const double u241 = k_t*u180;
    const double u242 = F*u238;
    const double u243 = u237*u242;
    const double u244 = u182*u243;
    const double u245 = u204*u40;
    const double u246 = u41*u86;
    const double u247 = (A*A*A)*(omega_c*omega_c*omega_c*omega_c*omega_c*omega_c);
    const double u248 = u220*u227;
    const double u249 = u230*u247;
    const double u250 = (omega_c*omega_c*omega_c);
    const double u251 = (D*D*D)*u250;
    const double u252 = u230*u251;
    const double u253 = 36.0*u74;
    const double u254 = u221*u222;
    const double u255 = u158*u254;
    const double u256 = 12.0*u255;
    const double u257 = u256*u86;
    const double u258 = A*D*u250;
    const double u259 = u258*u96;
    const double u260 = u255*u68;
    const double u261 = 24.0*u260;
    const double u262 = u255*u72;
    const double u263 = 24.0*u262;
    const double u264 = A*u209;
    const double u265 = u214*u264;
    const double u266 = u220*u230;
    const double u267 = u191*u51;
    const double u268 = u220*u222;
    const double u269 = u158*u268;
    const double u270 = 18.0*u269;
    const double u271 = u109*u187;
    const double u272 = D*(omega_c*omega_c*omega_c*omega_c*omega_c)*u210;
    const double u273 = u211*u270;
    const double u274 = 24.0*u247;
    const double u275 = u269*u68;
    const double u276 = u269*u72;
    const double u277 = P*u50;
    const double u278 = u214*u277;
    const double u279 = u159*u96;
    const double u280 = u215*u279;
    const double u281 = 24.0*u251;
    const double u282 = u281*u68;
    const double u283 = 18.0*u200;
    const double u284 = 18.0*u202;
    const double u285 = u161*u7;
    const double u286 = u285*u96;
    const double u287 = u182*u268;
    const double u288 = 24.0*u161*u177;
    const double u289 = P*u288;
    const double u290 = u1*u161;
    const double u291 = u287*u86;
    const double u292 = u243*u258;
    const double u293 = u100*u255;
    const double u294 = 48.0*u258;
    const double u295 = u104*u255;
    const double u296 = u235*u242;
    const double u297 = u182*u296;
    const double u298 = P*u40;
    const double u299 = u243*u298;
    const double u300 = 24.0*u265;
    const double u301 = u187*u51;
    const double u302 = 72.0*u301;
    const double u303 = u211*u296;
    const double u304 = 72.0*u211;
    const double u305 = u269*u304;
    const double u306 = u285*u99;
    const double u307 = u288*u40;
    const double u308 = u290*u62;
    const double u309 = u308*u40;
    const double u310 = u253*u255;
    const double u311 = u215*u296;
    const double u312 = 24.0*u215;
    const double u313 = u269*u312;
    const double u314 = u253*u269;
    const double u315 = P*u255;
    const double u316 = 72.0*u258*u74;
    const double u317 = u201*u296;
    const double u318 = u203*u296;
    const double u319 = u109*u285;
    const double u320 = u288*u51;
    const double u321 = u308*u51;
    const double u322 = 108.0*u74;
    const double u323 = u211*u322;
    const double u324 = P*u269;
    const double u325 = -u100*u305 - u100*u313 - u104*u305 - u104*u313 - u160*u224 - u176*u40 - u179*u40 - u180*u224 - u181*u40 - u183*u190 - u183*u212 - u183*u216 - u183*u292 - u190*u201 - u190*u203 - u193*u195 - u196*u198 - u198*u199 + u200*u219 - u201*u212 - u201*u216 - u201*u292 + u201*u299 + u202*u219 - u203*u212 - u203*u216 - u203*u292 + u203*u299 + u205*u207 + u205*u297 + u207*u208 + u208*u297 - u212*u213 - u213*u216 - u213*u292 + u217*u317 + u217*u318 + u220*u249 + u221*u252 - u225*u253 - u226*u68 - u226*u72 + u228*u229 + u228*u251 + u228*u272 + u229*u231 + u229*u261 + u229*u263 + u229*u310 + u231*u272 - u232*u240 - u232*u303 + u232*u311 - u240*u241 - u240*u283 - u240*u284 - u241*u303 + u241*u311 + u244*u245 + u244*u246 + u247*u248 + u247*u314 + u248*u265 - u248*u278 + u251*u310 + u254*u307 + u255*u282 - u256*u259 + u256*u306 + u256*u309 - u257*u258 + u261*u272 + u262*u281 + u263*u272 + u265*u266 + u265*u314 + u267*u270 - u268*u280 - u268*u289 + u268*u320 + u269*u301*u322 + u270*u271 + u272*u310 - u273*u86 - u273*u96 + u274*u275 + u274*u276 + u275*u300 + u275*u302 + u276*u300 + u276*u302 - u278*u314 - u283*u303 + u283*u311 - u284*u303 + u284*u311 - u286*u287 + u287*u319 + u287*u321 - u290*u291 - u293*u294 - u294*u295 - u315*u316 - u323*u324;
    const double u326 = 3.0*u147*u8/(6.0*u21 + u39);
    const double u327 = u185*u189;
    const double u328 = u185*u194;
    const double u329 = u185*u197;
    const double u330 = 36.0*u327;
    const double u331 = u206*u328;
    const double u332 = u183*u328;
    const double u333 = u211*u328;
    const double u334 = u215*u328;
    const double u335 = u218*u328;
    const double u336 = u221*u223;
    const double u337 = u158*u336;
    const double u338 = 24.0*u337;
    const double u339 = u237*u239;
    const double u340 = 24.0*u275;
    const double u341 = 24.0*u276;
    const double u342 = u214*u228;
    const double u343 = 18.0*u255;
    const double u344 = u211*u343;
    const double u345 = u247*u255;
    const double u346 = 24.0*u345;
    const double u347 = 18.0*u339;
    const double u348 = u258*u296;
    const double u349 = u269*u294;
    const double u350 = u255*u301;
    const double u351 = u211*u243;
    const double u352 = u215*u243;
    const double u353 = u217*u243;
    const double u354 = P*u181 - k_f*u326 - k_t*u326 - u100*u349 - u104*u349 + u110*u178 + u160*u336 + u175*u279 - u176*u51 - u179*u51 + u180*u336 - u181*u51 + u183*u327 - u183*u348 + u193*u328 + u196*u329 + u199*u329 + u200*u330 - u200*u335 + u200*u347 + u201*u333 + u201*u334 - u201*u348 - u201*u353 + u202*u330 - u202*u335 + u202*u347 + u203*u333 + u203*u334 - u203*u348 - u203*u353 - u205*u244 - u205*u331 - u208*u244 - u208*u331 + u211*u332 + u213*u333 + u213*u334 - u213*u348 + u215*u332 + u220*u252 - u221*u249 - u228*u247 + u229*u248 + u229*u266 + u229*u314 + u229*u340 + u229*u341 - u231*u265 + u232*u339 + u232*u351 - u232*u352 + u241*u339 + u241*u351 - u241*u352 + u245*u297 + u246*u297 + u248*u251 + u248*u272 + u251*u314 + u253*u337 - u253*u345 + u254*u280 + u254*u289 - u254*u320 + u256*u286 - u256*u319 - u256*u321 + u257*u290 - u258*u291 - u259*u287 - u260*u300 - u262*u300 - u262*u302 - u264*u342 - u265*u310 + u266*u272 - u267*u343 + u268*u307 + u269*u282 - u271*u343 + u272*u314 + u272*u340 + u272*u341 + u276*u281 + u277*u342 + u278*u310 + u283*u351 - u283*u352 + u284*u351 - u284*u352 + u287*u306 + u287*u309 + u293*u304 + u293*u312 + u295*u304 + u295*u312 + u298*u317 + u298*u318 + u315*u323 - u316*u324 - u322*u350 + u338*u68 + u338*u72 + u344*u86 + u344*u96 - u346*u68 - u346*u72 - 72.0*u350*u68;
    const double r_re_gamma = u116*u144 + u156*u157;
    const double r_im_gamma = u116*u157 - u144*u156;
    const double r_re_delta = u144*u325 + u157*u354;
    const double r_im_delta = -u144*u354 + u157*u325;
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_hopf_coefficients_direct(
    const paper_acceleration_params *p,
    double omega_c,
    double tau_c,
    paper_acceleration_hopf_direct *out)
{
    paper_acceleration_status status;
    if (p == NULL || out == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* output terms: 67 intermediate terms */
    const double u0 = 2.0*omega_c;
    const double u1 = omega_c*tau_c;
    const double u2 = sin(u1);
    const double u3 = k_f + k_t;
    const double u4 = (1.0/u3);
    const double u5 = F*k_f*k_t;
    const double u6 = u4*u5;
    const double u7 = -D*u0 - u2*u6;
    const double u8 = 2.0*u1;
    const double u9 = cos(u8);
    const double u10 = -A*u0 + 2.0*D*omega_c*tau_c + F*k_f*k_t*tau_c*u2*u4 - u0*u9;
    const double u11 = 2.0*P;
    const double u12 = (omega_c*omega_c);
    const double u13 = A*u12;
    const double u14 = sin(u8);
    const double u15 = cos(u1);
    const double u16 = u15*u6;
    const double u17 = -D + tau_c*u11 - 2.0*tau_c*u13 + tau_c*u16 + u0*u14;
    const double u18 = (1.0/((u10*u10) + (u17*u17)));
    const double u19 = u17*u18;
    const double u20 = 2.0*A*u12 - u11 - u16;
    const double u21 = P*u3;
    const double u22 = D*omega_c;
    const double u23 = u15*u3;
    const double u24 = u2*u3;
    const double u25 = u13*u24 - u2*u21 + u22*u23;
    const double u26 = (u25*u25);
    const double u27 = -u13*u23 + u15*u21 + u22*u24 + u5;
    const double u28 = 2.0*u27;
    const double u29 = -u27;
    const double u30 = -u26 + (u27*u27);
    const double u31 = -u26*u28 + u29*u30;
    const double u32 = u25*u28*u29 + u25*u30;
    const double u33 = 2.0*(J_A*J_A*J_A)/((alpha*alpha)*(u3*u3*u3));
    const double u34 = u33*(u15*u32 - u2*u31);
    const double u35 = k_f*u34 + k_t*u34;
    const double u36 = (tau_c*tau_c);
    const double u37 = J_A*u3;
    const double u38 = D*u37;
    const double u39 = J_A*u36*u5;
    const double u40 = u2*u39;
    const double u41 = u12*u36;
    const double u42 = u14*u37;
    const double u43 = u41*u42;
    const double u44 = l*mg;
    const double u45 = k_f*u44 + k_t*u44;
    const double u46 = u36*(k_f*k_t - u45);
    const double u47 = u14*u46;
    const double u48 = omega_c*u36*u38 + u40 - u43 + u47;
    const double u49 = u15*u39;
    const double u50 = u37*u9;
    const double u51 = u41*u50;
    const double u52 = u46*u9;
    const double u53 = u37*(P*u36 - u13*u36) + u49 - u51 + u52;
    const double u54 = (1.0/J_A);
    const double u55 = u4*u54;
    const double u56 = 4.0*u55;
    const double u57 = tau_c*u38 - u42*u8 + u49 - 2.0*u51 + 2.0*u52;
    const double u58 = A*u37*u8 + u40 - 2.0*u43 + 2.0*u47 + u50*u8;
    const double u59 = 2.0*u4*u54*(u14*u58 + u57*u9) - u56*(u14*u48 + u53*u9);
    const double u60 = 2.0*u4*u54*(-u14*u57 + u58*u9) - u56*(-u14*u53 + u48*u9);
    const double u61 = (1.0/((u59*u59) + (u60*u60)));
    const double u62 = u60*u61;
    const double u63 = u33*(u15*u31 + u2*u32);
    const double u64 = k_f*u63 + k_t*u63 + u45;
    const double u65 = u59*u61;
    const double u66 = u36*u55;
    const double r_re_gamma = u1*(u10*u18*u20 - u19*u7);
    const double r_im_gamma = omega_c + u1*(u10*u18*u7 + u19*u20);
    const double r_re_delta = -u66*(u35*u62 + u64*u65);
    const double r_im_delta = -u66*(u35*u65 - u62*u64);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return PAPER_ACCELERATION_OK;
}

paper_acceleration_status paper_acceleration_scaled_rhs(
    const paper_acceleration_params *p,
    double x_0,
    double x_1,
    double x_2,
    double v_2,
    double w_2,
    double tau,
    double *x_ddot)
{
    paper_acceleration_status status;
    if (p == NULL || x_ddot == NULL) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(v_2)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!isfinite(w_2)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return PAPER_ACCELERATION_INVALID_ARGUMENT;
    }
    status = paper_acceleration_check_parameters(p);
    if (status != PAPER_ACCELERATION_OK) {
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
    const double A = p->A;

    /* output terms: 6 intermediate terms */
    const double u0 = (tau*tau);
    const double u1 = k_f + k_t;
    const double u2 = (1.0/u1);
    const double u3 = k_f*k_t;
    const double u4 = l*mg*sin(x_0);
    const double u5 = alpha*tanh(J_A*u2*(A*u1*w_2 + D*tau*u1*v_2 + F*u0*u3*x_1 + P*u0*u1*x_2)/(alpha*u0));
    const double r_x_ddot = -u0*u2*(-k_f*u4 + k_f*u5 - k_t*u4 + k_t*u5 + u3*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return PAPER_ACCELERATION_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return PAPER_ACCELERATION_OK;
}
