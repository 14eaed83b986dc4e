/* Edge cases of the paper's generated C library (issue 14, items 6, 10, 22), run by
 * tests/test_c_edge_cases.py under -fsanitize=address,undefined,float-cast-overflow.
 *
 *   edge_driver huge              unstable_root_count, crossings, critical_delay and
 *                                 hopf_point at delays up to 1e308: a status, never UB
 *   edge_driver order N SEED      N random parameter sets (zeros, tiny, huge and plausible
 *                                 values): each crossings list must be in increasing tau;
 *                                 prints every breach with its inputs in %a (exact)
 *   edge_driver one k_t ... alpha tau_max   the order check on one input set (%a or decimal)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "paper.h"

#define CAP 4096

static unsigned long long rng_state = 88172645463325252ULL;

static double uniform(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}

static double pick(double lo, double hi)
{
    const double r = uniform();
    if (r < 0.08) {
        return 0.0;
    }
    if (r < 0.12) {
        return 1e-300 * (1.0 + uniform());
    }
    if (r < 0.16) {
        return 1e-6 * (1.0 + uniform());
    }
    if (r < 0.20) {
        return hi * 1e3 * (1.0 + uniform());
    }
    return lo + (hi - lo) * uniform();
}

static hb_crossing buffer[CAP];

/* 1 if the crossings of p up to tau_max are out of order (printed), else 0 */
static int check_order(const paper_params *p, double tau_max)
{
    int n = 0;
    int i;
    const hb_status st = paper_crossings(p, tau_max, buffer, CAP, &n);
    if (st != HB_OK) {
        return 0;
    }
    for (i = 1; i < n; ++i) {
        if (buffer[i].tau < buffer[i - 1].tau) {
            printf("out of order %d/%d: %a < %a; input %a %a %a %a %a %a %a %a %a %a\n", i, n,
                   buffer[i].tau, buffer[i - 1].tau, p->k_t, p->mg, p->l, p->J_A, p->k_f,
                   p->F, p->P, p->D, p->alpha, tau_max);
            return 1;
        }
    }
    return 0;
}

static int huge(void)
{
    const double taus[] = {1e3, 1e6, 2147483647.0, 4e9, 5e9, 1e10, 1e12, 1e18, 1e100, 1e308};
    const paper_params m = {471.0, 600.0, 1.0, 60.0, 500.0, 0.0083, 10.0, 3.0, 15.0};
    paper_params variants[4];
    int v;
    int k;
    int bad = 0;
    variants[0] = m;
    variants[1] = m;
    variants[1].F = 0.0;
    variants[2] = m;
    variants[2].k_t = 0.0;
    variants[3] = m;
    variants[3].P = 1e12;
    for (v = 0; v < 4; ++v) {
        for (k = 0; k < (int)(sizeof taus / sizeof taus[0]); ++k) {
            int count = -12345;
            int n = 0;
            hb_crossing c;
            paper_hopf_result h;
            const hb_status s1 = paper_unstable_root_count(&variants[v], taus[k], &count);
            const hb_status s2 = paper_crossings(&variants[v], taus[k], buffer, CAP, &n);
            const hb_status s3 = paper_critical_delay(&variants[v], taus[k], &c);
            const hb_status s4 = paper_hopf_point(&variants[v], taus[k], &h);
            printf("variant %d tau %g: count status %d count %d; crossings %d (%d); "
                   "critical %d; hopf %d\n", v, taus[k], (int)s1, count, (int)s2, n, (int)s3,
                   (int)s4);
            if (s1 == HB_OK && count < 0) {
                bad = 1;
            }
        }
    }
    return bad;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "huge") == 0) {
        return huge();
    }
    if (argc >= 4 && strcmp(argv[1], "order") == 0) {
        const long n = strtol(argv[2], NULL, 10);
        long i;
        long breaches = 0;
        rng_state ^= (unsigned long long)strtoull(argv[3], NULL, 10) * 2654435761ULL;
        for (i = 0; i < n; ++i) {
            paper_params p;
            p.k_t = pick(100.0, 1000.0);
            p.mg = 300.0 + 600.0 * uniform();
            p.l = 0.5 + uniform();
            p.J_A = 20.0 + 100.0 * uniform();
            p.k_f = pick(10.0, 5000.0);
            p.F = pick(1e-4, 0.05);
            p.P = pick(1.0, 40.0);
            p.D = pick(0.5, 15.0);
            p.alpha = 15.0;
            breaches += check_order(&p, 0.5 + 20.0 * uniform());
        }
        printf("order checked %ld breaches %ld\n", n, breaches);
        return breaches != 0;
    }
    if (argc == 12 && strcmp(argv[1], "one") == 0) {
        paper_params p;
        double v[10];
        int k;
        for (k = 0; k < 10; ++k) {
            v[k] = strtod(argv[k + 2], NULL);
        }
        p.k_t = v[0];
        p.mg = v[1];
        p.l = v[2];
        p.J_A = v[3];
        p.k_f = v[4];
        p.F = v[5];
        p.P = v[6];
        p.D = v[7];
        p.alpha = v[8];
        return check_order(&p, v[9]);
    }
    fprintf(stderr, "usage: edge_driver huge | order N SEED | one k_t mg l J_A k_f F P D alpha "
                    "tau_max\n");
    return 2;
}
