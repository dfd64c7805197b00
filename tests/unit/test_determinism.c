/*
 * test_determinism.c - a pinned hash of the paper scenario's samples.
 *
 * The simulation is deterministic: the same inputs give bitwise the same
 * samples (test_stepper.c checks it within one run). This test pins the
 * FNV-1a hash of the samples of 20 ms of the paper's scenario (defaults,
 * 20 kHz), under the paper's fixed contact angle and under the default
 * groove-centre model, and under the spin ball model (with the groove-centre
 * model), each with the outline read at a point and max_step 20 us, and at
 * the defaults (the spin model, the outline's mean over the edge contact and
 * the model's own max_step), so that any change to the numbers is noticed
 * across runs, machines and commits. It is a regression guard, not a correctness check:
 * a change of model or numerics that is meant changes the hash, and then the
 * pin below is updated in the same commit, saying why.
 *
 * The pin holds for x86-64 with SSE2 double arithmetic and glibc's libm,
 * compiled by gcc 12 or clang 14 at -O0 to -O3 in ISO C mode (-std=c11, which
 * keeps both compilers from contracting a*b+c into fused multiply-adds), and
 * no -ffast-math or -march that enables FMA. Elsewhere the test still checks
 * that two runs agree, and prints the hash it found.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define N_SAMPLES 401
/*
 * The pins' history: 1.1 read the samples from the dense output of the
 * whole run's steps (1.0's fixed-angle pin, 0x6f824592bd6927a8, had the last
 * step cut at 20 ms); 1.2 added the groove-centre contact model, the spin
 * ball model, the outline's mean over the edge contact and the spin model's
 * own largest step, each pinned as it came (the first three with the outline
 * read at a point and max_step 20 us, the last at the defaults), each
 * keeping the earlier pins. Then a ball's region became the model's discrete
 * state, switched only at the located crossing of a boundary (the right-hand
 * side had read it from the ball's angle, so a step that reached a boundary
 * saw the switch in its last stages), and a sticking contact's drift was
 * projected away rather than taken for a slip: every model's numbers moved
 * within its integration error (the fixed-angle model's rms a_x at the
 * defaults from 0.26 % to 0.09 % off the converged run), and every pin was
 * made anew; the spin model's solve then multiplied by 1/m and 1/I where it
 * had divided, and the rolling radius's slope under a window became the
 * mean's exact rate, which moved the last two pins again (by rounding, and
 * by the central difference's 1e-9); then a step cut at an event ended on
 * its dense output, the state the root was located on, instead of being
 * integrated again up to the root, which moved every pin.
 */
#define PINNED_FIXED_ANGLE UINT64_C(0x5c353ebd5a25f770)
#define PINNED_GROOVE UINT64_C(0x987fce049e992ef4)
#define PINNED_SPIN UINT64_C(0x352e9201c7e6ddf8)
#define PINNED_DEFAULT UINT64_C(0x679c97101b38b1c2)

#if defined(__x86_64__) && defined(__SSE2_MATH__) && !defined(__FMA__) && \
    !defined(__FAST_MATH__) && defined(__GLIBC__)
#define PIN_APPLIES 1
#else
#define PIN_APPLIES 0
#endif

static uint64_t fnv1a(const void *data, size_t n)
{
    const unsigned char *p = data;
    uint64_t h = UINT64_C(0xcbf29ce484222325);
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= UINT64_C(0x100000001b3);
    }
    return h;
}

/* The outline window and the largest step of the pins before 1.2's
 * defaults. */
#define POINT_WINDOW 0.0
#define OLD_MAX_STEP 2e-5

static uint64_t paper_scenario_hash(cf_contact_model model, cf_ball_model balls, double window,
                                    double max_step)
{
    cf_bearing *b = paper_bearing();
    cf_sim *s = NULL;
    double *buf = malloc(N_SAMPLES * CF_SAMPLE_FIELDS * sizeof *buf);
    size_t written = 0;
    assert_non_null(buf);
    assert_int_equal(cf_bearing_set(b, CF_PARAM_OUTLINE_WINDOW, window), CF_OK);
    assert_int_equal(cf_sim_create(b, &s), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_CONTACT_MODEL, model), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_BALL_MODEL, balls), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_MAX_STEP, max_step), CF_OK);
    assert_int_equal(cf_sim_record(s, 0.02, 20000.0, buf, N_SAMPLES, &written), CF_OK);
    assert_int_equal(written, N_SAMPLES);
    uint64_t h = fnv1a(buf, written * CF_SAMPLE_FIELDS * sizeof *buf);
    free(buf);
    cf_sim_free(s);
    cf_bearing_free(b);
    return h;
}

static void check_pin(cf_contact_model model, cf_ball_model balls, double window,
                      double max_step, uint64_t pin)
{
    uint64_t h = paper_scenario_hash(model, balls, window, max_step);
    assert_true(h == paper_scenario_hash(model, balls, window, max_step));
    print_message("paper scenario, contact model %d, ball model %d, outline window %g m, "
                  "max_step %g s, 20 ms at 20 kHz: FNV-1a 0x%016llx\n",
                  (int)model, (int)balls, window, max_step, (unsigned long long)h);
    if (PIN_APPLIES)
        assert_true(h == pin);
}

static void test_pinned_hash_fixed_angle(void **state)
{
    (void)state;
    check_pin(CF_CONTACT_FIXED_ANGLE, CF_BALL_MODEL_ORBITAL, POINT_WINDOW, OLD_MAX_STEP,
              PINNED_FIXED_ANGLE);
}

static void test_pinned_hash_groove(void **state)
{
    (void)state;
    check_pin(CF_CONTACT_GROOVE, CF_BALL_MODEL_ORBITAL, POINT_WINDOW, OLD_MAX_STEP, PINNED_GROOVE);
}

static void test_pinned_hash_spin(void **state)
{
    (void)state;
    check_pin(CF_CONTACT_GROOVE, CF_BALL_MODEL_SPIN, POINT_WINDOW, OLD_MAX_STEP, PINNED_SPIN);
}

static void test_pinned_hash_default(void **state)
{
    (void)state;
    double window = 0.0, max_step = 0.0;
    assert_int_equal(cf_param_default(CF_PARAM_OUTLINE_WINDOW, &window), CF_OK);
    assert_int_equal(cf_sim_option_default(CF_SIM_MAX_STEP, &max_step), CF_OK);
    check_pin(CF_CONTACT_GROOVE, CF_BALL_MODEL_SPIN, window, max_step, PINNED_DEFAULT);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_pinned_hash_fixed_angle),
        cmocka_unit_test(test_pinned_hash_groove),
        cmocka_unit_test(test_pinned_hash_spin),
        cmocka_unit_test(test_pinned_hash_default),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
