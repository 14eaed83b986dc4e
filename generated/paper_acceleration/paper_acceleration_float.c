/* generated from derive/codegen/templates/model/MODEL.c.jinja — do not edit */
/**
 * @file paper_acceleration_float.c
 * @brief Closed forms of the balance model "paper_acceleration", printed from SymPy after CSE,
 *        and the binding of the runtime's root solving (hb_runtime.c) to them.
 */
#include "paper_acceleration_float.h"

#include <math.h>
#include <stddef.h>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && (__FINITE_MATH_ONLY__ > 0))
/* -ffast-math / -ffinite-math-only remove every isfinite() test: HB_OK would no longer mean
 * finite outputs.  The control fast path (paper_acceleration_control*.c) tests the bits instead
 * and may be built with them. */
#error "paper_acceleration_float.c needs IEEE semantics: compile without -ffast-math/-ffinite-math-only"
#endif

hb_status paper_acceleration_float_check_parameters(const paper_acceleration_float_params *p)
{
    if (p == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(p->k_t)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->mg)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->l)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->J_A)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->k_f)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->F)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->P)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->D)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->alpha)) {
        return HB_INVALID_PARAMETER;
    }
    if (!isfinite(p->A)) {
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
    if (!(fabsf(p->A) < 1.0f)) { /* |A| < 1 (stable essential spectrum) */
        return HB_INVALID_PARAMETER;
    }
    return HB_OK;
}

/* paper_acceleration_float_derived_parameters without its checks */
static hb_status paper_acceleration_float_derived_parameters_body(
    const paper_acceleration_float_params *p,
    paper_acceleration_float_derived *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;

    /* output terms: 3 intermediate terms */
    const float u0 = (1.0f/J_A);
    const float u1 = (1.0f/(k_f + k_t));
    const float u2 = k_t*u1;
    const float r_a = u0*(-k_t + l*mg);
    const float r_b = (k_t*k_t)*u0*u1;
    const float r_r_0 = u2;
    const float r_F_r = F*k_f*u2;
    if (!(isfinite(r_a) && isfinite(r_b) && isfinite(r_r_0) && isfinite(r_F_r))) {
        return HB_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->r_0 = r_r_0;
    out->F_r = r_F_r;
    return HB_OK;
}

hb_status paper_acceleration_float_derived_parameters(
    const paper_acceleration_float_params *p,
    paper_acceleration_float_derived *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_derived_parameters_body(p, out);
}

/* paper_acceleration_float_frequency_coefficients without its checks */
static hb_status paper_acceleration_float_frequency_coefficients_body(
    const paper_acceleration_float_params *p,
    float coefficients[9])
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 13 intermediate terms */
    const float u0 = (A*A);
    const float u1 = 4.0f*c_ab;
    const float u2 = 4.0f*A;
    const float u3 = P*u2;
    const float u4 = (D*D);
    const float u5 = 2.0f*u0;
    const float u6 = (1.0f/((A*A*A*A) - u5 + 1.0f));
    const float u7 = (F_r*F_r);
    const float u8 = (P*P);
    const float u9 = 2.0f*u8;
    const float u10 = (c_ab*c_ab);
    const float u11 = 2.0f*u7;
    const float u12 = P*u11;
    const float r_c_0 = 1.0f;
    const float r_c_1 = 0.0f;
    const float r_c_2 = (-u1 - u3 + 2.0f*u4)/(u0 - 1.0f);
    const float r_c_3 = 0.0f;
    const float r_c_4 = u6*(8.0f*A*P*c_ab + 2.0f*A*u7 + (D*D*D*D) - u0*u7 + 6.0f*u0*u8 - u1*u4 - u10*u5 + 6.0f*u10
        - u3*u4 - u7 - u9);
    const float r_c_5 = 0.0f;
    const float r_c_6 = u6*(4.0f*A*P*u10 + 2.0f*A*P*u7 + 2.0f*A*c_ab*u7 - (P*P*P)*u2 + 4.0f*(c_ab*c_ab*c_ab) - c_ab*u11
        - u1*u8 - 2.0f*u10*u4 - u12 - u4*u7 + 2.0f*u4*u8);
    const float r_c_7 = 0.0f;
    const float r_c_8 = u6*((P*P*P*P) + (c_ab*c_ab*c_ab*c_ab) - c_ab*u12 - u10*u7 - u10*u9 - u7*u8);
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4)
          && isfinite(r_c_5) && isfinite(r_c_6) && isfinite(r_c_7) && isfinite(r_c_8))) {
        return HB_NONFINITE;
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
    return HB_OK;
}

hb_status paper_acceleration_float_frequency_coefficients(
    const paper_acceleration_float_params *p,
    float coefficients[9])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_frequency_coefficients_body(p, coefficients);
}

/* paper_acceleration_float_elimination_coefficients without its checks */
static hb_status paper_acceleration_float_elimination_coefficients_body(
    const paper_acceleration_float_params *p,
    float omega,
    float coefficients[4])
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 10 intermediate terms */
    const float u0 = (P*P);
    const float u1 = (omega*omega);
    const float u2 = (omega*omega*omega*omega);
    const float u3 = (A*A)*u2;
    const float u4 = (D*D)*u1;
    const float u5 = F_r*P;
    const float u6 = F_r*u1;
    const float u7 = A*u6;
    const float u8 = 2.0f*P;
    const float u9 = 2.0f*A;
    const float r_e_0 = 8.0f*A*P*u1 - 4.0f*u0 - 4.0f*u3 - 4.0f*u4;
    const float r_e_1 = -4.0f*u5 + 4.0f*u7;
    const float r_e_2 = -4.0f*A*P*u1 - (F_r*F_r) - c_ab*u1*u9 + c_ab*u8 + 2.0f*u0 + u1*u8 - u2*u9 + 2.0f*u3 + 2.0f*u4;
    const float r_e_3 = F_r*c_ab + u5 + u6 - u7;
    if (!(isfinite(r_e_0) && isfinite(r_e_1) && isfinite(r_e_2) && isfinite(r_e_3))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    coefficients[2] = r_e_2;
    coefficients[3] = r_e_3;
    return HB_OK;
}

hb_status paper_acceleration_float_elimination_coefficients(
    const paper_acceleration_float_params *p,
    float omega,
    float coefficients[4])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_elimination_coefficients_body(p, omega, coefficients);
}

/* paper_acceleration_float_delay_coefficients without its checks */
static hb_status paper_acceleration_float_delay_coefficients_body(
    const paper_acceleration_float_params *p,
    float omega,
    float coefficients[6])
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 1 intermediate terms */
    const float u0 = (omega*omega);
    const float r_a_0_re = -c_ab - u0;
    const float r_a_0_im = 0.0f;
    const float r_a_1_re = F_r;
    const float r_a_1_im = 0.0f;
    const float r_a_2_re = -A*u0 + P;
    const float r_a_2_im = D*omega;
    if (!(isfinite(r_a_0_re) && isfinite(r_a_0_im) && isfinite(r_a_1_re) && isfinite(r_a_1_im)
          && isfinite(r_a_2_re) && isfinite(r_a_2_im))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_a_0_re;
    coefficients[1] = r_a_0_im;
    coefficients[2] = r_a_1_re;
    coefficients[3] = r_a_1_im;
    coefficients[4] = r_a_2_re;
    coefficients[5] = r_a_2_im;
    return HB_OK;
}

hb_status paper_acceleration_float_delay_coefficients(
    const paper_acceleration_float_params *p,
    float omega,
    float coefficients[6])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_delay_coefficients_body(p, omega, coefficients);
}

/* paper_acceleration_float_axis_polynomials without its checks */
static hb_status paper_acceleration_float_axis_polynomials_body(
    const paper_acceleration_float_params *p,
    float omega,
    float x,
    float parts[4])
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 4 intermediate terms */
    const float u0 = (omega*omega);
    const float u1 = (x*x);
    const float u2 = 2.0f*u1;
    const float u3 = D*omega;
    const float r_R0 = -A*u0*u2 + A*u0 + F_r*x + 2.0f*P*u1 - P - c_ab - u0;
    const float r_R1 = 2.0f*u3*x;
    const float r_I0 = u2*u3 - u3;
    const float r_I1 = 2.0f*A*u0*x - F_r - 2.0f*P*x;
    if (!(isfinite(r_R0) && isfinite(r_R1) && isfinite(r_I0) && isfinite(r_I1))) {
        return HB_NONFINITE;
    }
    parts[0] = r_R0;
    parts[1] = r_R1;
    parts[2] = r_I0;
    parts[3] = r_I1;
    return HB_OK;
}

