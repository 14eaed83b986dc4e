/* Fuzz driver for the generated C library (tests/codegen/test_c_build.py).
 *
 * Usage: fuzz_driver N SEED.  Draws N input sets mixing plausible values with NaN, +-Inf,
 * zeros, negative, tiny and huge numbers, calls every function of balance.h and checks the
 * contract: invalid parameters -> a non-OK status; OK -> every output finite; plausible
 * parameters and arguments -> OK for the closed forms.  Prints a summary; exit 1 on a breach.
 */
#include "balance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static unsigned long long state = 88172645463325252ULL;

static double uniform(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return (double)(state >> 11) * (1.0 / 9007199254740992.0);
}

static double special(void)
{
    static const double values[] = {0.0, -0.0, -1.0, 1.0, 1e-308, 5e-324, 1e308, -1e308,
                                    1e200, -1e200, 1e20, 3.0};
    const int n = (int)(sizeof values / sizeof values[0]) + 3;
    const int i = (int)(uniform() * n);
    if (i == n - 3) {
        return NAN;
    }
    if (i == n - 2) {
        return INFINITY;
    }
    if (i == n - 1) {
        return -INFINITY;
    }
    return values[i];
}

/* a plausible value in [lo, hi] with probability 0.8, else a special one; *plain tracks it */
static double draw(double lo, double hi, int *plain)
{
    if (uniform() < 0.8) {
        return lo + (hi - lo) * uniform();
    }
    *plain = 0;
    return special();
}

static long breaches = 0;

static void breach(const char *what, long i, int status)
{
    if (breaches < 20) {
        fprintf(stderr, "breach at %ld: %s (status %d)\n", i, what, status);
    }
    ++breaches;
}

