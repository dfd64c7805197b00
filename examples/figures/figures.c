/*
 * figures.c - the helpers every figure driver uses (figures.h): cases and
 * their simulations, sample tables, CSV and gnuplot output, Poincare
 * sections and the 0-1 test.
 */
#include "figures.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CHUNK 4096 /* samples per cf_sim_record call when nothing is probed */
#define ZERO_ONE_C 100 /* Gottwald and Melbourne's number of values of c */
#define ZERO_ONE_SEED 20090101u /* any fixed seed: the same K every run */

/* ------------------------------------------------------------- cases */

fig_case fig_paper_case(void)
{
    fig_case c = {10, 0.59e-3, 1800.0, 500.0};
    return c;
}

/* The bearing of a case: the library's defaults with N and w_d set. */
static int case_bearing(const fig_case *c, cf_bearing **out)
{
    cf_bearing *b = NULL;
    int rc = cf_bearing_create(&b);
    if (rc == CF_OK)
        rc = cf_bearing_set(b, CF_PARAM_BALL_COUNT, c->balls);
    if (rc == CF_OK)
        rc = cf_bearing_set(b, CF_PARAM_DAMAGE_WIDTH, c->damage_width);
    if (rc != CF_OK) {
        cf_bearing_free(b);
        b = NULL;
    }
    *out = b;
    return rc;
}

/* ------------------------------------------------------------ tables */

void fig_table_init(fig_table *t, int cols)
{
    t->v = NULL;
    t->rows = t->cap = 0;
    t->cols = cols;
}

void fig_table_free(fig_table *t)
{
    free(t->v);
    fig_table_init(t, t->cols);
}

int fig_table_add(fig_table *t, const double *row)
{
    if (t->rows == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 1024;
        double *v = realloc(t->v, cap * (size_t)t->cols * sizeof *v);
        if (!v)
            return CF_ENOMEM;
        t->v = v;
        t->cap = cap;
    }
    memcpy(t->v + t->rows * (size_t)t->cols, row, (size_t)t->cols * sizeof *row);
    t->rows++;
    return CF_OK;
}

double fig_at(const fig_table *t, size_t row, int col)
{
    return t->v[row * (size_t)t->cols + (size_t)col];
}

int fig_select(const fig_table *src, const int *cols, size_t first, size_t count,
               fig_table *dst)
{
    double row[64];
    if (dst->cols > (int)(sizeof row / sizeof *row))
        return CF_EINVAL;
    int rc = CF_OK;
    for (size_t i = first; rc == CF_OK && i < src->rows && i - first < count; i++) {
        for (int j = 0; j < dst->cols; j++)
            row[j] = fig_at(src, i, cols[j]);
        rc = fig_table_add(dst, row);
    }
    return rc;
}

size_t fig_row_at(const fig_table *t, double time)
{
    size_t i = 0;
    while (i < t->rows && fig_at(t, i, FIG_T) < time)
        i++;
    return i;
}

double fig_peak(const fig_table *t, int col, size_t first, size_t count)
{
    double peak = 0.0;
    for (size_t i = first; i < t->rows && i - first < count; i++)
        peak = fmax(peak, fabs(fig_at(t, i, col)));
    return peak;
}

double *fig_column(const fig_table *t, int col)
{
    double *x = malloc((t->rows ? t->rows : 1) * sizeof *x);
    for (size_t i = 0; x && i < t->rows; i++)
        x[i] = fig_at(t, i, col);
    return x;
}

/* -------------------------------------------------------- simulations */

/* The ring's samples under the library's default options. */
static const fig_options library_defaults = {NULL, 0};

static int new_sim(const fig_case *c, const fig_run *r, const fig_options *o, cf_sim **out)
{
    cf_bearing *b = NULL;
    cf_sim *s = NULL;
    int rc = case_bearing(c, &b);
    if (rc == CF_OK)
        rc = o->def ? cf_sim_create_from(b, o->def, &s) : cf_sim_create(b, &s);
    cf_bearing_free(b);
    if (rc == CF_OK)
        rc = cf_sim_set(s, CF_SIM_SHAFT_SPEED, c->rpm * FIG_RPM);
    if (rc == CF_OK)
        rc = cf_sim_set(s, CF_SIM_RADIAL_LOAD, c->radial_load);
    if (rc == CF_OK && r->on_event)
        rc = cf_sim_set_event_callback(s, r->on_event, r->event_user);
    if (rc != CF_OK) {
        cf_sim_free(s);
        s = NULL;
    }
    *out = s;
    return rc;
}

