/* Where hopf_point's time goes: loops over a batch of parameter sets, each timed by
 * derive/bench/bench_codegen.py (one call a part, through ctypes).  Compiled with a model's
 * generated C included (MODEL_C, e.g. "paper.c"; PFX(x) its prefix, paper_##x) and the
 * runtime, so that the generated bodies without their checks (static) are in reach.
 *
 *   frequency_roots  the public <model>_frequency_roots of every point: the runtime's roots of
 *                    the frequency polynomial (for a quartic in omega^2 its closed form with
 *                    the checks that it decides, else the root isolation), with the
 *                    parameter check;
 *   zero_delay       the public <model>_unstable_roots_at_zero_delay;
 *   floor            what no root finder removes, given the crossing frequencies and the
 *                    critical point of every point (computed before, outside the timing): the
 *                    parameter check, the frequency coefficients, per crossing frequency the
 *                    delay coefficients and one atan2 of the crossing's own (sin theta,
 *                    cos theta) (the phase theta from part_phases(), so that atan2 sees the
 *                    arguments the runtime gives it: its time depends on them), and at the
 *                    critical point Re d lambda / d tau and the Hopf coefficients with their
 *                    sin/cos.
 *
 * Each returns a sum of what it computed, so that nothing is optimised away.  Not part of any
 * library: a benchmark driver. */
#include <float.h>
#include <math.h>

#include MODEL_C

#define TWO_PI 6.28318530717958647692
#define PARTS_CROSSINGS 256

double PFX(part_frequency_roots)(const PFX(params) *p, int n, double *omega, int capacity,
                                 int *count)
{
    double sum = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        double w[HB_MAX_DEGREE];
        int c = 0;
        int k;
        if (PFX(frequency_roots)(&p[i], w, &c) != HB_OK) {
            c = 0;
        }
        count[i] = (c < capacity) ? c : capacity;
        for (k = 0; k < count[i]; ++k) {
            omega[i * capacity + k] = w[k];
            sum += w[k];
        }
    }
    return sum;
}

double PFX(part_zero_delay)(const PFX(params) *p, int n)
{
    double sum = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        int c = 0;
        if (PFX(unstable_roots_at_zero_delay)(&p[i], &c) == HB_OK) {
            sum += (double)c;
        }
    }
    return sum;
}

/* The phase theta in [0, 2 pi) of every crossing frequency omega[i * capacity + k] (from
 * part_frequency_roots()), from the branch-0 crossing tau_0 = theta / omega that
 * <model>_crossings reports (the nearest in omega), as (sin theta, cos theta); a frequency
 * without one gets (0, 1).
 * Returns the number of those. */
int PFX(part_phases)(const PFX(params) *p, int n, const double *omega, int capacity,
                     const int *count, double *sine, double *cosine)
{
    int missing = 0;
    int i;
    for (i = 0; i < n; ++i) {
        hb_crossing x[PARTS_CROSSINGS];
        double lowest = DBL_MAX;
        hb_status status;
        int nc = 0;
        int k;
        int j;
        for (k = 0; k < count[i]; ++k) {
            const int at = i * capacity + k;
            lowest = (omega[at] < lowest) ? omega[at] : lowest;
            sine[at] = 0.0;
            cosine[at] = 1.0;
        }
        status = (count[i] == 0) ? HB_OK
                 : PFX(crossings)(&p[i], 1.001 * TWO_PI / lowest, x, PARTS_CROSSINGS, &nc);
        if ((status != HB_OK) && (status != HB_BUFFER_TOO_SMALL)) { /* a full buffer: its own */
            missing += count[i];
            continue;
        }
        for (k = 0; k < count[i]; ++k) { /* the nearest branch-0 crossing (its omega polished
                                          * on D, within 1e-6 of the polynomial's root) */
            const int at = i * capacity + k;
            double nearest = 1e-6 * omega[at];
            int best = -1;
            for (j = 0; (j < nc) && (j < PARTS_CROSSINGS); ++j) {
                const double gap = fabs(x[j].omega - omega[at]);
                if ((x[j].branch == 0) && (gap <= nearest)) {
                    nearest = gap;
                    best = j;
                }
            }
            if (best >= 0) {
                sine[at] = sin(x[best].omega * x[best].tau);
                cosine[at] = cos(x[best].omega * x[best].tau);
            } else {
                ++missing;
            }
        }
    }
    return missing;
}

double PFX(part_floor)(const PFX(params) *p, int n, const double *omega, int capacity,
                       const int *count, const double *sine, const double *cosine,
                       const PFX(hopf_result) *critical, const int *status)
{
    double sum = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        double c[2 * HB_MAX_DEGREE + 1];
        double a[2 * (HB_MAX_DEGREE + 1)];
        int k;
        if (PFX(check_parameters)(&p[i]) != HB_OK) {
            continue;
        }
        if (PFX(frequency_coefficients_body)(&p[i], c) == HB_OK) {
            sum += c[0];
        }
        for (k = 0; k < count[i]; ++k) {
            const int at = i * capacity + k;
            if (PFX(delay_coefficients_body)(&p[i], omega[at], a) == HB_OK) {
                sum += a[0] + atan2(sine[at], cosine[at]);
            }
        }
        if (status[i] == HB_OK) {
            double re = 0.0;
            double im = 0.0;
            PFX(hopf) h;
            const double w = critical[i].omega_c;
            const double t = critical[i].tau_c;
            if ((PFX(root_sensitivity_body)(&p[i], t, 0.0, w, &re, &im) == HB_OK)
                && (PFX(hopf_coefficients_body)(&p[i], w, t, &h) == HB_OK)) {
                sum += re + h.re_delta;
            }
        }
    }
    return sum;
}
