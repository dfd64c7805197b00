/*
 * cmd_simulate.c - `cagefree simulate`: the time-domain simulation of eq 3.9
 * (simulation.h), its ring samples streamed to a CSV file, its events to
 * another, and summarised on stdout.
 *
 * The recorder (recorder.c) hands each chunk of samples to the samples'
 * writer as it is recorded, which prints it on a thread of its own while
 * the next chunk is recorded (row_writer.c; in line with --balls, whose rows
 * read the simulation), and the progress line (progress.c) follows the
 * chunks; the events go to their file from the library's callback as they
 * are located.
 * Both files start with the run's settings (run_header.c). When the
 * simulation fails, or a SIGINT or SIGTERM stops it, the rows recorded so
 * far are valid samples: the files keep them and are completed, stdout
 * stays empty and the one stderr line says what stopped it and when.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bounds.h"
#include "spectrum.h"

enum {
    SIM_RPM, SIM_DURATION, SIM_FS, SIM_INTEGRATOR, SIM_OUT, SIM_EVENTS, SIM_BALLS, SIM_START,
    SIM_CONTACT, SIM_QUIET, SIM_PROGRESS, SIM_PRECISION, SIM_BALL_MODEL
};

/* 17 significant digits tell every double from its neighbours
 * (DBL_DECIMAL_DIG); fewer round. */
static const cli_range precision_range = {1.0, 17.0, 0, 1, NULL};

static const cli_opt simulate_opts[] = {
    [SIM_RPM] = CLI_OPT_RPM,
    [SIM_DURATION] = CLI_OPT_DURATION(0.5),
    [SIM_FS] = CLI_OPT_FS,
    [SIM_INTEGRATOR] = CLI_OPT_INTEGRATOR,
    [SIM_OUT] = CLI_OPT_OUT("write the samples to FILE as CSV, or as NumPy's .npy where FILE "
                            "ends in .npy",
                            0),
    [SIM_EVENTS] = {.flag = "--events", .metavar = "FILE", .def = NAN, .kind = CLI_TEXT,
                    .help = "write the located events to FILE as CSV"},
    [SIM_BALLS] = {.flag = "--balls", .metavar = "FILE", .def = NAN, .kind = CLI_TEXT,
                   .help = "write each ball's trajectory to FILE as CSV, a row per sample"},
    [SIM_START] = CLI_OPT_START,
    [SIM_CONTACT] = CLI_OPT_CONTACT,
    [SIM_QUIET] = CLI_OPT_QUIET,
    [SIM_PROGRESS] = CLI_OPT_PROGRESS,
    [SIM_PRECISION] = CLI_OPT_RANGED("--precision", "DIGITS", NAN,
                                     "significant digits of the CSV's numbers (default: the "
                                     "fewest that read back as the same double)",
                                     &precision_range),
    [SIM_BALL_MODEL] = CLI_OPT_BALL_MODEL,
};
CLI_STATIC_OPTS(simulate_opts);

/* One column per field of a cf_sim_record sample, in its order. */
static const char csv_header[] =
    "t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ax_m_s2,ay_m_s2,az_m_s2";
/* The columns a measured sample adds (cf_sim_record_measured): the
 * housing's, with a housing, then the sensor's, with a sensor stage. */
static const char housing_columns[] = ",hx_m,hy_m,hax_m_s2,hay_m_s2";
static const char sensor_columns[] = ",sensor_m_s2";
enum { HOUSING_FIELD = CF_SAMPLE_FIELDS, HOUSING_FIELDS = 4, SENSOR_FIELD = 14 };

/* The files of a run, their options and what each holds, and its progress
 * line. */
