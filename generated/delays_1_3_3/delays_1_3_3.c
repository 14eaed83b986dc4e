/* generated from derive/codegen/templates/model/MODEL.c.jinja — do not edit */
/**
 * @file delays_1_3_3.c
 * @brief Closed forms of the balance model "delays_1_3_3", printed from SymPy after CSE,
 *        and the binding of the runtime's root solving (hb_runtime.c) to them.
 */
#include "delays_1_3_3.h"

#include <math.h>
#include <stddef.h>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && (__FINITE_MATH_ONLY__ > 0))
/* -ffast-math / -ffinite-math-only remove every isfinite() test: HB_OK would no longer mean
 * finite outputs.  The control fast path (delays_1_3_3_control*.c) tests the bits instead
 * and may be built with them. */
#error "delays_1_3_3.c needs IEEE semantics: compile without -ffast-math/-ffinite-math-only"
#endif

hb_status delays_1_3_3_check_parameters(const delays_1_3_3_params *p)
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
    return HB_OK;
}

/* delays_1_3_3_derived_parameters without its checks */
static hb_status delays_1_3_3_derived_parameters_body(
    const delays_1_3_3_params *p,
    delays_1_3_3_derived *out)
{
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
        return HB_NONFINITE;
    }
    out->a = r_a;
    out->b = r_b;
    out->r_0 = r_r_0;
    out->F_r = r_F_r;
    return HB_OK;
}

hb_status delays_1_3_3_derived_parameters(
    const delays_1_3_3_params *p,
    delays_1_3_3_derived *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_derived_parameters_body(p, out);
}

/* delays_1_3_3_frequency_coefficients without its checks */
static hb_status delays_1_3_3_frequency_coefficients_body(
    const delays_1_3_3_params *p,
    double coefficients[13])
{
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
    const double r_c_8 = 12.0*c_ab*u0*u4 - u0*u17 - u10*u18 - u11*u4 + 3.0*u12 + 15.0*u13 - u15 - u16 + 2.0*u2*u3
        - 6.0*u2*u6 - u3*u5 + 3.0*u3*u6;
    const double r_c_9 = 0.0;
    const double r_c_10 = 6.0*(c_ab*c_ab*c_ab*c_ab*c_ab) + 6.0*c_ab*u12 - 4.0*c_ab*u14 - u0*u19 + 4.0*u0*u2*u4
        + 6.0*u0*u4*u6 - u1*u12 - u1*u13 - u10*u6 - u16*u18 - u17*u4 - u8*u9;
    const double r_c_11 = 0.0;
    const double r_c_12 = -(P*P*P*P*P*P) + (c_ab*c_ab*c_ab*c_ab*c_ab*c_ab) + 2.0*u12*u2 + 3.0*u12*u6 - u13*u2 - u13*u5
        - u15*u6 - u16*u6 - u19*u4;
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

hb_status delays_1_3_3_frequency_coefficients(
    const delays_1_3_3_params *p,
    double coefficients[13])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_frequency_coefficients_body(p, coefficients);
}

/* delays_1_3_3_elimination_coefficients without its checks */
static hb_status delays_1_3_3_elimination_coefficients_body(
    const delays_1_3_3_params *p,
    double omega,
    double coefficients[6])
{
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

hb_status delays_1_3_3_elimination_coefficients(
    const delays_1_3_3_params *p,
    double omega,
    double coefficients[6])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_elimination_coefficients_body(p, omega, coefficients);
}

