/*
 * sensor.h - the measurement chain (internal): what stands between the
 * acceleration of the body a sensor is mounted on and the number a data
 * acquisition system stores. An accelerometer's mounted resonance as a
 * lightly damped single mode, an analog Butterworth anti-aliasing low-pass,
 * both linear states of the ODE, and the Gaussian noise of each recorded
 * sample, a function of the seed and the sample's index alone. Each stage
 * is optional; docs/model.md gives the equations.
 */
#ifndef CAGEFREE_SENSOR_H
#define CAGEFREE_SENSOR_H

#include <stdint.h>

/* The highest order of the low-pass: 8 poles fall 48 dB an octave, more
 * than any data acquisition front end needs. */
#define CFI_ANTIALIAS_MAX_ORDER 8

typedef struct cfi_sensor {
    double omega;            /* the mode's angular frequency, rad/s; 0: ideal */
    double zeta;             /* its damping ratio */
    int order;               /* the low-pass's order; 0: none */
    double omega_c;          /* its -3 dB angular frequency, rad/s; 0 stands it still */
    int cutoff_auto;         /* omega_c follows the record's rate */
    double section_zeta[CFI_ANTIALIAS_MAX_ORDER / 2]; /* each second-order section's */
    double noise;            /* rms of each sample's noise, m/s^2 */
    uint64_t seed;
} cfi_sensor;

/* The chain of the options (opt indexed by cf_sim_option) for records at
 * rate (Hz; 0 before any record), which an automatic cutoff follows. */
cfi_sensor cfi_sensor_of(const double *opt, double rate);

/* An automatic cutoff follows records at rate (Hz). */
void cfi_sensor_follow_rate(cfi_sensor *s, double rate);

/* The states the chain needs: 2 for the mode, one per pole of the filter. */
int cfi_sensor_states(const cfi_sensor *s);

/* The rates of the chain's states x driven by the mounted body's
 * acceleration a (m/s^2). */
void cfi_sensor_rhs(const cfi_sensor *s, double a, const double *x, double *dxdt);

/* What the chain puts out at states x with input a, m/s^2, noise aside. */
double cfi_sensor_output(const cfi_sensor *s, double a, const double *x);

/* Absolute tolerances of the states for an error of tol (m/s^2) in the
 * output. */
void cfi_sensor_fill_atol(const cfi_sensor *s, double tol, double *out);

/* Sample k's noise, m/s^2: a Gaussian of rms s->noise from (seed, k). */
double cfi_sensor_noise(const cfi_sensor *s, unsigned long long k);

#endif /* CAGEFREE_SENSOR_H */