enum { SAMPLES, EVENTS, BALLS, N_FILES };
static const struct {
    int opt;
    const char *holds;
} file_opts[N_FILES] = {
    [SAMPLES] = {SIM_OUT, "the samples"},
    [EVENTS] = {SIM_EVENTS, "the events"},
    [BALLS] = {SIM_BALLS, "the balls"},
};
typedef struct recording {
    cli_csv file[N_FILES];
    cli_csv *csv[N_FILES]; /* &file[i], or NULL when not asked for */
    const cf_sim *sim;
    double duration;
    int balls;        /* N */
    double *ball_row; /* with --balls: cli_ball_values(balls) doubles */
    int ball_status;  /* the first failure of cf_sim_ball */
    cli_measuring measure;
    cli_progress progress;
    cli_row_writer *writer; /* writes the samples' file while the run goes on, or NULL */
} recording;

/* A write error in a file: the samples' file is the writer's to look at
 * while it runs. */
static int write_error(const recording *r)
{
    for (int i = 0; i < N_FILES; i++)
        if (r->csv[i] && r->csv[i]->errnum && !(i == SAMPLES && r->writer))
            return 1;
    return 0;
}

/* A measured sample's row: the ring's fields, then those of what is
 * measured; its length. */
static int measured_row(const cli_measuring *m, const double *sample, double *row)
{
    int n = CF_SAMPLE_FIELDS;
    memcpy(row, sample, CF_SAMPLE_FIELDS * sizeof *row);
    if (m->housing) {
        memcpy(row + n, sample + HOUSING_FIELD, HOUSING_FIELDS * sizeof *row);
        n += HOUSING_FIELDS;
    }
    if (m->sensor)
        row[n++] = sample[SENSOR_FIELD];
    return n;
}

/* Sample k of a chunk into the samples' file. */
static void write_sample(recording *r, const double *buf, size_t k)
{
    if (!cli_measures(r->measure)) {
        cli_csv_row(r->csv[SAMPLES], buf + k * CF_SAMPLE_FIELDS, CF_SAMPLE_FIELDS);
        return;
    }
    double row[CF_MEASURED_FIELDS];
    int n = measured_row(&r->measure, buf + k * CF_MEASURED_FIELDS, row);
    cli_csv_row(r->csv[SAMPLES], row, n);
}

/* Every sample of a chunk a row of the samples' file; non-zero on a write
 * error. */
static int write_samples(void *user, const double *buf, size_t n)
{
    recording *r = user;
    for (size_t k = 0; k < n; k++)
        write_sample(r, buf, k);
    return r->csv[SAMPLES]->errnum != 0;
}

/* The writer's sink: the chunk's rows, sent on to the disk at once (the
 * writer's thread waits for that, not the run). */
static int write_samples_ahead(void *user, const double *buf, size_t n)
{
    recording *r = user;
    write_samples(r, buf, n);
    cli_csv_sync_ahead(r->csv[SAMPLES]);
    return r->csv[SAMPLES]->errnum != 0;
}

/* The recorder's sink: every sample a row (through the writer, where there
 * is one), and with --balls (one sample a call, the simulation standing at
 * it) the balls' row; a write error in any file stops the recording, and
 * the commit reports it. */
static int write_rows(void *user, const double *buf, size_t n)
{
    recording *r = user;
    if (r->writer && cli_row_writer_put(r->writer, buf, n) != 0)
        return 1;
    if (!r->writer && r->csv[SAMPLES])
        write_samples(r, buf, n);
    if (n == 1 && r->csv[BALLS] && r->ball_status == CF_OK)
        r->ball_status = cli_ball_row(r->csv[BALLS], r->sim, buf[0], r->balls, r->ball_row);
    if (r->ball_status != CF_OK)
        return 1;
    double t = 0.0;
    char detail[2 * CLI_NUM_LEN + 16];
    cf_sim_stat(r->sim, CF_STAT_TIME, &t);
    snprintf(detail, sizeof detail, "t = %.6g of %.6g s", t, r->duration);
    cli_progress_show(&r->progress, t, r->duration, detail);
    return write_error(r);
}

