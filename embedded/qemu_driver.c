/**
 * @file qemu_driver.c
 * @brief Reference-vector driver of one model's library: the same source runs on the host
 * (cc) and in the QEMU test images (arm-none-eabi-gcc, mps2-an386 / mps2-an500, semihosting),
 * and derive/bench/embedded.py compares the two outputs (make qemu-test, make bench).
 *
 *   cc ... -DQD_MODEL=paper -DQD_MODEL_UPPER=PAPER '-DQD_HEADER="paper.h"' -DQD_REAL=double
 *          -DQD_STATES=4 -DQD_RHS_INPUTS=4 -DQD_CONTROL_INPUTS=3 -DQD_HAS_A=0
 *          [-DQD_MEASURE=1] qemu_driver.c [startup.c] -l<model library> -lm
 *
 * QD_MODEL is the C prefix of the library's functions and types, QD_MODEL_UPPER that of its
 * macros, QD_REAL its floating type (double or float), QD_STATES, QD_RHS_INPUTS and
 * QD_CONTROL_INPUTS the numbers of state arguments of <prefix>_scaled_rhs (before tau),
 * <prefix>_rhs and <prefix>_control_torque, QD_HAS_A 1 if the parameters have the
 * acceleration gain A.  Optional '-DQD_CONTROL_HEADER="<model>_control.h"' adds the control
 * fast path: <prefix>_controller_init, _controller_foot_moment, _controller_torque, and
 * "control_tick" (foot moment and torque: what a 1 kHz tick computes); QD_RUNTIME the
 * runtime's prefix of the library's precision (hb for double, hbf for float).
 *
 * The inputs are the same on every machine: point M and QD_CASES - 1 parameter sets drawn by
 * an integer generator (xorshift32, uniform on the ranges of tests/codegen/codegen_helpers),
 * each with fixed arguments, then QD_EDGE_CASES edge cases (negative D, huge P, tau_max near
 * FLT_MAX, tiny D, k_f = 0).  Every call prints one line
 *   <function> <case> <status> <output bits in hex>...
 * (the IEEE bits of every output, written only on HB_OK).  With QD_MEASURE (the QEMU images
 * only) every call is timed by the instruction counter of startup.c and its stack measured
 * by painting, and the end prints per function "max <function> <instructions> <stack bytes>
 * <calls>", the worst case over the cases.  The last line is "done <lines>".
 */
#if !defined(QD_MODEL) || !defined(QD_MODEL_UPPER) || !defined(QD_HEADER) || !defined(QD_REAL) \
    || !defined(QD_STATES) || !defined(QD_RHS_INPUTS) || !defined(QD_CONTROL_INPUTS) \
    || !defined(QD_HAS_A)
#error "compile with -DQD_MODEL, -DQD_MODEL_UPPER, -DQD_HEADER, -DQD_REAL, -DQD_STATES, -DQD_RHS_INPUTS, -DQD_CONTROL_INPUTS, -DQD_HAS_A"
#endif

#include QD_HEADER
#ifdef QD_CONTROL_HEADER
#include QD_CONTROL_HEADER
#endif

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define QD_PASTE_(a, b) a##_##b
#define QD_PASTE(a, b) QD_PASTE_(a, b)
#define FN(x) QD_PASTE(QD_MODEL, x)
#ifndef QD_RUNTIME
#define QD_RUNTIME hb /* the runtime's prefix: hb (double), hbf (float) */
#endif
#define RT(x) QD_PASTE(QD_RUNTIME, x)
#define UP(x) QD_PASTE(QD_MODEL_UPPER, x)
/* QD_LIST(3, s) -> s[0], s[1], s[2]: the state arguments of the model's functions */
#define QD_CAT_(a, b) a##b
#define QD_CAT(a, b) QD_CAT_(a, b)
#define QD_LIST_2(a) a[0], a[1]
#define QD_LIST_3(a) QD_LIST_2(a), a[2]
#define QD_LIST_4(a) QD_LIST_3(a), a[3]
#define QD_LIST_5(a) QD_LIST_4(a), a[4]
#define QD_LIST_6(a) QD_LIST_5(a), a[5]
#define QD_LIST_7(a) QD_LIST_6(a), a[6]
#define QD_LIST_8(a) QD_LIST_7(a), a[7]
#define QD_LIST(n, a) QD_CAT(QD_LIST_, n)(a)

