/* generated from derive/codegen/templates/model/MODEL.c.jinja — do not edit */
/**
 * @file delays_2_3_3_float.c
 * @brief Closed forms of the balance model "delays_2_3_3", printed from SymPy after CSE,
 *        and the binding of the runtime's root solving (hb_runtime.c) to them.
 */
#include "delays_2_3_3_float.h"

#include <math.h>
#include <stddef.h>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && (__FINITE_MATH_ONLY__ > 0))
/* -ffast-math / -ffinite-math-only remove every isfinite() test: HB_OK would no longer mean
 * finite outputs.  The control fast path (delays_2_3_3_control*.c) tests the bits instead
 * and may be built with them. */
#error "delays_2_3_3_float.c needs IEEE semantics: compile without -ffast-math/-ffinite-math-only"
#endif

hb_status delays_2_3_3_float_check_parameters(const delays_2_3_3_float_params *p)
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
    return HB_OK;
}

/* delays_2_3_3_float_derived_parameters without its checks */
static hb_status delays_2_3_3_float_derived_parameters_body(
    const delays_2_3_3_float_params *p,
    delays_2_3_3_float_derived *out)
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

hb_status delays_2_3_3_float_derived_parameters(
    const delays_2_3_3_float_params *p,
    delays_2_3_3_float_derived *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_derived_parameters_body(p, out);
}

/* delays_2_3_3_float_frequency_coefficients without its checks */
static hb_status delays_2_3_3_float_frequency_coefficients_body(
    const delays_2_3_3_float_params *p,
    float coefficients[13])
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 24 intermediate terms */
    const float u0 = (D*D);
    const float u1 = 3.0f*u0;
    const float u2 = (D*D*D*D);
    const float u3 = (F_r*F_r);
    const float u4 = 2.0f*u3;
    const float u5 = (P*P);
    const float u6 = 3.0f*u5;
    const float u7 = (c_ab*c_ab);
    const float u8 = 12.0f*c_ab;
    const float u9 = u0*u8;
    const float u10 = (c_ab*c_ab*c_ab);
    const float u11 = 8.0f*u3;
    const float u12 = 18.0f*u7;
    const float u13 = (F_r*F_r*F_r*F_r);
    const float u14 = (P*P*P*P);
    const float u15 = 3.0f*u14;
    const float u16 = (c_ab*c_ab*c_ab*c_ab);
    const float u17 = u3*u5;
    const float u18 = 2.0f*(F_r*F_r*F_r);
    const float u19 = u0*u18;
    const float u20 = 12.0f*u10;
    const float u21 = c_ab*u4;
    const float u22 = u18*u5;
    const float u23 = u0*u5;
    const float r_c_0 = 1.0f;
    const float r_c_1 = 0.0f;
    const float r_c_2 = 6.0f*c_ab - u1;
    const float r_c_3 = 0.0f;
    const float r_c_4 = 3.0f*u2 - u4 - u6 + 15.0f*u7 - u9;
    const float r_c_5 = 0.0f;
    const float r_c_6 = -(D*D*D*D*D*D) - c_ab*u11 + 6.0f*c_ab*u2 - u0*u12 + u0*u3 + 6.0f*u0*u5 + 20.0f*u10 - u5*u8;
    const float r_c_7 = 0.0f;
    const float r_c_8 = -u0*u20 + u0*u21 - u12*u5 + u13 + u15 + 15.0f*u16 + u17 + u19 + u2*u3 - u2*u6 + 3.0f*u2*u7
        - 12.0f*u3*u7 + u5*u9;
    const float r_c_9 = 0.0f;
    const float r_c_10 = 6.0f*(c_ab*c_ab*c_ab*c_ab*c_ab) + 2.0f*c_ab*u13 + 6.0f*c_ab*u14 + c_ab*u19 + u0*u3*u7 - u1*u14
        - u1*u16 - u10*u11 - u20*u5 + u21*u5 - u22 + u23*u4 + 6.0f*u23*u7;
    const float r_c_11 = 0.0f;
    const float r_c_12 = -(P*P*P*P*P*P) + (c_ab*c_ab*c_ab*c_ab*c_ab*c_ab) - c_ab*u22 + u13*u7 + u14*u3 + u15*u7
        - u16*u4 - u16*u6 + u17*u7;
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4)
          && isfinite(r_c_5) && isfinite(r_c_6) && isfinite(r_c_7) && isfinite(r_c_8) && isfinite(r_c_9)
          && isfinite(r_c_10) && isfinite(r_c_11) && isfinite(r_c_12))) {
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
    coefficients[9] = r_c_9;
    coefficients[10] = r_c_10;
    coefficients[11] = r_c_11;
    coefficients[12] = r_c_12;
    return HB_OK;
}

hb_status delays_2_3_3_float_frequency_coefficients(
    const delays_2_3_3_float_params *p,
    float coefficients[13])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_frequency_coefficients_body(p, coefficients);
}

/* delays_2_3_3_float_elimination_coefficients without its checks */
static hb_status delays_2_3_3_float_elimination_coefficients_body(
    const delays_2_3_3_float_params *p,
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

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 9 intermediate terms */
    const float u0 = (P*P);
    const float u1 = (omega*omega);
    const float u2 = (D*D)*u1;
    const float u3 = 16.0f*u0 + 16.0f*u2;
    const float u4 = F_r*P;
    const float u5 = (F_r*F_r);
    const float u6 = P*c_ab;
    const float u7 = P*u1;
    const float u8 = 2.0f*F_r;
    const float r_e_0 = -u3;
    const float r_e_1 = -16.0f*u4;
    const float r_e_2 = u3 - 4.0f*u5;
    const float r_e_3 = 12.0f*u4 + 4.0f*u6 + 4.0f*u7;
    const float r_e_4 = c_ab*u8 - 3.0f*u0 + u1*u8 - 3.0f*u2 + 2.0f*u5;
    const float r_e_5 = -u4 - u6 - u7;
    if (!(isfinite(r_e_0) && isfinite(r_e_1) && isfinite(r_e_2) && isfinite(r_e_3) && isfinite(r_e_4)
          && isfinite(r_e_5))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    coefficients[2] = r_e_2;
    coefficients[3] = r_e_3;
    coefficients[4] = r_e_4;
    coefficients[5] = r_e_5;
    return HB_OK;
}

hb_status delays_2_3_3_float_elimination_coefficients(
    const delays_2_3_3_float_params *p,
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_elimination_coefficients_body(p, omega, coefficients);
}

/* delays_2_3_3_float_delay_coefficients without its checks */
static hb_status delays_2_3_3_float_delay_coefficients_body(
    const delays_2_3_3_float_params *p,
    float omega,
    float coefficients[8])
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 0 intermediate terms */
    const float r_a_0_re = -c_ab - (omega*omega);
    const float r_a_0_im = 0.0f;
    const float r_a_1_re = 0.0f;
    const float r_a_1_im = 0.0f;
    const float r_a_2_re = F_r;
    const float r_a_2_im = 0.0f;
    const float r_a_3_re = P;
    const float r_a_3_im = D*omega;
    if (!(isfinite(r_a_0_re) && isfinite(r_a_0_im) && isfinite(r_a_1_re) && isfinite(r_a_1_im)
          && isfinite(r_a_2_re) && isfinite(r_a_2_im) && isfinite(r_a_3_re) && isfinite(r_a_3_im))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_a_0_re;
    coefficients[1] = r_a_0_im;
    coefficients[2] = r_a_1_re;
    coefficients[3] = r_a_1_im;
    coefficients[4] = r_a_2_re;
    coefficients[5] = r_a_2_im;
    coefficients[6] = r_a_3_re;
    coefficients[7] = r_a_3_im;
    return HB_OK;
}

hb_status delays_2_3_3_float_delay_coefficients(
    const delays_2_3_3_float_params *p,
    float omega,
    float coefficients[8])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_delay_coefficients_body(p, omega, coefficients);
}

