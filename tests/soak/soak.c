/*
 * soak.c - `make soak`: a long run with collisions on, checked as it goes.
 *
 * Fourteen balls at w_d = 0.62 mm (the damage width inside the band where
 * the fourteen-ball bearing's balls collide, docs/model.md) at 1800 r/min,
 * simulated for SOAK_SECONDS (default 180 s) in records of one second at
 * 20 kHz into one reused buffer, as a long-running caller would. After every
 * second it checks that
 *   - the resident memory has not grown since the end of the first second
 *     (the library allocates nothing after its first advance; the slack is
 *     for code pages first touched later, RSS_SLACK_PAGES says why);
 *   - the counters are consistent: the time is the record's end exactly;
 *     steps, rejections and right-hand sides never decrease; every attempt
 *     costs DOPRI5's 6 new stages, and at most a 7th where the first-same-
 *     as-last stage is dropped (a step cut at an event ends on its dense
 *     output, at no cost); the
 *     collisions begun equal the callback's starts, at most N pairs touch at
 *     once, and the balls in the recess at the start plus the entries less
 *     the exits stay between 0 and N;
 *   - every sample is finite (the library promises it; checked anyway);
 * and prints one line per ten seconds and a summary. Exit status 1 on the
 * first failed check.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "cagefree/cagefree.h"

#define FS 20000.0
#define CHUNK_S 1.0
#define CHUNK_SAMPLES 20001 /* CHUNK_S * FS + 1: room for both ends */
/* Resident memory may still grow after the first second by the library's
 * and libm's code pages that a rarer path (a collision's end, a restart)
 * first touches later: the whole library's text is some 100 KiB. 64 pages
 * (256 KiB at 4 KiB) allow that, while a leak of a byte per step would pass
 * them within the first minute (some 50,000 steps per simulated second). */
#define RSS_SLACK_PAGES 64

typedef struct tally {
    long starts, ends, enters, leaves;
    long in_recess; /* balls in the recess at the start */
} tally;

static int on_event(const cf_event *e, void *user)
{
    tally *t = user;
    t->starts += e->type == CF_EVENT_COLLISION_START;
    t->ends += e->type == CF_EVENT_COLLISION_END;
    t->enters += e->type == CF_EVENT_RECESS_ENTER;
    t->leaves += e->type == CF_EVENT_RECESS_LEAVE;
    return 0;
}

static long resident_pages(void)
{
    long size = 0, resident = -1;
    FILE *f = fopen("/proc/self/statm", "r");
    if (f) {
        if (fscanf(f, "%ld %ld", &size, &resident) != 2)
            resident = -1;
        fclose(f);
    }
    return resident;
}

typedef struct counters {
    double time, steps, rejected, rhs, events, collisions;
} counters;

static counters read_counters(const cf_sim *s)
{
    counters c;
    cf_sim_stat(s, CF_STAT_TIME, &c.time);
    cf_sim_stat(s, CF_STAT_STEPS, &c.steps);
    cf_sim_stat(s, CF_STAT_REJECTED, &c.rejected);
    cf_sim_stat(s, CF_STAT_RHS_EVALS, &c.rhs);
    cf_sim_stat(s, CF_STAT_EVENTS, &c.events);
    cf_sim_stat(s, CF_STAT_COLLISIONS, &c.collisions);
    return c;
}

static int fail(double t, const char *what)
{
    fprintf(stderr, "soak: FAIL at t = %g s: %s\n", t, what);
    return 1;
}