#ifndef QD_CASES
#define QD_CASES 24
#endif
/* after the QD_CASES sets: non-physical, extreme and degenerate ones (main) */
#define QD_EDGE_CASES 6

typedef QD_REAL real;
typedef FN(params) params_t;

/* ---- output ---------------------------------------------------------------------------- */
static long lines;

static void emit_bits(real v)
{
    if (sizeof(real) == sizeof(uint64_t)) {
        uint64_t b;
        memcpy(&b, &v, sizeof b);
        printf(" %08lx%08lx", (unsigned long)(b >> 32), (unsigned long)(b & 0xFFFFFFFFu));
    } else {
        uint32_t b;
        memcpy(&b, &v, sizeof b);
        printf(" %08lx", (unsigned long)b);
    }
}

static void emit(const char *name, int which, hb_status st, const real *v, int n)
{
    int i;
    printf("%s %d %d", name, which, (int)st);
    if (st == HB_OK) {
        for (i = 0; i < n; ++i) {
            emit_bits(v[i]);
        }
    }
    printf("\n");
    ++lines;
}

static void emit_int(const char *name, int which, hb_status st, int value)
{
    printf("%s %d %d", name, which, (int)st);
    if (st == HB_OK) {
        printf(" i%d", value);
    }
    printf("\n");
    ++lines;
}

/* ---- measurement (QEMU -icount: the virtual clock counts instructions) ---------------- */
#define QD_FUNCTIONS 40
static const char *measured_name[QD_FUNCTIONS];
static unsigned long measured_insns[QD_FUNCTIONS];
static unsigned long measured_stack[QD_FUNCTIONS];
static unsigned long measured_calls[QD_FUNCTIONS];
static int measured_count;

static int slot(const char *name)
{
    int i;
    for (i = 0; i < measured_count; ++i) {
        if (strcmp(measured_name[i], name) == 0) {
            return i;
        }
    }
    if (measured_count < QD_FUNCTIONS) {
        measured_name[measured_count] = name;
        return measured_count++;
    }
    return QD_FUNCTIONS - 1;
}

#if defined(QD_MEASURE) && QD_MEASURE
#define T0_CTRL (*(volatile uint32_t *)0x40000000u)
#define T0_VALUE (*(volatile uint32_t *)0x40000004u)
#define T0_RELOAD (*(volatile uint32_t *)0x40000008u)
/* bytes below the caller's stack pointer painted before each call */
#define PAINT_BYTES 32768u
#define PAINT 0xC5A5A5C5u
/* bytes just below the stack pointer left unpainted (the painting loop is a leaf that keeps
 * its data in registers): every measured stack is rounded up to at least this */
#define QD_GAP 32u

static double ticks_per_insn;
static uint32_t overhead_ticks;

static uint32_t loop_ticks(uint32_t n)
{
    uint32_t a, b;
    a = T0_VALUE;
    __asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
    b = T0_VALUE;
    return a - b;
}

static uint32_t *paint_base(void)
{
    uint32_t sp;
    __asm volatile("mov %0, sp" : "=r"(sp));
    return (uint32_t *)(uintptr_t)((sp - QD_GAP) & ~7u);
}

static void paint(uint32_t *top)
{
    volatile uint32_t *w = top;
    uint32_t i;
    for (i = 0; i < PAINT_BYTES / 4u; ++i) {
        *--w = PAINT;
    }
}

/* bytes of the painted region that were written (from its bottom up to the first change) */
static unsigned long used(const uint32_t *top)
{
    const volatile uint32_t *w = top - PAINT_BYTES / 4u;
    unsigned long i;
    for (i = 0; i < PAINT_BYTES / 4u && w[i] == PAINT; ++i) {
    }
    return (unsigned long)(PAINT_BYTES - 4u * i) + QD_GAP;
}