/* delays_2_3_3_float_axis_polynomials without its checks */
static hb_status delays_2_3_3_float_axis_polynomials_body(
    const delays_2_3_3_float_params *p,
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

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 5 intermediate terms */
    const float u0 = 3.0f*x;
    const float u1 = (x*x);
    const float u2 = (x*x*x);
    const float u3 = D*omega;
    const float u4 = 4.0f*u3;
    const float r_R0 = 2.0f*F_r*u1 - F_r - P*u0 + 4.0f*P*u2 - c_ab - (omega*omega);
    const float r_R1 = u1*u4 - u3;
    const float r_I0 = -u0*u3 + u2*u4;
    const float r_I1 = -2.0f*F_r*x - 4.0f*P*u1 + P;
    if (!(isfinite(r_R0) && isfinite(r_R1) && isfinite(r_I0) && isfinite(r_I1))) {
        return HB_NONFINITE;
    }
    parts[0] = r_R0;
    parts[1] = r_R1;
    parts[2] = r_I0;
    parts[3] = r_I1;
    return HB_OK;
}

hb_status delays_2_3_3_float_axis_polynomials(
    const delays_2_3_3_float_params *p,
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_axis_polynomials_body(p, omega, x, parts);
}

/* delays_2_3_3_float_characteristic_function without its checks */
static hb_status delays_2_3_3_float_characteristic_function_body(
    const delays_2_3_3_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    delays_2_3_3_float_characteristic *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;

    /* output terms: 37 intermediate terms */
    const float u0 = (lambda_re*lambda_re);
    const float u1 = (lambda_im*lambda_im);
    const float u2 = (1.0f/J_A);
    const float u3 = 3.0f*tau;
    const float u4 = expf(-lambda_re*u3);
    const float u5 = lambda_im*u3;
    const float u6 = cosf(u5);
    const float u7 = u4*u6;
    const float u8 = P*u7;
    const float u9 = (1.0f/(k_f + k_t));
    const float u10 = 2.0f*lambda_im;
    const float u11 = tau*u10;
    const float u12 = cosf(u11);
    const float u13 = 2.0f*lambda_re;
    const float u14 = expf(-tau*u13);
    const float u15 = F*k_f*k_t*u9;
    const float u16 = u14*u15;
    const float u17 = u12*u16;
    const float u18 = sinf(u5);
    const float u19 = lambda_im*u4;
    const float u20 = u18*u19;
    const float u21 = lambda_re*u7 + u20;
    const float u22 = D*u21;
    const float u23 = u18*u4;
    const float u24 = P*u23;
    const float u25 = sinf(u11);
    const float u26 = u16*u25;
    const float u27 = u19*u6;
    const float u28 = -lambda_re*u23 + u27;
    const float u29 = D*u28;
    const float u30 = 2.0f*tau;
    const float u31 = 3.0f*P;
    const float u32 = lambda_im*u14;
    const float u33 = lambda_re*u14;
    const float u34 = 2.0f*u15;
    const float u35 = u0 - u1;
    const float u36 = 3.0f*D;
    const float r_value_re = -(k_t*k_t)*u2*u9 + u0 - u1 + u17 - u2*(-k_t + l*mg) + u22 + u8;
    const float r_value_im = lambda_im*u13 - u24 - u26 + u29;
    const float r_d_lambda_re = D*u4*u6 + 2.0f*lambda_re - u17*u30 - u22*u3 - u3*u8;
    const float r_d_lambda_im = -D*u23 + u10 + u24*u3 + u26*u30 - u29*u3;
    const float r_d_tau_re = -u21*u31 - u34*(u12*u33 + u25*u32) - u36*(u13*u20 + u35*u7);
    const float r_d_tau_im = -u28*u31 - u34*(u12*u32 - u25*u33) - u36*(u13*u27 - u23*u35);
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

hb_status delays_2_3_3_float_characteristic_function(
    const delays_2_3_3_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    delays_2_3_3_float_characteristic *out)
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_characteristic_function_body(p, tau, lambda_re, lambda_im, out);
}

