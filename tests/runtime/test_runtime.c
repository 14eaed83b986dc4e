/*
 * Tests of the hand-written root-finding runtime (derive/codegen/runtime/hb_runtime.c).
 *
 * Synthetic model: D(lambda; tau) = m2 lambda^2 + c lambda + a + b e^{-lambda tau}, whose
 * crossings are known in closed form.  On the axis D(i omega) = a - m2 omega^2 + b x +
 * i (c omega - b y) with x = cos(omega tau), y = sin(omega tau), so E1 = b x + (a - m2 omega^2)
 * (linear), x^2 + y^2 = 1 gives the frequency polynomial
 *     m2^2 s^2 + (c^2 - 2 a m2) s + a^2 - b^2 = 0,  s = omega^2,
 * and at a crossing cos theta = (m2 omega^2 - a)/b, sin theta = c omega / b,
 * tau_k = (theta + 2 pi k)/omega, with the direction sign F'(s) = sign(2 m2^2 s + c^2 - 2 a m2)
 * (Cooke and van den Driessche).  Variants add spurious factors to the frequency polynomial
 * and to E1 (roots of the elimination that are not roots of D), a leading zero, a close pair
 * of E1 roots, scaled coefficients, failing or non-finite callbacks.
 *
 * Prints one line per failure and a summary "runtime: N passed, M failed"; exit status 1 on
 * any failure.  Build: cc -std=c99 -I derive/codegen/runtime tests/runtime/test_runtime.c
 * derive/codegen/runtime/hb_runtime.c -lm.  With -DHB_MAX_CROSSINGS=1000000000 the walks to
 * the limit are skipped and the int-overflow guard of hb_unstable_root_count is tested.
 */
#include "hb_runtime.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define TWO_PI 6.28318530717958647692528676655900577
#define PI (0.5 * TWO_PI)
#define MAX_EXPECTED 4096
#define SENTINEL_INT (-12345)
#define SENTINEL_DOUBLE (-777.25)
/* the big-limit configuration: walks to HB_MAX_CROSSINGS would take too long */
#define BIG_LIMIT (HB_MAX_CROSSINGS > 100000000)

/* ---------------------------------------------------------------------------------- */
/* checks                                                                               */
/* ---------------------------------------------------------------------------------- */

static int g_pass = 0;
static int g_fail = 0;

static void check(int ok, const char *what, int line)
{
    if (ok) {
        ++g_pass;
    } else {
        ++g_fail;
        printf("FAIL line %d: %s\n", line, what);
    }
}

static void check_near(double got, double want, double tol, const char *what, int line)
{
    const int ok = fabs(got - want) <= tol;
    if (ok) {
        ++g_pass;
    } else {
        ++g_fail;
        printf("FAIL line %d: %s: got %.17g, want %.17g (tol %.3g)\n", line, what, got, want,
               tol);
    }
}

static void check_status(hb_status got, hb_status want, const char *what, int line)
{
    if (got == want) {
        ++g_pass;
    } else {
        ++g_fail;
        printf("FAIL line %d: %s: status %d (%s), want %d (%s)\n", line, what, (int)got,
               hb_status_message(got), (int)want, hb_status_message(want));
    }
}

static void check_int(int got, int want, const char *what, int line)
{
    if (got == want) {
        ++g_pass;
    } else {
        ++g_fail;
        printf("FAIL line %d: %s: got %d, want %d\n", line, what, got, want);
    }
}

#define CHECK(cond) check((cond) ? 1 : 0, #cond, __LINE__)
#define CHECK_NEAR(got, want, tol) check_near((got), (want), (tol), #got, __LINE__)
#define CHECK_STATUS(got, want) check_status((got), (want), #got, __LINE__)
#define CHECK_INT(got, want) check_int((got), (want), #got, __LINE__)

/* ---------------------------------------------------------------------------------- */
/* the synthetic model                                                                  */
/* ---------------------------------------------------------------------------------- */

enum {
    FAIL_FREQUENCY = 1,
    FAIL_ELIMINATION = 2,
    FAIL_ON_AXIS = 4,
    FAIL_SENSITIVITY = 8,
    FAIL_ZERO_DELAY = 16,
    NAN_FREQUENCY = 32,
    NAN_ELIMINATION = 64,
    NAN_SENSITIVITY = 128,
    NAN_ZERO_DELAY = 256,
    ZERO_LEAD_FREQUENCY = 512,
    FAIL_ELIMINATION_AT_SPURIOUS = 1024,
    FORCE_DESTABILISING = 2048,
    WITH_DELAY_POLYNOMIAL = 4096, /* the model has delay_coefficients */
    FAIL_DELAY = 8192,
    NAN_DELAY = 16384,
    QUARTIC_FREQUENCY = 32768 /* the frequency polynomial is quartic[] in s (degree 8) */
};

/* calls of cb_elimination (the E1 route) since the last reset */
static long g_elimination_calls = 0;
/* calls of cb_sensitivity since the last reset (one per crossing walked) */
static long g_sensitivity_calls = 0;

typedef struct test_params {
    double m2, c, a, b;   /* D = m2 lambda^2 + c lambda + a + b e^{-lambda tau} */
    double s_spurious;    /* > 0: factor (s - s_spurious) in the frequency polynomial */
    double x_spurious;    /* in [-1, 1] with spurious_x: factor (x - x_spurious) in E1 */
    int spurious_x;       /* 1: the factor (x - x_spurious); 2: a close pair of roots */
    int leading_zero;     /* E1 declared one degree higher, with a zero leading coefficient */
    double e_scale;       /* E1 multiplied by this */
    double f_scale;       /* the frequency polynomial multiplied by this (c[0] != 1) */
    double reject_above;  /* > 0: D is off by 1 for tau > this (every candidate fails) */
    int flags;            /* FAIL_* and NAN_* */
    hb_status fail_status;
    double quartic[5];    /* with QUARTIC_FREQUENCY: the frequency polynomial in s */
} test_params;

static test_params params_of(double m2, double c, double a, double b)
{
    test_params p;
    memset(&p, 0, sizeof p);
    p.m2 = m2;
    p.c = c;
    p.a = a;
    p.b = b;
    p.e_scale = 1.0;
    p.f_scale = 1.0;
    p.fail_status = HB_INVALID_PARAMETER;
    return p;
}

static hb_status cb_frequency(const void *params, double *c)
{
    const test_params *p = (const test_params *)params;
    const double m4 = p->m2 * p->m2;
    const double lin = (p->c * p->c - 2.0 * p->a * p->m2) / m4;
    const double con = (p->a * p->a - p->b * p->b) / m4;
    int i;
    if ((p->flags & FAIL_FREQUENCY) != 0) {
        return p->fail_status;
    }
    if ((p->flags & QUARTIC_FREQUENCY) != 0) {
        for (i = 0; i <= 4; ++i) {
            c[2 * i] = p->quartic[i];
            if (i < 4) {
                c[2 * i + 1] = 0.0;
            }
        }
        return HB_OK;
    }
    if (p->s_spurious > 0.0) {
        /* (s^2 + lin s + con)(s - s_spurious), in omega: degree 6 */
        c[0] = 1.0;
        c[2] = lin - p->s_spurious;
        c[4] = con - lin * p->s_spurious;
        c[6] = -con * p->s_spurious;
        c[1] = c[3] = c[5] = 0.0;
        for (i = 0; i <= 6; ++i) {
            c[i] *= p->f_scale;
        }
    } else {
        c[0] = 1.0;
        c[1] = 0.0;
        c[2] = lin;
        c[3] = 0.0;
        c[4] = con;
        for (i = 0; i <= 4; ++i) {
            c[i] *= p->f_scale;
        }
    }
    if ((p->flags & NAN_FREQUENCY) != 0) {
        c[2] = NAN;
    }
    if ((p->flags & ZERO_LEAD_FREQUENCY) != 0) {
        c[0] = 0.0;
    }
    return HB_OK;
}

static int frequency_degree_of(const test_params *p)
{
    if ((p->flags & QUARTIC_FREQUENCY) != 0) {
        return 8;
    }
    return p->s_spurious > 0.0 ? 6 : 4;
}

static int elimination_degree_of(const test_params *p)
{
    return 1 + (p->spurious_x != 0 ? 1 : 0) + (p->leading_zero != 0 ? 1 : 0);
}