static void calibrate(void)
{
    T0_RELOAD = 0xFFFFFFFFu;
    T0_VALUE = 0xFFFFFFFFu;
    T0_CTRL = 1u;
    /* two instructions per iteration: the difference of two lengths is exact */
    ticks_per_insn = (double)(loop_ticks(1100000u) - loop_ticks(100000u)) / 2.0e6;
    overhead_ticks = 0xFFFFFFFFu;
    {
        int i;
        for (i = 0; i < 8; ++i) {
            uint32_t a = T0_VALUE;
            uint32_t b = T0_VALUE;
            if (a - b < overhead_ticks) {
                overhead_ticks = a - b;
            }
        }
    }
}

#define MEASURE(name, status, call)                                                            \
    do {                                                                                       \
        uint32_t *top_ = paint_base();                                                         \
        uint32_t a_, b_;                                                                       \
        unsigned long n_, s_;                                                                  \
        int k_ = slot(name);                                                                   \
        paint(top_);                                                                           \
        a_ = T0_VALUE;                                                                         \
        (status) = (call);                                                                     \
        b_ = T0_VALUE;                                                                         \
        n_ = (unsigned long)((double)(a_ - b_ - overhead_ticks) / ticks_per_insn + 0.5);     \
        s_ = used(top_);                                                                       \
        if (n_ > measured_insns[k_]) {                                                         \
            measured_insns[k_] = n_;                                                           \
        }                                                                                      \
        if (s_ > measured_stack[k_]) {                                                         \
            measured_stack[k_] = s_;                                                           \
        }                                                                                      \
        ++measured_calls[k_];                                                                  \
    } while (0)
#else
#define MEASURE(name, status, call)                                                            \
    do {                                                                                       \
        ++measured_calls[slot(name)];                                                          \
        (status) = (call);                                                                     \
    } while (0)
#endif

/* ---- inputs ---------------------------------------------------------------------------- */
static uint32_t rng_state = 2463534242u;

static real uniform(real lo, real hi)
{
    uint32_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    rng_state = x;
    /* 24 random bits: exact in float and double */
    return lo + (hi - lo) * ((real)(x >> 8) * (real)(1.0f / 16777216.0f));
}

static void parameters(int which, params_t *p)
{
    memset(p, 0, sizeof *p);
    /* point M (Table 1) */
    p->k_t = (real)471;
    p->mg = (real)600;
    p->l = (real)1;
    p->J_A = (real)60;
    p->k_f = (real)500;
    p->F = (real)0.0083f;
    p->P = (real)10;
    p->D = (real)3;
    p->alpha = (real)15;
#if QD_HAS_A
    p->A = (real)0.1f;
#endif
    if (which > 0) {
        p->k_t = uniform((real)300, (real)650);
        p->mg = uniform((real)400, (real)900);
        p->l = uniform((real)0.8f, (real)1.2f);
        p->J_A = uniform((real)40, (real)90);
        p->k_f = uniform((real)100, (real)6000);
        p->F = uniform((real)0.002f, (real)0.02f);
        p->P = uniform((real)5, (real)25);
        p->D = uniform((real)1, (real)6);
        p->alpha = uniform((real)5, (real)50);
#if QD_HAS_A
        p->A = uniform((real)-0.4f, (real)0.4f);
#endif
    }
}

/* ---- the calls ------------------------------------------------------------------------- */
#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

#ifdef QD_CONTROL_HEADER
/* a tick of a 1 kHz controller: the foot moment of the sample, then the torque from the
 * delayed signals s (the delay line itself is the caller's) */
static hb_status control_tick(const FN(controller) *ctl, real phi, const real *s, real *q)
{
    real m;
    hb_status st = FN(controller_foot_moment)(ctl, phi, &m);
    if (st == HB_OK) {
        st = FN(controller_torque)(ctl, QD_LIST(QD_CONTROL_INPUTS, s), q);
    }
    return st;
}
#endif