/* Append n recorded samples, each followed by the probe's columns (read
 * now, which is the time of the only sample when a probe is set). */
static int sample_width(const fig_options *o)
{
    return o->measured ? CF_MEASURED_FIELDS : CF_SAMPLE_FIELDS;
}

static int keep(const cf_sim *s, const fig_run *r, const fig_options *o, const double *buf,
                size_t n, fig_table *out)
{
    double row[64];
    int extra = r->probe ? r->probe->cols : 0, width = sample_width(o);
    if (width + extra > (int)(sizeof row / sizeof *row) || out->cols != width + extra)
        return CF_EINVAL;
    for (size_t k = 0; k < n; k++) {
        memcpy(row, buf + k * (size_t)width, sizeof(double) * (size_t)width);
        int rc = extra ? r->probe->fn(s, row + width, r->probe->user) : CF_OK;
        if (rc == CF_OK)
            rc = fig_table_add(out, row);
        if (rc != CF_OK)
            return rc;
    }
    return CF_OK;
}

/* Record to t_end in chunks (of one sample when probing, so that the
 * simulation stands at the sample's time); CF_EBUFSIZE says a chunk is
 * full. */
static int record(cf_sim *s, const fig_run *r, const fig_options *o, fig_table *out)
{
    size_t chunk = r->probe ? 1 : CHUNK, n = 0;
    double *buf = malloc(chunk * (size_t)sample_width(o) * sizeof *buf);
    int rc = buf ? CF_EBUFSIZE : CF_ENOMEM;
    while (rc == CF_EBUFSIZE) {
        rc = o->measured ? cf_sim_record_measured(s, r->t_end, r->fs, buf, chunk, &n)
                         : cf_sim_record(s, r->t_end, r->fs, buf, chunk, &n);
        int kept = keep(s, r, o, buf, n, out);
        if (kept != CF_OK)
            rc = kept;
    }
    free(buf);
    return rc;
}

static int summarise(const cf_sim *s, fig_summary *sum)
{
    int rc = cf_sim_stat(s, CF_STAT_COLLISIONS, &sum->collisions);
    return rc == CF_OK ? cf_sim_stat(s, CF_STAT_MIN_GAP, &sum->min_gap) : rc;
}

int fig_simulate_with(const fig_case *c, const fig_run *r, const fig_options *o,
                      fig_table *out)
{
    cf_sim *s = NULL;
    int rc = new_sim(c, r, o, &s);
    if (rc == CF_OK)
        rc = cf_sim_advance(s, r->t_skip);
    if (rc == CF_OK)
        rc = record(s, r, o, out);
    if (rc == CF_OK && r->summary)
        rc = summarise(s, r->summary);
    cf_sim_free(s);
    return rc;
}

int fig_simulate(const fig_case *c, const fig_run *r, fig_table *out)
{
    return fig_simulate_with(c, r, &library_defaults, out);
}

/* Stops the run each time ball 0 enters the damaged recess (psi_1). */
static int ball0_enters(const cf_event *e, void *user)
{
    (void)user;
    return e->type == CF_EVENT_RECESS_ENTER && e->ball == 0;
}

/* Where ball 0 enters the damaged recess: psi_1 (rad) and the pitch radius
 * r_m (m) that turns its orbital speed into an angular one. */
typedef struct entry_plane {
    double psi1, pitch_r;
    int balls;
} entry_plane;

static int entry_plane_of(const fig_case *c, entry_plane *p)
{
    cf_bearing *b = NULL;
    double psi[4] = {0.0}, d_m = 0.0;
    int rc = case_bearing(c, &b);
    if (rc == CF_OK)
        rc = cf_geom_boundaries(b, psi);
    if (rc == CF_OK)
        rc = cf_bearing_get(b, CF_PARAM_PITCH_DIAMETER, &d_m);
    cf_bearing_free(b);
    p->psi1 = psi[0];
    p->pitch_r = 0.5 * d_m;
    p->balls = c->balls;
    return rc;
}

int fig_smallest_gap(const cf_sim *s, int balls, double *gap)
{
    int rc = CF_OK;
    *gap = INFINITY;
    for (int j = 0; rc == CF_OK && j < balls; j++) {
        double g = 0.0;
        rc = cf_sim_ball(s, j, CF_BALL_GAP, &g);
        *gap = fmin(*gap, g);
    }
    return rc;
}

