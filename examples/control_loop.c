/**
 * @file control_loop.c
 * @brief A 1 kHz balance controller on the simulated pendulum, with a stability monitor that
 *        judges the delay the controller really runs.
 *
 * Hand-written: it uses the generated library of the paper's model (generated/paper/: the
 * closed forms, the root solving and the control fast path paper_control.h) and the runtime
 * (generated/runtime/: the root finding and the delay lines hb_delay_*); nothing else.  Build
 * from the repository root (make c):
 *   cc -std=c99 -O2 -Igenerated/paper -Igenerated/runtime examples/control_loop.c
 *      generated/paper/paper.c generated/paper/paper_control.c
 *      generated/runtime/hb_runtime.c generated/runtime/hb_delay.c -lm
 * Run:   ./a.out tau [duration [amplitude [omega [tau2 [P2 D2]]]]]
 *   tau        base delay tau (s), 0 < tau <= MAX_TAU = MAX_LAG ticks (0.25 s unless built
 *              with -DMAX_LAG=<ticks>)
 *   duration   simulated time (s), 0 < duration <= 3600, default 20
 *   amplitude  initial history phi(t) = amplitude cos(omega t), t <= 0 (rad), |.| <= 0.5,
 *              default 0.01
 *   omega      its angular frequency (rad/s), 0 <= omega <= 1000, default 3
 *   tau2       the delay from half time on (s), as tau; default tau (no change)
 *   P2 D2      the gains from half time on (s^-2, s^-1), |.| <= 1e6; default P, D
 * A bad argument is one line on stderr and exit status 2.
 *
 * The controller (controller_tick) runs every TICK = 1 ms: it samples phi, phi' and the foot
 * moment M_f (4) into delay lines (hb_delay_push) and applies the delayed saturated law (5)
 * of the control fast path (paper_controller_torque, parameters validated once),
 *   Q = alpha tanh[(K_p phi(t - 2 tau) + K_d phi'(t - 2 tau) + K_f M_f(t - tau))/alpha],
 * which the zero-order hold keeps for the whole tick.  It does no I/O, no allocation and
 * no check beyond the library's own: the delay lines are sized at compile time from MAX_TAU
 * (2 MAX_LAG + 1 samples each) and the delays are whole ticks, lag = lround(tau/TICK),
 * so the controller really runs the base delay lag * TICK (foot channel lag ticks, position
 * and velocity 2 lag ticks), not the requested tau.  A new delay or new gains take effect at
 * the next tick (controller_configure, outside the tick).
 *
 * The monitor (monitor, outside the tick, once per configuration) judges that delay,
 * lag * TICK: the number of unstable roots there (paper_unstable_root_count) and the margin,
 * the signed distance in seconds to the nearest crossing that changes stability (from
 * paper_crossings): positive = how much more delay keeps it stable, negative = how much less
 * delay would make it stable.  The hold itself adds half a tick of delay on average (the
 * monitor does not count it).
 *
 * The plant (3) is integrated by RK4 with ten sub-steps per tick (the simulation, not the
 * controller).  Output: "# ..." lines, "t phi dphi Q" every 10 ms, and as the last line the
 * verdict at the delay and gains in effect at the end:
 *   stable margin=<seconds> s tau=<run delay> s ticks=<lag>
 *   unstable margin=<seconds> s tau=<run delay> s ticks=<lag>
 * (margin=none when no delay below is stable, or no crossing lies up to 2 s).
 */
#include "paper.h"
#include "paper_control.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TICK 0.001        /* controller period (s): 1 kHz */
#define TICKS_PER_S 1000L /* 1/TICK */
#ifndef MAX_LAG
#define MAX_LAG 250 /* the largest base delay the delay lines hold, in ticks (0.25 s) */
#endif
#define MAX_TAU ((double)MAX_LAG * TICK) /* the same in seconds */
/* delay-line length: the position and velocity channels look 2 lag <= 2 MAX_LAG ticks back */
#define LINE (2 * MAX_LAG + 1)
#define SUBSTEPS 10       /* RK4 sub-steps of the plant per tick */
#define PRINT_EVERY 10    /* ticks between output lines */
#define MONITOR_TAU_MAX 2.0 /* the monitor's crossings up to this delay (s) */
#define MAX_CROSSINGS 256

