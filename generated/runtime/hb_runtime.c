/**
 * @file hb_runtime.c
 * @brief Root-finding runtime of the delayed-feedback balance models (see hb_runtime.h).
 *
 * A port of the numerics of templates/c/polynomial.jinja (real roots, Newton polishing),
 * templates/model/MODEL_roots.c.jinja (frequency roots, zero-delay count, branches, the walk
 * over the crossings, the critical delay) and the unstable-root count of
 * templates/c/balance_roots.c.jinja, generic over the model through hb_model's callbacks.
 *
 * C99; no heap, no global or static mutable state, no I/O, no recursion (the real roots of
 * a polynomial are isolated bottom-up along its chain of derivatives), every loop bounded.
 *
 * One source, two precisions: compiled as it is, the double runtime (hb_real = double, public
 * names hb_*); compiled with -DHB_FLOAT=1, the float runtime (hb_real = float, public names
 * hbf_*, f-suffixed literals through HB_K(), the f-variants of libm through HB_SQRT() etc.:
 * no double operation, it compiles with -Wdouble-promotion).  The two objects link side by
 * side.  Only the tolerances differ between the precisions (each chosen from the precision's
 * epsilon, see below).
 *
 * Exact comparisons with zero are written with is_zero() (|v| <= 0, the same truth table as
 * v == 0, NaN included) so that the file also compiles with -Wfloat-equal.
 */
#include "hb_runtime.h"

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && (__FINITE_MATH_ONLY__ > 0))
/* -ffast-math / -ffinite-math-only let the compiler assume no NaN and no infinity: every
 * isfinite() test of the inputs and results would be removed, and HB_OK would no longer mean
 * finite outputs (the crossing walk also relies on IEEE comparisons with NaN) */
#error "hb_runtime.c needs IEEE semantics: compile without -ffast-math/-ffinite-math-only"
#endif

#if (HB_MAX_DEGREE < 2) || (HB_MAX_DEGREE > 64)
#error "HB_MAX_DEGREE must be in 2 ... 64"
#endif
#if (HB_MAX_BRANCHES < 1) || (HB_MAX_BRANCHES > 2 * HB_MAX_DEGREE * HB_MAX_DEGREE)
#error "HB_MAX_BRANCHES must be in 1 ... 2 HB_MAX_DEGREE^2"
#endif
#if (HB_MAX_CROSSINGS < 1) || (HB_MAX_CROSSINGS > 1000000000)
#error "HB_MAX_CROSSINGS must be in 1 ... 1000000000"
#endif

#if defined(HB_FLOAT) && (HB_FLOAT != 0)
#if HB_MAX_CROSSINGS > 16777216
/* branch indices k are converted to float: exact only up to 2^24 */
#error "the float runtime needs HB_MAX_CROSSINGS <= 2^24"
#endif
typedef float hb_real;
#define HB_ID(name) hbf_##name
#define HB_K(x) x##f
#define HB_FABS(x) fabsf(x)
#define HB_SQRT(x) sqrtf(x)
#define HB_HYPOT(x, y) hypotf((x), (y))
#define HB_COPYSIGN(x, y) copysignf((x), (y))
#define HB_FREXP(x, e) frexpf((x), (e))
#define HB_LDEXP(x, e) ldexpf((x), (e))
#define HB_FLOOR(x) floorf(x)
#define HB_ATAN2(y, x) atan2f((y), (x))
#define HB_CBRT(x) cbrtf(x)
#define HB_ACOS(x) acosf(x)
#define HB_COS(x) cosf(x)
#define HB_REAL_MIN FLT_MIN
#define HB_REAL_MAX FLT_MAX
#define HB_EPSILON FLT_EPSILON
#define HB_MAX_EXP FLT_MAX_EXP
/* Tolerances of the float runtime, from FLT_EPSILON = 1.19e-7 (the double ones below are
 * the same tests at DBL_EPSILON = 2.2e-16): */
/* |D| after polishing, times (1 + omega^2): about 840 ulp of the terms of D */
#define HB_RESIDUAL 1e-4f
/* a Newton step below this (relative) ends the iteration: 3 sqrt(FLT_EPSILON), its square
 * is below the rounding */
#define HB_NEWTON_STEP 1e-3f
/* a Halley step below this (relative) ends the root isolation's iteration: its cube, 1.2e-7,
 * is at the rounding, and the last Newton correction takes it below */
#define HB_HALLEY_STEP 5e-3f
/* the same for the roots of the derivatives (the ends of the monotone pieces): its cube, 1e-6,
 * times the step is below the rounding after the last correction */
#define HB_CRITICAL_STEP 1e-2f
/* 8400 eps: |x| above 1 + this is no cosine (and |z| = 1 within it) */
#define HB_COSINE_SLACK 1e-3f
/* 84 eps: the same branch */
#define HB_DUPLICATE 1e-5f
/* a candidate within about 1e-3 (relative) of a root */
#define HB_CANDIDATE 1e-3f
/* 840 eps: a degenerate Schur-Cohn reduction */
#define HB_DEGENERATE 1e-4f
/* a crossing below FLT_MIN needs |Re d lambda/d tau| > 4e17 above this */
#define HB_TINY_DAMPING 1e-20f
/* 20 ulp of 2 pi */
#define HB_FULL_TURN 1e-5f
/* 4 eps: |D(i omega)| at rounding level */
#define HB_ROUNDING 5e-7f
/* 84 eps: a critical point of the frequency polynomial near zero */
#define HB_TOUCH 1e-5f
/* 3 sqrt(eps): rounding splits a double root by about sqrt(eps) */
#define HB_TOUCH_NEAR 1e-3f
/* the largest step of the crossing polish (relative): clustered roots of the frequency
 * polynomial are found only to about 1e-2 in float (rounding errors of the coefficients of
 * their size), while the crossing on D is well conditioned */
#define HB_POLISH_STEP 2e-2f
/* whether the branches are checked against the zeros of the delay polynomial inside the unit
 * circle (check_frequencies()) */
#define HB_CHECK_FREQUENCIES 1
/* relative distance from a branch frequency at which the delay polynomial's zeros inside the
 * unit circle are counted, and the width to which a missed crossing frequency is bisected */
#define HB_SEPARATE 1e-3f
/* 64 eps: the rounding level of |a_0|^2 - |a_N|^2 in a Schur-Cohn step of the count */
#define HB_COUNT_ROUNDING 8e-6f
/* the closed-form quartic (quartic_roots()) decides only where the discriminant of each
 * quadratic factor is above this times its size (real roots apart by about 3 % of their
 * size, a complex pair as far from the real axis), where the resolvent's root is as far from
 * zero and from a double root (HB_QUARTIC_WELL), and where shifting the quartic to its
 * centroid cancels less than HB_QUARTIC_CANCEL (one digit of the float's seven): the errors
 * of the factors, about 1e-6, stay far inside the separation */
#define HB_QUARTIC_SEPARATE 1e-3f
#define HB_QUARTIC_WELL 1e-3f
#define HB_QUARTIC_CANCEL 1e1f
/* whether a quartic frequency polynomial is solved in closed form first: not in float, where
 * the closed form decides too few of the paper's points (12 % of the benchmark's: its
 * separation and the touching bound at FLT_EPSILON) to pay for its attempts */
#define HB_QUARTIC_CLOSED_FORM 0
#else
typedef double hb_real;
#define HB_ID(name) hb_##name
#define HB_K(x) x
#define HB_FABS(x) fabs(x)
#define HB_SQRT(x) sqrt(x)
#define HB_HYPOT(x, y) hypot((x), (y))
#define HB_COPYSIGN(x, y) copysign((x), (y))
#define HB_FREXP(x, e) frexp((x), (e))
#define HB_LDEXP(x, e) ldexp((x), (e))
#define HB_FLOOR(x) floor(x)
#define HB_ATAN2(y, x) atan2((y), (x))
#define HB_CBRT(x) cbrt(x)
#define HB_ACOS(x) acos(x)
#define HB_COS(x) cos(x)
#define HB_REAL_MIN DBL_MIN
#define HB_REAL_MAX DBL_MAX
#define HB_EPSILON DBL_EPSILON
#define HB_MAX_EXP DBL_MAX_EXP
/* |D(i omega; tau)| after polishing is at most this times (1 + omega^2) at a crossing */
#define HB_RESIDUAL 1e-9
/* a Newton step below this (relative) leaves an error of order its square */
#define HB_NEWTON_STEP 1e-8
/* a Halley step below this (relative) leaves an error of order its cube (1e-15), which the
 * last Newton correction of the root isolation takes below the rounding */
#define HB_HALLEY_STEP 1e-5
/* the same for the roots of the derivatives, the ends of the monotone pieces of the
 * polynomial: its cube times this (about 1e-12 relative after the last correction) moves the
 * value of the polynomial at such a critical point c by about c''(c) 1e-24 c^2, below its
 * rounding; every root is still found to full precision from its piece */
#define HB_CRITICAL_STEP 1e-3
/* a root x of E1 with |x| above 1 + this is no cosine */
#define HB_COSINE_SLACK 1e-6
/* branches closer than this (relative in omega, absolute in theta) are one */
#define HB_DUPLICATE 1e-9
/* a candidate (omega, tau) is polished only if |D| <= HB_CANDIDATE times the change of D
 * that a relative error of 1 in omega and tau would make (|D_omega| omega + |D_tau| tau): a
 * candidate within about 1e-5 of a root; the others are roots of the elimination only */
#define HB_CANDIDATE 1e-5
/* a Schur-Cohn reduction of D(i omega) in z is degenerate (two or more roots on the unit
 * circle, or rounding only) if its largest coefficient is below this times the size of the
 * products it is the difference of */
#define HB_DEGENERATE 1e-6
/* the zero-delay count looks for a crossing below DBL_MIN only if |c1| is below this times
 * c2 (above it, such a crossing needs |Re d lambda/d tau| > 2e107) */
#define HB_TINY_DAMPING 1e-200
/* a phase within this of 2 pi is 0 (rounding of a phase just below zero) */
#define HB_FULL_TURN 1e-12
/* a phase from the delay polynomial at which |D(i omega)| is below this times the sum of
 * the moduli of its terms is a root to rounding: it needs no Newton polish */
#define HB_ROUNDING 1e-15
/* a critical point c of the frequency polynomial p with |p(c)| <= HB_TOUCH sum |p_i c^i| is a
 * candidate root too: a double root (p a perfect square, as with no foot-pressure feedback)
 * has no sign change, and rounding decides whether it shows as two close roots or none */
#define HB_TOUCH 1e-10
/* ... unless a root lies within this relative distance of it already */
#define HB_TOUCH_NEAR 1e-6
/* the largest step of the crossing polish (relative) */
#define HB_POLISH_STEP 1e-3
/* the double runtime does not check its branches against the delay polynomial (the check
 * is the float build's; in double it is off, so that the double results stay as they were) */
#define HB_CHECK_FREQUENCIES 0
#define HB_SEPARATE 1e-8
#define HB_COUNT_ROUNDING 1e-14
/* the closed-form quartic (quartic_roots()) decides only where the discriminant of each
 * quadratic factor is above this times its size (real roots apart by about 3e-4 of their
 * size, a complex pair as far from the real axis: three orders of magnitude above the
 * double roots that touching_roots() looks for, which stay the general isolation's), where
 * the resolvent's root is at least HB_QUARTIC_WELL (relative) from zero and from a double
 * root (its error then at most 1e-12), and where shifting the quartic to its centroid cancels
 * less than HB_QUARTIC_CANCEL (five digits of the sixteen): the factors are then known to
 * about 1e-11, four orders of magnitude inside the separation */
