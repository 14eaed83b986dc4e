/* generated from derive/codegen/templates/model/MODEL.c.jinja — do not edit */
/**
 * @file delays_1_1_1_float.c
 * @brief Closed forms of the balance model "delays_1_1_1", printed from SymPy after CSE,
 *        and the binding of the runtime's root solving (hb_runtime.c) to them.
 */
#include "delays_1_1_1_float.h"

#include <math.h>
#include <stddef.h>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && (__FINITE_MATH_ONLY__ > 0))
/* -ffast-math / -ffinite-math-only remove every isfinite() test: HB_OK would no longer mean
 * finite outputs.  The control fast path (delays_1_1_1_control*.c) tests the bits instead
 * and may be built with them. */
#error "delays_1_1_1_float.c needs IEEE semantics: compile without -ffast-math/-ffinite-math-only"
#endif

hb_status delays_1_1_1_float_check_parameters(const delays_1_1_1_float_params *p)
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

/* delays_1_1_1_float_derived_parameters without its checks */
static hb_status delays_1_1_1_float_derived_parameters_body(
    const delays_1_1_1_float_params *p,
    delays_1_1_1_float_derived *out)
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

hb_status delays_1_1_1_float_derived_parameters(
    const delays_1_1_1_float_params *p,
    delays_1_1_1_float_derived *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_derived_parameters_body(p, out);
}

/* delays_1_1_1_float_frequency_coefficients without its checks */
static hb_status delays_1_1_1_float_frequency_coefficients_body(
    const delays_1_1_1_float_params *p,
    float coefficients[5])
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
    const float r_c_0 = 1.0f;
    const float r_c_1 = 0.0f;
    const float r_c_2 = -(D*D) + 2.0f*c_ab;
    const float r_c_3 = 0.0f;
    const float r_c_4 = -(F_r*F_r) - 2.0f*F_r*P - (P*P) + (c_ab*c_ab);
    if (!(isfinite(r_c_0) && isfinite(r_c_1) && isfinite(r_c_2) && isfinite(r_c_3) && isfinite(r_c_4))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_c_0;
    coefficients[1] = r_c_1;
    coefficients[2] = r_c_2;
    coefficients[3] = r_c_3;
    coefficients[4] = r_c_4;
    return HB_OK;
}

hb_status delays_1_1_1_float_frequency_coefficients(
    const delays_1_1_1_float_params *p,
    float coefficients[5])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_frequency_coefficients_body(p, coefficients);
}

/* delays_1_1_1_float_elimination_coefficients without its checks */
static hb_status delays_1_1_1_float_elimination_coefficients_body(
    const delays_1_1_1_float_params *p,
    float omega,
    float coefficients[2])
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

    /* output terms: 1 intermediate terms */
    const float u0 = (omega*omega);
    const float r_e_0 = -(D*D)*u0 - (F_r*F_r) - 2.0f*F_r*P - (P*P);
    const float r_e_1 = F_r*c_ab + F_r*u0 + P*c_ab + P*u0;
    if (!(isfinite(r_e_0) && isfinite(r_e_1))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_e_0;
    coefficients[1] = r_e_1;
    return HB_OK;
}

hb_status delays_1_1_1_float_elimination_coefficients(
    const delays_1_1_1_float_params *p,
    float omega,
    float coefficients[2])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_elimination_coefficients_body(p, omega, coefficients);
}

/* delays_1_1_1_float_delay_coefficients without its checks */
static hb_status delays_1_1_1_float_delay_coefficients_body(
    const delays_1_1_1_float_params *p,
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

    /* derived parameters c_ab = a + b and F_r (after (7), (23)): 2 intermediate terms */
    const float t0_0 = (1.0f/J_A);
    const float t0_1 = (1.0f/(k_f + k_t));
    const float c_ab = (k_t*k_t)*t0_0*t0_1 + t0_0*(-k_t + l*mg);
    const float F_r = F*k_f*k_t*t0_1;

    /* output terms: 0 intermediate terms */
    const float r_a_0_re = -c_ab - (omega*omega);
    const float r_a_0_im = 0.0f;
    const float r_a_1_re = F_r + P;
    const float r_a_1_im = D*omega;
    if (!(isfinite(r_a_0_re) && isfinite(r_a_0_im) && isfinite(r_a_1_re) && isfinite(r_a_1_im))) {
        return HB_NONFINITE;
    }
    coefficients[0] = r_a_0_re;
    coefficients[1] = r_a_0_im;
    coefficients[2] = r_a_1_re;
    coefficients[3] = r_a_1_im;
    return HB_OK;
}

hb_status delays_1_1_1_float_delay_coefficients(
    const delays_1_1_1_float_params *p,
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_delay_coefficients_body(p, omega, coefficients);
}

/* delays_1_1_1_float_axis_polynomials without its checks */
static hb_status delays_1_1_1_float_axis_polynomials_body(
    const delays_1_1_1_float_params *p,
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

    /* output terms: 1 intermediate terms */
    const float u0 = D*omega;
    const float r_R0 = F_r*x + P*x - c_ab - (omega*omega);
    const float r_R1 = u0;
    const float r_I0 = u0*x;
    const float r_I1 = -F_r - P;
    if (!(isfinite(r_R0) && isfinite(r_R1) && isfinite(r_I0) && isfinite(r_I1))) {
        return HB_NONFINITE;
    }
    parts[0] = r_R0;
    parts[1] = r_R1;
    parts[2] = r_I0;
    parts[3] = r_I1;
    return HB_OK;
}

