/*
 * test_measurement.c - the sensor's output as cf_sim_record_measured gives
 * it: mounted on the housing, or on the ring without one; its noise
 * reproducible from its seed, the same however a run is split, and of the
 * rms asked for, white and Gaussian; the filter's automatic cutoff. The
 * chain's own gains are tests/internal/test_sensor.c's.
 */
#include <stdlib.h>
#include <string.h>

#include "testutil.h"

#define SENSOR 14 /* the sensor's field in a measured sample */

static cf_sim *sim_of(const cf_bearing *b, const cf_sim_def *d)
{
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create_from(b, d, &s), CF_OK);
    return s;
}

/* n measured samples of a fresh run at fs, recorded `chunk` at a time. */
static double *measured(const cf_bearing *b, const cf_sim_def *d, double fs, size_t n,
                        size_t chunk)
{
    cf_sim *s = sim_of(b, d);
    double *buf = malloc(n * CF_MEASURED_FIELDS * sizeof *buf);
    assert_non_null(buf);
    double t_end = (double)(n - 1) / fs;
    size_t done = 0;
    while (done < n) {
        size_t got = 0;
        size_t ask = chunk < n - done ? chunk : n - done;
        int rc = cf_sim_record_measured(s, t_end, fs, buf + done * CF_MEASURED_FIELDS, ask, &got);
        assert_true(rc == CF_OK || rc == CF_EBUFSIZE);
        done += got;
    }
    cf_sim_free(s);
    return buf;
}

/* An ideal sensor reads what it is mounted on: the housing's a_y. */
static void ideal_sensor_reads_the_housing(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    d.housing_mass = 5.0;
    enum { N = 401 };
    double *m = measured(b, &d, 20e3, N, N);
    int moving = 0;
    for (size_t k = 0; k < N; k++) {
        const double *row = m + k * CF_MEASURED_FIELDS;
        assert_true(row[SENSOR] == row[13]);
        moving |= row[13] != 0.0;
    }
    assert_true(moving);
    free(m);
    cf_bearing_free(b);
}

/* The noise of sample k depends on (seed, k) alone: the same seed gives
 * bitwise the same samples, recorded in one call or one sample a call or
 * seven, and another seed other noise. With a sensor mode and a filter
 * too, so that their states are split with the run as well. */
static void noise_is_reproducible_and_split_independent(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    d.sensor_frequency = 30e3;
    d.antialias_order = 4;
    d.sensor_noise = 0.5;
    d.sensor_seed = 12345;
    enum { N = 201 };
    size_t bytes = N * CF_MEASURED_FIELDS * sizeof(double);
    double *one = measured(b, &d, 20e3, N, N);
    double *again = measured(b, &d, 20e3, N, N);
    double *singles = measured(b, &d, 20e3, N, 1);
    double *sevens = measured(b, &d, 20e3, N, 7);
    assert_memory_equal(again, one, bytes);
    assert_memory_equal(singles, one, bytes);
    assert_memory_equal(sevens, one, bytes);
    d.sensor_seed = 12346;
    double *other = measured(b, &d, 20e3, N, N);
    int differ = 0;
    for (size_t k = 0; k < N; k++) {
        const double *a = one + k * CF_MEASURED_FIELDS, *o = other + k * CF_MEASURED_FIELDS;
        assert_memory_equal(o, a, SENSOR * sizeof *a); /* the noise moves nothing else */
        differ += a[SENSOR] != o[SENSOR];
    }
    assert_int_equal(differ, N);
    free(one);
    free(again);
    free(singles);
    free(sevens);
    free(other);
    cf_bearing_free(b);
}

/*
 * The noise, the sensor's samples with it less those without (the noise
 * is added after sampling, so the run is otherwise the same), over N =
 * 20001 samples: its rms is the one asked for within 4 standard errors of
 * an rms estimate of Gaussian samples, sigma / sqrt(2 N) each (0.5 %); its
 * mean is 0 within 4 sigma / sqrt(N); neighbours are uncorrelated (white
 * over the band) within 4 / sqrt(N); and 68.27 % of it lies within one
 * sigma, within 4 sqrt(p (1 - p) / N) (1.3 %): Gaussian. The seed is
 * fixed, so the check is deterministic; 4 standard errors is what a
 * correct generator passes with odds of 99.99 % for any seed.
 */
static void noise_has_the_rms_asked_for(void **state)
{
    (void)state;
    enum { N = 20001 };
    const double sigma = 0.5;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    double *clean = measured(b, &d, 400e3, N, N);
    d.sensor_noise = sigma;
    d.sensor_seed = 2026;
    double *noisy = measured(b, &d, 400e3, N, N);
    double sum = 0.0, sq = 0.0, lag = 0.0, prev = 0.0;
    int inside = 0;
    for (size_t k = 0; k < N; k++) {
        double e = noisy[k * CF_MEASURED_FIELDS + SENSOR] - clean[k * CF_MEASURED_FIELDS + SENSOR];
        sum += e;
        sq += e * e;
        if (k > 0)
            lag += e * prev;
        inside += fabs(e) < sigma;
        prev = e;
    }
    double rms = sqrt(sq / N);
    assert_rel(rms, sigma, 4.0 / sqrt(2.0 * N));
    assert_abs(sum / N, 0.0, 4.0 * sigma / sqrt(N));
    assert_abs(lag / sq, 0.0, 4.0 / sqrt(N));
    const double p = 0.682689492137086; /* erf(1 / sqrt(2)) */
    assert_abs((double)inside / N, p, 4.0 * sqrt(p * (1.0 - p) / N));
    free(clean);
    free(noisy);
    cf_bearing_free(b);
}

/* The filter's automatic cutoff follows the record's rate: recorded at
 * 20 kHz its output differs from one at a fixed 8 kHz cutoff by the
 * rounding of 0.4 fs alone, bitwise the same here (0.4 x 20000 is 8000
 * exactly); at 10 kHz it differs. */
static void automatic_cutoff_is_four_tenths_of_the_rate(void **state)
{
    (void)state;
    enum { N = 201 };
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    d.antialias_order = 2;
    double *automatic = measured(b, &d, 20e3, N, N);
    d.antialias_cutoff = 8e3;
    double *fixed = measured(b, &d, 20e3, N, N);
    assert_memory_equal(automatic, fixed, N * CF_MEASURED_FIELDS * sizeof *fixed);
    d.antialias_cutoff = 4e3;
    double *lower = measured(b, &d, 20e3, N, N);
    assert_true(lower[100 * CF_MEASURED_FIELDS + SENSOR] !=
                fixed[100 * CF_MEASURED_FIELDS + SENSOR]);
    free(automatic);
    free(fixed);
    free(lower);
    cf_bearing_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ideal_sensor_reads_the_housing),
        cmocka_unit_test(noise_is_reproducible_and_split_independent),
        cmocka_unit_test(noise_has_the_rms_asked_for),
        cmocka_unit_test(automatic_cutoff_is_four_tenths_of_the_rate),
    };
    return cmocka_run_group_tests_name("measurement", tests, NULL, NULL);
}