#define HB_QUARTIC_SEPARATE 1e-7
#define HB_QUARTIC_WELL 1e-3
#define HB_QUARTIC_CANCEL 1e5
/* whether a quartic frequency polynomial is solved in closed form first (quartic_roots()) */
#define HB_QUARTIC_CLOSED_FORM 1
#endif

#define HB_TWO_PI HB_K(6.28318530717958647692528676655900577)
#if (HB_BRACKET_ITERATIONS < 1) || (HB_BRACKET_ITERATIONS > 100000)
#error "HB_BRACKET_ITERATIONS must be in 1 ... 100000"
#endif
#if (HB_POLISH_ITERATIONS < 1) || (HB_POLISH_ITERATIONS > 1000)
#error "HB_POLISH_ITERATIONS must be in 1 ... 1000"
#endif
/* upper end of the scaled frequency polynomial's interval (roots have |u| <= 1; the margin
 * guards rounding), and half-width of E1's interval around [-1, 1] */
#define HB_ROOT_MARGIN HB_K(1.0625)
/* Newton steps of the closed-form quartic's polish of one root (quadratic convergence from
 * an estimate within 1e-4: three steps; more, and the general isolation decides) */
#define HB_QUARTIC_NEWTON 6

/* ------------------------------------------------------------------------------------ */
/* small helpers                                                                          */
/* ------------------------------------------------------------------------------------ */

/* v == 0.0 (false for NaN), without an equality comparison of doubles: one comparison */
static bool is_zero(hb_real v)
{
    return HB_FABS(v) <= HB_K(0.0);
}

/* |re + i im|: sqrt of the sum of squares where that neither overflows nor underflows (a
 * few instructions), hypot() otherwise */
static hb_real modulus(hb_real re, hb_real im)
{
    const hb_real sq = re * re + im * im;
    return ((sq >= HB_REAL_MIN) && (sq <= HB_REAL_MAX)) ? HB_SQRT(sq) : HB_HYPOT(re, im);
}

/* -1, 0 or +1 (0 for NaN) */
static int sign_of(hb_real v)
{
    return (v > HB_K(0.0)) - (v < HB_K(0.0));
}

/* every callback present, degrees in range, every possible branch fits the branch table */
static bool model_is_valid(const HB_ID(model) *m)
{
    return (m != NULL) && (m->frequency_coefficients != NULL)
           && (m->elimination_coefficients != NULL) && (m->axis_polynomials != NULL)
           && (m->on_axis != NULL)
           && (m->root_sensitivity != NULL) && (m->zero_delay != NULL)
           && (m->frequency_degree >= 2) && (m->frequency_degree <= 2 * HB_MAX_DEGREE)
           && ((m->frequency_degree % 2) == 0) && (m->elimination_degree >= 1)
           && (m->elimination_degree <= HB_MAX_DEGREE)
           && (m->frequency_degree * m->elimination_degree <= HB_MAX_BRANCHES)
           && ((m->delay_coefficients == NULL)
               || ((m->delay_degree >= 1) && (m->delay_degree <= HB_MAX_DEGREE)));
}

const char *HB_ID(status_message)(hb_status status)
{
    const char *message;
    switch (status) {
    case HB_OK:
        message = "success; every output is finite";
        break;
    case HB_INVALID_ARGUMENT:
        message = "a NULL pointer, a malformed model, or a scalar argument outside its domain";
        break;
    case HB_INVALID_PARAMETER:
        message = "the model's parameters have no meaning";
        break;
    case HB_NONFINITE:
        message = "a result overflowed or is undefined at this point";
        break;
    case HB_NO_SOLUTION:
        message = "the requested quantity does not exist here";
        break;
    case HB_NO_CROSSING:
        message = "no loss of stability for 0 < tau <= tau_max";
        break;
    case HB_BUFFER_TOO_SMALL:
        message = "more results than the buffer holds (count says how many)";
        break;
    case HB_LIMIT_REACHED:
        message = "a compile-time work cap was reached before the answer";
        break;
    case HB_PRECISION_LOST:
        message = "the precision does not resolve the crossing frequencies here";
        break;
    default:
        message = "unknown status";
        break;
    }
    return message;
}

static hb_status zero_delay_count(const HB_ID(model) *m, int *count);

/* ------------------------------------------------------------------------------------ */
/* real roots of a polynomial                                                             */
/* ------------------------------------------------------------------------------------ */

/* c[0] x^n + c[1] x^(n-1) + ... + c[n] by Horner's rule */
static hb_real poly_eval(const hb_real *c, int n, hb_real x)
{
    hb_real v = c[0];
    int i;
    for (i = 1; i <= n; ++i) {
        v = v * x + c[i];
    }
    return v;
}

/* |c[0]| x^n + |c[1]| x^(n-1) + ... + |c[n]| by Horner's rule: the size of the terms of c at
 * x >= 0, against which its value is judged */
static hb_real poly_size(const hb_real *c, int n, hb_real x)
{
    hb_real v = HB_FABS(c[0]);
    int i;
    for (i = 1; i <= n; ++i) {
        v = v * x + HB_FABS(c[i]);
    }
    return v;
}

/* c(x), c'(x) and c''(x)/2 together: Horner's rule for the value and the first two Taylor
 * coefficients at x (written out for the degrees 3 and 4 of the usual frequency polynomials
 * and their derivatives, the same operations in the same order as the loop) */
static hb_real poly_eval_d2(const hb_real *c, int n, hb_real x, hb_real *dv, hb_real *hv)
{
    hb_real v = c[0];
    hb_real d = HB_K(0.0);
    hb_real h = HB_K(0.0);
    int i;
    if (n == 4) {
        d = v;
        v = v * x + c[1];
        h = d;
        d = d * x + v;
        v = v * x + c[2];
        h = h * x + d;
        d = d * x + v;
        v = v * x + c[3];
        h = h * x + d;
        d = d * x + v;
        v = v * x + c[4];
    } else if (n == 3) {
        d = v;
        v = v * x + c[1];
        h = d;
        d = d * x + v;
        v = v * x + c[2];
        h = h * x + d;
        d = d * x + v;
        v = v * x + c[3];
    } else {
        for (i = 1; i <= n; ++i) {
            h = h * x + d;
            d = d * x + v;
            v = v * x + c[i];
        }
    }
    *dv = d;
    *hv = h;
    return v;
}

/* The root of c in (lo, hi), where c(lo) = flo and c(hi) = fhi have opposite signs: Halley
 * steps (Newton far from the root) kept inside the bracket,
 * bisection otherwise.  *root is written on HB_OK;
 * HB_NONFINITE if the polynomial or its derivative overflowed; HB_LIMIT_REACHED if
 * HB_BRACKET_ITERATIONS steps did not converge. */
static hb_status bracketed_root(const hb_real *c, int n, hb_real piece_lo, hb_real piece_hi,
                                hb_real f_piece_lo, hb_real f_piece_hi, bool has_start,
                                hb_real start, bool critical, hb_real *root)
{
    /* the bracket [lo, hi], flo = c(lo), shrinks inside the piece; the last Newton
     * correction must not leave the piece */
    hb_real lo = piece_lo;
    hb_real hi = piece_hi;
    hb_real flo = f_piece_lo;
    /* start from start if it lies in the piece, else from the secant through the bracket
     * ends (no worse than bisection) */
    hb_real x = start;
    hb_status status = HB_OK;
    int it;
    bool done = false;
    if (!has_start || !((x > lo) && (x < hi))) {
        x = lo - flo * (hi - lo) / (f_piece_hi - flo);
    }
    if (!((x > lo) && (x < hi))) {
        x = HB_K(0.5) * (lo + hi);
    }
    for (it = 0; (it < HB_BRACKET_ITERATIONS) && !done; ++it) {
        hb_real dfx;
        hb_real hfx;
        hb_real xn;
        hb_real tol;
        const hb_real fx = poly_eval_d2(c, n, x, &dfx, &hfx);
        if (!(isfinite(fx) && isfinite(dfx))) { /* a non-finite hfx: Newton's step below */
            status = HB_NONFINITE;
            done = true;
        } else if (is_zero(fx)) {
            done = true;
        } else {
            if ((fx < HB_K(0.0)) == (flo < HB_K(0.0))) {
                lo = x;
                flo = fx;
            } else {
                hi = x;
            }
            {
                /* Halley: x - f f' / (f'^2 - f f''/2), cubically convergent, where its
                 * correction of Newton's denominator is at most half of it (near the root);
                 * elsewhere Newton, whose overshooting steps the bracket turns into
                 * bisections (Halley's steps there can be small and many: x^n - 1 from
                 * near 0 grows x by a factor 1 + 2/(n - 1) a step) */
                const hb_real fh = fx * hfx;
                const hb_real den = dfx * dfx - fh;
                if (HB_FABS(fh) <= HB_K(0.5) * dfx * dfx) {
                    xn = x - (fx * dfx) / den;
                    tol = critical ? HB_CRITICAL_STEP : HB_HALLEY_STEP;
                } else {
                    xn = (!is_zero(dfx)) ? (x - fx / dfx) : lo;
                    tol = HB_NEWTON_STEP;
                }
            }
            if (!((xn > lo) && (xn < hi))) {
                xn = HB_K(0.5) * (lo + hi);
            }
            /* a Halley step below its tolerance leaves an error of order its cube, a Newton
             * step below 1e-8 one of order its square (the bracket-width test, as in the
             * template, only ever fires for hi > 0) */
            if ((HB_FABS(xn - x) <= tol * HB_FABS(xn))
                || (hi - lo <= HB_K(2.0) * HB_EPSILON * hi)) {
                x = xn;
                if (!is_zero(dfx) && (xn > lo) && (xn < hi)) {
                    /* one last Newton correction; it may leave the (rounding-level) bracket,
                     * it is kept unless it leaves the piece (then xn, in the bracket) */
                    const hb_real xc = xn - poly_eval(c, n, xn) / dfx;
                    if ((xc > piece_lo) && (xc < piece_hi)) {
                        x = xc;
                    }
                }
                done = true;
            } else {
                x = xn;
            }
        }
    }
    if ((status == HB_OK) && !done) {
        status = HB_LIMIT_REACHED; /* HB_BRACKET_ITERATIONS steps without convergence */
    }
    if (status == HB_OK) {
        *root = x;
    }
    return status;
}

/* The root of c[0] x + c[1] in (lo, hi): 0 or 1 written to roots. */
static int linear_root(const hb_real *c, hb_real lo, hb_real hi, hb_real *roots)
{
    const hb_real r = -c[1] / c[0];
    int count = 0;
    if ((r > lo) && (r < hi)) {
        roots[0] = r;
        count = 1;
    }
    return count;
}

/* The real roots of c[0] x^2 + c[1] x + c[2] in (lo, hi), ascending, a double root once, by
 * the stable formula q = -(b + sign(b) sqrt(b^2 - 4ac))/2, roots q/a and c/q. */