static hb_status cb_elimination(const void *params, double omega, double *e)
{
    const test_params *p = (const test_params *)params;
    const double e1 = p->b;
    const double e0 = p->a - p->m2 * omega * omega;
    double q[4];
    int n = 0;
    int i;
    ++g_elimination_calls;
    if ((p->flags & FAIL_ELIMINATION) != 0) {
        return p->fail_status;
    }
    if ((p->flags & FAIL_ELIMINATION_AT_SPURIOUS) != 0 && p->s_spurious > 0.0
        && fabs(omega - sqrt(p->s_spurious)) <= 1e-6 * omega) {
        return HB_NONFINITE;
    }
    if (p->spurious_x == 1) {
        /* (e1 x + e0)(x - x_spurious) */
        q[0] = e1;
        q[1] = e0 - e1 * p->x_spurious;
        q[2] = -e0 * p->x_spurious;
        n = 2;
    } else if (p->spurious_x == 2) {
        /* (e1 x + e0)(e1 x + e0 + 1e-7 e1): a close pair of roots */
        q[0] = e1 * e1;
        q[1] = e1 * e0 + e1 * (e0 + 1e-7 * e1);
        q[2] = e0 * (e0 + 1e-7 * e1);
        n = 2;
    } else {
        q[0] = e1;
        q[1] = e0;
        n = 1;
    }
    i = 0;
    if (p->leading_zero != 0) {
        e[i++] = 0.0;
    }
    {
        int j;
        for (j = 0; j <= n; ++j) {
            e[i++] = q[j] * p->e_scale;
        }
    }
    if ((p->flags & NAN_ELIMINATION) != 0) {
        e[0] = NAN;
    }
    return HB_OK;
}

/* D(i omega) = (a - m2 omega^2 + i c omega) + b z, z = e^{-i omega tau} */
static hb_status cb_delay(const void *params, double omega, double *a)
{
    const test_params *p = (const test_params *)params;
    if ((p->flags & FAIL_DELAY) != 0) {
        return p->fail_status;
    }
    a[0] = p->a - p->m2 * omega * omega;
    a[1] = p->c * omega;
    a[2] = p->b;
    a[3] = ((p->flags & NAN_DELAY) != 0) ? NAN : 0.0;
    return HB_OK;
}

/* D(i omega) = (a - m2 omega^2 + b x) + i (c omega - b y): R0 = a - m2 omega^2 + b x, R1 = 0,
 * I0 = c omega, I1 = -b */
static hb_status cb_axis(const void *params, double omega, double x, double *parts)
{
    const test_params *p = (const test_params *)params;
    if ((p->flags & FAIL_ON_AXIS) != 0) {
        return p->fail_status;
    }
    parts[0] = p->a - p->m2 * omega * omega + p->b * x;
    parts[1] = 0.0;
    parts[2] = p->c * omega;
    parts[3] = -p->b;
    return HB_OK;
}

static hb_status cb_on_axis(const void *params, double omega, double tau, hb_on_axis *out)
{
    const test_params *p = (const test_params *)params;
    const double x = cos(omega * tau);
    const double y = sin(omega * tau);
    if ((p->flags & FAIL_ON_AXIS) != 0) {
        return p->fail_status;
    }
    out->value_re = p->a - p->m2 * omega * omega + p->b * x;
    out->value_im = p->c * omega - p->b * y;
    out->d_omega_re = -2.0 * p->m2 * omega - p->b * tau * y;
    out->d_omega_im = p->c - p->b * tau * x;
    out->d_tau_re = -p->b * omega * y;
    out->d_tau_im = -p->b * omega * x;
    if (p->reject_above > 0.0 && tau > p->reject_above) {
        out->value_re += 1.0;
    }
    return HB_OK;
}

/* d lambda/d tau = -D_tau / D_lambda = b lambda E / (2 m2 lambda + c - b tau E),
 * E = e^{-lambda tau} */
static hb_status cb_sensitivity(const void *params, double tau, double lr, double li,
                                double *re, double *im)
{
    const test_params *p = (const test_params *)params;
    const double mag = exp(-lr * tau);
    ++g_sensitivity_calls;
    const double er = mag * cos(li * tau);
    const double ei = -mag * sin(li * tau);
    /* numerator b lambda E */
    const double nr = p->b * (lr * er - li * ei);
    const double ni = p->b * (lr * ei + li * er);
    /* denominator 2 m2 lambda + c - b tau E */
    const double dr = 2.0 * p->m2 * lr + p->c - p->b * tau * er;
    const double di = 2.0 * p->m2 * li - p->b * tau * ei;
    const double den = dr * dr + di * di;
    if ((p->flags & FAIL_SENSITIVITY) != 0) {
        return p->fail_status;
    }
    *re = (nr * dr + ni * di) / den;
    *im = (ni * dr - nr * di) / den;
    if ((p->flags & FORCE_DESTABILISING) != 0) {
        *re = fabs(*re);
    }
    if ((p->flags & NAN_SENSITIVITY) != 0) {
        *re = NAN;
    }
    return HB_OK;
}

static hb_status cb_zero_delay(const void *params, double *c2, double *c1, double *c0)
{
    const test_params *p = (const test_params *)params;
    if ((p->flags & FAIL_ZERO_DELAY) != 0) {
        return p->fail_status;
    }
    *c2 = p->m2;
    *c1 = p->c;
    *c0 = (p->flags & NAN_ZERO_DELAY) != 0 ? NAN : p->a + p->b;
    return HB_OK;
}

static hb_model model_of(const test_params *p)
{
    hb_model m;
    m.params = p;
    m.frequency_degree = frequency_degree_of(p);
    m.elimination_degree = elimination_degree_of(p);
    m.frequency_coefficients = cb_frequency;
    m.elimination_coefficients = cb_elimination;
    m.axis_polynomials = cb_axis;
    m.delay_degree = 1;
    m.delay_coefficients = ((p->flags & WITH_DELAY_POLYNOMIAL) != 0) ? cb_delay : NULL;
    m.on_axis = cb_on_axis;
    m.root_sensitivity = cb_sensitivity;
    m.zero_delay = cb_zero_delay;
    return m;
}

/* ---------------------------------------------------------------------------------- */
/* analytic values of the synthetic model (no spurious factors matter)                  */
/* ---------------------------------------------------------------------------------- */

typedef struct exact_branch {
    double omega;
    double theta;
    int direction;
    int k0;
} exact_branch;

/* positive s roots of m2^2 s^2 + (c^2 - 2 a m2) s + a^2 - b^2, ascending, and their branches */
static int exact_branches(const test_params *p, exact_branch *out)
{
    const double A = p->m2 * p->m2;
    const double B = p->c * p->c - 2.0 * p->a * p->m2;
    const double C = p->a * p->a - p->b * p->b;
    const double disc = B * B - 4.0 * A * C;
    double s[2];
    int ns = 0;
    int i;
    int n = 0;
    if (disc < 0.0) {
        return 0;
    }
    s[0] = (-B - sqrt(disc)) / (2.0 * A);
    s[1] = (-B + sqrt(disc)) / (2.0 * A);
    for (i = 0; i < 2; ++i) {
        if (s[i] > 1e-300 && (i == 0 || s[i] > s[0])) {
            s[ns++] = s[i];
        }
    }
    for (i = 0; i < ns; ++i) {
        const double w = sqrt(s[i]);
        double theta = atan2(p->c * w / p->b, (p->m2 * s[i] - p->a) / p->b);
        if (theta < 0.0) {
            theta += TWO_PI;
        }
        out[n].omega = w;
        out[n].theta = theta;
        {
            const double fp = 2.0 * A * s[i] + B;
            out[n].direction = (fp > 0.0) - (fp < 0.0);
        }
        out[n].k0 = theta > 0.0 ? 0 : 1;
        ++n;
    }
    return n;
}

static int exact_zero_delay(const test_params *p)
{
    const double c0 = p->a + p->b;
    const double c1 = p->c;
    if (c0 < 0.0) {
        return 1;
    }
    if (c0 == 0.0) {
        return c1 < 0.0 ? 1 : 0;
    }
    if (c1 == 0.0) {
        return p->b / (2.0 * p->m2) > 0.0 ? 2 : 0; /* Re d lambda/d tau at tau = 0 */
    }
    return c1 < 0.0 ? 2 : 0;
}

