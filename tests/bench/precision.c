/*
 * precision.c - work against accuracy: the ring's displacement at the end
 * of 50 ms of the paper's scenario, for RK4 at several steps and DOPRI5 at
 * several tolerances, against a DOPRI5 reference at rtol 1e-12; and, at
 * equal accuracy, how much more work RK4 needs. The orbital ball model, as
 * the integrators' tests use: the spin model's stick-slip switches stop its
 * convergence near 1e-5 of the displacement (docs/model.md).
 *
 * Work is counted in right-hand-side evaluations (exact, the runs being
 * deterministic) and in wall time (median of the repeats). Events are
 * located in every run (the default), so both methods meet the same
 * discontinuities.
 */
#include <math.h>
#include <stdio.h>

#include "bench.h"

#define SPAN_S 0.05    /* simulated, from the start: ~6 recess passages */
#define REF_RTOL 1e-12 /* the reference; 1e-11 estimates its own error */

/* In order of increasing work; RK4_DEFAULT and DOPRI5_DEFAULT index the
 * library's defaults. */
static const double rk4_steps[] = {16e-6, 8e-6, 4e-6, 2e-6, 1e-6, 0.5e-6, 0.25e-6};
static const double dopri5_rtols[] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
#define RK4_DEFAULT 4
#define DOPRI5_DEFAULT 2
#define RK4_POINTS (sizeof rk4_steps / sizeof rk4_steps[0])
#define DOPRI5_POINTS (sizeof dopri5_rtols / sizeof dopri5_rtols[0])

typedef struct point {
    double error;         /* m, |ring displacement - reference| at SPAN_S; NaN: failed */
    double rhs;           /* evaluations */
    bench_summary wall;   /* s */
} point;

/* Ring displacement at SPAN_S and the evaluations spent; CF_OK or why not. */
static int run_once(const bench_run *r, double xyz[3], double *rhs, double *wall)
{
    return bench_ring_at(bench_sim(NULL, r), SPAN_S, xyz, rhs, NULL, wall);
}

/* A run that fails (RK4 past its stability limit) has a NaN error. */
static point measure(const bench_run *r, const double ref[3], int repeats)
{
    point p = {NAN, 0.0, {NAN, NAN, NAN}};
    double xyz[3], v[BENCH_MAX_REPEATS];
    for (int k = 0; k < repeats; k++)
        if (run_once(r, xyz, &p.rhs, &v[k]) != CF_OK)
            return p;
    p.error = bench_distance3(xyz, ref);
    p.wall = bench_summarise(v, repeats);
    return p;
}

/* The cheapest of a method's points at least as accurate as error e (the
 * points are in order of increasing work); -1 if none is. Comparing with a
 * measured point, not an interpolation, keeps the ratio honest where the
 * error does not fall smoothly with the work. */
static int cheapest_within(const point *p, size_t count, double e)
{
    for (size_t i = 0; i < count; i++)
        if (p[i].error <= e)
            return (int)i;
    return -1;
}

static void print_point(const char *method, double setting, const point *p)
{
    char f[BENCH_FIELD];
    if (isnan(p->error)) {
        printf("%-7s %-10.2g %s\n", method, setting, "failed (unstable)");
        return;
    }
    printf("%-7s %-10.2g %12.3e %12.0f  %s\n", method, setting, p->error, p->rhs,
           bench_format(f, "%.4f", p->wall));
}

static int reference(double ref[3], double *ref_error)
{
    bench_run r = {.orbital = 1};
    double check[3], rhs, wall;
    r.integrator = CF_INTEGRATOR_DOPRI5;
    r.rtol = REF_RTOL;
    int rc = run_once(&r, ref, &rhs, &wall);
    r.rtol = 10.0 * REF_RTOL;
    if (rc == CF_OK)
        rc = run_once(&r, check, &rhs, &wall);
    *ref_error = bench_distance3(ref, check);
    return bench_check(rc, "reference of the precision figure");
}