/* The controller: the control fast path of the paper's model (paper_control.h: the
 * parameters validated once by paper_controller_init, no re-validation per tick), its delay
 * in ticks and its delay lines (hb_delay_*, on the static storage below). */
typedef struct controller {
    paper_params p;            /* the parameters the monitor judges */
    paper_controller law;      /* the prepared law (5) and foot moment (4) */
    long lag;                  /* base delay in ticks: foot lag, position/velocity 2 lag */
    hb_delay_line phi, dphi, moment;
} controller;

/* the delay lines' storage: LINE samples of each signal */
static double line_storage[3][LINE];

/* Set the delay (ticks, 1 ... MAX_LAG) and the gains; takes effect at the next tick. */
static int controller_configure(controller *c, long lag, double P, double D)
{
    paper_params p = c->p;
    paper_controller law;
    p.P = P;
    p.D = D;
    if (lag < 1 || lag > MAX_LAG || paper_controller_init(&p, &law) != HB_OK) {
        return 1;
    }
    c->p = p;
    c->law = law;
    c->lag = lag;
    return 0;
}

/* One tick: sample the sensors, push them, compute the torque Q to hold until the next
 * tick.  No I/O, no allocation, no loop; the library's status is returned. */
static hb_status controller_tick(controller *c, double phi, double dphi, double *q)
{
    double m, m_1, phi_2, dphi_2;
    hb_status st = paper_controller_foot_moment(&c->law, phi, &m);
    if (st == HB_OK) {
        st = hb_delay_push(&c->phi, phi);
    }
    if (st == HB_OK) {
        st = hb_delay_push(&c->dphi, dphi);
    }
    if (st == HB_OK) {
        st = hb_delay_push(&c->moment, m);
    }
    /* the delayed saturated control law (5): M_f(t - tau), phi(t - 2 tau), phi'(t - 2 tau) */
    if (st == HB_OK) {
        st = hb_delay_read(&c->moment, (int32_t)c->lag, &m_1);
    }
    if (st == HB_OK) {
        st = hb_delay_read(&c->phi, (int32_t)(2 * c->lag), &phi_2);
    }
    if (st == HB_OK) {
        st = hb_delay_read(&c->dphi, (int32_t)(2 * c->lag), &dphi_2);
    }
    if (st == HB_OK) {
        st = paper_controller_torque(&c->law, m_1, phi_2, dphi_2, q);
    }
    return st;
}

/* ---- the simulated plant -------------------------------------------------------------- */
static int plant_derivative(const paper_params *p, double phi, double dphi, double q,
                            double *d_phi, double *d_dphi)
{
    *d_phi = dphi;
    return paper_plant_acceleration(p, phi, q, d_dphi) != HB_OK;
}

/* one RK4 step of the plant (3) over h with the torque q held */
static int plant_step(const paper_params *p, double h, double q, double *phi, double *dphi)
{
    double k1p, k1v, k2p, k2v, k3p, k3v, k4p, k4v;
    int err = plant_derivative(p, *phi, *dphi, q, &k1p, &k1v);
    err |= plant_derivative(p, *phi + 0.5 * h * k1p, *dphi + 0.5 * h * k1v, q, &k2p, &k2v);
    err |= plant_derivative(p, *phi + 0.5 * h * k2p, *dphi + 0.5 * h * k2v, q, &k3p, &k3v);
    err |= plant_derivative(p, *phi + h * k3p, *dphi + h * k3v, q, &k4p, &k4v);
    *phi += h / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p);
    *dphi += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    return err;
}

/* ---- the monitor (outside the tick) --------------------------------------------------- */
typedef struct verdict {
    int known;      /* 0: the library could not judge (status printed) */
    int stable;     /* no root with Re lambda > 0 at the run delay */
    int has_margin; /* a crossing changing stability was found */
    double margin;  /* signed distance to it (s) */
    double tau;     /* the delay judged: lag * TICK (s) */
    long lag;
} verdict;

/* The verdict at the delay the controller runs, lag * TICK: the unstable-root count there,
 * and the margin to the nearest delay where stability changes, walking the crossings
 * (the count starts at the zero-delay count and changes by 2 direction at each). */