/*
 * One row: the ring's state where ball 0 crosses psi_1. The run stops at the
 * step that reports the entry, which can end up to one step past the
 * crossing (see docs/paper-comparison.md), so the state is carried back by a
 * second-order Taylor step over dt = (phi_0 - psi_1) / phi_0': the error is
 * of order jerk dt^3 / 6 in the displacement, jerk dt^2 / 2 in the velocity.
 */
static int keep_entry(const cf_sim *s, const entry_plane *p, fig_table *out)
{
    double ring[9], t, angle, speed, row[FIG_SECTION_COLS];
    int rc = cf_sim_stat(s, CF_STAT_TIME, &t);
    if (rc == CF_OK)
        rc = cf_sim_ring(s, ring);
    if (rc == CF_OK)
        rc = cf_sim_ball(s, 0, CF_BALL_ANGLE, &angle);
    if (rc == CF_OK)
        rc = cf_sim_ball(s, 0, CF_BALL_SPEED, &speed);
    if (rc == CF_OK)
        rc = cf_sim_stat(s, CF_STAT_COLLISIONS, &row[FIG_COLLISIONS]);
    if (rc == CF_OK)
        rc = fig_smallest_gap(s, p->balls, &row[FIG_GAP_NOW]);
    if (rc != CF_OK)
        return rc;
    double past = remainder(angle - p->psi1, 2.0 * FIG_PI);
    double dt = speed > 0.0 ? past * p->pitch_r / speed : 0.0;
    row[FIG_T] = t - dt;
    for (int i = 0; i < 3; i++) {
        row[FIG_X + i] = ring[i] - dt * ring[3 + i] + 0.5 * dt * dt * ring[6 + i];
        row[FIG_VX + i] = ring[3 + i] - dt * ring[6 + i];
        row[FIG_AX + i] = ring[6 + i];
    }
    return fig_table_add(out, row);
}

int fig_ball_section(const fig_case *c, double t_skip, size_t points, fig_table *out)
{
    fig_run r = {t_skip, 0.0, 0.0, NULL, ball0_enters, NULL, NULL};
    entry_plane plane;
    cf_sim *s = NULL;
    int rc = entry_plane_of(c, &plane);
    if (rc == CF_OK)
        rc = new_sim(c, &r, &library_defaults, &s);
    size_t first = out->rows;
    /* the run stops at every entry; entries before t_skip are not kept */
    while (rc == CF_OK || rc == CF_ESTOPPED) {
        double t = 0.0;
        cf_sim_stat(s, CF_STAT_TIME, &t);
        if (rc == CF_ESTOPPED && t >= t_skip && (rc = keep_entry(s, &plane, out)) != CF_OK)
            break;
        if (out->rows - first == points) {
            rc = CF_OK;
            break;
        }
        rc = cf_sim_advance(s, t + 1.0);
    }
    cf_sim_free(s);
    return rc;
}

/* -------------------------------------------------------------- chaos */

static int zero_one(const double *x, size_t n, double *k)
{
    size_t len = CF_CHAOS_ZERO_ONE_WORK(n, ZERO_ONE_C);
    double *work = malloc(len * sizeof *work);
    if (!work)
        return CF_ENOMEM;
    int rc = cf_chaos_zero_one(x, n, ZERO_ONE_C, ZERO_ONE_SEED, work, len, k);
    free(work);
    return rc;
}

int fig_zero_one_column(const fig_table *t, int col, double *k)
{
    double *x = fig_column(t, col);
    int rc = x ? zero_one(x, t->rows, k) : CF_ENOMEM;
    free(x);
    return rc;
}

/* The autocovariance of x (mean removed) at one lag. */
static double autocovariance(const double *x, size_t n, double mean, size_t lag)
{
    double sum = 0.0;
    for (size_t i = 0; i + lag < n; i++)
        sum += (x[i] - mean) * (x[i + lag] - mean);
    return sum / (double)(n - lag);
}

/* The lag of the first local minimum of the autocovariance, samples; 0 when
 * it falls no lower before n/2. */
static size_t first_minimum(const double *x, size_t n)
{
    double mean = 0.0;
    for (size_t i = 0; i < n; i++)
        mean += x[i];
    mean /= (double)n;
    double prev = autocovariance(x, n, mean, 0);
    for (size_t lag = 1; lag < n / 2; lag++) {
        double r = autocovariance(x, n, mean, lag);
        if (r > prev)
            return lag - 1;
        prev = r;
    }
    return 0;
}

