/*
 * test_dispersion.c - the dispersion measures of cf_sim_stat (the first
 * collision, the collision rate, the spread of the gaps) and the spin of
 * cf_sim_ball, each against what simulation.h defines it as, computed here
 * from the run's own events, samples and the public geometry.
 * From a bunched start the first collision comes at once: the balls start
 * touching, and those behind roll faster than those on the recess.
 *
 * That they do not depend on how a run is split is test_splitting.c's.
 */
#include <stdlib.h>

#include "testutil.h"

#define PI 3.14159265358979323846
#define FS 1e6        /* Hz: one sample per RK4 step of 1 us */
#define DURATION 5e-3 /* s: the bunched start's first collisions, some 20 */
#define SPREAD_DURATION 0.02 /* s: a few ball passes over the recess */
#define MAX_BALLS 16   /* room for the paper's bearing and its Fig. 12 reading */

static double stat(const cf_sim *s, cf_stat which)
{
    double v;
    assert_int_equal(cf_sim_stat(s, which, &v), CF_OK);
    return v;
}

static double ball(const cf_sim *s, int j, cf_ball_quantity q)
{
    double v;
    assert_int_equal(cf_sim_ball(s, j, q, &v), CF_OK);
    return v;
}

static cf_sim *sim_of(const cf_bearing *b, cf_sim_def *def)
{
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create_from(b, def, &s), CF_OK);
    return s;
}

/* The population standard deviation of the n gaps as the getter gives them. */
static double gap_deviation(const cf_sim *s, int n)
{
    double g[MAX_BALLS], mean = 0.0, sq = 0.0;
    for (int j = 0; j < n; j++)
        mean += g[j] = ball(s, j, CF_BALL_GAP);
    mean /= n;
    for (int j = 0; j < n; j++)
        sq += (g[j] - mean) * (g[j] - mean);
    return sqrt(sq / n);
}

static int first_start(const cf_event *e, void *user)
{
    double *t = user;
    if (e->type == CF_EVENT_COLLISION_START && *t < 0.0)
        *t = e->time;
    return 0;
}

/* The first collision is the first collision_start event, the rate the
 * count over the time; an even start of the paper's ten balls has none in
 * 0.05 s (docs/model.md), and before any advance there is none either. */