/* the analytic crossings with tau <= tau_max, sorted by tau */
static int exact_crossings(const test_params *p, double tau_max, hb_crossing *out, int cap)
{
    exact_branch b[4];
    const int nb = exact_branches(p, b);
    int i;
    int n = 0;
    for (i = 0; i < nb; ++i) {
        int k;
        for (k = b[i].k0; k < 1000000; ++k) {
            const double t = (b[i].theta + TWO_PI * (double)k) / b[i].omega;
            if (t > tau_max || n >= cap) {
                break;
            }
            out[n].tau = t;
            out[n].omega = b[i].omega;
            out[n].direction = b[i].direction;
            out[n].branch = k;
            out[n].re_dlambda_dtau = 0.0;
            ++n;
        }
    }
    /* insertion sort by tau */
    for (i = 1; i < n; ++i) {
        const hb_crossing x = out[i];
        int j = i - 1;
        while (j >= 0 && out[j].tau > x.tau) {
            out[j + 1] = out[j];
            --j;
        }
        out[j + 1] = x;
    }
    return n;
}

static int exact_unstable(const test_params *p, double tau)
{
    exact_branch b[4];
    const int nb = exact_branches(p, b);
    int i;
    int n = exact_zero_delay(p);
    for (i = 0; i < nb; ++i) {
        const double t0 = (b[i].theta + TWO_PI * (double)b[i].k0) / b[i].omega;
        if (t0 <= tau) {
            const int k_max = (int)floor((tau * b[i].omega - b[i].theta) / TWO_PI);
            n += 2 * b[i].direction * (k_max - b[i].k0 + 1);
        }
    }
    return n;
}

static void fill_crossings(hb_crossing *x, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        x[i].tau = SENTINEL_DOUBLE;
        x[i].omega = SENTINEL_DOUBLE;
        x[i].re_dlambda_dtau = SENTINEL_DOUBLE;
        x[i].direction = SENTINEL_INT;
        x[i].branch = SENTINEL_INT;
    }
}

static int is_sentinel(const hb_crossing *x)
{
    return x->tau == SENTINEL_DOUBLE && x->omega == SENTINEL_DOUBLE
           && x->re_dlambda_dtau == SENTINEL_DOUBLE && x->direction == SENTINEL_INT
           && x->branch == SENTINEL_INT;
}

/* ---------------------------------------------------------------------------------- */
/* hb_real_roots                                                                        */
/* ---------------------------------------------------------------------------------- */

/* coefficients of prod (x - r_i), highest power first */
static void from_roots(const double *r, int n, double *c)
{
    int i;
    int j;
    c[0] = 1.0;
    for (i = 0; i < n; ++i) {
        c[i + 1] = 0.0;
        for (j = i + 1; j >= 1; --j) {
            c[j] -= r[i] * c[j - 1];
        }
    }
}

/* multiply c (degree n) by x^2 + p x + q into c (degree n + 2) */
static void times_quadratic(double *c, int n, double p, double q)
{
    double t[HB_MAX_DEGREE + 3];
    int i;
    for (i = 0; i <= n + 2; ++i) {
        t[i] = 0.0;
    }
    for (i = 0; i <= n; ++i) {
        t[i] += c[i];
        t[i + 1] += p * c[i];
        t[i + 2] += q * c[i];
    }
    for (i = 0; i <= n + 2; ++i) {
        c[i] = t[i];
    }
}

static void expect_roots(const double *c, int n, double lo, double hi, const double *want,
                         int nwant, double tol, int line)
{
    double r[HB_MAX_DEGREE];
    int count = SENTINEL_INT;
    int i;
    const hb_status st = hb_real_roots(c, n, lo, hi, r, &count);
    check_status(st, HB_OK, "hb_real_roots", line);
    check_int(count, nwant, "hb_real_roots count", line);
    if (st == HB_OK && count == nwant) {
        for (i = 0; i < count; ++i) {
            check_near(r[i], want[i], tol * (1.0 + fabs(want[i])), "root", line);
        }
    }
}

static unsigned long g_rng = 12345UL;

static double uniform(void) /* in [0, 1), a plain LCG: deterministic */
{
    g_rng = (g_rng * 1103515245UL + 12345UL) & 0x7fffffffUL;
    return (double)g_rng / 2147483648.0;
}

