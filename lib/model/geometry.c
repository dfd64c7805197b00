/*
 * geometry.c - the outer raceway under a ball and the ball's kinematics.
 *
 * The recess layout (eqs 2.1 and 3.3), its outline (the paper's ellipse of
 * eq 3.1, a lens, a slot or the user's table) and the radial sink of a ball
 * resting on its edges (eqs 3.1-3.2), the slower rolling speed there and the
 * discrete spacing it costs (eqs 2.1-2.2, read where the outline is widest),
 * the failure criterion (eq 2.3) with its critical damage width, and the
 * textbook defect frequencies. docs/model.md gives the reading chosen for
 * each garbled equation.
 *
 * The recess is laid out from the handle and an explicit damage width, so the
 * critical-width search can try widths without touching the const handle.
 * Angles are handled relative to the recess centre, wrapped into (-pi, pi].
 */
#include "model/geometry_internal.h"

/* The stopping bracket of the critical-width bisection, m (geometry.h). */
#define CRITICAL_WIDTH_TOL 1e-12

/* Eq 2.1, first line, for a damage width that need not be the handle's. */
static void span_angles(const cf_bearing *b, double w_d, double *theta_h, double *theta_d)
{
    double r_c = cfi_contact_radius(b);
    *theta_h = b->v[CF_PARAM_RECESS_LENGTH] / r_c;
    *theta_d = *theta_h + 4.0 * asin(w_d / (2.0 * r_c));
}

/* Eq 3.3. The offsets of the recess struct are derived from these very
 * numbers, so that a ball placed exactly on a reported boundary is classed
 * by the half-open rule and not by a rounding of phi_c +- theta / 2. */
static void boundaries(const cf_bearing *b, double w_d, double psi[4])
{
    double theta_h, theta_d, c = b->v[CF_PARAM_RECESS_ANGLE];
    span_angles(b, w_d, &theta_h, &theta_d);
    psi[0] = c - 0.5 * theta_d;
    psi[1] = c - 0.5 * theta_h;
    psi[2] = c + 0.5 * theta_h;
    psi[3] = c + 0.5 * theta_d;
}

static cfi_recess layout(const cf_bearing *b, double w_d)
{
    const double *v = b->v;
    cfi_recess g;
    double psi[4];
    boundaries(b, w_d, psi);
    g.centre = v[CF_PARAM_RECESS_ANGLE];
    for (int i = 0; i < 4; i++)
        g.off[i] = psi[i] - g.centre;
    g.r_c = cfi_contact_radius(b);
    g.half_len = 0.5 * v[CF_PARAM_RECESS_LENGTH];
    g.half_wid = 0.5 * v[CF_PARAM_RECESS_WIDTH];
    g.w_d = w_d;
    g.h_d = v[CF_PARAM_DAMAGE_DEPTH];
    g.ball_r = cfi_ball_radius(b);
    g.groove_r = v[CF_PARAM_OUTER_GROOVE_RATIO] * v[CF_PARAM_BALL_DIAMETER];
    g.shape = (cf_recess_shape)v[CF_PARAM_RECESS_SHAPE];
    g.arc_r = (g.half_len * g.half_len + g.half_wid * g.half_wid) / (2.0 * g.half_wid);
    g.table = &b->table;
    cfi_recess_set_window(&g, v[CF_PARAM_OUTLINE_WINDOW]);
    return g;
}

/* phi - phi_c wrapped into (-pi, pi]. */
static double from_centre(const cfi_recess *g, double phi)
{
    return cfi_wrap_angle_fast(phi - g->centre);
}

/* The half-open regions of eq 3.2, for d = phi - phi_c wrapped. */
static cf_region region_at(const cfi_recess *g, double d)
{
    if (d < g->off[0] || d >= g->off[3])
        return CF_REGION_CONVENTIONAL;
    if (d < g->off[1])
        return CF_REGION_ENTRY;
    if (d < g->off[2])
        return CF_REGION_RECESS;
    return CF_REGION_EXIT;
}

/* Eq 3.1, first line, arc reading: L(phi) = L/2 + r_c d. */
static double position_at(const cfi_recess *g, double d) { return g->half_len + g->r_c * d; }

static double half_width_at(const cfi_recess *g, double d)
{
    if (d < g->off[1] || d > g->off[2])
        return 0.0;
    return cfi_outline_at(g, g->r_c * d);
}

