/* generated from templates/model/MODEL_roots.c.jinja — do not edit */
/**
 * @file delays_1_3_3_roots.c
 * @brief Crossings of the imaginary axis and the first loss of stability of "delays_1_3_3".
 *
 * Numerics only: the mathematics comes from the generated closed forms in delays_1_3_3.c
 * (frequency polynomial, E1, D with its derivatives, d lambda/d tau, gamma and Delta).
 * No heap, no global state, no I/O.
 */
#include "delays_1_3_3.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#define DELAYS_1_3_3_TWO_PI 6.28318530717958647692528676655900577
/* candidate phases: every real root x of E1 in [-1, 1], both signs of sin */
#define DELAYS_1_3_3_MAX_BRANCHES 60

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

/* Real roots of the degree-n (1 <= n <= 6) polynomial c in the open interval (lo, hi),
 * ascending.  The real roots of the derivative (recursively) split (lo, hi) into pieces on
 * which c is monotone; a piece holds a root iff c changes sign over it.  Degrees 1 and 2
 * are solved directly (the quadratic by the cancellation-free formula). */
static int poly_roots_in(const double *c, int n, double lo, double hi, double *roots)
{
    double d[6];
    double pts[8];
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

/* Divide c[1..n] of a polynomial with c[0] != 0 by bound^i: the polynomial in u = s/bound. */
static void scale_argument(double *c, int n, double bound)
{
    int i, j;
    for (i = 1; i <= n; ++i) {
        for (j = 0; j < i; ++j) {
            c[i] /= bound;
        }
    }
}

delays_1_3_3_status delays_1_3_3_frequency_roots(const delays_1_3_3_params *p,
    double omega[DELAYS_1_3_3_MAX_FREQUENCIES], int *count)
{
    double c[DELAYS_1_3_3_FREQUENCY_DEGREE + 1], s[DELAYS_1_3_3_MAX_FREQUENCIES + 1];
    double u[DELAYS_1_3_3_MAX_FREQUENCIES], bound = 0.0;
    delays_1_3_3_status status;
    int i, n, m = 0, deg = DELAYS_1_3_3_MAX_FREQUENCIES;
    if (p == NULL || omega == NULL || count == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_frequency_coefficients(p, c);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    /* odd powers of omega vanish: the polynomial in s = omega^2 (monic, c[0] = 1) */
    for (i = 0; i <= DELAYS_1_3_3_MAX_FREQUENCIES; ++i) {
        s[i] = c[2 * i];
    }
    while (deg > 0 && s[deg] == 0.0) {
        --deg; /* a factor s: s = 0 is no crossing frequency */
    }
    /* Fujiwara's bound on the moduli of the roots */
    for (i = 1; i <= deg; ++i) {
        const double r = pow(fabs(s[i]) / (i == deg ? 2.0 : 1.0), 1.0 / (double)i);
        bound = r > bound ? r : bound;
    }
    bound *= 2.0;
    if (!isfinite(bound)) {
        return DELAYS_1_3_3_NONFINITE;
    }
    if (deg == 0 || !(bound > 0.0)) {
        *count = 0;
        return DELAYS_1_3_3_OK;
    }
    scale_argument(s, deg, bound); /* every root has |u| <= 1, no overflow */
    n = poly_roots_in(s, deg, 0.0, 1.0625, u); /* the margin guards rounding */
    for (i = 0; i < n; ++i) {
        const double w = sqrt(u[i] * bound);
        if (w > 0.0 && isfinite(w) && (m == 0 || w > omega[m - 1])) {
            omega[m++] = w;
        }
    }
    *count = m;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_unstable_roots_at_zero_delay(const delays_1_3_3_params *p,
    int *count)
{
    delays_1_3_3_quadratic q;
    delays_1_3_3_status status;
    if (p == NULL || count == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_zero_delay_polynomial(p, &q);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    if (!(q.c_2 > 0.0)) {
        return DELAYS_1_3_3_INVALID_PARAMETER;
    }
    /* roots of c_2 lambda^2 + c_1 lambda + c_0 with Re > 0 (c_2 > 0): their product is
     * c_0/c_2, their sum -c_1/c_2 */
    if (q.c_0 < 0.0) {
        *count = 1;
    } else if (q.c_0 == 0.0) {
        *count = q.c_1 < 0.0 ? 1 : 0;
    } else if (q.c_1 == 0.0) {
        /* +-i sqrt(c_0/c_2) on the imaginary axis at tau = 0: unstable if d lambda/d tau
         * moves the pair to the right */
        double re, im;
        status = delays_1_3_3_root_sensitivity(p, 0.0, 0.0, sqrt(q.c_0 / q.c_2), &re, &im);
        if (status != DELAYS_1_3_3_OK) {
            return status;
        }
        *count = re > 0.0 ? 2 : 0;
    } else {
        *count = q.c_1 < 0.0 ? 2 : 0;
    }
    return DELAYS_1_3_3_OK;
}

/* Newton on Re, Im of D(i omega; tau) = 0 (8) in the unknowns (omega, tau), with the exact
 * Jacobian of delays_1_3_3_characteristic_on_axis.  Only small corrections are accepted, and
 * only while |D| decreases. */
static void polish_crossing(const delays_1_3_3_params *p, double *omega, double *tau)
{
    delays_1_3_3_on_axis ch, cn;
    double w = *omega, t = *tau, best;
    int it;
    if (delays_1_3_3_characteristic_on_axis(p, w, t, &ch) != DELAYS_1_3_3_OK) {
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
        if (delays_1_3_3_characteristic_on_axis(p, wn, tn, &cn) != DELAYS_1_3_3_OK) {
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

/* |D(i omega; tau)| after polishing is at most this times (1 + omega^2) at a crossing */
#define DELAYS_1_3_3_RESIDUAL 1e-9

/* Polish (omega, tau) and say whether it is a root of D (|D| small). */
static int polished_root(const delays_1_3_3_params *p, double *omega, double *tau)
{
    delays_1_3_3_on_axis ch;
    polish_crossing(p, omega, tau);
    if (delays_1_3_3_characteristic_on_axis(p, *omega, *tau, &ch) != DELAYS_1_3_3_OK) {
        return 0;
    }
    return hypot(ch.value_re, ch.value_im) <= DELAYS_1_3_3_RESIDUAL * (1.0 + *omega * *omega);
}

/* One crossing frequency and phase: theta = omega tau mod 2 pi in [0, 2 pi), next branch k. */
typedef struct branch_state {
    double omega;
    double theta;
    int k;
} branch_state;

/* tau of branch k of b */
static double branch_tau(const branch_state *b)
{
    return (b->theta + DELAYS_1_3_3_TWO_PI * (double)b->k) / b->omega;
}

/* The phases theta of each frequency at which D(i omega) = 0: x = cos theta a real root of
 * E1(x; omega) in [-1, 1], sin theta = +-sqrt(1 - x^2), kept if D itself vanishes there
 * (after Newton polishing of its first branch). */
static delays_1_3_3_status branches(const delays_1_3_3_params *p,
                                    branch_state b[DELAYS_1_3_3_MAX_BRANCHES], int *nb)
{
    double w[DELAYS_1_3_3_MAX_FREQUENCIES];
    int i, n, m = 0;
    delays_1_3_3_status status = delays_1_3_3_frequency_roots(p, w, &n);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    for (i = 0; i < n; ++i) {
        double e[DELAYS_1_3_3_ELIMINATION_DEGREE + 1], x[DELAYS_1_3_3_ELIMINATION_DEGREE];
        double big = 0.0;
        int j, nx, first = 0, deg = DELAYS_1_3_3_ELIMINATION_DEGREE;
        if (delays_1_3_3_elimination_coefficients(p, w[i], e) != DELAYS_1_3_3_OK) {
            continue; /* E1 undefined at this omega: no crossing frequency */
        }
        while (deg > 0 && e[first] == 0.0) {
            ++first; /* leading zeros: a polynomial of lower degree */
            --deg;
        }
        for (j = first; j <= DELAYS_1_3_3_ELIMINATION_DEGREE; ++j) {
            big = fabs(e[j]) > big ? fabs(e[j]) : big;
        }
        if (deg == 0 || !(big > 0.0 && isfinite(big))) {
            continue;
        }
        for (j = first; j <= DELAYS_1_3_3_ELIMINATION_DEGREE; ++j) {
            e[j] /= big;
        }
        nx = poly_roots_in(e + first, deg, -1.0625, 1.0625, x);
        for (j = 0; j < nx; ++j) {
            const double xc = x[j] > 1.0 ? 1.0 : (x[j] < -1.0 ? -1.0 : x[j]);
            const double y = sqrt(1.0 - xc * xc);
            int sgn;
            if (fabs(x[j]) > 1.0 + 1e-6) {
                continue;
            }
            for (sgn = 0; sgn < (y > 0.0 ? 2 : 1); ++sgn) {
                double theta = atan2(sgn ? -y : y, xc), wp = w[i], tp;
                int q, k, dup = 0;
                if (theta < 0.0) {
                    theta += DELAYS_1_3_3_TWO_PI;
                }
                k = theta > 0.0 ? 0 : 1; /* tau > 0 */
                tp = (theta + DELAYS_1_3_3_TWO_PI * (double)k) / wp;
                if (!polished_root(p, &wp, &tp)) {
                    continue; /* a common root of the elimination only, not of D */
                }
                theta = wp * tp - DELAYS_1_3_3_TWO_PI * (double)k;
                if (theta < 0.0 || theta >= DELAYS_1_3_3_TWO_PI) {
                    continue; /* the polish moved to another branch: found from there */
                }
                for (q = 0; q < m; ++q) {
                    dup |= fabs(b[q].omega - wp) <= 1e-9 * wp
                           && fabs(b[q].theta - theta) <= 1e-9;
                }
                if (!dup && m < DELAYS_1_3_3_MAX_BRANCHES) {
                    b[m].omega = wp;
                    b[m].theta = theta;
                    b[m].k = k;
                    ++m;
                }
            }
        }
    }
    *nb = m;
    return DELAYS_1_3_3_OK;
}

/* Walk the crossings in order of tau up to tau_max (merging the branches of every phase).
 * Stores up to capacity of them in buf; stops at the first loss of stability if critical is
 * not NULL (then *found is set). */
static delays_1_3_3_status scan(const delays_1_3_3_params *p, double tau_max,
                                delays_1_3_3_crossing *buf, int capacity, int *count,
                                delays_1_3_3_crossing *critical, int *found)
{
    branch_state b[DELAYS_1_3_3_MAX_BRANCHES];
    int nb, total = 0, n_unstable;
    delays_1_3_3_status status;
    if (!(isfinite(tau_max) && tau_max > 0.0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_unstable_roots_at_zero_delay(p, &n_unstable);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    status = branches(p, b, &nb);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    for (;;) {
        delays_1_3_3_crossing x;
        double tau = 0.0, w, re, im;
        int i, best = -1;
        for (i = 0; i < nb; ++i) {
            const double t = branch_tau(&b[i]);
            if (t <= tau_max && (best < 0 || t < tau)) {
                best = i;
                tau = t;
            }
        }
        if (best < 0) {
            break;
        }
        if (total >= DELAYS_1_3_3_MAX_CROSSINGS) {
            *count = total;
            return DELAYS_1_3_3_LIMIT_REACHED;
        }
        w = b[best].omega;
        x.branch = b[best].k;
        b[best].k += 1;
        if (!polished_root(p, &w, &tau) || !(tau <= tau_max)) {
            continue;
        }
        status = delays_1_3_3_root_sensitivity(p, tau, 0.0, w, &re, &im);
        if (status != DELAYS_1_3_3_OK) {
            return status;
        }
        x.tau = tau;
        x.omega = w;
        x.re_dlambda_dtau = re;
        x.direction = (re > 0.0) - (re < 0.0);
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
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_crossings(const delays_1_3_3_params *p, double tau_max,
    delays_1_3_3_crossing *out, int capacity, int *count)
{
    delays_1_3_3_status status;
    int total = 0;
    if (p == NULL || count == NULL || capacity < 0 || (out == NULL && capacity > 0)) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    status = scan(p, tau_max, out, capacity, &total, NULL, NULL);
    if (status != DELAYS_1_3_3_OK && status != DELAYS_1_3_3_LIMIT_REACHED) {
        return status;
    }
    *count = total;
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    return total > capacity ? DELAYS_1_3_3_BUFFER_TOO_SMALL : DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_critical_delay(const delays_1_3_3_params *p, double tau_max,
    delays_1_3_3_crossing *critical)
{
    delays_1_3_3_status status;
    delays_1_3_3_crossing x;
    int total = 0, found = 0;
    if (p == NULL || critical == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_check_parameters(p);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    status = scan(p, tau_max, NULL, 0, &total, &x, &found);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    if (!found) {
        return DELAYS_1_3_3_NO_CROSSING;
    }
    *critical = x;
    return DELAYS_1_3_3_OK;
}

delays_1_3_3_status delays_1_3_3_hopf_point(const delays_1_3_3_params *p, double tau_max,
    delays_1_3_3_hopf_result *out)
{
    delays_1_3_3_crossing x;
    delays_1_3_3_hopf h;
    delays_1_3_3_hopf_direct hd;
    delays_1_3_3_status status;
    int n0;
    if (p == NULL || out == NULL) {
        return DELAYS_1_3_3_INVALID_ARGUMENT;
    }
    status = delays_1_3_3_critical_delay(p, tau_max, &x);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    status = delays_1_3_3_hopf_coefficients(p, x.omega, x.tau, &h);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    status = delays_1_3_3_hopf_coefficients_direct(p, x.omega, x.tau, &hd);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    status = delays_1_3_3_unstable_roots_at_zero_delay(p, &n0);
    if (status != DELAYS_1_3_3_OK) {
        return status;
    }
    out->tau_c = x.tau;
    out->omega_c = x.omega;
    out->re_gamma = h.re_gamma;
    out->im_gamma = h.im_gamma;
    out->re_delta = h.re_delta;
    out->im_delta = h.im_delta;
    out->re_gamma_direct = hd.re_gamma;
    out->im_gamma_direct = hd.im_gamma;
    out->re_delta_direct = hd.re_delta;
    out->im_delta_direct = hd.im_delta;
    out->supercritical = h.re_delta < 0.0;
    out->branch = x.branch;
    out->unstable_roots_at_zero_delay = n0;
    return DELAYS_1_3_3_OK;
}
