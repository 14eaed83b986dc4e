/**
 * @file hb_runtime_api.h
 * @brief The types and functions of the runtime for one precision: included by hb_runtime.h
 *        twice, with HB_REAL_T double and HB_ID(name) hb_name, then with HB_REAL_T float and
 *        HB_ID(name) hbf_name (the FFTW way: one hand-written declaration, two APIs).  Do not
 *        include it directly.  The documentation below speaks of the double names (hb_*);
 *        every hbf_* is the same function in float.
 */
/** @brief A short English description of a status.
 *  @param status any value, also one outside HB_OK ... HB_PRECISION_LOST
 *  @return a static string, never NULL ("unknown status" outside the codes)
 *  Reentrant, constant time, fit for an ISR. */
const char *HB_ID(status_message)(hb_status status);

/** One crossing of the imaginary axis by a pair lambda = +-i omega at delay tau. */
typedef struct HB_ID(crossing) {
    HB_REAL_T tau;             /**< delay tau of the crossing (> 0) */
    HB_REAL_T omega;           /**< crossing frequency omega (> 0) */
    HB_REAL_T re_dlambda_dtau; /**< Re d lambda/d tau at lambda = i omega */
    int direction;          /**< sign of re_dlambda_dtau: +1 into the right half-plane,
                                 -1 out of it, 0 tangent */
    int branch;             /**< k of tau_k = (theta + 2 pi k)/omega, theta in [0, 2 pi) */
} HB_ID(crossing);

/** D(i omega; tau) split into real and imaginary parts, with their omega- and
 *  tau-derivatives (the Jacobian of Newton's method on D = 0 in (omega, tau)). */
typedef struct HB_ID(on_axis) {
    HB_REAL_T value_re;   /**< Re D(i omega; tau) */
    HB_REAL_T value_im;   /**< Im D(i omega; tau) */
    HB_REAL_T d_omega_re; /**< d Re D / d omega */
    HB_REAL_T d_omega_im; /**< d Im D / d omega */
    HB_REAL_T d_tau_re;   /**< d Re D / d tau */
    HB_REAL_T d_tau_im;   /**< d Im D / d tau */
} HB_ID(on_axis);

/**
 * A model: its parameters and the closed forms of its generated code.  Every callback
 * returns ::HB_OK and finite outputs on success, or another status (then its outputs are
 * not used).  params is passed back unchanged; it may be NULL if the callbacks allow it.
 */
typedef struct HB_ID(model) {
    /** passed back as the first argument of every callback */
    const void *params;
    /** F: degree of the frequency polynomial in omega; even, 2 ... 2 * HB_MAX_DEGREE */
    int frequency_degree;
    /** E: degree of E1 in x = cos(omega tau); 1 ... HB_MAX_DEGREE */
    int elimination_degree;
    /** Writes c[0..F], c[i] the coefficient of omega^(F - i); c[0] = 1 and the odd powers
     *  vanish (c[i] for odd i is not read).  At every crossing omega is a positive root. */
    hb_status (*frequency_coefficients)(const void *params, HB_REAL_T *c);
    /** Writes e[0..E], e[i] the coefficient of x^(E - i) of E1(x; omega); at a crossing
     *  x = cos(omega tau) is a real root of E1 in [-1, 1]. */
    hb_status (*elimination_coefficients)(const void *params, HB_REAL_T omega, HB_REAL_T *e);
    /** Writes parts[0..3] = R0, R1, I0, I1 at (omega, x): D(i omega) = R0 + y R1 +
     *  i (I0 + y I1) with x = cos(omega tau), y = sin(omega tau), so that at a crossing
     *  y = -R0/R1 = -I0/I1 (the phase of a root x of E1 = R0 I1 - I0 R1). */
    hb_status (*axis_polynomials)(const void *params, HB_REAL_T omega, HB_REAL_T x,
                                  HB_REAL_T *parts);
    /** N: the largest delay multiple, the degree of D(i omega) in z = e^{-i omega tau};
     *  1 ... HB_MAX_DEGREE (read only if delay_coefficients is not NULL). */
    int delay_degree;
    /** Optional (NULL: E1's roots give every phase).  Writes a[0 .. 2 N + 1], a[2 n] +
     *  i a[2 n + 1] the coefficient a_n(omega) of D(i omega) = sum_n a_n z^n with
     *  z = e^{-i omega tau}: at a crossing z is a root on the unit circle. */
    hb_status (*delay_coefficients)(const void *params, HB_REAL_T omega, HB_REAL_T *a);
    /** D(i omega; tau) with its derivatives (omega > 0, tau > 0). */
    hb_status (*on_axis)(const void *params, HB_REAL_T omega, HB_REAL_T tau, HB_ID(on_axis) *out);
    /** d lambda/d tau at a simple root lambda = lambda_re + i lambda_im of D at delay
     *  tau >= 0 (called with lambda_re = 0). */
    hb_status (*root_sensitivity)(const void *params, HB_REAL_T tau, HB_REAL_T lambda_re,
                                  HB_REAL_T lambda_im, HB_REAL_T *re, HB_REAL_T *im);
    /** D at tau = 0 as c2 lambda^2 + c1 lambda + c0. */
    hb_status (*zero_delay)(const void *params, HB_REAL_T *c2, HB_REAL_T *c1, HB_REAL_T *c0);
} HB_ID(model);