/* The half width the ball feels at d: the outline's mean over its window,
 * which reaches past the tips, or with no window the outline at its centre
 * (eq 3.1), inside the recess alone. */
static double felt_half_width(const cfi_recess *g, cf_region r, double d)
{
    if (g->window > 0.0)
        return cfi_outline_mean(g, g->r_c * d);
    return r == CF_REGION_RECESS ? half_width_at(g, d) : 0.0;
}

/* Whether a ball on the groove (region 0) feels the recess within its
 * window. */
static int within_reach(const cfi_recess *g, double d)
{
    return g->window > 0.0 && fabs(g->r_c * d) < g->half_len + g->window;
}

/* How far along a ramp a ball is: 0 at the damaged end, 1 where the ramp meets
 * the recess. region_at never reports an empty ramp (w_d = 0 makes
 * off[0] = off[1]), so the denominators here are never 0. */
static double ramp_fraction(const cfi_recess *g, cf_region r, double d)
{
    if (r == CF_REGION_ENTRY)
        return (d - g->off[0]) / (g->off[1] - g->off[0]);
    return (g->off[3] - d) / (g->off[3] - g->off[2]);
}

/* The functions of d below take the region region_at gives for d, so that
 * the raceway under a ball classifies it once. */
static double edge_offset_in(const cfi_recess *g, cf_region r, double d)
{
    switch (r) {
    case CF_REGION_RECESS:
        return felt_half_width(g, r, d) + g->w_d;
    case CF_REGION_ENTRY:
    case CF_REGION_EXIT:
        return g->w_d * ramp_fraction(g, r, d) + felt_half_width(g, r, d);
    default:
        return within_reach(g, d) ? felt_half_width(g, r, d) : 0.0;
    }
}

static double edge_offset_at(const cfi_recess *g, double d)
{
    return edge_offset_in(g, region_at(g, d), d);
}

/* The kernel S(e) of eq 3.2. The printed form
 * sqrt(r_o^2 - e^2) - sqrt(R^2 - e^2) + R - r_o subtracts millimetres to leave
 * micrometres; each pair is rationalised here, R - sqrt(R^2 - e^2) =
 * e^2 / (R + sqrt(R^2 - e^2)), which is the same number without the loss. */
static double sink_kernel(const cfi_recess *g, double e)
{
    double e2 = e * e, R = g->ball_r, r_o = g->groove_r;
    return e2 / (R + sqrt(R * R - e2)) - e2 / (r_o + sqrt(r_o * r_o - e2));
}

/* Eq 3.2 at edge offset e: the ramps climb linearly to H_r = S(w_d) + h_d,
 * which is where H_1 starts at psi_2 (W = 0 there), so H is continuous. */
static double sink_in(const cfi_recess *g, cf_region r, double d, double e)
{
    switch (r) {
    case CF_REGION_RECESS:
        return sink_kernel(g, e) + g->h_d;
    case CF_REGION_ENTRY:
    case CF_REGION_EXIT: {
        double f = ramp_fraction(g, r, d), ramp = (sink_kernel(g, g->w_d) + g->h_d) * f;
        /* plus what the outline's mean, felt past the tip, adds to the ramp's edge */
        return g->window > 0.0 ? ramp + sink_kernel(g, e) - sink_kernel(g, g->w_d * f) : ramp;
    }
    default:
        return sink_kernel(g, e); /* 0 but within the window's reach */
    }
}

static double sink_at(const cfi_recess *g, double d)
{
    cf_region r = region_at(g, d);
    return sink_in(g, r, d, edge_offset_in(g, r, d));
}

/* sqrt(R^2 - e^2). The clamp only matters at e = R, the open end of the
 * critical-width search, where rounding may put e a hair beyond R. */
static double rolling_radius_of(double ball_r, double e)
{
    return sqrt(fmax(0.0, (ball_r - e) * (ball_r + e)));
}

static double rolling_radius_at(const cfi_recess *g, double d)
{
    return rolling_radius_of(g->ball_r, edge_offset_at(g, d));
}

/* The outline's largest half width, m, where a ball rolls on its smallest
 * radius: W/2 at the centre of the ellipse, the lens and the slot; a table's
 * may be less, and anywhere along it. */
static double widest_half_width(const cf_bearing *b)
{
    if (b->v[CF_PARAM_RECESS_SHAPE] == CF_RECESS_TABLE)
        return b->table.widest;
    return 0.5 * b->v[CF_PARAM_RECESS_WIDTH];
}

