/*
 * test_outline_window.c - a run of the spin model at its default steps,
 * with the outline's mean over the ball's contact (CF_PARAM_OUTLINE_WINDOW)
 * and read at a point, against the converged run.
 *
 * Read at a point (window 0, eq 3.1 as the paper has it), the outline meets
 * its tips with a vertical tangent; with the window, the rolling radius's
 * slope has square-root kinks where the window's ends pass the tips. Up to
 * 1.2's first cut of the window, a ball's speed strayed there by some 5 %
 * of V_1 for tens of microseconds: the steps that passed a kink, or a
 * boundary psi_k whose region the right-hand side read from the ball's
 * angle inside the step, left the sticking contact a slip past the one it
 * may carry, and the settling took it for a slip. Now a ball's region
 * switches only at the located crossing (cfi_raceway_in), and a sticking
 * contact's slip away from a crossing is taken for the integrator's drift
 * and projected away (spin.c), so both readings follow the converged run.
 *
 * The check: every ball's speed every 10 us over the paper's first 18.5 ms
 * (three balls cross the recess), at the default steps (max_step 0: the
 * spin model's own, 0.1 ms) and at max_step 1 ms (the collision horizon
 * alone bounds the step), against a reference at rtol 1e-9 and max_step
 * 0.5 us, with the window and read at a point. The bound, 1e-3 of V_1
 * (1.7 mm/s), is the last digit of the recess speeds the docs quote
 * (0.949 V_1); measured: 2.1e-4 and 1.7e-4 with the window, 3.0e-4 and
 * 3.0e-4 at a point. The reference's own error, by the same comparison
 * against one at rtol 1e-10 and max_step 0.2 us, is below 1e-5 of V_1.
 */
#include <stdlib.h>

#include "testutil.h"

#define DURATION 0.0185 /* s */
#define EVERY 1e-5      /* s */
#define SAMPLES 1851    /* DURATION / EVERY + 1 */
#define BALLS 10        /* the paper's bearing */
#define WINDOW 2e-4     /* m */

/* Every ball's speed every EVERY over DURATION. */
static void ball_speeds(double window, double max_step, double rtol, double *v)
{
    cf_bearing *b = paper_bearing();
    assert_int_equal(cf_bearing_set(b, CF_PARAM_OUTLINE_WINDOW, window), CF_OK);
    cf_sim_def def = cf_sim_default_def();
    def.max_step = max_step;
    def.rtol = rtol;
    if (max_step > 0.0)
        def.step = fmin(def.step, max_step / 5.0);
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create_from(b, &def, &s), CF_OK);
    for (int k = 0; k < SAMPLES; k++) {
        assert_int_equal(cf_sim_advance(s, k * EVERY), CF_OK);
        for (int j = 0; j < BALLS; j++)
            assert_int_equal(cf_sim_ball(s, j, CF_BALL_SPEED, &v[k * BALLS + j]), CF_OK);
    }
    cf_sim_free(s);
    cf_bearing_free(b);
}

static double largest_gap(const double *a, const double *b)
{
    double worst = 0.0;
    for (int i = 0; i < SAMPLES * BALLS; i++)
        worst = fmax(worst, fabs(a[i] - b[i]));
    return worst;
}

static double rolling_speed(void)
{
    cf_bearing *b = paper_bearing();
    double v1 = 0.0, shaft = 0.0;
    assert_int_equal(cf_sim_option_default(CF_SIM_SHAFT_SPEED, &shaft), CF_OK);
    assert_int_equal(cf_geom_ball_speed(b, shaft, 0.0, &v1), CF_OK);
    cf_bearing_free(b);
    return v1;
}

static void test_speeds_follow_the_converged_run(void **state)
{
    (void)state;
    double *ref = malloc(3 * SAMPLES * BALLS * sizeof *ref), *run = ref + SAMPLES * BALLS;
    double *fine = run + SAMPLES * BALLS, v1 = rolling_speed();
    assert_non_null(ref);
    ball_speeds(WINDOW, 5e-7, 1e-9, ref);
    ball_speeds(WINDOW, 2e-7, 1e-10, fine);
    double own = largest_gap(ref, fine) / v1;
    ball_speeds(WINDOW, 0.0, 1e-6, run); /* the defaults: the model's own, 0.1 ms */
    double at_default = largest_gap(run, ref) / v1;
    ball_speeds(WINDOW, 1e-3, 1e-6, run);
    double at_1ms = largest_gap(run, ref) / v1;
    ball_speeds(0.0, 5e-7, 1e-9, ref);
    ball_speeds(0.0, 0.0, 1e-6, run);
    double pointwise = largest_gap(run, ref) / v1;
    ball_speeds(0.0, 1e-3, 1e-6, run);
    double pointwise_1ms = largest_gap(run, ref) / v1;
    print_message("largest speed error / V_1: reference %.2g; window %g m: %.2g at the "
                  "default max_step, %.2g at 1 ms; at a point: %.2g and %.2g\n",
                  own, WINDOW, at_default, at_1ms, pointwise, pointwise_1ms);
    assert_true(own < 1e-5);
    assert_true(at_default < 1e-3 && at_1ms < 1e-3);
    assert_true(pointwise < 1e-3 && pointwise_1ms < 1e-3);
    free(ref);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_speeds_follow_the_converged_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
