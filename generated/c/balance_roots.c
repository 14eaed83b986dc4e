/* generated from templates/c/balance_roots.c.jinja — do not edit */
/**
 * @file balance_roots.c
 * @brief Crossings of the imaginary axis and the first loss of stability.
 *
 * Numerics only: the mathematics comes from the generated closed forms in balance.c
 * ((8) with its derivatives, (15)-(17), (19), (33)).  No heap, no global state, no I/O.
 */
#include "balance.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#define BALANCE_TWO_PI 6.28318530717958647692528676655900577

/* c[0] x^n + c[1] x^(n-1) + ... + c[n] by Horner's rule */
static double poly_eval(const double *c, int n, double x)
{
    double v = c[0];
    int i;
    for (i = 1; i <= n; ++i) {
        v = v * x + c[i];
    }
    return v;
}

/* c(x) and c'(x) together (Horner's rule for the value and the derivative) */
static double poly_eval_d(const double *c, int n, double x, double *dv)
{
    double v = c[0], d = 0.0;
    int i;
    for (i = 1; i <= n; ++i) {
        d = d * x + v;
        v = v * x + c[i];
    }
    *dv = d;
    return v;
}

/* The root of c in (lo, hi), where c(lo) = flo and c(hi) have opposite signs:
 * Newton steps kept inside the bracket, bisection otherwise. */
static double bracketed_root(const double *c, int n, double lo, double hi, double flo,
                             double fhi)
{
    /* start from the secant through the bracket ends (no worse than bisection) */
    double x = lo - flo * (hi - lo) / (fhi - flo);
    int it;
    if (!(x > lo && x < hi)) {
        x = 0.5 * (lo + hi);
    }
    for (it = 0; it < 300; ++it) {
        double dfx, xn;
        const double fx = poly_eval_d(c, n, x, &dfx);
        if (fx == 0.0) {
            return x;
        }
        if ((fx < 0.0) == (flo < 0.0)) {
            lo = x;
            flo = fx;
        } else {
            hi = x;
        }
        xn = (dfx != 0.0) ? x - fx / dfx : lo;
        if (!(xn > lo && xn < hi)) {
            xn = 0.5 * (lo + hi);
        }
        /* a Newton step below 1e-8 relative leaves an error of order its square */
        if (fabs(xn - x) <= 1e-8 * fabs(xn) || hi - lo <= 2.0 * DBL_EPSILON * hi) {
            return (dfx != 0.0 && xn > lo && xn < hi) ? xn - poly_eval(c, n, xn) / dfx : xn;
        }
        x = xn;
    }
    return x;
}

/* Real roots of the degree-n (1 <= n <= 4) polynomial c in the open interval (lo, hi),
 * ascending.  The real roots of the derivative (recursively) split (lo, hi) into pieces on
 * which c is monotone; a piece holds a root iff c changes sign over it.  Degrees 1 and 2
 * are solved directly (the quadratic by the cancellation-free formula). */
static int poly_roots_in(const double *c, int n, double lo, double hi, double *roots)
{
    double d[4];
    double pts[6];
    int i, ncrit, count = 0;
    if (n == 1) {
        const double r = -c[1] / c[0];
        if (r > lo && r < hi) {
            roots[0] = r;
            return 1;
        }
        return 0;
    }
    if (n == 2) {
        /* the stable quadratic formula: q = -(b + sign(b) sqrt(b^2 - 4ac))/2, roots q/a, c/q */
        const double disc = c[1] * c[1] - 4.0 * c[0] * c[2];
        double q, r1, r2, t;
        if (!(disc >= 0.0)) {
            return 0;
        }
        q = -0.5 * (c[1] + copysign(sqrt(disc), c[1]));
        if (q == 0.0) {
            r1 = r2 = 0.0;
        } else {
            r1 = q / c[0];
            r2 = c[2] / q;
        }
        if (r1 > r2) {
            t = r1;
            r1 = r2;
            r2 = t;
        }
        if (r1 > lo && r1 < hi) {
            roots[count++] = r1;
        }
        if (r2 > lo && r2 < hi && (count == 0 || r2 > roots[0])) {
            roots[count++] = r2;
        }
        return count;
    }
    for (i = 0; i < n; ++i) {
        d[i] = (double)(n - i) * c[i];
    }
    pts[0] = lo;
    ncrit = poly_roots_in(d, n - 1, lo, hi, pts + 1);
    pts[ncrit + 1] = hi;
    for (i = 0; i <= ncrit; ++i) {
        const double u = pts[i];
        const double v = pts[i + 1];
        const double fu = poly_eval(c, n, u);
        const double fv = poly_eval(c, n, v);
        if (fu == 0.0) {
            if (i > 0) {
                roots[count++] = u; /* exactly at a critical point: a multiple root */
            }
            continue;
        }
        if (fv == 0.0) {
            continue; /* the next piece (or hi, excluded) has it */
        }
        if ((fu < 0.0) != (fv < 0.0)) {
            roots[count++] = bracketed_root(c, n, u, v, fu, fv);
        }
    }
    return count;
}

