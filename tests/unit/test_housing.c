/*
 * test_housing.c - the outer ring and its housing as a body on a pedestal
 * (CF_SIM_HOUSING_MASS > 0): its static deflection, its own natural
 * frequency, the rigid housing as the model without one, bit for bit, and
 * the samples cf_sim_record_measured gives of it.
 */
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define FS 20000.0
#define PI 3.14159265358979323846

static cf_sim *sim_of(const cf_bearing *b, const cf_sim_def *d)
{
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create_from(b, d, &s), CF_OK);
    return s;
}

/* A housing of 20 kg on 2e7 N/m (1000 rad/s on its own, well below the
 * inner ring's some 1e4 rad/s on its contacts), the shaft at rest, so that
 * the balls stand still and the bearing is a spring; the axial load fixed,
 * so that a step of the radial load changes nothing else. */
static cf_sim_def resting_def(void)
{
    cf_sim_def d = cf_sim_default_def();
    d.shaft_speed = 0.0;
    d.axial_load = 268.0;
    d.housing_mass = 20.0;
    d.housing_stiffness = 2e7;
    return d;
}

/* Samples of s to t_end, measured, into a buffer the caller frees. */
static double *record_measured(cf_sim *s, double t_end, size_t *n)
{
    size_t cap = (size_t)(t_end * FS) + 2;
    double *buf = malloc(cap * CF_MEASURED_FIELDS * sizeof *buf);
    assert_non_null(buf);
    assert_int_equal(cf_sim_record_measured(s, t_end, FS, buf, cap, n), CF_OK);
    return buf;
}

/* Started at the equilibrium, the housing stands at its static deflection
 * F_r / k_h below 0, the ring at its pose relative to it, and neither
 * moves. 1e-12: the two are set from the same quotient and the ring's pose
 * from the static solver, whose residual force (Newton to 1e-12 of the
 * load) is what could move them. After a step of the load the housing
 * settles at the new F_r / k_h: 1e-6, the transient (the pedestal's mode at
 * some 5 % of critical: e^-25 after 0.5 s) far below it and the step
 * tolerance (rtol 1e-6) at it. */
static void static_deflection_is_load_over_stiffness(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = resting_def();
    cf_sim *s = sim_of(b, &d);
    cf_static eq = {.size = sizeof eq};
    assert_int_equal(cf_sim_static(s, &eq, NULL), CF_OK);
    double row[CF_MEASURED_FIELDS];
    size_t n = 0;
    assert_int_equal(cf_sim_record_measured(s, 0.0, FS, row, 1, &n), CF_OK);
    assert_int_equal(n, 1);
    double sag = d.radial_load / d.housing_stiffness;
    assert_rel(row[11], -sag, 1e-12);
    assert_abs(row[10], 0.0, 1e-18);
    assert_rel(row[2], eq.y - sag, 1e-12);
    assert_int_equal(cf_sim_set(s, CF_SIM_RADIAL_LOAD, 800.0), CF_OK);
    assert_int_equal(cf_sim_advance(s, 0.5), CF_OK);
    assert_int_equal(cf_sim_record_measured(s, 0.5, FS, row, 1, &n), CF_OK);
    assert_rel(row[11], -800.0 / d.housing_stiffness, 1e-6);
    assert_abs(row[13], 0.0, 1e-6 * 800.0 / d.housing_mass);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* The smallest omega^2 of K v = omega^2 M v over (ring y, ring z, housing
 * y): the bearing's stiffness k (cf_sim_static's 5x5, of the ring relative
 * to the outer ring) couples the ring to the housing, the pedestal kh holds
 * the housing; x parts by symmetry, the tilts are held. Inverse iteration,
 * which converges on the smallest as (omega_1 / omega_2)^(2 it). */
static double lowest_mode(const double *k, double m_ring, double m_house, double kh)
{
    const double kb[9] = {k[6], k[7], -k[6], k[11], k[12], -k[11], -k[6], -k[7], k[6] + kh};
    const double mass[3] = {m_ring, m_ring, m_house};
    double v[3] = {0.0, 0.0, 1.0}, w2 = 0.0;
    for (int it = 0; it < 200; it++) {
        double a[9], x[3];
        memcpy(a, kb, sizeof a);
        for (int i = 0; i < 3; i++)
            x[i] = mass[i] * v[i];
        solve_dense(3, a, x);
        double num = 0.0, den = 0.0; /* the Rayleigh quotient */
        for (int i = 0; i < 3; i++) {
            double kx = kb[3 * i] * x[0] + kb[3 * i + 1] * x[1] + kb[3 * i + 2] * x[2];
            num += x[i] * kx;
            den += x[i] * mass[i] * x[i];
        }
        w2 = num / den;
        double norm = sqrt(den);
        for (int i = 0; i < 3; i++)
            v[i] = x[i] / norm;
    }
    return w2;
}

/* The period of the housing's oscillation about its new rest after a step
 * of the radial load: the mean spacing of the zero crossings of hy - rest
 * after the inner ring's own mode has died out, each crossing placed
 * between its two samples by linear interpolation. */
static double housing_period(const double *buf, size_t n, double rest, double t_from)
{
    double first = NAN, last = NAN;
    int crossings = 0;
    for (size_t k = 1; k < n; k++) {
        const double *a = buf + (k - 1) * CF_MEASURED_FIELDS, *b = buf + k * CF_MEASURED_FIELDS;
        double ga = a[11] - rest, gb = b[11] - rest;
        if (a[0] < t_from || (ga < 0.0) == (gb < 0.0))
            continue;
        double t = a[0] + (b[0] - a[0]) * ga / (ga - gb);
        if (crossings++ == 0)
            first = t;
        last = t;
    }
    assert_true(crossings > 20);
    return 2.0 * (last - first) / (crossings - 1);
}