/* What stopped the simulation, and when. */
static int sim_failed(const cf_sim *sim, int status, cli_error *err)
{
    double t = NAN;
    cf_sim_stat(sim, CF_STAT_TIME, &t);
    char when[64], num[CLI_NUM_LEN];
    snprintf(when, sizeof when, " at t = %s s", cli_num(num, t));
    if (status == CLI_STOPPED)
        return cli_fail_interrupted(err, "simulate", when);
    char why[CLI_ERROR_LEN];
    if (status == CF_ESTOPPED) /* the CLI installs no event callback */
        snprintf(why, sizeof why, "stopped after step_limit steps in one call of the library "
                                  "(it records up to %d samples a call)%s", CLI_CHUNK, when);
    else
        snprintf(why, sizeof why, "%s%s", cf_strerror(status), when);
    return cli_fail_exit(err, CLI_EXIT_FAILURE, "simulate", why);
}

static const struct {
    cf_stat which;
    const char *key;
    double scale;
} stat_keys[] = {
    {CF_STAT_COLLISIONS, "collisions", 1.0},
    {CF_STAT_MIN_GAP, "min_gap_mm", CLI_MM},
    {CF_STAT_FIRST_COLLISION, "first_collision_s", 1.0},
    {CF_STAT_COLLISION_RATE, "collisions_per_s", 1.0},
    {CF_STAT_GAP_SPREAD, "gap_spread_mm", CLI_MM},
    {CF_STAT_STEPS, "steps", 1.0},
    {CF_STAT_REJECTED, "rejected_steps", 1.0},
    {CF_STAT_RHS_EVALS, "rhs_evals", 1.0},
    {CF_STAT_TIME, "duration_s", 1.0},
};

static void print_axes(cli_out *out, const char *stem, const double value[3])
{
    for (int i = 0; i < 3; i++) {
        char key[16];
        cli_axis_key(key, sizeof key, stem, i);
        cli_out_num(out, key, value[i]);
    }
}

/* STEM_hax_m_s2, STEM_hay_m_s2 with a housing, STEM_sensor_m_s2 with a
 * sensor: the summary's axes after the ring's. */
static void print_measured(cli_out *out, const cli_measuring *m, const char *stem,
                           const double value[CLI_SUMMARY_AXES])
{
    char key[32];
    for (int i = 0; m->housing && i < 2; i++) {
        snprintf(key, sizeof key, "%s_ha%c_m_s2", stem, "xy"[i]);
        cli_out_num(out, key, value[CLI_RING_AXES + i]);
    }
    snprintf(key, sizeof key, "%s_sensor_m_s2", stem);
    if (m->sensor)
        cli_out_num(out, key, value[CLI_RING_AXES + 2]);
}

static int print_summary(const recording *r, const cli_summary *sum, cli_out *out,
                         cli_error *err)
{
    double stat[CLI_COUNT(stat_keys)], rms[CLI_SUMMARY_AXES];
    for (int i = 0; i < CLI_COUNT(stat_keys); i++)
        if (cf_sim_stat(r->sim, stat_keys[i].which, &stat[i]) != CF_OK)
            return cli_fail(err, "simulate", "the library lacks a statistic it declares");
    cli_summary_rms(sum, rms);
    print_axes(out, "rms", rms);
    print_axes(out, "peak", sum->peak);
    print_measured(out, &r->measure, "rms", rms);
    print_measured(out, &r->measure, "peak", sum->peak);
    for (int i = 0; i < CLI_COUNT(stat_keys); i++)
        cli_out_num(out, stat_keys[i].key, stat[i] * stat_keys[i].scale);
    cli_out_printf(out, "samples = %zu\n", sum->samples);
    return CF_OK;
}

/*
 * The samples of a failed or interrupted simulation are rows of what was
 * computed, so the CSV is completed; a refusal before the first step (a
 * model the library cannot set up) leaves no file. A write error outranks
 * everything else.
 */