balance_status balance_frequency_roots(const balance_params *p, double omega[4], int *count)
{
    balance_octic al;
    balance_status status;
    double bound, c[5], u[4];
    int i, n, m = 0;
    if (p == NULL || omega == NULL || count == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_octic_coefficients(p, &al);
    if (status != BALANCE_OK) {
        return status;
    }
    /* Fujiwara's bound on the moduli of the roots s of s^4 + alpha_1 s^3 + ... + alpha_4 */
    bound = fmax(fabs(al.alpha_1), sqrt(fabs(al.alpha_2)));
    bound = fmax(bound, cbrt(fabs(al.alpha_3)));
    bound = 2.0 * fmax(bound, sqrt(sqrt(0.5 * fabs(al.alpha_4))));
    if (!isfinite(bound)) {
        return BALANCE_NONFINITE;
    }
    if (!(bound > 0.0)) {
        *count = 0;
        return BALANCE_OK;
    }
    /* the same quartic in u = s / bound: every root has |u| <= 1, no overflow */
    c[0] = 1.0;
    c[1] = al.alpha_1 / bound;
    c[2] = (al.alpha_2 / bound) / bound;
    c[3] = ((al.alpha_3 / bound) / bound) / bound;
    c[4] = (((al.alpha_4 / bound) / bound) / bound) / bound;
    n = poly_roots_in(c, 4, 0.0, 1.0625, u); /* |u| <= 1; the margin guards rounding */
    for (i = 0; i < n; ++i) {
        const double w = sqrt(u[i] * bound);
        if (w > 0.0 && isfinite(w) && (m == 0 || w > omega[m - 1])) {
            omega[m++] = w;
        }
    }
    *count = m;
    return BALANCE_OK;
}

balance_status balance_unstable_roots_at_zero_delay(const balance_params *p, int *count)
{
    balance_quadratic q;
    balance_status status;
    if (p == NULL || count == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_zero_delay_polynomial(p, &q);
    if (status != BALANCE_OK) {
        return status;
    }
    /* roots of lambda^2 + c_1 lambda + c_0 with Re > 0: their product is c_0, their sum -c_1 */
    if (q.c_0 < 0.0) {
        *count = 1;
    } else if (q.c_0 == 0.0) {
        *count = q.c_1 < 0.0 ? 1 : 0;
    } else if (q.c_1 == 0.0) {
        /* +-i sqrt(c_0) on the imaginary axis at tau = 0: unstable if (19) moves the pair to
         * the right as tau grows from 0 (evaluated just above 0, where (19) is continuous) */
        double re, im;
        const double w = sqrt(q.c_0);
        status = balance_crossing_direction(p, w, 1e-9 / w, &re, &im);
        if (status != BALANCE_OK) {
            return status;
        }
        *count = re > 0.0 ? 2 : 0;
    } else {
        *count = q.c_1 < 0.0 ? 2 : 0;
    }
    return BALANCE_OK;
}

/* Newton on Re, Im of D(i omega; tau) = 0 (8) in the unknowns (omega, tau), with the exact
 * Jacobian of balance_characteristic_on_axis.  Only small corrections are accepted, and
 * only while |D| decreases. */
static void polish_crossing(const balance_params *p, double *omega, double *tau)
{
    balance_on_axis ch, cn;
    double w = *omega, t = *tau, best;
    int it;
    if (balance_characteristic_on_axis(p, w, t, &ch) != BALANCE_OK) {
        return;
    }
    best = hypot(ch.value_re, ch.value_im);
    for (it = 0; it < 8 && best > 0.0; ++it) {
        const double det = ch.d_omega_re * ch.d_tau_im - ch.d_tau_re * ch.d_omega_im;
        double dw, dt, wn, tn, r;
        if (!(det != 0.0 && isfinite(det))) {
            break;
        }
        dw = (-ch.value_re * ch.d_tau_im + ch.value_im * ch.d_tau_re) / det;
        dt = (-ch.value_im * ch.d_omega_re + ch.value_re * ch.d_omega_im) / det;
        wn = w + dw;
        tn = t + dt;
        if (!(fabs(dw) <= 1e-3 * w && fabs(dt) <= 1e-3 * t && wn > 0.0 && tn > 0.0)) {
            break;
        }
        if (fabs(dw) <= 1e-8 * w && fabs(dt) <= 1e-8 * t) {
            w = wn; /* quadratic convergence: the remaining error is of order the step^2 */
            t = tn;
            break;
        }
        if (balance_characteristic_on_axis(p, wn, tn, &cn) != BALANCE_OK) {
            break;
        }
        r = hypot(cn.value_re, cn.value_im);
        if (!(r < best)) {
            break;
        }
        w = wn;
        t = tn;
        ch = cn;
        best = r;
    }
    *omega = w;
    *tau = t;
}

/* One frequency of (17) and where its crossings are: theta in [0, 2 pi), next branch k. */
typedef struct branch_state {
    double omega;
    double theta;
    int k;
} branch_state;

static balance_status branches(const balance_params *p, branch_state b[4], int *nb)
{
    double w[4];
    int i, n, m = 0;
    balance_status status = balance_frequency_roots(p, w, &n);
    if (status != BALANCE_OK) {
        return status;
    }
    for (i = 0; i < n; ++i) {
        double c, s, theta;
        if (balance_harmonic_terms(p, w[i], &c, &s) != BALANCE_OK) {
            continue; /* (15), (16) undefined at this omega: not a crossing frequency */
        }
        theta = atan2(s, c); /* the branch of (18) by atan2, never acos */
        if (theta < 0.0) {
            theta += BALANCE_TWO_PI;
        }
        b[m].omega = w[i];
        b[m].theta = theta;
        b[m].k = theta > 0.0 ? 0 : 1; /* tau > 0 */
        ++m;
    }
    *nb = m;
    return BALANCE_OK;
}

/* Walk the crossings in order of tau up to tau_max (merging the branches of every omega).
 * Stores up to capacity of them in buf; stops at the first loss of stability if critical is
 * not NULL (then *found is set). */
static balance_status scan(const balance_params *p, double tau_max, balance_crossing *buf,
                           int capacity, int *count, balance_crossing *critical, int *found)
{
    branch_state b[4];
    int nb, total = 0, n_unstable;
    balance_status status;
    if (!(isfinite(tau_max) && tau_max > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_unstable_roots_at_zero_delay(p, &n_unstable);
    if (status != BALANCE_OK) {
        return status;
    }
    status = branches(p, b, &nb);
    if (status != BALANCE_OK) {
        return status;
    }
    for (;;) {
        balance_crossing x;
        double tau = 0.0, w, re, im;
        int i, best = -1;
        for (i = 0; i < nb; ++i) {
            const double t = (b[i].theta + BALANCE_TWO_PI * (double)b[i].k) / b[i].omega;
            if (t <= tau_max && (best < 0 || t < tau)) {
                best = i;
                tau = t;
            }
        }
        if (best < 0) {
            break;
        }
        if (total >= BALANCE_MAX_CROSSINGS) {
            *count = total;
            return BALANCE_LIMIT_REACHED;
        }
        w = b[best].omega;
        polish_crossing(p, &w, &tau);
        status = balance_crossing_direction(p, w, tau, &re, &im);
        if (status != BALANCE_OK) {
            return status;
        }
        x.tau = tau;
        x.omega = w;
        x.re_dlambda_dtau = re;
        x.direction = (re > 0.0) - (re < 0.0);
        x.branch = b[best].k;
        b[best].k += 1;
        if (buf != NULL && total < capacity) {
            buf[total] = x;
        }
        ++total;
        if (critical != NULL) {
            const int n_new = n_unstable + 2 * x.direction;
            if (n_unstable == 0 && n_new > 0) {
                *critical = x;
                *found = 1;
                break;
            }
            n_unstable = n_new;
        }
    }
    *count = total;
    return BALANCE_OK;
}

balance_status balance_crossings(const balance_params *p, double tau_max,
                                 balance_crossing *out, int capacity, int *count)
{
    balance_status status;
    int total = 0;
    if (p == NULL || count == NULL || capacity < 0 || (out == NULL && capacity > 0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    status = scan(p, tau_max, out, capacity, &total, NULL, NULL);
    if (status != BALANCE_OK && status != BALANCE_LIMIT_REACHED) {
        return status;
    }
    *count = total;
    if (status != BALANCE_OK) {
        return status;
    }
    return total > capacity ? BALANCE_BUFFER_TOO_SMALL : BALANCE_OK;
}

balance_status balance_critical_delay(const balance_params *p, double tau_max,
                                      balance_crossing *critical)
{
    balance_status status;
    balance_crossing x;
    int total = 0, found = 0;
    if (p == NULL || critical == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_check_parameters(p);
    if (status != BALANCE_OK) {
        return status;
    }
    status = scan(p, tau_max, NULL, 0, &total, &x, &found);
    if (status != BALANCE_OK) {
        return status;
    }
    if (!found) {
        return BALANCE_NO_CROSSING;
    }
    *critical = x;
    return BALANCE_OK;
}

balance_status balance_hopf_point(const balance_params *p, double tau_max,
                                  balance_hopf_result *out)
{
    balance_crossing x;
    balance_hopf h;
    balance_status status;
    int n0;
    if (p == NULL || out == NULL) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_critical_delay(p, tau_max, &x);
    if (status != BALANCE_OK) {
        return status;
    }
    status = balance_hopf_coefficients(p, x.omega, x.tau, &h);
    if (status != BALANCE_OK) {
        return status;
    }
    status = balance_unstable_roots_at_zero_delay(p, &n0);
    if (status != BALANCE_OK) {
        return status;
    }
    out->tau_c = x.tau;
    out->omega_c = x.omega;
    out->re_gamma = h.re_gamma;
    out->im_gamma = h.im_gamma;
    out->re_delta = h.re_delta;
    out->im_delta = h.im_delta;
    out->supercritical = h.re_delta < 0.0;
    out->branch = x.branch;
    out->unstable_roots_at_zero_delay = n0;
    return BALANCE_OK;
}

balance_status balance_unstable_root_count(const balance_params *p, double tau, int *count)
{
    branch_state b[4];
    int i, nb, n;
    balance_status status;
    if (p == NULL || count == NULL || !(isfinite(tau) && tau > 0.0)) {
        return BALANCE_INVALID_ARGUMENT;
    }
    status = balance_unstable_roots_at_zero_delay(p, &n);
    if (status != BALANCE_OK) {
        return status;
    }
    status = branches(p, b, &nb);
    if (status != BALANCE_OK) {
        return status;
    }
    for (i = 0; i < nb; ++i) {
        /* crossings of one frequency all have the direction of its first one: e^{i omega
         * tau_k} is the same for every k, and Re(i omega tau |G|^2) = 0 in (19) */
        const double t0 = (b[i].theta + BALANCE_TWO_PI * (double)b[i].k) / b[i].omega;
        double re, im, k_max;
        if (t0 > tau) {
            continue;
        }
        status = balance_crossing_direction(p, b[i].omega, t0, &re, &im);
        if (status != BALANCE_OK) {
            return status;
        }
        k_max = floor((tau * b[i].omega - b[i].theta) / BALANCE_TWO_PI);
        n += 2 * ((re > 0.0) - (re < 0.0)) * (int)(k_max - (double)b[i].k + 1.0);
    }
    *count = n;
    return BALANCE_OK;
}

balance_status balance_unstable_root_count_batch(const balance_params *p, const double *tau,
                                                 int n, int *count, balance_status *status)
{
    int i, failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || tau == NULL || count == NULL || status == NULL))) {
        return BALANCE_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = balance_unstable_root_count(&p[i], tau[i], &count[i]);
        failed += status[i] != BALANCE_OK;
    }
    return failed ? BALANCE_INVALID_PARAMETER : BALANCE_OK;
}

balance_status balance_hopf_point_batch(const balance_params *p, int n, double tau_max,
                                        balance_hopf_result *out, balance_status *status)
{
    int i, failed = 0;
    if (n < 0 || (n > 0 && (p == NULL || out == NULL || status == NULL))) {
        return BALANCE_INVALID_ARGUMENT;
    }
    for (i = 0; i < n; ++i) {
        status[i] = balance_hopf_point(&p[i], tau_max, &out[i]);
        failed += status[i] != BALANCE_OK;
    }
    return failed ? BALANCE_NO_CROSSING : BALANCE_OK;
}