#define ALL_FINITE(arr, n) all_finite((arr), (n))
static int all_finite(const double *v, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* status OK -> finite outputs; invalid parameters -> not OK; plausible -> OK */
static void check(const char *name, long i, balance_status st, const double *out, int n,
                  int params_ok, int plain)
{
    if (st == BALANCE_OK && !ALL_FINITE(out, n)) {
        breach(name, i, st);
    }
    if (!params_ok && st == BALANCE_OK) {
        breach(name, i, st);
    }
    if (plain && st != BALANCE_OK) {
        breach(name, i, st);
    }
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 100000;
    long i, ok = 0, calls = 0;
    if (argc > 2) {
        state ^= (unsigned long long)atoll(argv[2]) * 0x9E3779B97F4A7C15ULL;
    }
    for (i = 0; i < n; ++i) {
        int pp = 1, pa = 1, params_ok;
        balance_params p;
        balance_status st;
        double tau, omega, lre, lim, x0, x1, x2, v2, tau_max, o[16];
        balance_derived d;
        balance_characteristic ch;
        balance_octic oc;
        balance_cubic cu;
        balance_hopf h;
        balance_hopf_result hr;
        balance_crossing cr[8];
        int count;

        p.k_t = draw(300.0, 650.0, &pp);
        p.mg = draw(400.0, 900.0, &pp);
        p.l = draw(0.8, 1.2, &pp);
        p.J_A = draw(40.0, 90.0, &pp);
        p.k_f = draw(100.0, 6000.0, &pp);
        p.F = draw(0.002, 0.02, &pp);
        p.P = draw(5.0, 25.0, &pp);
        p.D = draw(1.0, 6.0, &pp);
        p.alpha = draw(5.0, 50.0, &pp);
        tau = draw(0.05, 0.5, &pa);
        omega = draw(0.5, 10.0, &pa);
        lre = draw(-2.0, 2.0, &pa);
        lim = draw(-10.0, 10.0, &pa);
        x0 = draw(-0.3, 0.3, &pa);
        x1 = draw(-0.3, 0.3, &pa);
        x2 = draw(-0.3, 0.3, &pa);
        v2 = draw(-2.0, 2.0, &pa);
        params_ok = balance_check_parameters(&p) == BALANCE_OK;
        if (pp && !params_ok) {
            breach("plausible parameters rejected", i, 0);
        }
        if (params_ok) {
            ++ok;
        }
        pa = pa && pp;

        st = balance_derived_parameters(&p, &d);
        o[0] = d.a; o[1] = d.b; o[2] = d.r_0; o[3] = d.F_r;
        check("derived", i, st, o, 4, params_ok, pp);
        st = balance_characteristic_function(&p, tau, lre, lim, &ch);
        o[0] = ch.value_re; o[1] = ch.value_im; o[2] = ch.d_lambda_re; o[3] = ch.d_lambda_im;
        o[4] = ch.d_tau_re; o[5] = ch.d_tau_im;
        check("characteristic", i, st, o, 6, params_ok, pa);
        {
            balance_on_axis ax;
            balance_quadratic qd;
            st = balance_characteristic_on_axis(&p, omega, tau, &ax);
            o[0] = ax.value_re; o[1] = ax.value_im; o[2] = ax.d_omega_re; o[3] = ax.d_omega_im;
            o[4] = ax.d_tau_re; o[5] = ax.d_tau_im;
            check("on_axis", i, st, o, 6, params_ok, pa);
            st = balance_zero_delay_polynomial(&p, &qd);
            o[0] = qd.c_1; o[1] = qd.c_0;
            check("zero_delay", i, st, o, 2, params_ok, pp);
            calls += 2;
        }
        st = balance_static_boundary(&p, &o[0]);
        check("static_boundary", i, st, o, 1, params_ok, pp);
        st = balance_d_subdivision(&p, omega, tau, &o[0], &o[1]);
        check("d_subdivision", i, st, o, 2, params_ok, pa);
        st = balance_octic_coefficients(&p, &oc);
        o[0] = oc.alpha_1; o[1] = oc.alpha_2; o[2] = oc.alpha_3; o[3] = oc.alpha_4;
        check("octic", i, st, o, 4, params_ok, pp);
        st = balance_harmonic_terms(&p, omega, &o[0], &o[1]);
        check("harmonic", i, st, o, 2, params_ok, 0);
        st = balance_crossing_direction(&p, omega, tau, &o[0], &o[1]);
        check("crossing_direction", i, st, o, 2, params_ok, pa);
        st = balance_cubic_coefficients(&p, tau, &cu);
        o[0] = cu.rho_g; o[1] = cu.p_300; o[2] = cu.p_210; o[3] = cu.p_201; o[4] = cu.p_120;
        o[5] = cu.p_111; o[6] = cu.p_102; o[7] = cu.p_030; o[8] = cu.p_021; o[9] = cu.p_012;
        o[10] = cu.p_003;
        check("cubic", i, st, o, 11, params_ok, pa);
        st = balance_hopf_coefficients(&p, omega, tau, &h);
        o[0] = h.re_gamma; o[1] = h.im_gamma; o[2] = h.re_delta; o[3] = h.im_delta;
        check("hopf", i, st, o, 4, params_ok, pa);
        st = balance_steady_amplitude(lre, lim, tau, omega, &o[0]);
        check("amplitude", i, st, o, 1, 1, 0);
        st = balance_control_torque(&p, x0, v2, x1, &o[0]);
        check("torque", i, st, o, 1, params_ok, pa);
        st = balance_rhs(&p, x0, x1, x2, v2, &o[0]);
        check("rhs", i, st, o, 1, params_ok, pa);
        st = balance_scaled_rhs(&p, x0, x1, x2, v2, tau, &o[0]);
        check("scaled_rhs", i, st, o, 1, params_ok, pa);
        calls += 13;

        st = balance_frequency_roots(&p, o, &count);
        check("frequency_roots", i, st, o, st == BALANCE_OK ? count : 0, params_ok, pp);
        if (st == BALANCE_OK && (count < 0 || count > 4)) {
            breach("frequency_roots count", i, st);
        }
        if (i % 4 == 0) {
            int plain_t = 1;
            tau_max = draw(0.2, 2.0, &plain_t);
            if (fabs(tau_max) > 1e3) {
                tau_max = 5.0; /* huge tau_max: BALANCE_LIMIT_REACHED, tested once, slowly */
            }
            st = balance_crossings(&p, tau_max, cr, 8, &count);
            if (st == BALANCE_OK) {
                int k;
                for (k = 0; k < count; ++k) {
                    o[0] = cr[k].tau; o[1] = cr[k].omega; o[2] = cr[k].re_dlambda_dtau;
                    check("crossings", i, st, o, 3, params_ok, 0);
                }
            }
            if (st == BALANCE_OK && !params_ok) {
                breach("crossings accepted invalid parameters", i, st);
            }
            st = balance_hopf_point(&p, tau_max, &hr);
            o[0] = hr.tau_c; o[1] = hr.omega_c; o[2] = hr.re_gamma; o[3] = hr.im_gamma;
            o[4] = hr.re_delta; o[5] = hr.im_delta;
            check("hopf_point", i, st, o, 6, params_ok, 0);
            if (st == BALANCE_OK && !(hr.tau_c > 0.0 && hr.tau_c <= tau_max * (1 + 1e-9))) {
                breach("tau_c outside (0, tau_max]", i, st);
            }
            calls += 2;
        }
        /* NULL pointers are rejected */
        if (balance_derived_parameters(NULL, &d) != BALANCE_INVALID_ARGUMENT ||
            balance_hopf_point(&p, 1.0, NULL) != BALANCE_INVALID_ARGUMENT) {
            breach("NULL accepted", i, 0);
        }
    }
    {
        /* the paper's point M (Table 2, k_f = 500 Nm) */
        const balance_params m = {471.0, 600.0, 1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0};
        balance_hopf_result hr;
        if (balance_hopf_point(&m, 1.0, &hr) != BALANCE_OK || fabs(hr.tau_c - 0.1127864) > 1e-7 ||
            fabs(hr.omega_c - 3.09107) > 1e-5 || fabs(hr.re_gamma - 2.31546) > 1e-5 ||
            fabs(hr.re_delta + 360.365) > 1e-3 || !hr.supercritical) {
            breach("point M", -1, 0);
        }
        printf("point M tau_c %.10f omega_c %.8f Re gamma %.6f Re Delta %.4f\n", hr.tau_c,
               hr.omega_c, hr.re_gamma, hr.re_delta);
    }
    printf("inputs %ld valid-parameter sets %ld calls %ld breaches %ld\n", n, ok, calls,
           breaches);
    return breaches == 0 ? 0 : 1;
}