static int close_csv(cli_csv *csv, int keep, cli_error *err)
{
    if (keep || csv->errnum)
        return cli_csv_commit(csv, err); /* which reports the write error */
    cli_csv_discard(csv);
    return CF_OK;
}

/* Every file is closed, the first failure reported. */
static int close_files(recording *r, int keep, cli_error *err)
{
    int status = CF_OK;
    for (int i = 0; i < N_FILES; i++)
        if (r->csv[i]) {
            cli_error e;
            if (close_csv(r->csv[i], keep, &e) != CF_OK && status == CF_OK) {
                *err = e;
                status = CF_EINVAL;
            }
        }
    return status;
}

static int finish(recording *r, int status, const cli_summary *sum, cli_out *out,
                  cli_error *err)
{
    /* a run that failed or was interrupted keeps the samples it made */
    int part_way = cli_is_sim_failure(status) || status == CLI_STOPPED;
    cli_progress_end(&r->progress);
    if (close_files(r, status == CF_OK || part_way, err) != CF_OK)
        return CF_EINVAL;
    if (part_way)
        return sim_failed(r->sim, status, err);
    if (status != CF_OK)
        return cli_check(err, status, "simulate");
    return print_summary(r, sum, out, err);
}

/* No two of --out, --events and --balls may both be stdout, nor one file. */
static int check_paths(const cli_args *args, cli_error *err)
{
    for (int i = 0; i < N_FILES; i++)
        for (int j = i + 1; j < N_FILES; j++) {
            const char *first = args->text[file_opts[i].opt], *path = args->text[file_opts[j].opt];
            if (!first || !path || strcmp(first, path) != 0)
                continue;
            char what[CLI_ERROR_LEN], why[CLI_ERROR_LEN];
            snprintf(what, sizeof what, "%s %s", simulate_opts[file_opts[j].opt].flag, path);
            snprintf(why, sizeof why, "%s writes there too: give %s a file of their own",
                     simulate_opts[file_opts[i].opt].flag, file_opts[j].holds);
            return cli_fail(err, what, why);
        }
    return CF_OK;
}

/* File i at path, the run's settings at its head, then its columns: the
 * samples as CSV or .npy at --precision, the events as CSV. */
static int open_file(recording *r, int i, const char *path, const cli_args *args,
                     const char *columns, cli_error *err)
{
    if (!path)
        return CF_OK;
    cli_out header = {0};
    int status = cli_run_header(&header, &args->defs, args->value[SIM_DURATION],
                                args->value[SIM_FS], columns, err);
    if (status == CF_OK)
        status = i == EVENTS ? cli_csv_open(&r->file[i], path, header.text, err)
                             : cli_table_open(&r->file[i], path, header.text, err);
    if (status == CF_OK) {
        r->csv[i] = &r->file[i];
        if (args->given[SIM_PRECISION])
            r->file[i].digits = (int)args->value[SIM_PRECISION];
    }
    cli_out_free(&header);
    return status;
}

/* The balls' file, its columns made for the bearing's N balls. */
static int open_balls(recording *r, const cli_args *args, cli_error *err)
{
    if (!args->text[SIM_BALLS])
        return CF_OK;
    r->ball_row = malloc((size_t)cli_ball_values(r->balls) * sizeof *r->ball_row);
    cli_out columns = {0};
    cli_ball_columns(&columns, r->balls);
    int status = r->ball_row && !columns.failed
                     ? open_file(r, BALLS, args->text[SIM_BALLS], args, columns.text, err)
                     : cli_check(err, CF_ENOMEM, "simulate");
    cli_out_free(&columns);
    return status;
}

static void discard_files(recording *r)
{
    for (int i = 0; i < N_FILES; i++)
        if (r->csv[i])
            cli_csv_discard(r->csv[i]);
}

/* The files, the event callback and the signals, in this order: opening a
 * FIFO waits for its reader, and Ctrl-C must end that wait as it ends any
 * command. */