hb_status paper_acceleration_float_axis_polynomials(
    const paper_acceleration_float_params *p,
    float omega,
    float x,
    float parts[4])
{
    hb_status status;
    if (p == NULL || parts == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_axis_polynomials_body(p, omega, x, parts);
}

/* paper_acceleration_float_characteristic_function without its checks */
static hb_status paper_acceleration_float_characteristic_function_body(
    const paper_acceleration_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    paper_acceleration_float_characteristic *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* output terms: 41 intermediate terms */
    const float u0 = (lambda_re*lambda_re);
    const float u1 = (lambda_im*lambda_im);
    const float u2 = (1.0f/J_A);
    const float u3 = lambda_im*tau;
    const float u4 = 2.0f*u3;
    const float u5 = cosf(u4);
    const float u6 = lambda_re*tau;
    const float u7 = expf(-2.0f*u6);
    const float u8 = u5*u7;
    const float u9 = P*u8;
    const float u10 = (1.0f/(k_f + k_t));
    const float u11 = cosf(u3);
    const float u12 = expf(-u6);
    const float u13 = F*k_f*k_t*u10;
    const float u14 = u12*u13;
    const float u15 = u11*u14;
    const float u16 = u7*sinf(u4);
    const float u17 = lambda_im*u16;
    const float u18 = lambda_re*u8 + u17;
    const float u19 = D*u18;
    const float u20 = 2.0f*lambda_re;
    const float u21 = u0 - u1;
    const float u22 = u17*u20 + u21*u8;
    const float u23 = A*u22;
    const float u24 = P*u16;
    const float u25 = sinf(u3);
    const float u26 = u14*u25;
    const float u27 = lambda_im*u8;
    const float u28 = -lambda_re*u16 + u27;
    const float u29 = D*u28;
    const float u30 = -u16*u21 + u20*u27;
    const float u31 = A*u30;
    const float u32 = 2.0f*tau;
    const float u33 = 2.0f*lambda_im;
    const float u34 = 2.0f*A;
    const float u35 = 2.0f*P;
    const float u36 = lambda_im*u12;
    const float u37 = lambda_re*u12;
    const float u38 = 2.0f*D;
    const float u39 = lambda_im*u21 + u0*u33;
    const float u40 = lambda_re*u21 - u1*u20;
    const float r_value_re = -(k_t*k_t)*u10*u2 + u0 - u1 + u15 + u19 - u2*(-k_t + l*mg) + u23 + u9;
    const float r_value_im = lambda_im*u20 - u24 - u26 + u29 + u31;
    const float r_d_lambda_re = 2.0f*A*u18 + D*u5*u7 + 2.0f*lambda_re - tau*u15 - u19*u32 - u23*u32 - u32*u9;
    const float r_d_lambda_im = -D*u16 + tau*u26 + u24*u32 + u28*u34 - u29*u32 - u31*u32 + u33;
    const float r_d_tau_re = -u13*(u11*u37 + u25*u36) - u18*u35 - u22*u38 - u34*(u16*u39 + u40*u8);
    const float r_d_tau_im = -u13*(u11*u36 - u25*u37) - u28*u35 - u30*u38 - u34*(-u16*u40 + u39*u8);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_lambda_re) && isfinite(r_d_lambda_im)
          && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return HB_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_lambda_re = r_d_lambda_re;
    out->d_lambda_im = r_d_lambda_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return HB_OK;
}

hb_status paper_acceleration_float_characteristic_function(
    const paper_acceleration_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    paper_acceleration_float_characteristic *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_characteristic_function_body(p, tau, lambda_re, lambda_im, out);
}

/* paper_acceleration_float_characteristic_on_axis without its checks */
static hb_status paper_acceleration_float_characteristic_on_axis_body(
    const paper_acceleration_float_params *p,
    float omega,
    float tau,
    hbf_on_axis *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* cos wt, sin wt, wt = omega*tau: 1 intermediate terms */
    const float t0_0 = omega*tau;
    const float cos_1wt = cosf(t0_0);
    const float sin_1wt = sinf(t0_0);

    /* harmonics cos(k wt), sin(k wt): parts of (cos wt + i sin wt)^k: 0 intermediate terms */
    const float cos_2wt = (cos_1wt*cos_1wt) - (sin_1wt*sin_1wt);
    const float sin_2wt = 2.0f*cos_1wt*sin_1wt;

    /* output terms: 16 intermediate terms */
    const float u0 = (omega*omega);
    const float u1 = A*u0;
    const float u2 = cos_2wt*u1;
    const float u3 = (1.0f/J_A);
    const float u4 = (1.0f/(k_f + k_t));
    const float u5 = P*sin_2wt;
    const float u6 = D*cos_2wt;
    const float u7 = F*k_f*k_t*u4;
    const float u8 = sin_1wt*u7;
    const float u9 = 2.0f*omega;
    const float u10 = A*u9;
    const float u11 = 2.0f*tau;
    const float u12 = 2.0f*P;
    const float u13 = D*u9;
    const float u14 = cos_1wt*u13 + 2.0f*sin_1wt*u1 - sin_1wt*u12;
    const float u15 = 2.0f*A*cos_1wt*u0 - cos_1wt*u12 - sin_1wt*u13 - u7;
    const float r_value_re = D*omega*sin_2wt + F*cos_1wt*k_f*k_t*u4 + P*cos_2wt - (k_t*k_t)*u3*u4 - u0 - u2 - u3*(-k_t
        + l*mg);
    const float r_value_im = omega*u6 + sin_2wt*u1 - u5 - u8;
    const float r_d_omega_re = 2.0f*A*sin_2wt*tau*u0 + 2.0f*D*cos_2wt*omega*tau + D*sin_2wt - cos_2wt*u10 - tau*u8
        - u11*u5 - u9;
    const float r_d_omega_im = -D*sin_2wt*tau*u9 - P*cos_2wt*u11 - cos_1wt*tau*u7 + sin_2wt*u10 + u11*u2 + u6;
    const float r_d_tau_re = omega*(cos_1wt*u14 + sin_1wt*u15);
    const float r_d_tau_im = omega*(cos_1wt*u15 - sin_1wt*u14);
    if (!(isfinite(r_value_re) && isfinite(r_value_im) && isfinite(r_d_omega_re) && isfinite(r_d_omega_im)
          && isfinite(r_d_tau_re) && isfinite(r_d_tau_im))) {
        return HB_NONFINITE;
    }
    out->value_re = r_value_re;
    out->value_im = r_value_im;
    out->d_omega_re = r_d_omega_re;
    out->d_omega_im = r_d_omega_im;
    out->d_tau_re = r_d_tau_re;
    out->d_tau_im = r_d_tau_im;
    return HB_OK;
}

hb_status paper_acceleration_float_characteristic_on_axis(
    const paper_acceleration_float_params *p,
    float omega,
    float tau,
    hbf_on_axis *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_characteristic_on_axis_body(p, omega, tau, out);
}

/* paper_acceleration_float_root_sensitivity without its checks */
static hb_status paper_acceleration_float_root_sensitivity_body(
    const paper_acceleration_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    float *re_dlambda_dtau,
    float *im_dlambda_dtau)
{
    const float k_t = p->k_t;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* |E| = e^{-Re lambda tau}: 0 intermediate terms */
    const float E_mod = expf(-lambda_re*tau);

    /* E = e^{-lambda tau} = E_re + i E_im: 1 intermediate terms */
    const float t1_0 = lambda_im*tau;
    const float E_re = E_mod*cosf(t1_0);
    const float E_im = -E_mod*sinf(t1_0);

    /* output terms: 25 intermediate terms */
    const float u0 = 2.0f*D;
    const float u1 = lambda_im*u0;
    const float u2 = 4.0f*A*lambda_im*lambda_re;
    const float u3 = (1.0f/(k_f + k_t));
    const float u4 = (E_im*E_im);
    const float u5 = (E_re*E_re);
    const float u6 = (1.0f/(u4 + u5));
    const float u7 = E_im*F*k_f*k_t*u3*u6 - u1 - u2;
    const float u8 = 2.0f*A;
    const float u9 = F*k_f*k_t*u3*u6;
    const float u10 = -u4 + u5;
    const float u11 = (1.0f/((u10*u10) + 4.0f*u4*u5));
    const float u12 = lambda_re*u11;
    const float u13 = 4.0f*E_im*E_re;
    const float u14 = lambda_im*u11;
    const float u15 = 2.0f*u10;
    const float u16 = -E_im*tau*u9 - lambda_im*u8 + tau*u1 + tau*u2 + u12*u13 - u14*u15;
    const float u17 = -(lambda_im*lambda_im) + (lambda_re*lambda_re);
    const float u18 = 2.0f*A*tau*u17 + 2.0f*D*lambda_re*tau - D + E_re*F*k_f*k_t*tau*u3*u6 + 2.0f*P*tau - lambda_re*u8
        - u12*u15 - u13*u14;
    const float u19 = (1.0f/((u16*u16) + (u18*u18)));
    const float u20 = lambda_re*u19;
    const float u21 = lambda_im*u19;
    const float u22 = -u16*u20 + u18*u21;
    const float u23 = -E_re*u9 - 2.0f*P - lambda_re*u0 - u17*u8;
    const float u24 = u16*u21 + u18*u20;
    const float r_re_dlambda_dtau = -u22*u7 + u23*u24;
    const float r_im_dlambda_dtau = u22*u23 + u24*u7;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return HB_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return HB_OK;
}

