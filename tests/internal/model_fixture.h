/*
 * model_fixture.h - the model of the paper's bearing, built directly for
 * the internal tests that call its functions (test_model.c,
 * test_contact_line.c): the bearing with a radial clearance, so that its
 * term is not zero, the default options under one contact model but with
 * the orbital ball model (the one whose derivative test_model.c writes out by
 * hand; the spin model's has its own tests in test_spin.c), and room for a
 * state.
 */
#ifndef CAGEFREE_MODEL_FIXTURE_H
#define CAGEFREE_MODEL_FIXTURE_H

#include <stdlib.h>

#include "testutil.h"
#include "model/model.h"
#include "sim/options.h"

#define BALLS_MAX 16 /* room for the paper's bearing, 10 balls */
#define STATE_MAX                                                                    \
    (CFI_RING_STATES + (CFI_BALL_STATES + CFI_SPIN_STATES) * BALLS_MAX + CFI_TILT_STATES)

/* The radial clearance of the fixture's bearing, m. */
#define CLEARANCE 2e-6

/* Everything a model needs, and the bearing it was built from. */
typedef struct fixture {
    cf_bearing *b;
    double opt[CFI_SIM_OPTION_COUNT]; /* indexed by cf_sim_option */
    cfi_pair pairs[BALLS_MAX];
    int regions[BALLS_MAX];
    cfi_grip grips[BALLS_MAX];
    cfi_model m;
    double y[STATE_MAX];
} fixture;

/* (Re)build the model from the fixture's bearing and options. */
static inline void fixture_build(fixture *f)
{
    cfi_model_init(&f->m, f->b, (cfi_discrete){f->pairs, f->regions, f->grips});
    assert_int_equal(cfi_model_build(&f->m, f->opt), CF_OK);
    assert_in_range(f->m.n, 3, BALLS_MAX);
}

/* A cmocka setup's work: the fixture under one contact model. */
static inline int fixture_setup(void **state, cf_contact_model model)
{
    fixture *f = calloc(1, sizeof *f);
    if (!f)
        return -1;
    f->b = paper_bearing();
    assert_int_equal(cf_bearing_set(f->b, CF_PARAM_RADIAL_CLEARANCE, CLEARANCE), CF_OK);
    assert_int_equal(cf_sim_option_count(), CFI_SIM_OPTION_COUNT);
    for (int k = 0; k < CFI_SIM_OPTION_COUNT; k++)
        assert_int_equal(cf_sim_option_default((cf_sim_option)k, &f->opt[k]), CF_OK);
    f->opt[CF_SIM_CONTACT_MODEL] = model;
    f->opt[CF_SIM_BALL_MODEL] = CF_BALL_MODEL_ORBITAL;
    fixture_build(f);
    *state = f;
    return 0;
}

static inline int fixture_teardown(void **state)
{
    fixture *f = *state;
    cf_bearing_free(f->b);
    free(f);
    return 0;
}

#endif /* CAGEFREE_MODEL_FIXTURE_H */