/**
 * @brief Real roots of c[0] x^n + c[1] x^(n-1) + ... + c[n] in the open interval (lo, hi).
 *
 * The real roots of the derivatives, from degree 2 (solved by the cancellation-free
 * quadratic formula) up to degree n - 1, split (lo, hi) into pieces on which the polynomial
 * is monotone; a piece holds a root iff the polynomial changes sign over it, and the root is
 * refined by Newton steps kept inside the bracket (bisection otherwise).  A multiple root is
 * reported once if the polynomial vanishes exactly at the critical point; otherwise it may be
 * reported once, twice (close pair) or not at all, as rounding decides.
 *
 * @param[in] c n + 1 finite coefficients, highest power first, c[0] != 0
 * @param[in] n degree, 1 ... HB_MAX_DEGREE
 * @param[in] lo finite lower end (excluded)
 * @param[in] hi finite upper end (excluded), lo < hi
 * @param[out] roots room for n values: roots[0 .. *count - 1] ascending, written only on
 *             ::HB_OK
 * @param[out] count number of roots (0 ... n), written only on ::HB_OK
 * @return ::HB_OK; ::HB_INVALID_ARGUMENT for a NULL pointer, n out of range, c[0] == 0, a
 *         non-finite coefficient or end, or !(lo < hi); ::HB_NONFINITE if evaluating the
 *         polynomial overflowed; ::HB_LIMIT_REACHED if a root did not converge within
 *         HB_BRACKET_ITERATIONS steps.
 */
hb_status HB_ID(real_roots)(const HB_REAL_T *c, int n, HB_REAL_T lo, HB_REAL_T hi,
                            HB_REAL_T *roots, int *count);

/**
 * @brief Positive roots omega of the model's frequency polynomial, ascending.
 *
 * The polynomial in s = omega^2 (trailing zero coefficients, i.e. factors s, dropped) is
 * scaled by Kioustelidis' bound on its positive roots (2 max (-s_i)^(1/i) over its negative
 * coefficients, the max rounded up to a power of two; no negative coefficient: no positive
 * root), u = s / bound, and its real roots in (0, 1.0625) are found by hb_real_roots()
 * numerics, together with its critical points there at which it nearly vanishes (|p| <=
 * 1e-10 sum |p_i u^i|) with no root within 1e-6: HB_REAL_T roots, which rounding may show as no
 * sign change (a perfect square, as without foot-pressure feedback).  These are candidates:
 * the crossing walk keeps an omega only where D itself vanishes.  A quartic in s (F = 8, the
 * paper's models) is first solved in closed form in the double library (Ferrari's
 * factorisation, each real root polished by Newton on the quartic), which stands wherever it
 * decides robustly: roots at least about 3e-4 of their size apart (complex ones included)
 * and no critical point at which the polynomial could be as small as the candidates above
 * (a bound from the distances of the roots); otherwise the isolation above decides.  The
 * same roots to rounding in about half the instructions.  omega = sqrt(u bound),
 * kept if positive, finite and above the previous one (ascending, no duplicates).  At most
 * F/2 roots.
 *
 * @param[in] m the model (only frequency_coefficients is called)
 * @param[out] omega room for capacity values; may be NULL if capacity == 0.  On ::HB_OK
 *             omega[0 .. *count - 1]; on ::HB_BUFFER_TOO_SMALL omega[0 .. capacity - 1], the
 *             smallest roots.  Not written on other statuses.
 * @param[in] capacity entries of omega (>= 0); F/2 always suffices
 * @param[out] count number of roots, written on ::HB_OK and ::HB_BUFFER_TOO_SMALL
 * @return ::HB_OK; ::HB_BUFFER_TOO_SMALL if there are more than capacity roots;
 *         ::HB_INVALID_ARGUMENT; ::HB_NONFINITE if a coefficient is not finite, c[0] == 0
 *         or the bound overflows; ::HB_LIMIT_REACHED if a root did not converge within
 *         HB_BRACKET_ITERATIONS steps; the callback's status if it fails.
 */
