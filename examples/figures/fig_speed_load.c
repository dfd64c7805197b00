/*
 * fig_speed_load.c - Table 3 and Figs. 15-16: the vibration at the paper's
 * test conditions, against radial load (300, 500, 800 N at 1800 r/min,
 * Fig. 15) and against speed (1800, 3000, 8000 r/min at 500 N, Fig. 16),
 * Table 1 bearing (N = 10), w_d = 0.59 mm, like for like: the paper's
 * numbers were measured by an accelerometer on a tester's housing, so each
 * condition runs with a housing on a pedestal and a sensor chain (the rig
 * below), beside the bare inner ring of the model without them.
 *
 * The paper's measured ranges are quoted in "mm/s^2" and come from its
 * tester, so only their trend is compared: the summary figure divides each
 * by its value at 1800 r/min and 500 N. The rig's housing is not the
 * paper's (it gives none), so the trend is also taken over a grid of
 * plausible housings, the band of the summary. Writes fig15_16_cases.csv
 * (statistics per case), fig15_16_traces.csv (0.1 s of the sensor's signal
 * per case), fig15_16_envelope.csv (its envelope spectrum at 1800 r/min
 * and 500 N), fig15_load.png, fig16_speed.png, fig15_16_summary.png and
 * fig15_16_envelope.png (with their .gp).
 */
#include <math.h>
#include <stdlib.h>

#include "figures.h"

#define FS 20000.0   /* Hz */
#define T_SKIP 0.2   /* s */
#define T_END 1.2    /* the statistics take 1 s */
#define TRACE 0.1    /* the traces show 0.1 s */
#define ENVELOPE_TOP 1000.0 /* Hz: the envelope spectrum up to about 8 BPFO */

/* Table 3's five conditions, with the paper's measured a ranges (Figs. 15-16),
 * ordered so that the three at 500 N come last (the speed series). */
typedef struct condition {
    double rpm, load, paper_low, paper_high;
} condition;

static const condition conditions[] = {
    {1800.0, 300.0, 1.2, 1.5},  {1800.0, 800.0, 1.15, 1.35}, {1800.0, 500.0, 1.25, 1.45},
    {3000.0, 500.0, 1.55, 1.75}, {8000.0, 500.0, 1.7, 2.3}};
#define N_CONDITIONS 5
#define REFERENCE 2 /* 1800 r/min, 500 N */

/* The housings the band runs over (docs/paper-comparison.md): a light
 * cartridge to a heavy block, on a soft to a stiff pedestal; the rig is the
 * middle one, 5 kg on 5e7 N/m (its mode at 503 Hz). */
static const double rig_masses[] = {2.0, 5.0, 20.0};         /* kg */
static const double rig_stiffnesses[] = {1e7, 5e7, 2e8};     /* N/m */
#define N_RIGS 9
#define RIG 4 /* 5 kg, 5e7 N/m */

/* The rig's options: housing k of the grid, 2000 N s/m on its pedestal; a
 * stud-mounted accelerometer resonating at 25 kHz with zeta 0.02; a 4-pole
 * anti-aliasing filter at 0.4 fs (8 kHz); 0.05 m/s^2 rms of noise. */
static cf_sim_def rig_def(int k)
{
    cf_sim_def d = cf_sim_default_def();
    d.housing_mass = rig_masses[k / 3];
    d.housing_stiffness = rig_stiffnesses[k % 3];
    d.housing_damping = 2000.0;
    d.sensor_frequency = 25e3;
    d.sensor_damping = 0.02;
    d.antialias_order = 4;
    d.sensor_noise = 0.05;
    d.sensor_seed = 1;
    return d;
}

/* Columns of the case table. */
enum { C_RPM, C_LOAD, C_RMS, C_PEAK, C_P2P, C_KURTOSIS, C_PAPER_LOW, C_PAPER_HIGH,
       C_SENSOR_RMS, C_SENSOR_PEAK, C_SENSOR_KURTOSIS, C_RMS_REL, C_PEAK_REL, C_PAPER_REL,
       C_SENSOR_REL, C_BAND_LOW, C_BAND_HIGH, C_COLS };