static void test_real_roots(void)
{
    double c[HB_MAX_DEGREE + 3];
    double r[HB_MAX_DEGREE + 1];
    double want[HB_MAX_DEGREE];
    int count;
    int i;
    int t;

    /* degree 1 and 2 */
    c[0] = 2.0;
    c[1] = -1.0;
    expect_roots(c, 1, 0.0, 1.0, (const double[]){0.5}, 1, 1e-15, __LINE__);
    expect_roots(c, 1, 0.5, 1.0, NULL, 0, 0.0, __LINE__); /* open interval */
    c[0] = 1.0;
    c[1] = 0.0;
    c[2] = -2.0;
    expect_roots(c, 2, -2.0, 2.0, (const double[]){-sqrt(2.0), sqrt(2.0)}, 2, 1e-15, __LINE__);
    expect_roots(c, 2, 0.0, 2.0, (const double[]){sqrt(2.0)}, 1, 1e-15, __LINE__);
    c[2] = 1.0; /* x^2 + 1 */
    expect_roots(c, 2, -10.0, 10.0, NULL, 0, 0.0, __LINE__);
    c[1] = -2.0; /* (x - 1)^2: a double root, once */
    expect_roots(c, 2, -10.0, 10.0, (const double[]){1.0}, 1, 0.0, __LINE__);
    c[0] = 1e-8; /* cancellation-prone: 1e-8 x^2 - 2 x + 1, roots ~0.5 and ~2e8 */
    c[1] = -2.0;
    c[2] = 1.0;
    {
        const double small = 2.0 / (2.0 + sqrt(4.0 - 4e-8)); /* c / q, stable */
        expect_roots(c, 2, 0.0, 1.0, (const double[]){small}, 1, 1e-15, __LINE__);
    }

    /* cubics with exact roots; the ends are excluded */
    from_roots((const double[]){1.0, 2.0, 3.0}, 3, c);
    expect_roots(c, 3, 0.0, 4.0, (const double[]){1.0, 2.0, 3.0}, 3, 1e-14, __LINE__);
    expect_roots(c, 3, 1.0, 3.0, (const double[]){2.0}, 1, 1e-14, __LINE__);
    expect_roots(c, 3, 3.5, 9.0, NULL, 0, 0.0, __LINE__);
    /* multiple roots: (x - 1)^2 (x - 3), x^5, (x + 0.5)^3 (x - 2) */
    from_roots((const double[]){1.0, 1.0, 3.0}, 3, c);
    expect_roots(c, 3, -5.0, 5.0, (const double[]){1.0, 3.0}, 2, 1e-14, __LINE__);
    for (i = 0; i <= 5; ++i) {
        c[i] = i == 0 ? 1.0 : 0.0;
    }
    expect_roots(c, 5, -1.0, 1.0, (const double[]){0.0}, 1, 0.0, __LINE__);
    from_roots((const double[]){-0.5, -0.5, -0.5, 2.0}, 4, c);
    expect_roots(c, 4, -3.0, 3.0, (const double[]){-0.5, 2.0}, 2, 1e-14, __LINE__);
    /* (x - 1)^4 (x + 2): every reported root is near a true one, each true one found */
    from_roots((const double[]){1.0, 1.0, 1.0, 1.0, -2.0}, 5, c);
    count = SENTINEL_INT;
    CHECK_STATUS(hb_real_roots(c, 5, -3.0, 3.0, r, &count), HB_OK);
    CHECK(count >= 2 && count <= 5);
    {
        int near_m2 = 0;
        int near_1 = 0;
        for (i = 0; i < count && i < 5; ++i) {
            near_m2 += fabs(r[i] + 2.0) <= 1e-12;
            near_1 += fabs(r[i] - 1.0) <= 1e-3;
            CHECK(i == 0 || r[i] >= r[i - 1]);
        }
        CHECK_INT(near_m2, 1);
        CHECK(near_1 >= 1 && near_m2 + near_1 == count);
    }
    /* roots over six decades */
    from_roots((const double[]){1e-3, 1.0, 1e3}, 3, c);
    expect_roots(c, 3, -1e4, 1e4, (const double[]){1e-3, 1.0, 1e3}, 3, 1e-13, __LINE__);

    /* degree 20: equispaced roots in (-1, 1), and Chebyshev T_20 (exact integer coefficients) */
    for (i = 0; i < 20; ++i) {
        want[i] = -0.95 + 0.1 * (double)i;
    }
    from_roots(want, 20, c);
    expect_roots(c, 20, -1.0, 1.0, want, 20, 1e-9, __LINE__);
    {
        /* T_{n+1} = 2 x T_n - T_{n-1}, coefficients lowest power first */
        double t0[21] = {0.0};
        double t1[21] = {0.0};
        double t2[21];
        int n;
        t0[0] = 1.0;
        t1[1] = 1.0;
        for (n = 1; n < 20; ++n) {
            for (i = 0; i <= 20; ++i) {
                t2[i] = (i > 0 ? 2.0 * t1[i - 1] : 0.0) - t0[i];
            }
            for (i = 0; i <= 20; ++i) {
                t0[i] = t1[i];
                t1[i] = t2[i];
            }
        }
        for (i = 0; i <= 20; ++i) {
            c[i] = t1[20 - i];
        }
        for (i = 0; i < 20; ++i) {
            want[i] = cos((double)(2 * (20 - i) - 1) * PI / 40.0); /* ascending */
        }
        expect_roots(c, 20, -1.0, 1.0, want, 20, 1e-10, __LINE__); /* conditioning: ~1e-11 */
    }
    /* the largest degree: x^32 - 1 */
    for (i = 0; i <= HB_MAX_DEGREE; ++i) {
        c[i] = 0.0;
    }
    c[0] = 1.0;
    c[HB_MAX_DEGREE] = -1.0;
    expect_roots(c, HB_MAX_DEGREE, -2.0, 2.0, (const double[]){-1.0, 1.0}, 2, 1e-14, __LINE__);

    /* random products of real roots (separated by >= 0.02) and complex pairs */
    for (t = 0; t < 300; ++t) {
        const int nr = 1 + (int)(uniform() * 10.0);
        const int nc = (int)(uniform() * 3.0);
        int ok = 1;
        int j;
        for (i = 0; i < nr; ++i) {
            want[i] = -1.0 + 2.0 * uniform();
        }
        for (i = 1; i < nr; ++i) { /* sort */
            const double v = want[i];
            j = i - 1;
            while (j >= 0 && want[j] > v) {
                want[j + 1] = want[j];
                --j;
            }
            want[j + 1] = v;
        }
        for (i = 1; i < nr; ++i) {
            ok &= want[i] - want[i - 1] >= 0.02;
        }
        if (!ok) {
            continue;
        }
        from_roots(want, nr, c);
        for (i = 0; i < nc; ++i) {
            const double re = -1.0 + 2.0 * uniform();
            const double im = 0.05 + uniform();
            times_quadratic(c, nr + 2 * i, -2.0 * re, re * re + im * im);
        }
        expect_roots(c, nr + 2 * nc, -1.5, 1.5, want, nr, 1e-8, __LINE__);
    }

    /* clusters (a perturbed near-triple root and one more): the roots stay strictly
     * ascending inside (lo, hi) (a last Newton correction leaving its monotone piece broke
     * this in about 2e-5 of such cases) */
    {
        int bad = 0;
        int cases = 0;
        for (t = 0; t < 200000; ++t) {
            const double x0 = 2.0 * uniform() - 1.0;
            const double a4[4] = {x0, x0 + (uniform() - 0.5) * 1e-4,
                                  x0 + (uniform() - 0.5) * 1e-4, 2.0 * uniform() - 1.0};
            from_roots(a4, 4, c);
            c[4] += (uniform() - 0.5) * 1e-12;
            c[3] += (uniform() - 0.5) * 1e-12;
            if (hb_real_roots(c, 4, -1.0, 1.0, r, &count) != HB_OK) {
                ++bad;
                continue;
            }
            ++cases;
            for (i = 0; i < count; ++i) {
                if (!(r[i] > -1.0 && r[i] < 1.0) || (i > 0 && !(r[i] > r[i - 1]))) {
                    ++bad;
                    break;
                }
            }
        }
        CHECK_INT(bad, 0);
        CHECK_INT(cases, 200000);
    }

    /* invalid arguments: nothing written */
    from_roots((const double[]){1.0, 2.0, 3.0}, 3, c);
    r[0] = SENTINEL_DOUBLE;
    count = SENTINEL_INT;
    CHECK_STATUS(hb_real_roots(NULL, 3, 0.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, 4.0, NULL, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, 4.0, r, NULL), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 0, 0.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, -1, 0.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, HB_MAX_DEGREE + 1, 0.0, 4.0, r, &count),
                 HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, NAN, 4.0, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, NAN, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, -INFINITY, 4.0, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, INFINITY, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, 4.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_real_roots(c, 3, 4.0, 0.0, r, &count), HB_INVALID_ARGUMENT);
    c[2] = NAN;
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    c[2] = INFINITY;
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    from_roots((const double[]){1.0, 2.0, 3.0}, 3, c);
    c[0] = 0.0;
    CHECK_STATUS(hb_real_roots(c, 3, 0.0, 4.0, r, &count), HB_INVALID_ARGUMENT);
    /* overflow while evaluating: x^4 - 1 on (-1e200, 1e200) */
    c[0] = 1.0;
    c[1] = c[2] = c[3] = 0.0;
    c[4] = -1.0;
    CHECK_STATUS(hb_real_roots(c, 4, -1e200, 1e200, r, &count), HB_NONFINITE);
    CHECK(r[0] == SENTINEL_DOUBLE && count == SENTINEL_INT);
}

/* ---------------------------------------------------------------------------------- */
/* frequencies and the zero-delay count                                                 */
/* ---------------------------------------------------------------------------------- */

