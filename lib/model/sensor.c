/*
 * sensor.c - the measurement chain of sensor.h: the accelerometer's mode,
 * the Butterworth low-pass as a cascade of second-order sections (and one
 * first-order section for an odd order), and the noise of each sample.
 *
 * The mode is written for its output, the acceleration it reports:
 * a_s'' + 2 zeta w a_s' + w^2 a_s = w^2 a, which is the seismic mass's
 * relative displacement z times -w^2, so its gain is
 * 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2) at r = f / f_s and 1 at rest. Each
 * section of the filter is y'' + 2 zeta_k w_c y' + w_c^2 y = w_c^2 u with
 * zeta_k = sin((2k - 1) pi / (2n)), the Butterworth poles (Oppenheim and
 * Willsky, Signals and Systems, 2nd ed., sec. 6.5), so the cascade's gain
 * is 1 / sqrt(1 + (f / f_c)^(2n)), -3 dB at f_c.
 */
#include <math.h>

#include "common/common.h"
#include "model/sensor.h"
#include "model/state.h"

_Static_assert(2 + CFI_ANTIALIAS_MAX_ORDER <= CFI_SENSOR_MAX_STATES,
               "the state must hold the sensor's mode and the filter's every pole");

/* The automatic cutoff as a fraction of the sample rate: 0.4 fs leaves a
 * fifth of the band below Nyquist for the filter's roll-off, as data
 * acquisition front ends set theirs. */
#define AUTO_CUTOFF 0.4

cfi_sensor cfi_sensor_of(const double *opt, double rate)
{
    cfi_sensor s = {0};
    s.omega = 2.0 * CFI_PI * opt[CF_SIM_SENSOR_FREQUENCY];
    s.zeta = opt[CF_SIM_SENSOR_DAMPING];
    s.order = (int)opt[CF_SIM_ANTIALIAS_ORDER];
    s.cutoff_auto = !(opt[CF_SIM_ANTIALIAS_CUTOFF] > 0.0);
    s.omega_c = s.order > 0 ? 2.0 * CFI_PI * opt[CF_SIM_ANTIALIAS_CUTOFF] : 0.0;
    cfi_sensor_follow_rate(&s, rate);
    for (int k = 1; 2 * k <= s.order; k++)
        s.section_zeta[k - 1] = sin((2 * k - 1) * CFI_PI / (2.0 * s.order));
    s.noise = opt[CF_SIM_SENSOR_NOISE];
    s.seed = (uint64_t)opt[CF_SIM_SENSOR_SEED];
    return s;
}

void cfi_sensor_follow_rate(cfi_sensor *s, double rate)
{
    if (s->order > 0 && s->cutoff_auto)
        s->omega_c = 2.0 * CFI_PI * AUTO_CUTOFF * rate;
}

static int mode_states(const cfi_sensor *s) { return s->omega > 0.0 ? 2 : 0; }

int cfi_sensor_states(const cfi_sensor *s) { return mode_states(s) + s->order; }

/* A second-order section's state (y, y') driven by u. */
static void section_rhs(double w, double zeta, double u, const double *x, double *dxdt)
{
    dxdt[0] = x[1];
    dxdt[1] = w * w * (u - x[0]) - 2.0 * zeta * w * x[1];
}

void cfi_sensor_rhs(const cfi_sensor *s, double a, const double *x, double *dxdt)
{
    int i = 0;
    double u = a;
    if (s->omega > 0.0) {
        section_rhs(s->omega, s->zeta, u, x, dxdt);
        u = x[0];
        i = 2;
    }
    for (int k = 0; 2 * k + 1 < s->order; k++, i += 2) {
        section_rhs(s->omega_c, s->section_zeta[k], u, x + i, dxdt + i);
        u = x[i];
    }
    if (s->order % 2)
        dxdt[i] = s->omega_c * (u - x[i]);
}

double cfi_sensor_output(const cfi_sensor *s, double a, const double *x)
{
    int n = cfi_sensor_states(s);
    if (s->order > 0)
        return x[s->order % 2 ? n - 1 : n - 2];
    return s->omega > 0.0 ? x[0] : a;
}

/* A state's rate is the state at the section's frequency, at least 1/s:
 * a filter standing still (w_c 0) still needs a tolerance above 0. */
void cfi_sensor_fill_atol(const cfi_sensor *s, double tol, double *out)
{
    int i = 0;
    if (s->omega > 0.0) {
        out[i++] = tol;
        out[i++] = tol * s->omega;
    }
    for (; i + 1 < cfi_sensor_states(s); i += 2) {
        out[i] = tol;
        out[i + 1] = tol * fmax(s->omega_c, 1.0);
    }
    if (s->order % 2)
        out[i] = tol;
}

/* splitmix64's finalizer (Steele, Lea and Flood, "Fast splittable
 * pseudorandom number generators", OOPSLA 2014): its n-th output from a
 * seed is this of seed + n times the golden gamma, so any output is had
 * from its counter alone. */
static uint64_t mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* Output n of the seed's stream as a double in (0, 1). */
static double uniform(uint64_t seed, uint64_t n)
{
    uint64_t z = mix(seed + (n + 1) * 0x9e3779b97f4a7c15u);
    return ((double)(z >> 11) + 0.5) * 0x1p-53;
}

/* Box and Muller's transform of outputs 2k and 2k + 1. */
double cfi_sensor_noise(const cfi_sensor *s, unsigned long long k)
{
    if (!(s->noise > 0.0))
        return 0.0;
    double u1 = uniform(s->seed, 2 * (uint64_t)k), u2 = uniform(s->seed, 2 * (uint64_t)k + 1);
    return s->noise * sqrt(-2.0 * log(u1)) * cos(2.0 * CFI_PI * u2);
}