#define CASES_HEADER                                                                       \
    "rpm,radial_load_n,rms_ay_m_s2,peak_ay_m_s2,peak_to_peak_ay_m_s2,kurtosis_ay,"      \
    "paper_low,paper_high,rms_sensor_m_s2,peak_sensor_m_s2,kurtosis_sensor,rms_rel,"     \
    "peak_rel,paper_mid_rel,sensor_rms_rel,sensor_rms_rel_low,sensor_rms_rel_high"

/* What a condition needs beyond its statistics: the sensor's rms under
 * each housing of the grid, and the rig's signal. */
typedef struct measured {
    double rig_rms[N_CONDITIONS][N_RIGS];
    double *signal; /* the rig's sensor at the reference condition, `samples` long */
    size_t samples;
} measured;

static fig_case case_of(const condition *k)
{
    fig_case c = fig_paper_case();
    c.rpm = k->rpm;
    c.radial_load = k->load;
    return c;
}

/* Column col of a run of condition k (the bare ring when def is NULL, else
 * measured with those options) and its statistics. */
static int run_column(const condition *k, const cf_sim_def *def, int col, double **x,
                      size_t *n, cf_signal_stats *st)
{
    fig_case c = case_of(k);
    fig_options o = {def, def != NULL};
    fig_table t;
    fig_table_init(&t, def ? CF_MEASURED_FIELDS : CF_SAMPLE_FIELDS);
    fig_run r = {T_SKIP, T_END, FS, NULL, NULL, NULL, NULL};
    int rc = fig_simulate_with(&c, &r, &o, &t);
    *x = rc == CF_OK ? fig_column(&t, col) : NULL;
    *n = t.rows;
    if (rc == CF_OK)
        rc = *x ? cf_signal_statistics(*x, t.rows, st) : CF_ENOMEM;
    fig_table_free(&t);
    return rc;
}

/* The bare ring's a_y statistics of condition i into row. */
static int run_bare(int i, double *row)
{
    const condition *k = &conditions[i];
    cf_signal_stats st = CF_SIGNAL_STATS_INIT;
    double *ay = NULL;
    size_t n = 0;
    int rc = run_column(k, NULL, FIG_AY, &ay, &n, &st);
    double stats[] = {k->rpm, k->load, st.rms, st.peak, st.peak_to_peak, st.kurtosis,
                      k->paper_low, k->paper_high};
    for (int j = 0; j < C_SENSOR_RMS; j++)
        row[j] = stats[j];
    free(ay);
    return rc;
}

/* The sensor under every housing of the grid for condition i: the rig's
 * statistics into row, TRACE s of its signal into column i + 1 of traces,
 * and at the reference its whole signal kept. */
static int run_rigs(int i, double *row, fig_table *traces, measured *m)
{
    int rc = CF_OK;
    for (int r = 0; rc == CF_OK && r < N_RIGS; r++) {
        cf_sim_def d = rig_def(r);
        cf_signal_stats st = CF_SIGNAL_STATS_INIT;
        double *x = NULL;
        size_t n = 0;
        rc = run_column(&conditions[i], &d, FIG_SENSOR, &x, &n, &st);
        m->rig_rms[i][r] = st.rms;
        if (rc == CF_OK && r == RIG) {
            row[C_SENSOR_RMS] = st.rms;
            row[C_SENSOR_PEAK] = st.peak;
            row[C_SENSOR_KURTOSIS] = st.kurtosis;
            for (size_t j = 0; j < (size_t)(TRACE * FS) && j < n && j < traces->rows; j++)
                traces->v[j * (size_t)traces->cols + (size_t)i + 1] = x[j];
        }
        if (rc == CF_OK && r == RIG && i == REFERENCE) {
            m->signal = x;
            m->samples = n;
            x = NULL;
        }
        free(x);
    }
    return rc;
}

/* The trace table's time column, filled once; the cases fill the others. */
static int trace_times(fig_table *traces)
{
    double row[1 + N_CONDITIONS] = {0.0};
    int rc = CF_OK;
    for (size_t j = 0; rc == CF_OK && j < (size_t)(TRACE * FS); j++) {
        row[0] = (double)j / FS;
        rc = fig_table_add(traces, row);
    }
    return rc;
}

/* Each case relative to 1800 r/min, 500 N: ours, the paper's midpoints,
 * and the band of the sensor's over the housings, each housing relative to
 * itself at the reference. */