static void closed_forms(int which, const params_t *p, real omega, real tau, real phi)
{
    hb_status st;
    real v[64];
    real s[8];
    int i;
    for (i = 0; i < 8; ++i) {
        s[i] = phi * (real)(1 + i) * (real)0.5f;
    }
    MEASURE("check_parameters", st, FN(check_parameters)(p));
    emit("check_parameters", which, st, v, 0);
    {
        FN(derived) d;
        MEASURE("derived_parameters", st, FN(derived_parameters)(p, &d));
        emit("derived_parameters", which, st, (const real *)&d, (int)(sizeof d / sizeof(real)));
    }
    MEASURE("frequency_coefficients", st, FN(frequency_coefficients)(p, v));
    emit("frequency_coefficients", which, st, v, UP(FREQUENCY_DEGREE) + 1);
    MEASURE("elimination_coefficients", st, FN(elimination_coefficients)(p, omega, v));
    emit("elimination_coefficients", which, st, v, UP(ELIMINATION_DEGREE) + 1);
    MEASURE("delay_coefficients", st, FN(delay_coefficients)(p, omega, v));
    emit("delay_coefficients", which, st, v, 2 * (UP(DELAY_DEGREE) + 1));
    MEASURE("axis_polynomials", st, FN(axis_polynomials)(p, omega, (real)0.3f, v));
    emit("axis_polynomials", which, st, v, 4);
    {
        FN(characteristic) c;
        MEASURE("characteristic_function", st,
                FN(characteristic_function)(p, tau, (real)0.25f, omega, &c));
        emit("characteristic_function", which, st, (const real *)&c,
             (int)(sizeof c / sizeof(real)));
    }
    {
        RT(on_axis) c;
        MEASURE("characteristic_on_axis", st, FN(characteristic_on_axis)(p, omega, tau, &c));
        emit("characteristic_on_axis", which, st, (const real *)&c,
             (int)(sizeof c / sizeof(real)));
    }
    MEASURE("root_sensitivity", st,
            FN(root_sensitivity)(p, tau, (real)0, omega, &v[0], &v[1]));
    emit("root_sensitivity", which, st, v, 2);
    {
        FN(quadratic) q;
        MEASURE("zero_delay_polynomial", st, FN(zero_delay_polynomial)(p, &q));
        emit("zero_delay_polynomial", which, st, (const real *)&q,
             (int)(sizeof q / sizeof(real)));
    }
    MEASURE("static_boundary", st, FN(static_boundary)(p, v));
    emit("static_boundary", which, st, v, 1);
    {
        FN(pd_point) d;
        MEASURE("d_subdivision", st, FN(d_subdivision)(p, omega, tau, &d));
        emit("d_subdivision", which, st, (const real *)&d, 2);
    }
    {
        FN(hopf) h;
        MEASURE("hopf_coefficients", st, FN(hopf_coefficients)(p, omega, tau, &h));
        emit("hopf_coefficients", which, st, (const real *)&h, 4);
        MEASURE("hopf_coefficients_direct", st,
                FN(hopf_coefficients_direct)(p, omega, tau, &h));
        emit("hopf_coefficients_direct", which, st, (const real *)&h, 4);
    }
    MEASURE("steady_amplitude", st,
            FN(steady_amplitude)((real)2.3f, (real)-360, tau * (real)1.01f, tau, v));
    emit("steady_amplitude", which, st, v, 1);
    MEASURE("control_torque", st, FN(control_torque)(p, QD_LIST(QD_CONTROL_INPUTS, s), v));
    emit("control_torque", which, st, v, 1);
    MEASURE("foot_moment", st, FN(foot_moment)(p, phi, v));
    emit("foot_moment", which, st, v, 1);
    MEASURE("plant_acceleration", st, FN(plant_acceleration)(p, phi, (real)-3, v));
    emit("plant_acceleration", which, st, v, 1);
    MEASURE("rhs", st, FN(rhs)(p, QD_LIST(QD_RHS_INPUTS, s), v));
    emit("rhs", which, st, v, 1);
    {
        FN(rhs_derivatives) d;
        MEASURE("rhs_jacobian", st, FN(rhs_jacobian)(p, QD_LIST(QD_RHS_INPUTS, s), &d));
        emit("rhs_jacobian", which, st, (const real *)&d, (int)(sizeof d / sizeof(real)));
    }
    MEASURE("scaled_rhs", st, FN(scaled_rhs)(p, QD_LIST(QD_STATES, s), tau, v));
    emit("scaled_rhs", which, st, v, 1);
    {
        FN(scaled_rhs_derivatives) d;
        MEASURE("scaled_rhs_jacobian", st,
                FN(scaled_rhs_jacobian)(p, QD_LIST(QD_STATES, s), tau, &d));
        emit("scaled_rhs_jacobian", which, st, (const real *)&d,
             (int)(sizeof d / sizeof(real)));
    }
#ifdef QD_CONTROL_HEADER
    {
        FN(controller) ctl;
        hb_status st2;
        MEASURE("controller_init", st, FN(controller_init)(p, &ctl));
        emit("controller_init", which, st, (const real *)&ctl,
             st == HB_OK ? (int)(sizeof ctl / sizeof(real)) : 0);
        if (st == HB_OK) {
            MEASURE("controller_foot_moment", st2, FN(controller_foot_moment)(&ctl, phi, v));
            emit("controller_foot_moment", which, st2, v, 1);
            MEASURE("controller_torque", st2,
                    FN(controller_torque)(&ctl, QD_LIST(QD_CONTROL_INPUTS, s), v));
            emit("controller_torque", which, st2, v, 1);
            MEASURE("control_tick", st2, control_tick(&ctl, phi, s, v));
            emit("control_tick", which, st2, v, 1);
        }
    }
#endif
}