static int quadratic_roots(const hb_real *c, hb_real lo, hb_real hi, hb_real *roots)
{
    const hb_real disc = c[1] * c[1] - HB_K(4.0) * c[0] * c[2];
    int count = 0;
    if (disc >= HB_K(0.0)) {
        const hb_real q = -HB_K(0.5) * (c[1] + HB_COPYSIGN(HB_SQRT(disc), c[1]));
        hb_real r1;
        hb_real r2;
        if (is_zero(q)) {
            r1 = HB_K(0.0);
            r2 = HB_K(0.0);
        } else {
            r1 = q / c[0];
            r2 = c[2] / q;
        }
        if (r1 > r2) {
            const hb_real t = r1;
            r1 = r2;
            r2 = t;
        }
        if ((r1 > lo) && (r1 < hi)) {
            roots[count] = r1;
            ++count;
        }
        if ((r2 > lo) && (r2 < hi) && ((count == 0) || (r2 > roots[0]))) {
            roots[count] = r2;
            ++count;
        }
    }
    return count;
}

/* A start *start for the root of c next to its critical point x (c'(x) = 0, c(x) = fx != 0),
 * on the side dir (+1 above x, -1 below), from c'' (the coefficients second, of degree
 * n - 2 >= 1): the root of the quadratic model c(x) + c''(x) t^2 / 2, x + dir sqrt(-2 fx /
 * c''(x)); false where the model has no root.  Near a critical point the secant through the
 * piece's ends starts far from such a root, and Newton's steps then shrink the distance
 * slowly (about ten steps). */
static bool critical_start(const hb_real *second, int n, hb_real x, hb_real fx, hb_real dir,
                           hb_real *start)
{
    const hb_real dd = poly_eval(second, n - 2, x);
    bool found = false;
    if ((fx < HB_K(0.0)) != (dd < HB_K(0.0))) {
        const hb_real t2 = (HB_K(-2.0) * fx) / dd;
        if (isfinite(t2) && (t2 > HB_K(0.0))) {
            *start = x + (dir * HB_SQRT(t2));
            found = true;
        }
    }
    return found;
}

/* The roots of the degree-n (n >= 3) polynomial c in (pts[0], pts[ncrit + 1]), where
 * pts[1 .. ncrit] are the real roots of its derivative there (ascending): c is monotone on
 * every piece [pts[i], pts[i + 1]], which holds a root iff c changes sign over it; second is
 * c'' (degree n - 2), for the start next to a critical end; critical: the roots are the
 * ends of the pieces of the next level (bracketed_root()).  roots (room for ncrit + 1) and
 * *count are written on HB_OK. */
static hb_status monotone_pieces(const hb_real *c, const hb_real *second, int n,
                                 const hb_real *pts, int ncrit, bool critical,
                                 hb_real *roots, int *count)
{
    hb_status status = HB_OK;
    int i;
    int m = 0;
    hb_real fu = poly_eval(c, n, pts[0]);
    for (i = 0; (i <= ncrit) && (status == HB_OK); ++i) {
        const hb_real u = pts[i];
        const hb_real v = pts[i + 1];
        const hb_real fv = poly_eval(c, n, v);
        if (!(isfinite(fu) && isfinite(fv))) {
            status = HB_NONFINITE;
        } else if (is_zero(fu)) {
            if (i > 0) {
                roots[m] = u; /* exactly at a critical point: a multiple root */
                ++m;
            }
        } else if (!is_zero(fv) && ((fu < HB_K(0.0)) != (fv < HB_K(0.0)))) {
            /* from the critical end with the smaller |c| (the root is nearer to it) */
            const bool from_u = (i > 0) && ((i == ncrit) || (HB_FABS(fu) <= HB_FABS(fv)));
            hb_real start = u;
            bool has_start = false; /* none: the secant */
            if (from_u) {
                has_start = critical_start(second, n, u, fu, HB_K(1.0), &start);
            } else if (i < ncrit) {
                has_start = critical_start(second, n, v, fv, HB_K(-1.0), &start);
            } else {
                /* no critical end: the secant */
            }
            status = bracketed_root(c, n, u, v, fu, fv, has_start, start, critical,
                                    &roots[m]);
            ++m;
        } else {
            /* no sign change: no root on this piece; or fv == 0: the next piece (or hi,
             * excluded) has it */
        }
        fu = fv;
    }
    if (status == HB_OK) {
        *count = m;
    }
    return status;
}

/* Real roots of the degree-n (1 <= n <= HB_MAX_DEGREE, c[0] != 0) polynomial c in the open
 * interval (lo, hi), ascending.  The derivatives c', c'', ... are formed top-down; then,
 * bottom-up, the roots of the derivative of degree k - 1 (degree 1 and 2 solved directly)
 * split (lo, hi) into the monotone pieces of the derivative of degree k.  roots (room for
 * n) and *count are written on HB_OK; so are, if crit is not NULL, the roots of c' in
 * (lo, hi) into crit (room for n - 1) and *ncrit (the critical points of c). */
static hb_status real_roots_in(const hb_real *c, int n, hb_real lo, hb_real hi, hb_real *roots,
                               int *count, hb_real *crit, int *ncrit)
{
    /* level[k][0 .. k]: the derivative of order n - k, of degree k */
    hb_real level[HB_MAX_DEGREE + 1][HB_MAX_DEGREE + 1];
    hb_real pts[HB_MAX_DEGREE + 2];
    hb_real found[HB_MAX_DEGREE];
    hb_status status = HB_OK;
    int i;
    int k;
    int nfound;
    int nprev = 0;
    for (i = 0; i <= n; ++i) {
        level[n][i] = c[i];
    }
    /* down to level[1], the second derivative of level[3], where monotone_pieces needs it */
    for (k = n; k > ((n >= 3) ? 1 : 2); --k) {
        for (i = 0; i < k; ++i) {
            const int power = k - i; /* the exponent of x in level[k][i] */
            level[k - 1][i] = (hb_real)power * level[k][i];
        }
    }
    if (n == 1) {
        nfound = linear_root(level[1], lo, hi, found);
    } else {
        nfound = quadratic_roots(level[2], lo, hi, found);
    }
    if (n == 2) { /* the critical point of a quadratic */
        const hb_real d[2] = {HB_K(2.0) * c[0], c[1]};
        nprev = linear_root(d, lo, hi, pts);
    }
    for (k = 3; (k <= n) && (status == HB_OK); ++k) {
        pts[0] = lo;
        for (i = 0; i < nfound; ++i) {
            pts[i + 1] = found[i];
        }
        pts[nfound + 1] = hi;
        nprev = nfound;
        /* the roots of c to full precision; those of its derivatives, the ends of the
         * pieces, to HB_CRITICAL_STEP */
        status = monotone_pieces(level[k], level[k - 2], k, pts, nfound,
                                 k < n, found, &nfound);
    }
    if (status == HB_OK) {
        for (i = 0; i < nfound; ++i) {
            roots[i] = found[i];
        }
        *count = nfound;
        if (crit != NULL) { /* pts[1 .. nprev] (pts[0] for n == 2): the roots of c' */
            for (i = 0; i < nprev; ++i) {
                crit[i] = (n == 2) ? pts[i] : pts[i + 1];
            }
            *ncrit = nprev;
        }
    }
    return status;
}

hb_status HB_ID(real_roots)(const hb_real *c, int n, hb_real lo, hb_real hi, hb_real *roots,
                        int *count)
{
    hb_real found[HB_MAX_DEGREE];
    hb_status status = HB_OK;
    int i;
    int nfound = 0;
    if ((c == NULL) || (roots == NULL) || (count == NULL) || (n < 1) || (n > HB_MAX_DEGREE)
        || !(isfinite(lo) && isfinite(hi) && (lo < hi))) {
        status = HB_INVALID_ARGUMENT;
    } else {
        for (i = 0; i <= n; ++i) {
            if (!isfinite(c[i])) {
                status = HB_INVALID_ARGUMENT;
            }
        }
        if (is_zero(c[0])) {
            status = HB_INVALID_ARGUMENT;
        }
    }
    if (status == HB_OK) {
        status = real_roots_in(c, n, lo, hi, found, &nfound, NULL, NULL);
    }
    if (status == HB_OK) {
        for (i = 0; i < nfound; ++i) {
            roots[i] = found[i];
        }
        *count = nfound;
    }
    return status;
}

/* ------------------------------------------------------------------------------------ */
/* frequencies and the zero-delay count                                                   */
/* ------------------------------------------------------------------------------------ */

#if HB_QUARTIC_CLOSED_FORM
/* ------------------------------------------------------------------------------------ */
/* the closed-form quartic                                                                */
/* ------------------------------------------------------------------------------------ */

/* The largest real root of the monic cubic z^3 + a z^2 + b z + c, by the closed form of its
 * depressed cubic (Cardano's with one real root, the trigonometric form with three), then
 * two Newton steps; *slope is the cubic's derivative there. */
static hb_real largest_cubic_root(hb_real a, hb_real b, hb_real c, hb_real *slope)
{
    const hb_real cubic[4] = {HB_K(1.0), a, b, c};
    const hb_real third = a / HB_K(3.0);
    const hb_real pp = b - a * third;                           /* w^3 + pp w + qq, z = w - a/3 */
    const hb_real half_q = HB_K(0.5) * (third * (HB_K(2.0) * third * third - b) + c);
    const hb_real pp3 = pp / HB_K(3.0);
    const hb_real disc = half_q * half_q + pp3 * pp3 * pp3;
    hb_real w;
    hb_real z;
    hb_real dz = HB_K(0.0);
    int it;
    if (disc > HB_K(0.0)) { /* one real root: the sum of the cube roots, the larger first */
        const hb_real big = HB_CBRT(-half_q - HB_COPYSIGN(HB_SQRT(disc), half_q));
        w = is_zero(big) ? HB_K(0.0) : (big - pp3 / big);
    } else { /* three real roots (pp3 <= 0): the largest is 2 m cos(phi/3) */
        const hb_real m = HB_SQRT(-pp3);
        hb_real cosine = is_zero(m) ? HB_K(0.0) : (-half_q / (m * m * m));
        cosine = (cosine > HB_K(1.0)) ? HB_K(1.0) : ((cosine < HB_K(-1.0)) ? HB_K(-1.0) : cosine);
        w = HB_K(2.0) * m * HB_COS(HB_ACOS(cosine) / HB_K(3.0));
    }
    z = w - third;
    for (it = 0; it < 2; ++it) {
        hb_real half_second;
        const hb_real gz = poly_eval_d2(cubic, 3, z, &dz, &half_second);
        if (dz > HB_K(0.0)) {
            z -= gz / dz;
        }
    }
    *slope = dz;
    return z;
}

/* Newton's iteration on the monic quartic c from x: true, with *root, once a step is below
 * HB_NEWTON_STEP relative (the error is then of the order of its square); false if that
 * takes more than HB_QUARTIC_NEWTON steps or a value is not finite. */
static bool quartic_newton(const hb_real *c, hb_real x, hb_real *root)
{
    hb_real u = x;
    bool done = false;
    bool ok = true;
    int it;
    for (it = 0; (it < HB_QUARTIC_NEWTON) && !done && ok; ++it) {
        hb_real d;
        hb_real half_second;
        const hb_real f = poly_eval_d2(c, 4, u, &d, &half_second);
        const hb_real step = f / d;
        if (!isfinite(step)) {
            ok = false;
        } else {
            u -= step;
            done = HB_FABS(step) <= HB_NEWTON_STEP * HB_FABS(u);
        }
    }
    if (done) {
        *root = u;
    }
    return done;
}

/* The two roots of y^2 + s y + t minus the shift h into (zr[0], zi[0]), (zr[1], zi[1]) (real
 * ones with zi = 0, a complex pair with zi = +-Im); false if the discriminant is within
 * HB_QUARTIC_SEPARATE of zero (a double root or a close pair, whose realness rounding may
 * decide). */