/* Eq 2.1, second line, at damage width w_d: the arc a ball loses while it
 * crosses the damaged recess on its smallest rolling radius. */
static double spacing_at(const cf_bearing *b, double w_d)
{
    double theta_h, theta_d, R = cfi_ball_radius(b);
    span_angles(b, w_d, &theta_h, &theta_d);
    double rho_c = rolling_radius_of(R, widest_half_width(b) + w_d);
    return 0.5 * b->v[CF_PARAM_PITCH_DIAMETER] * theta_d * (1.0 - rho_c / R);
}

static double free_gap_of(const cf_bearing *b)
{
    return b->v[CF_PARAM_PITCH_DIAMETER] * sin(CFI_PI / b->v[CF_PARAM_BALL_COUNT]) -
           b->v[CF_PARAM_BALL_DIAMETER];
}

/* Eq 2.2: V_1 = omega_m d_m / 2, omega_m = (omega_i / 2)(1 - gamma) the speed
 * the balls' centres orbit at when they roll on both rings without slip. */
double cfi_conventional_speed(const cf_bearing *b, double shaft_speed)
{
    double omega_m = 0.5 * shaft_speed * (1.0 - cfi_gamma(b));
    return 0.5 * omega_m * b->v[CF_PARAM_PITCH_DIAMETER];
}

/* The ball keeps its spin, so its centre moves in proportion to the radius it
 * rolls on at the outer contact, here on edges at offset e. */
static double ball_speed_on(const cf_bearing *b, double shaft_speed, double e)
{
    double R = cfi_ball_radius(b);
    return cfi_conventional_speed(b, shaft_speed) * rolling_radius_of(R, e) / R;
}

static double ball_speed_at(const cf_bearing *b, const cfi_recess *g, double shaft_speed, double d)
{
    return ball_speed_on(b, shaft_speed, edge_offset_at(g, d));
}

static int check_shaft_speed(double shaft_speed)
{
    if (!isfinite(shaft_speed))
        return CF_EINVAL;
    return shaft_speed < 0.0 ? CF_EDOM : CF_OK;
}

/* The common prologue of the functions of an angle: checks, the handle's
 * recess, and the angle relative to its centre. */
static int locate(const cf_bearing *b, double phi, const void *out, cfi_recess *g, double *d)
{
    if (!b || !out || !isfinite(phi))
        return CF_EINVAL;
    *g = layout(b, b->v[CF_PARAM_DAMAGE_WIDTH]);
    *d = from_centre(g, phi);
    return CF_OK;
}

/* A function of the angle: the checks and the layout of locate, then the
 * kernel at the angle relative to the recess centre. */
typedef double (*angle_kernel)(const cfi_recess *g, double d);

static int at_angle(const cf_bearing *b, double phi, double *out, angle_kernel kernel)
{
    cfi_recess g;
    double d;
    int rc = locate(b, phi, out, &g, &d);
    if (rc == CF_OK)
        *out = kernel(&g, d);
    return rc;
}

int cf_geom_span_angles(const cf_bearing *b, double *theta_h, double *theta_d)
{
    if (!b)
        return CF_EINVAL;
    double h, d;
    span_angles(b, b->v[CF_PARAM_DAMAGE_WIDTH], &h, &d);
    if (theta_h)
        *theta_h = h;
    if (theta_d)
        *theta_d = d;
    return CF_OK;
}

int cf_geom_boundaries(const cf_bearing *b, double psi[4])
{
    if (!b || !psi)
        return CF_EINVAL;
    boundaries(b, b->v[CF_PARAM_DAMAGE_WIDTH], psi);
    return CF_OK;
}

int cf_geom_region(const cf_bearing *b, double phi, cf_region *region)
{
    cfi_recess g;
    double d;
    int rc = locate(b, phi, region, &g, &d);
    if (rc == CF_OK)
        *region = region_at(&g, d);
    return rc;
}

int cf_geom_recess_position(const cf_bearing *b, double phi, double *position)
{
    return at_angle(b, phi, position, position_at);
}

int cf_geom_recess_half_width(const cf_bearing *b, double phi, double *half_width)
{
    return at_angle(b, phi, half_width, half_width_at);
}

int cf_geom_edge_offset(const cf_bearing *b, double phi, double *offset)
{
    return at_angle(b, phi, offset, edge_offset_at);
}