/* For each point of method `a`, the cheapest point of `b` at least as
 * accurate, and RK4's work over DOPRI5's between the two (so > 1: DOPRI5
 * does less). Returns the ratio of RHS evaluations at point `at` of `a`. */
static double print_ratios(const char *name, const point *a, size_t na, const double *setting,
                           const point *b, size_t nb, int a_is_rk4, size_t at)
{
    double at_ratio = NAN;
    printf("%-7s %-10s %12s  %-13s %16s %12s\n", name, "step/rtol", "error m",
           a_is_rk4 ? "dopri5 rtol" : "rk4 step", "RK4/DOPRI5 RHS", "wall");
    for (size_t i = 0; i < na; i++) {
        int j = isnan(a[i].error) ? -1 : cheapest_within(b, nb, a[i].error);
        if (j < 0) {
            printf("%-7s %-10.2g %12.3e  %s\n", name, setting[i], a[i].error,
                   "(none as accurate)");
            continue;
        }
        const point *rk = a_is_rk4 ? &a[i] : &b[j], *dp = a_is_rk4 ? &b[j] : &a[i];
        double r = rk->rhs / dp->rhs;
        printf("%-7s %-10.2g %12.3e  %-13.2g %16.1f %12.1f\n", name, setting[i], a[i].error,
               a_is_rk4 ? dopri5_rtols[j] : rk4_steps[j], r,
               rk->wall.median / dp->wall.median);
        if (i == at)
            at_ratio = r;
    }
    return at_ratio;
}

int bench_precision(const bench_opts *o)
{
    double ref[3], ref_error;
    point rk4[RK4_POINTS], dp[DOPRI5_POINTS];
    printf("\n== PRECISION: ring displacement at t = %.2f s of the paper's scenario "
           "(1800 r/min) against DOPRI5 at rtol %.0e, events located\n", SPAN_S, REF_RTOL);
    if (reference(ref, &ref_error) != CF_OK)
        return 1;
    printf("reference: |x| = %.4e m; its own error, against rtol %.0e: %.1e m\n",
           sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]), 10.0 * REF_RTOL,
           ref_error);
    printf("%-7s %-10s %12s %12s  %s\n", "method", "step/rtol", "error m", "RHS evals",
           "wall s, median [min-max]");
    for (size_t i = 0; i < RK4_POINTS; i++) {
        bench_run r = {.orbital = 1};
        r.integrator = CF_INTEGRATOR_RK4;
        r.step = rk4_steps[i];
        rk4[i] = measure(&r, ref, o->repeats);
        print_point("rk4", rk4_steps[i], &rk4[i]);
    }
    for (size_t i = 0; i < DOPRI5_POINTS; i++) {
        bench_run r = {.orbital = 1};
        r.integrator = CF_INTEGRATOR_DOPRI5;
        r.rtol = dopri5_rtols[i];
        dp[i] = measure(&r, ref, o->repeats);
        print_point("dopri5", dopri5_rtols[i], &dp[i]);
    }
    printf("equal accuracy: for each point, the cheapest point of the other method "
           "whose error is no larger\n");
    double at_rk4 = print_ratios("rk4", rk4, RK4_POINTS, rk4_steps, dp, DOPRI5_POINTS, 1,
                                 RK4_DEFAULT);
    double at_dp = print_ratios("dopri5", dp, DOPRI5_POINTS, dopri5_rtols, rk4, RK4_POINTS, 0,
                                DOPRI5_DEFAULT);
    printf("goal: DOPRI5 5 or more times less work than RK4 at equal accuracy (RHS evals): "
           "%.1f at RK4's default 1 us step (%s), %.1f at DOPRI5's default rtol 1e-6 (%s)\n",
           at_rk4, at_rk4 >= 5.0 ? "met" : "NOT met", at_dp, at_dp >= 5.0 ? "met" : "NOT met");
    return 0;
}
