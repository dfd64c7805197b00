/*
 * test_jacobian.c - the bearing's structured Jacobian (lib/sim/jacobian.h)
 * against a plain dense central-difference Jacobian of the whole
 * right-hand side, on states of real runs of each ball model.
 */
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "sim/jacobian.h"
#include "sim/simulation_internal.h"

/* A run of the paper's bearing under a ball model, advanced to t; with
 * `measured`, on a housing of 5 kg on its pedestal and with a sensor mode at
 * 25 kHz and a 4-pole anti-aliasing filter, whose states join the ring's in
 * the border. */
static cf_sim *run_to(cf_bearing *b, cf_ball_model model, int measured, double t)
{
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create(b, &s), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_BALL_MODEL, model), CF_OK);
    if (measured) {
        assert_int_equal(cf_sim_set(s, CF_SIM_HOUSING_MASS, 5.0), CF_OK);
        assert_int_equal(cf_sim_set(s, CF_SIM_SENSOR_FREQUENCY, 25e3), CF_OK);
        assert_int_equal(cf_sim_set(s, CF_SIM_ANTIALIAS_ORDER, 4), CF_OK);
        assert_int_equal(cf_sim_set(s, CF_SIM_ANTIALIAS_CUTOFF, 8e3), CF_OK);
    }
    assert_int_equal(cf_sim_advance(s, t), CF_OK);
    return s;
}

/* The structured J as a dense n x n matrix in y's order. */
static void structured(const cfi_model *m, const double *y, double *dense)
{
    size_t n = m->state.size, index[CFI_STATE_MAX];
    cfi_arrow_shape shape;
    cfi_arrow a;
    double f[CFI_STATE_MAX];
    cfi_sim_jacobian_shape(m, index, &shape);
    assert_int_equal(cfi_arrow_init(&a, n, &shape), CF_OK);
    cfi_model_rhs(0.0, y, f, (void *)m);
    assert_int_equal(cfi_sim_jacobian(0.0, y, f, &a.jac, (void *)m), 0);
    /* ring columns, ring rows and balls' rows wrt the ring */
    const cfi_jacobian *J = &a.jac;
    size_t nb = J->nb, bs = J->bs;
    memset(dense, 0, n * n * sizeof *dense);
    for (size_t r = 0; r < nb; r++)
        for (size_t c = 0; c < nb; c++)
            dense[index[r] * n + index[c]] = J->border[r * nb + c];
    for (size_t k = 0; k < J->nk; k++) {
        const size_t *blk = index + nb + k * bs;
        for (size_t i = 0; i < bs; i++) {
            for (size_t r = 0; r < nb; r++) {
                dense[index[r] * n + blk[i]] = J->up[(k * nb + r) * bs + i];
                dense[blk[i] * n + index[r]] = J->down[(k * bs + i) * nb + r];
            }
            for (size_t c = 0; c < bs; c++)
                dense[blk[i] * n + blk[c]] = J->diag[(k * bs + i) * bs + c];
        }
    }
    cfi_arrow_free(&a);
}

/* Central differences of the whole right-hand side, column by column, at
 * the step cbrt(DBL_EPSILON) ~ 6e-6 of each component's size (|y|, at
 * least 1e4 times its tolerance: a micrometre of the ring's displacement),
 * the step that balances their O(h^2) truncation and their rounding. */
static void dense_fd(const cfi_model *m, const double *y, const double *atol, double *dense)
{
    size_t n = m->state.size;
    double yp[CFI_STATE_MAX], fp[CFI_STATE_MAX], fm[CFI_STATE_MAX];
    memcpy(yp, y, n * sizeof *yp);
    for (size_t c = 0; c < n; c++) {
        double h = 6e-6 * fmax(fabs(y[c]), 1e4 * atol[c]);
        yp[c] = y[c] + h;
        cfi_model_rhs(0.0, yp, fp, (void *)m);
        yp[c] = y[c] - h;
        cfi_model_rhs(0.0, yp, fm, (void *)m);
        yp[c] = y[c];
        for (size_t r = 0; r < n; r++)
            dense[r * n + c] = (fp[r] - fm[r]) / (2.0 * h);
    }
}

/* The largest entry of D^-1 A D, D = diag(atol): A in the units the error
 * control weighs the components in (1/s). */
static double weighted(const double *a, const double *atol, size_t n, size_t r, size_t c)
{
    return fabs(a[r * n + c]) * atol[c] / atol[r];
}

/* The structured J agrees with the dense one, both weighed as the error
 * control weighs the components, to 1e-5 of the largest entry: the forward
 * differences' relative error is sqrt(DBL_EPSILON) ~ 1.5e-8 times the
 * curvature over the step, the central ones' some 1e-10, and the
 * neighbours' coupling the structured J leaves out is 0 without
 * collisions. */
static void check_model(cf_ball_model model, int measured)
{
    cf_bearing *b = paper_bearing();
    cf_sim *s = run_to(b, model, measured, 2e-3);
    const double *y;
    const cfi_model *m = cfi_sim_model(s, &y);
    assert_non_null(m);
    size_t n = m->state.size;
    double *js = malloc(n * n * sizeof *js), *jd = malloc(n * n * sizeof *jd);
    double atol[CFI_STATE_MAX];
    assert_non_null(js);
    assert_non_null(jd);
    cfi_model_fill_atol(m, 1e-10, atol);
    structured(m, y, js);
    dense_fd(m, y, atol, jd);
    double scale = 0.0, worst = 0.0;
    for (size_t i = 0; i < n * n; i++)
        scale = fmax(scale, weighted(jd, atol, n, i / n, i % n));
    for (size_t i = 0; i < n * n; i++) {
        js[i] -= jd[i];
        worst = fmax(worst, weighted(js, atol, n, i / n, i % n) / scale);
    }
    print_message("ball model %d%s: largest weighted entry %.3e 1/s, worst difference %.2e "
                  "of it\n", model, measured ? ", housing and sensor" : "", scale, worst);
    assert_true(worst < 1e-5);
    free(js);
    free(jd);
    cf_sim_free(s);
    cf_bearing_free(b);
}

static void test_orbital(void **state)
{
    (void)state;
    check_model(CF_BALL_MODEL_ORBITAL, 0);
}

static void test_spin(void **state)
{
    (void)state;
    check_model(CF_BALL_MODEL_SPIN, 0);
}

static void test_paper(void **state)
{
    (void)state;
    check_model(CF_BALL_MODEL_PAPER, 0);
}

static void test_housing_and_sensor(void **state)
{
    (void)state;
    check_model(CF_BALL_MODEL_SPIN, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_orbital),
        cmocka_unit_test(test_spin),
        cmocka_unit_test(test_paper),
        cmocka_unit_test(test_housing_and_sensor),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
