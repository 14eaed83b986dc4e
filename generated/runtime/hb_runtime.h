/**
 * @file hb_runtime.h
 * @brief Hand-written root-finding runtime of the delayed-feedback balance models ("hb_",
 *        hopf-balance): crossings of the imaginary axis, the critical delay and the number
 *        of unstable roots, generic over the model.
 *
 * A model's characteristic function D(lambda; tau) is a quasi-polynomial in lambda with
 * commensurate delays n tau.  The model's generated code supplies its closed forms through
 * the callbacks of an ::hb_model; this runtime holds the numerics only (real polynomial
 * roots, Newton polishing, the walk over the crossings in order of tau).
 *
 * Two precisions from one source: hb_* in double (hb_runtime.c as it is) and hbf_* in float
 * (hb_runtime.c compiled with -DHB_FLOAT=1: float types, f-suffixed literals, sqrtf/atan2f...,
 * no double operation).  This header declares both (hb_runtime_api.h, included twice); the
 * two objects link side by side.  The delay line of a sampled controller (hb_delay_*) is
 * runtime/hb_delay.c, built the same way.
 *
 * Properties: C99, no heap, no global or static mutable state, no I/O, no recursion, every
 * loop bounded by a compile-time cap (HB_MAX_CROSSINGS, HB_BRACKET_ITERATIONS,
 * HB_POLISH_ITERATIONS) or by a degree (HB_MAX_DEGREE, HB_MAX_BRANCHES).  Stack: the
 * deepest call chain takes about 11.3 KiB at the defaults (gcc 12, x86-64), mostly the branch
 * table of the crossing functions.
 *
 * Reentrancy and interrupts: every function is reentrant and thread-safe as long as the
 * model's callbacks are (the generated ones are: they only read their parameters).  The
 * root solvers (hb_frequency_roots() ... hb_unstable_root_count()) run for up to
 * HB_MAX_CROSSINGS crossing candidates and use kilobytes of stack: call them from a task, not
 * an interrupt handler.  hb_status_message() and the delay line's push and read (constant
 * time, no loop) are fit for an ISR.
 *
 * errno: the library never reads or sets errno itself, but libm (sqrt, atan2, hypot, frexp,
 * ldexp; the generated code also sin, cos, exp, tanh) may set it on a domain or range error
 * and then is not reentrant on some C libraries: compile with -fno-math-errno (recommended;
 * GCC then inlines sqrt) where errno is shared with an interrupt or another thread.
 *
 * Floating point: IEEE semantics are required (NaN and infinity propagate, comparisons with
 * NaN are false): hb_runtime.c stops the build with #error under -ffast-math or
 * -ffinite-math-only, which would remove its isfinite() tests.
 *
 * Non-physical gains: the runtime has no notion of physical ranges; a model's generated
 * check_parameters decides which parameter sets are refused (the paper's models accept
 * negative gains P, D, F: the quasi-polynomial is well defined).  Whatever the parameters,
 * the crossing walk stops after HB_MAX_CROSSINGS candidates (HB_LIMIT_REACHED), after
 * capacity ones in hb_crossings() (the rest counted, not walked).
 *
 * Conventions of every function:
 *  - Pointer inputs are read only.  A NULL pointer where an object is required, a model
 *    with a NULL callback or a degree outside its range, and a scalar argument outside its
 *    domain give ::HB_INVALID_ARGUMENT before any callback is called.
 *  - A callback's status other than ::HB_OK is returned unchanged, except where a function's
 *    documentation says it is skipped (see hb_crossings()).
 *  - Outputs are written only on the statuses listed for each function; on every other
 *    status they are left untouched, except a crossing buffer (see hb_crossings()).
 */
#ifndef HB_RUNTIME_H
#define HB_RUNTIME_H

#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Status returned by every function of the runtime, by every model callback and by every
 *  generated function: a fixed-width integer (4 bytes on every target, unlike an enum, whose
 *  size may be 1 with -fshort-enums or on arm-none-eabi), so that arrays of statuses (the
 *  batch calls) have one layout everywhere.  Values: the HB_* codes below. */
typedef int32_t hb_status;

#define HB_OK ((hb_status)0)                /**< success; every output is finite */
#define HB_INVALID_ARGUMENT ((hb_status)1)  /**< a NULL pointer, a malformed model, or a scalar
                                                 argument outside its domain */
#define HB_INVALID_PARAMETER ((hb_status)2) /**< the model's parameters have no meaning (e.g.
                                                 the coefficient of lambda^2 at tau = 0 is not
                                                 positive) */
#define HB_NONFINITE ((hb_status)3)         /**< a result overflowed or is undefined here */
#define HB_NO_SOLUTION ((hb_status)4)       /**< the requested quantity does not exist here */
#define HB_NO_CROSSING ((hb_status)5)       /**< no loss of stability for 0 < tau <= tau_max */
#define HB_BUFFER_TOO_SMALL ((hb_status)6)  /**< more results than the buffer holds (count
                                                 says how many) */
#define HB_LIMIT_REACHED ((hb_status)7)     /**< a compile-time work cap (HB_MAX_CROSSINGS,
                                                 HB_BRACKET_ITERATIONS, HB_POLISH_ITERATIONS)
                                                 was reached before the answer */
#define HB_PRECISION_LOST ((hb_status)8)    /**< the precision does not resolve the crossing
                                                 frequencies here (clustered roots of the
                                                 frequency polynomial): a crossing may have
                                                 been missed; use the double library */

