/**
 * @file control_loop.c
 * @brief A 1 kHz balance controller on the simulated pendulum, with a stability monitor.
 *
 * Hand-written: it uses the generated library of the paper's model (generated/paper/) and the
 * runtime (generated/runtime/); nothing else.  Build from the repository root (make c):
 *   cc -std=c99 -O2 -Igenerated/paper -Igenerated/runtime examples/control_loop.c
 *      generated/paper/paper.c generated/runtime/hb_runtime.c -lm
 * Run:   ./a.out [tau [duration [amplitude [omega [P2 D2]]]]]
 *
 * Every millisecond the controller samples phi, phi' and the foot moment M_f (4), pushes them
 * into ring buffers, and applies the delayed saturated law (5),
 *   Q = alpha tanh[(K_p phi(t - 2 tau) + K_d phi'(t - 2 tau) + K_f M_f(t - tau))/alpha],
 * held constant over the millisecond (zero-order hold).  The plant (3) is integrated by RK4
 * with ten sub-steps per tick.  The initial history is phi(t) = A cos(omega t), t <= 0.
 * If P2 and D2 are given, the gains switch to them at half time.  Whenever the gains change,
 * the monitor reports the stability margin tau_c - tau (paper_hopf_point).
 *
 * Output: "# ..." comment lines, then "t phi dphi Q" every 10 ms.  No heap allocation.
 */
#include "paper.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define TICK 0.001      /* controller period (s): 1 kHz */
#define SUBSTEPS 10     /* RK4 sub-steps of the plant per tick */
#define RING 2048       /* ring buffer length (samples): delays up to 2 tau <= 2 s */
#define PRINT_EVERY 10  /* ticks between output lines */

/* A ring buffer of the last RING samples; read(k) is the sample k ticks ago. */
typedef struct ring {
    double v[RING];
    long head;
} ring;

static void ring_push(ring *r, double x)
{
    r->head = (r->head + 1) % RING;
    r->v[r->head] = x;
}

static double ring_read(const ring *r, long ago)
{
    return r->v[(r->head - ago % RING + RING) % RING];
}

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

/* The verdict at the delay the loop really runs (lag ticks, not the requested tau): the
 * number of unstable roots there (paper_unstable_root_count), and the margin tau_c - tau when
 * stability is lost at some tau_c (paper_hopf_point). */
static void monitor(const paper_params *p, double t, double tau)
{
    paper_hopf_result h;
    int unstable = 0;
    const hb_status st_count = paper_unstable_root_count(p, tau, &unstable);
    const hb_status st = paper_hopf_point(p, 10.0, &h);
    if (st_count != HB_OK) {
        printf("# margin t=%.3f P=%.6g D=%.6g tau=%.6f status=%d (%s)\n", t, p->P, p->D, tau,
               (int)st_count, hb_status_message(st_count));
    } else if (st == HB_OK) {
        printf("# margin t=%.3f P=%.6g D=%.6g tau=%.6f tau_c=%.9f margin=%.9f %s\n", t, p->P,
               p->D, tau, h.tau_c, h.tau_c - tau, unstable == 0 ? "stable" : "UNSTABLE");
    } else {
        printf("# margin t=%.3f P=%.6g D=%.6g tau=%.6f no tau_c below 10 s %s\n", t, p->P, p->D,
               tau, unstable == 0 ? "stable" : "UNSTABLE");
    }
}

int main(int argc, char **argv)
{
    /* Table 1 and the paper's point M: k_t, mg, l, J_A, k_f, F, P, D, alpha */
    paper_params p = {471.0, 600.0, 1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0};
    const double tau = argc > 1 ? atof(argv[1]) : 0.1;
    const double duration = argc > 2 ? atof(argv[2]) : 20.0;
    const double amplitude = argc > 3 ? atof(argv[3]) : 0.01;
    const double omega0 = argc > 4 ? atof(argv[4]) : 3.0;
    const int switch_gains = argc > 6;
    const double p2 = switch_gains ? atof(argv[5]) : p.P;
    const double d2 = switch_gains ? atof(argv[6]) : p.D;
    static ring phi_hist, dphi_hist, moment_hist; /* static: no large stack frames */
    const long lag1 = lround(tau / TICK);         /* tau in ticks (M_f delay) */
    const long lag2 = 2 * lag1;                   /* 2 tau in ticks (phi, phi' delay) */
    const long ticks = lround(duration / TICK);
    double phi = amplitude, dphi = 0.0;
    long n, k;

    if (!(tau > 0.0) || lag2 >= RING || !(duration > 0.0) || paper_check_parameters(&p)) {
        fprintf(stderr, "usage: %s [tau (0, %.3f] [duration [amplitude [omega [P2 D2]]]]]\n",
                argv[0], 0.5 * (RING - 1) * TICK);
        return 2;
    }
    /* initial history phi(t) = A cos(omega t) on [-2 tau, 0] */
    for (k = lag2; k >= 1; --k) {
        const double t = -(double)k * TICK;
        double m;
        ring_push(&phi_hist, amplitude * cos(omega0 * t));
        ring_push(&dphi_hist, -amplitude * omega0 * sin(omega0 * t));
        if (paper_foot_moment(&p, amplitude * cos(omega0 * t), &m) != HB_OK) {
            return 1;
        }
        ring_push(&moment_hist, m);
    }
    printf("# 1 kHz control loop, tau=%.6f s (%ld ticks), duration=%.3f s\n", tau, lag1,
           duration);
    monitor(&p, 0.0, (double)lag1 * TICK);
    printf("# t phi dphi Q\n");
    for (n = 0; n <= ticks; ++n) {
        const double t = (double)n * TICK;
        double m, q;
        if (switch_gains && n == ticks / 2) {
            p.P = p2;
            p.D = d2;
            monitor(&p, t, (double)lag1 * TICK);
        }
        /* sample the sensors and store them */
        if (paper_foot_moment(&p, phi, &m) != HB_OK) {
            return 1;
        }
        ring_push(&phi_hist, phi);
        ring_push(&dphi_hist, dphi);
        ring_push(&moment_hist, m);
        /* the delayed saturated control law (5): M_f(t - tau), phi(t - 2 tau), phi'(t - 2 tau) */
        if (paper_control_torque(&p, ring_read(&moment_hist, lag1), ring_read(&phi_hist, lag2),
                                 ring_read(&dphi_hist, lag2), &q) != HB_OK) {
            return 1;
        }
        if (n % PRINT_EVERY == 0) {
            printf("%.3f %.12e %.12e %.12e\n", t, phi, dphi, q);
        }
        for (k = 0; k < SUBSTEPS; ++k) {
            if (plant_step(&p, TICK / SUBSTEPS, q, &phi, &dphi)) {
                printf("# the pendulum fell (non-finite state) at t=%.3f\n", t);
                return 3;
            }
        }
    }
    return 0;
}