hb_status paper_acceleration_float_root_sensitivity(
    const paper_acceleration_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    float *re_dlambda_dtau,
    float *im_dlambda_dtau)
{
    hb_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_root_sensitivity_body(
        p, tau, lambda_re, lambda_im, re_dlambda_dtau, im_dlambda_dtau);
}

/* paper_acceleration_float_zero_delay_polynomial without its checks */
static hb_status paper_acceleration_float_zero_delay_polynomial_body(
    const paper_acceleration_float_params *p,
    paper_acceleration_float_quadratic *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* output terms: 3 intermediate terms */
    const float u0 = J_A*k_f;
    const float u1 = J_A*k_t;
    const float u2 = l*mg;
    const float r_c_2 = A + 1.0f;
    const float r_c_1 = D;
    const float r_c_0 = (F*k_t*u0 + P*u0 + P*u1 + k_f*k_t - k_f*u2 - k_t*u2)/(u0 + u1);
    if (!(isfinite(r_c_2) && isfinite(r_c_1) && isfinite(r_c_0))) {
        return HB_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return HB_OK;
}

hb_status paper_acceleration_float_zero_delay_polynomial(
    const paper_acceleration_float_params *p,
    paper_acceleration_float_quadratic *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_zero_delay_polynomial_body(p, out);
}

/* paper_acceleration_float_static_boundary without its checks */
static hb_status paper_acceleration_float_static_boundary_body(
    const paper_acceleration_float_params *p,
    float *P_static)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;

    /* output terms: 2 intermediate terms */
    const float u0 = (1.0f/(k_f + k_t));
    const float u1 = (1.0f/J_A);
    const float r_P_static = -F*k_f*k_t*u0 + (k_t*k_t)*u0*u1 + u1*(-k_t + l*mg);
    if (!(isfinite(r_P_static))) {
        return HB_NONFINITE;
    }
    *P_static = r_P_static;
    return HB_OK;
}