static void test_frequency_roots(void)
{
    test_params p = params_of(1.0, 0.5, 4.0, 1.0); /* s = 3.75 and 4 */
    hb_model m = model_of(&p);
    double w[8];
    int count = SENTINEL_INT;
    int i;
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_OK);
    CHECK_INT(count, 2);
    CHECK_NEAR(w[0], sqrt(3.75), 1e-14);
    CHECK_NEAR(w[1], 2.0, 1e-14);
    /* too small a buffer: the smallest roots, the full count */
    w[0] = w[1] = SENTINEL_DOUBLE;
    count = SENTINEL_INT;
    CHECK_STATUS(hb_frequency_roots(&m, w, 1, &count), HB_BUFFER_TOO_SMALL);
    CHECK_INT(count, 2);
    CHECK_NEAR(w[0], sqrt(3.75), 1e-14);
    CHECK(w[1] == SENTINEL_DOUBLE);
    count = SENTINEL_INT;
    CHECK_STATUS(hb_frequency_roots(&m, NULL, 0, &count), HB_BUFFER_TOO_SMALL);
    CHECK_INT(count, 2);
    /* spurious factor and scaled coefficients (c[0] != 1) */
    p.s_spurious = 2.5;
    p.f_scale = 3.0;
    m = model_of(&p);
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_OK);
    CHECK_INT(count, 3);
    CHECK_NEAR(w[0], sqrt(2.5), 1e-13);
    CHECK_NEAR(w[1], sqrt(3.75), 1e-13);
    CHECK_NEAR(w[2], 2.0, 1e-13);
    /* a factor s (a = b): the root s = 0 is dropped */
    p = params_of(1.0, 0.5, 1.0, 1.0);
    m = model_of(&p);
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_OK);
    CHECK_INT(count, 1);
    CHECK_NEAR(w[0], sqrt(1.75), 1e-14);
    /* no positive root */
    p = params_of(1.0, 3.0, 1.0, 0.5);
    m = model_of(&p);
    count = SENTINEL_INT;
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_OK);
    CHECK_INT(count, 0);
    /* huge and tiny coefficients: the Fujiwara scaling keeps everything finite */
    p = params_of(1e-150, 1e-75, 1.0, 2.0);
    m = model_of(&p);
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_OK);
    {
        exact_branch b[4];
        const int nb = exact_branches(&p, b);
        CHECK_INT(count, nb);
        for (i = 0; i < nb && i < count; ++i) {
            CHECK_NEAR(w[i] / b[i].omega, 1.0, 1e-12);
        }
    }
    /* failures: nothing written */
    p = params_of(1.0, 0.5, 4.0, 1.0);
    w[0] = SENTINEL_DOUBLE;
    count = SENTINEL_INT;
    p.flags = FAIL_FREQUENCY;
    m = model_of(&p);
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_INVALID_PARAMETER);
    p.flags = NAN_FREQUENCY;
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_NONFINITE);
    p.flags = ZERO_LEAD_FREQUENCY;
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, &count), HB_NONFINITE);
    p.flags = 0;
    CHECK_STATUS(hb_frequency_roots(&m, w, -1, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_frequency_roots(&m, NULL, 1, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_frequency_roots(&m, w, 8, NULL), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_frequency_roots(NULL, w, 8, &count), HB_INVALID_ARGUMENT);
    CHECK(w[0] == SENTINEL_DOUBLE && count == SENTINEL_INT);
}

/* The frequency roots of quartics in s (the closed form of the runtime, and the general
 * isolation where that does not decide) against their known roots: 4 real roots, 2 real and
 * a complex pair, two complex pairs, with random signs and sizes spread over six orders of
 * magnitude, scaled from 1e-8 to 1e8; close pairs (relative distance 1e-1 ... 1e-9, real or
 * complex) and exact double roots.  Each positive root at least 1e-6 (relative) from the
 * others found, its omega within 64 eps times its condition number (computed from the
 * polynomial as rounded); closer pairs may show as two roots, one candidate or none
 * (rounding decides), but nothing is found away from a root. */
static double condition_of(const double *c, double r)
{
    double size = 0.0;
    double d = 0.0;
    int i;
    for (i = 0; i <= 4; ++i) {
        size = size * fabs(r) + fabs(c[i]);
    }
    for (i = 0; i < 4; ++i) {
        d = d * r + (double)(4 - i) * c[i];
    }
    return size / (fabs(r * d) + DBL_MIN);
}

static void test_quartic_frequency_roots(void)
{
    static const double gaps[] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-9, 0.0};
    int t;
    int failures_before = g_fail;
    for (t = 0; t < 6000; ++t) {
        test_params p = params_of(1.0, 0.5, 4.0, 1.0);
        hb_model m;
        double re[4];
        double im[4]; /* im[k] > 0: re[k] +- i im[k] is a complex pair (k, k + 1) */
        double want[4];
        double w[8];
        const int kind = t % 3;              /* 0: 4 real, 1: 2 real + pair, 2: two pairs */
        const int close = (t / 3) % 9;       /* < 7: roots 0, 1 are a pair gaps[close] apart */
        const double scale = pow(10.0, -8.0 + 16.0 * uniform());
        double gap = 1.0;
        int nwant = 0;
        int count = SENTINEL_INT;
        int i;
        int j;
        for (i = 0; i < 4; ++i) {
            re[i] = scale * pow(10.0, 3.0 * (2.0 * uniform() - 1.0))
                    * (uniform() < 0.6 ? 1.0 : -1.0);
            im[i] = 0.0;
        }
        if (kind >= 1) {
            im[2] = fabs(re[2]) * (0.05 + 2.0 * uniform());
        }
        if (kind == 2) {
            im[0] = fabs(re[0]) * (0.05 + 2.0 * uniform());
        }
        if (close < 7) {
            gap = gaps[close];
            if (im[0] > 0.0) {
                im[0] = fabs(re[0]) * gap; /* a pair as close to the real axis */
            } else {
                re[1] = re[0] * (1.0 + gap);
            }
        }
        /* coefficients: (s - re0)(s - re1) or the pair's s^2 - 2 re0 s + re0^2 + im0^2, times
         * the same for roots 2, 3 */
        {
            double a[3];
            double b[3];
            a[0] = 1.0;
            a[1] = (im[0] > 0.0) ? -2.0 * re[0] : -(re[0] + re[1]);
            a[2] = (im[0] > 0.0) ? re[0] * re[0] + im[0] * im[0] : re[0] * re[1];
            b[0] = 1.0;
            b[1] = (im[2] > 0.0) ? -2.0 * re[2] : -(re[2] + re[3]);
            b[2] = (im[2] > 0.0) ? re[2] * re[2] + im[2] * im[2] : re[2] * re[3];
            p.quartic[0] = 1.0;
            p.quartic[1] = a[1] + b[1];
            p.quartic[2] = a[2] + a[1] * b[1] + b[2];
            p.quartic[3] = a[1] * b[2] + a[2] * b[1];
            p.quartic[4] = a[2] * b[2];
        }
        for (i = 0; i < 4; ++i) {
            const int real = (i < 2) ? !(im[0] > 0.0) : !(im[2] > 0.0);
            if (real && re[i] > 0.0) {
                want[nwant] = re[i];
                ++nwant;
            }
        }
        for (i = 1; i < nwant; ++i) { /* ascending */
            for (j = i; j > 0 && want[j - 1] > want[j]; --j) {
                const double x = want[j];
                want[j] = want[j - 1];
                want[j - 1] = x;
            }
        }
        p.flags = QUARTIC_FREQUENCY;
        m = model_of(&p);
        if (hb_frequency_roots(&m, w, 8, &count) != HB_OK) {
            CHECK(0 && "hb_frequency_roots of a quartic");
            continue;
        }
        {
            /* every positive real root at least 1e-6 (relative) from every other root found
             * to 64 eps times its condition number; every omega found near a root: within
             * that tolerance, or, where the root has another within a relative distance g,
             * within 2 g (a candidate double root of a close pair, touching_roots()) */
            double zr[4];
            double zi[4];
            double near[4]; /* relative distance of root i to its nearest other root */
            for (i = 0; i < 4; i += 2) {
                zr[i] = re[i];
                zi[i] = im[i];
                zr[i + 1] = (im[i] > 0.0) ? re[i] : re[i + 1];
                zi[i + 1] = -im[i];
            }
            for (i = 0; i < 4; ++i) {
                near[i] = HUGE_VAL;
                for (j = 0; j < 4; ++j) {
                    if (j != i) {
                        near[i] = fmin(near[i], hypot(zr[i] - zr[j], zi[i] - zi[j])
                                                    / hypot(zr[i], zi[i]));
                    }
                }
            }
            for (i = 0; i < 4; ++i) {
                if (zi[i] == 0.0 && zr[i] > 0.0 && near[i] >= 1e-6) {
                    const double tol = 64.0 * DBL_EPSILON * condition_of(p.quartic, zr[i])
                                       + 4.0 * DBL_EPSILON;
                    int found = 0;
                    for (j = 0; j < count; ++j) {
                        found = found || (fabs(w[j] / sqrt(zr[i]) - 1.0) <= tol);
                    }
                    check(found, "quartic: a separated positive root found", __LINE__);
                }
            }
            for (j = 0; j < count; ++j) {
                int explained = 0;
                for (i = 0; i < 4; ++i) {
                    const double z = hypot(zr[i], zi[i]);
                    const double tol = 64.0 * DBL_EPSILON * condition_of(p.quartic, z)
                                       + 4.0 * DBL_EPSILON;
                    const double dist = hypot(w[j] * w[j] - zr[i], zi[i]) / z;
                    explained = explained || (dist <= fmax(2.0 * tol, 2.0 * near[i]));
                }
                check(explained, "quartic: every omega found near a root", __LINE__);
                if (j > 0) {
                    check(w[j] > w[j - 1], "quartic: omega ascending", __LINE__);
                }
            }
        }
        if (g_fail > failures_before + 20) {
            break; /* enough lines */
        }
    }
}

static void test_zero_delay(void)
{
    static const double cases[][4] = {
        /* m2, c, a, b */
        {1.0, 0.5, 1.0, 2.0},   /* c0 > 0, c1 > 0: 0 */
        {1.0, -0.5, 1.0, 2.0},  /* c1 < 0: 2 */
        {2.0, 0.3, 1.0, -3.0},  /* c0 < 0: 1 */
        {1.0, -0.5, 1.0, -1.0}, /* c0 == 0, c1 < 0: 1 */
        {1.0, 0.5, 1.0, -1.0},  /* c0 == 0, c1 > 0: 0 */
        {1.0, 0.0, 1.0, 0.5},   /* c1 == 0 < c0, Re d lambda/d tau = b/2 > 0: 2 */
        {1.0, 0.0, 1.0, -0.5},  /* c1 == 0 < c0, b < 0: 0 */
        {3.0, 0.0, 2.0, 1.0},   /* the same with c2 = 3: 2 */
    };
    static const int want[] = {0, 2, 1, 1, 0, 2, 0, 2};
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        test_params p = params_of(cases[i][0], cases[i][1], cases[i][2], cases[i][3]);
        hb_model m = model_of(&p);
        int count = SENTINEL_INT;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_OK);
        CHECK_INT(count, want[i]);
        CHECK_INT(exact_zero_delay(&p), want[i]);
    }
    {
        test_params p = params_of(0.0, 0.5, 1.0, 2.0);
        hb_model m = model_of(&p);
        int count = SENTINEL_INT;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_INVALID_PARAMETER);
        p.m2 = -1.0;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_INVALID_PARAMETER);
        p.m2 = NAN;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_INVALID_PARAMETER);
        p.m2 = 1.0;
        p.flags = NAN_ZERO_DELAY;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_NONFINITE);
        p.flags = FAIL_ZERO_DELAY;
        p.fail_status = HB_NO_SOLUTION;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_NO_SOLUTION);
        /* the sensitivity is asked only when c1 == 0 < c0 */
        p.flags = FAIL_SENSITIVITY;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_OK);
        CHECK_INT(count, 0);
        count = SENTINEL_INT;
        p.c = 0.0;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_NO_SOLUTION);
        p.flags = NAN_SENSITIVITY;
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &count), HB_NONFINITE);
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, NULL), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(NULL, &count), HB_INVALID_ARGUMENT);
        CHECK_INT(count, SENTINEL_INT);
    }
}