hb_status delays_1_1_1_float_axis_polynomials(
    const delays_1_1_1_float_params *p,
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_axis_polynomials_body(p, omega, x, parts);
}

/* delays_1_1_1_float_characteristic_function without its checks */
static hb_status delays_1_1_1_float_characteristic_function_body(
    const delays_1_1_1_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    delays_1_1_1_float_characteristic *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;

    /* output terms: 24 intermediate terms */
    const float u0 = (lambda_re*lambda_re);
    const float u1 = (lambda_im*lambda_im);
    const float u2 = expf(-lambda_re*tau);
    const float u3 = lambda_im*tau;
    const float u4 = cosf(u3);
    const float u5 = u2*u4;
    const float u6 = P*u5;
    const float u7 = (1.0f/J_A);
    const float u8 = (1.0f/(k_f + k_t));
    const float u9 = F*k_f*k_t*u8;
    const float u10 = u5*u9;
    const float u11 = sinf(u3);
    const float u12 = lambda_im*u2;
    const float u13 = u11*u12;
    const float u14 = lambda_re*u5 + u13;
    const float u15 = D*u14;
    const float u16 = 2.0f*lambda_re;
    const float u17 = u11*u2;
    const float u18 = P*u17;
    const float u19 = u17*u9;
    const float u20 = u12*u4;
    const float u21 = -lambda_re*u17 + u20;
    const float u22 = D*u21;
    const float u23 = u0 - u1;
    const float r_value_re = -(k_t*k_t)*u7*u8 + u0 - u1 + u10 + u15 + u6 - u7*(-k_t + l*mg);
    const float r_value_im = lambda_im*u16 - u18 - u19 + u22;
    const float r_d_lambda_re = D*u2*u4 + 2.0f*lambda_re - tau*u10 - tau*u15 - tau*u6;
    const float r_d_lambda_im = -D*u17 + 2.0f*lambda_im + tau*u18 + tau*u19 - tau*u22;
    const float r_d_tau_re = -D*(u13*u16 + u23*u5) - P*u14 - u14*u9;
    const float r_d_tau_im = -D*(u16*u20 - u17*u23) - P*u21 - u21*u9;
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

hb_status delays_1_1_1_float_characteristic_function(
    const delays_1_1_1_float_params *p,
    float tau,
    float lambda_re,
    float lambda_im,
    delays_1_1_1_float_characteristic *out)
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_characteristic_function_body(p, tau, lambda_re, lambda_im, out);
}

