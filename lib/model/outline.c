/*
 * outline.c - the recess outline as a ball feels it: the half width of each
 * outline (eq 3.1's ellipse, the lens, the slot, the user's table) at a
 * point, and its mean over the length of the ball's contact with the edges.
 *
 * Why a mean: each outline but the slot's meets its tips with a vertical
 * tangent, so the half width at the ball's centre changes at an unbounded
 * rate (a square root of the distance from the tip) as a ball passes psi_2
 * or nears psi_3, and with it the rolling radius and the spin model's outer
 * slip. A ball touches the edges over a Hertz contact some tenths of a
 * millimetre long along the race, and the outline it rolls on is the one
 * under that length: the mean over a window of half length a, whose rate,
 * (W(x + a) - W(x - a)) / (4 a), is bounded. The mean is the difference of
 * the outline's area on either side, written in closed form for each
 * outline, so it costs two evaluations of an antiderivative.
 */
#include "model/geometry_internal.h"

/* The integral of sqrt(r^2 - t^2) from 0 to s, |s| <= r: half the area of
 * the circle's segment up to s. */
static double circle_area(double r, double s)
{
    double c = fmax(-1.0, fmin(1.0, s / r));
    return 0.5 * r * r * (c * sqrt(fmax(0.0, 1.0 - c * c)) + asin(c));
}

/* The slot's area from -l to x: a quarter circle of radius b at each end
 * and the rectangle of half length c = l - b between them. */
static double slot_area_to(double l, double b, double x)
{
    double c = l - b, quarter = 0.25 * CFI_PI * b * b;
    if (x <= -c)
        return quarter - circle_area(b, -x - c);
    if (x <= c)
        return quarter + b * (x + c);
    return quarter + 2.0 * b * c + circle_area(b, x - c);
}

/* The outline's area from its tip at -l to x, m^2: 0 before it, the whole
 * area past the other tip. */
static double area_to(const cfi_recess *g, double x)
{
    double l = g->half_len, b = g->half_wid;
    if (g->shape == CF_RECESS_TABLE)
        return cfi_recess_table_area_to(g->table, x);
    if (x <= -l)
        return 0.0;
    x = fmin(x, l);
    switch (g->shape) {
    case CF_RECESS_LENS: { /* the arc of radius rho about (0, b - rho), less its chord */
        double rho = g->arc_r;
        return circle_area(rho, x) - circle_area(rho, -l) - (rho - b) * (x + l);
    }
    case CF_RECESS_SLOT:
        return slot_area_to(l, b, x);
    default: /* b sqrt(1 - (x / l)^2): a quarter ellipse's area up to x */
        return b / l * (circle_area(l, x) + 0.25 * CFI_PI * l * l);
    }
}

double cfi_outline_at(const cfi_recess *g, double x)
{
    double l = g->half_len, b = g->half_wid, ax = fabs(x);
    /* the clamps keep a rounding at the tips from making a NaN */
    switch (g->shape) {
    case CF_RECESS_LENS: /* the arc through (0, b) whose centre is (0, b - rho) */
        return fmax(0.0, sqrt(fmax(0.0, (g->arc_r - ax) * (g->arc_r + ax))) - (g->arc_r - b));
    case CF_RECESS_SLOT: {
        double past = ax - (l - b); /* into a round end */
        return past <= 0.0 ? b : sqrt(fmax(0.0, (b - past) * (b + past)));
    }
    case CF_RECESS_TABLE:
        return cfi_recess_table_at(g->table, x);
    default: { /* eq 3.1, second line, with the half width W/2 as the amplitude */
        double u = x / l;
        return b * sqrt(fmax(0.0, 1.0 - u * u));
    }
    }
}

double cfi_outline_mean(const cfi_recess *g, double x)
{
    double a = g->window;
    return (area_to(g, x + a) - area_to(g, x - a)) / (2.0 * a);
}

/* The outline at x, 0 beyond its tips, where the mean counts none. */
static double outline_within(const cfi_recess *g, double x)
{
    return fabs(x) < g->half_len ? cfi_outline_at(g, x) : 0.0;
}

double cfi_outline_mean_rate(const cfi_recess *g, double x)
{
    double a = g->window;
    return (outline_within(g, x + a) - outline_within(g, x - a)) / (2.0 * a);
}

void cfi_recess_set_window(cfi_recess *g, double a)
{
    g->window = a;
    g->reach = a / g->r_c;
}