static bool factor_roots(hb_real s, hb_real t, hb_real h, hb_real *zr, hb_real *zi)
{
    const hb_real disc = s * s - HB_K(4.0) * t;
    const bool ok = HB_FABS(disc) > HB_QUARTIC_SEPARATE * (s * s + HB_K(4.0) * HB_FABS(t));
    if (ok && (disc > HB_K(0.0))) {
        /* the root of larger modulus without cancellation, the other from the product t */
        const hb_real big = HB_K(-0.5) * (s + HB_COPYSIGN(HB_SQRT(disc), s));
        zr[0] = big - h;
        zr[1] = t / big - h;
        zi[0] = HB_K(0.0);
        zi[1] = HB_K(0.0);
    } else if (ok) {
        zr[0] = HB_K(-0.5) * s - h;
        zr[1] = zr[0];
        zi[0] = HB_K(0.5) * HB_SQRT(-disc);
        zi[1] = -zi[0];
    } else {
        /* not decided here */
    }
    return ok;
}

/* The real roots of the monic quartic u^4 + c[1] u^3 + c[2] u^2 + c[3] u + c[4] in (0, hi),
 * ascending, into roots and *count, by Ferrari's factorisation of the depressed quartic
 * y^4 + p y^2 + q y + r (u = y - c[1]/4) into (y^2 + s y + t)(y^2 - s y + v), s^2 the largest
 * root of the resolvent cubic z^3 + 2 p z^2 + (p^2 - 4 r) z - q^2 (at least 0, as the cubic
 * is -q^2 at z = 0); each real root of the two quadratics near (0, hi) then polished by
 * Newton on the quartic itself, to full precision.  About half the work of the general
 * isolation (real_roots_in() and touching_roots(): 1.0k against 1.9k instructions per point
 * of the paper's benchmark, x86-64), which decides instead (false, nothing written) wherever
 * the closed form might misjudge which roots are real, or where touching_roots() could add a
 * candidate double root:
 *  - a factor's discriminant within HB_QUARTIC_SEPARATE of zero (two roots about 3e-4 of
 *    their size apart in double; the float build does not use the closed form,
 *    HB_QUARTIC_CLOSED_FORM), a resolvent root near zero or at a
 *    near-double root of the resolvent (HB_QUARTIC_WELL: s and the factors then
 *    imprecise), a shift to the centroid that cancels more than HB_QUARTIC_CANCEL;
 *  - a critical point x of the quartic where |c(x)| might be within 4 times HB_TOUCH times
 *    the size bound of touching_roots(): with z_n the root nearest to x (complex ones
 *    included), D_n its distance to the nearest other root and d_ni to root i, c'/c =
 *    sum 1/(x - z_i) = 0 puts x at least D_n/4 from z_n, and |x - z_i| >= max(|x - z_n|,
 *    d_ni - |x - z_n|) >= d_ni/2, so |c(x)| >= min over n of (D_n/4) prod (d_ni/2);
 *  - a polish that does not converge, two roots that polish to one, or a count of roots in
 *    (0, hi) whose parity disagrees with the signs at 0 and hi. */
static bool quartic_roots(const hb_real *c, hb_real hi, hb_real *roots, int *count)
{
    hb_real in[4];
    hb_real zr[4];
    hb_real zi[4];
    const hb_real h = HB_K(0.25) * c[1];
    const hb_real h2 = h * h;
    const hb_real p = c[2] - HB_K(6.0) * h2;
    const hb_real q = (c[3] - HB_K(2.0) * c[2] * h) + HB_K(8.0) * h2 * h;
    const hb_real r = ((c[4] - c[3] * h) + c[2] * h2) - HB_K(3.0) * h2 * h2;
    /* the sizes of the terms of p, q, r, against the squared size of the roots y */
    const hb_real p_size = HB_FABS(c[2]) + HB_K(6.0) * h2;
    const hb_real q_size = HB_FABS(c[3]) + HB_FABS(HB_K(2.0) * c[2] * h)
                           + HB_FABS(HB_K(8.0) * h2 * h);
    const hb_real r_size = HB_FABS(c[4]) + HB_FABS(c[3] * h) + (HB_FABS(c[2]) * h2)
                           + (HB_K(3.0) * h2 * h2);
    hb_real slope = HB_K(0.0);
    const hb_real z = largest_cubic_root(HB_K(2.0) * p, p * p - HB_K(4.0) * r, -(q * q), &slope);
    const hb_real y2 = z + HB_FABS(p) + HB_SQRT(HB_FABS(r));
    int m = 0;
    int i;
    int j;
    bool ok = isfinite(z) && isfinite(y2) && isfinite(p_size + q_size + r_size)
              && (z > HB_QUARTIC_WELL * y2)
              && (slope > HB_QUARTIC_WELL * ((HB_K(3.0) * z + HB_K(4.0) * HB_FABS(p)) * z
                                             + HB_FABS(p * p - HB_K(4.0) * r)))
              && (p_size <= HB_QUARTIC_CANCEL * y2)
              && (q_size * q_size <= HB_QUARTIC_CANCEL * HB_QUARTIC_CANCEL * (y2 * y2 * y2))
              && (r_size <= HB_QUARTIC_CANCEL * (y2 * y2));
    if (ok) {
        const hb_real s = HB_SQRT(z);
        const hb_real half_sum = HB_K(0.5) * (p + z); /* (t + v)/2 ... */
        const hb_real half_diff = HB_K(0.5) * q / s;  /* ... and (v - t)/2 */
        /* the larger of t, v from the sum, the other from the product t v = r */
        const bool negative = half_sum < HB_K(0.0);
        const hb_real big = negative ? (half_sum - HB_FABS(half_diff))
                                     : (half_sum + HB_FABS(half_diff));
        const bool big_is_v = (half_sum < HB_K(0.0)) == (half_diff < HB_K(0.0));
        const hb_real small = r / big;
        ok = isfinite(small) && factor_roots(s, big_is_v ? small : big, h, zr, zi)
             && factor_roots(-s, big_is_v ? big : small, h, &zr[2], &zi[2]);
    }
    if (ok) { /* the bound on |c| at the critical points, squared, against (4 HB_TOUCH size)^2 */
        hb_real size_bound = poly_size(c, 4, hi);
        hb_real d2[6]; /* squared distances of the roots 01, 02, 03, 12, 13, 23 */
        hb_real bound = HB_REAL_MAX;
        int k = 0;
        for (i = 0; i < 4; ++i) {
            for (j = i + 1; j < 4; ++j) {
                const hb_real dr = zr[i] - zr[j];
                const hb_real di = zi[i] - zi[j];
                d2[k] = dr * dr + di * di;
                ++k;
            }
        }
        for (i = 0; i < 4; ++i) { /* root i the nearest to the critical point: its pairs */
            static const int pairs[4][3] = {{0, 1, 2}, {0, 3, 4}, {1, 3, 5}, {2, 4, 5}};
            const hb_real da = d2[pairs[i][0]];
            const hb_real db = d2[pairs[i][1]];
            const hb_real de = d2[pairs[i][2]];
            const hb_real nearest_ab = (da < db) ? da : db;
            const hb_real nearest = (nearest_ab < de) ? nearest_ab : de;
            const hb_real term = (nearest / HB_K(16.0)) * ((da * db) * (de / HB_K(64.0)));
            bound = (term < bound) ? term : bound;
        }
        size_bound *= HB_K(4.0) * HB_TOUCH;
        ok = isfinite(bound) && (bound > size_bound * size_bound);
    }
    for (i = 0; (i < 4) && ok; ++i) { /* the real ones in (0, hi), polished, ascending */
        hb_real x = zr[i];
        /* those estimated well outside (0, hi) are not (the estimates are within about
         * 1e-11 of the size of the roots) */
        const hb_real slack = HB_QUARTIC_WELL * (HB_FABS(x) + HB_SQRT(y2));
        if (is_zero(zi[i]) && (x > -slack) && (x < hi + slack)) {
            ok = quartic_newton(c, x, &x);
        }
        if (ok && is_zero(zi[i]) && (x > HB_K(0.0)) && (x < hi)) {
            j = m;
            while ((j > 0) && (in[j - 1] > x)) {
                in[j] = in[j - 1];
                --j;
            }
            in[j] = x;
            ++m;
        }
    }
    for (i = 1; (i < m) && ok; ++i) {
        ok = in[i] > in[i - 1];
    }
    if (ok) {
        const hb_real f_hi = poly_eval(c, 4, hi);
        const bool sign_change = (f_hi < HB_K(0.0)) != (c[4] < HB_K(0.0));
        ok = !is_zero(f_hi) && (sign_change ? ((m % 2) == 1) : ((m % 2) == 0));
    }
    if (ok) {
        for (i = 0; i < m; ++i) {
            roots[i] = in[i];
        }
        *count = m;
    }
    return ok;
}

#endif /* HB_QUARTIC_CLOSED_FORM */

/* Add to the ascending roots u[0 .. *n - 1] of the degree-deg polynomial c (in (0,
 * HB_ROOT_MARGIN)) its critical points crit[0 .. ncrit - 1] there at which it nearly vanishes
 * without a root nearby (HB_TOUCH, HB_TOUCH_NEAR), keeping the order; at most deg values in
 * all (a double root found this way has no simple root next to it).  The candidates are
 * verified on D itself by the callers. */
static void touching_roots(const hb_real *c, int deg, const hb_real *crit, int ncrit, hb_real *u,
                           int *n)
{
    hb_real merged[HB_MAX_DEGREE];
    int i;
    int j;
    int k = 0;
    int m = 0;
    /* sum |c_i| x^i <= this for 0 < x < HB_ROOT_MARGIN */
    const hb_real size_bound = poly_size(c, deg, HB_ROOT_MARGIN);
    for (j = 0; j < ncrit; ++j) {
        const hb_real x = crit[j];
        const hb_real value = poly_eval(c, deg, x);
        bool near = false;
        if (!(HB_FABS(value) <= HB_TOUCH * size_bound)) {
            continue; /* far from zero: no double root here */
        }
        for (i = 0; i < *n; ++i) {
            near = near || (HB_FABS(u[i] - x) <= HB_TOUCH_NEAR * x);
        }
        if (near || !(HB_FABS(value) <= HB_TOUCH * poly_size(c, deg, x)) || (*n + m >= deg)) {
            continue;
        }
        while ((k < *n) && (u[k] < x)) { /* merge: the roots below x first */
            merged[k + m] = u[k];
            ++k;
        }
        merged[k + m] = x;
        ++m;
    }
    if (m > 0) {
        for (; k < *n; ++k) {
            merged[k + m] = u[k];
        }
        for (i = 0; i < *n + m; ++i) {
            u[i] = merged[i];
        }
        *n += m;
    }
}

/* The positive roots omega of the model (valid) into omega[0 .. *count - 1] (room for
 * HB_MAX_DEGREE), ascending, and *top, an omega above every positive root (the square root
 * of the bound times HB_ROOT_MARGIN; 0 if there is no positive root); written on HB_OK. */