static void relate(fig_table *cases, const measured *m)
{
    const double *ref = cases->v + REFERENCE * (size_t)C_COLS;
    double paper_ref = ref[C_PAPER_LOW] + ref[C_PAPER_HIGH];
    for (size_t i = 0; i < cases->rows; i++) {
        double *row = cases->v + i * (size_t)C_COLS;
        row[C_RMS_REL] = row[C_RMS] / ref[C_RMS];
        row[C_PEAK_REL] = row[C_PEAK] / ref[C_PEAK];
        row[C_PAPER_REL] = (row[C_PAPER_LOW] + row[C_PAPER_HIGH]) / paper_ref;
        row[C_SENSOR_REL] = row[C_SENSOR_RMS] / ref[C_SENSOR_RMS];
        row[C_BAND_LOW] = INFINITY;
        row[C_BAND_HIGH] = 0.0;
        for (int r = 0; r < N_RIGS; r++) {
            double rel = m->rig_rms[i][r] / m->rig_rms[REFERENCE][r];
            row[C_BAND_LOW] = fmin(row[C_BAND_LOW], rel);
            row[C_BAND_HIGH] = fmax(row[C_BAND_HIGH], rel);
        }
    }
}

/* BPFO of the paper's bearing at 1800 r/min, Hz. */
static int reference_bpfo(double *hz)
{
    cf_bearing *b = NULL;
    fig_case c = case_of(&conditions[REFERENCE]);
    int rc = cf_bearing_create(&b);
    if (rc == CF_OK)
        rc = cf_bearing_set(b, CF_PARAM_DAMAGE_WIDTH, c.damage_width);
    if (rc == CF_OK)
        rc = cf_geom_frequency(b, CF_FREQ_BPFO, c.rpm * FIG_RPM, hz);
    cf_bearing_free(b);
    return rc;
}

/* The envelope spectrum (Hann) of the rig's sensor at the reference, up
 * to ENVELOPE_TOP, as rows (f_hz, amplitude_m_s2) of env. */
static int envelope_of(const measured *m, fig_table *env)
{
    size_t n = m->samples, bins = n / 2 + 1;
    cf_fft *plan = NULL;
    double *amp = malloc(bins * sizeof *amp), *freq = malloc(bins * sizeof *freq);
    int rc = amp && freq ? cf_fft_create(n, &plan) : CF_ENOMEM;
    if (rc == CF_OK)
        rc = cf_spectrum_envelope(plan, m->signal, n, CF_WINDOW_HANN, amp, bins);
    if (rc == CF_OK)
        rc = cf_spectrum_frequencies(n, FS, freq, bins);
    for (size_t k = 0; rc == CF_OK && k < bins && freq[k] <= ENVELOPE_TOP; k++)
        rc = fig_table_add(env, (double[]){freq[k], amp[k]});
    cf_fft_free(plan);
    free(amp);
    free(freq);
    return rc;
}

/* The envelope spectrum's largest line, and the BPFO multiples marked. */
static int plot_envelope(const fig_out *o, const fig_table *env, double bpfo)
{
    size_t top = 1;
    for (size_t k = 1; k < env->rows; k++)
        if (fig_at(env, k, 1) > fig_at(env, top, 1))
            top = k;
    FILE *gp = fig_plot_open(o, "fig15_16_envelope", 1600, 600);
    if (!gp)
        return CF_EINVAL;
    fprintf(gp, "set title 'Envelope spectrum of the sensor on the rig''s housing, 1800 r/min, "
                "500 N, w_d = 0.59 mm, 1 s: largest line %.1f Hz, BPFO %.1f Hz'\n"
                "set xlabel 'frequency (Hz)'\nset ylabel 'envelope amplitude (m/s^2)'\n"
                "set xrange [0:%.0f]\nunset key\n",
            fig_at(env, top, 0), bpfo, ENVELOPE_TOP);
    for (int h = 1; h * bpfo < ENVELOPE_TOP; h++)
        fprintf(gp, "set arrow from %.4f, graph 0 to %.4f, graph 1 nohead dt 2 lc rgb '#c04040'\n"
                    "set label '%d BPFO' at %.4f, graph 0.97 offset 0.5,0 tc rgb '#c04040'\n",
                h * bpfo, h * bpfo, h, h * bpfo);
    fprintf(gp, "plot 'fig15_16_envelope.csv' skip 1 using 1:2 with lines lw 1.2 "
                "lc rgb '#3060b0'\n");
    return fig_plot_close(o, gp, "fig15_16_envelope");
}