static verdict monitor(const controller *c, double t)
{
    static hb_crossing x[MAX_CROSSINGS]; /* static: no large stack frame */
    verdict v = {0, 0, 0, 0.0, 0.0, 0};
    int unstable = 0, count = 0, zero = 0, n, i;
    double last_stable_end = -1.0;
    hb_status st;
    v.lag = c->lag;
    v.tau = (double)c->lag * TICK;
    st = paper_unstable_root_count(&c->p, v.tau, &unstable);
    if (st == HB_OK) {
        st = paper_unstable_roots_at_zero_delay(&c->p, &zero);
    }
    if (st == HB_OK) {
        st = paper_crossings(&c->p, MONITOR_TAU_MAX, x, MAX_CROSSINGS, &count);
    }
    if (st != HB_OK) {
        printf("# monitor t=%.3f P=%.6g D=%.6g tau=%.6f status=%d (%s)\n", t, c->p.P, c->p.D,
               v.tau, (int)st, hb_status_message(st));
        return v;
    }
    v.known = 1;
    v.stable = unstable == 0;
    n = zero;
    for (i = 0; i < count; ++i) {
        const int before = n;
        n += 2 * x[i].direction;
        if (x[i].tau <= v.tau) {
            if (before == 0 && n > 0) {
                last_stable_end = x[i].tau; /* stability lost here, below the run delay */
            }
        } else if (v.stable && before == 0 && n > 0) {
            v.has_margin = 1;  /* the first loss of stability above the run delay */
            v.margin = x[i].tau - v.tau;
            break;
        }
    }
    if (!v.stable && last_stable_end > 0.0) {
        v.has_margin = 1;
        v.margin = last_stable_end - v.tau;
    }
    printf("# monitor t=%.3f P=%.6g D=%.6g tau=%.6f ticks=%ld unstable_roots=%d ", t, c->p.P,
           c->p.D, v.tau, v.lag, unstable);
    if (v.has_margin) {
        printf("margin=%.9f %s\n", v.margin, v.stable ? "stable" : "unstable");
    } else {
        printf("margin=none %s\n", v.stable ? "stable" : "unstable");
    }
    return v;
}

/* ---- the command line ------------------------------------------------------------------ */
/* argv[i] as a number in [lo, hi] (open at lo if open_lo); 0 on success, else one line on
 * stderr */
static int number(const char *what, const char *s, double lo, double hi, int open_lo,
                  double *out)
{
    char *end = NULL;
    double x;
    errno = 0;
    x = strtod(s, &end);
    if (end == s || *end != '\0' || errno == ERANGE || !isfinite(x) || x > hi
        || (open_lo ? !(x > lo) : !(x >= lo))) {
        fprintf(stderr, "control_loop: %s: expected a number in %c%g, %g], got '%s'\n", what,
                open_lo ? '(' : '[', lo, hi, s);
        return 1;
    }
    *out = x;
    return 0;
#undef c
}