int cf_geom_sink_at_offset(const cf_bearing *b, double offset, double *sink)
{
    if (!b || !sink || !isfinite(offset))
        return CF_EINVAL;
    cfi_recess g = layout(b, b->v[CF_PARAM_DAMAGE_WIDTH]);
    if (offset < 0.0 || offset >= g.ball_r)
        return CF_EDOM;
    *sink = sink_kernel(&g, offset);
    return CF_OK;
}

int cf_geom_sink(const cf_bearing *b, double phi, double *sink)
{
    return at_angle(b, phi, sink, sink_at);
}

int cf_geom_rolling_radius(const cf_bearing *b, double phi, double *radius)
{
    return at_angle(b, phi, radius, rolling_radius_at);
}

int cf_geom_ball_speed(const cf_bearing *b, double shaft_speed, double phi, double *speed)
{
    cfi_recess g;
    double d;
    int rc = locate(b, phi, speed, &g, &d);
    if (rc == CF_OK)
        rc = check_shaft_speed(shaft_speed);
    if (rc == CF_OK)
        *speed = ball_speed_at(b, &g, shaft_speed, d);
    return rc;
}

int cf_geom_speed_difference(const cf_bearing *b, double shaft_speed, double *dv)
{
    if (!b || !dv)
        return CF_EINVAL;
    int rc = check_shaft_speed(shaft_speed);
    if (rc != CF_OK)
        return rc;
    double e = widest_half_width(b) + b->v[CF_PARAM_DAMAGE_WIDTH];
    *dv = cfi_conventional_speed(b, shaft_speed) - ball_speed_on(b, shaft_speed, e);
    return CF_OK;
}

int cf_geom_discrete_spacing(const cf_bearing *b, double *spacing)
{
    if (!b || !spacing)
        return CF_EINVAL;
    *spacing = spacing_at(b, b->v[CF_PARAM_DAMAGE_WIDTH]);
    return CF_OK;
}

int cf_geom_free_gap(const cf_bearing *b, double *gap)
{
    if (!b || !gap)
        return CF_EINVAL;
    *gap = free_gap_of(b);
    return CF_OK;
}

int cf_geom_discrete_failure(const cf_bearing *b, int *fails)
{
    if (!b || !fails)
        return CF_EINVAL;
    *fails = spacing_at(b, b->v[CF_PARAM_DAMAGE_WIDTH]) >= 2.0 * free_gap_of(b);
    return CF_OK;
}

/* Delta Y' grows with w_d (theta_d widens and the rolling radius shrinks), so
 * one sign change is bracketed. The width returned is the upper end of the
 * last bracket: it meets the criterion, and is within the tolerance above the
 * root. The upper end R - W/2 itself puts the edges on the ball's equator,
 * which bearing.c rejects, so a root there counts as none. */
int cf_geom_critical_damage_width(const cf_bearing *b, double *width)
{
    if (!b || !width)
        return CF_EINVAL;
    double target = 2.0 * free_gap_of(b);
    double lo = 0.0, hi = cfi_ball_radius(b) - 0.5 * b->v[CF_PARAM_RECESS_WIDTH];
    if (spacing_at(b, lo) >= target) {
        *width = 0.0;
        return CF_OK;
    }
    if (spacing_at(b, hi) <= target)
        return CF_ENOROOT;
    while (hi - lo > CRITICAL_WIDTH_TOL) {
        double mid = 0.5 * (lo + hi);
        if (spacing_at(b, mid) >= target)
            hi = mid;
        else
            lo = mid;
    }
    *width = hi;
    return CF_OK;
}

int cf_geom_frequency(const cf_bearing *b, cf_frequency which, double shaft_speed, double *hz)
{
    if (!b || !hz)
        return CF_EINVAL;
    int rc = check_shaft_speed(shaft_speed);
    if (rc != CF_OK)
        return rc;
    double f = shaft_speed / (2.0 * CFI_PI), g = cfi_gamma(b);
    double ftf = 0.5 * f * (1.0 - g), n = b->v[CF_PARAM_BALL_COUNT];
    switch (which) {
    case CF_FREQ_FTF:
        *hz = ftf;
        return CF_OK;
    case CF_FREQ_BPFO:
        *hz = n * ftf;
        return CF_OK;
    case CF_FREQ_BPFI:
        *hz = 0.5 * n * f * (1.0 + g);
        return CF_OK;
    case CF_FREQ_BSF:
        *hz = b->v[CF_PARAM_PITCH_DIAMETER] / (2.0 * b->v[CF_PARAM_BALL_DIAMETER]) * f *
              (1.0 - g * g);
        return CF_OK;
    default:
        return CF_EINVAL;
    }
}