hb_status HB_ID(frequency_roots)(const HB_ID(model) *m, HB_REAL_T *omega, int capacity,
                                 int *count);

/**
 * @brief Number of roots of D with Re lambda > 0 just above tau = 0.
 *
 * At tau = 0, D is c2 lambda^2 + c1 lambda + c0 with c2 > 0: c0 < 0 gives 1; c0 == 0 gives
 * 1 if c1 < 0, else 0; c1 == 0 < c0 puts +-i sqrt(c0/c2) on the axis, counted as 2 if
 * Re root_sensitivity(tau = 0, lambda = i sqrt(c0/c2)) > 0, else 0; otherwise 2 if c1 < 0,
 * else 0, except that a pair which reaches the axis at a delay below DBL_MIN (0 < |c1| <
 * 1e-200 c2, c1 and s = Re root_sensitivity of one sign, |c1| < 2 c2 DBL_MIN |s|; e.g. a
 * velocity gain of 5e-324) is counted as it is after that crossing (2 if s > 0, else 0): the
 * crossing walk leaves that crossing out (a phase theta < DBL_MIN omega starts its branch at
 * k = 1).
 *
 * @param[in] m the model (zero_delay is called, root_sensitivity only if c0 > 0 and
 *            |c1| < 1e-200 c2)
 * @param[out] count 0, 1 or 2, written only on ::HB_OK
 * @return ::HB_OK; ::HB_INVALID_ARGUMENT; ::HB_INVALID_PARAMETER if !(c2 > 0);
 *         ::HB_NONFINITE if c1, c0 or the root sensitivity is not finite; a callback's status
 *         if it fails.
 */
hb_status HB_ID(unstable_roots_at_zero_delay)(const HB_ID(model) *m, int *count);

