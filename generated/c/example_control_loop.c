/* generated from templates/c/example_control_loop.c.jinja — do not edit */
/**
 * @file example_control_loop.c
 * @brief A 1 kHz balance controller on the simulated pendulum, with a stability monitor.
 *
 * Build: cc -std=c99 -O2 example_control_loop.c balance.c balance_roots.c -lm
 * Run:   ./a.out [tau [duration [amplitude [omega [P2 D2]]]]]
 *
 * Every millisecond the controller samples phi, phi' and the foot moment M_f (4), pushes them
 * into ring buffers, and applies the delayed saturated law (5),
 *   Q = alpha tanh[(K_p phi(t - 2 tau) + K_d phi'(t - 2 tau) + K_f M_f(t - tau))/alpha],
 * held constant over the millisecond (zero-order hold).  The plant (3) is integrated by RK4
 * with ten sub-steps per tick.  The initial history is phi(t) = A cos(omega t), t <= 0.
 * If P2 and D2 are given, the gains switch to them at half time.  Whenever the gains change,
 * the monitor reports the stability margin tau_c - tau (balance_hopf_point).
 *
 * Output: "# ..." comment lines, then "t phi dphi Q" every 10 ms.  No heap allocation.
 */
#include "balance.h"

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

static int plant_derivative(const balance_params *p, double phi, double dphi, double q,
                            double *d_phi, double *d_dphi)
{
    *d_phi = dphi;
    return balance_plant_acceleration(p, phi, q, d_dphi) != BALANCE_OK;
}

/* one RK4 step of the plant (3) over h with the torque q held */
static int plant_step(const balance_params *p, double h, double q, double *phi, double *dphi)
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

static void monitor(const balance_params *p, double t, double tau)
{
    balance_hopf_result h;
    const balance_status st = balance_hopf_point(p, 10.0, &h);
    if (st == BALANCE_OK) {
        printf("# margin t=%.3f P=%.6g D=%.6g tau=%.6f tau_c=%.9f margin=%.9f %s\n", t, p->P,
               p->D, tau, h.tau_c, h.tau_c - tau, h.tau_c > tau ? "stable" : "UNSTABLE");
    } else {
        printf("# margin t=%.3f P=%.6g D=%.6g tau=%.6f status=%d (%s)\n", t, p->P, p->D, tau,
               (int)st, balance_status_message(st));
    }
}

int main(int argc, char **argv)
{
    /* Table 1 and the paper's point M: k_t, mg, l, J_A, k_f, F, P, D, alpha */
    balance_params p = {471.0, 600.0, 1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0};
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

    if (!(tau > 0.0) || lag2 >= RING || !(duration > 0.0) || balance_check_parameters(&p)) {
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
        if (balance_foot_moment(&p, amplitude * cos(omega0 * t), &m) != BALANCE_OK) {
            return 1;
        }
        ring_push(&moment_hist, m);
    }
    printf("# 1 kHz control loop, tau=%.6f s (%ld ticks), duration=%.3f s\n", tau, lag1,
           duration);
    monitor(&p, 0.0, tau);
    printf("# t phi dphi Q\n");
    for (n = 0; n <= ticks; ++n) {
        const double t = (double)n * TICK;
        double m, q;
        if (switch_gains && n == ticks / 2) {
            p.P = p2;
            p.D = d2;
            monitor(&p, t, tau);
        }
        /* sample the sensors and store them */
        if (balance_foot_moment(&p, phi, &m) != BALANCE_OK) {
            return 1;
        }
        ring_push(&phi_hist, phi);
        ring_push(&dphi_hist, dphi);
        ring_push(&moment_hist, m);
        /* the delayed saturated control law (5) */
        if (balance_control_torque(&p, ring_read(&phi_hist, lag2), ring_read(&dphi_hist, lag2),
                                   ring_read(&moment_hist, lag1), &q) != BALANCE_OK) {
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