/* Traces of the conditions which[0 .. count-1], one panel each. */
static int plot_traces(const fig_out *o, const char *stem, const char *title,
                       const int *which, int count, const fig_table *cases)
{
    double top = 0.0; /* one scale for the panels, so that they compare */
    for (int w = 0; w < count; w++)
        top = fmax(top, 1.1 * fig_at(cases, (size_t)which[w], C_SENSOR_PEAK));
    FILE *gp = fig_plot_open(o, stem, 1600, 300 * count + 100);
    if (!gp)
        return CF_EINVAL;
    fprintf(gp, "set multiplot layout %d,1 title '%s'\nset xlabel 'time after %.1f s (s)'\n"
                "set ylabel 'sensor (m/s^2)'\nunset key\nset yrange [%.1f:%.1f]\n",
            count, title, T_SKIP, -top, top);
    for (int w = 0; w < count; w++) {
        int i = which[w];
        fprintf(gp,
                "set title '%.0f r/min, F_r = %.0f N: sensor rms %.2f, peak %.2f m/s^2 (bare "
                "ring a_y rms %.1f; the paper measured %.2f-%.2f \"mm/s^2\")'\n"
                "plot 'fig15_16_traces.csv' skip 1 using 1:%d with lines lw 0.8 lc rgb "
                "'#3060b0'\n",
                conditions[i].rpm, conditions[i].load, fig_at(cases, (size_t)i, C_SENSOR_RMS),
                fig_at(cases, (size_t)i, C_SENSOR_PEAK), fig_at(cases, (size_t)i, C_RMS),
                conditions[i].paper_low, conditions[i].paper_high, i + 2);
    }
    fprintf(gp, "unset multiplot\n");
    return fig_plot_close(o, gp, stem);
}

/* One panel of the summary: the rows `every` of the cases against column
 * x_col (radial load 2 or speed 1), sorted by gnuplot. */
static void summary_panel(FILE *gp, const char *every, int x_col)
{
    fprintf(gp,
            "plot 'fig15_16_cases.csv' skip 1 every %s using %d:15:16:17 with yerrorbars "
            "pt 0 lw 2 lc rgb '#90a8d8' title 'sensor: range over the housings', '' skip 1 "
            "every %s using %d:15 smooth unique with linespoints pt 7 lw 2 lc rgb '#3060b0' "
            "title 'sensor on the rig: rms', '' skip 1 every %s using %d:12 smooth unique "
            "with linespoints pt 5 lw 1 lc rgb '#808080' title 'bare ring a_y: rms', '' "
            "skip 1 every %s using %d:14 smooth unique with linespoints pt 9 lw 2 dt 2 "
            "lc rgb '#c04040' title 'paper: measured'\n",
            every, x_col, every, x_col, every, x_col, every, x_col);
}

/* Relative vibration against load (rows 0-2) and speed (rows 2-4). */
static int plot_summary(const fig_out *o)
{
    FILE *gp = fig_plot_open(o, "fig15_16_summary", 1600, 700);
    if (!gp)
        return CF_EINVAL;
    fprintf(gp, "set multiplot layout 1,2 title 'Table 3: vibration relative to 1800 r/min "
                "and 500 N (Table 1 bearing, w_d = 0.59 mm): the sensor on a housing, the "
                "bare ring, and the paper''s measurements (midpoints of its ranges)'\n"
                "set ylabel 'rms relative to 1800 r/min, 500 N'\nset key top left\n"
                "set logscale y\nset yrange [0.5:20]\n"
                "set title 'against radial load, 1800 r/min'\nset xlabel 'radial load F_r (N)'\n");
    summary_panel(gp, "::0::2", 2);
    fprintf(gp, "set title 'against speed, 500 N'\nset xlabel 'shaft speed (r/min)'\n");
    summary_panel(gp, "::2::4", 1);
    fprintf(gp, "unset multiplot\n");
    return fig_plot_close(o, gp, "fig15_16_summary");
}