int fig_zero_one_coarse(const fig_table *t, int col, size_t *lag, size_t *n, double *k)
{
    double *x = fig_column(t, col);
    if (!x)
        return CF_ENOMEM;
    size_t step = first_minimum(x, t->rows), m = 0;
    int rc = step > 0 ? CF_OK : CF_ENOROOT;
    for (size_t i = 0; rc == CF_OK && i < t->rows; i += step)
        x[m++] = x[i];
    if (rc == CF_OK)
        rc = zero_one(x, m, k);
    free(x);
    if (rc == CF_OK) {
        *lag = step;
        *n = m;
    }
    return rc;
}

/* ------------------------------------------------------------- output */

int fig_start(int argc, char **argv, fig_out *out)
{
    const char *prog = argc > 0 ? strrchr(argv[0], '/') : NULL;
    out->prog = prog ? prog + 1 : argc > 0 ? argv[0] : "figure";
    /* the directory is quoted for the shell that runs gnuplot */
    if (argc != 2 || strchr(argv[1], '\'')) {
        fprintf(stderr, "usage: %s OUTPUT_DIR (no single quote in it)\n", out->prog);
        return CF_EINVAL;
    }
    out->dir = argv[1];
    out->gnuplot = system("command -v gnuplot >/dev/null 2>&1") == 0;
    return CF_OK;
}

int fig_check(const fig_out *o, int status, const char *what)
{
    if (status != CF_OK)
        fprintf(stderr, "%s: %s: %s\n", o->prog, what, cf_strerror(status));
    return status;
}

int fig_exit(int status) { return status == CF_OK ? EXIT_SUCCESS : EXIT_FAILURE; }

static FILE *open_in_dir(const fig_out *o, const char *name)
{
    char path[4096];
    if (snprintf(path, sizeof path, "%s/%s", o->dir, name) >= (int)sizeof path)
        return NULL;
    FILE *f = fopen(path, "w");
    if (!f)
        fprintf(stderr, "%s: cannot write %s\n", o->prog, path);
    return f;
}

/* Close a written file; a failed write or close is an error. */
static int close_file(const fig_out *o, FILE *f, const char *name)
{
    int bad = ferror(f);
    bad |= fclose(f) != 0;
    if (bad)
        fprintf(stderr, "%s: error writing %s/%s\n", o->prog, o->dir, name);
    return bad ? CF_EINVAL : CF_OK;
}

int fig_write_csv(const fig_out *o, const char *name, const char *header, const fig_table *t)
{
    FILE *f = open_in_dir(o, name);
    if (!f)
        return CF_EINVAL;
    fprintf(f, "%s\n", header);
    for (size_t i = 0; i < t->rows; i++)
        for (int j = 0; j < t->cols; j++)
            fprintf(f, "%.9g%c", fig_at(t, i, j), j + 1 < t->cols ? ',' : '\n');
    return close_file(o, f, name);
}

FILE *fig_plot_open(const fig_out *o, const char *stem, int width, int height)
{
    char name[256];
    snprintf(name, sizeof name, "%s.gp", stem);
    FILE *gp = open_in_dir(o, name);
    if (!gp)
        return NULL;
    fprintf(gp,
            "# %s: written by examples/figures/%s.c; in this directory, `gnuplot %s`\n"
            "# draws %s.png and `gnuplot -e svg=1 %s` draws %s.svg\n"
            "if (exists('svg')) {\n"
            "    set terminal svg size %d,%d dynamic enhanced font 'Sans,12' background rgb 'white'\n"
            "    set output '%s.svg'\n"
            "} else {\n"
            "    set terminal pngcairo size %d,%d enhanced font 'Sans,12'\n"
            "    set output '%s.png'\n"
            "}\n"
            "set datafile separator ','\n"
            "set grid\n"
            "set key box opaque\n",
            name, o->prog, name, stem, name, stem, width, height, stem, width, height, stem);
    return gp;
}

int fig_plot_close(const fig_out *o, FILE *gp, const char *stem)
{
    char name[256], cmd[4608];
    snprintf(name, sizeof name, "%s.gp", stem);
    int rc = close_file(o, gp, name);
    if (rc != CF_OK)
        return rc;
    if (!o->gnuplot) {
        printf("%s: gnuplot not found: wrote %s/%s, not %s.png or .svg\n", o->prog, o->dir,
               name, stem);
        return CF_OK;
    }
    snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot '%s' && gnuplot -e svg=1 '%s'", o->dir, name,
             name);
    if (system(cmd) != 0) {
        fprintf(stderr, "%s: gnuplot failed on %s/%s\n", o->prog, o->dir, name);
        return CF_EINVAL;
    }
    printf("%s: %s/%s.png, %s.svg\n", o->prog, o->dir, stem, stem);
    return CF_OK;
}
