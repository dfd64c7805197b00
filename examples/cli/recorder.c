/*
 * recorder.c - what every command that runs a simulation shares: the words
 * of its options (--integrator, --start, --contact; --rpm is options.c's),
 * and the recording loop with its acceleration summary.
 *
 * Samples are recorded in chunks of one reused buffer, each at most
 * CLI_CHUNK samples (320 KiB), or one for a sink that reads the balls at
 * each sample, and CHUNK_SECONDS of simulated time, and each chunk goes to the
 * caller's sink before the next is recorded, so memory does not grow with
 * the duration unless the sink keeps what it is given. Between chunks the
 * loop looks at the interrupt flag (interrupt.c): a SIGINT or SIGTERM stops
 * a recording within one chunk, with every sample before it valid, whatever
 * the sample rate. The chunks change no sample: the library's results do
 * not depend on how a run is split into calls.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"

/* Simulated s per call: some 5 ms of work at 8000 r/min, so that an
 * interrupt is answered that soon, and the samples' writer's last chunk,
 * which cannot overlap the run, is as short (0.05 s made the CSV's share
 * of the paper's run 3 % larger, docs/performance.md). */
#define CHUNK_SECONDS 0.01
#define ACCEL_FIELD 7 /* ax in a sample, followed by ay and az (simulation.h) */
#define MEASURED_ACCEL_FIELD 12 /* hax in a measured sample, then hay, the sensor's */

const cli_word cli_integrator_words[] = {
    {"rk4", CF_INTEGRATOR_RK4},
    {"dopri5", CF_INTEGRATOR_DOPRI5},
    {"ros34pw2", CF_INTEGRATOR_ROS34PW2},
    {NULL, 0.0},
};
const cli_alias cli_integrator_sets = {CF_SIM_INTEGRATOR, NULL, NULL, NULL};

const cli_word cli_start_words[] = {
    {"even", CF_START_EVEN},
    {"bunched", CF_START_BUNCHED},
    {NULL, 0.0},
};
const cli_alias cli_start_sets = {CF_SIM_BALL_START, NULL, NULL, NULL};
const cli_word cli_contact_words[] = {
    {"groove", CF_CONTACT_GROOVE},
    {"fixed_angle", CF_CONTACT_FIXED_ANGLE},
    {NULL, 0.0},
};
const cli_alias cli_contact_sets = {CF_SIM_CONTACT_MODEL, NULL, NULL, NULL};
const cli_word cli_ball_model_words[] = {
    {"orbital", CF_BALL_MODEL_ORBITAL},
    {"spin", CF_BALL_MODEL_SPIN},
    {"paper", CF_BALL_MODEL_PAPER},
    {NULL, 0.0},
};
const cli_alias cli_ball_model_sets = {CF_SIM_BALL_MODEL, NULL, NULL, NULL};

static void add_to(cli_summary *sum, int axis, double a)
{
    sum->sum_sq[axis] += a * a;
    sum->peak[axis] = fmax(sum->peak[axis], fabs(a));
}

static void summarise(cli_summary *sum, const double *buf, size_t n, int measured)
{
    size_t width = measured ? CF_MEASURED_FIELDS : CF_SAMPLE_FIELDS;
    for (size_t k = 0; k < n; k++) {
        const double *row = buf + k * width;
        for (int i = 0; i < CLI_RING_AXES; i++)
            add_to(sum, i, row[ACCEL_FIELD + i]);
        for (int i = 0; measured && i < CLI_SUMMARY_AXES - CLI_RING_AXES; i++)
            add_to(sum, CLI_RING_AXES + i, row[MEASURED_ACCEL_FIELD + i]);
    }
    sum->samples += n;
}

static int record_chunks(cf_sim *sim, double duration, double fs, double *buf,
                         cli_recording how, cli_sink sink, void *user, cli_summary *sum)
{
    double now = 0.0;
    for (;;) {
        size_t n = 0;
        double end = fmin(duration, now + CHUNK_SECONDS);
        int status = how.measured ? cf_sim_record_measured(sim, end, fs, buf, how.chunk, &n)
                                  : cf_sim_record(sim, end, fs, buf, how.chunk, &n);
        summarise(sum, buf, n, how.measured);
        if (sink(user, buf, n) != 0)
            return CLI_STOPPED;
        if (status != CF_OK && status != CF_EBUFSIZE)
            return status;
        cf_sim_stat(sim, CF_STAT_TIME, &now);
        if (status == CF_OK && end == duration)
            return CF_OK;
        if (cli_interrupted())
            return CLI_STOPPED;
    }
}

/*
 * Record [0, duration] at fs into the sink, summing *sum (which starts at
 * zero). Returns CF_OK; a failure of the simulation (cli_is_sim_failure,
 * CF_ESTOPPED among them: a call took its step_limit steps), CLI_STOPPED
 * when the sink or a signal stopped it, or CF_ENOMEM.
 */
int cli_record(cf_sim *sim, double duration, double fs, cli_recording how, cli_sink sink,
               void *user, cli_summary *sum)
{
    *sum = (cli_summary){{0.0}, {0.0}, 0};
    double *buf = malloc(how.chunk * CF_MEASURED_FIELDS * sizeof *buf);
    if (!buf)
        return CF_ENOMEM;
    int status = record_chunks(sim, duration, fs, buf, how, sink, user, sum);
    free(buf);
    return status;
}

cli_measuring cli_measuring_of(const cf_sim_def *d)
{
    return (cli_measuring){d->housing_mass > 0.0, d->sensor_frequency > 0.0 ||
                                                      d->antialias_order > 0.0 ||
                                                      d->sensor_noise > 0.0};
}

/* Whether a measured record is needed: a plain one is bitwise the ring's
 * of before the measured samples. */
int cli_measures(cli_measuring m) { return m.housing || m.sensor; }

/* A status that stops a simulation part-way, its samples so far valid (the
 * step limit's CF_ESTOPPED is one). */
int cli_is_sim_failure(int status)
{
    return status == CF_ESTEPSIZE || status == CF_ENONFINITE || status == CF_ESTOPPED;
}

/* Root mean square over the samples, mean included. */
void cli_summary_rms(const cli_summary *sum, double rms[CLI_SUMMARY_AXES])
{
    for (int i = 0; i < CLI_SUMMARY_AXES; i++)
        rms[i] = sqrt(sum->sum_sq[i] / (double)sum->samples);
}

/* The name of a summary of axis 0, 1 or 2: STEM_ax_m_s2, STEM_ay_m_s2, STEM_az_m_s2. */
void cli_axis_key(char *key, size_t size, const char *stem, int axis)
{
    snprintf(key, size, "%s_a%c_m_s2", stem, "xyz"[axis]);
}
