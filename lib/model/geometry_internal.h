/*
 * geometry_internal.h - the outer raceway under a ball, without argument
 * checks (internal): what the checked cf_geom_ functions of geometry.c and
 * the model's right-hand side both evaluate.
 *
 * The recess is laid out once from the bearing (cfi_recess_layout) and then
 * evaluated per ball and per step, relative to its centre.
 */
#ifndef CAGEFREE_GEOMETRY_INTERNAL_H
#define CAGEFREE_GEOMETRY_INTERNAL_H

#include <float.h>

#include "model/bearing_internal.h"

/* The margin of cfi_surely_on_groove, rad. Its wrapped angle is good to a
 * few ulps of phi (8 DBL_EPSILON |phi| is added to the margin) and the exact
 * look-up reads phi to one, so a ball that far from both ends of the recess
 * is on the groove either way. */
#define CFI_RECESS_MARGIN 1e-9

/* The recess as seen from its centre, for one damage width. */
typedef struct cfi_recess {
    double centre;   /* phi_c, rad */
    double off[4];   /* psi_1..psi_4 less phi_c, rad */
    double r_c;      /* radius of the outer contact circle, m */
    double half_len; /* L / 2, m */
    double half_wid; /* W / 2, m */
    double w_d;      /* damage width, m */
    double h_d;      /* damage depth, m */
    double ball_r;   /* R = D_w / 2, m */
    double groove_r; /* r_o = f_o D_w, m */
    cf_recess_shape shape;
    double arc_r;    /* CF_RECESS_LENS: the radius of its arcs, m */
    const cfi_recess_table *table; /* CF_RECESS_TABLE: the bearing's own */
    double window;   /* half length a of the outline's mean (outline.c), m; 0: at a point */
    double reach;    /* a / r_c: how far beyond the tips the mean reaches, rad */
} cfi_recess;

/* What the outer raceway is under a ball at one angle. */
typedef struct cfi_raceway {
    cf_region region;      /* eq 3.2's region */
    double offset;         /* edge offset e(phi), m */
    double sink;           /* H of eq 3.2, m */
    double rolling_radius; /* Delta r'(phi), m */
} cfi_raceway;

/* The bearing's recess (its own damage width and outline window). */
cfi_recess cfi_recess_layout(const cf_bearing *b);

/* The outline's half width at x (m) from the recess centre along the
 * contact circle, |x| <= L/2 (outline.c). */
double cfi_outline_at(const cfi_recess *g, double x);

/* Its mean over [x - a, x + a], a = g->window > 0, taken as 0 beyond the
 * tips, m. */
double cfi_outline_mean(const cfi_recess *g, double x);

/* d/dx of that mean, exactly (W(x + a) - W(x - a)) / (2 a) by the
 * fundamental theorem, a > 0. */
double cfi_outline_mean_rate(const cfi_recess *g, double x);

/* The ball feels the outline over a window of half length a >= 0 (m). */
void cfi_recess_set_window(cfi_recess *g, double a);

/* Everything the geometry knows of the raceway under a ball at phi (rad). */
cfi_raceway cfi_raceway_at(const cfi_recess *g, double phi);

/* The same in region r whatever phi: r's formulas read past its ends. A
 * simulated ball's region is the model's discrete state, switched at the
 * located crossing of a boundary, so that its right-hand side is smooth
 * inside every step and changes only where the run restarts. */
cfi_raceway cfi_raceway_in(const cfi_recess *g, double phi, cf_region r);

/* d Delta r' / d phi in region r (read as cfi_raceway_in does), the rate
 * at which the rolling radius of eq 2.2 changes along the orbit at phi,
 * m/rad: 0 on the groove. */
double cfi_rolling_radius_slope(const cfi_recess *g, double phi, cf_region r);

/* The raceway outside [psi_1, psi_4), the groove: offset and sink 0, and the
 * rolling radius sqrt(R R) is R exactly. */
static inline cfi_raceway cfi_groove_raceway(const cfi_recess *g)
{
    return (cfi_raceway){CF_REGION_CONVENTIONAL, 0.0, 0.0, g->ball_r};
}

/* Whether a ball is clear of [psi_1, psi_4] by the margin and the outline's
 * reach, so surely on the groove: a test that spares the right-hand side
 * cfi_raceway_in's call for most balls. The angle from the centre is
 * wrapped with plain arithmetic; its error, a few ulps of phi, is far
 * inside the margin, and cfi_raceway_in decides exactly for the balls this
 * leaves. */
static inline int cfi_surely_on_groove(const cfi_recess *g, double phi)
{
    double a = phi - g->centre, q = a * (0.5 / CFI_PI);
    if (!(fabs(q) < CFI_WRAP_FAST_TURNS))
        return 0;
    double d = a - 2.0 * CFI_PI * (double)(long long)(q + (q < 0.0 ? -0.5 : 0.5));
    double m = CFI_RECESS_MARGIN + g->reach + 8.0 * DBL_EPSILON * fabs(phi);
    return d < g->off[0] - m || d > g->off[3] + m;
}

/* cfi_raceway_in, through the quick test first for a ball on the groove. */
static inline cfi_raceway cfi_raceway_quick(const cfi_recess *g, double phi, cf_region r)
{
    return r == CF_REGION_CONVENTIONAL && cfi_surely_on_groove(g, phi)
               ? cfi_groove_raceway(g)
               : cfi_raceway_in(g, phi, r);
}

/* Eq 2.2's V_1 = omega_m d_m / 2 at a shaft speed, m/s. */
double cfi_conventional_speed(const cf_bearing *b, double shaft_speed);

#endif /* CAGEFREE_GEOMETRY_INTERNAL_H */