static void emit_hopf(int which, const char *name, hb_status st, const FN(hopf_result) *h)
{
    real v[6];
    v[0] = h->tau_c;
    v[1] = h->omega_c;
    v[2] = h->re_gamma;
    v[3] = h->im_gamma;
    v[4] = h->re_delta;
    v[5] = h->im_delta;
    emit(name, which, st, v, 6);
    if (st == HB_OK) {
        printf("%s_ints %d %d i%d i%d i%d\n", name, which, (int)st, h->supercritical,
               h->branch, h->unstable_roots_at_zero_delay);
        ++lines;
    }
}

/* The delay of unstable_root_count for case which: 0.1 s + 0.01 s a case, the edge cases
 * numbered from 0 after the QD_CASES random ones (so that a run with fewer random cases
 * measures a subset of a run with more: the benchmark's worst cases bound the test's), the
 * fourth edge case at 3e38 s */
static real count_delay(int which)
{
    const int edge = which - QD_CASES;
    real tau = (real)0.1f + (real)which * (real)0.01f;
    if (edge == 3) {
        tau = (real)3.0e38f;
    } else if (edge >= 0) {
        tau = (real)0.1f + (real)edge * (real)0.01f;
    }
    return tau;
}

static void solvers(int which, const params_t *p, real tau_max)
{
    hb_status st;
    real v[UP(MAX_FREQUENCIES)];
    int count = -1;
    MEASURE("frequency_roots", st, FN(frequency_roots)(p, v, &count));
    emit("frequency_roots", which, st, v, st == HB_OK ? count : 0);
    MEASURE("unstable_roots_at_zero_delay", st, FN(unstable_roots_at_zero_delay)(p, &count));
    emit_int("unstable_roots_at_zero_delay", which, st, count);
    {
        static RT(crossing) x[64];
        real c[3 * 64];
        int i;
        MEASURE("crossings", st, FN(crossings)(p, tau_max, x, N_OF(x), &count));
        for (i = 0; st == HB_OK && i < count; ++i) {
            c[3 * i] = x[i].tau;
            c[3 * i + 1] = x[i].omega;
            c[3 * i + 2] = x[i].re_dlambda_dtau;
        }
        emit("crossings", which, st, c, st == HB_OK ? 3 * count : 0);
        MEASURE("critical_delay", st, FN(critical_delay)(p, tau_max, &x[0]));
        c[0] = x[0].tau;
        c[1] = x[0].omega;
        c[2] = x[0].re_dlambda_dtau;
        emit("critical_delay", which, st, c, 3);
    }
    {
        FN(hopf_result) h;
        hb_status sts[2];
        FN(hopf_result) hs[2];
        params_t ps[2];
        real taus[2];
        int counts[2];
        MEASURE("hopf_point", st, FN(hopf_point)(p, tau_max, &h));
        emit_hopf(which, "hopf_point", st, &h);
        MEASURE("unstable_root_count", st,
                FN(unstable_root_count)(p, count_delay(which), &count));
        emit_int("unstable_root_count", which, st, count);
        ps[0] = *p;
        ps[1] = *p;
        taus[0] = (real)0.05f;
        taus[1] = (real)0.3f;
        MEASURE("unstable_root_count_batch", st,
                FN(unstable_root_count_batch)(ps, taus, 2, counts, sts));
        emit_int("unstable_root_count_batch", which, st, counts[0] + 100 * counts[1]);
        MEASURE("hopf_point_batch", st, FN(hopf_point_batch)(ps, 2, tau_max, hs, sts));
        emit_hopf(which, "hopf_point_batch", st, &hs[1]);
    }
}

