/*
 * test_outline.c - the outline a ball feels (lib/model/outline.c): the mean
 * of each recess outline over a window of half length a, and the raceway
 * built on it (cfi_raceway_at, cfi_rolling_radius_slope).
 *
 * - The mean against an independent quadrature of the pointwise outline
 *   over [x - a, x + a]: Gauss-Legendre with 24 nodes on each piece between
 *   the outline's breaks (the tips, the slot's joins, the table's points),
 *   each piece mapped by the smoothstep s = lo + (hi - lo)(3u^2 - 2u^3),
 *   whose derivative vanishes at both ends and so turns the square root of
 *   a tip into a smooth integrand; each piece is cut in 8 equal parts, so
 *   that a tip just beyond a window's end, a branch point near the piece,
 *   does not slow the convergence. That is good to near the rounding of the
 *   closed forms, 1e-14 of b (2e-13 for the lens, whose arc and chord
 *   nearly cancel); 1e-12 of b is allowed.
 * - Its rate, by the fundamental theorem: d mean / dx =
 *   (W(x + a) - W(x - a)) / (2 a) (cfi_outline_mean_rate, which the rolling
 *   radius's slope uses), so |d mean / dx| <= b / (2 a), where
 *   the pointwise outline's rate is unbounded at the tips. Central
 *   differences of step 1e-9 m are compared with it to 1e-6 of b / a (their
 *   truncation, h^2 times the mean's third derivative, and rounding,
 *   1e-16 b / h, are far below that but where a window's end lies within
 *   1 um of a tip, whose square root the stencil then sees: those points are
 *   skipped).
 * - As a goes to 0 the mean goes to the outline, with the error a^2 W'' / 6
 *   of a box average; checked at the centre of the ellipse, where the series
 *   of b sqrt(1 - x^2 / l^2) gives the mean b (1 - a^2 / (6 l^2)) to within
 *   b a^4 / (40 l^4).
 * - The slope of the rolling radius (cfi_rolling_radius_slope, exact with
 *   a window) against central differences of the rolling radius in each
 *   region, read inside it and 0.01 rad past its ends: step 1e-8 rad, whose
 *   rounding (1e-16 of rho / 1e-8) and truncation away from the mean's
 *   kinks (points within 1e-6 rad of one are skipped) are below 1e-6 of the
 *   steepest slope, the bound.
 * - The raceway: continuous across psi_1 .. psi_4 with a window (the sink
 *   and the offset at psi_k +- 1e-12 rad differ by at most the bounded rate
 *   times the gap), where without one the offset's rate just inside psi_2
 *   is many times the window's bound.
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "model/geometry_internal.h"
#include "model/recess_table.h"

#define NODES 24
#define PARTS 8 /* equal parts of each piece */