/* delays_1_1_1_float_characteristic_on_axis without its checks */
static hb_status delays_1_1_1_float_characteristic_on_axis_body(
    const delays_1_1_1_float_params *p,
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

    /* output terms: 9 intermediate terms */
    const float u0 = P*cos_1wt;
    const float u1 = D*omega*sin_1wt;
    const float u2 = (1.0f/(k_f + k_t));
    const float u3 = F*k_f*k_t*u2;
    const float u4 = cos_1wt*u3;
    const float u5 = (1.0f/J_A);
    const float u6 = P*sin_1wt;
    const float u7 = sin_1wt*u3;
    const float u8 = -P - u3;
    const float r_value_re = -(k_t*k_t)*u2*u5 - (omega*omega) + u0 + u1 + u4 - u5*(-k_t + l*mg);
    const float r_value_im = D*cos_1wt*omega - u6 - u7;
    const float r_d_omega_re = D*cos_1wt*omega*tau + D*sin_1wt - 2.0f*omega - tau*u6 - tau*u7;
    const float r_d_omega_im = D*cos_1wt - tau*u0 - tau*u1 - tau*u4;
    const float r_d_tau_re = omega*(D*cos_1wt*omega + sin_1wt*u8);
    const float r_d_tau_im = omega*(cos_1wt*u8 - u1);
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

hb_status delays_1_1_1_float_characteristic_on_axis(
    const delays_1_1_1_float_params *p,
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_characteristic_on_axis_body(p, omega, tau, out);
}

/* delays_1_1_1_float_root_sensitivity without its checks */
static hb_status delays_1_1_1_float_root_sensitivity_body(
    const delays_1_1_1_float_params *p,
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

    /* output terms: 14 intermediate terms */
    const float u0 = D*lambda_im;
    const float u1 = 2.0f/((E_im*E_im) + (E_re*E_re));
    const float u2 = lambda_re*u1;
    const float u3 = lambda_im*u1;
    const float u4 = E_im*u2 - E_re*u3 + tau*u0;
    const float u5 = D*lambda_re;
    const float u6 = F*k_f*k_t/(k_f + k_t);
    const float u7 = -D - E_im*u3 - E_re*u2 + P*tau + tau*u5 + tau*u6;
    const float u8 = (1.0f/((u4*u4) + (u7*u7)));
    const float u9 = lambda_re*u8;
    const float u10 = lambda_im*u8;
    const float u11 = u10*u7 - u4*u9;
    const float u12 = -P - u5 - u6;
    const float u13 = u10*u4 + u7*u9;
    const float r_re_dlambda_dtau = u0*u11 + u12*u13;
    const float r_im_dlambda_dtau = -u0*u13 + u11*u12;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return HB_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return HB_OK;
}

hb_status delays_1_1_1_float_root_sensitivity(
    const delays_1_1_1_float_params *p,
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_root_sensitivity_body(
        p, tau, lambda_re, lambda_im, re_dlambda_dtau, im_dlambda_dtau);
}

/* delays_1_1_1_float_zero_delay_polynomial without its checks */
static hb_status delays_1_1_1_float_zero_delay_polynomial_body(
    const delays_1_1_1_float_params *p,
    delays_1_1_1_float_quadratic *out)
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

hb_status delays_1_1_1_float_zero_delay_polynomial(
    const delays_1_1_1_float_params *p,
    delays_1_1_1_float_quadratic *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_zero_delay_polynomial_body(p, out);
}

/* delays_1_1_1_float_static_boundary without its checks */
static hb_status delays_1_1_1_float_static_boundary_body(
    const delays_1_1_1_float_params *p,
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

hb_status delays_1_1_1_float_static_boundary(
    const delays_1_1_1_float_params *p,
    float *P_static)
{
    hb_status status;
    if (p == NULL || P_static == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_static_boundary_body(p, P_static);
}

/* delays_1_1_1_float_d_subdivision without its checks */
static hb_status delays_1_1_1_float_d_subdivision_body(
    const delays_1_1_1_float_params *p,
    float omega,
    float tau,
    delays_1_1_1_float_pd_point *out)
{
    const float k_t = p->k_t;
    const float mg = p->mg;
    const float l = p->l;
    const float J_A = p->J_A;
    const float k_f = p->k_f;
    const float F = p->F;

    /* output terms: 7 intermediate terms */
    const float u0 = (omega*omega);
    const float u1 = omega*tau;
    const float u2 = cosf(u1);
    const float u3 = (1.0f/(k_f + k_t));
    const float u4 = (1.0f/J_A);
    const float u5 = u4*(-k_t + l*mg);
    const float u6 = (k_t*k_t)*u3*u4;
    const float r_P_boundary = -F*k_f*k_t*u3 + u0*u2 + u2*u5 + u2*u6;
    const float r_D_boundary = (u0 + u5 + u6)*sinf(u1)/omega;
    if (!(isfinite(r_P_boundary) && isfinite(r_D_boundary))) {
        return HB_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return HB_OK;
}

hb_status delays_1_1_1_float_d_subdivision(
    const delays_1_1_1_float_params *p,
    float omega,
    float tau,
    delays_1_1_1_float_pd_point *out)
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_d_subdivision_body(p, omega, tau, out);
}

/* delays_1_1_1_float_hopf_coefficients without its checks */
static hb_status delays_1_1_1_float_hopf_coefficients_body(
    const delays_1_1_1_float_params *p,
    float omega_c,
    float tau_c,
    delays_1_1_1_float_hopf *out)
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

    /* coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms */
    const float t2_0 = (tau_c*tau_c);
    const float t2_1 = sin_1Omega*t2_0;
    const float t2_2 = D*omega_c;
    const float t2_3 = cos_1Omega*t2_0;
    const float t2_4 = (1.0f/k_sum);
    const float t2_5 = (k_t*k_t);
    const float rdot_re = D*cos_1Omega*tau_c + F*cos_1Omega*t2_0*t2_4*t2_5 - F*k_t*t2_3 - P*cos_1Omega*t2_0 - t2_1*t2_2;
    const float rdot_im = -D*sin_1Omega*tau_c + F*k_t*sin_1Omega*t2_0 - F*t2_1*t2_4*t2_5 + P*sin_1Omega*t2_0
        + 2.0f*omega_c*tau_c - t2_2*t2_3;

    /* coefficient of mu_1 R (the linear part): 8 intermediate terms */
    const float t3_0 = 2.0f*tau_c;
    const float t3_1 = P*t3_0;
    const float t3_2 = D*omega_c*tau_c;
    const float t3_3 = F*t3_0;
    const float t3_4 = k_t*t3_3;
    const float t3_5 = t3_0/J_A;
    const float t3_6 = (k_t*k_t)/k_sum;
    const float t3_7 = t3_3*t3_6;
    const float mu_re = cos_1Omega*t3_1 + cos_1Omega*t3_4 - cos_1Omega*t3_7 + k_t*t3_5 - l*mg*t3_5 + sin_1Omega*t3_2
        - t3_5*t3_6;
    const float mu_im = cos_1Omega*t3_2 - sin_1Omega*t3_1 - sin_1Omega*t3_4 + sin_1Omega*t3_7;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 8 intermediate terms */
    const float t4_0 = (tau_c*tau_c);
    const float t4_1 = F*k_t*(k_sum - k_t)/k_sum + P;
    const float t4_2 = D*omega_c;
    const float t4_3 = 2.0f*t4_1*t4_2;
    const float t4_4 = -(D*D)*(omega_c*omega_c) + (t4_1*t4_1);
    const float t4_5 = cos_1Omega*t4_3 - sin_1Omega*t4_4;
    const float t4_6 = cos_1Omega*t4_4 + sin_1Omega*t4_3;
    const float t4_7 = (J_A*J_A)*t4_0;
    const float cubic_g_re = (1.0f/2.0f)*l*mg*t4_0/J_A;
    const float cubic_g_im = 0.0f;
    const float cubic_s_re = -t4_7*(t4_1*t4_6 + t4_2*t4_5);
    const float cubic_s_im = -t4_7*(t4_1*t4_5 - t4_2*t4_6);

    /* coefficient of R^2 conj(R) (the cubic form): geometric + saturation / alpha^2: 1 intermediate terms */
    const float t5_0 = (1.0f/(alpha*alpha));
    const float cubic_re = cubic_g_re + cubic_s_re*t5_0;
    const float cubic_im = cubic_g_im + cubic_s_im*t5_0;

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

hb_status delays_1_1_1_float_hopf_coefficients(
    const delays_1_1_1_float_params *p,
    float omega_c,
    float tau_c,
    delays_1_1_1_float_hopf *out)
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_hopf_coefficients_body(p, omega_c, tau_c, out);
}

/* delays_1_1_1_float_hopf_coefficients_direct without its checks */
static hb_status delays_1_1_1_float_hopf_coefficients_direct_body(
    const delays_1_1_1_float_params *p,
    float omega_c,
    float tau_c,
    delays_1_1_1_float_hopf *out)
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

    /* dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 10 intermediate terms */
    const float t2_0 = D*sin_1Omega;
    const float t2_1 = omega_c*tau_c;
    const float t2_2 = F*k_t;
    const float t2_3 = (1.0f/k_sum);
    const float t2_4 = (k_t*k_t);
    const float t2_5 = D*cos_1Omega;
    const float t2_6 = F*t2_3*t2_4;
    const float t2_7 = P*omega_c;
    const float t2_8 = (omega_c*omega_c);
    const float t2_9 = omega_c*t2_2;
    const float D_lambda_re = D*cos_1Omega + F*cos_1Omega*t2_3*t2_4*tau_c - P*cos_1Omega*tau_c - cos_1Omega*t2_2*tau_c
        - t2_0*t2_1;
    const float D_lambda_im = F*k_t*sin_1Omega*tau_c + P*sin_1Omega*tau_c + 2.0f*omega_c - sin_1Omega*t2_6*tau_c - t2_0
        - t2_1*t2_5;
    const float D_tau_re = omega_c*sin_1Omega*t2_6 - sin_1Omega*t2_7 - sin_1Omega*t2_9 + t2_5*t2_8;
    const float D_tau_im = F*cos_1Omega*omega_c*t2_3*t2_4 - cos_1Omega*t2_7 - cos_1Omega*t2_9 - t2_0*t2_8;

    /* resonant cubic C(q, q, conj q), q the critical eigenfunction: 52 intermediate terms */
    const float t3_0 = (tau_c*tau_c);
    const float t3_1 = (J_A*J_A)*t3_0/(alpha*alpha);
    const float t3_2 = 2.0f*t3_1;
    const float t3_3 = (P*P*P)*t3_2;
    const float t3_4 = sin_1Omega*t3_2;
    const float t3_5 = (P*P);
    const float t3_6 = D*omega_c;
    const float t3_7 = t3_5*t3_6;
    const float t3_8 = 6.0f*t3_1;
    const float t3_9 = cos_1Omega*t3_8;
    const float t3_10 = F*k_t;
    const float t3_11 = t3_10*t3_5;
    const float t3_12 = sin_1Omega*t3_1;
    const float t3_13 = 4.0f*P*t3_6;
    const float t3_14 = t3_10*t3_13;
    const float t3_15 = (D*D*D)*(omega_c*omega_c*omega_c);
    const float t3_16 = cos_1Omega*t3_2;
    const float t3_17 = (F*F*F);
    const float t3_18 = (k_t*k_t*k_t);
    const float t3_19 = t3_17*t3_18;
    const float t3_20 = (D*D)*(omega_c*omega_c);
    const float t3_21 = P*t3_20;
    const float t3_22 = (F*F);
    const float t3_23 = P*t3_22;
    const float t3_24 = (k_t*k_t);
    const float t3_25 = t3_24*t3_9;
    const float t3_26 = t3_22*t3_6;
    const float t3_27 = t3_24*t3_4;
    const float t3_28 = t3_10*t3_20;
    const float t3_29 = (k_t*k_t*k_t*k_t*k_t*k_t)*t3_17/(k_sum*k_sum*k_sum);
    const float t3_30 = t3_17*t3_9;
    const float t3_31 = (1.0f/(k_sum*k_sum));
    const float t3_32 = (k_t*k_t*k_t*k_t*k_t)*t3_31;
    const float t3_33 = (k_t*k_t*k_t*k_t);
    const float t3_34 = (1.0f/k_sum);
    const float t3_35 = t3_33*t3_34;
    const float t3_36 = F*t3_34;
    const float t3_37 = t3_36*t3_5;
    const float t3_38 = t3_31*t3_33;
    const float t3_39 = cos_1Omega*t3_1;
    const float t3_40 = t3_18*t3_34;
    const float t3_41 = t3_39*t3_40;
    const float t3_42 = 12.0f*t3_23;
    const float t3_43 = t3_13*t3_24*t3_36;
    const float t3_44 = t3_26*t3_38;
    const float t3_45 = t3_12*t3_40;
    const float t3_46 = 4.0f*t3_26;
    const float t3_47 = t3_16*t3_24;
    const float t3_48 = t3_20*t3_36;
    const float t3_49 = sin_1Omega*t3_8;
    const float t3_50 = t3_23*t3_49;
    const float t3_51 = t3_17*t3_49;
    const float cubic_re = cos_1Omega*t3_3 + t3_11*t3_9 + t3_12*t3_14 - t3_12*t3_43 + t3_15*t3_4 + t3_16*t3_19
        + t3_16*t3_21 + t3_16*t3_28 - t3_16*t3_29 + t3_23*t3_25 + t3_23*t3_38*t3_9 - t3_25*t3_37 + t3_26*t3_27
        + t3_30*t3_32 - t3_30*t3_35 + t3_4*t3_44 + t3_4*t3_7 - t3_41*t3_42 - t3_45*t3_46 - t3_47*t3_48 - l*mg*t3_0/J_A;
    const float cubic_im = -sin_1Omega*t3_3 - t3_11*t3_49 + t3_14*t3_39 + t3_15*t3_16 + t3_16*t3_44 + t3_16*t3_7
        - t3_19*t3_4 - t3_21*t3_4 + t3_24*t3_37*t3_49 - t3_24*t3_50 + t3_26*t3_47 + t3_27*t3_48 - t3_28*t3_4
        + t3_29*t3_4 - t3_32*t3_51 + t3_35*t3_51 - t3_38*t3_50 - t3_39*t3_43 - t3_41*t3_46 + t3_42*t3_45;

    /* projection denominator 2 chi'(i Omega): 11 intermediate terms */
    const float t4_0 = 2.0f*cos_1Omega;
    const float t4_1 = (tau_c*tau_c);
    const float t4_2 = P*t4_1;
    const float t4_3 = 2.0f*sin_1Omega;
    const float t4_4 = t4_1*t4_3;
    const float t4_5 = D*omega_c;
    const float t4_6 = t4_0*t4_1;
    const float t4_7 = F*k_t;
    const float t4_8 = (1.0f/k_sum);
    const float t4_9 = (k_t*k_t);
    const float t4_10 = 4.0f*omega_c*tau_c;
    const float denominator_re = 2.0f*D*cos_1Omega*tau_c + 2.0f*F*cos_1Omega*t4_1*t4_8*t4_9 - t4_0*t4_2 - t4_4*t4_5
        - t4_6*t4_7;
    const float denominator_im = -D*t4_3*tau_c - F*t4_4*t4_8*t4_9 + (cos_1Omega*cos_1Omega)*t4_10
        + (sin_1Omega*sin_1Omega)*t4_10 + t4_2*t4_3 + t4_4*t4_7 - t4_5*t4_6;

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

hb_status delays_1_1_1_float_hopf_coefficients_direct(
    const delays_1_1_1_float_params *p,
    float omega_c,
    float tau_c,
    delays_1_1_1_float_hopf *out)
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_hopf_coefficients_direct_body(p, omega_c, tau_c, out);
}

/* delays_1_1_1_float_steady_amplitude without its checks */
static hb_status delays_1_1_1_float_steady_amplitude_body(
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

hb_status delays_1_1_1_float_steady_amplitude(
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
    return delays_1_1_1_float_steady_amplitude_body(Re_gamma, Re_Delta, tau, tau_c, rho);
}

/* delays_1_1_1_float_delta_split without its checks */
static hb_status delays_1_1_1_float_delta_split_body(
    const delays_1_1_1_float_params *p,
    float omega_c,
    float tau_c,
    delays_1_1_1_float_delta_parts *out)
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

    /* coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms */
    const float t2_0 = (tau_c*tau_c);
    const float t2_1 = sin_1Omega*t2_0;
    const float t2_2 = D*omega_c;
    const float t2_3 = cos_1Omega*t2_0;
    const float t2_4 = (1.0f/k_sum);
    const float t2_5 = (k_t*k_t);
    const float rdot_re = D*cos_1Omega*tau_c + F*cos_1Omega*t2_0*t2_4*t2_5 - F*k_t*t2_3 - P*cos_1Omega*t2_0 - t2_1*t2_2;
    const float rdot_im = -D*sin_1Omega*tau_c + F*k_t*sin_1Omega*t2_0 - F*t2_1*t2_4*t2_5 + P*sin_1Omega*t2_0
        + 2.0f*omega_c*tau_c - t2_2*t2_3;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 8 intermediate terms */
    const float t3_0 = (tau_c*tau_c);
    const float t3_1 = F*k_t*(k_sum - k_t)/k_sum + P;
    const float t3_2 = D*omega_c;
    const float t3_3 = 2.0f*t3_1*t3_2;
    const float t3_4 = -(D*D)*(omega_c*omega_c) + (t3_1*t3_1);
    const float t3_5 = cos_1Omega*t3_3 - sin_1Omega*t3_4;
    const float t3_6 = cos_1Omega*t3_4 + sin_1Omega*t3_3;
    const float t3_7 = (J_A*J_A)*t3_0;
    const float cubic_g_re = (1.0f/2.0f)*l*mg*t3_0/J_A;
    const float cubic_g_im = 0.0f;
    const float cubic_s_re = -t3_7*(t3_1*t3_6 + t3_2*t3_5);
    const float cubic_s_im = -t3_7*(t3_1*t3_5 - t3_2*t3_6);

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

hb_status delays_1_1_1_float_delta_split(
    const delays_1_1_1_float_params *p,
    float omega_c,
    float tau_c,
    delays_1_1_1_float_delta_parts *out)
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_delta_split_body(p, omega_c, tau_c, out);
}

/* delays_1_1_1_float_alpha_bautin without its checks */
static hb_status delays_1_1_1_float_alpha_bautin_body(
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

hb_status delays_1_1_1_float_alpha_bautin(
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
    return delays_1_1_1_float_alpha_bautin_body(Re_Delta_geometric, Re_Delta_saturation, alpha_B);
}

/* delays_1_1_1_float_control_torque without its checks */
static hb_status delays_1_1_1_float_control_torque_body(
    const delays_1_1_1_float_params *p,
    float M_f_1,
    float phi_1,
    float dphi_1,
    float *Q)
{
    const float J_A = p->J_A;
    const float F = p->F;
    const float P = p->P;
    const float D = p->D;
    const float alpha = p->alpha;

    /* output terms: 0 intermediate terms */
    const float r_Q = alpha*tanhf(J_A*(D*dphi_1 + F*M_f_1 + P*phi_1)/alpha);
    if (!(isfinite(r_Q))) {
        return HB_NONFINITE;
    }
    *Q = r_Q;
    return HB_OK;
}

hb_status delays_1_1_1_float_control_torque(
    const delays_1_1_1_float_params *p,
    float M_f_1,
    float phi_1,
    float dphi_1,
    float *Q)
{
    hb_status status;
    if (p == NULL || Q == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(M_f_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_1)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_control_torque_body(p, M_f_1, phi_1, dphi_1, Q);
}

/* delays_1_1_1_float_foot_moment without its checks */
static hb_status delays_1_1_1_float_foot_moment_body(
    const delays_1_1_1_float_params *p,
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

hb_status delays_1_1_1_float_foot_moment(
    const delays_1_1_1_float_params *p,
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_foot_moment_body(p, varphi, M_f);
}

/* delays_1_1_1_float_plant_acceleration without its checks */
static hb_status delays_1_1_1_float_plant_acceleration_body(
    const delays_1_1_1_float_params *p,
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

hb_status delays_1_1_1_float_plant_acceleration(
    const delays_1_1_1_float_params *p,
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
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_plant_acceleration_body(p, varphi, Q, phi_ddot);
}

/* delays_1_1_1_float_rhs without its checks */
static hb_status delays_1_1_1_float_rhs_body(
    const delays_1_1_1_float_params *p,
    float phi_0,
    float phi_1,
    float dphi_1,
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
    const float u3 = alpha*tanhf(J_A*(D*dphi_1 + F*phi_1*u0*u1 + P*phi_1)/alpha);
    const float r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A;
    if (!(isfinite(r_phi_ddot))) {
        return HB_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return HB_OK;
}

hb_status delays_1_1_1_float_rhs(
    const delays_1_1_1_float_params *p,
    float phi_0,
    float phi_1,
    float dphi_1,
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
    if (!isfinite(dphi_1)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_rhs_body(p, phi_0, phi_1, dphi_1, phi_ddot);
}

/* delays_1_1_1_float_rhs_jacobian without its checks */
static hb_status delays_1_1_1_float_rhs_jacobian_body(
    const delays_1_1_1_float_params *p,
    float phi_0,
    float phi_1,
    float dphi_1,
    delays_1_1_1_float_rhs_derivatives *out)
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

    /* output terms: 11 intermediate terms */
    const float u0 = k_f*k_t;
    const float u1 = sinf(phi_0);
    const float u2 = (1.0f/(k_f + k_t));
    const float u3 = F*u0*u2;
    const float u4 = tanhf(J_A*(D*dphi_1 + P*phi_1 + phi_1*u3)/alpha);
    const float u5 = alpha*u4;
    const float u6 = u2/J_A;
    const float u7 = l*mg*cosf(phi_0);
    const float u8 = J_A*(1.0f - (u4*u4));
    const float u9 = u8*(P + u3);
    const float u10 = D*u8;
    const float r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0);
    const float r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0);
    const float r_d_phi_1 = u6*(-k_f*u9 - k_t*u9);
    const float r_d_dphi_1 = u6*(-k_f*u10 - k_t*u10);
    if (!(isfinite(r_phi_ddot) && isfinite(r_d_phi_0) && isfinite(r_d_phi_1) && isfinite(r_d_dphi_1))) {
        return HB_NONFINITE;
    }
    out->phi_ddot = r_phi_ddot;
    out->d_phi_0 = r_d_phi_0;
    out->d_phi_1 = r_d_phi_1;
    out->d_dphi_1 = r_d_dphi_1;
    return HB_OK;
}

hb_status delays_1_1_1_float_rhs_jacobian(
    const delays_1_1_1_float_params *p,
    float phi_0,
    float phi_1,
    float dphi_1,
    delays_1_1_1_float_rhs_derivatives *out)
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
    if (!isfinite(dphi_1)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_rhs_jacobian_body(p, phi_0, phi_1, dphi_1, out);
}

/* delays_1_1_1_float_scaled_rhs without its checks */
static hb_status delays_1_1_1_float_scaled_rhs_body(
    const delays_1_1_1_float_params *p,
    float x_0,
    float x_1,
    float v_1,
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

    /* output terms: 6 intermediate terms */
    const float u0 = k_f + k_t;
    const float u1 = (1.0f/u0);
    const float u2 = k_f*k_t;
    const float u3 = l*mg*sinf(x_0);
    const float u4 = tau*x_1;
    const float u5 = alpha*tanhf(J_A*u1*(D*u0*v_1 + F*u2*u4 + P*u0*u4)/(alpha*tau));
    const float r_x_ddot = -(tau*tau)*u1*(-k_f*u3 + k_f*u5 - k_t*u3 + k_t*u5 + u2*x_0)/J_A;
    if (!(isfinite(r_x_ddot))) {
        return HB_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return HB_OK;
}

hb_status delays_1_1_1_float_scaled_rhs(
    const delays_1_1_1_float_params *p,
    float x_0,
    float x_1,
    float v_1,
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
    if (!isfinite(v_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_scaled_rhs_body(p, x_0, x_1, v_1, tau, x_ddot);
}

/* delays_1_1_1_float_scaled_rhs_jacobian without its checks */
static hb_status delays_1_1_1_float_scaled_rhs_jacobian_body(
    const delays_1_1_1_float_params *p,
    float x_0,
    float x_1,
    float v_1,
    float tau,
    delays_1_1_1_float_scaled_rhs_derivatives *out)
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

    /* output terms: 27 intermediate terms */
    const float u0 = k_f*k_t;
    const float u1 = l*mg;
    const float u2 = u1*sinf(x_0);
    const float u3 = k_f + k_t;
    const float u4 = F*u0;
    const float u5 = tau*u4;
    const float u6 = P*u3;
    const float u7 = tau*u6;
    const float u8 = D*u3*v_1 + u5*x_1 + u7*x_1;
    const float u9 = (1.0f/alpha);
    const float u10 = (1.0f/u3);
    const float u11 = J_A/tau;
    const float u12 = u10*u11;
    const float u13 = u12*u9;
    const float u14 = tanhf(u13*u8);
    const float u15 = alpha*u14;
    const float u16 = k_f*u15 - k_f*u2 + k_t*u15 - k_t*u2 + u0*x_0;
    const float u17 = (1.0f/J_A);
    const float u18 = (tau*tau);
    const float u19 = u10*u17*u18;
    const float u20 = u1*cosf(x_0);
    const float u21 = 1.0f - (u14*u14);
    const float u22 = k_f*u21;
    const float u23 = u12*(u5 + u7);
    const float u24 = k_t*u21;
    const float u25 = D*u11;
    const float u26 = alpha*(-J_A*u10*u8*u9/u18 + u13*(u4*x_1 + u6*x_1));
    const float r_x_ddot = -u16*u19;
    const float r_d_x_0 = -u19*(k_f*k_t - k_f*u20 - k_t*u20);
    const float r_d_x_1 = -u19*(u22*u23 + u23*u24);
    const float r_d_v_1 = -u19*(u22*u25 + u24*u25);
    const float r_d_tau = -2.0f*tau*u10*u16*u17 - u19*(u22*u26 + u24*u26);
    if (!(isfinite(r_x_ddot) && isfinite(r_d_x_0) && isfinite(r_d_x_1) && isfinite(r_d_v_1) && isfinite(r_d_tau))) {
        return HB_NONFINITE;
    }
    out->x_ddot = r_x_ddot;
    out->d_x_0 = r_d_x_0;
    out->d_x_1 = r_d_x_1;
    out->d_v_1 = r_d_v_1;
    out->d_tau = r_d_tau;
    return HB_OK;
}

hb_status delays_1_1_1_float_scaled_rhs_jacobian(
    const delays_1_1_1_float_params *p,
    float x_0,
    float x_1,
    float v_1,
    float tau,
    delays_1_1_1_float_scaled_rhs_derivatives *out)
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
    if (!isfinite(v_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0f)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_1_1_float_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_1_1_float_scaled_rhs_jacobian_body(p, x_0, x_1, v_1, tau, out);
}

/* ---- the model as the runtime sees it: its closed forms behind const void *, the
 * parameters checked once by bound() ---- */

static hb_status model_frequency_coefficients(const void *p, float *c)
{
    return delays_1_1_1_float_frequency_coefficients_body((const delays_1_1_1_float_params *)p, c);
}

static hb_status model_elimination_coefficients(const void *p, float omega, float *e)
{
    return delays_1_1_1_float_elimination_coefficients_body((const delays_1_1_1_float_params *)p, omega, e);
}

static hb_status model_delay_coefficients(const void *p, float omega, float *a)
{
    return delays_1_1_1_float_delay_coefficients_body((const delays_1_1_1_float_params *)p, omega, a);
}

static hb_status model_axis_polynomials(const void *p, float omega, float x, float *parts)
{
    return delays_1_1_1_float_axis_polynomials_body((const delays_1_1_1_float_params *)p, omega, x, parts);
}

static hb_status model_on_axis(const void *p, float omega, float tau, hbf_on_axis *out)
{
    return delays_1_1_1_float_characteristic_on_axis_body((const delays_1_1_1_float_params *)p, omega,
        tau, out);
}

static hb_status model_root_sensitivity(const void *p, float tau, float lambda_re,
                                        float lambda_im, float *re, float *im)
{
    return delays_1_1_1_float_root_sensitivity_body((const delays_1_1_1_float_params *)p, tau, lambda_re,
        lambda_im, re, im);
}

static hb_status model_zero_delay(const void *p, float *c2, float *c1, float *c0)
{
    delays_1_1_1_float_quadratic q;
    const hb_status status =
        delays_1_1_1_float_zero_delay_polynomial_body((const delays_1_1_1_float_params *)p, &q);
    if (status == HB_OK) {
        *c2 = q.c_2;
        *c1 = q.c_1;
        *c0 = q.c_0;
    }
    return status;
}

void delays_1_1_1_float_model(const delays_1_1_1_float_params *p, hbf_model *m)
{
    m->params = p;
    m->frequency_degree = DELAYS_1_1_1_FLOAT_FREQUENCY_DEGREE;
    m->elimination_degree = DELAYS_1_1_1_FLOAT_ELIMINATION_DEGREE;
    m->delay_degree = DELAYS_1_1_1_FLOAT_DELAY_DEGREE;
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
static hb_status bound(const delays_1_1_1_float_params *p, int outputs_valid, hbf_model *m)
{
    const hb_status status = outputs_valid ? delays_1_1_1_float_check_parameters(p)
                                           : HB_INVALID_ARGUMENT;
    if (status == HB_OK) {
        delays_1_1_1_float_model(p, m);
    }
    return status;
}

hb_status delays_1_1_1_float_frequency_roots(const delays_1_1_1_float_params *p,
    float omega[DELAYS_1_1_1_FLOAT_MAX_FREQUENCIES], int *count)
{
    hbf_model m;
    const hb_status status = bound(p, omega != NULL && count != NULL, &m);
    return status != HB_OK ? status
        : hbf_frequency_roots(&m, omega, DELAYS_1_1_1_FLOAT_MAX_FREQUENCIES, count);
}

hb_status delays_1_1_1_float_unstable_roots_at_zero_delay(const delays_1_1_1_float_params *p, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hbf_unstable_roots_at_zero_delay(&m, count);
}

hb_status delays_1_1_1_float_crossings(const delays_1_1_1_float_params *p, float tau_max,
    hbf_crossing *out, int capacity, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL && capacity >= 0
                                   && (out != NULL || capacity == 0), &m);
    return status != HB_OK ? status : hbf_crossings(&m, tau_max, out, capacity, count);
}

hb_status delays_1_1_1_float_critical_delay(const delays_1_1_1_float_params *p, float tau_max,
    hbf_crossing *critical)
{
    hbf_model m;
    const hb_status status = bound(p, critical != NULL, &m);
    return status != HB_OK ? status : hbf_critical_delay(&m, tau_max, critical);
}

hb_status delays_1_1_1_float_unstable_root_count(const delays_1_1_1_float_params *p, float tau, int *count)
{
    hbf_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hbf_unstable_root_count(&m, tau, count);
}

hb_status delays_1_1_1_float_hopf_point(const delays_1_1_1_float_params *p, float tau_max,
    delays_1_1_1_float_hopf_result *out)
{
    hbf_crossing x;
    hbf_model m;
    delays_1_1_1_float_hopf h;
    int n0 = 0;
    hb_status status = bound(p, out != NULL, &m);
    if (status == HB_OK) {
        status = hbf_first_instability(&m, tau_max, &x, &n0);
    }
    if (status == HB_OK) { /* omega > 0 and tau > 0, finite: the runtime's contract */
        status = delays_1_1_1_float_hopf_coefficients_body(p, x.omega, x.tau, &h);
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

hb_status delays_1_1_1_float_unstable_root_count_batch(const delays_1_1_1_float_params *p, const float *tau,
    int n, int *count, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || tau == NULL || count == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = delays_1_1_1_float_unstable_root_count(&p[i], tau[i], &count[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_INVALID_PARAMETER : HB_OK;
}

hb_status delays_1_1_1_float_hopf_point_batch(const delays_1_1_1_float_params *p, int n, float tau_max,
    delays_1_1_1_float_hopf_result *out, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || out == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = delays_1_1_1_float_hopf_point(&p[i], tau_max, &out[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_NO_CROSSING : HB_OK;
}