/**
 * @brief Every crossing of the imaginary axis with 0 < tau <= tau_max, in increasing tau.
 *
 * Branches: for each frequency (hb_frequency_roots()), if the model has delay_coefficients,
 * the phase comes from the root z = e^{-i theta} of D(i omega) = sum a_n z^n on the unit
 * circle: N - 1 Schur-Cohn reductions conj(a_0) A(z) - a_N z^N conj(A(1/conj z)), each of
 * which keeps the roots on the circle and lowers the degree by one, leave a_1 z + a_0; its
 * root is taken if no reduction was degenerate (largest new coefficient above 1e-6 of the
 * size of the terms it is the difference of: a unique root on the circle), | |z| - 1 | <=
 * 1e-6, and D(i omega) = A(z/|z|) is at rounding level (below 1e-15 of the sum of the
 * moduli of its terms; taken as it is) or the branch polishes (below) to a root of D.
 * Otherwise (no such callback, two or more roots on the circle, none found): E1(x; omega)
 * with its leading zero coefficients dropped and normalised by its largest |coefficient| has
 * its real roots x in (-1.0625, 1.0625) taken (rejected if |x| > 1 + 1e-6, clamped to
 * [-1, 1]); both signs of y = sin(omega tau) = +-sqrt(1 - x^2) are tried (one if y == 0).
 * theta = atan2(y, x) in [0, 2 pi), 0 within 1e-12 of 2 pi; the first branch k = (theta >=
 * DBL_MIN omega ? 0 : 1) (a root at a delay below DBL_MIN is the zero-delay count's, see
 * hb_unstable_roots_at_zero_delay()) is polished by Newton on D(i omega; tau) = 0 and
 * accepted if |D| <= 1e-9 (1 + omega^2) there; theta is recomputed from the polished
 * (omega, tau) and the branch dropped if it left [0, 2 pi); duplicates
 * (|d omega| <= 1e-9 omega and |d theta| <= 1e-9) are dropped.  An omega at which
 * elimination_coefficients fails, or gives non-finite or all-zero coefficients, is skipped
 * (no crossing frequency); an on_axis failure while polishing rejects the candidate.
 *
 * Walk: the candidates tau_k = (theta + 2 pi k)/omega of all branches are merged in
 * increasing order up to tau_max; each is polished and skipped if it fails the residual test
 * or ends above tau_max; direction = sign of Re root_sensitivity(tau, i omega).
 *
 * @param[in] m the model (every callback may be called)
 * @param[in] tau_max finite, > 0
 * @param[out] out room for capacity crossings; may be NULL if capacity == 0.  Holds
 *             out[0 .. min(*count, capacity) - 1] on ::HB_OK, ::HB_BUFFER_TOO_SMALL and
 *             ::HB_LIMIT_REACHED.  Scratch otherwise: entries may have been overwritten when
 *             a callback fails during the walk (never on ::HB_INVALID_ARGUMENT).
 * @param[in] capacity entries of out (>= 0)
 * @param[out] count number of crossings found (may exceed capacity), written only on
 *             ::HB_OK, ::HB_BUFFER_TOO_SMALL and ::HB_LIMIT_REACHED (then: the number found
 *             before the limit)
 * @return ::HB_OK; ::HB_BUFFER_TOO_SMALL if more than capacity crossings (only the first
 *         capacity are walked and evaluated, the rest counted per branch without a walk:
 *         the work grows with capacity, not with tau_max; a callback failure beyond them is
 *         not seen); ::HB_LIMIT_REACHED if there are more than HB_MAX_CROSSINGS crossings
 *         below tau_max (count = HB_MAX_CROSSINGS), or a root or polish reached
 *         HB_BRACKET_ITERATIONS or HB_POLISH_ITERATIONS without converging;
 *         ::HB_INVALID_ARGUMENT (also for NaN, infinite or non-positive tau_max);
 *         ::HB_INVALID_PARAMETER, ::HB_NONFINITE from the zero-delay count or the
 *         frequency roots; ::HB_NONFINITE if a root sensitivity is not finite;
 *         ::HB_PRECISION_LOST (float runtime only) if the branches do not explain the changes
 *         of the number of zeros of the delay polynomial inside the unit circle over omega
 *         (counted by Schur-Cohn below the lowest, between consecutive and above the highest
 *         crossing frequency) and bisection on that count cannot recover the crossing
 *         frequency missed (clustered roots of the frequency polynomial, which float does
 *         not resolve); a callback's status if frequency_coefficients, zero_delay or
 *         root_sensitivity fails.
 */
hb_status HB_ID(crossings)(const HB_ID(model) *m, HB_REAL_T tau_max, HB_ID(crossing) *out,
                           int capacity, int *count);

/**
 * @brief The first loss of stability up to tau_max.
 *
 * The first crossing of the walk of hb_crossings() at which the number of unstable roots,
 * counted from hb_unstable_roots_at_zero_delay() and changed by 2 * direction at every
 * crossing, goes from 0 to positive.
 *
 * @param[in] m the model
 * @param[in] tau_max finite, > 0
 * @param[out] critical that crossing, written only on ::HB_OK
 * @return ::HB_OK; ::HB_NO_CROSSING if stability is not lost for 0 < tau <= tau_max (also
 *         when the system is already unstable at tau = 0+ and stays so: the walk stops as soon
 *         as the system is unstable with no stabilising crossing left below tau_max);
 *         ::HB_LIMIT_REACHED if HB_MAX_CROSSINGS candidates were scanned first, or a cap of
 *         HB_BRACKET_ITERATIONS or HB_POLISH_ITERATIONS was reached; the other statuses of
 *         hb_crossings() except ::HB_BUFFER_TOO_SMALL.
 */
hb_status HB_ID(critical_delay)(const HB_ID(model) *m, HB_REAL_T tau_max,
                                HB_ID(crossing) *critical);

/**
 * @brief hb_critical_delay() and the zero-delay count it starts from, from one walk.
 *
 * @param[in] m the model
 * @param[in] tau_max finite, > 0
 * @param[out] critical the first loss of stability, written only on ::HB_OK
 * @param[out] unstable_at_zero hb_unstable_roots_at_zero_delay() of the model, written only
 *             on ::HB_OK
 * @return the statuses of hb_critical_delay() (::HB_INVALID_ARGUMENT also for a NULL
 *         unstable_at_zero)
 */