static int draw(const fig_out *o, const fig_table *cases, const fig_table *env, double bpfo)
{
    static const int by_load[] = {0, 2, 1}, by_speed[] = {2, 3, 4};
    int rc = plot_traces(o, "fig15_load", "Fig. 15: the sensor on the housing at 1800 r/min "
                                          "against radial load, w_d = 0.59 mm, N = 10",
                         by_load, 3, cases);
    if (rc == CF_OK)
        rc = plot_traces(o, "fig16_speed", "Fig. 16: the sensor on the housing at 500 N "
                                           "against speed, w_d = 0.59 mm, N = 10",
                         by_speed, 3, cases);
    if (rc == CF_OK)
        rc = plot_summary(o);
    return rc == CF_OK ? plot_envelope(o, env, bpfo) : rc;
}

/* Every condition, bare and on the rigs, into cases and traces. */
static int run_all(const fig_out *o, fig_table *cases, fig_table *traces, measured *m)
{
    int rc = trace_times(traces);
    for (int i = 0; rc == CF_OK && i < N_CONDITIONS; i++) {
        double row[C_COLS] = {0.0};
        rc = fig_check(o, run_bare(i, row), "simulation");
        if (rc == CF_OK)
            rc = fig_check(o, run_rigs(i, row, traces, m), "simulation");
        if (rc == CF_OK)
            rc = fig_table_add(cases, row);
    }
    if (rc == CF_OK)
        relate(cases, m);
    return rc;
}

static int write_tables(const fig_out *o, const fig_table *cases, const fig_table *traces,
                        const fig_table *env)
{
    int rc = fig_write_csv(o, "fig15_16_cases.csv", CASES_HEADER, cases);
    if (rc == CF_OK)
        rc = fig_write_csv(o, "fig15_16_traces.csv",
                           "t_s,sensor_1800_300_m_s2,sensor_1800_800_m_s2,"
                           "sensor_1800_500_m_s2,sensor_3000_500_m_s2,sensor_8000_500_m_s2",
                           traces);
    return rc == CF_OK ? fig_write_csv(o, "fig15_16_envelope.csv", "f_hz,amplitude_m_s2", env)
                       : rc;
}

static void report(const fig_table *cases)
{
    for (size_t i = 0; i < cases->rows; i++)
        printf("fig_speed_load: %4.0f r/min, %3.0f N: ring rms %.2f, peak %.2f m/s^2; sensor "
               "rms %.3f, peak %.3f m/s^2; relative: ring %.3f, sensor %.3f [%.3f, %.3f], "
               "paper %.3f\n",
               fig_at(cases, i, C_RPM), fig_at(cases, i, C_LOAD), fig_at(cases, i, C_RMS),
               fig_at(cases, i, C_PEAK), fig_at(cases, i, C_SENSOR_RMS),
               fig_at(cases, i, C_SENSOR_PEAK), fig_at(cases, i, C_RMS_REL),
               fig_at(cases, i, C_SENSOR_REL), fig_at(cases, i, C_BAND_LOW),
               fig_at(cases, i, C_BAND_HIGH), fig_at(cases, i, C_PAPER_REL));
}

int main(int argc, char **argv)
{
    fig_out o;
    fig_table cases, traces, env;
    measured m = {{{0.0}}, NULL, 0};
    double bpfo = 0.0;
    fig_table_init(&cases, C_COLS);
    fig_table_init(&traces, 1 + N_CONDITIONS);
    fig_table_init(&env, 2);
    int rc = fig_start(argc, argv, &o);
    if (rc == CF_OK)
        rc = run_all(&o, &cases, &traces, &m);
    if (rc == CF_OK)
        rc = fig_check(&o, envelope_of(&m, &env), "envelope spectrum");
    if (rc == CF_OK)
        rc = fig_check(&o, reference_bpfo(&bpfo), "BPFO");
    if (rc == CF_OK)
        rc = write_tables(&o, &cases, &traces, &env);
    if (rc == CF_OK)
        rc = draw(&o, &cases, &env, bpfo);
    if (rc == CF_OK)
        report(&cases);
    free(m.signal);
    fig_table_free(&cases);
    fig_table_free(&traces);
    fig_table_free(&env);
    return fig_exit(rc);
}