int main(void)
{
    int which;
#if defined(QD_MEASURE) && QD_MEASURE
    calibrate();
    printf("calibration %.6f ticks per instruction, overhead %lu ticks\n", ticks_per_insn,
           (unsigned long)overhead_ticks);
#endif
    for (which = 0; which < QD_CASES; ++which) {
        params_t p;
        real omega, tau, phi;
        parameters(which, &p);
        omega = which == 0 ? (real)3.0910684f : uniform((real)0.5f, (real)8);
        tau = which == 0 ? (real)0.11278639f : uniform((real)0.02f, (real)0.4f);
        phi = uniform((real)-0.05f, (real)0.05f);
        if (which == QD_CASES - 1) {
            p.J_A = -p.J_A; /* invalid parameters */
        }
        if (which == QD_CASES - 2) {
            phi = omega - omega; /* zero state */
            tau = (real)0; /* outside the domain of tau > 0 */
        }
        closed_forms(which, &p, omega, tau, phi);
        /* tau_max: 2 s, 10 s (long walks), 0.01 s (no crossing below it) */
        solvers(which, &p, which % 4 == 3 ? (real)10 : which % 4 == 1 ? (real)0.01f : (real)2);
    }
    /* the edges: non-physical and extreme gains, long and huge tau_max */
    for (which = 0; which < QD_EDGE_CASES; ++which) {
        params_t p;
        static const float edge_tau_max[QD_EDGE_CASES] = {10.0f, 10.0f, 10.0f, 3.0e38f, 10.0f,
                                                          10.0f};
        parameters(0, &p);
        switch (which) {
        case 0:
            p.D = (real)-1; /* negative velocity gain (issue 11: 3.49e9 instructions once) */
            break;
        case 1:
            p.P = (real)1e6f; /* many crossings below tau_max */
            break;
        case 2:
            p.P = (real)1e12f; /* more than HB_MAX_CROSSINGS below tau_max */
            break;
        case 3:
            break; /* point M, tau_max near FLT_MAX */
        case 4:
            p.D = (real)1e-30f; /* a crossing at a tiny delay */
            break;
        default:
            p.k_f = (real)0; /* point M on the static boundary */
            break;
        }
        closed_forms(QD_CASES + which, &p, (real)3.0910684f, (real)0.11278639f, (real)0.01f);
        solvers(QD_CASES + which, &p, (real)edge_tau_max[which]);
    }
    {
        int i;
        for (i = 0; i < measured_count; ++i) {
            printf("max %s %lu %lu %lu\n", measured_name[i], measured_insns[i],
                   measured_stack[i], measured_calls[i]);
        }
    }
    printf("done %ld\n", lines);
    return 0;
}