/* the controller (static: its delay lines are the example's only large memory) */
static controller the_controller = {{471.0, 600.0, 1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0},
                                    {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, 1, {NULL, 0, 0},
                                    {NULL, 0, 0}, {NULL, 0, 0}};

int main(int argc, char **argv)
{
    controller *const c = &the_controller;
    double tau, duration = 20.0, amplitude = 0.01, omega0 = 3.0, tau2, p2 = c->p.P, d2 = c->p.D;
    double phi, dphi = 0.0;
    long lag, lag2, ticks, n, k;
    verdict v;
    int bad;

    if (argc < 2 || argc > 8 || argc == 7) {
        fprintf(stderr, "usage: control_loop tau [duration [amplitude [omega [tau2 [P2 D2]]]]]"
                        " (tau, tau2 in (0, %g] s)\n", MAX_TAU);
        return 2;
    }
    bad = number("tau (s)", argv[1], 0.0, MAX_TAU, 1, &tau);
    tau2 = tau;
    bad = bad || (argc > 2 && number("duration (s)", argv[2], 0.0, 3600.0, 1, &duration));
    bad = bad || (argc > 3 && number("amplitude (rad)", argv[3], -0.5, 0.5, 0, &amplitude));
    bad = bad || (argc > 4 && number("omega (rad/s)", argv[4], 0.0, 1000.0, 0, &omega0));
    bad = bad || (argc > 5 && number("tau2 (s)", argv[5], 0.0, MAX_TAU, 1, &tau2));
    bad = bad || (argc > 7 && number("P2 (s^-2)", argv[6], -1e6, 1e6, 0, &p2));
    bad = bad || (argc > 7 && number("D2 (s^-1)", argv[7], -1e6, 1e6, 0, &d2));
    if (bad) {
        return 2;
    }
    /* whole ticks: tau in (0, MAX_TAU] gives 0 ... MAX_LAG, no overflow */
    lag = lround(tau * TICKS_PER_S);
    lag2 = lround(tau2 * TICKS_PER_S);
    ticks = lround(duration * TICKS_PER_S);
    if (lag < 1 || lag2 < 1) {
        fprintf(stderr, "control_loop: the delay is below half a tick (%g s)\n", 0.5 * TICK);
        return 2;
    }
    {
        paper_params q = c->p;
        q.P = p2;
        q.D = d2;
        if (paper_check_parameters(&q) != HB_OK) {
            fprintf(stderr, "control_loop: P2 = %g, D2 = %g: %s\n", p2, d2,
                    hb_status_message(HB_INVALID_PARAMETER));
            return 2;
        }
    }
    if (controller_configure(c, lag, c->p.P, c->p.D) != 0
        || hb_delay_init(&c->phi, line_storage[0], LINE, 0.0) != HB_OK
        || hb_delay_init(&c->dphi, line_storage[1], LINE, 0.0) != HB_OK
        || hb_delay_init(&c->moment, line_storage[2], LINE, 0.0) != HB_OK) {
        fprintf(stderr, "control_loop: the default parameters are refused\n");
        return 2;
    }
    /* initial history phi(t) = A cos(omega t) on [-2 MAX_TAU, 0]: every delay is readable */
    for (k = LINE - 1; k >= 1; --k) {
        const double t = -(double)k * TICK;
        const double x = amplitude * cos(omega0 * t);
        double m;
        if (paper_controller_foot_moment(&c->law, x, &m) != HB_OK
            || hb_delay_push(&c->phi, x) != HB_OK
            || hb_delay_push(&c->dphi, -amplitude * omega0 * sin(omega0 * t)) != HB_OK
            || hb_delay_push(&c->moment, m) != HB_OK) {
            return 1;
        }
    }
    printf("# 1 kHz control loop: requested tau=%.9g s, run %ld ticks = %.6f s; duration=%.3f s;"
           " delay lines %ld samples (MAX_TAU=%g s)\n", tau, lag, (double)lag * TICK,
           duration, (long)LINE, MAX_TAU);
    v = monitor(c, 0.0);
    printf("# t phi dphi Q\n");
    phi = amplitude;
    for (n = 0; n <= ticks; ++n) {
        const double t = (double)n * TICK;
        double q;
        if (n == ticks / 2 && argc > 5) {
            if (controller_configure(c, lag2, p2, d2) != 0) {
                return 1;
            }
            printf("# at t=%.3f: tau=%.9g s requested, run %ld ticks; P=%g D=%g\n", t, tau2,
                   lag2, p2, d2);
            v = monitor(c, t);
        }
        if (controller_tick(c, phi, dphi, &q) != HB_OK) {
            printf("# the controller failed at t=%.3f\n", t);
            return 1;
        }
        if (n % PRINT_EVERY == 0) {
            printf("%.3f %.12e %.12e %.12e\n", t, phi, dphi, q);
        }
        for (k = 0; k < SUBSTEPS; ++k) {
            if (plant_step(&c->p, TICK / SUBSTEPS, q, &phi, &dphi)) {
                printf("# the pendulum fell (non-finite state) at t=%.3f\n", t);
                return 3;
            }
        }
    }
    if (!v.known) {
        printf("unknown margin=none s tau=%.6f s ticks=%ld\n", v.tau, v.lag);
        return 1;
    }
    if (v.has_margin) {
        printf("%s margin=%.9f s tau=%.6f s ticks=%ld\n", v.stable ? "stable" : "unstable",
               v.margin, v.tau, v.lag);
    } else {
        printf("%s margin=none s tau=%.6f s ticks=%ld\n", v.stable ? "stable" : "unstable",
               v.tau, v.lag);
    }
    return 0;
}