/* ---------------------------------------------------------------------------------- */
/* crossings, critical delay, unstable-root count                                       */
/* ---------------------------------------------------------------------------------- */

static hb_crossing g_got[MAX_EXPECTED];
static hb_crossing g_want[MAX_EXPECTED];

/* crossings of p up to tau_max against the analytic list; returns how many */
static int compare_crossings(const test_params *p, double tau_max, int line)
{
    const hb_model m = model_of(p);
    const int nwant = exact_crossings(p, tau_max, g_want, MAX_EXPECTED);
    int count = SENTINEL_INT;
    int i;
    int bad = 0;
    const hb_status st = hb_crossings(&m, tau_max, g_got, MAX_EXPECTED, &count);
    check_status(st, HB_OK, "hb_crossings", line);
    check_int(count, nwant, "crossing count", line);
    if (st != HB_OK || count != nwant) {
        return 0;
    }
    for (i = 0; i < count; ++i) {
        const hb_crossing *g = &g_got[i];
        const hb_crossing *w = &g_want[i];
        bad += !(fabs(g->tau - w->tau) <= 1e-9 * (1.0 + w->tau));
        bad += !(fabs(g->omega - w->omega) <= 1e-9 * w->omega);
        bad += g->direction != w->direction;
        bad += g->branch != w->branch;
        bad += g->direction != ((g->re_dlambda_dtau > 0.0) - (g->re_dlambda_dtau < 0.0));
        bad += i > 0 && !(g->tau >= g_got[i - 1].tau);
        if (bad != 0) {
            printf("  crossing %d: tau %.17g (want %.17g) omega %.17g (want %.17g) "
                   "direction %d (want %d) branch %d (want %d)\n",
                   i, g->tau, w->tau, g->omega, w->omega, g->direction, w->direction,
                   g->branch, w->branch);
            break;
        }
    }
    check(bad == 0, "every crossing equals the analytic one", line);
    return count;
}

/* unstable-root counts between the crossings: hb_unstable_root_count = analytic = walk */
static void compare_counts(const test_params *p, double tau_max, int line)
{
    const hb_model m = model_of(p);
    int n_walk = exact_zero_delay(p);
    int count = SENTINEL_INT;
    int i;
    int bad = 0;
    const int n = compare_crossings(p, tau_max, line);
    for (i = 0; i <= n; ++i) {
        /* a point between crossing i - 1 and i (between the last one and tau_max) */
        const double lo = i == 0 ? 0.0 : g_got[i - 1].tau;
        const double hi = i == n ? tau_max : g_got[i].tau;
        const double tau = 0.5 * (lo + hi);
        if (i > 0) {
            n_walk += 2 * g_got[i - 1].direction;
        }
        if (!(hi - lo > 1e-6) || !(tau > 0.0)) {
            continue; /* simultaneous crossings: no point between */
        }
        if (hb_unstable_root_count(&m, tau, &count) != HB_OK || count != n_walk
            || count != exact_unstable(p, tau)) {
            printf("  tau %.17g: count %d, walk %d, analytic %d\n", tau, count, n_walk,
                   exact_unstable(p, tau));
            ++bad;
        }
    }
    check(bad == 0, "unstable-root counts between crossings", line);
}