#ifndef HB_MAX_CROSSINGS
/** Upper bound on the crossings counted by one call of hb_crossings() and walked by
 *  hb_critical_delay(), and on the crossings of one branch counted by
 *  hb_unstable_root_count(): on reaching it these return ::HB_LIMIT_REACHED.  The walk of
 *  hb_crossings() stops when its buffer is full (the rest is counted per branch in closed
 *  form, no walk), so its work grows with capacity, not with tau_max; hb_critical_delay()
 *  stops at the first loss of stability, or as soon as the system is unstable with no
 *  stabilising crossing left below tau_max; hb_unstable_root_count() has no walk.  What
 *  remains bounded by this cap is the walk of hb_critical_delay() across crossings that
 *  alternate between stabilising and destabilising without losing stability.  Overridable
 *  at compile time (1 ... 1000000000; the float runtime 1 ... 2^24); the library and its
 *  callers should agree on it.  Cost: one root_sensitivity call and a minimum over the
 *  branches per candidate, about 440 instructions on x86-64 for the paper's model (measured
 *  with callgrind: a walk of 10^5 candidates with tau_max = 10 s, P = 4e9, 4.4e7
 *  instructions).  A controller that needs a tighter worst case sets a smaller cap: the
 *  paper's model has at most 24 branches, and with omega <= 60 rad/s (P <= 3600 s^-2) and
 *  tau_max = 10 s about 24 * 10 * 60 / (2 pi) = 2300 crossings, so -DHB_MAX_CROSSINGS=4096
 *  loses no physical answer. */
#define HB_MAX_CROSSINGS 100000
#endif

#ifndef HB_MAX_DELAY_SAMPLES
/** Most slots of one delay line (hb_delay_init()); overridable at compile time
 *  (1 ... 2^30).  The default, 2^20, is 17 minutes of history at 1 kHz. */
#define HB_MAX_DELAY_SAMPLES 1048576
#endif

#ifndef HB_BRACKET_ITERATIONS
/** Cap on the Newton/bisection steps of one real root inside its bracket (hb_real_roots(),
 *  the frequency roots, E1's roots) and of the float runtime's bisection of a missed crossing
 *  frequency; overridable (1 ... 100000).  Every step at least halves the bracket or takes
 *  a Newton step inside it, so 64 more than suffice for a bracket of any finite width in the
 *  usual ranges; reaching the cap without convergence gives ::HB_LIMIT_REACHED (from
 *  hb_real_roots(), hb_frequency_roots() and every crossing function). */
#define HB_BRACKET_ITERATIONS 300
#endif

#ifndef HB_POLISH_ITERATIONS
/** Cap on the Newton steps of the polish of one crossing on D(i omega; tau) = 0; overridable
 *  (1 ... 1000).  Newton converges quadratically from a candidate within 1e-5: 8 steps.  A
 *  candidate still converging (|D| decreasing, steps within bounds) at the cap whose residual
 *  test fails gives ::HB_LIMIT_REACHED from every crossing function; one the polish
 *  abandons earlier (|D| not decreasing, a step too large) is not a crossing (no status). */
#define HB_POLISH_ITERATIONS 8
#endif

#ifndef HB_MAX_DEGREE
/** Largest polynomial degree supported: hb_real_roots() degree, E (elimination degree) and
 *  F/2 (frequency degree in s = omega^2).  Sizes stack arrays; overridable at compile time
 *  (2 ... 64).  Every generated model header checks that it is large enough for the model. */
#define HB_MAX_DEGREE 16
#endif

#ifndef HB_MAX_BRANCHES
/** Most branches (frequency, phase) the crossing walk keeps: a model has at most F/2
 *  frequencies times E roots of E1 times two signs of sin(omega tau).  Sizes the branch table
 *  on the stack (24 bytes a branch); overridable at compile time (1 ... 2 HB_MAX_DEGREE^2).
 *  Every generated model header checks that it is large enough for the model, and a model
 *  with F/2 E 2 > HB_MAX_BRANCHES is refused (HB_INVALID_ARGUMENT). */
#define HB_MAX_BRANCHES 256
#endif

/* the double API (hb_*) and the float API (hbf_*), from one declaration */
#define HB_REAL_T double
#define HB_ID(name) hb_##name
#include "hb_runtime_api.h"
#undef HB_REAL_T
#undef HB_ID
#define HB_REAL_T float
#define HB_ID(name) hbf_##name
#include "hb_runtime_api.h"
#undef HB_REAL_T
#undef HB_ID

/** @brief x is neither infinite nor NaN: its exponent bits are not all ones.  A test on the
 *  bits (memcpy into an integer of the same size), which -ffast-math cannot remove, for the
 *  code that must stay correct under it (the delay line, the control fast path).
 *  @return 1 if finite, 0 if not.  Reentrant, constant time, fit for an ISR. */
static inline int hb_finite_bits(double x)
{
    uint64_t bits;
    (void)memcpy(&bits, &x, sizeof bits);
    return (bits & UINT64_C(0x7ff0000000000000)) != UINT64_C(0x7ff0000000000000);
}

/** @brief hb_finite_bits for a float. */
static inline int hbf_finite_bits(float x)
{
    uint32_t bits;
    (void)memcpy(&bits, &x, sizeof bits);
    return (bits & UINT32_C(0x7f800000)) != UINT32_C(0x7f800000);
}

#ifdef __cplusplus
}
#endif

#endif /* HB_RUNTIME_H */