hb_status paper_acceleration_float_static_boundary(
    const paper_acceleration_float_params *p,
    float *P_static)
{
    hb_status status;
    if (p == NULL || P_static == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_static_boundary_body(p, P_static);
}

/* paper_acceleration_float_d_subdivision without its checks */
static hb_status paper_acceleration_float_d_subdivision_body(
    const paper_acceleration_float_params *p,
    float omega,
    float tau,
    paper_acceleration_float_pd_point *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float A = p->A;

    /* output terms: 10 intermediate terms */
    const float u0 = (omega*omega);
    const float u1 = (1.0f/J_A);
    const float u2 = u1*(-k_t + l*mg);
    const float u3 = omega*tau;
    const float u4 = sinf(u3);
    const float u5 = 2.0f*(u4*u4);
    const float u6 = (1.0f/(k_f + k_t));
    const float u7 = (k_t*k_t)*u1*u6;
    const float u8 = F*k_f*k_t*u6;
    const float u9 = sinf(2.0f*u3);
    const float r_P_boundary = A*u0 - u0*u5 + u0 - u2*u5 + u2 - u5*u7 + u7 - u8*cosf(u3);
    const float r_D_boundary = (u0*u9 + u2*u9 - u4*u8 + u7*u9)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return HB_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return HB_OK;
}

hb_status paper_acceleration_float_d_subdivision(
    const paper_acceleration_float_params *p,
    float omega,
    float tau,
    paper_acceleration_float_pd_point *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_d_subdivision_body(p, omega, tau, out);
}

/* paper_acceleration_float_hopf_coefficients without its checks */
static hb_status paper_acceleration_float_hopf_coefficients_body(
    const paper_acceleration_float_params *p,
    float omega_c,
    float tau_c,
    paper_acceleration_float_hopf *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const float k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const float t1_0 = omega_c*tau_c;
    const float cos_1Omega = cosf(t1_0);
    const float sin_1Omega = sinf(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms */
    const float cos_2Omega = (cos_1Omega*cos_1Omega) - (sin_1Omega*sin_1Omega);
    const float sin_2Omega = 2.0f*cos_1Omega*sin_1Omega;

    /* coefficient of R'(T_1) in the secular terms (31): 13 intermediate terms */
    const float t3_0 = D*tau_c;
    const float t3_1 = 2.0f*omega_c;
    const float t3_2 = t3_1*tau_c;
    const float t3_3 = A*sin_2Omega;
    const float t3_4 = (tau_c*tau_c);
    const float t3_5 = 2.0f*t3_4;
    const float t3_6 = P*t3_5;
    const float t3_7 = D*t3_1*t3_4;
    const float t3_8 = F*t3_4;
    const float t3_9 = k_t*t3_8;
    const float t3_10 = A*cos_2Omega;
    const float t3_11 = (omega_c*omega_c)*t3_5;
    const float t3_12 = (k_t*k_t)*t3_8/k_sum;
    const float rdot_re = cos_1Omega*t3_12 - cos_1Omega*t3_9 + cos_2Omega*t3_0 - cos_2Omega*t3_6 - sin_2Omega*t3_7
        + t3_10*t3_11 + t3_2*t3_3;
    const float rdot_im = -cos_2Omega*t3_7 - sin_1Omega*t3_12 + sin_1Omega*t3_9 - sin_2Omega*t3_0 + sin_2Omega*t3_6
        + t3_10*t3_2 - t3_11*t3_3 + t3_2;

    /* coefficient of mu_1 R (the linear part): 8 intermediate terms */
    const float t4_0 = 2.0f*tau_c;
    const float t4_1 = P*t4_0;
    const float t4_2 = D*omega_c*tau_c;
    const float t4_3 = F*t4_0;
    const float t4_4 = k_t*t4_3;
    const float t4_5 = t4_0/J_A;
    const float t4_6 = (k_t*k_t)/k_sum;
    const float t4_7 = t4_3*t4_6;
    const float mu_re = cos_1Omega*t4_4 - cos_1Omega*t4_7 + cos_2Omega*t4_1 + k_t*t4_5 - l*mg*t4_5 + sin_2Omega*t4_2
        - t4_5*t4_6;
    const float mu_im = cos_2Omega*t4_2 - sin_1Omega*t4_4 + sin_1Omega*t4_7 - sin_2Omega*t4_1;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 11 intermediate terms */
    const float t5_0 = (tau_c*tau_c);
    const float t5_1 = D*omega_c;
    const float t5_2 = A*(omega_c*omega_c);
    const float t5_3 = -P*sin_1Omega + cos_1Omega*t5_1 + sin_1Omega*t5_2;
    const float t5_4 = -t5_3;
    const float t5_5 = F*k_t*(k_sum - k_t)/k_sum + P*cos_1Omega - cos_1Omega*t5_2 + sin_1Omega*t5_1;
    const float t5_6 = 2.0f*t5_3*t5_5;
    const float t5_7 = -(t5_3*t5_3) + (t5_5*t5_5);
    const float t5_8 = cos_1Omega*t5_6 - sin_1Omega*t5_7;
    const float t5_9 = cos_1Omega*t5_7 + sin_1Omega*t5_6;
    const float t5_10 = (J_A*J_A)*t5_0;
    const float cubic_g_re = (1.0f/2.0f)*l*mg*t5_0/J_A;
    const float cubic_g_im = 0.0f;
    const float cubic_s_re = -t5_10*(-t5_4*t5_8 + t5_5*t5_9);
    const float cubic_s_im = -t5_10*(t5_4*t5_9 + t5_5*t5_8);

    /* coefficient of R^2 conj(R) (the cubic form): geometric + saturation / alpha^2: 1 intermediate terms */
    const float t6_0 = (1.0f/(alpha*alpha));
    const float cubic_re = cubic_g_re + cubic_s_re*t6_0;
    const float cubic_im = cubic_g_im + cubic_s_im*t6_0;

    /* denominator |R' coefficient|^2: 0 intermediate terms */
    const float rdot_mod2 = (rdot_im*rdot_im) + (rdot_re*rdot_re);

    /* output terms: 1 intermediate terms */
    const float u0 = (1.0f/rdot_mod2);
    const float r_re_gamma = u0*(-mu_im*rdot_im - mu_re*rdot_re);
    const float r_im_gamma = u0*(-mu_im*rdot_re + mu_re*rdot_im);
    const float r_re_delta = u0*(-cubic_im*rdot_im - cubic_re*rdot_re);
    const float r_im_delta = u0*(-cubic_im*rdot_re + cubic_re*rdot_im);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return HB_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return HB_OK;
}

hb_status paper_acceleration_float_hopf_coefficients(
    const paper_acceleration_float_params *p,
    float omega_c,
    float tau_c,
    paper_acceleration_float_hopf *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_hopf_coefficients_body(p, omega_c, tau_c, out);
}

/* paper_acceleration_float_hopf_coefficients_direct without its checks */
static hb_status paper_acceleration_float_hopf_coefficients_direct_body(
    const paper_acceleration_float_params *p,
    float omega_c,
    float tau_c,
    paper_acceleration_float_hopf *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const float k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const float t1_0 = omega_c*tau_c;
    const float cos_1Omega = cosf(t1_0);
    const float sin_1Omega = sinf(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms */
    const float cos_2Omega = (cos_1Omega*cos_1Omega) - (sin_1Omega*sin_1Omega);
    const float sin_2Omega = 2.0f*cos_1Omega*sin_1Omega;

    /* dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 25 intermediate terms */
    const float t3_0 = D*cos_2Omega;
    const float t3_1 = 2.0f*omega_c;
    const float t3_2 = A*t3_1;
    const float t3_3 = 2.0f*tau_c;
    const float t3_4 = P*t3_3;
    const float t3_5 = D*sin_2Omega;
    const float t3_6 = t3_1*tau_c;
    const float t3_7 = F*k_t;
    const float t3_8 = t3_7*tau_c;
    const float t3_9 = (omega_c*omega_c);
    const float t3_10 = A*t3_3*t3_9;
    const float t3_11 = (k_t*k_t);
    const float t3_12 = (1.0f/k_sum);
    const float t3_13 = F*t3_11*t3_12;
    const float t3_14 = t3_13*tau_c;
    const float t3_15 = omega_c*t3_7;
    const float t3_16 = omega_c*sin_1Omega;
    const float t3_17 = 4.0f*cos_1Omega;
    const float t3_18 = (omega_c*omega_c*omega_c);
    const float t3_19 = A*t3_18;
    const float t3_20 = sin_1Omega*t3_17;
    const float t3_21 = D*t3_9;
    const float t3_22 = (cos_1Omega*cos_1Omega);
    const float t3_23 = (sin_1Omega*sin_1Omega);
    const float t3_24 = 2.0f*t3_23;
    const float D_lambda_re = cos_1Omega*t3_14 - cos_1Omega*t3_8 + cos_2Omega*t3_10 - cos_2Omega*t3_4 + sin_2Omega*t3_2
        + t3_0 - t3_5*t3_6;
    const float D_lambda_im = cos_2Omega*t3_2 - sin_1Omega*t3_14 + sin_1Omega*t3_8 - sin_2Omega*t3_10 + sin_2Omega*t3_4
        - t3_0*t3_6 + t3_1 - t3_5;
    const float D_tau_re = -P*t3_16*t3_17 - sin_1Omega*t3_15 + t3_13*t3_16 + t3_19*t3_20 + 2.0f*t3_21*t3_22
        - t3_21*t3_24;
    const float D_tau_im = 2.0f*A*t3_18*t3_22 + F*cos_1Omega*omega_c*t3_11*t3_12 + 2.0f*P*omega_c*t3_23 - P*t3_1*t3_22
        - cos_1Omega*t3_15 - t3_19*t3_24 - t3_20*t3_21;

    /* resonant cubic C(q, q, conj q), q the critical eigenfunction: 141 intermediate terms */
    const float t4_0 = (tau_c*tau_c);
    const float t4_1 = (cos_1Omega*cos_1Omega*cos_1Omega*cos_1Omega);
    const float t4_2 = (P*P*P);
    const float t4_3 = (J_A*J_A)*t4_0/(alpha*alpha);
    const float t4_4 = 2.0f*t4_3;
    const float t4_5 = t4_2*t4_4;
    const float t4_6 = (sin_1Omega*sin_1Omega*sin_1Omega*sin_1Omega);
    const float t4_7 = (F*F*F);
    const float t4_8 = cos_1Omega*t4_7;
    const float t4_9 = (k_t*k_t*k_t);
    const float t4_10 = t4_4*t4_9;
    const float t4_11 = F*k_t;
    const float t4_12 = (cos_1Omega*cos_1Omega*cos_1Omega);
    const float t4_13 = (P*P);
    const float t4_14 = 6.0f*t4_3;
    const float t4_15 = t4_13*t4_14;
    const float t4_16 = t4_12*t4_15;
    const float t4_17 = (sin_1Omega*sin_1Omega*sin_1Omega);
    const float t4_18 = t4_11*t4_17;
    const float t4_19 = 4.0f*t4_3;
    const float t4_20 = D*t4_19;
    const float t4_21 = P*t4_20;
    const float t4_22 = omega_c*t4_21;
    const float t4_23 = t4_1*t4_4;
    const float t4_24 = (A*A*A)*(omega_c*omega_c*omega_c*omega_c*omega_c*omega_c);
    const float t4_25 = t4_4*t4_6;
    const float t4_26 = omega_c*t4_13;
    const float t4_27 = cos_1Omega*t4_17;
    const float t4_28 = t4_20*t4_27;
    const float t4_29 = sin_1Omega*t4_12;
    const float t4_30 = t4_20*t4_29;
    const float t4_31 = t4_11*t4_13;
    const float t4_32 = (sin_1Omega*sin_1Omega);
    const float t4_33 = t4_32*t4_4;
    const float t4_34 = cos_1Omega*t4_33;
    const float t4_35 = (cos_1Omega*cos_1Omega);
    const float t4_36 = t4_3*t4_35;
    const float t4_37 = 12.0f*t4_36;
    const float t4_38 = sin_1Omega*t4_11;
    const float t4_39 = t4_37*t4_38;
    const float t4_40 = D*omega_c;
    const float t4_41 = P*t4_40;
    const float t4_42 = (D*D);
    const float t4_43 = t4_23*t4_42;
    const float t4_44 = (omega_c*omega_c*omega_c*omega_c);
    const float t4_45 = A*t4_44;
    const float t4_46 = t4_25*t4_42;
    const float t4_47 = (omega_c*omega_c);
    const float t4_48 = A*t4_47;
    const float t4_49 = t4_15*t4_48;
    const float t4_50 = P*t4_14;
    const float t4_51 = (A*A);
    const float t4_52 = t4_44*t4_51;
    const float t4_53 = t4_50*t4_52;
    const float t4_54 = P*t4_47;
    const float t4_55 = (omega_c*omega_c*omega_c);
    const float t4_56 = (D*D*D)*t4_55;
    const float t4_57 = t4_19*t4_56;
    const float t4_58 = (F*F);
    const float t4_59 = (k_t*k_t);
    const float t4_60 = t4_58*t4_59;
    const float t4_61 = t4_35*t4_60;
    const float t4_62 = P*t4_60;
    const float t4_63 = (k_t*k_t*k_t*k_t*k_t*k_t)*t4_4/(k_sum*k_sum*k_sum);
    const float t4_64 = t4_14*t4_8;
    const float t4_65 = (1.0f/(k_sum*k_sum));
    const float t4_66 = (k_t*k_t*k_t*k_t*k_t)*t4_65;
    const float t4_67 = (k_t*k_t*k_t*k_t);
    const float t4_68 = (1.0f/k_sum);
    const float t4_69 = t4_67*t4_68;
    const float t4_70 = A*t4_55;
    const float t4_71 = t4_20*t4_70;
    const float t4_72 = 8.0f*t4_3;
    const float t4_73 = D*t4_70;
    const float t4_74 = P*t4_72*t4_73;
    const float t4_75 = t4_11*t4_12;
    const float t4_76 = 12.0f*t4_3;
    const float t4_77 = P*t4_48;
    const float t4_78 = t4_76*t4_77;
    const float t4_79 = cos_1Omega*sin_1Omega;
    const float t4_80 = t4_72*t4_79;
    const float t4_81 = t4_40*t4_60;
    const float t4_82 = (omega_c*omega_c*omega_c*omega_c*omega_c)*t4_51;
    const float t4_83 = t4_14*t4_52;
    const float t4_84 = t4_42*t4_47;
    const float t4_85 = t4_4*t4_84;
    const float t4_86 = cos_1Omega*t4_11;
    const float t4_87 = t4_19*t4_32;
    const float t4_88 = t4_77*t4_87;
    const float t4_89 = t4_11*t4_52;
    const float t4_90 = t4_32*t4_86;
    const float t4_91 = 10.0f*t4_3*t4_84;
    const float t4_92 = t4_14*t4_48;
    const float t4_93 = t4_48*t4_60;
    const float t4_94 = F*t4_59*t4_68;
    const float t4_95 = t4_65*t4_67;
    const float t4_96 = t4_58*t4_95;
    const float t4_97 = t4_35*t4_96;
    const float t4_98 = P*t4_58;
    const float t4_99 = t4_68*t4_9;
    const float t4_100 = t4_98*t4_99;
    const float t4_101 = t4_33*t4_95;
    const float t4_102 = t4_17*t4_94;
    const float t4_103 = t4_40*t4_96;
    const float t4_104 = t4_58*t4_99;
    const float t4_105 = t4_104*t4_40;
    const float t4_106 = 16.0f*t4_3*t4_79;
    const float t4_107 = t4_13*t4_94;
    const float t4_108 = sin_1Omega*t4_94;
    const float t4_109 = t4_108*t4_37;
    const float t4_110 = t4_12*t4_94;
    const float t4_111 = t4_48*t4_58;
    const float t4_112 = t4_111*t4_99;
    const float t4_113 = cos_1Omega*t4_94;
    const float t4_114 = t4_52*t4_94;
    const float t4_115 = sin_1Omega*t4_7;
    const float t4_116 = t4_19*t4_2;
    const float t4_117 = D*t4_23;
    const float t4_118 = D*t4_25;
    const float t4_119 = t4_17*t4_4;
    const float t4_120 = t4_21*t4_70;
    const float t4_121 = sin_1Omega*t4_36;
    const float t4_122 = 10.0f*t4_121;
    const float t4_123 = t4_76*t4_90;
    const float t4_124 = t4_19*t4_24;
    const float t4_125 = t4_115*t4_14;
    const float t4_126 = t4_19*t4_77;
    const float t4_127 = t4_19*t4_42;
    const float t4_128 = t4_127*t4_45;
    const float t4_129 = t4_27*t4_76;
    const float t4_130 = t4_13*t4_48;
    const float t4_131 = t4_29*t4_76;
    const float t4_132 = P*t4_52;
    const float t4_133 = t4_4*t4_40;
    const float t4_134 = t4_14*t4_32;
    const float t4_135 = t4_14*t4_84;
    const float t4_136 = t4_127*t4_54;
    const float t4_137 = 20.0f*t4_121*t4_77;
    const float t4_138 = t4_35*t4_85;
    const float t4_139 = t4_32*t4_76;
    const float t4_140 = t4_113*t4_139;
    const float cubic_re = -t4_1*t4_49 + t4_1*t4_5 + t4_1*t4_53 + t4_10*t4_8 - t4_100*t4_37 + t4_100*t4_87
        + t4_101*t4_111 - t4_101*t4_98 + t4_102*t4_22 - t4_102*t4_71 + t4_103*t4_80 - t4_105*t4_106 + t4_107*t4_34
        - t4_109*t4_41 + t4_109*t4_73 + t4_11*t4_16 + t4_110*t4_78 - t4_110*t4_83 - t4_110*t4_85 + t4_112*t4_37
        - t4_112*t4_87 - t4_113*t4_32*t4_91 - t4_113*t4_88 + t4_114*t4_34 - t4_16*t4_94 - t4_18*t4_22 + t4_18*t4_71
        - t4_23*t4_24 + t4_24*t4_25 + t4_26*t4_28 + t4_26*t4_30 + t4_27*t4_57 - t4_27*t4_74 + t4_28*t4_82 + t4_29*t4_57
        - t4_29*t4_74 + t4_30*t4_82 - t4_31*t4_34 - t4_33*t4_62 + t4_33*t4_93 - t4_34*t4_89 + t4_39*t4_41 - t4_39*t4_73
        - t4_43*t4_45 + t4_43*t4_54 + t4_45*t4_46 - t4_46*t4_54 + t4_49*t4_6 - t4_5*t4_6 + t4_50*t4_61 + t4_50*t4_97
        - t4_53*t4_6 - t4_61*t4_92 - t4_63*t4_8 + t4_64*t4_66 - t4_64*t4_69 - t4_75*t4_78 + t4_75*t4_83 + t4_75*t4_85
        + t4_80*t4_81 + t4_86*t4_88 + t4_90*t4_91 - t4_92*t4_97 - l*mg*t4_0/J_A;
    const float cubic_im = -omega_c*t4_104*t4_20*t4_35 - t4_1*t4_120 - t4_10*t4_115 + t4_100*t4_106 - t4_102*t4_126
        + t4_102*t4_135 - t4_103*t4_134 + t4_105*t4_139 - t4_106*t4_112 + t4_107*t4_119 + t4_107*t4_122 - t4_108*t4_138
        + t4_11*t4_137 - t4_110*t4_22 + t4_110*t4_71 + t4_114*t4_119 + t4_114*t4_122 + t4_115*t4_63 - t4_116*t4_27
        - t4_116*t4_29 + t4_117*t4_26 + t4_117*t4_82 - t4_118*t4_26 - t4_118*t4_82 - t4_119*t4_31 - t4_119*t4_89
        + t4_120*t4_6 - t4_122*t4_31 - t4_122*t4_89 - t4_123*t4_41 + t4_123*t4_73 + t4_124*t4_27 + t4_124*t4_29
        - t4_125*t4_66 + t4_125*t4_69 + t4_126*t4_18 + t4_128*t4_27 + t4_128*t4_29 + t4_129*t4_130 - t4_129*t4_132
        + t4_130*t4_131 - t4_131*t4_132 + t4_133*t4_61 + t4_133*t4_97 - t4_134*t4_81 - t4_135*t4_18 - t4_136*t4_27
        - t4_136*t4_29 - t4_137*t4_94 + t4_138*t4_38 + t4_140*t4_41 - t4_140*t4_73 + t4_22*t4_75 + t4_23*t4_56
        - t4_25*t4_56 + t4_48*t4_80*t4_96 - t4_62*t4_80 - t4_71*t4_75 + t4_80*t4_93 - t4_80*t4_95*t4_98;

    /* projection denominator 2 chi'(i Omega): 18 intermediate terms */
    const float t5_0 = D*cos_2Omega;
    const float t5_1 = 2.0f*tau_c;
    const float t5_2 = 4.0f*omega_c*tau_c;
    const float t5_3 = A*sin_2Omega;
    const float t5_4 = (tau_c*tau_c);
    const float t5_5 = 4.0f*t5_4;
    const float t5_6 = P*t5_5;
    const float t5_7 = D*sin_2Omega;
    const float t5_8 = omega_c*t5_5;
    const float t5_9 = 2.0f*F*t5_4;
    const float t5_10 = k_t*t5_9;
    const float t5_11 = cos_2Omega*t5_10;
    const float t5_12 = sin_2Omega*t5_10;
    const float t5_13 = A*cos_2Omega;
    const float t5_14 = (omega_c*omega_c)*t5_5;
    const float t5_15 = (k_t*k_t)*t5_9/k_sum;
    const float t5_16 = cos_1Omega*t5_15;
    const float t5_17 = sin_1Omega*t5_15;
    const float denominator_re = -cos_1Omega*t5_11 + cos_2Omega*t5_16 - cos_2Omega*t5_6 - sin_1Omega*t5_12
        + sin_2Omega*t5_17 + t5_0*t5_1 + t5_13*t5_14 + t5_2*t5_3 - t5_7*t5_8;
    const float denominator_im = cos_1Omega*t5_12 + (cos_2Omega*cos_2Omega)*t5_2 + cos_2Omega*t5_17 - sin_1Omega*t5_11
        + (sin_2Omega*sin_2Omega)*t5_2 - sin_2Omega*t5_16 + sin_2Omega*t5_6 - t5_0*t5_8 - t5_1*t5_7 + t5_13*t5_2
        - t5_14*t5_3;

    /* moduli |dD/dlambda|^2 and |2 chi'(i Omega)|^2: 0 intermediate terms */
    const float D_lambda_mod2 = (D_lambda_im*D_lambda_im) + (D_lambda_re*D_lambda_re);
    const float denominator_mod2 = (denominator_im*denominator_im) + (denominator_re*denominator_re);

    /* output terms: 2 intermediate terms */
    const float u0 = tau_c/D_lambda_mod2;
    const float u1 = (1.0f/denominator_mod2);
    const float r_re_gamma = u0*(-D_lambda_im*D_tau_im - D_lambda_re*D_tau_re);
    const float r_im_gamma = omega_c + u0*(D_lambda_im*D_tau_re - D_lambda_re*D_tau_im);
    const float r_re_delta = u1*(cubic_im*denominator_im + cubic_re*denominator_re);
    const float r_im_delta = u1*(cubic_im*denominator_re - cubic_re*denominator_im);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return HB_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return HB_OK;
}

hb_status paper_acceleration_float_hopf_coefficients_direct(
    const paper_acceleration_float_params *p,
    float omega_c,
    float tau_c,
    paper_acceleration_float_hopf *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_hopf_coefficients_direct_body(p, omega_c, tau_c, out);
}

/* paper_acceleration_float_steady_amplitude without its checks */
static hb_status paper_acceleration_float_steady_amplitude_body(
    float Re_gamma,
    float Re_Delta,
    float tau,
    float tau_c,
    float *rho)
{

    if (!(!(fabsf(Re_Delta) <= 0.0f))) { /* Re Delta = 0: degenerate Hopf point */
        return HB_INVALID_ARGUMENT;
    }

    if (!(-Re_gamma*(tau - tau_c)/Re_Delta >= 0.0f)) { /* no periodic solution on this side of tau_c */
        return HB_NO_SOLUTION;
    }

    /* output terms: 0 intermediate terms */
    const float r_rho = 2.0f*sqrtf(-Re_gamma*(tau - tau_c)/Re_Delta);
    if (!(isfinite(r_rho))) {
        return HB_NONFINITE;
    }
    *rho = r_rho;
    return HB_OK;
}

hb_status paper_acceleration_float_steady_amplitude(
    float Re_gamma,
    float Re_Delta,
    float tau,
    float tau_c,
    float *rho)
{
    if (rho == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(Re_gamma)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(Re_Delta)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    return paper_acceleration_float_steady_amplitude_body(Re_gamma, Re_Delta, tau, tau_c, rho);
}

/* paper_acceleration_float_delta_split without its checks */
static hb_status paper_acceleration_float_delta_split_body(
    const paper_acceleration_float_params *p,
    float omega_c,
    float tau_c,
    paper_acceleration_float_delta_parts *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float A = p->A;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const float k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const float t1_0 = omega_c*tau_c;
    const float cos_1Omega = cosf(t1_0);
    const float sin_1Omega = sinf(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 0 intermediate terms */
    const float cos_2Omega = (cos_1Omega*cos_1Omega) - (sin_1Omega*sin_1Omega);
    const float sin_2Omega = 2.0f*cos_1Omega*sin_1Omega;

    /* coefficient of R'(T_1) in the secular terms (31): 13 intermediate terms */
    const float t3_0 = D*tau_c;
    const float t3_1 = 2.0f*omega_c;
    const float t3_2 = t3_1*tau_c;
    const float t3_3 = A*sin_2Omega;
    const float t3_4 = (tau_c*tau_c);
    const float t3_5 = 2.0f*t3_4;
    const float t3_6 = P*t3_5;
    const float t3_7 = D*t3_1*t3_4;
    const float t3_8 = F*t3_4;
    const float t3_9 = k_t*t3_8;
    const float t3_10 = A*cos_2Omega;
    const float t3_11 = (omega_c*omega_c)*t3_5;
    const float t3_12 = (k_t*k_t)*t3_8/k_sum;
    const float rdot_re = cos_1Omega*t3_12 - cos_1Omega*t3_9 + cos_2Omega*t3_0 - cos_2Omega*t3_6 - sin_2Omega*t3_7
        + t3_10*t3_11 + t3_2*t3_3;
    const float rdot_im = -cos_2Omega*t3_7 - sin_1Omega*t3_12 + sin_1Omega*t3_9 - sin_2Omega*t3_0 + sin_2Omega*t3_6
        + t3_10*t3_2 - t3_11*t3_3 + t3_2;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 11 intermediate terms */
    const float t4_0 = (tau_c*tau_c);
    const float t4_1 = D*omega_c;
    const float t4_2 = A*(omega_c*omega_c);
    const float t4_3 = -P*sin_1Omega + cos_1Omega*t4_1 + sin_1Omega*t4_2;
    const float t4_4 = -t4_3;
    const float t4_5 = F*k_t*(k_sum - k_t)/k_sum + P*cos_1Omega - cos_1Omega*t4_2 + sin_1Omega*t4_1;
    const float t4_6 = 2.0f*t4_3*t4_5;
    const float t4_7 = -(t4_3*t4_3) + (t4_5*t4_5);
    const float t4_8 = cos_1Omega*t4_6 - sin_1Omega*t4_7;
    const float t4_9 = cos_1Omega*t4_7 + sin_1Omega*t4_6;
    const float t4_10 = (J_A*J_A)*t4_0;
    const float cubic_g_re = (1.0f/2.0f)*l*mg*t4_0/J_A;
    const float cubic_g_im = 0.0f;
    const float cubic_s_re = -t4_10*(-t4_4*t4_8 + t4_5*t4_9);
    const float cubic_s_im = -t4_10*(t4_4*t4_9 + t4_5*t4_8);

    /* denominator |R' coefficient|^2: 0 intermediate terms */
    const float rdot_mod2 = (rdot_im*rdot_im) + (rdot_re*rdot_re);

    /* output terms: 1 intermediate terms */
    const float u0 = (1.0f/rdot_mod2);
    const float r_re_delta_g = u0*(-cubic_g_im*rdot_im - cubic_g_re*rdot_re);
    const float r_im_delta_g = u0*(-cubic_g_im*rdot_re + cubic_g_re*rdot_im);
    const float r_re_delta_s = u0*(-cubic_s_im*rdot_im - cubic_s_re*rdot_re);
    const float r_im_delta_s = u0*(-cubic_s_im*rdot_re + cubic_s_re*rdot_im);
    if (!(isfinite(r_re_delta_g) && isfinite(r_im_delta_g) && isfinite(r_re_delta_s) && isfinite(r_im_delta_s))) {
        return HB_NONFINITE;
    }
    out->re_delta_g = r_re_delta_g;
    out->im_delta_g = r_im_delta_g;
    out->re_delta_s = r_re_delta_s;
    out->im_delta_s = r_im_delta_s;
    return HB_OK;
}

hb_status paper_acceleration_float_delta_split(
    const paper_acceleration_float_params *p,
    float omega_c,
    float tau_c,
    paper_acceleration_float_delta_parts *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_delta_split_body(p, omega_c, tau_c, out);
}

/* paper_acceleration_float_alpha_bautin without its checks */
static hb_status paper_acceleration_float_alpha_bautin_body(
    float Re_Delta_geometric,
    float Re_Delta_saturation,
    float *alpha_B)
{

    if (!(Re_Delta_geometric*Re_Delta_saturation < 0.0f)) { /* A B >= 0: Re Delta has one sign for every alpha */
        return HB_NO_SOLUTION;
    }

    /* output terms: 0 intermediate terms */
    const float r_alpha_B = sqrtf(-Re_Delta_saturation/Re_Delta_geometric);
    if (!(isfinite(r_alpha_B))) {
        return HB_NONFINITE;
    }
    *alpha_B = r_alpha_B;
    return HB_OK;
}

hb_status paper_acceleration_float_alpha_bautin(
    float Re_Delta_geometric,
    float Re_Delta_saturation,
    float *alpha_B)
{
    if (alpha_B == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(Re_Delta_geometric)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(Re_Delta_saturation)) {
        return HB_INVALID_ARGUMENT;
    }
    return paper_acceleration_float_alpha_bautin_body(
        Re_Delta_geometric, Re_Delta_saturation, alpha_B);
}

/* paper_acceleration_float_control_torque without its checks */
static hb_status paper_acceleration_float_control_torque_body(
    const paper_acceleration_float_params *p,
    float M_f_1,
    float phi_2,
    float dphi_2,
    float ddphi_2,
    float *Q)
{
    const float J_A = p->J_A;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* output terms: 0 intermediate terms */
    const float r_Q = alpha*tanhf(J_A*(A*ddphi_2 + D*dphi_2 + F*M_f_1 + P*phi_2)/alpha);
    if (!(isfinite(r_Q))) {
        return HB_NONFINITE;
    }
    *Q = r_Q;
    return HB_OK;
}

hb_status paper_acceleration_float_control_torque(
    const paper_acceleration_float_params *p,
    float M_f_1,
    float phi_2,
    float dphi_2,
    float ddphi_2,
    float *Q)
{
    hb_status status;
    if (p == NULL || Q == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(M_f_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(ddphi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_control_torque_body(p, M_f_1, phi_2, dphi_2, ddphi_2, Q);
}

/* paper_acceleration_float_foot_moment without its checks */
static hb_status paper_acceleration_float_foot_moment_body(
    const paper_acceleration_float_params *p,
    float varphi,
    float *M_f)
{
    const float k_t = p->k_t;
    const float k_f = p->k_f;

    /* output terms: 0 intermediate terms */
    const float r_M_f = k_f*k_t*varphi/(k_f + k_t);
    if (!(isfinite(r_M_f))) {
        return HB_NONFINITE;
    }
    *M_f = r_M_f;
    return HB_OK;
}

hb_status paper_acceleration_float_foot_moment(
    const paper_acceleration_float_params *p,
    float varphi,
    float *M_f)
{
    hb_status status;
    if (p == NULL || M_f == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(varphi)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_foot_moment_body(p, varphi, M_f);
}

/* paper_acceleration_float_plant_acceleration without its checks */
static hb_status paper_acceleration_float_plant_acceleration_body(
    const paper_acceleration_float_params *p,
    float varphi,
    float Q,
    float *phi_ddot)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;

    /* output terms: 1 intermediate terms */
    const float u0 = sinf(varphi);
    const float r_phi_ddot = (-Q*k_f - Q*k_t - k_f*k_t*varphi + k_f*l*mg*u0 + k_t*l*mg*u0)/(J_A*(k_f + k_t));
    if (!(isfinite(r_phi_ddot))) {
        return HB_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return HB_OK;
}

hb_status paper_acceleration_float_plant_acceleration(
    const paper_acceleration_float_params *p,
    float varphi,
    float Q,
    float *phi_ddot)
{
    hb_status status;
    if (p == NULL || phi_ddot == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(varphi)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(Q)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_plant_acceleration_body(p, varphi, Q, phi_ddot);
}

/* paper_acceleration_float_rhs without its checks */
static hb_status paper_acceleration_float_rhs_body(
    const paper_acceleration_float_params *p,
    float phi_0,
    float phi_1,
    float phi_2,
    float dphi_2,
    float ddphi_2,
    float *phi_ddot)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* output terms: 4 intermediate terms */
    const float u0 = (1.0f/(k_f + k_t));
    const float u1 = k_f*k_t;
    const float u2 = sinf(phi_0);
    const float u3 = alpha*tanhf(J_A*(A*ddphi_2 + D*dphi_2 + F*phi_1*u0*u1 + P*phi_2)/alpha);
    const float r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A;
    if (!(isfinite(r_phi_ddot))) {
        return HB_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return HB_OK;
}

hb_status paper_acceleration_float_rhs(
    const paper_acceleration_float_params *p,
    float phi_0,
    float phi_1,
    float phi_2,
    float dphi_2,
    float ddphi_2,
    float *phi_ddot)
{
    hb_status status;
    if (p == NULL || phi_ddot == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(ddphi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_rhs_body(p, phi_0, phi_1, phi_2, dphi_2, ddphi_2, phi_ddot);
}

/* paper_acceleration_float_rhs_jacobian without its checks */
static hb_status paper_acceleration_float_rhs_jacobian_body(
    const paper_acceleration_float_params *p,
    float phi_0,
    float phi_1,
    float phi_2,
    float dphi_2,
    float ddphi_2,
    paper_acceleration_float_rhs_derivatives *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* output terms: 13 intermediate terms */
    const float u0 = k_f*k_t;
    const float u1 = sinf(phi_0);
    const float u2 = (1.0f/(k_f + k_t));
    const float u3 = F*u2;
    const float u4 = tanhf(J_A*(A*ddphi_2 + D*dphi_2 + P*phi_2 + phi_1*u0*u3)/alpha);
    const float u5 = alpha*u4;
    const float u6 = u2/J_A;
    const float u7 = l*mg*cosf(phi_0);
    const float u8 = J_A*(1.0f - (u4*u4));
    const float u9 = u3*u8;
    const float u10 = P*u8;
    const float u11 = D*u8;
    const float u12 = A*u8;
    const float r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0);
    const float r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0);
    const float r_d_phi_1 = u6*(-(k_f*k_f)*k_t*u9 - k_f*(k_t*k_t)*u9);
    const float r_d_phi_2 = u6*(-k_f*u10 - k_t*u10);
    const float r_d_dphi_2 = u6*(-k_f*u11 - k_t*u11);
    const float r_d_ddphi_2 = u6*(-k_f*u12 - k_t*u12);
    if (!(isfinite(r_phi_ddot) && isfinite(r_d_phi_0) && isfinite(r_d_phi_1) && isfinite(r_d_phi_2)
          && isfinite(r_d_dphi_2) && isfinite(r_d_ddphi_2))) {
        return HB_NONFINITE;
    }
    out->phi_ddot = r_phi_ddot;
    out->d_phi_0 = r_d_phi_0;
    out->d_phi_1 = r_d_phi_1;
    out->d_phi_2 = r_d_phi_2;
    out->d_dphi_2 = r_d_dphi_2;
    out->d_ddphi_2 = r_d_ddphi_2;
    return HB_OK;
}

hb_status paper_acceleration_float_rhs_jacobian(
    const paper_acceleration_float_params *p,
    float phi_0,
    float phi_1,
    float phi_2,
    float dphi_2,
    float ddphi_2,
    paper_acceleration_float_rhs_derivatives *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(ddphi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_rhs_jacobian_body(p, phi_0, phi_1, phi_2, dphi_2, ddphi_2, out);
}

/* paper_acceleration_float_scaled_rhs without its checks */
static hb_status paper_acceleration_float_scaled_rhs_body(
    const paper_acceleration_float_params *p,
    float x_0,
    float x_1,
    float x_2,
    float v_2,
    float w_2,
    float tau,
    float *x_ddot)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* output terms: 6 intermediate terms */
    const float u0 = (tau*tau);
    const float u1 = k_f + k_t;
    const float u2 = (1.0f/u1);
    const float u3 = k_f*k_t;
    const float u4 = l*mg*sinf(x_0);
    const float u5 = alpha*tanhf(J_A*u2*(A*u1*w_2 + D*tau*u1*v_2 + F*u0*u3*x_1 + P*u0*u1*x_2)/(alpha*u0));
    const float r_x_ddot = -u0*u2*(-k_f*u4 + k_f*u5 - k_t*u4 + k_t*u5 + u3*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return HB_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return HB_OK;
}

hb_status paper_acceleration_float_scaled_rhs(
    const paper_acceleration_float_params *p,
    float x_0,
    float x_1,
    float x_2,
    float v_2,
    float w_2,
    float tau,
    float *x_ddot)
{
    hb_status status;
    if (p == NULL || x_ddot == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(v_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(w_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_scaled_rhs_body(p, x_0, x_1, x_2, v_2, w_2, tau, x_ddot);
}

/* paper_acceleration_float_scaled_rhs_jacobian without its checks */
static hb_status paper_acceleration_float_scaled_rhs_jacobian_body(
    const paper_acceleration_float_params *p,
    float x_0,
    float x_1,
    float x_2,
    float v_2,
    float w_2,
    float tau,
    paper_acceleration_float_scaled_rhs_derivatives *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;
    const float A = p->A;

    /* output terms: 30 intermediate terms */
    const float u0 = k_f*k_t;
    const float u1 = l*mg;
    const float u2 = u1*sinf(x_0);
    const float u3 = k_f + k_t;
    const float u4 = D*u3*v_2;
    const float u5 = (tau*tau);
    const float u6 = F*u0*x_1;
    const float u7 = P*u3*x_2;
    const float u8 = A*u3*w_2 + tau*u4 + u5*u6 + u5*u7;
    const float u9 = (1.0f/u3);
    const float u10 = (1.0f/alpha);
    const float u11 = J_A/u5;
    const float u12 = u10*u11*u9;
    const float u13 = tanhf(u12*u8);
    const float u14 = alpha*u13;
    const float u15 = k_f*u14 - k_f*u2 + k_t*u14 - k_t*u2 + u0*x_0;
    const float u16 = (1.0f/J_A);
    const float u17 = u16*u5*u9;
    const float u18 = u1*cosf(x_0);
    const float u19 = 1.0f - (u13*u13);
    const float u20 = k_f*u19;
    const float u21 = J_A*u20;
    const float u22 = F*u9;
    const float u23 = k_t*u19;
    const float u24 = J_A*u23;
    const float u25 = J_A*P;
    const float u26 = D/tau;
    const float u27 = A*u11;
    const float u28 = 2.0f*tau;
    const float u29 = alpha*(-2.0f*J_A*u10*u8*u9/(tau*tau*tau) + u12*(u28*u6 + u28*u7 + u4));
    const float r_x_ddot = -u15*u17;
    const float r_d_x_0 = -u17*(k_f*k_t - k_f*u18 - k_t*u18);
    const float r_d_x_1 = -u17*((k_f*k_f)*u22*u24 + (k_t*k_t)*u21*u22);
    const float r_d_x_2 = -u17*(u20*u25 + u23*u25);
    const float r_d_v_2 = -u17*(u21*u26 + u24*u26);
    const float r_d_w_2 = -u17*(u20*u27 + u23*u27);
    const float r_d_tau = -u15*u16*u28*u9 - u17*(u20*u29 + u23*u29);
    if (!(isfinite(r_x_ddot) && isfinite(r_d_x_0) && isfinite(r_d_x_1) && isfinite(r_d_x_2) && isfinite(r_d_v_2)
          && isfinite(r_d_w_2) && isfinite(r_d_tau))) {
        return HB_NONFINITE;
    }
    out->x_ddot = r_x_ddot;
    out->d_x_0 = r_d_x_0;
    out->d_x_1 = r_d_x_1;
    out->d_x_2 = r_d_x_2;
    out->d_v_2 = r_d_v_2;
    out->d_w_2 = r_d_w_2;
    out->d_tau = r_d_tau;
    return HB_OK;
}

hb_status paper_acceleration_float_scaled_rhs_jacobian(
    const paper_acceleration_float_params *p,
    float x_0,
    float x_1,
    float x_2,
    float v_2,
    float w_2,
    float tau,
    paper_acceleration_float_scaled_rhs_derivatives *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(v_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(w_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = paper_acceleration_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return paper_acceleration_float_scaled_rhs_jacobian_body(p, x_0, x_1, x_2, v_2, w_2, tau, out);
}

/* ---- the model as the runtime sees it: its closed forms behind const void *, the
 * parameters checked once by bound() ---- */

static hb_status model_frequency_coefficients(const void *p, float *c)
{
    return paper_acceleration_float_frequency_coefficients_body((const paper_acceleration_float_params *)p, c);
}

static hb_status model_elimination_coefficients(const void *p, float omega, float *e)
{
    return paper_acceleration_float_elimination_coefficients_body((const paper_acceleration_float_params *)p, omega, e);
}

static hb_status model_delay_coefficients(const void *p, float omega, float *a)
{
    return paper_acceleration_float_delay_coefficients_body((const paper_acceleration_float_params *)p, omega, a);
}

static hb_status model_axis_polynomials(const void *p, float omega, float x, float *parts)
{
    return paper_acceleration_float_axis_polynomials_body((const paper_acceleration_float_params *)p, omega, x, parts);
}

static hb_status model_on_axis(const void *p, float omega, float tau, hbf_on_axis *out)
{
    return paper_acceleration_float_characteristic_on_axis_body((const paper_acceleration_float_params *)p, omega,
        tau, out);
}

static hb_status model_root_sensitivity(const void *p, float tau, float lambda_re,
                                        float lambda_im, float *re, float *im)
{
    return paper_acceleration_float_root_sensitivity_body((const paper_acceleration_float_params *)p, tau, lambda_re,
        lambda_im, re, im);
}

static hb_status model_zero_delay(const void *p, float *c2, float *c1, float *c0)
{
    paper_acceleration_float_quadratic q;
    const hb_status status =
        paper_acceleration_float_zero_delay_polynomial_body((const paper_acceleration_float_params *)p, &q);
    if (status == HB_OK) {
        *c2 = q.c_2;
        *c1 = q.c_1;
        *c0 = q.c_0;
    }
    return status;
}

void paper_acceleration_float_model(const paper_acceleration_float_params *p, hbf_model *m)
{
    m->params = p;
    m->frequency_degree = PAPER_ACCELERATION_FLOAT_FREQUENCY_DEGREE;
    m->elimination_degree = PAPER_ACCELERATION_FLOAT_ELIMINATION_DEGREE;
    m->delay_degree = PAPER_ACCELERATION_FLOAT_DELAY_DEGREE;
    m->frequency_coefficients = model_frequency_coefficients;
    m->elimination_coefficients = model_elimination_coefficients;
    m->delay_coefficients = model_delay_coefficients;
    m->axis_polynomials = model_axis_polynomials;
    m->on_axis = model_on_axis;
    m->root_sensitivity = model_root_sensitivity;
    m->zero_delay = model_zero_delay;
}

/* The output pointers (outputs_valid) and the parameters checked, in this order, and bound:
 * HB_OK or the reason they cannot be used. */
static hb_status bound(const paper_acceleration_float_params *p, int outputs_valid, hbf_model *m)
{
    const hb_status status = outputs_valid ? paper_acceleration_float_check_parameters(p)
                                           : HB_INVALID_ARGUMENT;
    if (status == HB_OK) {
        paper_acceleration_float_model(p, m);
    }
    return status;
}

hb_status paper_acceleration_float_frequency_roots(const paper_acceleration_float_params *p,
    float omega[PAPER_ACCELERATION_FLOAT_MAX_FREQUENCIES], int *count)
{
    hbf_model m;
    const hb_status status = bound(p, omega != NULL && count != NULL, &m);
    return status != HB_OK ? status
        : hbf_frequency_roots(&m, omega, PAPER_ACCELERATION_FLOAT_MAX_FREQUENCIES, count);
}

hb_status paper_acceleration_float_unstable_roots_at_zero_delay(const paper_acceleration_float_params *p, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hbf_unstable_roots_at_zero_delay(&m, count);
}

hb_status paper_acceleration_float_crossings(const paper_acceleration_float_params *p, float tau_max,
    hbf_crossing *out, int capacity, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL && capacity >= 0
                                   && (out != NULL || capacity == 0), &m);
    return status != HB_OK ? status : hbf_crossings(&m, tau_max, out, capacity, count);
}

hb_status paper_acceleration_float_critical_delay(const paper_acceleration_float_params *p, float tau_max,
    hbf_crossing *critical)
{
    hbf_model m;
    const hb_status status = bound(p, critical != NULL, &m);
    return status != HB_OK ? status : hbf_critical_delay(&m, tau_max, critical);
}

hb_status paper_acceleration_float_unstable_root_count(const paper_acceleration_float_params *p, float tau, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hbf_unstable_root_count(&m, tau, count);
}

hb_status paper_acceleration_float_hopf_point(const paper_acceleration_float_params *p, float tau_max,
    paper_acceleration_float_hopf_result *out)
{
    hbf_crossing x;
    hbf_model m;
    paper_acceleration_float_hopf h;
    int n0 = 0;
    hb_status status = bound(p, out != NULL, &m);
    if (status == HB_OK) {
        status = hbf_first_instability(&m, tau_max, &x, &n0);
    }
    if (status == HB_OK) { /* omega > 0 and tau > 0, finite: the runtime's contract */
        status = paper_acceleration_float_hopf_coefficients_body(p, x.omega, x.tau, &h);
    }
    if (status != HB_OK) {
        return status;
    }
    out->tau_c = x.tau;
    out->omega_c = x.omega;
    out->re_gamma = h.re_gamma;
    out->im_gamma = h.im_gamma;
    out->re_delta = h.re_delta;
    out->im_delta = h.im_delta;
    out->supercritical = 0;
    if (h.re_delta < 0.0f) {
        out->supercritical = 1;
    }
    out->branch = x.branch;
    out->unstable_roots_at_zero_delay = n0;
    return HB_OK;
}

hb_status paper_acceleration_float_unstable_root_count_batch(const paper_acceleration_float_params *p, const float *tau,
    int n, int *count, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || tau == NULL || count == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = paper_acceleration_float_unstable_root_count(&p[i], tau[i], &count[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_INVALID_PARAMETER : HB_OK;
}

hb_status paper_acceleration_float_hopf_point_batch(const paper_acceleration_float_params *p, int n, float tau_max,
    paper_acceleration_float_hopf_result *out, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || out == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = paper_acceleration_float_hopf_point(&p[i], tau_max, &out[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_NO_CROSSING : HB_OK;
}