cfi_recess cfi_recess_layout(const cf_bearing *b)
{
    return layout(b, b->v[CF_PARAM_DAMAGE_WIDTH]);
}

static cfi_raceway raceway_in(const cfi_recess *g, double d, cf_region region)
{
    cfi_raceway r = cfi_groove_raceway(g);
    r.region = region;
    if (region == CF_REGION_CONVENTIONAL && !within_reach(g, d))
        return r;
    r.offset = edge_offset_in(g, region, d);
    r.sink = sink_in(g, region, d, r.offset);
    r.rolling_radius = rolling_radius_of(g->ball_r, r.offset);
    return r;
}

cfi_raceway cfi_raceway_at(const cfi_recess *g, double phi)
{
    double d = from_centre(g, phi);
    return raceway_in(g, d, region_at(g, d));
}

cfi_raceway cfi_raceway_in(const cfi_recess *g, double phi, cf_region region)
{
    return raceway_in(g, from_centre(g, phi), region);
}

/* The interval [lo, hi) of d that region r spans, on d's side of the
 * recess for the groove. */
static void region_span(const cfi_recess *g, cf_region r, double d, double *lo, double *hi)
{
    if (r == CF_REGION_CONVENTIONAL) {
        *lo = d < g->off[0] ? -CFI_PI : g->off[3];
        *hi = d < g->off[0] ? g->off[0] : CFI_PI;
        return;
    }
    int k = r == CF_REGION_ENTRY ? 0 : r == CF_REGION_RECESS ? 1 : 2;
    *lo = g->off[k];
    *hi = g->off[k + 1];
}

/* Where a stencil of half width h about d is centred so that it does not
 * straddle an end of [lo, hi): moved inside where d lies within, outside
 * where the region's formula is read past an end. */
static double stencil_centre(double d, double lo, double hi, double h)
{
    if (d >= lo && d < hi)
        return fmin(fmax(d, lo + h), hi - h);
    return d < lo ? fmin(d, lo - h) : fmax(d, hi + h);
}

/* The edge offset's rate in region r with the outline read at a point, by
 * a central difference: the offset is linear on the ramps and smooth on the
 * outline between its kinks, and the region boundaries are where its
 * slope jumps (at the outline's tips, without bound), so the stencil is kept
 * to one side of them rather than let straddle one. Its step, 1e-7 rad
 * (some 3 nm on the contact circle), puts the truncation error of a smooth
 * outline near 1e-14 of its slope and the rounding near 1e-9. */
static double offset_rate_at_point(const cfi_recess *g, cf_region r, double d)
{
    double lo, hi;
    region_span(g, r, d, &lo, &hi);
    double h = fmin(1e-7, 0.25 * (hi - lo)), c = stencil_centre(d, lo, hi, h);
    return (edge_offset_in(g, r, c + h) - edge_offset_in(g, r, c - h)) / (2.0 * h);
}

/* The edge offset's rate in region r with a window, exactly: the ramp's
 * linear rise plus the rate of the outline's mean. */
static double offset_rate(const cfi_recess *g, cf_region r, double d)
{
    if (g->window == 0.0)
        return offset_rate_at_point(g, r, d);
    double ramp = r == CF_REGION_ENTRY  ? g->w_d / (g->off[1] - g->off[0])
                  : r == CF_REGION_EXIT ? -g->w_d / (g->off[3] - g->off[2])
                                        : 0.0;
    return ramp + g->r_c * cfi_outline_mean_rate(g, g->r_c * d);
}

double cfi_rolling_radius_slope(const cfi_recess *g, double phi, cf_region r)
{
    double d = from_centre(g, phi);
    if (r == CF_REGION_CONVENTIONAL && !within_reach(g, d))
        return 0.0;
    double e = edge_offset_in(g, r, d), rho = rolling_radius_of(g->ball_r, e);
    /* d sqrt(R^2 - e^2) = -e de / rho */
    return rho > 0.0 ? -e * offset_rate(g, r, d) / rho : 0.0;
}