/* Gauss-Legendre nodes and weights on [0, 1], by Newton's method on P_n. */
static void gauss_legendre(double *x, double *w)
{
    for (int i = 0; i < NODES; i++) {
        double z = cos(CFI_PI * (i + 0.75) / (NODES + 0.5)), dp = 0.0;
        for (int it = 0; it < 100; it++) {
            double p0 = 1.0, p1 = z;
            for (int k = 2; k <= NODES; k++) {
                double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = NODES * (z * p1 - p0) / (z * z - 1.0);
            double dz = p1 / dp;
            z -= dz;
            if (fabs(dz) < 1e-16)
                break;
        }
        x[i] = 0.5 * (1.0 - z);
        w[i] = 1.0 / ((1.0 - z * z) * dp * dp); /* the weight 2 / ..., halved for [0, 1] */
    }
}

/* The integral of the pointwise outline over [lo, hi], a piece with no
 * break inside. */
static double piece_integral(const cfi_recess *g, double lo, double hi)
{
    static double x[NODES], w[NODES];
    if (w[0] == 0.0)
        gauss_legendre(x, w);
    double sum = 0.0;
    for (int i = 0; i < NODES; i++) {
        double u = x[i], s = lo + (hi - lo) * u * u * (3.0 - 2.0 * u);
        sum += w[i] * cfi_outline_at(g, s) * 6.0 * u * (1.0 - u);
    }
    return sum * (hi - lo);
}

static int compare_doubles(const void *a, const void *b)
{
    double p = *(const double *)a, q = *(const double *)b;
    return (p > q) - (p < q);
}

/* The mean over [x - a, x + a] by quadrature, split at the breaks. */
static double quadrature_mean(const cfi_recess *g, double x, double a)
{
    double l = g->half_len, c = l - g->half_wid, cut[CF_RECESS_TABLE_MAX + 4];
    double from = fmax(x - a, -l), to = fmin(x + a, l);
    size_t n = 0;
    cut[n++] = from;
    cut[n++] = to;
    if (g->shape == CF_RECESS_SLOT) {
        cut[n++] = -c;
        cut[n++] = c;
    }
    for (size_t k = 0; g->shape == CF_RECESS_TABLE && k < g->table->n; k++)
        cut[n++] = g->table->x[k];
    qsort(cut, n, sizeof *cut, compare_doubles);
    double sum = 0.0;
    for (size_t k = 0; k + 1 < n; k++) {
        double lo = fmax(cut[k], from), hi = fmin(cut[k + 1], to);
        for (int part = 0; hi > lo && part < PARTS; part++)
            sum += piece_integral(g, lo + (hi - lo) * part / PARTS,
                                  lo + (hi - lo) * (part + 1) / PARTS);
    }
    return sum / (2.0 * a);
}

typedef struct outline_case {
    cf_bearing *b;
    cfi_recess g;
} outline_case;

/* The paper's bearing with the given outline; a table samples a bump
 * that is not any of the closed forms. */
static outline_case case_of(int shape)
{
    outline_case c;
    assert_int_equal(cf_bearing_create(&c.b), CF_OK);
    if (shape == CF_RECESS_TABLE) {
        double l = 5.75e-3, x[41], h[41];
        for (int k = 0; k <= 40; k++) {
            x[k] = -l + 2.0 * l * k / 40.0;
            double u = x[k] / l;
            h[k] = 1.75e-3 * (1.0 - u * u) * (1.0 + 0.3 * u);
            h[k] = fmin(h[k], 1.75e-3);
        }
        assert_int_equal(cf_bearing_set_recess_table(c.b, 41, x, h), CF_OK);
    }
    assert_int_equal(cf_bearing_set(c.b, CF_PARAM_RECESS_SHAPE, shape), CF_OK);
    c.g = cfi_recess_layout(c.b);
    cfi_recess_set_window(&c.g, 0.0); /* each test sets its own */
    return c;
}

static void test_mean_against_quadrature(void **state)
{
    (void)state;
    const double windows[] = {5e-5, 2e-4, 1e-3};
    for (int shape = CF_RECESS_ELLIPSE; shape <= CF_RECESS_TABLE; shape++) {
        outline_case c = case_of(shape);
        double l = c.g.half_len, b = c.g.half_wid, worst = 0.0;
        for (size_t i = 0; i < 3; i++) {
            double a = windows[i];
            cfi_recess_set_window(&c.g, a);
            for (int k = 0; k <= 400; k++) {
                double x = -l - 2.0 * a + (2.0 * l + 4.0 * a) * k / 400.0;
                double err = fabs(cfi_outline_mean(&c.g, x) - quadrature_mean(&c.g, x, a));
                worst = fmax(worst, err / b);
            }
        }
        print_message("shape %d: the mean within %.2g of b of the quadrature\n", shape, worst);
        assert_true(worst < 1e-12);
        cf_bearing_free(c.b);
    }
}

static void test_rate_is_bounded(void **state)
{
    (void)state;
    const double a = 2e-4, h = 1e-9;
    for (int shape = CF_RECESS_ELLIPSE; shape <= CF_RECESS_TABLE; shape++) {
        outline_case c = case_of(shape);
        cfi_recess_set_window(&c.g, a);
        double l = c.g.half_len, b = c.g.half_wid, steepest = 0.0;
        for (int k = 0; k <= 2000; k++) {
            double x = -l - 1.5 * a + (2.0 * l + 3.0 * a) * k / 2000.0;
            if (fabs(fabs(x + a) - l) < 1e-6 || fabs(fabs(x - a) - l) < 1e-6)
                continue; /* a tip within the stencil's reach of a window's end */
            double rate = (cfi_outline_mean(&c.g, x + h) - cfi_outline_mean(&c.g, x - h)) / (2 * h);
            assert_true(fabs(rate - cfi_outline_mean_rate(&c.g, x)) < 1e-6 * b / a);
            steepest = fmax(steepest, fabs(rate));
        }
        assert_true(steepest <= b / (2.0 * a) * (1.0 + 1e-6));
        cf_bearing_free(c.b);
    }
    /* the pointwise ellipse, 1 nm inside its tip: far steeper than that bound */
    outline_case c = case_of(CF_RECESS_ELLIPSE);
    double l = c.g.half_len, b = c.g.half_wid, x = -l + 1e-9;
    double pointwise = (cfi_outline_at(&c.g, x + 1e-10) - cfi_outline_at(&c.g, x)) / 1e-10;
    assert_true(pointwise > 100.0 * b / (2.0 * a));
    cf_bearing_free(c.b);
}

/* A box average of half length a is W + a^2 W'' / 6 + O(a^4): at the
 * ellipse's centre W'' = -b / l^2. */
static void test_small_window_limit(void **state)
{
    (void)state;
    outline_case c = case_of(CF_RECESS_ELLIPSE);
    double l = c.g.half_len, b = c.g.half_wid;
    for (double a = 1e-3; a >= 1e-5; a /= 10.0) {
        cfi_recess_set_window(&c.g, a);
        double expected = b * (1.0 - a * a / (6.0 * l * l)), got = cfi_outline_mean(&c.g, 0.0);
        /* the next term, -b a^4 / (40 l^4), is the gap, the one after it
         * (5/14)(a/l)^2 of that, with the rounding of the two areas (some
         * b l each) that the mean divides by 2 a */
        double rounding = 64.0 * DBL_EPSILON * b * l / (2.0 * a), u2 = (a / l) * (a / l);
        assert_true(fabs(got - expected) <= b * u2 * u2 / 40.0 * (1.0 + u2) + rounding);
    }
    cf_bearing_free(c.b);
}

/* With a window the offset and the sink are continuous at each boundary,
 * their jump across 2e-12 rad below the bounded rate's; the window reaches
 * the groove where w_d < a. */
static void test_raceway_continuous(void **state)
{
    (void)state;
    const double widths[] = {0.59e-3, 0.05e-3, 0.0};
    for (size_t i = 0; i < 3; i++) {
        outline_case c = case_of(CF_RECESS_ELLIPSE);
        assert_int_equal(cf_bearing_set(c.b, CF_PARAM_DAMAGE_WIDTH, widths[i]), CF_OK);
        c.g = cfi_recess_layout(c.b);
        assert_true(c.g.window == 2e-4); /* the bearing's default, in its layout */
        double bound = c.g.half_wid / (2.0 * 2e-4) * c.g.r_c; /* m of offset per rad */
        for (int k = 0; k < 4; k++) {
            double psi = c.g.centre + c.g.off[k], gap = 1e-12;
            cfi_raceway lo = cfi_raceway_at(&c.g, psi - gap), hi = cfi_raceway_at(&c.g, psi + gap);
            assert_true(fabs(hi.offset - lo.offset) <= 4.0 * bound * gap + 1e-18);
            assert_true(fabs(hi.sink - lo.sink) <= 4.0 * bound * gap + 1e-18);
            assert_true(isfinite(cfi_rolling_radius_slope(&c.g, psi + gap, hi.region)));
        }
        /* 0.1 mm beyond psi_1 the ball feels the recess only when w_d < a */
        cfi_raceway out = cfi_raceway_at(&c.g, c.g.centre + c.g.off[0] - 1e-4 / c.g.r_c);
        assert_int_equal(out.offset > 0.0, widths[i] < 1e-4);
        assert_int_equal(cfi_surely_on_groove(&c.g, c.g.centre + c.g.off[0] - 1e-4 / c.g.r_c),
                         0);
        cf_bearing_free(c.b);
    }
    /* without a window, the offset just inside psi_2 rises many times faster */
    outline_case c = case_of(CF_RECESS_ELLIPSE);
    double psi2 = c.g.centre + c.g.off[1], h = 1e-10;
    double rate = (cfi_raceway_at(&c.g, psi2 + 2 * h).offset -
                   cfi_raceway_at(&c.g, psi2 + h).offset) / h;
    assert_true(rate > 100.0 * c.g.half_wid / (2.0 * 2e-4) * c.g.r_c);
    cf_bearing_free(c.b);
}

/* The region r's slope at phi against a central difference of its rolling
 * radius; whether the point was checked (not within 1e-6 rad of a kink of
 * the mean, where a window's end meets a tip). */
static int slope_checked(const cfi_recess *g, cf_region r, double phi, double bound)
{
    double d = phi - g->centre, h = 1e-8;
    for (int s = -1; s <= 1; s += 2)
        for (int t = -1; t <= 1; t += 2)
            if (fabs(g->r_c * d + s * g->window - t * g->half_len) < 1e-6 * g->r_c)
                return 0;
    double diff = (cfi_raceway_in(g, phi + h, r).rolling_radius -
                   cfi_raceway_in(g, phi - h, r).rolling_radius) / (2.0 * h);
    assert_true(fabs(cfi_rolling_radius_slope(g, phi, r) - diff) <= 1e-6 * bound);
    return 1;
}

static void test_slope_of_the_rolling_radius(void **state)
{
    (void)state;
    for (int shape = CF_RECESS_ELLIPSE; shape <= CF_RECESS_TABLE; shape++) {
        outline_case c = case_of(shape);
        cfi_recess_set_window(&c.g, 2e-4);
        const cfi_recess *g = &c.g;
        /* the steepest slope: |e e' / rho| with e' at most the ramp's and
         * the mean's rates together */
        double e_max = g->w_d + g->half_wid, rho = sqrt(g->ball_r * g->ball_r - e_max * e_max);
        double bound = e_max / rho * (g->w_d / (g->off[1] - g->off[0]) +
                                      g->r_c * g->half_wid / (2.0 * g->window));
        int checked = 0;
        for (int r = CF_REGION_ENTRY; r <= CF_REGION_EXIT; r++) {
            double lo = g->off[r - 1] - 0.01, hi = g->off[r] + 0.01;
            for (int k = 0; k <= 400; k++)
                checked += slope_checked(g, (cf_region)r, g->centre + lo + (hi - lo) * k / 400.0,
                                         bound);
        }
        assert_true(checked > 1150);
        cf_bearing_free(c.b);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mean_against_quadrature),
        cmocka_unit_test(test_rate_is_bounded),
        cmocka_unit_test(test_small_window_limit),
        cmocka_unit_test(test_raceway_continuous),
        cmocka_unit_test(test_slope_of_the_rolling_radius),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