/* delays_2_3_3_float_characteristic_on_axis without its checks */
static hb_status delays_2_3_3_float_characteristic_on_axis_body(
    const delays_2_3_3_float_params *p,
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

    /* cos wt, sin wt, wt = omega*tau: 1 intermediate terms */
    const float t0_0 = omega*tau;
    const float cos_1wt = cosf(t0_0);
    const float sin_1wt = sinf(t0_0);

    /* harmonics cos(k wt), sin(k wt): parts of (cos wt + i sin wt)^k: 2 intermediate terms */
    const float t1_0 = (cos_1wt*cos_1wt);
    const float t1_1 = (sin_1wt*sin_1wt);
    const float cos_2wt = t1_0 - t1_1;
    const float sin_2wt = 2.0f*cos_1wt*sin_1wt;
    const float cos_3wt = (cos_1wt*cos_1wt*cos_1wt) - 3.0f*cos_1wt*t1_1;
    const float sin_3wt = -(sin_1wt*sin_1wt*sin_1wt) + 3.0f*sin_1wt*t1_0;

    /* output terms: 14 intermediate terms */
    const float u0 = P*cos_3wt;
    const float u1 = D*omega*sin_3wt;
    const float u2 = (1.0f/(k_f + k_t));
    const float u3 = F*k_f*k_t*u2;
    const float u4 = cos_2wt*u3;
    const float u5 = (1.0f/J_A);
    const float u6 = P*sin_3wt;
    const float u7 = sin_2wt*u3;
    const float u8 = 3.0f*tau;
    const float u9 = 2.0f*tau;
    const float u10 = 3.0f*P;
    const float u11 = 3.0f*D*omega;
    const float u12 = cos_1wt*u11 - sin_1wt*u10;
    const float u13 = -cos_1wt*u10 - sin_1wt*u11 - 2.0f*u3;
    const float r_value_re = -(k_t*k_t)*u2*u5 - (omega*omega) + u0 + u1 + u4 - u5*(-k_t + l*mg);
    const float r_value_im = D*cos_3wt*omega - u6 - u7;
    const float r_d_omega_re = 3.0f*D*cos_3wt*omega*tau + D*sin_3wt - 2.0f*omega - u6*u8 - u7*u9;
    const float r_d_omega_im = D*cos_3wt - u0*u8 - u1*u8 - u4*u9;
    const float r_d_tau_re = omega*(cos_2wt*u12 + sin_2wt*u13);
    const float r_d_tau_im = omega*(cos_2wt*u13 - sin_2wt*u12);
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

hb_status delays_2_3_3_float_characteristic_on_axis(
    const delays_2_3_3_float_params *p,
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_characteristic_on_axis_body(p, omega, tau, out);
}

/* delays_2_3_3_float_root_sensitivity without its checks */
static hb_status delays_2_3_3_float_root_sensitivity_body(
    const delays_2_3_3_float_params *p,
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

    /* |E| = e^{-Re lambda tau}: 0 intermediate terms */
    const float E_mod = expf(-lambda_re*tau);

    /* E = e^{-lambda tau} = E_re + i E_im: 1 intermediate terms */
    const float t1_0 = lambda_im*tau;
    const float E_re = E_mod*cosf(t1_0);
    const float E_im = -E_mod*sinf(t1_0);

    /* output terms: 27 intermediate terms */
    const float u0 = 3.0f*D;
    const float u1 = lambda_im*u0;
    const float u2 = (1.0f/(k_f + k_t));
    const float u3 = (E_im*E_im);
    const float u4 = (E_re*E_re);
    const float u5 = (1.0f/(u3 + u4));
    const float u6 = 2.0f*E_im*F*k_f*k_t*u2*u5 - u1;
    const float u7 = 2.0f*E_im;
    const float u8 = F*k_f*k_t*u2*u5;
    const float u9 = 2.0f*E_re;
    const float u10 = -u3 + u4;
    const float u11 = E_re*u10 - u3*u9;
    const float u12 = E_im*u10 + u4*u7;
    const float u13 = 2.0f/((u11*u11) + (u12*u12));
    const float u14 = lambda_im*u13;
    const float u15 = lambda_re*u13;
    const float u16 = tau*u1 - tau*u7*u8 - u11*u14 + u12*u15;
    const float u17 = 3.0f*P;
    const float u18 = lambda_re*u0;
    const float u19 = u8*u9;
    const float u20 = -D + tau*u17 + tau*u18 + tau*u19 - u11*u15 - u12*u14;
    const float u21 = (1.0f/((u16*u16) + (u20*u20)));
    const float u22 = lambda_re*u21;
    const float u23 = lambda_im*u21;
    const float u24 = -u16*u22 + u20*u23;
    const float u25 = -u17 - u18 - u19;
    const float u26 = u16*u23 + u20*u22;
    const float r_re_dlambda_dtau = -u24*u6 + u25*u26;
    const float r_im_dlambda_dtau = u24*u25 + u26*u6;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return HB_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return HB_OK;
}

hb_status delays_2_3_3_float_root_sensitivity(
    const delays_2_3_3_float_params *p,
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_root_sensitivity_body(
        p, tau, lambda_re, lambda_im, re_dlambda_dtau, im_dlambda_dtau);
}

/* delays_2_3_3_float_zero_delay_polynomial without its checks */
static hb_status delays_2_3_3_float_zero_delay_polynomial_body(
    const delays_2_3_3_float_params *p,
    delays_2_3_3_float_quadratic *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;

    /* output terms: 3 intermediate terms */
    const float u0 = J_A*k_f;
    const float u1 = J_A*k_t;
    const float u2 = l*mg;
    const float r_c_2 = 1.0f;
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

hb_status delays_2_3_3_float_zero_delay_polynomial(
    const delays_2_3_3_float_params *p,
    delays_2_3_3_float_quadratic *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_zero_delay_polynomial_body(p, out);
}

/* delays_2_3_3_float_static_boundary without its checks */
static hb_status delays_2_3_3_float_static_boundary_body(
    const delays_2_3_3_float_params *p,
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

hb_status delays_2_3_3_float_static_boundary(
    const delays_2_3_3_float_params *p,
    float *P_static)
{
    hb_status status;
    if (p == NULL || P_static == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_static_boundary_body(p, P_static);
}

/* delays_2_3_3_float_d_subdivision without its checks */
static hb_status delays_2_3_3_float_d_subdivision_body(
    const delays_2_3_3_float_params *p,
    float omega,
    float tau,
    delays_2_3_3_float_pd_point *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;

    /* output terms: 10 intermediate terms */
    const float u0 = (omega*omega);
    const float u1 = omega*tau;
    const float u2 = 3.0f*u1;
    const float u3 = cosf(u2);
    const float u4 = (1.0f/(k_f + k_t));
    const float u5 = F*k_f*k_t*u4;
    const float u6 = (1.0f/J_A);
    const float u7 = u6*(-k_t + l*mg);
    const float u8 = (k_t*k_t)*u4*u6;
    const float u9 = sinf(u2);
    const float r_P_boundary = u0*u3 + u3*u7 + u3*u8 - u5*cosf(u1);
    const float r_D_boundary = (u0*u9 - u5*sinf(u1) + u7*u9 + u8*u9)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return HB_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return HB_OK;
}

hb_status delays_2_3_3_float_d_subdivision(
    const delays_2_3_3_float_params *p,
    float omega,
    float tau,
    delays_2_3_3_float_pd_point *out)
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_d_subdivision_body(p, omega, tau, out);
}

/* delays_2_3_3_float_hopf_coefficients without its checks */
static hb_status delays_2_3_3_float_hopf_coefficients_body(
    const delays_2_3_3_float_params *p,
    float omega_c,
    float tau_c,
    delays_2_3_3_float_hopf *out)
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

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const float k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const float t1_0 = omega_c*tau_c;
    const float cos_1Omega = cosf(t1_0);
    const float sin_1Omega = sinf(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms */
    const float t2_0 = (cos_1Omega*cos_1Omega);
    const float t2_1 = (sin_1Omega*sin_1Omega);
    const float cos_2Omega = t2_0 - t2_1;
    const float sin_2Omega = 2.0f*cos_1Omega*sin_1Omega;
    const float cos_3Omega = (cos_1Omega*cos_1Omega*cos_1Omega) - 3.0f*cos_1Omega*t2_1;
    const float sin_3Omega = -(sin_1Omega*sin_1Omega*sin_1Omega) + 3.0f*sin_1Omega*t2_0;

    /* coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms */
    const float t3_0 = (tau_c*tau_c);
    const float t3_1 = 3.0f*t3_0;
    const float t3_2 = D*omega_c*t3_1;
    const float t3_3 = 2.0f*F*t3_0;
    const float t3_4 = (1.0f/k_sum);
    const float t3_5 = (k_t*k_t);
    const float rdot_re = D*cos_3Omega*tau_c + 2.0f*F*cos_2Omega*t3_0*t3_4*t3_5 - P*cos_3Omega*t3_1
        - cos_2Omega*k_t*t3_3 - sin_3Omega*t3_2;
    const float rdot_im = -D*sin_3Omega*tau_c + 2.0f*F*k_t*sin_2Omega*t3_0 + 3.0f*P*sin_3Omega*t3_0 - cos_3Omega*t3_2
        + 2.0f*omega_c*tau_c - sin_2Omega*t3_3*t3_4*t3_5;

    /* coefficient of mu_1 R (the linear part): 8 intermediate terms */
    const float t4_0 = 2.0f*tau_c;
    const float t4_1 = P*t4_0;
    const float t4_2 = D*omega_c*tau_c;
    const float t4_3 = F*t4_0;
    const float t4_4 = k_t*t4_3;
    const float t4_5 = t4_0/J_A;
    const float t4_6 = (k_t*k_t)/k_sum;
    const float t4_7 = t4_3*t4_6;
    const float mu_re = cos_2Omega*t4_4 - cos_2Omega*t4_7 + cos_3Omega*t4_1 + k_t*t4_5 - l*mg*t4_5 + sin_3Omega*t4_2
        - t4_5*t4_6;
    const float mu_im = cos_3Omega*t4_2 - sin_2Omega*t4_4 + sin_2Omega*t4_7 - sin_3Omega*t4_1;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 10 intermediate terms */
    const float t5_0 = (tau_c*tau_c);
    const float t5_1 = D*omega_c;
    const float t5_2 = -P*sin_1Omega + cos_1Omega*t5_1;
    const float t5_3 = -t5_2;
    const float t5_4 = F*k_t*(k_sum - k_t)/k_sum + P*cos_1Omega + sin_1Omega*t5_1;
    const float t5_5 = 2.0f*t5_2*t5_4;
    const float t5_6 = -(t5_2*t5_2) + (t5_4*t5_4);
    const float t5_7 = cos_2Omega*t5_5 - sin_2Omega*t5_6;
    const float t5_8 = cos_2Omega*t5_6 + sin_2Omega*t5_5;
    const float t5_9 = (J_A*J_A)*t5_0;
    const float cubic_g_re = (1.0f/2.0f)*l*mg*t5_0/J_A;
    const float cubic_g_im = 0.0f;
    const float cubic_s_re = -t5_9*(-t5_3*t5_7 + t5_4*t5_8);
    const float cubic_s_im = -t5_9*(t5_3*t5_8 + t5_4*t5_7);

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

hb_status delays_2_3_3_float_hopf_coefficients(
    const delays_2_3_3_float_params *p,
    float omega_c,
    float tau_c,
    delays_2_3_3_float_hopf *out)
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_hopf_coefficients_body(p, omega_c, tau_c, out);
}

/* delays_2_3_3_float_hopf_coefficients_direct without its checks */
static hb_status delays_2_3_3_float_hopf_coefficients_direct_body(
    const delays_2_3_3_float_params *p,
    float omega_c,
    float tau_c,
    delays_2_3_3_float_hopf *out)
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

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const float k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const float t1_0 = omega_c*tau_c;
    const float cos_1Omega = cosf(t1_0);
    const float sin_1Omega = sinf(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms */
    const float t2_0 = (cos_1Omega*cos_1Omega);
    const float t2_1 = (sin_1Omega*sin_1Omega);
    const float cos_2Omega = t2_0 - t2_1;
    const float sin_2Omega = 2.0f*cos_1Omega*sin_1Omega;
    const float cos_3Omega = (cos_1Omega*cos_1Omega*cos_1Omega) - 3.0f*cos_1Omega*t2_1;
    const float sin_3Omega = -(sin_1Omega*sin_1Omega*sin_1Omega) + 3.0f*sin_1Omega*t2_0;

    /* dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 16 intermediate terms */
    const float t3_0 = 3.0f*tau_c;
    const float t3_1 = D*sin_3Omega;
    const float t3_2 = omega_c*t3_0;
    const float t3_3 = F*k_t;
    const float t3_4 = cos_2Omega*t3_3;
    const float t3_5 = 2.0f*tau_c;
    const float t3_6 = (1.0f/k_sum);
    const float t3_7 = (k_t*k_t);
    const float t3_8 = 2.0f*omega_c;
    const float t3_9 = P*omega_c;
    const float t3_10 = 3.0f*sin_2Omega;
    const float t3_11 = cos_1Omega*t3_10;
    const float t3_12 = 3.0f*cos_2Omega;
    const float t3_13 = sin_1Omega*t3_12;
    const float t3_14 = (omega_c*omega_c);
    const float t3_15 = D*t3_14;
    const float D_lambda_re = D*cos_3Omega + 2.0f*F*cos_2Omega*t3_6*t3_7*tau_c - P*cos_3Omega*t3_0 - t3_1*t3_2
        - t3_4*t3_5;
    const float D_lambda_im = -D*cos_3Omega*t3_2 + 2.0f*F*k_t*sin_2Omega*tau_c - F*sin_2Omega*t3_5*t3_6*t3_7
        + 3.0f*P*sin_3Omega*tau_c + 2.0f*omega_c - t3_1;
    const float D_tau_re = 3.0f*D*cos_1Omega*cos_2Omega*t3_14 + 2.0f*F*omega_c*sin_2Omega*t3_6*t3_7
        - sin_1Omega*t3_10*t3_15 - sin_2Omega*t3_3*t3_8 - t3_11*t3_9 - t3_13*t3_9;
    const float D_tau_im = 2.0f*F*cos_2Omega*omega_c*t3_6*t3_7 + 3.0f*P*omega_c*sin_1Omega*sin_2Omega
        - cos_1Omega*t3_12*t3_9 - t3_11*t3_15 - t3_13*t3_15 - t3_4*t3_8;

    /* resonant cubic C(q, q, conj q), q the critical eigenfunction: 100 intermediate terms */
    const float t4_0 = (tau_c*tau_c);
    const float t4_1 = (F*F*F);
    const float t4_2 = cos_2Omega*t4_1;
    const float t4_3 = (k_t*k_t*k_t);
    const float t4_4 = (J_A*J_A);
    const float t4_5 = (1.0f/(alpha*alpha));
    const float t4_6 = t4_0*t4_4*t4_5;
    const float t4_7 = 2.0f*t4_6;
    const float t4_8 = t4_3*t4_7;
    const float t4_9 = (cos_1Omega*cos_1Omega*cos_1Omega);
    const float t4_10 = (P*P*P)*t4_7;
    const float t4_11 = t4_10*t4_9;
    const float t4_12 = (sin_1Omega*sin_1Omega*sin_1Omega);
    const float t4_13 = t4_10*t4_12;
    const float t4_14 = (sin_1Omega*sin_1Omega);
    const float t4_15 = cos_1Omega*t4_14;
    const float t4_16 = cos_2Omega*t4_10;
    const float t4_17 = sin_2Omega*t4_10;
    const float t4_18 = (cos_1Omega*cos_1Omega);
    const float t4_19 = sin_1Omega*t4_18;
    const float t4_20 = 4.0f*t4_6;
    const float t4_21 = sin_2Omega*t4_20;
    const float t4_22 = (P*P);
    const float t4_23 = F*t4_22;
    const float t4_24 = k_t*t4_23;
    const float t4_25 = cos_1Omega*sin_1Omega;
    const float t4_26 = t4_24*t4_25;
    const float t4_27 = D*omega_c;
    const float t4_28 = F*t4_27;
    const float t4_29 = k_t*t4_28;
    const float t4_30 = 8.0f*t4_25;
    const float t4_31 = t4_29*t4_30;
    const float t4_32 = cos_2Omega*t4_6;
    const float t4_33 = P*t4_32;
    const float t4_34 = t4_7*t4_9;
    const float t4_35 = t4_22*t4_27;
    const float t4_36 = sin_2Omega*t4_35;
    const float t4_37 = t4_12*t4_7;
    const float t4_38 = cos_2Omega*t4_37;
    const float t4_39 = 6.0f*t4_6;
    const float t4_40 = cos_2Omega*t4_39;
    const float t4_41 = t4_18*t4_24;
    const float t4_42 = cos_2Omega*t4_7;
    const float t4_43 = t4_14*t4_24;
    const float t4_44 = (k_t*k_t);
    const float t4_45 = t4_40*t4_44;
    const float t4_46 = (F*F);
    const float t4_47 = cos_1Omega*t4_46;
    const float t4_48 = P*t4_47;
    const float t4_49 = t4_44*t4_7;
    const float t4_50 = P*sin_2Omega;
    const float t4_51 = sin_1Omega*t4_46;
    const float t4_52 = t4_50*t4_51;
    const float t4_53 = t4_20*t4_50;
    const float t4_54 = t4_14*t4_29;
    const float t4_55 = (D*D*D);
    const float t4_56 = (omega_c*omega_c*omega_c);
    const float t4_57 = t4_55*t4_56;
    const float t4_58 = sin_2Omega*t4_57;
    const float t4_59 = (k_t*k_t*k_t*k_t*k_t*k_t);
    const float t4_60 = (1.0f/(k_sum*k_sum*k_sum));
    const float t4_61 = t4_2*t4_39;
    const float t4_62 = (1.0f/(k_sum*k_sum));
    const float t4_63 = (k_t*k_t*k_t*k_t*k_t)*t4_62;
    const float t4_64 = (k_t*k_t*k_t*k_t);
    const float t4_65 = (1.0f/k_sum);
    const float t4_66 = t4_27*t4_47;
    const float t4_67 = t4_27*t4_51;
    const float t4_68 = t4_15*t4_7;
    const float t4_69 = t4_19*t4_42;
    const float t4_70 = (D*D);
    const float t4_71 = (omega_c*omega_c);
    const float t4_72 = t4_70*t4_71;
    const float t4_73 = P*t4_72;
    const float t4_74 = t4_50*t4_72;
    const float t4_75 = t4_58*t4_7;
    const float t4_76 = F*t4_72;
    const float t4_77 = k_t*t4_76;
    const float t4_78 = t4_21*t4_25;
    const float t4_79 = t4_18*t4_77;
    const float t4_80 = t4_14*t4_77;
    const float t4_81 = t4_19*t4_7;
    const float t4_82 = t4_62*t4_64;
    const float t4_83 = t4_40*t4_82;
    const float t4_84 = t4_3*t4_65;
    const float t4_85 = t4_32*t4_84;
    const float t4_86 = 12.0f*t4_85;
    const float t4_87 = sin_2Omega*t4_7;
    const float t4_88 = t4_23*t4_65;
    const float t4_89 = t4_28*t4_44*t4_65;
    const float t4_90 = cos_2Omega*t4_49;
    const float t4_91 = t4_53*t4_89;
    const float t4_92 = t4_65*t4_76;
    const float t4_93 = t4_44*t4_92;
    const float t4_94 = sin_2Omega*t4_1;
    const float t4_95 = 4.0f*t4_32;
    const float t4_96 = sin_2Omega*t4_39;
    const float t4_97 = t4_39*t4_47*t4_50;
    const float t4_98 = P*t4_51;
    const float t4_99 = P*t4_95;
    const float cubic_re = cos_2Omega*t4_11 + cos_2Omega*t4_34*t4_73 - sin_2Omega*t4_13 + sin_2Omega*t4_49*t4_66
        - t4_14*t4_45*t4_92 - t4_14*t4_88*t4_90 + t4_14*t4_91 + t4_15*t4_16 + t4_15*t4_42*t4_73 + t4_15*t4_75
        - t4_17*t4_19 + t4_18*t4_29*t4_53 - t4_18*t4_45*t4_88 - t4_18*t4_90*t4_92 - t4_18*t4_91 + t4_19*t4_42*t4_57
        - t4_2*t4_59*t4_60*t4_7 + t4_2*t4_8 + t4_20*t4_52*t4_84 - t4_21*t4_26 - t4_21*t4_66*t4_84 - t4_30*t4_33*t4_89
        + t4_31*t4_33 + t4_34*t4_36 + t4_34*t4_58 + t4_35*t4_38 + t4_35*t4_69 + t4_36*t4_68 - t4_37*t4_74 + t4_38*t4_57
        + t4_40*t4_41 + t4_40*t4_80 + t4_42*t4_43 + t4_42*t4_79 + t4_44*t4_78*t4_88 + t4_45*t4_48 + t4_45*t4_67
        + t4_48*t4_83 - t4_48*t4_86 - t4_49*t4_52 - t4_52*t4_7*t4_82 - t4_53*t4_54 + t4_61*t4_63 - t4_61*t4_64*t4_65
        + t4_66*t4_82*t4_87 + t4_67*t4_83 - t4_67*t4_86 - t4_74*t4_81 + t4_77*t4_78 - t4_78*t4_93 - l*mg*t4_0/J_A;
    const float cubic_im = 8.0f*D*F*P*cos_1Omega*omega_c*sin_1Omega*sin_2Omega*t4_0*t4_4*t4_44*t4_5*t4_65
        + 4.0f*D*F*P*cos_2Omega*k_t*omega_c*t4_0*t4_18*t4_4*t4_5
        + 4.0f*D*F*P*cos_2Omega*omega_c*t4_0*t4_14*t4_4*t4_44*t4_5*t4_65
        + 2.0f*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_14*t4_22*t4_4*t4_5
        + 2.0f*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_4*t4_44*t4_46*t4_5
        + 2.0f*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_4*t4_46*t4_5*t4_62*t4_64
        + 2.0f*D*cos_2Omega*omega_c*t4_0*t4_22*t4_4*t4_5*t4_9
        + 12.0f*D*omega_c*sin_1Omega*sin_2Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 4.0f*F*cos_1Omega*cos_2Omega*k_t*sin_1Omega*t4_0*t4_4*t4_5*t4_70*t4_71
        + 4.0f*F*cos_1Omega*cos_2Omega*sin_1Omega*t4_0*t4_22*t4_4*t4_44*t4_5*t4_65
        + 2.0f*F*sin_2Omega*t4_0*t4_14*t4_22*t4_4*t4_44*t4_5*t4_65
        + 6.0f*F*sin_2Omega*t4_0*t4_14*t4_4*t4_44*t4_5*t4_65*t4_70*t4_71
        + 6.0f*F*sin_2Omega*t4_0*t4_18*t4_22*t4_4*t4_44*t4_5*t4_65
        + 2.0f*F*sin_2Omega*t4_0*t4_18*t4_4*t4_44*t4_5*t4_65*t4_70*t4_71
        + 12.0f*P*cos_1Omega*sin_2Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 4.0f*P*cos_2Omega*sin_1Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 2.0f*cos_1Omega*cos_2Omega*t4_0*t4_14*t4_4*t4_5*t4_55*t4_56 + 2.0f*cos_2Omega*t4_0*t4_4*t4_5*t4_55*t4_56*t4_9
        - cos_2Omega*t4_13 + 2.0f*sin_2Omega*t4_0*t4_1*t4_4*t4_5*t4_59*t4_60
        + 6.0f*sin_2Omega*t4_0*t4_1*t4_4*t4_5*t4_64*t4_65 - sin_2Omega*t4_11 - t4_15*t4_17 - t4_16*t4_19
        - t4_18*t4_89*t4_99 - t4_19*t4_75 - t4_25*t4_93*t4_95 - t4_26*t4_95 - t4_31*t4_50*t4_6 - t4_34*t4_74
        - t4_36*t4_37 - t4_36*t4_81 - t4_37*t4_58 - t4_38*t4_73 - t4_39*t4_63*t4_94 - t4_41*t4_96 - t4_42*t4_82*t4_98
        - t4_43*t4_87 - t4_44*t4_67*t4_96 - t4_44*t4_97 - t4_54*t4_99 - 4.0f*t4_66*t4_85 - t4_67*t4_82*t4_96
        - t4_68*t4_74 - t4_69*t4_73 - t4_79*t4_87 - t4_8*t4_94 - t4_80*t4_96 - t4_82*t4_97 - t4_90*t4_98;

    /* projection denominator 2 chi'(i Omega): 13 intermediate terms */
    const float t5_0 = (tau_c*tau_c);
    const float t5_1 = 6.0f*t5_0;
    const float t5_2 = P*t5_1;
    const float t5_3 = D*sin_3Omega;
    const float t5_4 = omega_c*t5_1;
    const float t5_5 = 4.0f*F*t5_0;
    const float t5_6 = k_t*t5_5;
    const float t5_7 = cos_3Omega*t5_6;
    const float t5_8 = sin_3Omega*t5_6;
    const float t5_9 = (1.0f/k_sum);
    const float t5_10 = (k_t*k_t);
    const float t5_11 = 4.0f*omega_c*tau_c;
    const float t5_12 = t5_10*t5_5*t5_9;
    const float denominator_re = 2.0f*D*cos_3Omega*tau_c + 4.0f*F*cos_1Omega*cos_3Omega*t5_0*t5_10*t5_9
        + 4.0f*F*sin_1Omega*sin_3Omega*t5_0*t5_10*t5_9 - cos_1Omega*t5_7 - cos_3Omega*t5_2 - sin_1Omega*t5_8
        - t5_3*t5_4;
    const float denominator_im = -D*cos_3Omega*t5_4 - cos_1Omega*sin_3Omega*t5_12 + cos_1Omega*t5_8
        + (cos_3Omega*cos_3Omega)*t5_11 + cos_3Omega*sin_1Omega*t5_12 - sin_1Omega*t5_7 + (sin_3Omega*sin_3Omega)*t5_11
        + sin_3Omega*t5_2 - 2.0f*t5_3*tau_c;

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

hb_status delays_2_3_3_float_hopf_coefficients_direct(
    const delays_2_3_3_float_params *p,
    float omega_c,
    float tau_c,
    delays_2_3_3_float_hopf *out)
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_hopf_coefficients_direct_body(p, omega_c, tau_c, out);
}

/* delays_2_3_3_float_steady_amplitude without its checks */
static hb_status delays_2_3_3_float_steady_amplitude_body(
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

hb_status delays_2_3_3_float_steady_amplitude(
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
    return delays_2_3_3_float_steady_amplitude_body(Re_gamma, Re_Delta, tau, tau_c, rho);
}

/* delays_2_3_3_float_delta_split without its checks */
static hb_status delays_2_3_3_float_delta_split_body(
    const delays_2_3_3_float_params *p,
    float omega_c,
    float tau_c,
    delays_2_3_3_float_delta_parts *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const float k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const float t1_0 = omega_c*tau_c;
    const float cos_1Omega = cosf(t1_0);
    const float sin_1Omega = sinf(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms */
    const float t2_0 = (cos_1Omega*cos_1Omega);
    const float t2_1 = (sin_1Omega*sin_1Omega);
    const float cos_2Omega = t2_0 - t2_1;
    const float sin_2Omega = 2.0f*cos_1Omega*sin_1Omega;
    const float cos_3Omega = (cos_1Omega*cos_1Omega*cos_1Omega) - 3.0f*cos_1Omega*t2_1;
    const float sin_3Omega = -(sin_1Omega*sin_1Omega*sin_1Omega) + 3.0f*sin_1Omega*t2_0;

    /* coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms */
    const float t3_0 = (tau_c*tau_c);
    const float t3_1 = 3.0f*t3_0;
    const float t3_2 = D*omega_c*t3_1;
    const float t3_3 = 2.0f*F*t3_0;
    const float t3_4 = (1.0f/k_sum);
    const float t3_5 = (k_t*k_t);
    const float rdot_re = D*cos_3Omega*tau_c + 2.0f*F*cos_2Omega*t3_0*t3_4*t3_5 - P*cos_3Omega*t3_1
        - cos_2Omega*k_t*t3_3 - sin_3Omega*t3_2;
    const float rdot_im = -D*sin_3Omega*tau_c + 2.0f*F*k_t*sin_2Omega*t3_0 + 3.0f*P*sin_3Omega*t3_0 - cos_3Omega*t3_2
        + 2.0f*omega_c*tau_c - sin_2Omega*t3_3*t3_4*t3_5;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 10 intermediate terms */
    const float t4_0 = (tau_c*tau_c);
    const float t4_1 = D*omega_c;
    const float t4_2 = -P*sin_1Omega + cos_1Omega*t4_1;
    const float t4_3 = -t4_2;
    const float t4_4 = F*k_t*(k_sum - k_t)/k_sum + P*cos_1Omega + sin_1Omega*t4_1;
    const float t4_5 = 2.0f*t4_2*t4_4;
    const float t4_6 = -(t4_2*t4_2) + (t4_4*t4_4);
    const float t4_7 = cos_2Omega*t4_5 - sin_2Omega*t4_6;
    const float t4_8 = cos_2Omega*t4_6 + sin_2Omega*t4_5;
    const float t4_9 = (J_A*J_A)*t4_0;
    const float cubic_g_re = (1.0f/2.0f)*l*mg*t4_0/J_A;
    const float cubic_g_im = 0.0f;
    const float cubic_s_re = -t4_9*(-t4_3*t4_7 + t4_4*t4_8);
    const float cubic_s_im = -t4_9*(t4_3*t4_8 + t4_4*t4_7);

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

hb_status delays_2_3_3_float_delta_split(
    const delays_2_3_3_float_params *p,
    float omega_c,
    float tau_c,
    delays_2_3_3_float_delta_parts *out)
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_delta_split_body(p, omega_c, tau_c, out);
}

/* delays_2_3_3_float_alpha_bautin without its checks */
static hb_status delays_2_3_3_float_alpha_bautin_body(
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

hb_status delays_2_3_3_float_alpha_bautin(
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
    return delays_2_3_3_float_alpha_bautin_body(Re_Delta_geometric, Re_Delta_saturation, alpha_B);
}

/* delays_2_3_3_float_control_torque without its checks */
static hb_status delays_2_3_3_float_control_torque_body(
    const delays_2_3_3_float_params *p,
    float M_f_2,
    float phi_3,
    float dphi_3,
    float *Q)
{
    const float J_A = p->J_A;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;

    /* output terms: 0 intermediate terms */
    const float r_Q = alpha*tanhf(J_A*(D*dphi_3 + F*M_f_2 + P*phi_3)/alpha);
    if (!(isfinite(r_Q))) {
        return HB_NONFINITE;
    }
    *Q = r_Q;
    return HB_OK;
}

hb_status delays_2_3_3_float_control_torque(
    const delays_2_3_3_float_params *p,
    float M_f_2,
    float phi_3,
    float dphi_3,
    float *Q)
{
    hb_status status;
    if (p == NULL || Q == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(M_f_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_control_torque_body(p, M_f_2, phi_3, dphi_3, Q);
}

/* delays_2_3_3_float_foot_moment without its checks */
static hb_status delays_2_3_3_float_foot_moment_body(
    const delays_2_3_3_float_params *p,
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

hb_status delays_2_3_3_float_foot_moment(
    const delays_2_3_3_float_params *p,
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_foot_moment_body(p, varphi, M_f);
}

/* delays_2_3_3_float_plant_acceleration without its checks */
static hb_status delays_2_3_3_float_plant_acceleration_body(
    const delays_2_3_3_float_params *p,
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

hb_status delays_2_3_3_float_plant_acceleration(
    const delays_2_3_3_float_params *p,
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
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_plant_acceleration_body(p, varphi, Q, phi_ddot);
}

/* delays_2_3_3_float_rhs without its checks */
static hb_status delays_2_3_3_float_rhs_body(
    const delays_2_3_3_float_params *p,
    float phi_0,
    float phi_2,
    float phi_3,
    float dphi_3,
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

    /* output terms: 4 intermediate terms */
    const float u0 = (1.0f/(k_f + k_t));
    const float u1 = k_f*k_t;
    const float u2 = sinf(phi_0);
    const float u3 = alpha*tanhf(J_A*(D*dphi_3 + F*phi_2*u0*u1 + P*phi_3)/alpha);
    const float r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A;
    if (!(isfinite(r_phi_ddot))) {
        return HB_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return HB_OK;
}

hb_status delays_2_3_3_float_rhs(
    const delays_2_3_3_float_params *p,
    float phi_0,
    float phi_2,
    float phi_3,
    float dphi_3,
    float *phi_ddot)
{
    hb_status status;
    if (p == NULL || phi_ddot == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_rhs_body(p, phi_0, phi_2, phi_3, dphi_3, phi_ddot);
}

/* delays_2_3_3_float_rhs_jacobian without its checks */
static hb_status delays_2_3_3_float_rhs_jacobian_body(
    const delays_2_3_3_float_params *p,
    float phi_0,
    float phi_2,
    float phi_3,
    float dphi_3,
    delays_2_3_3_float_rhs_derivatives *out)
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

    /* output terms: 12 intermediate terms */
    const float u0 = k_f*k_t;
    const float u1 = sinf(phi_0);
    const float u2 = (1.0f/(k_f + k_t));
    const float u3 = F*u2;
    const float u4 = tanhf(J_A*(D*dphi_3 + P*phi_3 + phi_2*u0*u3)/alpha);
    const float u5 = alpha*u4;
    const float u6 = u2/J_A;
    const float u7 = l*mg*cosf(phi_0);
    const float u8 = J_A*(1.0f - (u4*u4));
    const float u9 = u3*u8;
    const float u10 = P*u8;
    const float u11 = D*u8;
    const float r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0);
    const float r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0);
    const float r_d_phi_2 = u6*(-(k_f*k_f)*k_t*u9 - k_f*(k_t*k_t)*u9);
    const float r_d_phi_3 = u6*(-k_f*u10 - k_t*u10);
    const float r_d_dphi_3 = u6*(-k_f*u11 - k_t*u11);
    if (!(isfinite(r_phi_ddot) && isfinite(r_d_phi_0) && isfinite(r_d_phi_2) && isfinite(r_d_phi_3)
          && isfinite(r_d_dphi_3))) {
        return HB_NONFINITE;
    }
    out->phi_ddot = r_phi_ddot;
    out->d_phi_0 = r_d_phi_0;
    out->d_phi_2 = r_d_phi_2;
    out->d_phi_3 = r_d_phi_3;
    out->d_dphi_3 = r_d_dphi_3;
    return HB_OK;
}

hb_status delays_2_3_3_float_rhs_jacobian(
    const delays_2_3_3_float_params *p,
    float phi_0,
    float phi_2,
    float phi_3,
    float dphi_3,
    delays_2_3_3_float_rhs_derivatives *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_rhs_jacobian_body(p, phi_0, phi_2, phi_3, dphi_3, out);
}

/* delays_2_3_3_float_scaled_rhs without its checks */
static hb_status delays_2_3_3_float_scaled_rhs_body(
    const delays_2_3_3_float_params *p,
    float x_0,
    float x_2,
    float x_3,
    float v_3,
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

    /* output terms: 5 intermediate terms */
    const float u0 = k_f + k_t;
    const float u1 = (1.0f/u0);
    const float u2 = k_f*k_t;
    const float u3 = l*mg*sinf(x_0);
    const float u4 = alpha*tanhf(J_A*u1*(D*u0*v_3 + F*tau*u2*x_2 + P*tau*u0*x_3)/(alpha*tau));
    const float r_x_ddot = -(tau*tau)*u1*(-k_f*u3 + k_f*u4 - k_t*u3 + k_t*u4 + u2*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return HB_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return HB_OK;
}

hb_status delays_2_3_3_float_scaled_rhs(
    const delays_2_3_3_float_params *p,
    float x_0,
    float x_2,
    float x_3,
    float v_3,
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
    if (!isfinite(x_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(v_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_scaled_rhs_body(p, x_0, x_2, x_3, v_3, tau, x_ddot);
}

/* delays_2_3_3_float_scaled_rhs_jacobian without its checks */
static hb_status delays_2_3_3_float_scaled_rhs_jacobian_body(
    const delays_2_3_3_float_params *p,
    float x_0,
    float x_2,
    float x_3,
    float v_3,
    float tau,
    delays_2_3_3_float_scaled_rhs_derivatives *out)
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

    /* output terms: 26 intermediate terms */
    const float u0 = k_f*k_t;
    const float u1 = l*mg;
    const float u2 = u1*sinf(x_0);
    const float u3 = k_f + k_t;
    const float u4 = F*u0*x_2;
    const float u5 = P*u3*x_3;
    const float u6 = D*u3*v_3 + tau*u4 + tau*u5;
    const float u7 = (1.0f/u3);
    const float u8 = (1.0f/alpha);
    const float u9 = J_A/tau;
    const float u10 = u7*u8*u9;
    const float u11 = tanhf(u10*u6);
    const float u12 = alpha*u11;
    const float u13 = k_f*u12 - k_f*u2 + k_t*u12 - k_t*u2 + u0*x_0;
    const float u14 = (1.0f/J_A);
    const float u15 = (tau*tau);
    const float u16 = u14*u15*u7;
    const float u17 = u1*cosf(x_0);
    const float u18 = 1.0f - (u11*u11);
    const float u19 = k_f*u18;
    const float u20 = J_A*u7;
    const float u21 = F*u20;
    const float u22 = k_t*u18;
    const float u23 = J_A*P;
    const float u24 = D*u9;
    const float u25 = alpha*(u10*(u4 + u5) - u20*u6*u8/u15);
    const float r_x_ddot = -u13*u16;
    const float r_d_x_0 = -u16*(k_f*k_t - k_f*u17 - k_t*u17);
    const float r_d_x_2 = -u16*((k_f*k_f)*u21*u22 + (k_t*k_t)*u19*u21);
    const float r_d_x_3 = -u16*(u19*u23 + u22*u23);
    const float r_d_v_3 = -u16*(u19*u24 + u22*u24);
    const float r_d_tau = -2.0f*tau*u13*u14*u7 - u16*(u19*u25 + u22*u25);
    if (!(isfinite(r_x_ddot) && isfinite(r_d_x_0) && isfinite(r_d_x_2) && isfinite(r_d_x_3) && isfinite(r_d_v_3)
          && isfinite(r_d_tau))) {
        return HB_NONFINITE;
    }
    out->x_ddot = r_x_ddot;
    out->d_x_0 = r_d_x_0;
    out->d_x_2 = r_d_x_2;
    out->d_x_3 = r_d_x_3;
    out->d_v_3 = r_d_v_3;
    out->d_tau = r_d_tau;
    return HB_OK;
}

hb_status delays_2_3_3_float_scaled_rhs_jacobian(
    const delays_2_3_3_float_params *p,
    float x_0,
    float x_2,
    float x_3,
    float v_3,
    float tau,
    delays_2_3_3_float_scaled_rhs_derivatives *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_2)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(v_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_2_3_3_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_2_3_3_float_scaled_rhs_jacobian_body(p, x_0, x_2, x_3, v_3, tau, out);
}

/* ---- the model as the runtime sees it: its closed forms behind const void *, the
 * parameters checked once by bound() ---- */

static hb_status model_frequency_coefficients(const void *p, float *c)
{
    return delays_2_3_3_float_frequency_coefficients_body((const delays_2_3_3_float_params *)p, c);
}

static hb_status model_elimination_coefficients(const void *p, float omega, float *e)
{
    return delays_2_3_3_float_elimination_coefficients_body((const delays_2_3_3_float_params *)p, omega, e);
}

static hb_status model_delay_coefficients(const void *p, float omega, float *a)
{
    return delays_2_3_3_float_delay_coefficients_body((const delays_2_3_3_float_params *)p, omega, a);
}

static hb_status model_axis_polynomials(const void *p, float omega, float x, float *parts)
{
    return delays_2_3_3_float_axis_polynomials_body((const delays_2_3_3_float_params *)p, omega, x, parts);
}

static hb_status model_on_axis(const void *p, float omega, float tau, hbf_on_axis *out)
{
    return delays_2_3_3_float_characteristic_on_axis_body((const delays_2_3_3_float_params *)p, omega,
        tau, out);
}

static hb_status model_root_sensitivity(const void *p, float tau, float lambda_re,
                                        float lambda_im, float *re, float *im)
{
    return delays_2_3_3_float_root_sensitivity_body((const delays_2_3_3_float_params *)p, tau, lambda_re,
        lambda_im, re, im);
}

static hb_status model_zero_delay(const void *p, float *c2, float *c1, float *c0)
{
    delays_2_3_3_float_quadratic q;
    const hb_status status =
        delays_2_3_3_float_zero_delay_polynomial_body((const delays_2_3_3_float_params *)p, &q);
    if (status == HB_OK) {
        *c2 = q.c_2;
        *c1 = q.c_1;
        *c0 = q.c_0;
    }
    return status;
}

void delays_2_3_3_float_model(const delays_2_3_3_float_params *p, hbf_model *m)
{
    m->params = p;
    m->frequency_degree = DELAYS_2_3_3_FLOAT_FREQUENCY_DEGREE;
    m->elimination_degree = DELAYS_2_3_3_FLOAT_ELIMINATION_DEGREE;
    m->delay_degree = DELAYS_2_3_3_FLOAT_DELAY_DEGREE;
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
static hb_status bound(const delays_2_3_3_float_params *p, int outputs_valid, hbf_model *m)
{
    const hb_status status = outputs_valid ? delays_2_3_3_float_check_parameters(p)
                                           : HB_INVALID_ARGUMENT;
    if (status == HB_OK) {
        delays_2_3_3_float_model(p, m);
    }
    return status;
}

hb_status delays_2_3_3_float_frequency_roots(const delays_2_3_3_float_params *p,
    float omega[DELAYS_2_3_3_FLOAT_MAX_FREQUENCIES], int *count)
{
    hbf_model m;
    const hb_status status = bound(p, omega != NULL && count != NULL, &m);
    return status != HB_OK ? status
        : hbf_frequency_roots(&m, omega, DELAYS_2_3_3_FLOAT_MAX_FREQUENCIES, count);
}

hb_status delays_2_3_3_float_unstable_roots_at_zero_delay(const delays_2_3_3_float_params *p, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hbf_unstable_roots_at_zero_delay(&m, count);
}

hb_status delays_2_3_3_float_crossings(const delays_2_3_3_float_params *p, float tau_max,
    hbf_crossing *out, int capacity, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL && capacity >= 0
                                   && (out != NULL || capacity == 0), &m);
    return status != HB_OK ? status : hbf_crossings(&m, tau_max, out, capacity, count);
}

hb_status delays_2_3_3_float_critical_delay(const delays_2_3_3_float_params *p, float tau_max,
    hbf_crossing *critical)
{
    hbf_model m;
    const hb_status status = bound(p, critical != NULL, &m);
    return status != HB_OK ? status : hbf_critical_delay(&m, tau_max, critical);
}

hb_status delays_2_3_3_float_unstable_root_count(const delays_2_3_3_float_params *p, float tau, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hbf_unstable_root_count(&m, tau, count);
}

hb_status delays_2_3_3_float_hopf_point(const delays_2_3_3_float_params *p, float tau_max,
    delays_2_3_3_float_hopf_result *out)
{
    hbf_crossing x;
    hbf_model m;
    delays_2_3_3_float_hopf h;
    int n0 = 0;
    hb_status status = bound(p, out != NULL, &m);
    if (status == HB_OK) {
        status = hbf_first_instability(&m, tau_max, &x, &n0);
    }
    if (status == HB_OK) { /* omega > 0 and tau > 0, finite: the runtime's contract */
        status = delays_2_3_3_float_hopf_coefficients_body(p, x.omega, x.tau, &h);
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

hb_status delays_2_3_3_float_unstable_root_count_batch(const delays_2_3_3_float_params *p, const float *tau,
    int n, int *count, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || tau == NULL || count == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = delays_2_3_3_float_unstable_root_count(&p[i], tau[i], &count[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_INVALID_PARAMETER : HB_OK;
}

hb_status delays_2_3_3_float_hopf_point_batch(const delays_2_3_3_float_params *p, int n, float tau_max,
    delays_2_3_3_float_hopf_result *out, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || out == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = delays_2_3_3_float_hopf_point(&p[i], tau_max, &out[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_NO_CROSSING : HB_OK;
}