static int start(recording *r, cf_sim *sim, const cli_args *args, cli_error *err)
{
    char columns[sizeof csv_header + sizeof housing_columns + sizeof sensor_columns];
    snprintf(columns, sizeof columns, "%s%s%s", csv_header,
             r->measure.housing ? housing_columns : "", r->measure.sensor ? sensor_columns : "");
    int status = check_paths(args, err);
    if (status == CF_OK)
        status = open_file(r, SAMPLES, args->text[SIM_OUT], args, columns, err);
    if (status == CF_OK)
        status = open_file(r, EVENTS, args->text[SIM_EVENTS], args, cli_event_columns, err);
    if (status == CF_OK)
        status = open_balls(r, args, err);
    if (status == CF_OK && r->csv[EVENTS])
        status = cli_check(err, cf_sim_set_event_callback(sim, cli_event_row, r->csv[EVENTS]),
                           "simulate");
    if (status == CF_OK)
        status = cli_interrupt_install(err, "simulate");
    if (status != CF_OK)
        discard_files(r);
    return status;
}

static int simulate(const cli_args *args, cf_sim *sim, cli_out *out, cli_error *err)
{
    recording r = {.sim = sim, .duration = args->value[SIM_DURATION],
                   .balls = (int)args->defs.bearing.ball_count,
                   .measure = cli_measuring_of(&args->defs.sim)};
    int status = start(&r, sim, args, err);
    if (status != CF_OK) {
        free(r.ball_row);
        return status;
    }
    cli_progress_start(&r.progress, "simulate",
                       cli_progress_wanted(args->given[SIM_QUIET], args->given[SIM_PROGRESS]));
    cli_summary sum;
    cli_recording how = {r.csv[BALLS] ? 1 : CLI_CHUNK, cli_measures(r.measure)};
    /* the samples printed on a second core; with --balls each row waits for
     * the simulation to stand at it, and without a thread they are printed
     * in line */
    size_t width = how.measured ? CF_MEASURED_FIELDS : CF_SAMPLE_FIELDS;
    if (r.csv[SAMPLES] && !r.csv[BALLS] &&
        cli_row_writer_start(&r.writer, width, write_samples_ahead, &r) != CF_OK)
        r.writer = NULL;
    status = cli_record(sim, r.duration, args->value[SIM_FS], how, write_rows, &r, &sum);
    if (r.writer) {
        cli_row_writer_finish(r.writer); /* a write error is the samples' file's, for the commit */
        r.writer = NULL;
    }
    if (status == CLI_STOPPED && r.ball_status != CF_OK)
        status = r.ball_status;
    free(r.ball_row);
    status = finish(&r, status, &sum, out, err);
    for (int i = 0; i < N_FILES && status == CF_OK; i++) /* one of them may be stdout */
        cli_summary_aside(args->text[file_opts[i].opt], out);
    return status;
}

static int run_simulate(const cli_args *args, cli_out *out, cli_error *err)
{
    int status = cli_check_run(args->value[SIM_DURATION], args->value[SIM_FS], err);
    cf_sim *sim = NULL;
    if (status == CF_OK)
        status = cli_sim_create(args, &sim, err);
    if (status == CF_OK)
        status = simulate(args, sim, out, err);
    cf_sim_free(sim);
    return status;
}