hb_status HB_ID(first_instability)(const HB_ID(model) *m, HB_REAL_T tau_max,
                                   HB_ID(crossing) *critical, int *unstable_at_zero);

/**
 * @brief Number of roots of D(lambda; tau) with Re lambda > 0 at the delay tau.
 *
 * The zero-delay count plus, for every branch of hb_crossings() whose first tau_k <= tau,
 * 2 * direction * (number of k with tau_k <= tau), the direction being that of the branch's
 * first crossing (Re (d lambda/d tau)^-1 at lambda = i omega does not depend on k, so all
 * crossings of one branch have the same direction).  The tau_k are the unpolished candidates
 * (theta + 2 pi k)/omega of the polished branch; no walk, so the cost does not grow with tau.
 *
 * @param[in] m the model
 * @param[in] tau finite, > 0
 * @param[out] count the number of unstable roots, written only on ::HB_OK
 * @return ::HB_OK; ::HB_LIMIT_REACHED if one branch has more than HB_MAX_CROSSINGS
 *         crossings up to tau, the count would overflow an int, or a cap of
 *         HB_BRACKET_ITERATIONS or HB_POLISH_ITERATIONS was reached; ::HB_NO_SOLUTION if the
 *         count comes out negative (a crossing frequency was missed); ::HB_INVALID_ARGUMENT
 *         (also for NaN, infinite or non-positive tau); ::HB_NONFINITE if a root sensitivity
 *         is not finite; ::HB_PRECISION_LOST (float runtime only, as hb_crossings());
 *         the statuses of hb_unstable_roots_at_zero_delay() and hb_frequency_roots(); a
 *         callback's status if root_sensitivity fails.
 */
hb_status HB_ID(unstable_root_count)(const HB_ID(model) *m, HB_REAL_T tau, int *count);

/**
 * A delay line of a sampled controller: the last capacity samples of one signal, in storage
 * the caller owns (no heap), for the delayed inputs of a control law (x(t - n T) at a tick
 * period T).  Push and read are O(1), with no loop; only initialisation touches every slot.
 * Change the delay at run time by reading at another age (up to capacity - 1).
 */
typedef struct HB_ID(delay_line) {
    HB_REAL_T *samples; /**< capacity slots, owned by the caller */
    int32_t capacity;   /**< slots, 1 ... HB_MAX_DELAY_SAMPLES */
    int32_t newest;     /**< slot of the newest sample */
} HB_ID(delay_line);

/**
 * @brief Set up a delay line on caller storage, every slot (the history before the first
 *        push) set to initial.
 * @param[out] d the delay line
 * @param[in] storage capacity slots (kept by d: must outlive it)
 * @param[in] capacity 1 ... HB_MAX_DELAY_SAMPLES: the largest age read plus one (a delay of n
 *            ticks needs capacity >= n + 1)
 * @param[in] initial finite value of the history
 * @return HB_OK; HB_INVALID_ARGUMENT for a NULL pointer, capacity out of range or a
 *         non-finite initial (d is then untouched).
 * O(capacity) (a loop of capacity iterations): call it at start-up, not in an ISR.
 */
hb_status HB_ID(delay_init)(HB_ID(delay_line) *d, HB_REAL_T *storage, int32_t capacity,
                            HB_REAL_T initial);

/**
 * @brief Append the newest sample (the oldest is forgotten).
 * @param[in,out] d an initialised delay line
 * @param[in] x the sample; a non-finite one is refused (HB_INVALID_ARGUMENT, d untouched),
 *            so that every sample a read returns is finite
 * @return HB_OK; HB_INVALID_ARGUMENT.  Constant time, no loop: fit for an ISR.
 */
hb_status HB_ID(delay_push)(HB_ID(delay_line) *d, HB_REAL_T x);

/**
 * @brief The sample pushed age pushes ago (age 0: the newest), x(t - age T).
 * @param[in] d an initialised delay line
 * @param[in] age 0 ... capacity - 1 (ticks)
 * @param[out] out the sample (finite), written only on HB_OK
 * @return HB_OK; HB_INVALID_ARGUMENT for a NULL pointer or an age out of range.  Constant
 *         time, no loop: fit for an ISR.
 */
hb_status HB_ID(delay_read)(const HB_ID(delay_line) *d, int32_t age, HB_REAL_T *out);