static void test_first_collision_and_rate(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def def = cf_sim_default_def();
    def.ball_start = CF_START_BUNCHED;
    cf_sim *s = sim_of(b, &def);
    double seen = -1.0;
    assert_int_equal(cf_sim_set_event_callback(s, first_start, &seen), CF_OK);
    assert_true(stat(s, CF_STAT_FIRST_COLLISION) == -1.0);
    assert_true(stat(s, CF_STAT_COLLISION_RATE) == 0.0);
    assert_int_equal(cf_sim_advance(s, DURATION), CF_OK);
    double collisions = stat(s, CF_STAT_COLLISIONS);
    print_message("bunched: first collision at %.6g s, %.0f in %.3g s\n", seen, collisions,
                  DURATION);
    assert_true(seen > 0.0 && collisions >= 2);
    assert_true(stat(s, CF_STAT_FIRST_COLLISION) == seen);
    assert_true(stat(s, CF_STAT_COLLISION_RATE) == collisions / DURATION);
    cf_sim_free(s);

    def = cf_sim_default_def();
    s = sim_of(b, &def);
    assert_int_equal(cf_sim_advance(s, 0.05), CF_OK);
    assert_true(stat(s, CF_STAT_COLLISIONS) == 0.0);
    assert_true(stat(s, CF_STAT_FIRST_COLLISION) == -1.0);
    assert_true(stat(s, CF_STAT_COLLISION_RATE) == 0.0);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/*
 * The spread is the trapezoidal time average of the gaps' deviation over
 * the step ends. With RK4 at a fixed step of 1 / FS and no located events
 * (which would cut steps), the step ends are the sample times, so the same
 * average over the samples, one per call, must agree; they differ only by
 * the roundings of the step ends' times against k / FS (ulps of t) and of
 * the sums, hence 1e-9 relative. Fourteen balls, the Fig. 12 reading, start
 * evenly spaced (no spread) and the recess spreads their gaps by tenths of
 * a millimetre within milliseconds (docs/model.md).
 */
static void test_gap_spread(void **state)
{
    (void)state;
    cf_bearing_def bd = cf_bearing_default_def();
    bd.ball_count = 14;
    cf_bearing *b = bearing_from(&bd);
    cf_sim_def def = cf_sim_default_def();
    def.integrator = CF_INTEGRATOR_RK4;
    def.step = 1.0 / FS;
    def.locate_events = 0;
    cf_sim *s = sim_of(b, &def);
    double sample[CF_SAMPLE_FIELDS], area = 0.0, last = gap_deviation(s, 14);
    assert_true(stat(s, CF_STAT_GAP_SPREAD) == last); /* before any step */
    size_t written = 0, k;
    for (k = 0; k <= (size_t)(SPREAD_DURATION * FS + 0.5); k++) {
        int rc = cf_sim_record(s, SPREAD_DURATION, FS, sample, 1, &written);
        assert_true(written == 1 && (rc == CF_OK || rc == CF_EBUFSIZE));
        double sigma = gap_deviation(s, 14);
        if (k > 0)
            area += 0.5 * (last + sigma) / FS;
        last = sigma;
    }
    double want = area / SPREAD_DURATION, got = stat(s, CF_STAT_GAP_SPREAD);
    print_message("gap spread: %.9g m from the steps, %.9g m from %zu samples; %.3g m at "
                  "the end\n", got, want, k, last);
    /* the last step ends past the run, which the average stops short of */
    assert_true(stat(s, CF_STAT_STEPS) == (double)k);
    assert_rel(got, want, 1e-9);
    assert_true(want > 1e-6);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* The spread of the fourteen balls' run over SPREAD_DURATION, advanced in
 * `calls` equal calls, after each of which an option is set to its own
 * value: a restart from the caller's time, inside the last step. The
 * orbital ball model: its trajectory moves with the steps it takes only at
 * the integrator's tolerance, while the spin model's stick-slip switches
 * amplify a restart's other steps (0.08 % here), which would hide the
 * bookkeeping this checks. */
static double spread_with_restarts(const cf_bearing *b, int calls)
{
    cf_sim_def def = cf_sim_default_def();
    def.ball_model = CF_BALL_MODEL_ORBITAL;
    cf_sim *s = sim_of(b, &def);
    for (int k = 1; k <= calls; k++) {
        assert_int_equal(cf_sim_advance(s, k * SPREAD_DURATION / calls), CF_OK);
        assert_int_equal(cf_sim_set(s, CF_SIM_DAMPING, def.damping), CF_OK);
    }
    double spread = stat(s, CF_STAT_GAP_SPREAD);
    cf_sim_free(s);
    return spread;
}

/*
 * A restart abandons the rest of the last step, and the average goes on
 * from the caller's time, over the whole run. The restarted run takes other
 * steps, so it differs from the unbroken one at the integrator's tolerance
 * (rtol 1e-6; 8e-6 of the average here): 1e-4. An average that started
 * again at a restart, or left out what a restart abandons without taking
 * up the part before it, would be off by far more.
 */
static void test_gap_spread_restarts(void **state)
{
    (void)state;
    cf_bearing_def bd = cf_bearing_default_def();
    bd.ball_count = 14;
    cf_bearing *b = bearing_from(&bd);
    double plain = spread_with_restarts(b, 1), restarted = spread_with_restarts(b, 2000);
    print_message("gap spread %.17g m unbroken, %.17g m with 2000 restarts\n", plain,
                  restarted);
    assert_rel(restarted, plain, 1e-4);
    cf_bearing_free(b);
}

/* Evenly spaced balls have no spread before they move. */
static void test_gap_spread_even(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def def = cf_sim_default_def();
    cf_sim *s = sim_of(b, &def);
    /* the gaps of 2 pi / N apart differ by the roundings of the angles */
    assert_abs(stat(s, CF_STAT_GAP_SPREAD), 0.0, 1e-15);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* The orbital model's spin, which is not a state: the orbital speed over
 * the rolling radius that the public geometry gives at the ball's angle, R
 * on the groove, Delta r' on the recess. The balls are placed so that some stand on the recess edges;
 * 1e-12: the getter reads the radius at the unwrapped angle, the geometry
 * at the wrapped one, which differ by ulps of 2 pi. */
static void test_spin(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    int n = (int)bearing_value(b, CF_PARAM_BALL_COUNT);
    double R = 0.5 * bearing_value(b, CF_PARAM_BALL_DIAMETER);
    cf_sim_def def = cf_sim_default_def();
    def.ball_model = CF_BALL_MODEL_ORBITAL;
    def.first_ball_angle = 3.0 * PI / 2.0 - 0.05; /* ball 0 on the recess */
    cf_sim *s = sim_of(b, &def);
    assert_int_equal(cf_sim_advance(s, 0.002), CF_OK);
    int on_recess = 0;
    for (int j = 0; j < n; j++) {
        double rho, spin = ball(s, j, CF_BALL_SPIN);
        assert_int_equal(cf_geom_rolling_radius(b, ball(s, j, CF_BALL_ANGLE), &rho), CF_OK);
        assert_rel(spin, ball(s, j, CF_BALL_SPEED) / rho, 1e-12);
        on_recess += rho < R;
    }
    print_message("%d of %d balls on the recess edges\n", on_recess, n);
    assert_true(on_recess >= 1 && on_recess < n);
    cf_sim_free(s);
    cf_bearing_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_collision_and_rate),
        cmocka_unit_test(test_gap_spread),
        cmocka_unit_test(test_gap_spread_restarts),
        cmocka_unit_test(test_gap_spread_even),
        cmocka_unit_test(test_spin),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