static hb_status frequency_roots(const HB_ID(model) *m, hb_real *omega, int *count, hb_real *top)
{
    hb_real c[2 * HB_MAX_DEGREE + 1];
    hb_real s[HB_MAX_DEGREE + 1];
    hb_real u[HB_MAX_DEGREE];
    hb_real bound;
    hb_real lead;
    int bound_exponent = 0;
    bool have_bound = false;
    const int half = m->frequency_degree / 2;
    int deg = half;
    int i;
    int n = 0;
    int found = 0;
    hb_status status = m->frequency_coefficients(m->params, c);
    if (status != HB_OK) {
        return status;
    }
    /* odd powers of omega vanish: the polynomial in s = omega^2 */
    s[0] = c[0];
    if (!isfinite(s[0]) || is_zero(s[0])) {
        return HB_NONFINITE;
    }
    for (i = 1; i <= half; ++i) {
        const int even = 2 * i; /* the coefficient of omega^(F - 2 i) */
        s[i] = c[even];
        if (!isfinite(s[i])) {
            status = HB_NONFINITE;
        }
    }
    if (status != HB_OK) {
        return status;
    }
    lead = s[0]; /* 1 by the model's contract: the division is then exact */
    for (i = 1; i <= half; ++i) {
        s[i] /= lead;
    }
    s[0] = HB_K(1.0);
    while ((deg > 0) && is_zero(s[deg])) {
        --deg; /* a factor s: s = 0 is no crossing frequency */
    }
    /* Kioustelidis' bound on the positive roots, 2 max (-s_i)^(1/i) over the negative s_i
     * (none: no positive root, by Descartes' rule of signs), with max (-s_i)^(1/i) rounded up
     * to a power of two 2^e: the scaling is exact */
    for (i = 1; i <= deg; ++i) {
        const hb_real v = (s[i] < HB_K(0.0)) ? -s[i] : HB_K(0.0);
        if (v > HB_K(0.0)) {
            int e = 0;
            int root_exponent;
            (void)HB_FREXP(v, &e); /* v < 2^e */
            /* ceil(e / i): C division truncates toward zero */
            root_exponent = (e >= 0) ? ((e + i - 1) / i) : -((-e) / i);
            if (!have_bound || (root_exponent + 1 > bound_exponent)) {
                bound_exponent = root_exponent + 1;
                have_bound = true;
            }
        }
    }
    bound = HB_LDEXP(HB_K(1.0), bound_exponent);
    if (!isfinite(bound)) {
        return HB_NONFINITE;
    }
    if ((deg > 0) && have_bound) {
        hb_real crit[HB_MAX_DEGREE];
        int ncrit = 0;
        const hb_real step = HB_K(1.0) / bound; /* a power of two: exact */
        /* every 2^(-i e), i <= HB_MAX_DEGREE, is a normal number */
        const bool normal_factors = (bound_exponent >= -((HB_MAX_EXP - 8) / HB_MAX_DEGREE))
                                    && (bound_exponent <= (HB_MAX_EXP - 8) / HB_MAX_DEGREE);
        hb_real factor = HB_K(1.0);
        for (i = 1; i <= deg; ++i) { /* s_i 2^(-i e): every positive root has u <= 1 */
            if (normal_factors) {
                factor *= step; /* a normal power of two: the products are exact */
                s[i] *= factor;
            } else {
                s[i] = HB_LDEXP(s[i], -i * bound_exponent);
            }
        }
        /* a quartic in s (the paper's models) in closed form where that decides robustly */
#if HB_QUARTIC_CLOSED_FORM
        if (!((deg == 4) && quartic_roots(s, HB_ROOT_MARGIN, u, &n)))
#endif
        {
            status = real_roots_in(s, deg, HB_K(0.0), HB_ROOT_MARGIN, u, &n, crit, &ncrit);
            if (status != HB_OK) {
                return status;
            }
            touching_roots(s, deg, crit, ncrit, u, &n);
        }
    }
    *top = ((deg > 0) && have_bound) ? HB_SQRT(HB_ROOT_MARGIN * bound) : HB_K(0.0);
    for (i = 0; i < n; ++i) {
        const hb_real w = HB_SQRT(u[i] * bound);
        if ((w > HB_K(0.0)) && isfinite(w) && ((found == 0) || (w > omega[found - 1]))) {
            omega[found] = w;
            ++found;
        }
    }
    *count = found;
    return HB_OK;
}

hb_status HB_ID(frequency_roots)(const HB_ID(model) *m, hb_real *omega, int capacity, int *count)
{
    hb_real w[HB_MAX_DEGREE];
    hb_real top = HB_K(0.0);
    hb_status status;
    int i;
    int n = 0;
    if (!model_is_valid(m) || (count == NULL) || (capacity < 0)
        || ((omega == NULL) && (capacity > 0))) {
        return HB_INVALID_ARGUMENT;
    }
    status = frequency_roots(m, w, &n, &top);
    if (status != HB_OK) {
        return status;
    }
    for (i = 0; (i < n) && (i < capacity); ++i) {
        omega[i] = w[i];
    }
    *count = n;
    return (n > capacity) ? HB_BUFFER_TOO_SMALL : HB_OK;
}

