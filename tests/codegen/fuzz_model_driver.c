/* Fuzz driver for one model's generated C library (tests/codegen/test_model_fuzz.py).
 *
 * One source for every model of generated/<model>/ (and any rendered description): the
 * model is chosen on the command line,
 *
 *   cc ... -DFUZZ_MODEL=paper -DFUZZ_MODEL_UPPER=PAPER '-DFUZZ_MODEL_HEADER="paper.h"'
 *          -DFUZZ_STATES=4 -DFUZZ_RHS_INPUTS=4 -DFUZZ_CONTROL_INPUTS=3 -DFUZZ_HAS_A=0
 *          -DFUZZ_SATURATED=1
 *          fuzz_model_driver.c paper.c hb_runtime.c -lm
 *
 * FUZZ_MODEL is the C prefix of functions and types (paper_crossings, paper_params),
 * FUZZ_MODEL_UPPER that of the model's macros (PAPER_MAX_FREQUENCIES), FUZZ_STATES the number
 * of state arguments of <prefix>_scaled_rhs before tau, FUZZ_RHS_INPUTS that of <prefix>_rhs,
 * FUZZ_CONTROL_INPUTS that of <prefix>_control_torque, FUZZ_HAS_A 1 if the parameter struct
 * has the acceleration gain A, FUZZ_SATURATED 1 if the control torque is saturated
 * (|Q| <= alpha).  Statuses are the runtime's hb_status (HB_OK, ...).
 *
 * Usage: fuzz_model_driver N_CLOSED N_ROOTS SEED.  Draws N_CLOSED input sets mixing plausible
 * values with NaN, +-Inf, zeros, negative, tiny and huge numbers and calls every closed form,
 * <prefix>_model (with the runtime's hb_frequency_roots and hb_unstable_roots_at_zero_delay on
 * the bound model), <prefix>_frequency_roots and <prefix>_unstable_roots_at_zero_delay on each;
 * on N_ROOTS of them (evenly spread) also the crossing walk (<prefix>_crossings with a large
 * and a tiny or NULL buffer, <prefix>_critical_delay, <prefix>_hopf_point), the root count
 * <prefix>_unstable_root_count and both batch calls.  The contract checked:
 *   - every status is one the header documents for that function;
 *   - OK -> every output finite; not OK -> the outputs untouched (the header's "written only
 *     on success"; the count of <prefix>_crossings is also written with BUFFER_TOO_SMALL and
 *     LIMIT_REACHED, its buffer is scratch); the parameters are never modified;
 *   - NULL pointers, negative counts and scalar arguments outside their documented domain ->
 *     HB_INVALID_ARGUMENT; parameters outside the domain of <prefix>_check_parameters ->
 *     HB_INVALID_PARAMETER (either of the two when both are wrong); plausible inputs -> HB_OK
 *     (steady amplitude: HB_OK or HB_NO_SOLUTION as the sign of its radicand says);
 *   - the root solvers agree with each other (counts, buffers, the critical crossing, the
 *     Hopf point and the closed forms there, the unstable-root count and the crossing list,
 *     the batch calls and the single ones) and their results lie where the header says
 *     (0 < tau <= tau_max, sorted, ...).
 * Prints the status messages, per function the calls and how many of the fuzzed ones gave
 * each status (0 .. HB_LIMIT_REACHED, then any other value), the default point's Hopf point
 * and a summary; exit 1 on a breach.  Every breach is printed with the whole input (%.17g) so
 * that it can be reproduced.
 */
#if !defined(FUZZ_MODEL) || !defined(FUZZ_MODEL_UPPER) || !defined(FUZZ_MODEL_HEADER) \
    || !defined(FUZZ_STATES) || !defined(FUZZ_RHS_INPUTS) || !defined(FUZZ_CONTROL_INPUTS) \
    || !defined(FUZZ_HAS_A) || !defined(FUZZ_SATURATED)
#error "compile with -DFUZZ_MODEL, -DFUZZ_MODEL_UPPER, -DFUZZ_MODEL_HEADER, -DFUZZ_STATES, -DFUZZ_RHS_INPUTS, -DFUZZ_CONTROL_INPUTS, -DFUZZ_HAS_A, -DFUZZ_SATURATED"
#endif

#include FUZZ_MODEL_HEADER

/* -DFUZZ_FLOAT=1: the float library (<name>_float_*, the float runtime hbf_*) */
#ifndef FUZZ_FLOAT
#define FUZZ_FLOAT 0
#endif
#if FUZZ_FLOAT
typedef float real;
#define RT(name) hbf_##name
#else
typedef double real;
#define RT(name) hb_##name
#endif

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define FZ_PASTE_(a, b) a##_##b
#define FZ_PASTE(a, b) FZ_PASTE_(a, b)
#define FZ_STR_(x) #x
#define FZ_STR(x) FZ_STR_(x)
/* FN(crossings) -> paper_crossings, FN(params) -> paper_params; UP(X) -> PAPER_X */
#define FN(name) FZ_PASTE(FUZZ_MODEL, name)
#define UP(name) FZ_PASTE(FUZZ_MODEL_UPPER, name)

typedef FN(params) params_t;
typedef FN(hopf_result) hopf_result_t;

/* FZ_ARGS(3, s) -> (s)[0], (s)[1], (s)[2] */
#define FZ_ARGS_1(s) (s)[0]
#define FZ_ARGS_2(s) FZ_ARGS_1(s), (s)[1]
#define FZ_ARGS_3(s) FZ_ARGS_2(s), (s)[2]
#define FZ_ARGS_4(s) FZ_ARGS_3(s), (s)[3]
#define FZ_ARGS_5(s) FZ_ARGS_4(s), (s)[4]
#define FZ_ARGS_6(s) FZ_ARGS_5(s), (s)[5]
#define FZ_ARGS_7(s) FZ_ARGS_6(s), (s)[6]
#define FZ_ARGS_8(s) FZ_ARGS_7(s), (s)[7]
#define FZ_ARGS_(n, s) FZ_ARGS_##n(s)
#define FZ_ARGS(n, s) FZ_ARGS_(n, s)
#if FUZZ_STATES < 1 || FUZZ_STATES > 8 || FUZZ_RHS_INPUTS < 1 || FUZZ_RHS_INPUTS > 8 \
    || FUZZ_CONTROL_INPUTS < 1 || FUZZ_CONTROL_INPUTS > 8
#error "1 to 8 arguments of scaled_rhs, rhs and control_torque are supported"
#endif

#define N_FREQ_COEFFS (UP(FREQUENCY_DEGREE) + 1)
#define N_ELIM_COEFFS (UP(ELIMINATION_DEGREE) + 1)
#define N_DELAY_COEFFS (2 * UP(DELAY_DEGREE) + 2)
/* the large crossing buffer; plausible inputs have far fewer crossings below tau_max <= 2 */
#define BIG_CAPACITY 256
/* A crossing walk with omega_max tau_max above LONG_WALK (about 1600 crossings per phase;
 * plausible inputs have below 50) mostly ends in HB_LIMIT_REACHED after HB_MAX_CROSSINGS
 * candidates, some 20 ms under the sanitizers, 3000 times a plausible set's walk: such root
 * sets (about 3 % of them, from huge gains) are walked to their tau_max once in
 * LONG_WALK_SAMPLE (counted: "long walks"); the others get a tau_max drawn in
 * (0, LONG_WALK / omega_max], the same parameters on a walk of plausible length. */
#define LONG_WALK 1e4
#define LONG_WALK_SAMPLE 64
/* the byte every output is filled with before a call ("written only on success") */
#define SENTINEL 0xA5