/* The housing rings at the lowest frequency of ring and housing on the
 * bearing's stiffness and the pedestal: sqrt(k_h / m_h) lowered by 2.4 %
 * by the ring's mass riding on it and by 0.02 % more by the bearing's
 * compliance (1.2e8 N/m in y). 2e-3 (0.07 % seen): the step is 5 % of the
 * load, so the Hertz stiffness, which goes as the load's cube root, differs
 * by 1.6 % across the swing;
 * the crossings' interpolation at 20 kHz, 126 samples a period, is good to
 * 1e-5 of it, and the ring's damping (its 1000 N s/m acting between the
 * rings) moves the low mode by ζ^2/2, below 1e-5. */
static void housing_rings_at_its_natural_frequency(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = resting_def();
    d.housing_damping = 0.0;
    cf_sim *s = sim_of(b, &d);
    assert_int_equal(cf_sim_set(s, CF_SIM_RADIAL_LOAD, 525.0), CF_OK);
    cf_static eq = {.size = sizeof eq};
    double k[25];
    assert_int_equal(cf_sim_static(s, &eq, k), CF_OK);
    double w2 = lowest_mode(k, d.ring_mass, d.housing_mass, d.housing_stiffness);
    double alone = sqrt(d.housing_stiffness / d.housing_mass);
    assert_true(fabs(sqrt(w2) / alone - 1.0) > 0.02); /* the coupling is felt */
    size_t n = 0;
    double *buf = record_measured(s, 0.2, &n);
    double period = housing_period(buf, n, -525.0 / d.housing_stiffness, 0.03);
    assert_rel(2.0 * PI / period, sqrt(w2), 2e-3);
    free(buf);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* The ring's samples of the paper's run over 0.05 s, into buf. */
static void ring_samples(const cf_bearing *b, const cf_sim_def *d, double *buf, size_t cap)
{
    cf_sim *s = sim_of(b, d);
    size_t n = 0;
    assert_int_equal(cf_sim_record(s, 0.05, FS, buf, cap, &n), CF_OK);
    assert_int_equal(n, cap);
    cf_sim_free(s);
}

/* With housing_mass 0 the housing is no body at all: the ring's samples
 * are bitwise those of a definition that ends before the housing's fields
 * (the options absent, as a caller built before them has it), whatever the
 * pedestal's other two options say; and the measured record repeats them,
 * its housing standing still and its ideal sensor reading the ring's a_y. */
static void rigid_housing_is_todays_model(void **state)
{
    (void)state;
    enum { N = 1001 };
    cf_bearing *b = paper_bearing();
    cf_sim_def absent = cf_sim_default_def(), rigid = cf_sim_default_def();
    absent.size = offsetof(cf_sim_def, housing_mass);
    assert_int_equal(cf_sim_def_init(&absent), CF_OK);
    rigid.housing_stiffness = 3e9;
    rigid.housing_damping = 1e5;
    double *want = malloc(N * CF_SAMPLE_FIELDS * sizeof *want);
    double *got = malloc(N * CF_SAMPLE_FIELDS * sizeof *got);
    assert_non_null(want);
    assert_non_null(got);
    ring_samples(b, &absent, want, N);
    ring_samples(b, &rigid, got, N);
    assert_memory_equal(got, want, N * CF_SAMPLE_FIELDS * sizeof *got);
    cf_sim *s = sim_of(b, &rigid);
    size_t n = 0;
    double *m = record_measured(s, 0.05, &n);
    assert_int_equal(n, N);
    for (size_t k = 0; k < n; k++) {
        const double *row = m + k * CF_MEASURED_FIELDS;
        assert_memory_equal(row, want + k * CF_SAMPLE_FIELDS, CF_SAMPLE_FIELDS * sizeof *row);
        for (int i = 10; i < 14; i++)
            assert_true(row[i] == 0.0);
        assert_true(row[14] == row[8]);
    }
    free(m);
    free(want);
    free(got);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* The housing's states exist from the start or not at all: turning it on
 * or off after the first advance is refused, the handle unchanged, while
 * its values may change. */
static void housing_is_chosen_before_the_run(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    cf_sim *s = sim_of(b, &d);
    assert_int_equal(cf_sim_advance(s, 1e-4), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_HOUSING_MASS, 5.0), CF_EDOM);
    assert_int_equal(cf_sim_set(s, CF_SIM_SENSOR_FREQUENCY, 3e4), CF_EDOM);
    assert_int_equal(cf_sim_set(s, CF_SIM_ANTIALIAS_ORDER, 4), CF_EDOM);
    double v = -1.0;
    assert_int_equal(cf_sim_get(s, CF_SIM_HOUSING_MASS, &v), CF_OK);
    assert_true(v == 0.0);
    cf_sim_free(s);
    d.housing_mass = 5.0;
    s = sim_of(b, &d);
    assert_int_equal(cf_sim_advance(s, 1e-4), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_HOUSING_MASS, 6.0), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_HOUSING_MASS, 0.0), CF_EDOM);
    assert_int_equal(cf_sim_advance(s, 2e-4), CF_OK);
    assert_int_equal(cf_sim_set(s, CF_SIM_HOUSING_STIFFNESS, 1e3), CF_EDOM); /* its range */
    cf_sim_free(s);
    cf_bearing_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(static_deflection_is_load_over_stiffness),
        cmocka_unit_test(housing_rings_at_its_natural_frequency),
        cmocka_unit_test(rigid_housing_is_todays_model),
        cmocka_unit_test(housing_is_chosen_before_the_run),
    };
    return cmocka_run_group_tests_name("housing", tests, NULL, NULL);
}
