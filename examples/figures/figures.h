/*
 * figures.h - what the figure drivers of examples/figures/ share: the
 * paper's operating cases, simulations collected into tables of samples,
 * CSV files with a header, gnuplot scripts (run when gnuplot is installed),
 * Poincare sections (ball 0 entering the damaged recess) and the 0-1 test.
 *
 * Each fig_*.c draws one group of the paper's figures into the directory
 * given as its only argument; `make figures` runs them all into
 * docs/figures/ (docs/figures/README.md lists what each one makes).
 * Everything is SI in the tables and the CSV files, whose headers carry the
 * units (t_s, x_m ...); the gnuplot scripts scale to the plotted units.
 */
#ifndef CAGEFREE_FIGURES_H
#define CAGEFREE_FIGURES_H

#include <stddef.h>
#include <stdio.h>

#include "cagefree/cagefree.h"

#define FIG_PI 3.14159265358979323846
#define FIG_RPM (2.0 * FIG_PI / 60.0) /* rad/s per r/min */

/* Columns of a recorded sample (CF_SAMPLE_FIELDS of them, simulation.h). */
enum { FIG_T = 0, FIG_X, FIG_Y, FIG_Z, FIG_VX, FIG_VY, FIG_VZ, FIG_AX, FIG_AY, FIG_AZ };
/* And of a measured one (CF_MEASURED_FIELDS): the housing's, the sensor's. */
enum { FIG_HX = CF_SAMPLE_FIELDS, FIG_HY, FIG_HAX, FIG_HAY, FIG_SENSOR };

/* One operating case: the bearing, the shaft speed and the radial load. */
typedef struct fig_case {
    int balls;           /* N */
    double damage_width; /* w_d, m */
    double rpm;          /* shaft speed, r/min */
    double radial_load;  /* F_r, N */
} fig_case;

/* The paper's scenario: Table 1 (N = 10), w_d = 0.59 mm, 1800 r/min, 500 N. */
fig_case fig_paper_case(void);

/* A growing table of rows of `cols` doubles. */
typedef struct fig_table {
    double *v;
    size_t rows, cap;
    int cols;
} fig_table;

void fig_table_init(fig_table *t, int cols);
void fig_table_free(fig_table *t);
/* Append one row of t->cols values. @return CF_OK or CF_ENOMEM. */
int fig_table_add(fig_table *t, const double *row);
/* Value of column @p col in row @p row. */
double fig_at(const fig_table *t, size_t row, int col);
/* Append to @p dst (dst->cols columns, numbered cols[] in @p src) the rows
 * first .. first + count - 1 of src (fewer where src ends). */
int fig_select(const fig_table *src, const int *cols, size_t first, size_t count,
               fig_table *dst);
/* The first row whose time (column FIG_T) is >= @p time; rows when none. */
size_t fig_row_at(const fig_table *t, double time);
/* The largest |value| of column @p col over rows first .. first + count - 1. */
double fig_peak(const fig_table *t, int col, size_t first, size_t count);
/* A freshly allocated copy of column @p col (NULL when out of memory). */
double *fig_column(const fig_table *t, int col);

/* Columns a run appends to each sample, read from the simulation at the
 * sample's time. */
typedef struct fig_probe {
    int cols;
    int (*fn)(const cf_sim *s, double *extra, void *user);
    void *user;
} fig_probe;

/* What a run counted, for titles and tables. */
typedef struct fig_summary {
    double collisions; /* ball-ball contacts begun */
    double min_gap;    /* smallest ball-ball gap at an accepted step, m */
} fig_summary;

/* The smallest surface gap between neighbours of all @p balls now, m. */
int fig_smallest_gap(const cf_sim *s, int balls, double *gap);

/* What to record of a run. */
typedef struct fig_run {
    double t_skip;          /* transient left out, s */
    double t_end;           /* s */
    double fs;              /* sample rate, Hz: samples at k / fs */
    const fig_probe *probe; /* NULL: the ring's samples only */
    cf_event_fn on_event;   /* NULL: none */
    void *event_user;
    fig_summary *summary;   /* NULL, or filled at the end of the run */
} fig_run;

/*
 * Simulate a case with the library's default options (DOPRI5) and append
 * every sample in [t_skip, t_end] to @p out, whose cols must be
 * CF_SAMPLE_FIELDS plus the probe's.
 */
int fig_simulate(const fig_case *c, const fig_run *r, fig_table *out);

/* A run's options beyond the case. */
typedef struct fig_options {
    const cf_sim_def *def; /* the options, the case's speed and load set over them */
    int measured;          /* 1: measured samples (cf_sim_record_measured) */
} fig_options;

/* fig_simulate with these options; out's cols CF_MEASURED_FIELDS plus the
 * probe's when measured. */
int fig_simulate_with(const fig_case *c, const fig_run *r, const fig_options *o,
                      fig_table *out);

/* Columns a section row adds to the sample layout. */
enum {
    FIG_COLLISIONS = CF_SAMPLE_FIELDS, /* ball-ball collisions so far */
    FIG_GAP_NOW,                       /* smallest ball-ball gap at the crossing, m */
    FIG_SECTION_COLS
};

/*
 * A Poincare section of the autonomous flow: the ring's state each time
 * ball 0 enters the damaged recess (once a cage revolution or so), @p points
 * of them after a transient of @p t_skip s, into @p out (FIG_SECTION_COLS).
 */
int fig_ball_section(const fig_case *c, double t_skip, size_t points, fig_table *out);

/* The 0-1 test's K (100 values of c, a fixed seed) of column @p col. */
int fig_zero_one_column(const fig_table *t, int col, double *k);

/*
 * The 0-1 test on a coarse resampling of column @p col, as Gottwald and
 * Melbourne advise for a continuous signal: every lag-th sample, lag the
 * first minimum of the column's autocovariance. @p lag and @p n receive the
 * lag (samples) and the points tested. CF_ENOROOT when the autocovariance
 * has no minimum before half the record.
 */
int fig_zero_one_coarse(const fig_table *t, int col, size_t *lag, size_t *n, double *k);

/* Where the figures go, and whether gnuplot is there to draw them. */
typedef struct fig_out {
    const char *prog; /* the driver's name, for messages */
    const char *dir;
    int gnuplot;
} fig_out;

/* Read the output directory from the command line; CF_EINVAL on misuse. */
int fig_start(int argc, char **argv, fig_out *out);

/* Report a failed step on stderr and return @p status (0 passes through). */
int fig_check(const fig_out *o, int status, const char *what);

/* The exit status of a driver whose last status is @p status. */
int fig_exit(int status);

/* Write a table, all its rows, as dir/name with the header line. */
int fig_write_csv(const fig_out *o, const char *name, const char *header, const fig_table *t);

/*
 * Open dir/<stem>.gp with the common preamble written (width x height
 * pixels into <stem>.png with pngcairo, or into <stem>.svg when the
 * variable svg is set: `gnuplot -e svg=1`; comma-separated data, a grid);
 * the driver writes the plot commands, then fig_plot_close draws both.
 */
FILE *fig_plot_open(const fig_out *o, const char *stem, int width, int height);

/* Close the script and run gnuplot on it in dir, for the PNG and the SVG,
 * or say it was not run. */
int fig_plot_close(const fig_out *o, FILE *gp, const char *stem);

#endif /* CAGEFREE_FIGURES_H */