const cli_command cli_cmd_simulate = {
    .name = "simulate",
    .summary = "time-domain simulation of the inner ring and the free balls",
    .help = "Simulates --duration seconds, the ring starting at rest (at its\n"
            "quasi-static equilibrium unless start_at_equilibrium=0), and samples\n"
            "the inner ring at --fs. --rpm R is --set shaft_speed=2 pi R/60,\n"
            "--integrator is --set integrator=0|1 and --start is --set ball_start=0|1:\n"
            "when both forms are given the later on the command line wins. The balls\n"
            "start evenly spaced, ball 0 at first_ball_angle (rad), or bunched, each\n"
            "touching the next, the group centred at bunch_angle (rad); the --set\n"
            "options may come in any order. With --out, the samples are written as\n"
            "CSV: `# name = value unit` lines with the run's settings (every\n"
            "bearing parameter and simulation option as params names them, then\n"
            "duration_s and fs_hz), the column names\n"
            "  t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ax_m_s2,ay_m_s2,az_m_s2\n"
            "(the inner ring's), with a housing (housing_mass > 0) then\n"
            "  hx_m,hy_m,hax_m_s2,hay_m_s2\n"
            "(the housing's displacement and acceleration), with any sensor stage\n"
            "(sensor_frequency, antialias_order or sensor_noise above 0) then\n"
            "  sensor_m_s2\n"
            "(the accelerometer's output along y, on the housing or else on the\n"
            "ring, through its mode and filter, with its noise),\n"
            "and one row per sample at t = k / fs, k = 0, 1, ...; the file appears\n"
            "only once complete (pandas: read_csv(FILE, comment='#')). Its numbers\n"
            "read back as the doubles computed; --precision D rounds them to D\n"
            "significant digits. A FILE ending in .npy gets\n"
            "the samples in NumPy's binary format instead, without the settings:\n"
            "numpy.load(FILE) is an array with a field per column (FILE['ay_m_s2']),\n"
            "written at a fraction of the CSV's cost; it must be a file, not a\n"
            "stream. With\n"
            "--events, the events the library locates are written as CSV after the\n"
            "same settings, columns\n"
            "  t_s,type,ball,other,speed_m_s,peak_force_n,duration_s\n"
            "type one of collision_start (other: the ball ahead; speed: the\n"
            "approach), collision_end (peak_force, duration of the contact),\n"
            "recess_enter, recess_leave (the ball passes psi_1, psi_4); a field\n"
            "the type has not is empty. With --balls, each ball's state is written\n"
            "as CSV after the same settings, one row per sample (row k of --out's\n"
            "too), a block of N columns per quantity, J = 0 .. N-1:\n"
            "  t_s,angle_J_rad,speed_J_m_s,spin_J_rad_s,gap_J_m,load_J_n\n"
            "(orbital angle in [0, 2 pi), orbital speed, spin about the rolling axis,\n"
            "surface gap to ball J+1, negative when pressed, and contact force on\n"
            "the inner ring).\n",
    .help_more =
            "A progress line with the time left goes to\n"
            "stderr when it is a terminal (--progress: always; --quiet: never); it\n"
            "changes no result. Prints rms_ax_m_s2, rms_ay_m_s2, rms_az_m_s2 (root mean\n"
            "square of the ring's acceleration over the samples, mean included),\n"
            "peak_ax_m_s2, peak_ay_m_s2, peak_az_m_s2 (largest |a|), collisions\n"
            "(ball-ball contacts begun), min_gap_mm (smallest ball-ball gap at an\n"
            "accepted step, negative when pressed), first_collision_s (the first\n"
            "contact's time, -1 if none), collisions_per_s (collisions over the\n"
            "time), gap_spread_mm (the standard deviation of the N gaps, averaged\n"
            "over the time), steps, rejected_steps,\n"
            "rhs_evals, duration_s (the time reached) and samples; after the\n"
            "ring's peaks, with a housing rms_hax_m_s2, rms_hay_m_s2, then with a\n"
            "sensor rms_sensor_m_s2, and the same with peak_ for their largest |a|.\n"
            "If the simulation fails (step size underflow, a non-finite state), the\n"
            "files keep the rows computed, stdout stays empty, one line on stderr\n"
            "gives the failure and the time reached, and the exit status is 1.\n"
            "SIGINT or SIGTERM stops it within 4096 samples or 0.05 simulated s in\n"
            "the same way, with exit status 130 or 143.\n" CLI_RUN_BOUNDS_HELP CLI_OUT_HELP,
    .opts = simulate_opts,
    .n_opts = CLI_COUNT(simulate_opts),
    .sim_options = 1,
    .run = run_simulate,
};