/* ---- the public functions, for the call counts the test compares with the header ---- */
enum {
    F_CHECK, F_DERIVED, F_FREQ_COEFFS, F_ELIM_COEFFS, F_DELAY_COEFFS, F_AXIS_POLYS, F_CHARACTERISTIC, F_ON_AXIS,
    F_SENSITIVITY, F_ZERO_DELAY, F_STATIC, F_D_SUBDIVISION, F_HOPF, F_HOPF_DIRECT, F_AMPLITUDE,
    F_DELTA_SPLIT, F_ALPHA_B, F_TORQUE, F_FOOT, F_PLANT, F_RHS, F_RHS_JAC, F_SCALED, F_SCALED_JAC, F_MODEL, F_FREQ_ROOTS,
    F_UNSTABLE, F_CROSSINGS, F_CRITICAL, F_HOPF_POINT, F_ROOT_COUNT, F_ROOT_COUNT_BATCH,
    F_HOPF_BATCH, F_MESSAGE, F_COUNT
};
static const char *const fn_names[F_COUNT] = {
    FZ_STR(FN(check_parameters)), FZ_STR(FN(derived_parameters)),
    FZ_STR(FN(frequency_coefficients)), FZ_STR(FN(elimination_coefficients)),
    FZ_STR(FN(delay_coefficients)),
    FZ_STR(FN(axis_polynomials)), FZ_STR(FN(characteristic_function)), FZ_STR(FN(characteristic_on_axis)),
    FZ_STR(FN(root_sensitivity)), FZ_STR(FN(zero_delay_polynomial)),
    FZ_STR(FN(static_boundary)), FZ_STR(FN(d_subdivision)), FZ_STR(FN(hopf_coefficients)),
    FZ_STR(FN(hopf_coefficients_direct)), FZ_STR(FN(steady_amplitude)),
    FZ_STR(FN(delta_split)), FZ_STR(FN(alpha_bautin)),
    FZ_STR(FN(control_torque)), FZ_STR(FN(foot_moment)), FZ_STR(FN(plant_acceleration)),
    FZ_STR(FN(rhs)), FZ_STR(FN(rhs_jacobian)), FZ_STR(FN(scaled_rhs)),
    FZ_STR(FN(scaled_rhs_jacobian)), FZ_STR(FN(model)), FZ_STR(FN(frequency_roots)),
    FZ_STR(FN(unstable_roots_at_zero_delay)), FZ_STR(FN(crossings)), FZ_STR(FN(critical_delay)),
    FZ_STR(FN(hopf_point)), FZ_STR(FN(unstable_root_count)),
    FZ_STR(FN(unstable_root_count_batch)), FZ_STR(FN(hopf_point_batch)), "hb_status_message"};
static long ncalls[F_COUNT];
/* statuses of the fuzzed calls (NULL-pointer calls not included), per function */
#define N_STATUS (HB_PRECISION_LOST + 2)
static long nstatus[F_COUNT][N_STATUS];

static void tally(int fn, int st)
{
    ++ncalls[fn];
    ++nstatus[fn][st >= 0 && st < N_STATUS - 1 ? st : N_STATUS - 1];
}

/* ---- statuses: the documented sets, as bit masks ---- */
#define BIT(s) (1u << (unsigned)(s))
#define M_OK BIT(HB_OK)
#define M_ARG BIT(HB_INVALID_ARGUMENT)
#define M_PAR BIT(HB_INVALID_PARAMETER)
#define M_NONFINITE BIT(HB_NONFINITE)
#define M_NO_SOLUTION BIT(HB_NO_SOLUTION)
#define M_NO_CROSSING BIT(HB_NO_CROSSING)
#define M_SMALL BIT(HB_BUFFER_TOO_SMALL)
#define M_LIMIT BIT(HB_LIMIT_REACHED)
#define M_LOST BIT(HB_PRECISION_LOST) /* the float runtime's crossing-frequency check */
/* closed forms, frequency_roots, unstable_roots_at_zero_delay: "@return HB_OK;
 * HB_INVALID_ARGUMENT, HB_INVALID_PARAMETER, HB_NONFINITE" */
#define DOC_CLOSED (M_OK | M_ARG | M_PAR | M_NONFINITE)
#define DOC_AMPLITUDE (DOC_CLOSED | M_NO_SOLUTION)
#define DOC_CHECK (M_OK | M_ARG | M_PAR)
#define DOC_CROSSINGS (DOC_CLOSED | M_SMALL | M_LIMIT | M_LOST)
#define DOC_CRITICAL (DOC_CLOSED | M_NO_CROSSING | M_LIMIT | M_LOST)
#define DOC_ROOT_COUNT (DOC_CLOSED | M_LIMIT | M_NO_SOLUTION | M_LOST)
#define DOC_COUNT_BATCH (M_OK | M_ARG | M_PAR)
#define DOC_HOPF_BATCH (M_OK | M_ARG | M_NO_CROSSING)

/* status st is in the set mask (no shift by a negative or too large value) */
static int in_set(int st, unsigned mask)
{
    return st >= 0 && st < 32 && ((mask >> st) & 1u) != 0;
}

/* ---- random inputs ---- */
static unsigned long long state = 88172645463325252ULL;

static double uniform(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return (double)(state >> 11) * (1.0 / 9007199254740992.0);
}