hb_status HB_ID(unstable_roots_at_zero_delay)(const HB_ID(model) *m, int *count)
{
    if (!model_is_valid(m) || (count == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    return zero_delay_count(m, count);
}

/* hb_unstable_roots_at_zero_delay() of a valid model */
static hb_status zero_delay_count(const HB_ID(model) *m, int *count)
{
    hb_real c2 = HB_K(0.0);
    hb_real c1 = HB_K(0.0);
    hb_real c0 = HB_K(0.0);
    hb_status status;
    int n;
    status = m->zero_delay(m->params, &c2, &c1, &c0);
    if (status != HB_OK) {
        return status;
    }
    if (!(c2 > HB_K(0.0))) {
        return HB_INVALID_PARAMETER;
    }
    if (!(isfinite(c2) && isfinite(c1) && isfinite(c0))) {
        return HB_NONFINITE;
    }
    /* roots of c2 lambda^2 + c1 lambda + c0 with Re > 0 (c2 > 0): their product is c0/c2,
     * their sum -c1/c2 */
    if (c0 < HB_K(0.0)) {
        n = 1;
    } else if (is_zero(c0)) {
        n = 0;
        if (c1 < HB_K(0.0)) {
            n = 1;
        }
    } else if (is_zero(c1)) {
        /* +-i sqrt(c0/c2) on the imaginary axis at tau = 0: unstable if d lambda/d tau moves
         * the pair to the right */
        hb_real re = HB_K(0.0);
        hb_real im = HB_K(0.0);
        status = m->root_sensitivity(m->params, HB_K(0.0), HB_K(0.0), HB_SQRT(c0 / c2), &re, &im);
        if (status != HB_OK) {
            return status;
        }
        if (!(isfinite(re) && isfinite(im))) {
            return HB_NONFINITE;
        }
        n = 0;
        if (re > HB_K(0.0)) {
            n = 2;
        }
    } else {
        n = 0;
        if (c1 < HB_K(0.0)) {
            n = 2;
        }
        if (HB_FABS(c1) < HB_TINY_DAMPING * c2) {
            /* the pair -c1/(2 c2) +- i omega0 moves at s = Re d lambda/d tau: if it reaches
             * the axis below DBL_MIN (c1 and s of one sign, |c1| < 2 c2 DBL_MIN |s|, e.g.
             * D = 5e-324), it is counted as it is after that crossing, which the walk leaves
             * out.  With |c1| >= 1e-200 c2 that would need |s| > 2e107: not tried.  A failing
             * or non-finite sensitivity keeps the count of c1's sign. */
            hb_real re = HB_K(0.0);
            hb_real im = HB_K(0.0);
            if ((m->root_sensitivity(m->params, HB_K(0.0), HB_K(0.0), HB_SQRT(c0 / c2), &re,
                                     &im) == HB_OK)
                && isfinite(re) && isfinite(im) && ((c1 > HB_K(0.0)) == (re > HB_K(0.0)))
                && !is_zero(re) && (HB_FABS(c1) < HB_REAL_MIN * HB_K(2.0) * c2 * HB_FABS(re))) {
                n = 0;
                if (re > HB_K(0.0)) {
                    n = 2;
                }
            }
        }
    }
    *count = n;
    return HB_OK;
}

/* ------------------------------------------------------------------------------------ */
/* branches and the walk over the crossings                                               */
/* ------------------------------------------------------------------------------------ */

/* Newton on Re, Im of D(i omega; tau) = 0 in the unknowns (omega, tau), with the exact
 * Jacobian of on_axis.  Only small corrections are accepted, and only while |D| decreases;
 * an on_axis failure ends the polish.  Returns |D| at the last point evaluated, an upper
 * bound of |D| at the point returned (a last Newton step below 1e-8 relative is taken
 * without evaluating D again: it only lowers |D|); -1 if D could not be evaluated. */
static hb_real polish_crossing(const HB_ID(model) *m, hb_real *omega, hb_real *tau,
                               bool *capped)
{
    HB_ID(on_axis) ch;
    HB_ID(on_axis) cn;
    hb_real w = *omega;
    hb_real t = *tau;
    hb_real best;
    int it;
    bool done = false;
    if (m->on_axis(m->params, w, t, &ch) != HB_OK) {
        return -HB_K(1.0);
    }
    best = modulus(ch.value_re, ch.value_im);
    done = !(best > HB_K(0.0)); /* a root already (or NaN): nothing to polish */
    for (it = 0; (it < HB_POLISH_ITERATIONS) && !done; ++it) {
        const hb_real det = ch.d_omega_re * ch.d_tau_im - ch.d_tau_re * ch.d_omega_im;
        hb_real dw;
        hb_real dt;
        hb_real wn;
        hb_real tn;
        if (!(!is_zero(det) && isfinite(det))) {
            break;
        }
        dw = (-ch.value_re * ch.d_tau_im + ch.value_im * ch.d_tau_re) / det;
        dt = (-ch.value_im * ch.d_omega_re + ch.value_re * ch.d_omega_im) / det;
        wn = w + dw;
        tn = t + dt;
        if (!((HB_FABS(dw) <= HB_POLISH_STEP * w) && (HB_FABS(dt) <= HB_POLISH_STEP * t)
              && (wn > HB_K(0.0)) && (tn > HB_K(0.0)))) {
            break;
        }
        if ((HB_FABS(dw) <= HB_NEWTON_STEP * w) && (HB_FABS(dt) <= HB_NEWTON_STEP * t)) {
            w = wn; /* quadratic convergence: the remaining error is of order the step^2 */
            t = tn;
            done = true;
        } else {
            if (m->on_axis(m->params, wn, tn, &cn) != HB_OK) {
                break;
            }
            {
                const hb_real r = modulus(cn.value_re, cn.value_im);
                if (!(r < best)) {
                    break;
                }
                w = wn;
                t = tn;
                ch = cn;
                best = r;
                done = !(best > HB_K(0.0));
            }
        }
    }
    *capped = !done && (it == HB_POLISH_ITERATIONS);
    *omega = w;
    *tau = t;
    return best;
}

/* Is (omega, tau) near a root of D, before any polish (see HB_CANDIDATE)? */
static bool near_root(const HB_ID(model) *m, hb_real omega, hb_real tau)
{
    HB_ID(on_axis) ch;
    hb_real change;
    if (m->on_axis(m->params, omega, tau, &ch) != HB_OK) {
        return false;
    }
    change = modulus(ch.d_omega_re, ch.d_omega_im) * omega
             + modulus(ch.d_tau_re, ch.d_tau_im) * tau;
    return modulus(ch.value_re, ch.value_im)
           <= HB_CANDIDATE * change + HB_RESIDUAL * (HB_K(1.0) + omega * omega);
}

/* Polish (omega, tau) and say whether it is a root of D (|D| small): by the polish's own
 * bound, else by D at the polished point.  *status = HB_LIMIT_REACHED if it is not, and the
 * polish was still converging when it reached HB_POLISH_ITERATIONS steps. */
static bool polished_root(const HB_ID(model) *m, hb_real *omega, hb_real *tau,
                          hb_status *status)
{
    bool capped = false;
    const hb_real residual = polish_crossing(m, omega, tau, &capped);
    const hb_real limit = HB_RESIDUAL * (HB_K(1.0) + *omega * *omega);
    HB_ID(on_axis) ch;
    bool root;
    if (residual < HB_K(0.0)) {
        return false;
    }
    root = (residual <= limit)
           || ((m->on_axis(m->params, *omega, *tau, &ch) == HB_OK)
               && (modulus(ch.value_re, ch.value_im) <= limit));
    if (!root && capped) {
        *status = HB_LIMIT_REACHED;
    }
    return root;
}

/* One crossing frequency and phase: theta = omega tau mod 2 pi in [0, 2 pi), next branch k. */
typedef struct branch_state {
    hb_real omega;
    hb_real theta;
    int k;
} branch_state;

/* tau of branch k of b */
static hb_real branch_tau(const branch_state *b, int k)
{
    return (b->theta + HB_TWO_PI * (hb_real)k) / b->omega;
}

/* The branch of the phase theta (any real) at the frequency omega, if it is a root of D:
 * unless exact (a root to rounding already), polished by Newton from its first delay
 * tau_k > 0 (only if D nearly vanishes there, see HB_CANDIDATE, when check_near), theta
 * recomputed from the polished (omega, tau) and kept in [0, 2 pi); appended to b (room for
 * HB_MAX_BRANCHES) unless it duplicates one of b[0 .. *nb - 1].  Returns whether the branch
 * is a root of D. */
static bool add_branch(const HB_ID(model) *m, hb_real omega, hb_real theta_in, bool check_near,
                       bool exact, branch_state *b, int *nb, hb_status *status)
{
    hb_real theta = theta_in;
    hb_real wp = omega;
    hb_real tp;
    int q;
    int k;
    bool dup = false;
    if (theta < HB_K(0.0)) {
        theta += HB_TWO_PI;
    }
    if (!(theta < HB_TWO_PI - HB_FULL_TURN)) {
        theta = HB_K(0.0); /* a phase just below zero (rounding), not a full turn */
    }
    /* the k = 0 root of a phase below DBL_MIN omega is at tau -> 0+: it is the zero-delay
     * count's (zero_delay_count()), the walk starts at k = 1 */
    k = 1;
    if (theta >= HB_REAL_MIN * wp) {
        k = 0;
    }
    tp = (theta + HB_TWO_PI * (hb_real)k) / wp;
    if (!exact && ((check_near && !near_root(m, wp, tp)) || !polished_root(m, &wp, &tp, status))) {
        return false; /* a root of the elimination only, not of D */
    }
    if (!exact) {
        theta = wp * tp - HB_TWO_PI * (hb_real)k;
        if ((k == 1) && (theta > -HB_DUPLICATE) && (theta < HB_K(0.0))) {
            theta = HB_K(0.0); /* the zero phase, polished at k = 1 */
        }
    }
    if ((theta < HB_K(0.0)) || (theta >= HB_TWO_PI)) {
        return false; /* the polish moved to another branch: found from there */
    }
    if ((k == 0) && !(theta >= HB_REAL_MIN * wp)) {
        k = 1; /* polished to a first root below DBL_MIN: the zero-delay count's */
    }
    for (q = 0; q < *nb; ++q) {
        if ((HB_FABS(b[q].omega - wp) <= HB_DUPLICATE * wp)
            && (HB_FABS(b[q].theta - theta) <= HB_DUPLICATE)) {
            dup = true;
        }
    }
    /* at most F/2 frequencies times E roots times 2 signs <= HB_MAX_BRANCHES */
    if (!dup && (*nb < HB_MAX_BRANCHES)) {
        b[*nb].omega = wp;
        b[*nb].theta = theta;
        b[*nb].k = k;
        ++*nb;
    }
    return true;
}

/* The phase of one root x of E1 at the frequency omega: y = sin(omega tau) = -R0/R1 (or
 * -I0/I1, the larger denominator), kept if x^2 + y^2 = 1; where R1 = I1 = 0 (D does not
 * depend on y there) both signs of y = +-sqrt(1 - x^2) are tried, each only if D nearly
 * vanishes (HB_CANDIDATE).  Each phase goes through add_branch(). */
static void add_phases(const HB_ID(model) *m, hb_real omega, hb_real x, branch_state *b, int *nb,
                       hb_status *status)
{
    const hb_real xc = (x > HB_K(1.0)) ? HB_K(1.0) : ((x < -HB_K(1.0)) ? -HB_K(1.0) : x);
    hb_real parts[4];
    hb_real ys[2];
    int signs = 1;
    int sgn;
    if ((HB_FABS(x) > HB_K(1.0) + HB_COSINE_SLACK)
        || (m->axis_polynomials(m->params, omega, xc, parts) != HB_OK)) {
        return;
    }
    if (HB_FABS(parts[1]) >= HB_FABS(parts[3]) && (HB_FABS(parts[1]) > HB_K(0.0))) {
        ys[0] = -parts[0] / parts[1];
    } else if (HB_FABS(parts[3]) > HB_K(0.0)) {
        ys[0] = -parts[2] / parts[3];
    } else {
        ys[0] = HB_SQRT(HB_K(1.0) - xc * xc);
        ys[1] = -ys[0];
        if (ys[0] > HB_K(0.0)) {
            signs = 2;
        }
    }
    if (!isfinite(ys[0]) || !(HB_FABS(xc * xc + ys[0] * ys[0] - HB_K(1.0)) <= HB_COSINE_SLACK)) {
        return; /* a root of the elimination only: no phase on the unit circle */
    }
    for (sgn = 0; sgn < signs; ++sgn) {
        (void)add_branch(m, omega, HB_ATAN2(ys[sgn], xc), signs == 2, false, b, nb, status);
    }
}

/* |re| + |im|: the size of a complex number up to a factor sqrt(2) */
static hb_real size_of(hb_real re, hb_real im)
{
    return HB_FABS(re) + HB_FABS(im);
}

/* One Schur-Cohn reduction of A(z) = sum_{k <= n} (re[k] + i im[k]) z^k (n >= 1) in place:
 * T(z) = conj(a_0) A(z) - a_n A*(z), A*(z) = z^n conj(A(1/conj z)), of degree n - 1, written
 * to re, im [0 .. n - 1] divided by big, the largest |T_k| (|re| + |im|), which is returned
 * (the coefficients are left unscaled if it is not positive and finite); *scale is the
 * largest size of the products each T_k is the difference of, *t0 = T_0 = |a_0|^2 - |a_n|^2
 * before the division (real; if t0 is not NULL) and *t0_scale = |a_0|^2 + |a_n|^2 (sizes). */
static hb_real schur_cohn_reduce(hb_real *re, hb_real *im, int n, hb_real *scale, hb_real *t0,
                                 hb_real *t0_scale)
{
    hb_real tr[HB_MAX_DEGREE];
    hb_real ti[HB_MAX_DEGREE];
    hb_real big = HB_K(0.0);
    int k;
    *scale = HB_K(0.0);
    for (k = 0; k < n; ++k) {
        /* conj(a_0) a_k - a_N conj(a_(N - k)) */
        const hb_real pr = re[0] * re[k] + im[0] * im[k];
        const hb_real pi = re[0] * im[k] - im[0] * re[k];
        const hb_real qr = re[n] * re[n - k] + im[n] * im[n - k];
        const hb_real qi = im[n] * re[n - k] - re[n] * im[n - k];
        const hb_real terms = size_of(re[0], im[0]) * size_of(re[k], im[k])
                             + size_of(re[n], im[n]) * size_of(re[n - k], im[n - k]);
        tr[k] = pr - qr;
        ti[k] = pi - qi;
        big = (size_of(tr[k], ti[k]) > big) ? size_of(tr[k], ti[k]) : big;
        *scale = (terms > *scale) ? terms : *scale;
    }
    if (t0 != NULL) {
        *t0 = tr[0];
        *t0_scale = size_of(re[0], im[0]) * size_of(re[0], im[0])
                    + size_of(re[n], im[n]) * size_of(re[n], im[n]);
    }
    if ((big > HB_K(0.0)) && isfinite(big)) {
        for (k = 0; k < n; ++k) { /* normalised: no overflow over the reductions */
            re[k] = tr[k] / big;
            im[k] = ti[k] / big;
        }
    }
    return big;
}

/* schur_cohn_reduce() without T_0 */
static hb_real schur_cohn_step(hb_real *re, hb_real *im, int n, hb_real *scale)
{
    return schur_cohn_reduce(re, im, n, scale, NULL, NULL);
}

/* The number of zeros of the delay polynomial A(z) = D(i omega) = sum a_n(omega) z^n inside
 * the unit circle, by Schur-Cohn: T = conj(a_0) A - a_N A* has as many zeros inside as A if
 * |a_0| > |a_N|, and N minus as many if |a_0| < |a_N| (Rouche on the circle, where |A*| =
 * |A|), down to degree 0.  Written to *inside and true if every step is decided (|T_0| above
 * HB_DEGENERATE times |a_0|^2 + |a_N|^2: no root on or within rounding of the circle);
 * false if undecided or the callback fails or gives non-finite coefficients. */
static bool inside_count(const HB_ID(model) *m, hb_real omega, int *inside)
{
    hb_real a[2 * HB_MAX_DEGREE + 2];
    hb_real re[HB_MAX_DEGREE + 1];
    hb_real im[HB_MAX_DEGREE + 1];
    int n = m->delay_degree;
    int offset = 0; /* zeros inside = offset + sign * (zeros inside of the reduced one) */
    int sign = 1;
    int i;
    if (m->delay_coefficients(m->params, omega, a) != HB_OK) {
        return false;
    }
    for (i = 0; i <= n; ++i) {
        const int j = 2 * i;
        re[i] = a[j];
        im[i] = a[j + 1];
        if (!(isfinite(re[i]) && isfinite(im[i]))) {
            return false;
        }
    }
    for (; n >= 1; --n) {
        hb_real scale = HB_K(0.0);
        hb_real t0 = HB_K(0.0);
        hb_real t0_scale = HB_K(0.0);
        const hb_real big = schur_cohn_reduce(re, im, n, &scale, &t0, &t0_scale);
        if (!(HB_FABS(t0) > HB_COUNT_ROUNDING * t0_scale) || !(big > HB_K(0.0))
            || !isfinite(big)) {
            return false;
        }
        if (t0 < HB_K(0.0)) {
            offset += sign * n;
            sign = -sign;
        }
    }
    *inside = offset;
    return true;
}

/* The phase at the frequency omega from the model's delay polynomial D(i omega) = sum_n a_n
 * z^n, z = e^{-i theta}: the Schur-Cohn reduction T(z) = conj(a_0) A(z) - a_N A*(z), A*(z) =
 * z^N conj(A(1/conj z)), has degree N - 1 and vanishes at every root of A on the unit circle
 * (there A* = z^N conj(A)); N - 1 of them leave a_1 z + a_0.  Its root, if no reduction was
 * degenerate (HB_DEGENERATE: a unique root on the circle) and |z| = 1 (HB_COSINE_SLACK),
 * goes through add_branch().  Returns whether it gave a root of D; false also without the
 * callback, or if it fails or gives non-finite coefficients. */
static bool delay_phase(const HB_ID(model) *m, hb_real omega, branch_state *b, int *nb,
                        hb_status *status)
{
    hb_real a[2 * HB_MAX_DEGREE + 2];
    hb_real re[HB_MAX_DEGREE + 1];
    hb_real im[HB_MAX_DEGREE + 1];
    hb_real den;
    hb_real zr;
    hb_real zi;
    hb_real mod;
    bool exact;
    int n = m->delay_degree;
    int i;
    int k;
    if ((m->delay_coefficients == NULL)
        || (m->delay_coefficients(m->params, omega, a) != HB_OK)) {
        return false;
    }
    for (i = 0; i <= n; ++i) {
        const int j = 2 * i; /* a_i = a[j] + i a[j + 1] */
        re[i] = a[j];
        im[i] = a[j + 1];
        if (!(isfinite(re[i]) && isfinite(im[i]))) {
            return false;
        }
    }
    while (n > 1) {
        hb_real scale = HB_K(0.0);
        const hb_real big = schur_cohn_step(re, im, n, &scale);
        if (!(big > HB_DEGENERATE * scale) || !isfinite(big)) {
            return false; /* two or more roots on the circle (or none resolved) */
        }
        --n;
    }
    den = re[1] * re[1] + im[1] * im[1];
    if (!(den > HB_K(0.0)) || !isfinite(den)) {
        return false;
    }
    zr = -(re[0] * re[1] + im[0] * im[1]) / den;
    zi = -(im[0] * re[1] - re[0] * im[1]) / den;
    mod = modulus(zr, zi);
    if (!(HB_FABS(mod - HB_K(1.0)) <= HB_COSINE_SLACK)) {
        return false;
    }
    zr /= mod;
    zi /= mod;
    { /* D(i omega) = A(z) on the circle, by Horner's rule, against its rounding level */
        const int top = 2 * m->delay_degree; /* a_N = a[top] + i a[top + 1] */
        hb_real vr = a[top];
        hb_real vi = a[top + 1];
        hb_real size = size_of(vr, vi);
        for (k = m->delay_degree - 1; k >= 0; --k) {
            const int j = 2 * k; /* a_k = a[j] + i a[j + 1] */
            const hb_real t = vr * zr - vi * zi + a[j];
            vi = vr * zi + vi * zr + a[j + 1];
            vr = t;
            size += size_of(a[j], a[j + 1]);
        }
        exact = size_of(vr, vi) <= HB_ROUNDING * size;
    }
    return add_branch(m, omega, HB_ATAN2(-zi, zr), false, exact, b, nb, status);
}

/* An interval (lo, hi) of frequencies with no branch inside at whose ends the number of
 * zeros of the delay polynomial inside the unit circle differs (n_lo, n_hi): it holds a
 * crossing frequency that was missed. */
typedef struct missed_interval {
    hb_real lo;
    hb_real hi;
    int n_lo;
    int n_hi;
} missed_interval;

/* inside_count() at x, or if that is undecided at x2 */
static bool count_at(const HB_ID(model) *m, hb_real x, hb_real x2, int *inside)
{
    return inside_count(m, x, inside) || inside_count(m, x2, inside);
}

/* Were all crossing frequencies found?  The number of zeros of the delay polynomial inside
 * the unit circle changes with omega only where one crosses it, by one for each (one branch
 * each, transversal): so across a frequency with c branches it changes by at most c and by c
 * modulo 2, and between branch frequencies not at all.  The samples: half the lowest
 * frequency (a root of the frequency polynomial or a branch), the midpoints between
 * consecutive distinct branch frequencies, and top (above every root).  HB_OK with
 * missed->lo = 0 if every change is explained; HB_OK with *missed an interval with no branch
 * frequency inside over which the count changes (a crossing frequency missed: the roots of
 * the frequency polynomial were not resolved in this precision; recover_frequencies()), found
 * by counting also within HB_SEPARATE of the branch frequency of an unexplained gap;
 * HB_PRECISION_LOST if the change within HB_SEPARATE of a branch frequency is not explained
 * or a count is undecided (a root within rounding of the circle at two points). */
static hb_status check_frequencies(const HB_ID(model) *m, hb_real lowest, hb_real top,
                                   const branch_state *b, int nb, missed_interval *missed)
{
    hb_real f[HB_MAX_BRANCHES];
    int mult[HB_MAX_BRANCHES];
    int nf = 0;
    int i;
    int j;
    int before = 0;
    int after = 0;
    hb_real lo;
    hb_real left;
    missed->lo = HB_K(0.0);
    for (i = 0; i < nb; ++i) { /* the distinct branch frequencies, ascending, with multiplicity */
        bool same = false;
        for (j = 0; j < nf; ++j) {
            if (HB_FABS(f[j] - b[i].omega) <= HB_DUPLICATE * f[j]) {
                ++mult[j];
                same = true;
            }
        }
        if (!same) {
            j = nf;
            while ((j > 0) && (f[j - 1] > b[i].omega)) {
                f[j] = f[j - 1];
                mult[j] = mult[j - 1];
                --j;
            }
            f[j] = b[i].omega;
            mult[j] = 1;
            ++nf;
        }
    }
    lo = lowest;
    if ((nf > 0) && (f[0] < lo)) {
        lo = f[0];
    }
    left = HB_K(0.5) * lo;
    if (!(top > lo) || !count_at(m, left, HB_K(0.25) * lo, &before)) {
        return HB_PRECISION_LOST;
    }
    for (j = 0; j <= nf; ++j) {
        /* the gap (left, right) holds f[j - 1] (none for j == 0) */
        const bool last = (j == nf);
        const hb_real right = last ? top : (HB_K(0.5) * (f[j] + ((j > 0) ? f[j - 1] : left)));
        const hb_real right2 = last ? (HB_K(1.5) * top)
                                    : (HB_K(0.7) * f[j] + HB_K(0.3) * ((j > 0) ? f[j - 1] : left));
        const int c = (j > 0) ? mult[j - 1] : 0;
        int change;
        if (!count_at(m, right, right2, &after)) {
            return HB_PRECISION_LOST;
        }
        change = after - before;
        if ((change > c) || (change < -c) || (((change + c) % 2) != 0)) {
            int below = before;
            int above = after;
            if (j > 0) {
                const hb_real fl = f[j - 1] * (HB_K(1.0) - HB_SEPARATE);
                const hb_real fh = f[j - 1] * (HB_K(1.0) + HB_SEPARATE);
                if (!((fl > left) && (fh < right) && inside_count(m, fl, &below)
                      && inside_count(m, fh, &above))) {
                    return HB_PRECISION_LOST;
                }
                change = above - below;
                if ((change > c) || (change < -c) || (((change + c) % 2) != 0)) {
                    return HB_PRECISION_LOST; /* within HB_SEPARATE of a branch frequency */
                }
                if (below == before) {
                    left = fh;
                    before = above;
                } else {
                    after = below;
                    missed->hi = fl;
                    missed->lo = left;
                    missed->n_lo = before;
                    missed->n_hi = below;
                    return HB_OK;
                }
            }
            missed->lo = left;
            missed->hi = right;
            missed->n_lo = before;
            missed->n_hi = after;
            return HB_OK;
        }
        left = right;
        before = after;
    }
    return HB_OK;
}

/* Find the crossing frequencies check_frequencies() says were missed: bisection on the
 * number of zeros of the delay polynomial inside the unit circle down to a relative width of
 * 8 epsilon (or to a point where the count is undecided: a root within rounding of the
 * circle), then the phase there from the delay polynomial (delay_phase(), polished on D);
 * at most HB_MAX_DEGREE of them.  HB_PRECISION_LOST if one cannot be found (undecided counts,
 * no unique root on the circle, or the polish fails). */
static hb_status recover_frequencies(const HB_ID(model) *m, hb_real lowest, hb_real top,
                                     branch_state *b, int *nb)
{
    int round;
    hb_status status = HB_OK;
    if (!HB_CHECK_FREQUENCIES || (m->delay_coefficients == NULL) || !(top > HB_K(0.0))
        || !(lowest > HB_K(0.0))) {
        return HB_OK;
    }
    for (round = 0; round <= HB_MAX_DEGREE; ++round) {
        missed_interval g;
        int it;
        int before = *nb;
        status = check_frequencies(m, lowest, top, b, *nb, &g);
        if ((status != HB_OK) || !(g.lo > HB_K(0.0))) {
            return status;
        }
        if (round == HB_MAX_DEGREE) {
            break;
        }
        for (it = 0; (it < HB_BRACKET_ITERATIONS) && (g.hi - g.lo > HB_K(8.0) * HB_EPSILON * g.hi);
             ++it) {
            const hb_real mid = HB_K(0.5) * (g.lo + g.hi);
            int n_mid = 0;
            if (!inside_count(m, mid, &n_mid)) {
                g.lo = mid; /* a root within rounding of the circle: the crossing is here */
                g.hi = mid;
            } else if (n_mid != g.n_lo) {
                g.hi = mid;
                g.n_hi = n_mid;
            } else {
                g.lo = mid;
            }
        }
        if (!delay_phase(m, HB_K(0.5) * (g.lo + g.hi), b, nb, &status) || (*nb == before)) {
            return (status != HB_OK) ? status : HB_PRECISION_LOST;
        }
    }
    return HB_PRECISION_LOST;
}

/* The phases theta of each frequency at which D(i omega) = 0: the unique root of the delay
 * polynomial on the unit circle (delay_phase()) where there is one; otherwise x = cos theta
 * a real root of E1(x; omega) in [-1, 1], sin theta = +-sqrt(1 - x^2), kept if D itself
 * vanishes there (after Newton polishing of its first branch).  b (room for
 * HB_MAX_BRANCHES) and *nb are written on HB_OK. */
static hb_status branches(const HB_ID(model) *m, branch_state *b, int *nb)
{
    hb_real w[HB_MAX_DEGREE];
    hb_real top = HB_K(0.0);
    const int degree = m->elimination_degree;
    int i;
    int n = 0;
    int found = 0;
    hb_status status = frequency_roots(m, w, &n, &top);
    for (i = 0; (i < n) && (status == HB_OK); ++i) {
        hb_real e[HB_MAX_DEGREE + 1];
        hb_real x[HB_MAX_DEGREE];
        hb_real big = HB_K(0.0);
        int j;
        int nx = 0;
        int first = 0;
        int deg = degree;
        bool finite = true;
        if (delay_phase(m, w[i], b, &found, &status) || (status != HB_OK)) {
            continue; /* the unique phase on the unit circle (or a cap reached: the end) */
        }
        if (m->elimination_coefficients(m->params, w[i], e) != HB_OK) {
            continue; /* E1 undefined at this omega: no crossing frequency */
        }
        for (j = 0; j <= degree; ++j) {
            if (!isfinite(e[j])) {
                finite = false;
            }
        }
        if (!finite) {
            continue; /* the same: E1 has no value at this omega */
        }
        while ((deg > 0) && is_zero(e[first])) {
            ++first; /* leading zeros: a polynomial of lower degree */
            --deg;
        }
        for (j = first; j <= degree; ++j) {
            big = (HB_FABS(e[j]) > big) ? HB_FABS(e[j]) : big;
        }
        if ((deg == 0) || !(big > HB_K(0.0))) {
            continue;
        }
        for (j = first; j <= degree; ++j) {
            e[j] /= big;
        }
        status = real_roots_in(&e[first], deg, -HB_ROOT_MARGIN, HB_ROOT_MARGIN, x, &nx, NULL,
                               NULL);
        for (j = 0; (j < nx) && (status == HB_OK); ++j) {
            add_phases(m, w[i], x[j], b, &found, &status);
        }
    }
    if ((status == HB_OK) && (n > 0)) {
        status = recover_frequencies(m, w[0], top, b, &found);
    }
    if (status == HB_OK) {
        *nb = found;
    }
    return status;
}

/* Re d lambda/d tau at lambda = i omega and delay tau, finite; written on HB_OK. */
static hb_status sensitivity(const HB_ID(model) *m, hb_real omega, hb_real tau, hb_real *re)
{
    hb_real r = HB_K(0.0);
    hb_real im = HB_K(0.0);
    hb_status status = m->root_sensitivity(m->params, tau, HB_K(0.0), omega, &r, &im);
    if ((status == HB_OK) && !(isfinite(r) && isfinite(im))) {
        status = HB_NONFINITE;
    }
    if (status == HB_OK) {
        *re = r;
    }
    return status;
}

static hb_status branch_count(const branch_state *b, hb_real tau, hb_real *n);

/* The crossings of every branch from its next one b[i].k up to tau_max, counted without a walk
 * (branch_count()), added to *total; HB_LIMIT_REACHED (with *total = HB_MAX_CROSSINGS) if
 * the sum exceeds HB_MAX_CROSSINGS: exactly the count and status of a walk over them. */
static hb_status count_rest(const branch_state *b, int nb, hb_real tau_max, int *total)
{
    hb_real sum = (hb_real)*total;
    int i;
    for (i = 0; i < nb; ++i) {
        hb_real n = HB_K(0.0);
        if (!(branch_tau(&b[i], b[i].k) <= tau_max)) {
            continue;
        }
        if ((branch_count(&b[i], tau_max, &n) != HB_OK) || (sum + n > (hb_real)HB_MAX_CROSSINGS)) {
            *total = HB_MAX_CROSSINGS;
            return HB_LIMIT_REACHED;
        }
        sum += n;
    }
    *total = (int)sum;
    return HB_OK;
}

/* Can the number of unstable roots still go down: has a branch of direction -1 (constant
 * along a branch) a crossing left below tau_max?  Written to *can on HB_OK. */
static hb_status can_stabilise(const HB_ID(model) *m, const branch_state *b, int nb,
                               hb_real tau_max, bool *can)
{
    int i;
    *can = false;
    for (i = 0; (i < nb) && !*can; ++i) {
        const hb_real t = branch_tau(&b[i], b[i].k);
        hb_real re = HB_K(0.0);
        if (t <= tau_max) {
            const hb_status status = sensitivity(m, b[i].omega, t, &re);
            if (status != HB_OK) {
                return status;
            }
            *can = re < HB_K(0.0);
        }
    }
    return HB_OK;
}

/* Walk the crossings in order of tau up to tau_max (merging the branches of every phase).
 * Stores up to capacity of them in buf and counts the rest without walking them
 * (count_rest()) if critical is NULL; stops at the first loss of stability if critical is
 * not NULL (then *critical and *found are set), or as soon as the system is unstable with
 * no stabilising crossing left below tau_max (can_stabilise()).  *count is written on HB_OK
 * and HB_LIMIT_REACHED.  At most min(capacity, HB_MAX_CROSSINGS) candidates are walked
 * (HB_MAX_CROSSINGS with critical). */
static hb_status scan(const HB_ID(model) *m, hb_real tau_max, HB_ID(crossing) *buf, int capacity,
                      int *count, HB_ID(crossing) *critical, bool *found, int *at_zero)
{
    branch_state b[HB_MAX_BRANCHES];
    int nb = 0;
    int total = 0;
    int n_unstable = 0;
    int scanned;
    bool stop = false;
    bool checked = false;
    hb_status status;
    if (!(isfinite(tau_max) && (tau_max > HB_K(0.0)))) {
        return HB_INVALID_ARGUMENT;
    }
    status = zero_delay_count(m, &n_unstable);
    if (status != HB_OK) {
        return status;
    }
    if (at_zero != NULL) {
        *at_zero = n_unstable;
    }
    status = branches(m, b, &nb);
    if (status != HB_OK) {
        return status;
    }
    for (scanned = 0; (scanned <= HB_MAX_CROSSINGS) && !stop; ++scanned) {
        HB_ID(crossing) x;
        hb_real tau = HB_K(0.0);
        hb_real w;
        hb_real re = HB_K(0.0);
        int i;
        int best = -1;
        if ((critical == NULL) && (total >= capacity)) {
            /* the buffer is full: the rest is counted, not walked (nor evaluated) */
            status = count_rest(b, nb, tau_max, &total);
            *count = total;
            return status;
        }
        if ((critical != NULL) && (n_unstable > 0) && !checked) {
            /* unstable: stability can be lost again only after a stabilising crossing */
            bool can = false;
            checked = true;
            status = can_stabilise(m, b, nb, tau_max, &can);
            if (status != HB_OK) {
                return status;
            }
            if (!can) {
                break; /* unstable up to tau_max: no loss of stability to find */
            }
        }
        for (i = 0; i < nb; ++i) {
            const hb_real t = branch_tau(&b[i], b[i].k);
            if ((t <= tau_max) && ((best < 0) || (t < tau))) {
                best = i;
                tau = t;
            }
        }
        if (best < 0) {
            break; /* every remaining candidate is above tau_max */
        }
        if (scanned == HB_MAX_CROSSINGS) {
            *count = total;
            return HB_LIMIT_REACHED;
        }
        /* the branch is polished: D depends on tau only through lambda tau, so every
         * tau_k = (theta + 2 pi k)/omega of it is a root as exactly as its first */
        w = b[best].omega;
        x.branch = b[best].k;
        b[best].k += 1;
        status = sensitivity(m, w, tau, &re);
        if (status != HB_OK) {
            return status;
        }
        x.tau = tau;
        x.omega = w;
        x.re_dlambda_dtau = re;
        x.direction = sign_of(re);
        if ((buf != NULL) && (total < capacity)) {
            buf[total] = x;
        }
        ++total;
        if (critical != NULL) {
            const int n_new = n_unstable + 2 * x.direction;
            if ((n_unstable == 0) && (n_new > 0)) {
                *critical = x;
                *found = true;
                stop = true;
            }
            n_unstable = n_new;
        }
    }
    *count = total;
    return HB_OK;
}

hb_status HB_ID(crossings)(const HB_ID(model) *m, hb_real tau_max, HB_ID(crossing) *out,
                           int capacity, int *count)
{
    hb_status status;
    int total = 0;
    if (!model_is_valid(m) || (count == NULL) || (capacity < 0)
        || ((out == NULL) && (capacity > 0))) {
        return HB_INVALID_ARGUMENT;
    }
    status = scan(m, tau_max, out, capacity, &total, NULL, NULL, NULL);
    if ((status != HB_OK) && (status != HB_LIMIT_REACHED)) {
        return status;
    }
    *count = total;
    if (status != HB_OK) {
        return status;
    }
    return (total > capacity) ? HB_BUFFER_TOO_SMALL : HB_OK;
}

hb_status HB_ID(critical_delay)(const HB_ID(model) *m, hb_real tau_max, HB_ID(crossing) *critical)
{
    int at_zero = 0;
    return HB_ID(first_instability)(m, tau_max, critical, &at_zero);
}

hb_status HB_ID(first_instability)(const HB_ID(model) *m, hb_real tau_max,
                                   HB_ID(crossing) *critical, int *unstable_at_zero)
{
    HB_ID(crossing) x;
    hb_status status;
    int total = 0;
    int at_zero = 0;
    bool found = false;
    if (!model_is_valid(m) || (critical == NULL) || (unstable_at_zero == NULL)) {
        return HB_INVALID_ARGUMENT;
    }
    status = scan(m, tau_max, NULL, 0, &total, &x, &found, &at_zero);
    if (status != HB_OK) {
        return status;
    }
    if (!found) {
        return HB_NO_CROSSING;
    }
    *critical = x;
    *unstable_at_zero = at_zero;
    return HB_OK;
}

/* The number of k >= b->k with branch_tau(b, k) <= tau, given branch_tau(b, b->k) <= tau:
 * floor((tau omega - theta) / 2 pi) - k + 1, corrected by at most one step each way so that
 * it agrees with the walk's test branch_tau <= tau.  Written to *n (a whole number, >= 1)
 * on HB_OK; HB_LIMIT_REACHED if it exceeds HB_MAX_CROSSINGS. */
static hb_status branch_count(const branch_state *b, hb_real tau, hb_real *n)
{
    const hb_real k_max = HB_FLOOR((tau * b->omega - b->theta) / HB_TWO_PI);
    hb_real last;
    if (!(k_max - (hb_real)b->k + HB_K(1.0) <= (hb_real)HB_MAX_CROSSINGS)) {
        return HB_LIMIT_REACHED; /* also for an overflowed tau omega */
    }
    last = (k_max < (hb_real)b->k) ? (hb_real)b->k : k_max;
    /* here b->k <= last <= b->k + HB_MAX_CROSSINGS: an int */
    if (branch_tau(b, (int)last + 1) <= tau) {
        last += HB_K(1.0);
    } else if ((last > (hb_real)b->k) && (branch_tau(b, (int)last) > tau)) {
        last -= HB_K(1.0);
    } else {
        /* floor was exact */
    }
    if (!(last - (hb_real)b->k + HB_K(1.0) <= (hb_real)HB_MAX_CROSSINGS)) {
        return HB_LIMIT_REACHED;
    }
    *n = last - (hb_real)b->k + HB_K(1.0);
    return HB_OK;
}

hb_status HB_ID(unstable_root_count)(const HB_ID(model) *m, hb_real tau, int *count)
{
    branch_state b[HB_MAX_BRANCHES];
    hb_real total;
    int i;
    int nb = 0;
    int n0 = 0;
    hb_status status;
    if (!model_is_valid(m) || (count == NULL) || !(isfinite(tau) && (tau > HB_K(0.0)))) {
        return HB_INVALID_ARGUMENT;
    }
    status = zero_delay_count(m, &n0);
    if (status != HB_OK) {
        return status;
    }
    status = branches(m, b, &nb);
    if (status != HB_OK) {
        return status;
    }
    total = (hb_real)n0; /* whole numbers far below 2^53: exact in double */
    for (i = 0; i < nb; ++i) {
        /* crossings of one branch all have the direction of its first one: e^{i omega tau_k}
         * is the same for every k */
        const hb_real t0 = branch_tau(&b[i], b[i].k);
        hb_real re = HB_K(0.0);
        hb_real n_k = HB_K(0.0);
        int direction;
        if (t0 > tau) {
            continue;
        }
        status = sensitivity(m, b[i].omega, t0, &re);
        if (status != HB_OK) {
            return status;
        }
        status = branch_count(&b[i], tau, &n_k);
        if (status != HB_OK) {
            return status;
        }
        direction = sign_of(re);
        total += HB_K(2.0) * (hb_real)direction * n_k;
        if ((total > (hb_real)INT_MAX) || (total < (hb_real)INT_MIN)) {
            return HB_LIMIT_REACHED;
        }
    }
    if (total < HB_K(0.0)) {
        return HB_NO_SOLUTION; /* a crossing frequency was missed: no count to give */
    }
    *count = (int)total;
    return HB_OK;
}