static void test_crossings(void)
{
    /* A: one frequency, destabilising, stable at tau = 0 */
    test_params pa = params_of(1.0, 0.5, 1.0, 2.0);
    /* B: two frequencies (s = 3.75 stabilising, s = 4 destabilising): stability switches */
    test_params pb = params_of(1.0, 0.5, 4.0, 1.0);
    /* C: unstable at tau = 0 (one real root), c2 = 2 */
    test_params pc = params_of(2.0, 0.3, 1.0, -3.0);
    /* D: two unstable roots at tau = 0 (c < 0); stabilised, then destabilised */
    test_params pd = params_of(1.0, -0.5, 4.0, 1.0);
    /* E: a factor s in the frequency polynomial */
    test_params pe = params_of(1.0, 0.5, 1.0, 1.0);
    /* F: no crossing frequency */
    test_params pf = params_of(1.0, 3.0, 1.0, 0.5);
    hb_crossing x;
    hb_model m;
    int count;
    int i;

    compare_counts(&pa, 60.0, __LINE__);
    compare_counts(&pb, 120.0, __LINE__);
    compare_counts(&pc, 60.0, __LINE__);
    compare_counts(&pd, 120.0, __LINE__);
    compare_counts(&pe, 60.0, __LINE__);
    compare_counts(&pf, 60.0, __LINE__);

    /* B, first crossing: omega = 2, cos theta = 0, sin theta = 1: tau = pi/4 */
    m = model_of(&pb);
    CHECK_STATUS(hb_critical_delay(&m, 100.0, &x), HB_OK);
    CHECK_NEAR(x.tau, 0.25 * PI, 1e-12);
    CHECK_NEAR(x.omega, 2.0, 1e-12);
    CHECK_INT(x.direction, 1);
    CHECK_INT(x.branch, 0);
    /* A: tau_c = theta / omega */
    {
        exact_branch b[4];
        CHECK_INT(exact_branches(&pa, b), 1);
        m = model_of(&pa);
        CHECK_STATUS(hb_critical_delay(&m, 100.0, &x), HB_OK);
        CHECK_NEAR(x.tau, b[0].theta / b[0].omega, 1e-12);
        CHECK_NEAR(x.omega, b[0].omega, 1e-12);
        /* below tau_c: none; the output untouched */
        fill_crossings(&x, 1);
        CHECK_STATUS(hb_critical_delay(&m, 0.99 * b[0].theta / b[0].omega, &x),
                     HB_NO_CROSSING);
        CHECK(is_sentinel(&x));
    }
    /* the first instability with its zero-delay count: the same crossing, the same count */
    {
        hb_crossing y;
        int n0 = SENTINEL_INT;
        int n0_direct = SENTINEL_INT;
        m = model_of(&pb);
        CHECK_STATUS(hb_critical_delay(&m, 100.0, &x), HB_OK);
        CHECK_STATUS(hb_first_instability(&m, 100.0, &y, &n0), HB_OK);
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&m, &n0_direct), HB_OK);
        CHECK(memcmp(&x, &y, sizeof x) == 0);
        CHECK_INT(n0, n0_direct);
        CHECK_INT(n0, exact_zero_delay(&pb));
        CHECK_STATUS(hb_first_instability(&m, 100.0, &y, NULL), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_first_instability(&m, 100.0, NULL, &n0), HB_INVALID_ARGUMENT);
        m = model_of(&pd); /* two unstable roots at tau = 0 */
        n0 = SENTINEL_INT;
        CHECK_STATUS(hb_first_instability(&m, 100.0, &y, &n0), HB_OK);
        CHECK_INT(n0, 2);
        m = model_of(&pf); /* no crossing: nothing written */
        n0 = SENTINEL_INT;
        CHECK_STATUS(hb_first_instability(&m, 100.0, &y, &n0), HB_NO_CROSSING);
        CHECK_INT(n0, SENTINEL_INT);
    }
    /* D: the first crossing stabilises (2 -> 0), the second destabilises: tau_c = 3 pi / 4 */
    m = model_of(&pd);
    CHECK_STATUS(hb_crossings(&m, 3.0, g_got, MAX_EXPECTED, &count), HB_OK);
    CHECK_INT(count, 2);
    CHECK_INT(g_got[0].direction, -1);
    CHECK_STATUS(hb_critical_delay(&m, 100.0, &x), HB_OK);
    CHECK_NEAR(x.tau, 0.75 * PI, 1e-12);
    CHECK_INT(x.direction, 1);
    /* C: unstable from tau = 0 on, more and more: no loss of stability */
    m = model_of(&pc);
    CHECK_STATUS(hb_critical_delay(&m, 100.0, &x), HB_NO_CROSSING);
    m = model_of(&pf);
    CHECK_STATUS(hb_critical_delay(&m, 100.0, &x), HB_NO_CROSSING);
    count = SENTINEL_INT;
    CHECK_STATUS(hb_unstable_root_count(&m, 1e6, &count), HB_OK);
    CHECK_INT(count, 0);

    /* spurious roots of the elimination, a leading zero, scaled E1, a close pair of E1
     * roots, E1 undefined at the spurious frequency: the same crossings */
    {
        test_params v = pb;
        v.s_spurious = 2.5;
        v.spurious_x = 1;
        v.x_spurious = 0.3;
        compare_counts(&v, 120.0, __LINE__);
        v.x_spurious = -1.0;
        v.leading_zero = 1;
        v.e_scale = 1e-200;
        compare_counts(&v, 120.0, __LINE__);
        v.e_scale = 1e200;
        v.flags = FAIL_ELIMINATION_AT_SPURIOUS;
        compare_counts(&v, 120.0, __LINE__);
        v = pa;
        v.spurious_x = 2;
        compare_counts(&v, 60.0, __LINE__);
        v = pd;
        v.spurious_x = 1;
        v.x_spurious = 1.0;
        v.f_scale = 0.125;
        v.s_spurious = 10.0;
        compare_counts(&v, 120.0, __LINE__);
    }

    /* too small a buffer: the first ones, the full count, the rest untouched */
    m = model_of(&pb);
    {
        const int n = exact_crossings(&pb, 60.0, g_want, MAX_EXPECTED);
        fill_crossings(g_got, 4);
        count = SENTINEL_INT;
        CHECK_STATUS(hb_crossings(&m, 60.0, g_got, 2, &count), HB_BUFFER_TOO_SMALL);
        CHECK_INT(count, n);
        CHECK_NEAR(g_got[0].tau, g_want[0].tau, 1e-12);
        CHECK_NEAR(g_got[1].tau, g_want[1].tau, 1e-12);
        CHECK(is_sentinel(&g_got[2]));
        count = SENTINEL_INT;
        CHECK_STATUS(hb_crossings(&m, 60.0, NULL, 0, &count), HB_BUFFER_TOO_SMALL);
        CHECK_INT(count, n);
        count = SENTINEL_INT;
        CHECK_STATUS(hb_crossings(&m, 0.5, NULL, 0, &count), HB_OK); /* none below pi/4 */
        CHECK_INT(count, 0);
    }

    /* invalid arguments: nothing written */
    fill_crossings(g_got, 2);
    count = SENTINEL_INT;
    {
        static const double bad_tau[] = {0.0, -1.0, -0.0, NAN, INFINITY, -INFINITY};
        size_t j;
        for (j = 0; j < sizeof bad_tau / sizeof bad_tau[0]; ++j) {
            CHECK_STATUS(hb_crossings(&m, bad_tau[j], g_got, 2, &count), HB_INVALID_ARGUMENT);
            CHECK_STATUS(hb_critical_delay(&m, bad_tau[j], &g_got[0]), HB_INVALID_ARGUMENT);
            CHECK_STATUS(hb_unstable_root_count(&m, bad_tau[j], &count), HB_INVALID_ARGUMENT);
        }
    }
    CHECK_STATUS(hb_crossings(NULL, 1.0, g_got, 2, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_crossings(&m, 1.0, NULL, 2, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_crossings(&m, 1.0, g_got, -1, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_crossings(&m, 1.0, g_got, 2, NULL), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_critical_delay(NULL, 1.0, &g_got[0]), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_critical_delay(&m, 1.0, NULL), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_unstable_root_count(NULL, 1.0, &count), HB_INVALID_ARGUMENT);
    CHECK_STATUS(hb_unstable_root_count(&m, 1.0, NULL), HB_INVALID_ARGUMENT);
    CHECK(is_sentinel(&g_got[0]) && is_sentinel(&g_got[1]) && count == SENTINEL_INT);

    /* malformed models */
    for (i = 0; i < 9; ++i) {
        hb_model bad = model_of(&pb);
        double w[4];
        switch (i) {
        case 0: bad.frequency_coefficients = NULL; break;
        case 1: bad.elimination_coefficients = NULL; break;
        case 2: bad.on_axis = NULL; break;
        case 3: bad.root_sensitivity = NULL; break;
        case 4: bad.zero_delay = NULL; break;
        case 5: bad.frequency_degree = 5; break;
        case 6: bad.frequency_degree = 0; break;
        case 7: bad.frequency_degree = 2 * HB_MAX_DEGREE + 2; break;
        default: bad.elimination_degree = i == 8 ? 0 : HB_MAX_DEGREE + 1; break;
        }
        CHECK_STATUS(hb_crossings(&bad, 10.0, g_got, 2, &count), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_critical_delay(&bad, 10.0, &g_got[0]), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_unstable_root_count(&bad, 10.0, &count), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_unstable_roots_at_zero_delay(&bad, &count), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_frequency_roots(&bad, w, 4, &count), HB_INVALID_ARGUMENT);
    }
    {
        hb_model bad = model_of(&pb);
        double w[4];
        bad.axis_polynomials = NULL;
        CHECK_STATUS(hb_crossings(&bad, 10.0, g_got, 2, &count), HB_INVALID_ARGUMENT);
        CHECK_STATUS(hb_frequency_roots(&bad, w, 4, &count), HB_INVALID_ARGUMENT);
    }
    {
        hb_model bad = model_of(&pb);
        bad.elimination_degree = HB_MAX_DEGREE + 1;
        CHECK_STATUS(hb_crossings(&bad, 10.0, g_got, 2, &count), HB_INVALID_ARGUMENT);
    }
    CHECK(is_sentinel(&g_got[0]) && is_sentinel(&g_got[1]) && count == SENTINEL_INT);

    /* callback failures are passed on, except E1 (skipped) and on_axis (rejected) */
    {
        test_params v = pb;
        const hb_model mv = model_of(&v);
        static const int flags[] = {FAIL_FREQUENCY, FAIL_ZERO_DELAY, FAIL_SENSITIVITY,
                                    NAN_FREQUENCY, NAN_ZERO_DELAY, NAN_SENSITIVITY,
                                    ZERO_LEAD_FREQUENCY};
        static const hb_status want[] = {HB_NO_SOLUTION, HB_NO_SOLUTION, HB_NO_SOLUTION,
                                         HB_NONFINITE, HB_NONFINITE, HB_NONFINITE,
                                         HB_NONFINITE};
        size_t j;
        v.fail_status = HB_NO_SOLUTION;
        for (j = 0; j < sizeof flags / sizeof flags[0]; ++j) {
            v.flags = flags[j];
            count = SENTINEL_INT;
            CHECK_STATUS(hb_crossings(&mv, 10.0, g_got, 2, &count), want[j]);
            CHECK_INT(count, SENTINEL_INT);
            CHECK_STATUS(hb_critical_delay(&mv, 10.0, &x), want[j]);
            CHECK_STATUS(hb_unstable_root_count(&mv, 10.0, &count), want[j]);
            CHECK_INT(count, SENTINEL_INT);
        }
        /* below the first crossing no sensitivity is needed */
        v.flags = FAIL_SENSITIVITY;
        CHECK_STATUS(hb_unstable_root_count(&mv, 0.5, &count), HB_OK);
        CHECK_INT(count, 0);
        CHECK_STATUS(hb_crossings(&mv, 0.5, g_got, 2, &count), HB_OK);
        CHECK_INT(count, 0);
        v.flags = FAIL_ELIMINATION;
        CHECK_STATUS(hb_crossings(&mv, 10.0, g_got, 2, &count), HB_OK);
        CHECK_INT(count, 0);
        CHECK_STATUS(hb_critical_delay(&mv, 10.0, &x), HB_NO_CROSSING);
        CHECK_STATUS(hb_unstable_root_count(&mv, 10.0, &count), HB_OK);
        CHECK_INT(count, 0);
        v.flags = NAN_ELIMINATION;
        CHECK_STATUS(hb_crossings(&mv, 10.0, g_got, 2, &count), HB_OK);
        CHECK_INT(count, 0);
        v.flags = FAIL_ON_AXIS;
        CHECK_STATUS(hb_crossings(&mv, 10.0, g_got, 2, &count), HB_OK);
        CHECK_INT(count, 0);
        CHECK_STATUS(hb_critical_delay(&mv, 10.0, &x), HB_NO_CROSSING);
        v.flags = 0;
        v.m2 = -1.0; /* zero_delay: c2 < 0 */
        CHECK_STATUS(hb_critical_delay(&mv, 10.0, &x), HB_INVALID_PARAMETER);
    }
}

/* the bounds: HB_MAX_CROSSINGS on the walk, on one branch's count and on the int count */
/* The phase from the delay polynomial (one root on the unit circle, no E1): the same
 * crossings and counts as the analytic ones; E1 is used only where that phase fails. */
static void test_delay_polynomial(void)
{
    static const double cases[][4] = {
        {1.0, 0.5, 1.0, 2.0}, {1.0, 0.5, 4.0, 1.0}, {2.0, 0.3, 1.0, -3.0},
        {1.0, -0.5, 4.0, 1.0}, {1.0, 0.5, 1.0, 1.0}, {1.0, 3.0, 1.0, 0.5}};
    int i;
    for (i = 0; i < (int)(sizeof cases / sizeof cases[0]); ++i) {
        test_params p = params_of(cases[i][0], cases[i][1], cases[i][2], cases[i][3]);
        p.flags = WITH_DELAY_POLYNOMIAL;
        g_elimination_calls = 0;
        compare_counts(&p, 120.0, __LINE__);
        /* every crossing frequency had its phase from the delay polynomial */
        CHECK_INT((int)g_elimination_calls, 0);
        /* the delay polynomial failing or non-finite: E1 gives the same crossings */
        p.flags = WITH_DELAY_POLYNOMIAL | FAIL_DELAY;
        g_elimination_calls = 0;
        compare_counts(&p, 120.0, __LINE__);
        CHECK(g_elimination_calls > 0 || i == 5);
        p.flags = WITH_DELAY_POLYNOMIAL | NAN_DELAY;
        compare_counts(&p, 120.0, __LINE__);
    }
    {
        /* a spurious frequency (no root of D there: |z| != 1): E1 is asked, and rejects it */
        test_params v = params_of(1.0, 0.5, 4.0, 1.0);
        hb_model m;
        v.s_spurious = 2.5;
        v.flags = WITH_DELAY_POLYNOMIAL;
        g_elimination_calls = 0;
        compare_counts(&v, 120.0, __LINE__);
        CHECK(g_elimination_calls > 0);
        /* a delay degree out of range is a malformed model, only with the callback */
        m = model_of(&v);
        m.delay_degree = 0;
        {
            hb_crossing x;
            CHECK_STATUS(hb_critical_delay(&m, 10.0, &x), HB_INVALID_ARGUMENT);
            m.delay_coefficients = NULL;
            CHECK_STATUS(hb_critical_delay(&m, 10.0, &x), HB_OK);
        }
    }
}

static void test_limits(void)
{
    test_params pa = params_of(1.0, 0.5, 1.0, 2.0);
    hb_model m = model_of(&pa);
    hb_crossing x;
    int count;
    static const double huge_tau[] = {1e12, 1e300, DBL_MAX}; /* > 1e9 crossings */
    size_t j;
    for (j = 0; j < sizeof huge_tau / sizeof huge_tau[0]; ++j) {
        count = SENTINEL_INT;
        CHECK_STATUS(hb_unstable_root_count(&m, huge_tau[j], &count), HB_LIMIT_REACHED);
        CHECK_INT(count, SENTINEL_INT);
    }
    /* a moderately large tau: counted, not walked */
    count = SENTINEL_INT;
    CHECK_STATUS(hb_unstable_root_count(&m, 1e4, &count), HB_OK);
    CHECK_INT(count, exact_unstable(&pa, 1e4));
#if !BIG_LIMIT
    /* the walk stops after HB_MAX_CROSSINGS crossings; the first ones are in the buffer */
    {
        const int n = exact_crossings(&pa, 1e3, g_want, 16);
        fill_crossings(g_got, 17);
        count = SENTINEL_INT;
        CHECK_STATUS(hb_crossings(&m, 1e9, g_got, 16, &count), HB_LIMIT_REACHED);
        CHECK_INT(count, HB_MAX_CROSSINGS);
        CHECK_INT(n, 16);
        CHECK_NEAR(g_got[0].tau, g_want[0].tau, 1e-12);
        CHECK_NEAR(g_got[15].tau, g_want[15].tau, 1e-11);
        CHECK(is_sentinel(&g_got[16]));
    }
    /* the walk takes the roots tau_k = (theta + 2 pi k)/omega of a polished branch as they
     * are (D depends on tau only through lambda tau): D is not evaluated again, so a model
     * that broke that property above tau = 50 changes nothing */
    {
        test_params v = pa;
        const hb_model mv = model_of(&v);
        const int n = exact_crossings(&pa, 1e3, g_want, MAX_EXPECTED);
        v.reject_above = 50.0;
        count = SENTINEL_INT;
        CHECK_STATUS(hb_crossings(&mv, 1e3, g_got, MAX_EXPECTED, &count), HB_OK);
        CHECK_INT(count, n);
        CHECK_NEAR(g_got[n - 1].tau, g_want[n - 1].tau, 1e-11);
    }
    /* a full buffer ends the walk: the rest is counted per branch, not walked (the old walk
     * went on to tau_max, or to HB_MAX_CROSSINGS) */
    {
        const int n = exact_crossings(&pa, 1e3, g_want, MAX_EXPECTED);
        fill_crossings(g_got, 17);
        count = SENTINEL_INT;
        g_sensitivity_calls = 0;
        CHECK_STATUS(hb_crossings(&m, 1e3, g_got, 16, &count), HB_BUFFER_TOO_SMALL);
        CHECK(n > 100);
        CHECK_INT(count, n);
        CHECK(g_sensitivity_calls <= 16 + 8);
        CHECK_NEAR(g_got[15].tau, g_want[15].tau, 1e-11);
        CHECK(is_sentinel(&g_got[16]));
    }
    /* C is unstable from tau = 0+ on and every crossing destabilises: it never loses
     * stability, and the walk stops at once (the old one went on to HB_MAX_CROSSINGS and
     * returned HB_LIMIT_REACHED) */
    {
        test_params v = params_of(2.0, 0.3, 1.0, -3.0);
        const hb_model mv = model_of(&v);
        fill_crossings(&x, 1);
        g_sensitivity_calls = 0;
        CHECK_STATUS(hb_critical_delay(&mv, 1e9, &x), HB_NO_CROSSING);
        CHECK(g_sensitivity_calls < 100);
        CHECK(is_sentinel(&x));
        /* but a crossing found early ends the walk long before */
        CHECK_STATUS(hb_critical_delay(&m, 1e9, &x), HB_OK);
    }
#else
    /* 2.7e8 crossings: within the big limit, counted without a walk */
    count = SENTINEL_INT;
    CHECK_STATUS(hb_unstable_root_count(&m, 1e9, &count), HB_OK);
    CHECK_INT(count, exact_unstable(&pa, 1e9));
    /* HB_MAX_CROSSINGS = 1e9: each branch's number of k fits, their sum overflows an int */
    {
        test_params v = params_of(1.0, 0.5, 4.0, 1.0);
        const hb_model mv = model_of(&v);
        v.flags = FORCE_DESTABILISING;
        count = SENTINEL_INT;
        CHECK_STATUS(hb_unstable_root_count(&mv, 0.5e9 * PI, &count), HB_OK);
        CHECK(count > 0);
        count = SENTINEL_INT;
        CHECK_STATUS(hb_unstable_root_count(&mv, 0.6e9 * PI, &count), HB_LIMIT_REACHED);
        CHECK_INT(count, SENTINEL_INT);
        (void)x;
    }
#endif
}

static void test_messages(void)
{
    int i;
    int distinct = 1;
    for (i = 0; i <= 8; ++i) {
        const char *s = hb_status_message((hb_status)i);
        int j;
        CHECK(s != NULL && s[0] != '\0');
        for (j = 0; j < i; ++j) {
            distinct &= strcmp(s, hb_status_message((hb_status)j)) != 0;
        }
    }
    CHECK(distinct);
    CHECK(strcmp(hb_status_message((hb_status)9), "unknown status") == 0);
    CHECK(strcmp(hb_status_message((hb_status)-1), "unknown status") == 0);
}

int main(void)
{
    test_messages();
    test_real_roots();
    test_frequency_roots();
    test_quartic_frequency_roots();
    test_zero_delay();
    test_crossings();
    test_delay_polynomial();
    test_limits();
    printf("HB_MAX_CROSSINGS %d\n", (int)HB_MAX_CROSSINGS);
    printf("runtime: %d passed, %d failed\n", g_pass, g_fail);
    return g_fail == 0 ? 0 : 1;
}