/* delays_1_3_3_delay_coefficients without its checks */
static hb_status delays_1_3_3_delay_coefficients_body(
    const delays_1_3_3_params *p,
    double omega,
    double coefficients[8])
{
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
    const double r_a_0_re = -c_ab - (omega*omega);
    const double r_a_0_im = 0.0;
    const double r_a_1_re = F_r;
    const double r_a_1_im = 0.0;
    const double r_a_2_re = 0.0;
    const double r_a_2_im = 0.0;
    const double r_a_3_re = P;
    const double r_a_3_im = D*omega;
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

hb_status delays_1_3_3_delay_coefficients(
    const delays_1_3_3_params *p,
    double omega,
    double coefficients[8])
{
    hb_status status;
    if (p == NULL || coefficients == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_delay_coefficients_body(p, omega, coefficients);
}

/* delays_1_3_3_axis_polynomials without its checks */
static hb_status delays_1_3_3_axis_polynomials_body(
    const delays_1_3_3_params *p,
    double omega,
    double x,
    double parts[4])
{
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
    const double u0 = 3.0*x;
    const double u1 = (x*x*x);
    const double u2 = D*omega;
    const double u3 = (x*x);
    const double u4 = 4.0*u2;
    const double r_R0 = F_r*x - P*u0 + 4.0*P*u1 - c_ab - (omega*omega);
    const double r_R1 = -u2 + u3*u4;
    const double r_I0 = -u0*u2 + u1*u4;
    const double r_I1 = -F_r - 4.0*P*u3 + P;
    if (!(isfinite(r_R0) && isfinite(r_R1) && isfinite(r_I0) && isfinite(r_I1))) {
        return HB_NONFINITE;
    }
    parts[0] = r_R0;
    parts[1] = r_R1;
    parts[2] = r_I0;
    parts[3] = r_I1;
    return HB_OK;
}

hb_status delays_1_3_3_axis_polynomials(
    const delays_1_3_3_params *p,
    double omega,
    double x,
    double parts[4])
{
    hb_status status;
    if (p == NULL || parts == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(x)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_axis_polynomials_body(p, omega, x, parts);
}

/* delays_1_3_3_characteristic_function without its checks */
static hb_status delays_1_3_3_characteristic_function_body(
    const delays_1_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    delays_1_3_3_characteristic *out)
{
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

hb_status delays_1_3_3_characteristic_function(
    const delays_1_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    delays_1_3_3_characteristic *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_characteristic_function_body(p, tau, lambda_re, lambda_im, out);
}

/* delays_1_3_3_characteristic_on_axis without its checks */
static hb_status delays_1_3_3_characteristic_on_axis_body(
    const delays_1_3_3_params *p,
    double omega,
    double tau,
    hb_on_axis *out)
{
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* cos wt, sin wt, wt = omega*tau: 1 intermediate terms */
    const double t0_0 = omega*tau;
    const double cos_1wt = cos(t0_0);
    const double sin_1wt = sin(t0_0);

    /* harmonics cos(k wt), sin(k wt): parts of (cos wt + i sin wt)^k: 2 intermediate terms */
    const double t1_0 = (cos_1wt*cos_1wt);
    const double t1_1 = (sin_1wt*sin_1wt);
    const double cos_2wt = t1_0 - t1_1;
    const double sin_2wt = 2.0*cos_1wt*sin_1wt;
    const double cos_3wt = (cos_1wt*cos_1wt*cos_1wt) - 3.0*cos_1wt*t1_1;
    const double sin_3wt = -(sin_1wt*sin_1wt*sin_1wt) + 3.0*sin_1wt*t1_0;

    /* output terms: 13 intermediate terms */
    const double u0 = P*cos_3wt;
    const double u1 = D*omega*sin_3wt;
    const double u2 = (1.0/(k_f + k_t));
    const double u3 = F*k_f*k_t*u2;
    const double u4 = cos_1wt*u3;
    const double u5 = (1.0/J_A);
    const double u6 = P*sin_3wt;
    const double u7 = sin_1wt*u3;
    const double u8 = 3.0*tau;
    const double u9 = 3.0*P;
    const double u10 = 3.0*D*omega;
    const double u11 = cos_2wt*u10 - sin_2wt*u9;
    const double u12 = -cos_2wt*u9 - sin_2wt*u10 - u3;
    const double r_value_re = -(k_t*k_t)*u2*u5 - (omega*omega) + u0 + u1 + u4 - u5*(-k_t + l*mg);
    const double r_value_im = D*cos_3wt*omega - u6 - u7;
    const double r_d_omega_re = 3.0*D*cos_3wt*omega*tau + D*sin_3wt - 2.0*omega - tau*u7 - u6*u8;
    const double r_d_omega_im = D*cos_3wt - tau*u4 - u0*u8 - u1*u8;
    const double r_d_tau_re = omega*(cos_1wt*u11 + sin_1wt*u12);
    const double r_d_tau_im = omega*(cos_1wt*u12 - sin_1wt*u11);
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

hb_status delays_1_3_3_characteristic_on_axis(
    const delays_1_3_3_params *p,
    double omega,
    double tau,
    hb_on_axis *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_characteristic_on_axis_body(p, omega, tau, out);
}

/* delays_1_3_3_root_sensitivity without its checks */
static hb_status delays_1_3_3_root_sensitivity_body(
    const delays_1_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    const double k_t = p->k_t;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* |E| = e^{-Re lambda tau}: 0 intermediate terms */
    const double E_mod = exp(-lambda_re*tau);

    /* E = e^{-lambda tau} = E_re + i E_im: 1 intermediate terms */
    const double t1_0 = lambda_im*tau;
    const double E_re = E_mod*cos(t1_0);
    const double E_im = -E_mod*sin(t1_0);

    /* output terms: 26 intermediate terms */
    const double u0 = 3.0*D;
    const double u1 = lambda_im*u0;
    const double u2 = (1.0/(k_f + k_t));
    const double u3 = (E_im*E_im);
    const double u4 = (E_re*E_re);
    const double u5 = -u3 + u4;
    const double u6 = (1.0/(4.0*u3*u4 + (u5*u5)));
    const double u7 = 2.0*E_im*E_re*F*k_f*k_t*u2*u6 - u1;
    const double u8 = 2.0*E_im;
    const double u9 = F*k_f*k_t*u2*u6;
    const double u10 = -2.0*E_re*u3 + E_re*u5;
    const double u11 = E_im*u5 + u4*u8;
    const double u12 = 2.0/((u10*u10) + (u11*u11));
    const double u13 = lambda_im*u12;
    const double u14 = lambda_re*u12;
    const double u15 = -E_re*tau*u8*u9 + tau*u1 - u10*u13 + u11*u14;
    const double u16 = 3.0*P;
    const double u17 = lambda_re*u0;
    const double u18 = u5*u9;
    const double u19 = -D + tau*u16 + tau*u17 + tau*u18 - u10*u14 - u11*u13;
    const double u20 = (1.0/((u15*u15) + (u19*u19)));
    const double u21 = lambda_re*u20;
    const double u22 = lambda_im*u20;
    const double u23 = -u15*u21 + u19*u22;
    const double u24 = -u16 - u17 - u18;
    const double u25 = u15*u22 + u19*u21;
    const double r_re_dlambda_dtau = -u23*u7 + u24*u25;
    const double r_im_dlambda_dtau = u23*u24 + u25*u7;
    if (!(isfinite(r_re_dlambda_dtau) && isfinite(r_im_dlambda_dtau))) {
        return HB_NONFINITE;
    }
    *re_dlambda_dtau = r_re_dlambda_dtau;
    *im_dlambda_dtau = r_im_dlambda_dtau;
    return HB_OK;
}

hb_status delays_1_3_3_root_sensitivity(
    const delays_1_3_3_params *p,
    double tau,
    double lambda_re,
    double lambda_im,
    double *re_dlambda_dtau,
    double *im_dlambda_dtau)
{
    hb_status status;
    if (p == NULL || re_dlambda_dtau == NULL || im_dlambda_dtau == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau >= 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_re)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(lambda_im)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_root_sensitivity_body(
        p, tau, lambda_re, lambda_im, re_dlambda_dtau, im_dlambda_dtau);
}

/* delays_1_3_3_zero_delay_polynomial without its checks */
static hb_status delays_1_3_3_zero_delay_polynomial_body(
    const delays_1_3_3_params *p,
    delays_1_3_3_quadratic *out)
{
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
        return HB_NONFINITE;
    }
    out->c_2 = r_c_2;
    out->c_1 = r_c_1;
    out->c_0 = r_c_0;
    return HB_OK;
}

hb_status delays_1_3_3_zero_delay_polynomial(
    const delays_1_3_3_params *p,
    delays_1_3_3_quadratic *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_zero_delay_polynomial_body(p, out);
}

/* delays_1_3_3_static_boundary without its checks */
static hb_status delays_1_3_3_static_boundary_body(const delays_1_3_3_params *p, double *P_static)
{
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
        return HB_NONFINITE;
    }
    *P_static = r_P_static;
    return HB_OK;
}

hb_status delays_1_3_3_static_boundary(const delays_1_3_3_params *p, double *P_static)
{
    hb_status status;
    if (p == NULL || P_static == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_static_boundary_body(p, P_static);
}

/* delays_1_3_3_d_subdivision without its checks */
static hb_status delays_1_3_3_d_subdivision_body(
    const delays_1_3_3_params *p,
    double omega,
    double tau,
    delays_1_3_3_pd_point *out)
{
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
        return HB_NONFINITE;
    }
    out->P_boundary = r_P_boundary;
    out->D_boundary = r_D_boundary;
    return HB_OK;
}

hb_status delays_1_3_3_d_subdivision(
    const delays_1_3_3_params *p,
    double omega,
    double tau,
    delays_1_3_3_pd_point *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega) && omega > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_d_subdivision_body(p, omega, tau, out);
}

/* delays_1_3_3_hopf_coefficients without its checks */
static hb_status delays_1_3_3_hopf_coefficients_body(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_hopf *out)
{
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const double k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const double t1_0 = omega_c*tau_c;
    const double cos_1Omega = cos(t1_0);
    const double sin_1Omega = sin(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms */
    const double t2_0 = (cos_1Omega*cos_1Omega);
    const double t2_1 = (sin_1Omega*sin_1Omega);
    const double cos_2Omega = t2_0 - t2_1;
    const double sin_2Omega = 2.0*cos_1Omega*sin_1Omega;
    const double cos_3Omega = (cos_1Omega*cos_1Omega*cos_1Omega) - 3.0*cos_1Omega*t2_1;
    const double sin_3Omega = -(sin_1Omega*sin_1Omega*sin_1Omega) + 3.0*sin_1Omega*t2_0;

    /* coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms */
    const double t3_0 = (tau_c*tau_c);
    const double t3_1 = 3.0*t3_0;
    const double t3_2 = F*t3_0;
    const double t3_3 = D*omega_c*t3_1;
    const double t3_4 = (1.0/k_sum);
    const double t3_5 = (k_t*k_t);
    const double rdot_re = D*cos_3Omega*tau_c + F*cos_1Omega*t3_0*t3_4*t3_5 - P*cos_3Omega*t3_1 - cos_1Omega*k_t*t3_2
        - sin_3Omega*t3_3;
    const double rdot_im = -D*sin_3Omega*tau_c + F*k_t*sin_1Omega*t3_0 + 3.0*P*sin_3Omega*t3_0 - cos_3Omega*t3_3
        + 2.0*omega_c*tau_c - sin_1Omega*t3_2*t3_4*t3_5;

    /* coefficient of mu_1 R (the linear part): 8 intermediate terms */
    const double t4_0 = 2.0*tau_c;
    const double t4_1 = P*t4_0;
    const double t4_2 = D*omega_c*tau_c;
    const double t4_3 = F*t4_0;
    const double t4_4 = k_t*t4_3;
    const double t4_5 = t4_0/J_A;
    const double t4_6 = (k_t*k_t)/k_sum;
    const double t4_7 = t4_3*t4_6;
    const double mu_re = cos_1Omega*t4_4 - cos_1Omega*t4_7 + cos_3Omega*t4_1 + k_t*t4_5 - l*mg*t4_5 + sin_3Omega*t4_2
        - t4_5*t4_6;
    const double mu_im = cos_3Omega*t4_2 - sin_1Omega*t4_4 + sin_1Omega*t4_7 - sin_3Omega*t4_1;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 10 intermediate terms */
    const double t5_0 = (tau_c*tau_c);
    const double t5_1 = D*omega_c;
    const double t5_2 = -P*sin_2Omega + cos_2Omega*t5_1;
    const double t5_3 = -t5_2;
    const double t5_4 = F*k_t*(k_sum - k_t)/k_sum + P*cos_2Omega + sin_2Omega*t5_1;
    const double t5_5 = 2.0*t5_2*t5_4;
    const double t5_6 = -(t5_2*t5_2) + (t5_4*t5_4);
    const double t5_7 = cos_1Omega*t5_5 - sin_1Omega*t5_6;
    const double t5_8 = cos_1Omega*t5_6 + sin_1Omega*t5_5;
    const double t5_9 = (J_A*J_A)*t5_0;
    const double cubic_g_re = (1.0/2.0)*l*mg*t5_0/J_A;
    const double cubic_g_im = 0.0;
    const double cubic_s_re = -t5_9*(-t5_3*t5_7 + t5_4*t5_8);
    const double cubic_s_im = -t5_9*(t5_3*t5_8 + t5_4*t5_7);

    /* coefficient of R^2 conj(R) (the cubic form): geometric + saturation / alpha^2: 1 intermediate terms */
    const double t6_0 = (1.0/(alpha*alpha));
    const double cubic_re = cubic_g_re + cubic_s_re*t6_0;
    const double cubic_im = cubic_g_im + cubic_s_im*t6_0;

    /* denominator |R' coefficient|^2: 0 intermediate terms */
    const double rdot_mod2 = (rdot_im*rdot_im) + (rdot_re*rdot_re);

    /* output terms: 1 intermediate terms */
    const double u0 = (1.0/rdot_mod2);
    const double r_re_gamma = u0*(-mu_im*rdot_im - mu_re*rdot_re);
    const double r_im_gamma = u0*(-mu_im*rdot_re + mu_re*rdot_im);
    const double r_re_delta = u0*(-cubic_im*rdot_im - cubic_re*rdot_re);
    const double r_im_delta = u0*(-cubic_im*rdot_re + cubic_re*rdot_im);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return HB_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return HB_OK;
}

hb_status delays_1_3_3_hopf_coefficients(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_hopf *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_hopf_coefficients_body(p, omega_c, tau_c, out);
}

/* delays_1_3_3_hopf_coefficients_direct without its checks */
static hb_status delays_1_3_3_hopf_coefficients_direct_body(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_hopf *out)
{
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const double k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const double t1_0 = omega_c*tau_c;
    const double cos_1Omega = cos(t1_0);
    const double sin_1Omega = sin(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms */
    const double t2_0 = (cos_1Omega*cos_1Omega);
    const double t2_1 = (sin_1Omega*sin_1Omega);
    const double cos_2Omega = t2_0 - t2_1;
    const double sin_2Omega = 2.0*cos_1Omega*sin_1Omega;
    const double cos_3Omega = (cos_1Omega*cos_1Omega*cos_1Omega) - 3.0*cos_1Omega*t2_1;
    const double sin_3Omega = -(sin_1Omega*sin_1Omega*sin_1Omega) + 3.0*sin_1Omega*t2_0;

    /* dD/dlambda and dD/dtau at lambda = i omega_c (for (19)): 14 intermediate terms */
    const double t3_0 = 3.0*tau_c;
    const double t3_1 = F*k_t;
    const double t3_2 = D*sin_3Omega;
    const double t3_3 = omega_c*t3_0;
    const double t3_4 = (1.0/k_sum);
    const double t3_5 = (k_t*k_t);
    const double t3_6 = omega_c*t3_1;
    const double t3_7 = P*omega_c;
    const double t3_8 = 3.0*sin_2Omega;
    const double t3_9 = cos_1Omega*t3_8;
    const double t3_10 = 3.0*cos_2Omega;
    const double t3_11 = sin_1Omega*t3_10;
    const double t3_12 = (omega_c*omega_c);
    const double t3_13 = D*t3_12;
    const double D_lambda_re = D*cos_3Omega + F*cos_1Omega*t3_4*t3_5*tau_c - P*cos_3Omega*t3_0 - cos_1Omega*t3_1*tau_c
        - t3_2*t3_3;
    const double D_lambda_im = -D*cos_3Omega*t3_3 + F*k_t*sin_1Omega*tau_c - F*sin_1Omega*t3_4*t3_5*tau_c
        + 3.0*P*sin_3Omega*tau_c + 2.0*omega_c - t3_2;
    const double D_tau_re = 3.0*D*cos_1Omega*cos_2Omega*t3_12 + F*omega_c*sin_1Omega*t3_4*t3_5 - sin_1Omega*t3_13*t3_8
        - sin_1Omega*t3_6 - t3_11*t3_7 - t3_7*t3_9;
    const double D_tau_im = F*cos_1Omega*omega_c*t3_4*t3_5 + 3.0*P*omega_c*sin_1Omega*sin_2Omega
        - cos_1Omega*t3_10*t3_7 - cos_1Omega*t3_6 - t3_11*t3_13 - t3_13*t3_9;

    /* resonant cubic C(q, q, conj q), q the critical eigenfunction: 100 intermediate terms */
    const double t4_0 = (tau_c*tau_c);
    const double t4_1 = (F*F*F);
    const double t4_2 = cos_1Omega*t4_1;
    const double t4_3 = (k_t*k_t*k_t);
    const double t4_4 = (J_A*J_A);
    const double t4_5 = (1.0/(alpha*alpha));
    const double t4_6 = t4_0*t4_4*t4_5;
    const double t4_7 = 2.0*t4_6;
    const double t4_8 = t4_3*t4_7;
    const double t4_9 = (cos_2Omega*cos_2Omega*cos_2Omega);
    const double t4_10 = (P*P*P)*t4_7;
    const double t4_11 = t4_10*t4_9;
    const double t4_12 = (sin_2Omega*sin_2Omega*sin_2Omega);
    const double t4_13 = t4_10*t4_12;
    const double t4_14 = cos_1Omega*t4_10;
    const double t4_15 = (sin_2Omega*sin_2Omega);
    const double t4_16 = cos_2Omega*t4_15;
    const double t4_17 = sin_1Omega*t4_10;
    const double t4_18 = (cos_2Omega*cos_2Omega);
    const double t4_19 = sin_2Omega*t4_18;
    const double t4_20 = 4.0*t4_6;
    const double t4_21 = sin_1Omega*t4_20;
    const double t4_22 = (P*P);
    const double t4_23 = F*t4_22;
    const double t4_24 = k_t*t4_23;
    const double t4_25 = cos_2Omega*sin_2Omega;
    const double t4_26 = t4_24*t4_25;
    const double t4_27 = D*omega_c;
    const double t4_28 = F*t4_27;
    const double t4_29 = k_t*t4_28;
    const double t4_30 = 8.0*t4_25;
    const double t4_31 = t4_29*t4_30;
    const double t4_32 = cos_1Omega*t4_6;
    const double t4_33 = P*t4_32;
    const double t4_34 = t4_12*t4_7;
    const double t4_35 = cos_1Omega*t4_34;
    const double t4_36 = t4_22*t4_27;
    const double t4_37 = t4_7*t4_9;
    const double t4_38 = sin_1Omega*t4_36;
    const double t4_39 = 6.0*t4_6;
    const double t4_40 = cos_1Omega*t4_39;
    const double t4_41 = t4_18*t4_24;
    const double t4_42 = cos_1Omega*t4_7;
    const double t4_43 = t4_15*t4_24;
    const double t4_44 = (k_t*k_t);
    const double t4_45 = t4_40*t4_44;
    const double t4_46 = (F*F);
    const double t4_47 = cos_2Omega*t4_46;
    const double t4_48 = P*t4_47;
    const double t4_49 = t4_44*t4_7;
    const double t4_50 = P*sin_1Omega;
    const double t4_51 = sin_2Omega*t4_46;
    const double t4_52 = t4_50*t4_51;
    const double t4_53 = t4_20*t4_50;
    const double t4_54 = t4_15*t4_29;
    const double t4_55 = (D*D*D);
    const double t4_56 = (omega_c*omega_c*omega_c);
    const double t4_57 = t4_55*t4_56;
    const double t4_58 = sin_1Omega*t4_57;
    const double t4_59 = (k_t*k_t*k_t*k_t*k_t*k_t);
    const double t4_60 = (1.0/(k_sum*k_sum*k_sum));
    const double t4_61 = t4_2*t4_39;
    const double t4_62 = (1.0/(k_sum*k_sum));
    const double t4_63 = (k_t*k_t*k_t*k_t*k_t)*t4_62;
    const double t4_64 = (k_t*k_t*k_t*k_t);
    const double t4_65 = (1.0/k_sum);
    const double t4_66 = t4_27*t4_51;
    const double t4_67 = t4_27*t4_47;
    const double t4_68 = t4_19*t4_42;
    const double t4_69 = t4_16*t4_7;
    const double t4_70 = (D*D);
    const double t4_71 = (omega_c*omega_c);
    const double t4_72 = t4_70*t4_71;
    const double t4_73 = P*t4_72;
    const double t4_74 = t4_50*t4_72;
    const double t4_75 = t4_58*t4_7;
    const double t4_76 = F*t4_72;
    const double t4_77 = k_t*t4_76;
    const double t4_78 = t4_21*t4_25;
    const double t4_79 = t4_18*t4_77;
    const double t4_80 = t4_15*t4_77;
    const double t4_81 = t4_19*t4_7;
    const double t4_82 = t4_62*t4_64;
    const double t4_83 = t4_40*t4_82;
    const double t4_84 = t4_3*t4_65;
    const double t4_85 = t4_32*t4_84;
    const double t4_86 = 12.0*t4_85;
    const double t4_87 = sin_1Omega*t4_7;
    const double t4_88 = t4_23*t4_65;
    const double t4_89 = t4_28*t4_44*t4_65;
    const double t4_90 = cos_1Omega*t4_49;
    const double t4_91 = t4_53*t4_89;
    const double t4_92 = t4_65*t4_76;
    const double t4_93 = t4_44*t4_92;
    const double t4_94 = sin_1Omega*t4_1;
    const double t4_95 = 4.0*t4_32;
    const double t4_96 = sin_1Omega*t4_39;
    const double t4_97 = P*t4_51;
    const double t4_98 = t4_39*t4_47*t4_50;
    const double t4_99 = P*t4_95;
    const double cubic_re = cos_1Omega*t4_11 + cos_1Omega*t4_37*t4_73 - sin_1Omega*t4_13 + sin_1Omega*t4_49*t4_67
        + t4_14*t4_16 - t4_15*t4_45*t4_92 - t4_15*t4_88*t4_90 + t4_15*t4_91 + t4_16*t4_42*t4_73 + t4_16*t4_75
        - t4_17*t4_19 + t4_18*t4_29*t4_53 - t4_18*t4_45*t4_88 - t4_18*t4_90*t4_92 - t4_18*t4_91 + t4_19*t4_42*t4_57
        - t4_2*t4_59*t4_60*t4_7 + t4_2*t4_8 + t4_20*t4_52*t4_84 - t4_21*t4_26 - t4_21*t4_67*t4_84 - t4_30*t4_33*t4_89
        + t4_31*t4_33 - t4_34*t4_74 + t4_35*t4_36 + t4_35*t4_57 + t4_36*t4_68 + t4_37*t4_38 + t4_37*t4_58 + t4_38*t4_69
        + t4_40*t4_41 + t4_40*t4_80 + t4_42*t4_43 + t4_42*t4_79 + t4_44*t4_78*t4_88 + t4_45*t4_48 + t4_45*t4_66
        + t4_48*t4_83 - t4_48*t4_86 - t4_49*t4_52 - t4_52*t4_7*t4_82 - t4_53*t4_54 + t4_61*t4_63 - t4_61*t4_64*t4_65
        + t4_66*t4_83 - t4_66*t4_86 + t4_67*t4_82*t4_87 - t4_74*t4_81 + t4_77*t4_78 - t4_78*t4_93 - l*mg*t4_0/J_A;
    const double cubic_im = 4.0*D*F*P*cos_1Omega*k_t*omega_c*t4_0*t4_18*t4_4*t4_5
        + 4.0*D*F*P*cos_1Omega*omega_c*t4_0*t4_15*t4_4*t4_44*t4_5*t4_65
        + 8.0*D*F*P*cos_2Omega*omega_c*sin_1Omega*sin_2Omega*t4_0*t4_4*t4_44*t4_5*t4_65
        + 2.0*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_15*t4_22*t4_4*t4_5
        + 2.0*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_4*t4_44*t4_46*t4_5
        + 2.0*D*cos_1Omega*cos_2Omega*omega_c*t4_0*t4_4*t4_46*t4_5*t4_62*t4_64
        + 2.0*D*cos_1Omega*omega_c*t4_0*t4_22*t4_4*t4_5*t4_9
        + 12.0*D*omega_c*sin_1Omega*sin_2Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 4.0*F*cos_1Omega*cos_2Omega*k_t*sin_2Omega*t4_0*t4_4*t4_5*t4_70*t4_71
        + 4.0*F*cos_1Omega*cos_2Omega*sin_2Omega*t4_0*t4_22*t4_4*t4_44*t4_5*t4_65
        + 2.0*F*sin_1Omega*t4_0*t4_15*t4_22*t4_4*t4_44*t4_5*t4_65
        + 6.0*F*sin_1Omega*t4_0*t4_15*t4_4*t4_44*t4_5*t4_65*t4_70*t4_71
        + 6.0*F*sin_1Omega*t4_0*t4_18*t4_22*t4_4*t4_44*t4_5*t4_65
        + 2.0*F*sin_1Omega*t4_0*t4_18*t4_4*t4_44*t4_5*t4_65*t4_70*t4_71
        + 4.0*P*cos_1Omega*sin_2Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 12.0*P*cos_2Omega*sin_1Omega*t4_0*t4_3*t4_4*t4_46*t4_5*t4_65
        + 2.0*cos_1Omega*cos_2Omega*t4_0*t4_15*t4_4*t4_5*t4_55*t4_56 + 2.0*cos_1Omega*t4_0*t4_4*t4_5*t4_55*t4_56*t4_9
        - cos_1Omega*t4_13 + 2.0*sin_1Omega*t4_0*t4_1*t4_4*t4_5*t4_59*t4_60
        + 6.0*sin_1Omega*t4_0*t4_1*t4_4*t4_5*t4_64*t4_65 - sin_1Omega*t4_11 - t4_14*t4_19 - t4_16*t4_17
        - t4_18*t4_89*t4_99 - t4_19*t4_75 - t4_25*t4_93*t4_95 - t4_26*t4_95 - t4_31*t4_50*t4_6 - t4_34*t4_38
        - t4_34*t4_58 - t4_35*t4_73 - t4_37*t4_74 - t4_38*t4_81 - t4_39*t4_63*t4_94 - t4_41*t4_96 - t4_42*t4_82*t4_97
        - t4_43*t4_87 - t4_44*t4_66*t4_96 - t4_44*t4_98 - t4_54*t4_99 - t4_66*t4_82*t4_96 - 4.0*t4_67*t4_85
        - t4_68*t4_73 - t4_69*t4_74 - t4_79*t4_87 - t4_8*t4_94 - t4_80*t4_96 - t4_82*t4_98 - t4_90*t4_97;

    /* projection denominator 2 chi'(i Omega): 13 intermediate terms */
    const double t5_0 = (tau_c*tau_c);
    const double t5_1 = 6.0*t5_0;
    const double t5_2 = P*t5_1;
    const double t5_3 = D*sin_3Omega;
    const double t5_4 = omega_c*t5_1;
    const double t5_5 = 2.0*F*t5_0;
    const double t5_6 = k_t*t5_5;
    const double t5_7 = cos_3Omega*t5_6;
    const double t5_8 = sin_3Omega*t5_6;
    const double t5_9 = (1.0/k_sum);
    const double t5_10 = (k_t*k_t);
    const double t5_11 = 4.0*omega_c*tau_c;
    const double t5_12 = t5_10*t5_5*t5_9;
    const double denominator_re = 2.0*D*cos_3Omega*tau_c + 2.0*F*cos_2Omega*cos_3Omega*t5_0*t5_10*t5_9
        + 2.0*F*sin_2Omega*sin_3Omega*t5_0*t5_10*t5_9 - cos_2Omega*t5_7 - cos_3Omega*t5_2 - sin_2Omega*t5_8 - t5_3*t5_4;
    const double denominator_im = -D*cos_3Omega*t5_4 - cos_2Omega*sin_3Omega*t5_12 + cos_2Omega*t5_8
        + (cos_3Omega*cos_3Omega)*t5_11 + cos_3Omega*sin_2Omega*t5_12 - sin_2Omega*t5_7 + (sin_3Omega*sin_3Omega)*t5_11
        + sin_3Omega*t5_2 - 2.0*t5_3*tau_c;

    /* moduli |dD/dlambda|^2 and |2 chi'(i Omega)|^2: 0 intermediate terms */
    const double D_lambda_mod2 = (D_lambda_im*D_lambda_im) + (D_lambda_re*D_lambda_re);
    const double denominator_mod2 = (denominator_im*denominator_im) + (denominator_re*denominator_re);

    /* output terms: 2 intermediate terms */
    const double u0 = tau_c/D_lambda_mod2;
    const double u1 = (1.0/denominator_mod2);
    const double r_re_gamma = u0*(-D_lambda_im*D_tau_im - D_lambda_re*D_tau_re);
    const double r_im_gamma = omega_c + u0*(D_lambda_im*D_tau_re - D_lambda_re*D_tau_im);
    const double r_re_delta = u1*(cubic_im*denominator_im + cubic_re*denominator_re);
    const double r_im_delta = u1*(cubic_im*denominator_re - cubic_re*denominator_im);
    if (!(isfinite(r_re_gamma) && isfinite(r_im_gamma) && isfinite(r_re_delta) && isfinite(r_im_delta))) {
        return HB_NONFINITE;
    }
    out->re_gamma = r_re_gamma;
    out->im_gamma = r_im_gamma;
    out->re_delta = r_re_delta;
    out->im_delta = r_im_delta;
    return HB_OK;
}

hb_status delays_1_3_3_hopf_coefficients_direct(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_hopf *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_hopf_coefficients_direct_body(p, omega_c, tau_c, out);
}

/* delays_1_3_3_steady_amplitude without its checks */
static hb_status delays_1_3_3_steady_amplitude_body(
    double Re_gamma,
    double Re_Delta,
    double tau,
    double tau_c,
    double *rho)
{

    if (!(!(fabs(Re_Delta) <= 0.0))) { /* Re Delta = 0: degenerate Hopf point */
        return HB_INVALID_ARGUMENT;
    }

    if (!(-Re_gamma*(tau - tau_c)/Re_Delta >= 0.0)) { /* no periodic solution on this side of tau_c */
        return HB_NO_SOLUTION;
    }

    /* output terms: 0 intermediate terms */
    const double r_rho = 2.0*sqrt(-Re_gamma*(tau - tau_c)/Re_Delta);
    if (!(isfinite(r_rho))) {
        return HB_NONFINITE;
    }
    *rho = r_rho;
    return HB_OK;
}

hb_status delays_1_3_3_steady_amplitude(
    double Re_gamma,
    double Re_Delta,
    double tau,
    double tau_c,
    double *rho)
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
    if (!(isfinite(tau) && tau > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    return delays_1_3_3_steady_amplitude_body(Re_gamma, Re_Delta, tau, tau_c, rho);
}

/* delays_1_3_3_delta_split without its checks */
static hb_status delays_1_3_3_delta_split_body(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_delta_parts *out)
{
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;

    /* k_sum = k_f + k_t: 0 intermediate terms */
    const double k_sum = k_f + k_t;

    /* cos Omega, sin Omega, Omega = omega_c*tau_c: 1 intermediate terms */
    const double t1_0 = omega_c*tau_c;
    const double cos_1Omega = cos(t1_0);
    const double sin_1Omega = sin(t1_0);

    /* harmonics cos(k Omega), sin(k Omega): parts of (cos Omega + i sin Omega)^k: 2 intermediate terms */
    const double t2_0 = (cos_1Omega*cos_1Omega);
    const double t2_1 = (sin_1Omega*sin_1Omega);
    const double cos_2Omega = t2_0 - t2_1;
    const double sin_2Omega = 2.0*cos_1Omega*sin_1Omega;
    const double cos_3Omega = (cos_1Omega*cos_1Omega*cos_1Omega) - 3.0*cos_1Omega*t2_1;
    const double sin_3Omega = -(sin_1Omega*sin_1Omega*sin_1Omega) + 3.0*sin_1Omega*t2_0;

    /* coefficient of R'(T_1) in the secular terms (31): 6 intermediate terms */
    const double t3_0 = (tau_c*tau_c);
    const double t3_1 = 3.0*t3_0;
    const double t3_2 = F*t3_0;
    const double t3_3 = D*omega_c*t3_1;
    const double t3_4 = (1.0/k_sum);
    const double t3_5 = (k_t*k_t);
    const double rdot_re = D*cos_3Omega*tau_c + F*cos_1Omega*t3_0*t3_4*t3_5 - P*cos_3Omega*t3_1 - cos_1Omega*k_t*t3_2
        - sin_3Omega*t3_3;
    const double rdot_im = -D*sin_3Omega*tau_c + F*k_t*sin_1Omega*t3_0 + 3.0*P*sin_3Omega*t3_0 - cos_3Omega*t3_3
        + 2.0*omega_c*tau_c - sin_1Omega*t3_2*t3_4*t3_5;

    /* R^2 conj(R) coefficient: sin phi part, alpha^2 times the tanh part: 10 intermediate terms */
    const double t4_0 = (tau_c*tau_c);
    const double t4_1 = D*omega_c;
    const double t4_2 = -P*sin_2Omega + cos_2Omega*t4_1;
    const double t4_3 = -t4_2;
    const double t4_4 = F*k_t*(k_sum - k_t)/k_sum + P*cos_2Omega + sin_2Omega*t4_1;
    const double t4_5 = 2.0*t4_2*t4_4;
    const double t4_6 = -(t4_2*t4_2) + (t4_4*t4_4);
    const double t4_7 = cos_1Omega*t4_5 - sin_1Omega*t4_6;
    const double t4_8 = cos_1Omega*t4_6 + sin_1Omega*t4_5;
    const double t4_9 = (J_A*J_A)*t4_0;
    const double cubic_g_re = (1.0/2.0)*l*mg*t4_0/J_A;
    const double cubic_g_im = 0.0;
    const double cubic_s_re = -t4_9*(-t4_3*t4_7 + t4_4*t4_8);
    const double cubic_s_im = -t4_9*(t4_3*t4_8 + t4_4*t4_7);

    /* denominator |R' coefficient|^2: 0 intermediate terms */
    const double rdot_mod2 = (rdot_im*rdot_im) + (rdot_re*rdot_re);

    /* output terms: 1 intermediate terms */
    const double u0 = (1.0/rdot_mod2);
    const double r_re_delta_g = u0*(-cubic_g_im*rdot_im - cubic_g_re*rdot_re);
    const double r_im_delta_g = u0*(-cubic_g_im*rdot_re + cubic_g_re*rdot_im);
    const double r_re_delta_s = u0*(-cubic_s_im*rdot_im - cubic_s_re*rdot_re);
    const double r_im_delta_s = u0*(-cubic_s_im*rdot_re + cubic_s_re*rdot_im);
    if (!(isfinite(r_re_delta_g) && isfinite(r_im_delta_g) && isfinite(r_re_delta_s) && isfinite(r_im_delta_s))) {
        return HB_NONFINITE;
    }
    out->re_delta_g = r_re_delta_g;
    out->im_delta_g = r_im_delta_g;
    out->re_delta_s = r_re_delta_s;
    out->im_delta_s = r_im_delta_s;
    return HB_OK;
}

hb_status delays_1_3_3_delta_split(
    const delays_1_3_3_params *p,
    double omega_c,
    double tau_c,
    delays_1_3_3_delta_parts *out)
{
    hb_status status;
    if (p == NULL || out == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(omega_c) && omega_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau_c) && tau_c > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_delta_split_body(p, omega_c, tau_c, out);
}

/* delays_1_3_3_alpha_bautin without its checks */
static hb_status delays_1_3_3_alpha_bautin_body(
    double Re_Delta_geometric,
    double Re_Delta_saturation,
    double *alpha_B)
{

    if (!(Re_Delta_geometric*Re_Delta_saturation < 0.0)) { /* A B >= 0: Re Delta has one sign for every alpha */
        return HB_NO_SOLUTION;
    }

    /* output terms: 0 intermediate terms */
    const double r_alpha_B = sqrt(-Re_Delta_saturation/Re_Delta_geometric);
    if (!(isfinite(r_alpha_B))) {
        return HB_NONFINITE;
    }
    *alpha_B = r_alpha_B;
    return HB_OK;
}

hb_status delays_1_3_3_alpha_bautin(
    double Re_Delta_geometric,
    double Re_Delta_saturation,
    double *alpha_B)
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
    return delays_1_3_3_alpha_bautin_body(Re_Delta_geometric, Re_Delta_saturation, alpha_B);
}

/* delays_1_3_3_control_torque without its checks */
static hb_status delays_1_3_3_control_torque_body(
    const delays_1_3_3_params *p,
    double M_f_1,
    double phi_3,
    double dphi_3,
    double *Q)
{
    const double J_A = p->J_A;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* output terms: 0 intermediate terms */
    const double r_Q = alpha*tanh(J_A*(D*dphi_3 + F*M_f_1 + P*phi_3)/alpha);
    if (!(isfinite(r_Q))) {
        return HB_NONFINITE;
    }
    *Q = r_Q;
    return HB_OK;
}

hb_status delays_1_3_3_control_torque(
    const delays_1_3_3_params *p,
    double M_f_1,
    double phi_3,
    double dphi_3,
    double *Q)
{
    hb_status status;
    if (p == NULL || Q == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(M_f_1)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(phi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_control_torque_body(p, M_f_1, phi_3, dphi_3, Q);
}

/* delays_1_3_3_foot_moment without its checks */
static hb_status delays_1_3_3_foot_moment_body(
    const delays_1_3_3_params *p,
    double varphi,
    double *M_f)
{
    const double k_t = p->k_t;
    const double k_f = p->k_f;

    /* output terms: 0 intermediate terms */
    const double r_M_f = k_f*k_t*varphi/(k_f + k_t);
    if (!(isfinite(r_M_f))) {
        return HB_NONFINITE;
    }
    *M_f = r_M_f;
    return HB_OK;
}

hb_status delays_1_3_3_foot_moment(const delays_1_3_3_params *p, double varphi, double *M_f)
{
    hb_status status;
    if (p == NULL || M_f == NULL) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(varphi)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_foot_moment_body(p, varphi, M_f);
}

/* delays_1_3_3_plant_acceleration without its checks */
static hb_status delays_1_3_3_plant_acceleration_body(
    const delays_1_3_3_params *p,
    double varphi,
    double Q,
    double *phi_ddot)
{
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;

    /* output terms: 1 intermediate terms */
    const double u0 = sin(varphi);
    const double r_phi_ddot = (-Q*k_f - Q*k_t - k_f*k_t*varphi + k_f*l*mg*u0 + k_t*l*mg*u0)/(J_A*(k_f + k_t));
    if (!(isfinite(r_phi_ddot))) {
        return HB_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return HB_OK;
}

hb_status delays_1_3_3_plant_acceleration(
    const delays_1_3_3_params *p,
    double varphi,
    double Q,
    double *phi_ddot)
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
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_plant_acceleration_body(p, varphi, Q, phi_ddot);
}

/* delays_1_3_3_rhs without its checks */
static hb_status delays_1_3_3_rhs_body(
    const delays_1_3_3_params *p,
    double phi_0,
    double phi_1,
    double phi_3,
    double dphi_3,
    double *phi_ddot)
{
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
    const double u2 = sin(phi_0);
    const double u3 = alpha*tanh(J_A*(D*dphi_3 + F*phi_1*u0*u1 + P*phi_3)/alpha);
    const double r_phi_ddot = u0*(k_f*l*mg*u2 - k_f*u3 + k_t*l*mg*u2 - k_t*u3 - phi_0*u1)/J_A;
    if (!(isfinite(r_phi_ddot))) {
        return HB_NONFINITE;
    }
    *phi_ddot = r_phi_ddot;
    return HB_OK;
}

hb_status delays_1_3_3_rhs(
    const delays_1_3_3_params *p,
    double phi_0,
    double phi_1,
    double phi_3,
    double dphi_3,
    double *phi_ddot)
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
    if (!isfinite(phi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_rhs_body(p, phi_0, phi_1, phi_3, dphi_3, phi_ddot);
}

/* delays_1_3_3_rhs_jacobian without its checks */
static hb_status delays_1_3_3_rhs_jacobian_body(
    const delays_1_3_3_params *p,
    double phi_0,
    double phi_1,
    double phi_3,
    double dphi_3,
    delays_1_3_3_rhs_derivatives *out)
{
    const double k_t = p->k_t;
    const double mg = p->mg;
    const double l = p->l;
    const double J_A = p->J_A;
    const double k_f = p->k_f;
    const double F = p->F;
    const double P = p->P;
    const double D = p->D;
    const double alpha = p->alpha;

    /* output terms: 12 intermediate terms */
    const double u0 = k_f*k_t;
    const double u1 = sin(phi_0);
    const double u2 = (1.0/(k_f + k_t));
    const double u3 = F*u2;
    const double u4 = tanh(J_A*(D*dphi_3 + P*phi_3 + phi_1*u0*u3)/alpha);
    const double u5 = alpha*u4;
    const double u6 = u2/J_A;
    const double u7 = l*mg*cos(phi_0);
    const double u8 = J_A*(1.0 - (u4*u4));
    const double u9 = u3*u8;
    const double u10 = P*u8;
    const double u11 = D*u8;
    const double r_phi_ddot = u6*(k_f*l*mg*u1 - k_f*u5 + k_t*l*mg*u1 - k_t*u5 - phi_0*u0);
    const double r_d_phi_0 = u6*(k_f*u7 + k_t*u7 - u0);
    const double r_d_phi_1 = u6*(-(k_f*k_f)*k_t*u9 - k_f*(k_t*k_t)*u9);
    const double r_d_phi_3 = u6*(-k_f*u10 - k_t*u10);
    const double r_d_dphi_3 = u6*(-k_f*u11 - k_t*u11);
    if (!(isfinite(r_phi_ddot) && isfinite(r_d_phi_0) && isfinite(r_d_phi_1) && isfinite(r_d_phi_3)
          && isfinite(r_d_dphi_3))) {
        return HB_NONFINITE;
    }
    out->phi_ddot = r_phi_ddot;
    out->d_phi_0 = r_d_phi_0;
    out->d_phi_1 = r_d_phi_1;
    out->d_phi_3 = r_d_phi_3;
    out->d_dphi_3 = r_d_dphi_3;
    return HB_OK;
}

hb_status delays_1_3_3_rhs_jacobian(
    const delays_1_3_3_params *p,
    double phi_0,
    double phi_1,
    double phi_3,
    double dphi_3,
    delays_1_3_3_rhs_derivatives *out)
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
    if (!isfinite(phi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(dphi_3)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_rhs_jacobian_body(p, phi_0, phi_1, phi_3, dphi_3, out);
}

/* delays_1_3_3_scaled_rhs without its checks */
static hb_status delays_1_3_3_scaled_rhs_body(
    const delays_1_3_3_params *p,
    double x_0,
    double x_1,
    double x_3,
    double v_3,
    double tau,
    double *x_ddot)
{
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
        return HB_NONFINITE;
    }
    *x_ddot = r_x_ddot;
    return HB_OK;
}

hb_status delays_1_3_3_scaled_rhs(
    const delays_1_3_3_params *p,
    double x_0,
    double x_1,
    double x_3,
    double v_3,
    double tau,
    double *x_ddot)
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
    if (!isfinite(x_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(v_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_scaled_rhs_body(p, x_0, x_1, x_3, v_3, tau, x_ddot);
}

/* delays_1_3_3_scaled_rhs_jacobian without its checks */
static hb_status delays_1_3_3_scaled_rhs_jacobian_body(
    const delays_1_3_3_params *p,
    double x_0,
    double x_1,
    double x_3,
    double v_3,
    double tau,
    delays_1_3_3_scaled_rhs_derivatives *out)
{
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
    const double u5 = P*u3*x_3;
    const double u6 = D*u3*v_3 + tau*u4 + tau*u5;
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
    const double r_d_x_3 = -u16*(u19*u23 + u22*u23);
    const double r_d_v_3 = -u16*(u19*u24 + u22*u24);
    const double r_d_tau = -2.0*tau*u13*u14*u7 - u16*(u19*u25 + u22*u25);
    if (!(isfinite(r_x_ddot) && isfinite(r_d_x_0) && isfinite(r_d_x_1) && isfinite(r_d_x_3) && isfinite(r_d_v_3)
          && isfinite(r_d_tau))) {
        return HB_NONFINITE;
    }
    out->x_ddot = r_x_ddot;
    out->d_x_0 = r_d_x_0;
    out->d_x_1 = r_d_x_1;
    out->d_x_3 = r_d_x_3;
    out->d_v_3 = r_d_v_3;
    out->d_tau = r_d_tau;
    return HB_OK;
}

hb_status delays_1_3_3_scaled_rhs_jacobian(
    const delays_1_3_3_params *p,
    double x_0,
    double x_1,
    double x_3,
    double v_3,
    double tau,
    delays_1_3_3_scaled_rhs_derivatives *out)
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
    if (!isfinite(x_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!isfinite(v_3)) {
        return HB_INVALID_ARGUMENT;
    }
    if (!(isfinite(tau) && tau > 0.0)) {
        return HB_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != HB_OK) {
        return status;
    }
    return delays_1_3_3_scaled_rhs_jacobian_body(p, x_0, x_1, x_3, v_3, tau, out);
}

/* ---- the model as the runtime sees it: its closed forms behind const void *, the
 * parameters checked once by bound() ---- */

static hb_status model_frequency_coefficients(const void *p, double *c)
{
    return delays_1_3_3_frequency_coefficients_body((const delays_1_3_3_params *)p, c);
}

static hb_status model_elimination_coefficients(const void *p, double omega, double *e)
{
    return delays_1_3_3_elimination_coefficients_body((const delays_1_3_3_params *)p, omega, e);
}

static hb_status model_delay_coefficients(const void *p, double omega, double *a)
{
    return delays_1_3_3_delay_coefficients_body((const delays_1_3_3_params *)p, omega, a);
}

static hb_status model_axis_polynomials(const void *p, double omega, double x, double *parts)
{
    return delays_1_3_3_axis_polynomials_body((const delays_1_3_3_params *)p, omega, x, parts);
}

static hb_status model_on_axis(const void *p, double omega, double tau, hb_on_axis *out)
{
    return delays_1_3_3_characteristic_on_axis_body((const delays_1_3_3_params *)p, omega,
        tau, out);
}

static hb_status model_root_sensitivity(const void *p, double tau, double lambda_re,
                                        double lambda_im, double *re, double *im)
{
    return delays_1_3_3_root_sensitivity_body((const delays_1_3_3_params *)p, tau, lambda_re,
        lambda_im, re, im);
}

static hb_status model_zero_delay(const void *p, double *c2, double *c1, double *c0)
{
    delays_1_3_3_quadratic q;
    const hb_status status =
        delays_1_3_3_zero_delay_polynomial_body((const delays_1_3_3_params *)p, &q);
    if (status == HB_OK) {
        *c2 = q.c_2;
        *c1 = q.c_1;
        *c0 = q.c_0;
    }
    return status;
}

void delays_1_3_3_model(const delays_1_3_3_params *p, hb_model *m)
{
    m->params = p;
    m->frequency_degree = DELAYS_1_3_3_FREQUENCY_DEGREE;
    m->elimination_degree = DELAYS_1_3_3_ELIMINATION_DEGREE;
    m->delay_degree = DELAYS_1_3_3_DELAY_DEGREE;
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
static hb_status bound(const delays_1_3_3_params *p, int outputs_valid, hb_model *m)
{
    const hb_status status = outputs_valid ? delays_1_3_3_check_parameters(p)
                                           : HB_INVALID_ARGUMENT;
    if (status == HB_OK) {
        delays_1_3_3_model(p, m);
    }
    return status;
}

hb_status delays_1_3_3_frequency_roots(const delays_1_3_3_params *p,
    double omega[DELAYS_1_3_3_MAX_FREQUENCIES], int *count)
{
    hb_model m;
    const hb_status status = bound(p, omega != NULL && count != NULL, &m);
    return status != HB_OK ? status
        : hb_frequency_roots(&m, omega, DELAYS_1_3_3_MAX_FREQUENCIES, count);
}

hb_status delays_1_3_3_unstable_roots_at_zero_delay(const delays_1_3_3_params *p, int *count)
{
    hb_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hb_unstable_roots_at_zero_delay(&m, count);
}

hb_status delays_1_3_3_crossings(const delays_1_3_3_params *p, double tau_max,
    hb_crossing *out, int capacity, int *count)
{
    hb_model m;
    const hb_status status = bound(p, count != NULL && capacity >= 0
                                   && (out != NULL || capacity == 0), &m);
    return status != HB_OK ? status : hb_crossings(&m, tau_max, out, capacity, count);
}

hb_status delays_1_3_3_critical_delay(const delays_1_3_3_params *p, double tau_max,
    hb_crossing *critical)
{
    hb_model m;
    const hb_status status = bound(p, critical != NULL, &m);
    return status != HB_OK ? status : hb_critical_delay(&m, tau_max, critical);
}

hb_status delays_1_3_3_unstable_root_count(const delays_1_3_3_params *p, double tau, int *count)
{
    hb_model m;
    const hb_status status = bound(p, count != NULL, &m);
    return status != HB_OK ? status : hb_unstable_root_count(&m, tau, count);
}

hb_status delays_1_3_3_hopf_point(const delays_1_3_3_params *p, double tau_max,
    delays_1_3_3_hopf_result *out)
{
    hb_crossing x;
    hb_model m;
    delays_1_3_3_hopf h;
    int n0 = 0;
    hb_status status = bound(p, out != NULL, &m);
    if (status == HB_OK) {
        status = hb_first_instability(&m, tau_max, &x, &n0);
    }
    if (status == HB_OK) { /* omega > 0 and tau > 0, finite: the runtime's contract */
        status = delays_1_3_3_hopf_coefficients_body(p, x.omega, x.tau, &h);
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
    if (h.re_delta < 0.0) {
        out->supercritical = 1;
    }
    out->branch = x.branch;
    out->unstable_roots_at_zero_delay = n0;
    return HB_OK;
}

hb_status delays_1_3_3_unstable_root_count_batch(const delays_1_3_3_params *p, const double *tau,
    int n, int *count, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || tau == NULL || count == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = delays_1_3_3_unstable_root_count(&p[i], tau[i], &count[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_INVALID_PARAMETER : HB_OK;
}

hb_status delays_1_3_3_hopf_point_batch(const delays_1_3_3_params *p, int n, double tau_max,
    delays_1_3_3_hopf_result *out, hb_status *status)
{
    int i;
    int failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || out == NULL || status == NULL))) {
        return HB_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = delays_1_3_3_hopf_point(&p[i], tau_max, &out[i]);
        if (status[i] != HB_OK) {
            failed = 1;
        }
    }
    return (failed != 0) ? HB_NO_CROSSING : HB_OK;
}
