/*
 * common.c - the clock, the summaries of repeated measurements, child
 * processes, and the simulation set-up that every figure of the benchmark
 * uses.
 */
#define _DEFAULT_SOURCE /* clock_gettime, posix_spawn, wait4 */

#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>

#include "bench.h"

double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

bench_summary bench_summarise(const double *v, int n)
{
    double sorted[BENCH_MAX_REPEATS];
    if (n > BENCH_MAX_REPEATS)
        n = BENCH_MAX_REPEATS;
    memcpy(sorted, v, (size_t)n * sizeof *v);
    qsort(sorted, (size_t)n, sizeof *sorted, by_value);
    double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    return (bench_summary){median, sorted[0], sorted[n - 1]};
}

const char *bench_format(char buf[BENCH_FIELD], const char *fmt, bench_summary s)
{
    char m[BENCH_FIELD / 4], lo[BENCH_FIELD / 4], hi[BENCH_FIELD / 4];
    snprintf(m, sizeof m, fmt, s.median);
    snprintf(lo, sizeof lo, fmt, s.min);
    snprintf(hi, sizeof hi, fmt, s.max);
    snprintf(buf, BENCH_FIELD, "%s [%s-%s]", m, lo, hi);
    return buf;
}

int bench_check(int rc, const char *what)
{
    if (rc != CF_OK)
        fprintf(stderr, "bench: %s: %s\n", what, cf_strerror(rc));
    return rc;
}

/* The options a bench_run changes; the others keep the library's defaults. */
static int apply_run(cf_sim *s, const bench_run *r)
{
    int rc = cf_sim_set(s, CF_SIM_SHAFT_SPEED, (r->rpm > 0.0 ? r->rpm : 1800.0) * BENCH_RPM);
    if (rc == CF_OK)
        rc = cf_sim_set(s, CF_SIM_INTEGRATOR, r->integrator);
    if (rc == CF_OK && r->step > 0.0)
        rc = cf_sim_set(s, CF_SIM_STEP, r->step);
    if (rc == CF_OK && r->rtol > 0.0)
        rc = cf_sim_set(s, CF_SIM_RTOL, r->rtol);
    if (rc == CF_OK && r->rtol > 0.0)
        rc = cf_sim_set(s, CF_SIM_ATOL, 1e-4 * r->rtol);
    if (rc == CF_OK && r->events_off)
        rc = cf_sim_set(s, CF_SIM_LOCATE_EVENTS, 0.0);
    if (rc == CF_OK && r->orbital)
        rc = cf_sim_set(s, CF_SIM_BALL_MODEL, CF_BALL_MODEL_ORBITAL);
    return rc;
}

cf_sim *bench_sim(const cf_bearing *b, const bench_run *r)
{
    cf_bearing *paper = NULL;
    cf_sim *s = NULL;
    int rc = b ? CF_OK : cf_bearing_create(&paper);
    if (rc == CF_OK)
        rc = cf_sim_create(b ? b : paper, &s);
    if (rc == CF_OK)
        rc = apply_run(s, r);
    cf_bearing_free(paper);
    if (bench_check(rc, "setting up a simulation") != CF_OK) {
        cf_sim_free(s);
        return NULL;
    }
    return s;
}

double bench_stat(const cf_sim *s, cf_stat which)
{
    double v;
    return cf_sim_stat(s, which, &v) == CF_OK ? v : NAN;
}

int bench_ring_at(cf_sim *s, double t_end, double xyz[3], double *rhs, double *steps,
                  double *wall)
{
    if (!s)
        return CF_ENOMEM;
    double t0 = bench_now(), ring[9] = {0};
    int rc = cf_sim_advance(s, t_end);
    *wall = bench_now() - t0;
    if (rc == CF_OK)
        rc = cf_sim_ring(s, ring);
    for (int i = 0; i < 3; i++)
        xyz[i] = ring[i];
    *rhs = bench_stat(s, CF_STAT_RHS_EVALS);
    if (steps)
        *steps = bench_stat(s, CF_STAT_STEPS);
    cf_sim_free(s);
    return rc;
}

double bench_distance3(const double a[3], const double b[3])
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                (a[2] - b[2]) * (a[2] - b[2]));
}

extern char **environ;

int bench_spawn(char *const argv[], double *wall_s, double *rss_mib)
{
    posix_spawn_file_actions_t fa;
    pid_t pid;
    struct rusage ru;
    int status = 0;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    double t0 = bench_now();
    int rc = posix_spawn(&pid, argv[0], &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0 || wait4(pid, &status, 0, &ru) != pid)
        return 1;
    *wall_s = bench_now() - t0;
    *rss_mib = ru.ru_maxrss / 1024.0; /* Linux reports KiB */
    return !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

int bench_same_file(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    int same = fa && fb;
    while (same) {
        int ca = fgetc(fa), cb = fgetc(fb);
        same = ca == cb;
        if (ca == EOF)
            break;
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return same;
}