static real special(void)
{
#if FUZZ_FLOAT
    /* the same classes in float: tiny, denormal, huge, beyond the square root of the range */
    static const real values[] = {0.0f, -0.0f, -1.0f, 1.0f, 1e-38f, 1e-45f, -1e-45f, 3e38f,
                                  -3e38f, 1e30f, -1e30f, 1e10f, -1e10f, 3.0f, 0.9999999f};
#else
    static const real values[] = {0.0, -0.0, -1.0, 1.0, 1e-308, 5e-324, -5e-324, 1e308,
                                    -1e308, 1e200, -1e200, 1e20, -1e20, 3.0, 0.999999999};
#endif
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

/* a plausible value in [lo, hi] with probability 0.8, else a special one (*plain = 0) */
static real draw(real lo, real hi, int *plain)
{
    if (uniform() < 0.8) {
        return lo + (hi - lo) * uniform();
    }
    *plain = 0;
    return special();
}

/* ---- one input set, kept for the breach messages ---- */
typedef struct input {
    long i;
    params_t p;
    real tau, omega, lre, lim, tau_s, re_gamma, re_delta, tau_c, varphi, torque, tau_max,
        tau_q;
    real states[FUZZ_STATES], rhs_in[FUZZ_RHS_INPUTS], control[FUZZ_CONTROL_INPUTS];
    int capacity;
} input;

static long breaches = 0;
/* <prefix>_unstable_root_count: HB_OK with a negative count (see fuzz_root_count) */
static long negative_counts = 0;

static void print_values(const char *name, const real *v, int n)
{
    int k;
    fprintf(stderr, " %s", name);
    for (k = 0; k < n; ++k) {
        fprintf(stderr, " %.17g", v[k]);
    }
}

static void print_input(const input *in)
{
    fprintf(stderr, "  params {k_t %.17g, mg %.17g, l %.17g, J_A %.17g, k_f %.17g, F %.17g, "
            "P %.17g, D %.17g, alpha %.17g", in->p.k_t, in->p.mg, in->p.l, in->p.J_A,
            in->p.k_f, in->p.F, in->p.P, in->p.D, in->p.alpha);
#if FUZZ_HAS_A
    fprintf(stderr, ", A %.17g", in->p.A);
#endif
    fprintf(stderr, "}\n  tau %.17g omega %.17g lambda %.17g%+.17gi tau(sensitivity) %.17g "
            "Re gamma %.17g Re Delta %.17g tau_c %.17g varphi %.17g Q %.17g tau_max %.17g "
            "tau(count) %.17g capacity %d\n ", in->tau, in->omega, in->lre, in->lim, in->tau_s,
            in->re_gamma, in->re_delta, in->tau_c, in->varphi, in->torque, in->tau_max,
            in->tau_q, in->capacity);
    print_values("states", in->states, FUZZ_STATES);
    print_values("rhs", in->rhs_in, FUZZ_RHS_INPUTS);
    print_values("control", in->control, FUZZ_CONTROL_INPUTS);
    fprintf(stderr, "\n");
}

static void breach(const input *in, int fn, const char *what, int status)
{
    if (breaches < 20) {
        fprintf(stderr, "breach at input %ld: %s: %s (status %d)\n", in ? in->i : -1L,
                fn_names[fn], what, status);
        if (in != NULL) {
            print_input(in);
        }
    }
    ++breaches;
}

static int all_finite(const real *v, size_t n)
{
    size_t k;
    for (k = 0; k < n; ++k) {
        if (!isfinite(v[k])) {
            return 0;
        }
    }
    return 1;
}

/* a block of SENTINEL bytes (set in main) to compare outputs with */
static unsigned char sentinels[1024];

static int untouched(const void *mem, size_t size)
{
    const unsigned char *b = (const unsigned char *)mem;
    size_t k;
    for (k = 0; k < size; k += sizeof sentinels) {
        const size_t part = size - k < sizeof sentinels ? size - k : sizeof sentinels;
        if (memcmp(b + k, sentinels, part) != 0) {
            return 0;
        }
    }
    return 1;
}

static int pos(real x)
{
    return isfinite(x) && x > 0.0;
}

/* The expected statuses of a call whose pointers are valid: HB_INVALID_ARGUMENT if a scalar
 * argument is outside its domain, HB_INVALID_PARAMETER if the parameters are, the plausible
 * set if everything is plausible; otherwise anything the header documents. */
typedef struct verdict {
    int params_valid, params_plain;
} verdict;

static unsigned expected(const verdict *v, int arg_bad, int arg_plain, unsigned plausible,
                         unsigned doc)
{
    if (arg_bad) {
        return v->params_valid ? M_ARG : (M_ARG | M_PAR);
    }
    if (!v->params_valid) {
        return M_PAR;
    }
    if (v->params_plain && arg_plain) {
        return plausible;
    }
    return doc;
}

/* The contract of one closed-form call: a documented status among the expected ones;
 * OK -> every double of the output finite; not OK -> the output untouched. */
static void closed(const input *in, int fn, hb_status st, unsigned want, unsigned doc,
                   const void *out, size_t size)
{
    tally(fn, st);
    if (!in_set(st, doc)) {
        breach(in, fn, "undocumented status", st);
        return;
    }
    if (!in_set(st, want)) {
        breach(in, fn, "unexpected status", st);
    }
    if (st == HB_OK) {
        real v[64];
        if (size > sizeof v || size % sizeof(real) != 0) {
            breach(in, fn, "driver: output is not an array of doubles", st);
            return;
        }
        memcpy(v, out, size);
        if (!all_finite(v, size / sizeof(real))) {
            breach(in, fn, "status OK with a non-finite output", st);
        }
    } else if (!untouched(out, size)) {
        breach(in, fn, "output written although the status is not OK", st);
    }
}

/* NULL where an output pointer or the parameters belong (or a negative count) ->
 * HB_INVALID_ARGUMENT */
static void rejected(const input *in, int fn, hb_status st)
{
    ++ncalls[fn];
    if (st != HB_INVALID_ARGUMENT) {
        breach(in, fn, "a NULL pointer or a negative count not rejected with "
               "HB_INVALID_ARGUMENT", st);
    }
}

/* the domain of check_parameters as the header documents it */
static int documented_valid(const params_t *p)
{
    const real v[] = {p->k_t, p->mg, p->l, p->J_A, p->k_f, p->F, p->P, p->D, p->alpha
#if FUZZ_HAS_A
                        , p->A
#endif
    };
    if (!all_finite(v, sizeof v / sizeof v[0])) {
        return 0;
    }
#if FUZZ_HAS_A
    if (!(fabs(p->A) < 1.0)) {
        return 0;
    }
#endif
    return p->J_A > 0.0 && p->alpha > 0.0 && p->mg > 0.0 && p->l > 0.0 && p->k_t >= 0.0
           && p->k_f >= 0.0 && p->k_t + p->k_f > 0.0;
}

static int any_bad(const real *v, int n)
{
    return !all_finite(v, (size_t)n);
}

/* ---- the closed forms, frequency roots and zero-delay count on one input set ---- */
typedef struct plain_flags {
    int tau, omega, lambda, tau_s, states, rhs, control, amplitude, varphi, torque;
} plain_flags;

static void fuzz_closed(const input *in, const verdict *v, const plain_flags *pl, int *n0,
                        hb_status *st_n0, real *omega_max)
{
    const params_t *p = &in->p;
    const int bad_tau = !pos(in->tau), bad_omega = !pos(in->omega);
    const int bad_lambda = !(isfinite(in->lre) && isfinite(in->lim));
    const int bad_tau_s = !(isfinite(in->tau_s) && in->tau_s >= 0.0);
    const int bad_states = any_bad(in->states, FUZZ_STATES);
    const int bad_rhs = any_bad(in->rhs_in, FUZZ_RHS_INPUTS);
    const int bad_control = any_bad(in->control, FUZZ_CONTROL_INPUTS);
    const real zeros[8] = {0.0};
    hb_status st;
    int k;

    {
        FN(derived) d;
        memset(&d, SENTINEL, sizeof d);
        st = FN(derived_parameters)(p, &d);
        closed(in, F_DERIVED, st, expected(v, 0, 1, M_OK, DOC_CLOSED), DOC_CLOSED, &d,
               sizeof d);
        rejected(in, F_DERIVED, FN(derived_parameters)(NULL, &d));
        rejected(in, F_DERIVED, FN(derived_parameters)(p, NULL));
    }
    {
        real c[N_FREQ_COEFFS];
        memset(c, SENTINEL, sizeof c);
        st = FN(frequency_coefficients)(p, c);
        closed(in, F_FREQ_COEFFS, st, expected(v, 0, 1, M_OK, DOC_CLOSED), DOC_CLOSED, c,
               sizeof c);
        if (st == HB_OK && c[0] != 1.0) {
            breach(in, F_FREQ_COEFFS, "the frequency polynomial is not monic", st);
        }
        rejected(in, F_FREQ_COEFFS, FN(frequency_coefficients)(NULL, c));
        rejected(in, F_FREQ_COEFFS, FN(frequency_coefficients)(p, NULL));
    }
    {
        real e[N_ELIM_COEFFS];
        memset(e, SENTINEL, sizeof e);
        st = FN(elimination_coefficients)(p, in->omega, e);
        closed(in, F_ELIM_COEFFS, st,
               expected(v, bad_omega, pl->omega, M_OK, DOC_CLOSED), DOC_CLOSED, e, sizeof e);
        rejected(in, F_ELIM_COEFFS, FN(elimination_coefficients)(NULL, 1.0, e));
        rejected(in, F_ELIM_COEFFS, FN(elimination_coefficients)(p, 1.0, NULL));
    }
    {
        real a[N_DELAY_COEFFS];
        memset(a, SENTINEL, sizeof a);
        st = FN(delay_coefficients)(p, in->omega, a);
        closed(in, F_DELAY_COEFFS, st,
               expected(v, bad_omega, pl->omega, M_OK, DOC_CLOSED), DOC_CLOSED, a, sizeof a);
        rejected(in, F_DELAY_COEFFS, FN(delay_coefficients)(NULL, 1.0, a));
        rejected(in, F_DELAY_COEFFS, FN(delay_coefficients)(p, 1.0, NULL));
    }
    {
        real parts[4];
        const real x = in->lre / 2.0; /* in [-1, 1] for plausible input */
        memset(parts, SENTINEL, sizeof parts);
        st = FN(axis_polynomials)(p, in->omega, x, parts);
        closed(in, F_AXIS_POLYS, st,
               expected(v, bad_omega || !isfinite(x), pl->omega && pl->lambda, M_OK, DOC_CLOSED),
               DOC_CLOSED, parts, sizeof parts);
        rejected(in, F_AXIS_POLYS, FN(axis_polynomials)(NULL, 1.0, 0.5, parts));
        rejected(in, F_AXIS_POLYS, FN(axis_polynomials)(p, 1.0, 0.5, NULL));
    }
    {
        FN(characteristic) ch;
        memset(&ch, SENTINEL, sizeof ch);
        st = FN(characteristic_function)(p, in->tau, in->lre, in->lim, &ch);
        closed(in, F_CHARACTERISTIC, st,
               expected(v, bad_tau || bad_lambda, pl->tau && pl->lambda, M_OK, DOC_CLOSED),
               DOC_CLOSED, &ch, sizeof ch);
        rejected(in, F_CHARACTERISTIC, FN(characteristic_function)(NULL, 0.1, 0.0, 1.0, &ch));
        rejected(in, F_CHARACTERISTIC, FN(characteristic_function)(p, 0.1, 0.0, 1.0, NULL));
    }
    {
        RT(on_axis) ax;
        memset(&ax, SENTINEL, sizeof ax);
        st = FN(characteristic_on_axis)(p, in->omega, in->tau, &ax);
        closed(in, F_ON_AXIS, st,
               expected(v, bad_omega || bad_tau, pl->omega && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, &ax, sizeof ax);
        rejected(in, F_ON_AXIS, FN(characteristic_on_axis)(NULL, 1.0, 0.1, &ax));
        rejected(in, F_ON_AXIS, FN(characteristic_on_axis)(p, 1.0, 0.1, NULL));
    }
    {
        real o[2];
        memset(o, SENTINEL, sizeof o);
        st = FN(root_sensitivity)(p, in->tau_s, in->lre, in->lim, &o[0], &o[1]);
        closed(in, F_SENSITIVITY, st,
               expected(v, bad_tau_s || bad_lambda, pl->tau_s && pl->lambda, M_OK, DOC_CLOSED),
               DOC_CLOSED, o, sizeof o);
        rejected(in, F_SENSITIVITY, FN(root_sensitivity)(NULL, 0.1, 0.0, 1.0, &o[0], &o[1]));
        rejected(in, F_SENSITIVITY, FN(root_sensitivity)(p, 0.1, 0.0, 1.0, NULL, &o[1]));
        rejected(in, F_SENSITIVITY, FN(root_sensitivity)(p, 0.1, 0.0, 1.0, &o[0], NULL));
    }
    {
        FN(quadratic) q;
        memset(&q, SENTINEL, sizeof q);
        st = FN(zero_delay_polynomial)(p, &q);
        closed(in, F_ZERO_DELAY, st, expected(v, 0, 1, M_OK, DOC_CLOSED), DOC_CLOSED, &q,
               sizeof q);
        rejected(in, F_ZERO_DELAY, FN(zero_delay_polynomial)(NULL, &q));
        rejected(in, F_ZERO_DELAY, FN(zero_delay_polynomial)(p, NULL));
    }
    {
        real o[1];
        memset(o, SENTINEL, sizeof o);
        st = FN(static_boundary)(p, &o[0]);
        closed(in, F_STATIC, st, expected(v, 0, 1, M_OK, DOC_CLOSED), DOC_CLOSED, o, sizeof o);
        rejected(in, F_STATIC, FN(static_boundary)(NULL, &o[0]));
        rejected(in, F_STATIC, FN(static_boundary)(p, NULL));
    }
    {
        FN(pd_point) pd;
        memset(&pd, SENTINEL, sizeof pd);
        st = FN(d_subdivision)(p, in->omega, in->tau, &pd);
        closed(in, F_D_SUBDIVISION, st,
               expected(v, bad_omega || bad_tau, pl->omega && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, &pd, sizeof pd);
        rejected(in, F_D_SUBDIVISION, FN(d_subdivision)(NULL, 1.0, 0.1, &pd));
        rejected(in, F_D_SUBDIVISION, FN(d_subdivision)(p, 1.0, 0.1, NULL));
    }
    {
        FN(hopf) h;
        memset(&h, SENTINEL, sizeof h);
        st = FN(hopf_coefficients)(p, in->omega, in->tau, &h);
        closed(in, F_HOPF, st,
               expected(v, bad_omega || bad_tau, pl->omega && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, &h, sizeof h);
        rejected(in, F_HOPF, FN(hopf_coefficients)(NULL, 1.0, 0.1, &h));
        rejected(in, F_HOPF, FN(hopf_coefficients)(p, 1.0, 0.1, NULL));
    }
    {
        FN(hopf) h;
        memset(&h, SENTINEL, sizeof h);
        st = FN(hopf_coefficients_direct)(p, in->omega, in->tau, &h);
        closed(in, F_HOPF_DIRECT, st,
               expected(v, bad_omega || bad_tau, pl->omega && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, &h, sizeof h);
        rejected(in, F_HOPF_DIRECT, FN(hopf_coefficients_direct)(NULL, 1.0, 0.1, &h));
        rejected(in, F_HOPF_DIRECT, FN(hopf_coefficients_direct)(p, 1.0, 0.1, NULL));
    }
    {
        /* (36): no parameters; Re Delta = 0 is an invalid argument, a negative radicand no
         * solution (the header's conditions, in the same arithmetic) */
        real o[1];
        unsigned want;
        memset(o, SENTINEL, sizeof o);
        st = FN(steady_amplitude)(in->re_gamma, in->re_delta, in->tau, in->tau_c, &o[0]);
        if (!(isfinite(in->re_gamma) && isfinite(in->re_delta) && pos(in->tau)
              && pos(in->tau_c)) || in->re_delta == 0.0) {
            want = M_ARG;
        } else if (!(-in->re_gamma*(in->tau - in->tau_c)/in->re_delta >= 0.0)) {
            want = M_NO_SOLUTION;
        } else {
            want = pl->amplitude && pl->tau ? M_OK : (M_OK | M_NONFINITE);
        }
        closed(in, F_AMPLITUDE, st, want, DOC_AMPLITUDE, o, sizeof o);
        rejected(in, F_AMPLITUDE, FN(steady_amplitude)(1.0, -1.0, 0.2, 0.1, NULL));
    }
    {
        FN(delta_parts) h;
        memset(&h, SENTINEL, sizeof h);
        st = FN(delta_split)(p, in->omega, in->tau, &h);
        closed(in, F_DELTA_SPLIT, st,
               expected(v, bad_omega || bad_tau, pl->omega && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, &h, sizeof h);
        rejected(in, F_DELTA_SPLIT, FN(delta_split)(NULL, 1.0, 0.1, &h));
        rejected(in, F_DELTA_SPLIT, FN(delta_split)(p, 1.0, 0.1, NULL));
    }
    {
        /* alpha_B = sqrt(-B/A): no parameters; non-finite A or B an invalid argument, A B >= 0
         * no solution (A: in->re_gamma, B: in->re_delta) */
        real o[1];
        unsigned want;
        memset(o, SENTINEL, sizeof o);
        st = FN(alpha_bautin)(in->re_gamma, in->re_delta, &o[0]);
        if (!(isfinite(in->re_gamma) && isfinite(in->re_delta))) {
            want = M_ARG;
        } else if (!(in->re_gamma*in->re_delta < 0.0)) {
            want = M_NO_SOLUTION;
        } else {
            want = pl->amplitude ? M_OK : (M_OK | M_NONFINITE);
        }
        closed(in, F_ALPHA_B, st, want, DOC_AMPLITUDE, o, sizeof o);
        rejected(in, F_ALPHA_B, FN(alpha_bautin)(1.0, -1.0, NULL));
    }
    {
        real o[1];
        memset(o, SENTINEL, sizeof o);
        st = FN(control_torque)(p, FZ_ARGS(FUZZ_CONTROL_INPUTS, in->control), &o[0]);
        closed(in, F_TORQUE, st, expected(v, bad_control, pl->control, M_OK, DOC_CLOSED),
               DOC_CLOSED, o, sizeof o);
        if (FUZZ_SATURATED && st == HB_OK && !(fabs(o[0]) <= p->alpha)) {
            breach(in, F_TORQUE, "|Q| above the torque limit alpha", st);
        }
        rejected(in, F_TORQUE, FN(control_torque)(NULL, FZ_ARGS(FUZZ_CONTROL_INPUTS, zeros),
                                                  &o[0]));
        rejected(in, F_TORQUE, FN(control_torque)(p, FZ_ARGS(FUZZ_CONTROL_INPUTS, zeros), NULL));
    }
    {
        real o[1];
        memset(o, SENTINEL, sizeof o);
        st = FN(foot_moment)(p, in->varphi, &o[0]);
        closed(in, F_FOOT, st, expected(v, !isfinite(in->varphi), pl->varphi, M_OK, DOC_CLOSED),
               DOC_CLOSED, o, sizeof o);
        rejected(in, F_FOOT, FN(foot_moment)(NULL, 0.1, &o[0]));
        rejected(in, F_FOOT, FN(foot_moment)(p, 0.1, NULL));
    }
    {
        real o[1];
        memset(o, SENTINEL, sizeof o);
        st = FN(plant_acceleration)(p, in->varphi, in->torque, &o[0]);
        closed(in, F_PLANT, st,
               expected(v, !(isfinite(in->varphi) && isfinite(in->torque)),
                        pl->varphi && pl->torque, M_OK, DOC_CLOSED), DOC_CLOSED, o, sizeof o);
        rejected(in, F_PLANT, FN(plant_acceleration)(NULL, 0.1, 1.0, &o[0]));
        rejected(in, F_PLANT, FN(plant_acceleration)(p, 0.1, 1.0, NULL));
    }
    {
        real o[1];
        memset(o, SENTINEL, sizeof o);
        st = FN(rhs)(p, FZ_ARGS(FUZZ_RHS_INPUTS, in->rhs_in), &o[0]);
        closed(in, F_RHS, st, expected(v, bad_rhs, pl->rhs, M_OK, DOC_CLOSED), DOC_CLOSED, o,
               sizeof o);
        rejected(in, F_RHS, FN(rhs)(NULL, FZ_ARGS(FUZZ_RHS_INPUTS, zeros), &o[0]));
        rejected(in, F_RHS, FN(rhs)(p, FZ_ARGS(FUZZ_RHS_INPUTS, zeros), NULL));
    }
    {
        FN(rhs_derivatives) o;
        memset(&o, SENTINEL, sizeof o);
        st = FN(rhs_jacobian)(p, FZ_ARGS(FUZZ_RHS_INPUTS, in->rhs_in), &o);
        closed(in, F_RHS_JAC, st, expected(v, bad_rhs, pl->rhs, M_OK, DOC_CLOSED), DOC_CLOSED,
               &o, sizeof o);
        rejected(in, F_RHS_JAC, FN(rhs_jacobian)(NULL, FZ_ARGS(FUZZ_RHS_INPUTS, zeros), &o));
        rejected(in, F_RHS_JAC, FN(rhs_jacobian)(p, FZ_ARGS(FUZZ_RHS_INPUTS, zeros), NULL));
    }
    {
        real o[1];
        memset(o, SENTINEL, sizeof o);
        st = FN(scaled_rhs)(p, FZ_ARGS(FUZZ_STATES, in->states), in->tau, &o[0]);
        closed(in, F_SCALED, st,
               expected(v, bad_states || bad_tau, pl->states && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, o, sizeof o);
        rejected(in, F_SCALED, FN(scaled_rhs)(NULL, FZ_ARGS(FUZZ_STATES, zeros), 0.1, &o[0]));
        rejected(in, F_SCALED, FN(scaled_rhs)(p, FZ_ARGS(FUZZ_STATES, zeros), 0.1, NULL));
    }
    {
        FN(scaled_rhs_derivatives) o;
        memset(&o, SENTINEL, sizeof o);
        st = FN(scaled_rhs_jacobian)(p, FZ_ARGS(FUZZ_STATES, in->states), in->tau, &o);
        closed(in, F_SCALED_JAC, st,
               expected(v, bad_states || bad_tau, pl->states && pl->tau, M_OK, DOC_CLOSED),
               DOC_CLOSED, &o, sizeof o);
        rejected(in, F_SCALED_JAC,
                 FN(scaled_rhs_jacobian)(NULL, FZ_ARGS(FUZZ_STATES, zeros), 0.1, &o));
        rejected(in, F_SCALED_JAC,
                 FN(scaled_rhs_jacobian)(p, FZ_ARGS(FUZZ_STATES, zeros), 0.1, NULL));
    }

    /* frequency_roots: up to MAX_FREQUENCIES positive frequencies, strictly ascending */
    {
        real w[UP(MAX_FREQUENCIES)];
        int count;
        memset(w, SENTINEL, sizeof w);
        memset(&count, SENTINEL, sizeof count);
        st = FN(frequency_roots)(p, w, &count);
        tally(F_FREQ_ROOTS, st);
        if (!in_set(st, DOC_CLOSED | M_LIMIT)) { /* LIMIT: HB_BRACKET_ITERATIONS */
            breach(in, F_FREQ_ROOTS, "undocumented status", st);
        } else if (!in_set(st, expected(v, 0, 1, M_OK, DOC_CLOSED | M_LIMIT))) {
            breach(in, F_FREQ_ROOTS, "unexpected status", st);
        }
        *omega_max = st == HB_OK && count > 0 && count <= UP(MAX_FREQUENCIES) ? w[count - 1]
                                                                            : 0.0;
        if (st == HB_OK) {
            if (count < 0 || count > UP(MAX_FREQUENCIES)) {
                breach(in, F_FREQ_ROOTS, "count outside [0, MAX_FREQUENCIES]", st);
            } else {
                for (k = 0; k < count; ++k) {
                    if (!(pos(w[k]) && (k == 0 || w[k] > w[k - 1]))) {
                        breach(in, F_FREQ_ROOTS, "frequencies not positive, finite, ascending",
                               st);
                        break;
                    }
                }
            }
        } else if (!untouched(w, sizeof w) || !untouched(&count, sizeof count)) {
            breach(in, F_FREQ_ROOTS, "output written although the status is not OK", st);
        }
        /* the runtime on the bound model gives the same (valid parameters: <prefix>_model
         * binds them unchecked) */
        if (v->params_valid) {
            RT(model) m;
            real w2[UP(MAX_FREQUENCIES)];
            int count2 = -1;
            memset(&m, 0, sizeof m);
            FN(model)(p, &m);
            ++ncalls[F_MODEL];
            if (m.params != (const void *)p || m.frequency_degree != UP(FREQUENCY_DEGREE)
                || m.elimination_degree != UP(ELIMINATION_DEGREE)
                || m.frequency_coefficients == NULL || m.elimination_coefficients == NULL
                || m.axis_polynomials == NULL || m.on_axis == NULL
                || m.delay_degree != UP(DELAY_DEGREE) || m.delay_coefficients == NULL
                || m.root_sensitivity == NULL || m.zero_delay == NULL) {
                breach(in, F_MODEL, "the bound model is incomplete", 0);
            } else {
                const hb_status st2 = RT(frequency_roots)(&m, w2, UP(MAX_FREQUENCIES), &count2);
                if ((st == HB_OK) != (st2 == HB_OK) || (st == HB_OK && count2 != count)
                    || (st == HB_OK && memcmp(w, w2, (size_t)count * sizeof(real)) != 0)) {
                    breach(in, F_MODEL, "hb_frequency_roots on the bound model differs", st2);
                }
            }
        }
        rejected(in, F_FREQ_ROOTS, FN(frequency_roots)(NULL, w, &count));
        rejected(in, F_FREQ_ROOTS, FN(frequency_roots)(p, NULL, &count));
        rejected(in, F_FREQ_ROOTS, FN(frequency_roots)(p, w, NULL));
    }
    /* unstable_roots_at_zero_delay: 0, 1 or 2 roots of a quadratic */
    {
        int count, count2 = -1;
        RT(model) m;
        hb_status st2;
        memset(&count, SENTINEL, sizeof count);
        st = FN(unstable_roots_at_zero_delay)(p, &count);
        tally(F_UNSTABLE, st);
        if (!in_set(st, DOC_CLOSED)) {
            breach(in, F_UNSTABLE, "undocumented status", st);
        } else if (!in_set(st, expected(v, 0, 1, M_OK, DOC_CLOSED))) {
            breach(in, F_UNSTABLE, "unexpected status", st);
        }
        if (st == HB_OK && (count < 0 || count > 2)) {
            breach(in, F_UNSTABLE, "count outside [0, 2]", st);
        } else if (st != HB_OK && !untouched(&count, sizeof count)) {
            breach(in, F_UNSTABLE, "output written although the status is not OK", st);
        }
        FN(model)(p, &m);
        ++ncalls[F_MODEL];
        st2 = RT(unstable_roots_at_zero_delay)(&m, &count2);
        if (v->params_valid && (st2 != st || (st == HB_OK && count2 != count))) {
            breach(in, F_MODEL, "hb_unstable_roots_at_zero_delay on the bound model differs",
                   st2);
        }
        *n0 = count;
        *st_n0 = st;
        rejected(in, F_UNSTABLE, FN(unstable_roots_at_zero_delay)(NULL, &count));
        rejected(in, F_UNSTABLE, FN(unstable_roots_at_zero_delay)(p, NULL));
    }
}

/* the stored crossings lie where the header says: 0 < tau <= tau_max, sorted by tau,
 * omega > 0, direction = sign of Re d lambda/d tau, branch k >= 0 */
static void check_crossing_list(const input *in, const RT(crossing) *c, int n)
{
    int k;
    for (k = 0; k < n; ++k) {
        const RT(crossing) *x = &c[k];
        const real v[3] = {x->tau, x->omega, x->re_dlambda_dtau};
        const int sign = (x->re_dlambda_dtau > 0.0) - (x->re_dlambda_dtau < 0.0);
        if (!all_finite(v, 3)) {
            breach(in, F_CROSSINGS, "a non-finite crossing", 0);
        } else if (!(x->tau > 0.0 && x->tau <= in->tau_max && x->omega > 0.0)) {
            breach(in, F_CROSSINGS, "crossing outside 0 < tau <= tau_max or omega <= 0", 0);
        } else if (x->direction != sign || x->branch < 0) {
            breach(in, F_CROSSINGS, "direction is not the sign of Re dlambda/dtau, or k < 0", 0);
        } else if (k > 0 && !(x->tau >= c[k - 1].tau)) {
            /* exactly: the walk stores the tau it ordered by (issue 14, item 22) */
            breach(in, F_CROSSINGS, "crossings not in non-decreasing tau", 0);
        }
    }
}

static int same_crossing(const RT(crossing) *a, const RT(crossing) *b)
{
    return a->tau == b->tau && a->omega == b->omega && a->re_dlambda_dtau == b->re_dlambda_dtau
           && a->direction == b->direction && a->branch == b->branch;
}

/* the parameters with J_A = -1: outside the domain of check_parameters */
static params_t invalid_copy(const params_t *p)
{
    params_t bad = *p;
    bad.J_A = -1.0;
    return bad;
}

/* unstable_root_count, alone and in a batch, on one input set; list: the crossings up to
 * tau_max (n_list >= 0 if complete and n0 known) */
static void fuzz_root_count(const input *in, const verdict *v, int tq_plain,
                            const RT(crossing) *list, int n_list, int n0)
{
    const params_t *p = &in->p;
    params_t batch_p[2];
    real batch_tau[2];
    int count, batch_count[2], k;
    hb_status st, batch_status[2], st_batch;

    memset(&count, SENTINEL, sizeof count);
    st = FN(unstable_root_count)(p, in->tau_q, &count);
    tally(F_ROOT_COUNT, st);
    if (!in_set(st, DOC_ROOT_COUNT)) {
        breach(in, F_ROOT_COUNT, "undocumented status", st);
    } else if (!in_set(st, expected(v, !pos(in->tau_q), tq_plain, M_OK, DOC_ROOT_COUNT))) {
        breach(in, F_ROOT_COUNT, "unexpected status", st);
    }
    if (st == HB_OK && count < 0) {
        /* impossible (the runtime returns HB_NO_SOLUTION where a crossing frequency was
         * missed): counted apart, the test asserts there is none */
        if (negative_counts++ < 5) {
            fprintf(stderr, "negative unstable-root count %d at input %ld\n", count, in->i);
            print_input(in);
        }
    } else if (st != HB_OK && !untouched(&count, sizeof count)) {
        breach(in, F_ROOT_COUNT, "output written although the status is not OK", st);
    }
    /* the count from the crossing list: n0 + 2 x the directions of the crossings below
     * tau (away from a crossing: the count uses the unpolished tau_k) */
    if (st == HB_OK && n_list >= 0 && v->params_plain && tq_plain && in->tau_q <= in->tau_max) {
        int want = n0, near = 0;
        for (k = 0; k < n_list; ++k) {
            near |= fabs(list[k].tau - in->tau_q) <= 1e-7 * in->tau_q;
            want += list[k].tau < in->tau_q ? 2 * list[k].direction : 0;
        }
        if (!near && count != want) {
            breach(in, F_ROOT_COUNT, "differs from the count of the crossing list", st);
        }
    }
    rejected(in, F_ROOT_COUNT, FN(unstable_root_count)(NULL, 0.1, &count));
    rejected(in, F_ROOT_COUNT, FN(unstable_root_count)(p, 0.1, NULL));

    /* the batch: this set and one with invalid parameters; the same statuses and counts as
     * single calls, the failed entry untouched, HB_INVALID_PARAMETER as some entry failed */
    batch_p[0] = *p;
    batch_p[1] = invalid_copy(p);
    batch_tau[0] = batch_tau[1] = in->tau_q;
    memset(batch_count, SENTINEL, sizeof batch_count);
    memset(batch_status, SENTINEL, sizeof batch_status);
    st_batch = FN(unstable_root_count_batch)(batch_p, batch_tau, 2, batch_count, batch_status);
    tally(F_ROOT_COUNT_BATCH, st_batch);
    if (!in_set(st_batch, DOC_COUNT_BATCH) || st_batch != HB_INVALID_PARAMETER) {
        breach(in, F_ROOT_COUNT_BATCH, "not HB_INVALID_PARAMETER with a failed entry", st_batch);
    }
    if (batch_status[0] != st || (st == HB_OK ? batch_count[0] != count
                                               : !untouched(&batch_count[0], sizeof(int)))) {
        breach(in, F_ROOT_COUNT_BATCH, "entry 0 differs from the single call", batch_status[0]);
    }
    if (batch_status[1] != HB_INVALID_PARAMETER || !untouched(&batch_count[1], sizeof(int))) {
        breach(in, F_ROOT_COUNT_BATCH, "the invalid entry is not rejected untouched",
               batch_status[1]);
    }
    st_batch = FN(unstable_root_count_batch)(batch_p, batch_tau, 1, batch_count, batch_status);
    tally(F_ROOT_COUNT_BATCH, st_batch);
    if (st_batch != (st == HB_OK ? HB_OK : HB_INVALID_PARAMETER) || batch_status[0] != st) {
        breach(in, F_ROOT_COUNT_BATCH, "one entry: not the single call's outcome", st_batch);
    }
    rejected(in, F_ROOT_COUNT_BATCH,
             FN(unstable_root_count_batch)(NULL, batch_tau, 1, batch_count, batch_status));
    rejected(in, F_ROOT_COUNT_BATCH,
             FN(unstable_root_count_batch)(batch_p, NULL, 1, batch_count, batch_status));
    rejected(in, F_ROOT_COUNT_BATCH,
             FN(unstable_root_count_batch)(batch_p, batch_tau, 1, NULL, batch_status));
    rejected(in, F_ROOT_COUNT_BATCH,
             FN(unstable_root_count_batch)(batch_p, batch_tau, 1, batch_count, NULL));
    rejected(in, F_ROOT_COUNT_BATCH,
             FN(unstable_root_count_batch)(batch_p, batch_tau, -1, batch_count, batch_status));
    ++ncalls[F_ROOT_COUNT_BATCH];
    if (FN(unstable_root_count_batch)(NULL, NULL, 0, NULL, NULL) != HB_OK) {
        breach(in, F_ROOT_COUNT_BATCH, "an empty batch is not HB_OK", 0);
    }
}

/* hopf_point_batch on this set (n = 1) or on it and one with invalid parameters (n = 2):
 * the same statuses and results as single calls, HB_NO_CROSSING as soon as one fails */
static void fuzz_hopf_batch(const input *in, hb_status st_hopf, const hopf_result_t *hr, int n)
{
    params_t batch_p[2];
    hopf_result_t out[2];
    hb_status status[2], st;

    batch_p[0] = in->p;
    batch_p[1] = invalid_copy(&in->p);
    memset(out, SENTINEL, sizeof out);
    memset(status, SENTINEL, sizeof status);
    st = FN(hopf_point_batch)(batch_p, n, in->tau_max, out, status);
    tally(F_HOPF_BATCH, st);
    if (!in_set(st, DOC_HOPF_BATCH)
        || st != (n == 1 && st_hopf == HB_OK ? HB_OK : HB_NO_CROSSING)) {
        breach(in, F_HOPF_BATCH, "not HB_OK exactly when every entry succeeds", st);
    }
    if (status[0] != st_hopf || (st_hopf == HB_OK ? memcmp(&out[0], hr, sizeof *hr) != 0
                                                  : !untouched(&out[0], sizeof out[0]))) {
        breach(in, F_HOPF_BATCH, "entry 0 differs from the single call", status[0]);
    }
    if (n == 2 && (status[1] != HB_INVALID_PARAMETER || !untouched(&out[1], sizeof out[1]))) {
        breach(in, F_HOPF_BATCH, "the invalid entry is not rejected untouched", status[1]);
    }
    if (n == 1 && (!untouched(&out[1], sizeof out[1]) || !untouched(&status[1],
                                                                     sizeof status[1]))) {
        breach(in, F_HOPF_BATCH, "written past the n entries", st);
    }
    rejected(in, F_HOPF_BATCH, FN(hopf_point_batch)(NULL, 1, 1.0, out, status));
    rejected(in, F_HOPF_BATCH, FN(hopf_point_batch)(batch_p, 1, 1.0, NULL, status));
    rejected(in, F_HOPF_BATCH, FN(hopf_point_batch)(batch_p, 1, 1.0, out, NULL));
    rejected(in, F_HOPF_BATCH, FN(hopf_point_batch)(batch_p, -1, 1.0, out, status));
    ++ncalls[F_HOPF_BATCH];
    if (FN(hopf_point_batch)(NULL, 0, 1.0, NULL, NULL) != HB_OK) {
        breach(in, F_HOPF_BATCH, "an empty batch is not HB_OK", 0);
    }
}

/* ---- the crossing walk on one input set (batch_hopf: entries of the hopf_point_batch
 * call, 0: none) ---- */
static void fuzz_roots(input *in, const verdict *v, int tm_plain, int tq_plain, int n0,
                       hb_status st_n0, int batch_hopf)
{
    const params_t *p = &in->p;
    const int tm_bad = !pos(in->tau_max);
    RT(crossing) *big = (RT(crossing) *)malloc(BIG_CAPACITY * sizeof(RT(crossing)));
    RT(crossing) *small = NULL, crit;
    hopf_result_t hr;
    hb_status st_big, st_small, st_crit, st_hopf;
    int n_big = -1, n_small = -1, k, cap;
    const int r = (int)(uniform() * 5.0);

    if (big == NULL) {
        breach(in, F_CROSSINGS, "driver: out of memory", 0);
        return;
    }
    /* the large buffer */
    st_big = FN(crossings)(p, in->tau_max, big, BIG_CAPACITY, &n_big);
    tally(F_CROSSINGS, st_big);
    if (!in_set(st_big, DOC_CROSSINGS)) {
        breach(in, F_CROSSINGS, "undocumented status", st_big);
    } else if (!in_set(st_big, expected(v, tm_bad, tm_plain, M_OK, DOC_CROSSINGS))) {
        breach(in, F_CROSSINGS, "unexpected status", st_big);
    }
    if (st_big == HB_OK || st_big == HB_BUFFER_TOO_SMALL) {
        if (st_big == HB_OK ? !(n_big >= 0 && n_big <= BIG_CAPACITY) : !(n_big > BIG_CAPACITY)) {
            breach(in, F_CROSSINGS, "count does not match the status", st_big);
        } else {
            check_crossing_list(in, big, n_big < BIG_CAPACITY ? n_big : BIG_CAPACITY);
        }
    } else if (st_big == HB_LIMIT_REACHED) {
        if (!(n_big >= 0 && n_big <= HB_MAX_CROSSINGS)) {
            breach(in, F_CROSSINGS, "HB_LIMIT_REACHED with a count outside [0, MAX_CROSSINGS]",
                   st_big);
        } else {
            check_crossing_list(in, big, n_big < BIG_CAPACITY ? n_big : BIG_CAPACITY);
        }
    } else if (n_big != -1) {
        breach(in, F_CROSSINGS, "count written on a failure", st_big);
    }

    /* a tiny buffer (capacity 0 with NULL or a one-byte block, 1, 2, 3): the same status
     * class and count, the same first entries; ASan sees any write past the block */
    cap = r < 2 ? 0 : r - 1;
    in->capacity = cap;
    if (r > 0) {
        small = (RT(crossing) *)malloc(cap > 0 ? (size_t)cap * sizeof(RT(crossing)) : 1);
        if (small == NULL) {
            free(big);
            breach(in, F_CROSSINGS, "driver: out of memory", 0);
            return;
        }
        memset(small, SENTINEL, cap > 0 ? (size_t)cap * sizeof(RT(crossing)) : 1);
    }
    st_small = FN(crossings)(p, in->tau_max, small, cap, &n_small);
    tally(F_CROSSINGS, st_small);
    if (st_big == HB_OK || st_big == HB_BUFFER_TOO_SMALL) {
        const hb_status want = n_big > cap ? HB_BUFFER_TOO_SMALL : HB_OK;
        if (st_small != want || n_small != n_big) {
            breach(in, F_CROSSINGS, "a tiny buffer changes the status or the count", st_small);
        } else {
            for (k = 0; k < cap && k < n_big && k < BIG_CAPACITY; ++k) {
                if (!same_crossing(&small[k], &big[k])) {
                    breach(in, F_CROSSINGS, "a tiny buffer holds other crossings", st_small);
                    break;
                }
            }
        }
    } else if ((st_small == HB_BUFFER_TOO_SMALL)
               && (st_big == HB_NONFINITE || st_big == HB_PRECISION_LOST
                   || (st_big == HB_LIMIT_REACHED && n_big < HB_MAX_CROSSINGS))) {
        /* documented: the crossings past capacity are counted, not computed; computing one
         * of them (the big buffer) may fail, on an overflow or an iteration cap */
        if (n_small <= cap) {
            breach(in, F_CROSSINGS, "HB_BUFFER_TOO_SMALL with a count the buffer holds",
                   st_small);
        }
    } else if (st_small != st_big || (st_big == HB_LIMIT_REACHED && n_small != n_big)) {
        breach(in, F_CROSSINGS, "a tiny buffer changes the status", st_small);
    }
    if (r == 1 && !untouched(small, 1)) {
        breach(in, F_CROSSINGS, "written into a buffer of capacity 0", st_small);
    }
    free(small);
    /* invalid buffers and counts */
    {
        int n;
        RT(crossing) one[1];
        rejected(in, F_CROSSINGS, FN(crossings)(NULL, 1.0, one, 1, &n));
        rejected(in, F_CROSSINGS, FN(crossings)(p, 1.0, one, 1, NULL));
        rejected(in, F_CROSSINGS, FN(crossings)(p, 1.0, NULL, 1, &n));
        rejected(in, F_CROSSINGS, FN(crossings)(p, 1.0, one, -1, &n));
    }

    /* the first loss of stability: a crossing into the right half-plane, one of the list */
    memset(&crit, SENTINEL, sizeof crit);
    st_crit = FN(critical_delay)(p, in->tau_max, &crit);
    tally(F_CRITICAL, st_crit);
    if (!in_set(st_crit, DOC_CRITICAL)) {
        breach(in, F_CRITICAL, "undocumented status", st_crit);
    } else if (!in_set(st_crit, expected(v, tm_bad, tm_plain, M_OK | M_NO_CROSSING,
                                        DOC_CRITICAL))) {
        breach(in, F_CRITICAL, "unexpected status", st_crit);
    }
    if (st_crit == HB_OK) {
        const real c3[3] = {crit.tau, crit.omega, crit.re_dlambda_dtau};
        if (!all_finite(c3, 3) || !(crit.tau > 0.0 && crit.tau <= in->tau_max)
            || !(crit.omega > 0.0) || crit.direction != 1) {
            breach(in, F_CRITICAL, "critical crossing not finite, outside (0, tau_max] or "
                   "not into the right half-plane", st_crit);
        }
    } else if (!untouched(&crit, sizeof crit)) {
        breach(in, F_CRITICAL, "output written although the status is not OK", st_crit);
    }
    if (st_big == HB_OK && st_n0 == HB_OK) {
        /* the header's rule on the whole list: unstable roots counted from tau -> 0+,
         * changed by 2 x direction at every crossing; the first that goes from 0 to > 0 */
        int first = -1, unstable = n0;
        for (k = 0; k < n_big && first < 0; ++k) {
            const int next = unstable + 2 * big[k].direction;
            if (unstable == 0 && next > 0) {
                first = k;
            }
            unstable = next;
        }
        if (first < 0 ? st_crit != HB_NO_CROSSING
                      : !(st_crit == HB_OK && same_crossing(&crit, &big[first]))) {
            breach(in, F_CRITICAL, "not the first crossing from 0 to > 0 unstable roots of "
                   "the crossing list", st_crit);
        }
    }
    if ((st_big == HB_OK || st_big == HB_BUFFER_TOO_SMALL)
        && !(st_crit == HB_OK || st_crit == HB_NO_CROSSING)) {
        breach(in, F_CRITICAL, "fails where the crossings succeed", st_crit);
    }
    rejected(in, F_CRITICAL, FN(critical_delay)(NULL, 1.0, &crit));
    rejected(in, F_CRITICAL, FN(critical_delay)(p, 1.0, NULL));

    /* the Hopf point: the critical crossing with gamma, Delta of the closed forms there */
    memset(&hr, SENTINEL, sizeof hr);
    st_hopf = FN(hopf_point)(p, in->tau_max, &hr);
    tally(F_HOPF_POINT, st_hopf);
    if (!in_set(st_hopf, DOC_CRITICAL)) {
        breach(in, F_HOPF_POINT, "undocumented status", st_hopf);
    } else if (!in_set(st_hopf, expected(v, tm_bad, tm_plain, M_OK | M_NO_CROSSING,
                                         DOC_CRITICAL))) {
        breach(in, F_HOPF_POINT, "unexpected status", st_hopf);
    } else if (st_crit == HB_OK ? !(st_hopf == HB_OK || st_hopf == HB_NONFINITE)
                                : st_hopf != st_crit) {
        breach(in, F_HOPF_POINT, "status differs from that of critical_delay", st_hopf);
    }
    if (st_hopf == HB_OK) {
        const real h[6] = {hr.tau_c, hr.omega_c, hr.re_gamma, hr.im_gamma, hr.re_delta,
                             hr.im_delta};
        FN(hopf) hc;
        if (!all_finite(h, 6)) {
            breach(in, F_HOPF_POINT, "status OK with a non-finite output", st_hopf);
        }
        if (st_crit == HB_OK && !(hr.tau_c == crit.tau && hr.omega_c == crit.omega
                                  && hr.branch == crit.branch)) {
            breach(in, F_HOPF_POINT, "tau_c, omega_c, k differ from critical_delay", st_hopf);
        }
        if (hr.supercritical != (hr.re_delta < 0.0)
            || st_n0 != HB_OK || hr.unstable_roots_at_zero_delay != n0) {
            breach(in, F_HOPF_POINT, "supercritical or unstable_roots_at_zero_delay wrong",
                   st_hopf);
        }
        if (FN(hopf_coefficients)(p, hr.omega_c, hr.tau_c, &hc) != HB_OK
            || hc.re_gamma != hr.re_gamma || hc.im_gamma != hr.im_gamma
            || hc.re_delta != hr.re_delta || hc.im_delta != hr.im_delta) {
            breach(in, F_HOPF_POINT, "gamma, Delta differ from hopf_coefficients there",
                   st_hopf);
        }
        ncalls[F_HOPF] += 1;
    } else if (!untouched(&hr, sizeof hr)) {
        breach(in, F_HOPF_POINT, "output written although the status is not OK", st_hopf);
    }
    rejected(in, F_HOPF_POINT, FN(hopf_point)(NULL, 1.0, &hr));
    rejected(in, F_HOPF_POINT, FN(hopf_point)(p, 1.0, NULL));

    fuzz_root_count(in, v, tq_plain, big, st_big == HB_OK && st_n0 == HB_OK ? n_big : -1, n0);
    if (batch_hopf > 0) {
        fuzz_hopf_batch(in, st_hopf, &hr, batch_hopf);
    }
    free(big);
}

/* Point M (Table 1; A = 0.1): its Hopf point (compared by the test with the python
 * backend), and HB_LIMIT_REACHED below a huge tau_max. */
static void point_m(void)
{
    input in;
    hopf_result_t hr;
    int n = -1;
    hb_status st;
    memset(&in, 0, sizeof in);
    in.i = -1;
    in.p.k_t = 471.0;
    in.p.mg = 600.0;
    in.p.l = 1.0;
    in.p.J_A = 60.0;
    in.p.k_f = 500.0;
    in.p.F = 0.0083;
    in.p.P = 10.0;
    in.p.D = 3.0;
    in.p.alpha = 15.0;
#if FUZZ_HAS_A
    in.p.A = 0.1;
#endif
    in.tau_max = 1.0;
    st = FN(hopf_point)(&in.p, in.tau_max, &hr);
    ++ncalls[F_HOPF_POINT];
    if (st != HB_OK) {
        breach(&in, F_HOPF_POINT, "no Hopf point at point M", st);
    } else {
        printf("point M tau_c %.17g omega_c %.17g re_gamma %.17g re_delta %.17g "
               "supercritical %d\n", hr.tau_c, hr.omega_c, hr.re_gamma, hr.re_delta,
               hr.supercritical);
    }
    in.tau_max = 1e6;
    st = FN(crossings)(&in.p, in.tau_max, NULL, 0, &n);
    ++ncalls[F_CROSSINGS];
    if (st != HB_LIMIT_REACHED || !(n > 0 && n <= HB_MAX_CROSSINGS)) {
        breach(&in, F_CROSSINGS, "tau_max = 1e6: not HB_LIMIT_REACHED with a count", st);
    }
}

int main(int argc, char **argv)
{
    const long n = argc > 1 ? atol(argv[1]) : 100000;
    const long n_roots = argc > 2 ? atol(argv[2]) : 20000;
    const long stride = n_roots > 0 ? (n + n_roots - 1) / n_roots : n + 1;
    long i, valid = 0, root_sets = 0, walks = 0, long_walks = 0, fuzzed = 0;
    /* processor time of the closed forms, of the root solvers on sets of plausible walks and
     * on the long walks */
    clock_t t_closed = 0, t_roots = 0, t_long = 0;
    int k;
    if (argc > 3) {
        state ^= (unsigned long long)atoll(argv[3]) * 0x9E3779B97F4A7C15ULL;
    }
    memset(sentinels, SENTINEL, sizeof sentinels);
    printf("model %s\n", FZ_STR(FUZZ_MODEL));
    /* status messages: never NULL, also for values outside the enum */
    for (k = -1; k <= HB_PRECISION_LOST + 1; ++k) {
        const char *msg = RT(status_message)((hb_status)k);
        ++ncalls[F_MESSAGE];
        if (msg == NULL || msg[0] == '\0') {
            breach(NULL, F_MESSAGE, "NULL or empty message", k);
        } else {
            printf("status %d %s\n", k, msg);
        }
    }
    /* the closed forms on every input set; the root solvers on one set in stride, a long
     * walk to its tau_max once in LONG_WALK_SAMPLE (see LONG_WALK) */
    for (i = 0; i < n; ++i) {
        input in;
        params_t copy;
        verdict v;
        plain_flags pl;
        int pp = 1, p_tm = 1, p_tq = 1, n0 = -1;
        real omega_max = 0.0;
        hb_status st, st_n0 = HB_OK;
        clock_t t0 = clock(), t1;

        memset(&in, 0, sizeof in);
        memset(&pl, 0, sizeof pl);
        pl.tau = pl.omega = pl.lambda = pl.tau_s = pl.states = pl.rhs = pl.control = 1;
        pl.amplitude = pl.varphi = pl.torque = 1;
        in.i = i;
        in.p.k_t = draw(300.0, 650.0, &pp);
        in.p.mg = draw(400.0, 900.0, &pp);
        in.p.l = draw(0.8, 1.2, &pp);
        in.p.J_A = draw(40.0, 90.0, &pp);
        in.p.k_f = draw(100.0, 6000.0, &pp);
        in.p.F = draw(0.002, 0.02, &pp);
        in.p.P = draw(5.0, 25.0, &pp);
        in.p.D = draw(1.0, 6.0, &pp);
        in.p.alpha = draw(5.0, 50.0, &pp);
#if FUZZ_HAS_A
        in.p.A = draw(-0.8, 0.8, &pp);
#endif
        in.tau = draw(0.05, 0.5, &pl.tau);
        in.omega = draw(0.5, 10.0, &pl.omega);
        in.lre = draw(-2.0, 2.0, &pl.lambda);
        in.lim = draw(-10.0, 10.0, &pl.lambda);
        in.tau_s = draw(0.0, 0.5, &pl.tau_s);
        in.re_gamma = draw(-5.0, 5.0, &pl.amplitude);
        in.re_delta = draw(-500.0, 500.0, &pl.amplitude);
        in.tau_c = draw(0.05, 0.5, &pl.amplitude);
        in.varphi = draw(-0.3, 0.3, &pl.varphi);
        in.torque = draw(-15.0, 15.0, &pl.torque);
        for (k = 0; k < FUZZ_STATES; ++k) {
            in.states[k] = draw(-0.3, 0.3, &pl.states);
        }
        for (k = 0; k < FUZZ_RHS_INPUTS; ++k) {
            in.rhs_in[k] = draw(-1.0, 1.0, &pl.rhs);
        }
        for (k = 0; k < FUZZ_CONTROL_INPUTS; ++k) {
            in.control[k] = draw(-1.0, 1.0, &pl.control);
        }
        in.tau_max = draw(0.05, 2.0, &p_tm);
        if (isfinite(in.tau_max) && fabs(in.tau_max) > 1e3) {
            in.tau_max = 5.0; /* huge tau_max: HB_LIMIT_REACHED, tested once in point_m() */
        }
        in.tau_q = draw(0.01, 2.0, &p_tq);
        if (isfinite(in.tau_q) && fabs(in.tau_q) > 1e3) {
            in.tau_q = 5.0;
        }
        copy = in.p;

        st = FN(check_parameters)(&in.p);
        tally(F_CHECK, st);
        v.params_valid = st == HB_OK;
        v.params_plain = pp;
        if (!in_set(st, DOC_CHECK)) {
            breach(&in, F_CHECK, "undocumented status", st);
        } else if (v.params_valid != documented_valid(&in.p)) {
            breach(&in, F_CHECK, "disagrees with the documented parameter domain", st);
        } else if (!v.params_valid && st != HB_INVALID_PARAMETER) {
            breach(&in, F_CHECK, "invalid parameters without HB_INVALID_PARAMETER", st);
        }
        rejected(&in, F_CHECK, FN(check_parameters)(NULL));
        valid += v.params_valid;

        fuzz_closed(&in, &v, &pl, &n0, &st_n0, &omega_max);
        t1 = clock();
        t_closed += t1 - t0;
        if (i % stride == 0) {
            const int long_walk = omega_max * in.tau_max > LONG_WALK;
            const int sampled = long_walk && long_walks++ % LONG_WALK_SAMPLE == 0;
            if (long_walk && !sampled) {
                in.tau_max = (real)(LONG_WALK / omega_max * (1.0 - uniform()));
            }
            /* the Hopf batch on every other root set, of 1 and 2 entries in turn */
            fuzz_roots(&in, &v, p_tm, p_tq, n0, st_n0,
                       root_sets % 2 == 0 ? 1 + (int)(root_sets % 4 == 0) : 0);
            ++root_sets;
            walks += sampled;
            if (sampled) {
                t_long += clock() - t1;
            } else {
                t_roots += clock() - t1;
            }
        }
        if (memcmp(&copy, &in.p, sizeof copy) != 0) {
            breach(&in, F_CHECK, "the const parameters were modified", 0);
        }
    }
    point_m();
    for (k = 0; k < F_COUNT; ++k) {
        int s;
        printf("calls %s %ld statuses", fn_names[k], ncalls[k]);
        for (s = 0; s < N_STATUS; ++s) {
            printf(" %ld", nstatus[k][s]);
            fuzzed += nstatus[k][s];
        }
        printf("\n");
    }
    printf("negative unstable-root counts %ld\n", negative_counts);
    printf("seconds closed forms %.2f root solvers %.2f long walks %.2f\n",
           (double)t_closed / CLOCKS_PER_SEC, (double)t_roots / CLOCKS_PER_SEC,
           (double)t_long / CLOCKS_PER_SEC);
    printf("fuzzed calls %ld\n", fuzzed);
    printf("inputs %ld root-solver inputs %ld (long walks %ld of %ld) valid-parameter sets "
           "%ld breaches %ld\n", i, root_sets, walks, long_walks, valid, breaches);
    return breaches == 0 ? 0 : 1;
}
