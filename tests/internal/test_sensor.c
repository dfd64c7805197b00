/*
 * test_sensor.c - the measurement chain of lib/model/sensor.h on its own:
 * the accelerometer mode's gain at and away from its resonance, the
 * Butterworth low-pass's gain at and above its cutoff, each against its
 * transfer function, measured on the chain's own right-hand side driven by
 * a sinusoid and integrated here by a fixed-step RK4 of the test's own; the
 * automatic cutoff's rate.
 */
#include <string.h>

#include "testutil.h"
#include "model/sensor.h"
#include "model/state.h"
#include "sim/options.h"

#define PI 3.14159265358979323846

/* Steps a period: RK4's error in a period of a linear mode goes as
 * (w h)^4 / 120 relative, 1e-11 at 2000 steps. */
#define STEPS_PER_PERIOD 2000

static cfi_sensor chain(double f_sensor, double zeta, int order, double cutoff)
{
    double opt[CFI_SIM_OPTION_COUNT];
    cfi_table_defaults(&cfi_sim_options, opt);
    opt[CF_SIM_SENSOR_FREQUENCY] = f_sensor;
    opt[CF_SIM_SENSOR_DAMPING] = zeta;
    opt[CF_SIM_ANTIALIAS_ORDER] = order;
    opt[CF_SIM_ANTIALIAS_CUTOFF] = cutoff;
    return cfi_sensor_of(opt, 0.0);
}

static void rates(const cfi_sensor *s, double w, double t, const double *x, double *dx)
{
    cfi_sensor_rhs(s, sin(w * t), x, dx);
}

/* The chain's steady gain at f (Hz) to a unit sinusoid of the mounted
 * body's acceleration: integrated from rest over `settle` periods, which
 * the slowest mode's transient must have left (e^(-2 pi zeta settle)),
 * then the output's Fourier coefficients at f over `measure` more periods
 * (the trapezoidal rule, exact for a periodic signal sampled evenly). */
static double gain_at(const cfi_sensor *s, double f, int settle, int measure)
{
    int n = cfi_sensor_states(s);
    double x[CFI_SENSOR_MAX_STATES] = {0.0}, k[4][CFI_SENSOR_MAX_STATES], tmp[CFI_SENSOR_MAX_STATES];
    double w = 2.0 * PI * f, h = 1.0 / (f * STEPS_PER_PERIOD), c = 0.0, q = 0.0;
    long steps = (long)(settle + measure) * STEPS_PER_PERIOD;
    for (long i = 0; i < steps; i++) {
        double t = (double)i * h;
        if (i >= (long)settle * STEPS_PER_PERIOD) {
            double y = cfi_sensor_output(s, sin(w * t), x);
            c += y * cos(w * t);
            q += y * sin(w * t);
        }
        rates(s, w, t, x, k[0]);
        for (int j = 0; j < n; j++)
            tmp[j] = x[j] + 0.5 * h * k[0][j];
        rates(s, w, t + 0.5 * h, tmp, k[1]);
        for (int j = 0; j < n; j++)
            tmp[j] = x[j] + 0.5 * h * k[1][j];
        rates(s, w, t + 0.5 * h, tmp, k[2]);
        for (int j = 0; j < n; j++)
            tmp[j] = x[j] + h * k[2][j];
        rates(s, w, t + h, tmp, k[3]);
        for (int j = 0; j < n; j++)
            x[j] += h / 6.0 * (k[0][j] + 2.0 * k[1][j] + 2.0 * k[2][j] + k[3][j]);
    }
    double samples = (double)measure * STEPS_PER_PERIOD;
    return 2.0 * hypot(c, q) / samples;
}

/* A single mode's gain, 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2), r = f / f_s:
 * 1 / (2 zeta) = 25 at resonance for zeta = 0.02, 4/3 at half of it, 1/3
 * at twice it. 1e-6: the transient is e^-19 after 150 periods of the
 * resonance (e^(-2 pi zeta 150), less at the others), and the RK4 error
 * sits at 1e-10. */
static void sensor_mode_gain(void **state)
{
    (void)state;
    const double f_s = 25e3, zeta = 0.02;
    cfi_sensor s = chain(f_s, zeta, 0, 0.0);
    assert_int_equal(cfi_sensor_states(&s), 2);
    const double r[] = {0.1, 0.5, 1.0, 2.0};
    for (size_t i = 0; i < sizeof r / sizeof *r; i++) {
        double want = 1.0 / sqrt(pow(1.0 - r[i] * r[i], 2) + pow(2.0 * zeta * r[i], 2));
        int settle = (int)ceil(150.0 * r[i]); /* 150 periods of the resonance */
        assert_rel(gain_at(&s, r[i] * f_s, settle, 20), want, 1e-6);
    }
}

/* The low-pass of each order: 1 / sqrt(1 + (f / f_c)^(2n)), -3 dB
 * (1/sqrt(2)) at the cutoff whatever the order, 1 / sqrt(1 + 4^n) at twice
 * it, near 1 well below it. 1e-6: the least damped section of
 * order 8 has zeta = sin(pi / 16) = 0.195, its transient e^-37 after 30
 * periods of the cutoff. */
static void antialias_gain(void **state)
{
    (void)state;
    const double f_c = 8e3;
    for (int order = 1; order <= CFI_ANTIALIAS_MAX_ORDER; order++) {
        cfi_sensor s = chain(0.0, 0.02, order, f_c);
        assert_int_equal(cfi_sensor_states(&s), order);
        const double r[] = {0.25, 1.0, 2.0};
        for (size_t i = 0; i < sizeof r / sizeof *r; i++) {
            double want = 1.0 / sqrt(1.0 + pow(r[i], 2.0 * order));
            assert_rel(gain_at(&s, r[i] * f_c, (int)ceil(30.0 * r[i]), 10), want, 1e-6);
        }
        assert_rel(gain_at(&s, f_c, 30, 10), sqrt(0.5), 1e-6);
    }
}

/* Mode and filter in series: their gains multiply. */
static void chain_gains_multiply(void **state)
{
    (void)state;
    const double f_s = 25e3, zeta = 0.05, f_c = 8e3, f = 10e3, r = f / f_s;
    cfi_sensor s = chain(f_s, zeta, 4, f_c);
    double mode = 1.0 / sqrt(pow(1.0 - r * r, 2) + pow(2.0 * zeta * r, 2));
    double filter = 1.0 / sqrt(1.0 + pow(f / f_c, 8.0));
    assert_rel(gain_at(&s, f, 80, 20), mode * filter, 1e-6);
}

/* The automatic cutoff is 0.4 fs of the records, and stands still (no
 * rate) before any record; a cutoff given is kept whatever the rate. */
static void automatic_cutoff_follows_the_rate(void **state)
{
    (void)state;
    cfi_sensor s = chain(0.0, 0.02, 4, 0.0);
    assert_true(s.omega_c == 0.0);
    cfi_sensor_follow_rate(&s, 20e3);
    assert_rel(s.omega_c, 2.0 * PI * 8e3, 1e-15);
    cfi_sensor fixed = chain(0.0, 0.02, 4, 5e3);
    cfi_sensor_follow_rate(&fixed, 20e3);
    assert_rel(fixed.omega_c, 2.0 * PI * 5e3, 1e-15);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sensor_mode_gain),
        cmocka_unit_test(antialias_gain),
        cmocka_unit_test(chain_gains_multiply),
        cmocka_unit_test(automatic_cutoff_follows_the_rate),
    };
    return cmocka_run_group_tests_name("sensor", tests, NULL, NULL);
}