static int check(const counters *c, const counters *before, const tally *t, int balls,
                 double t_end)
{
    double attempts = c->steps + c->rejected;
    if (c->time != t_end)
        return fail(t_end, "the time is not the record's end");
    if (c->steps < before->steps || c->rejected < before->rejected || c->rhs < before->rhs)
        return fail(t_end, "a counter went down");
    if (c->rhs < 6.0 * attempts || c->rhs > 7.0 * attempts + 1.0)
        return fail(t_end, "right-hand sides out of 6..7 per attempt");
    if (c->collisions != (double)t->starts)
        return fail(t_end, "collisions differ from the callback's starts");
    if (t->starts - t->ends < 0 || t->starts - t->ends > balls)
        return fail(t_end, "more pairs touching than balls");
    long in_recess = t->in_recess + t->enters - t->leaves;
    if (in_recess < 0 || in_recess > balls)
        return fail(t_end, "more balls in the recess than balls");
    return 0;
}

static int all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* The balls in the recess once the run has started (an advance to 0 sets
 * up the start without a step). */
static int count_in_recess(cf_sim *s, int balls, long *count)
{
    int rc = cf_sim_advance(s, 0.0);
    *count = 0;
    for (int j = 0; rc == CF_OK && j < balls; j++) {
        double region;
        rc = cf_sim_ball(s, j, CF_BALL_REGION, &region);
        *count += region != CF_REGION_CONVENTIONAL;
    }
    return rc;
}

static int soak(cf_sim *s, int balls, double seconds, double *buf, tally *t)
{
    long page_kib = sysconf(_SC_PAGESIZE) / 1024, rss0 = -1, rss = -1;
    counters before = read_counters(s), c = before;
    for (double t_end = CHUNK_S; t_end <= seconds; t_end += CHUNK_S) {
        size_t written = 0;
        int rc = cf_sim_record(s, t_end, FS, buf, CHUNK_SAMPLES, &written);
        if (rc != CF_OK)
            return fail(t_end, cf_strerror(rc));
        if (!all_finite(buf, written * CF_SAMPLE_FIELDS))
            return fail(t_end, "a sample is not finite");
        c = read_counters(s);
        if (check(&c, &before, t, balls, t_end))
            return 1;
        rss = resident_pages();
        if (rss0 < 0)
            rss0 = rss;
        else if (rss > rss0 + RSS_SLACK_PAGES)
            return fail(t_end, "resident memory grew");
        if (fmod(t_end, 10.0) == 0.0)
            printf("t = %5.0f s  rss %6ld KiB  steps %9.0f  rhs %10.0f  collisions %6.0f\n",
                   t_end, rss * page_kib, c.steps, c.rhs, c.collisions);
        before = c;
    }
    printf("soak: %.0f s simulated, N = %d, w_d = 0.62 mm: %.0f collisions, %ld recess "
           "entries, %.0f steps, %.2f right-hand sides per attempt, resident memory %ld KiB "
           "after 1 s and %ld KiB at the end: all checks passed\n",
           c.time, balls, c.collisions, t->enters, c.steps, c.rhs / (c.steps + c.rejected),
           rss0 * page_kib, rss * page_kib);
    return 0;
}

int main(int argc, char **argv)
{
    double seconds = argc > 1 ? atof(argv[1]) : 180.0;
    cf_bearing_def bd = cf_bearing_default_def();
    bd.ball_count = 14;
    bd.damage_width = 0.62e-3;
    cf_bearing *b = NULL;
    cf_sim *s = NULL;
    double *buf = malloc(CHUNK_SAMPLES * CF_SAMPLE_FIELDS * sizeof *buf);
    tally t = {0, 0, 0, 0, 0};
    int rc = buf ? cf_bearing_create_from(&bd, &b) : CF_ENOMEM;
    if (rc == CF_OK)
        rc = cf_sim_create(b, &s);
    if (rc == CF_OK)
        rc = cf_sim_set_event_callback(s, on_event, &t);
    if (rc == CF_OK)
        rc = count_in_recess(s, 14, &t.in_recess);
    int status = rc != CF_OK ? fail(0.0, cf_strerror(rc)) : soak(s, 14, seconds, buf, &t);
    cf_sim_free(s);
    cf_bearing_free(b);
    free(buf);
    return status;
}
