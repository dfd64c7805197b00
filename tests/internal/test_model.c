/*
 * test_model.c - the model's right-hand side (lib/model, cfi_model_rhs) and
 * its event functions (cfi_model_events) on their own, for states set by
 * hand through the layout of state.h.
 *
 * The derivative is compared, component by component, with a computation
 * written here from the paper's equations: eqs 3.4-3.6 for the contact of
 * each ball with the rings, eq 3.8's stiffness, eq 3.9 for the ring, eq 2.2
 * for the rolling speed the traction drives a ball toward, eq 2.5 for two
 * balls pressed together and eq 2.9 for the load a colliding ball puts on
 * the inner ring. What the paper leaves to other modules (the stiffness, the
 * sink and rolling radius in the recess, K_bb, eq 2.9 itself) comes from
 * their public, checked functions, which have tests of their own. Only
 * forces are compared: no Jacobian is formed.
 */
#include <float.h>
#include <string.h>

#include "model_fixture.h"

#define PI 3.14159265358979323846
#define SLOTS_MAX (CFI_SLOTS_PER_BALL * BALLS_MAX)

/*
 * Tolerances. The library and the computation here form each term (a
 * contact force, a traction, a quotient) in some 20-30 roundings of at most
 * 1.1e-16 each, in different orders: some 3e-15 relative. Two steps can
 * amplify that: the approach is a difference (the ring's displacement along
 * the contact line less the clearance and the sink), and so is the slip
 * (the rolling speed less the ball's speed). The computation here asserts
 * that neither difference is below 1/CANCEL_MAX of the sum of what it is
 * formed from, which bounds the amplification by CANCEL_MAX, and the 3/2
 * power adds a factor 1.5: 3e-15 x 100 x 1.5 = 5e-13 relative. REL_TOL, a
 * little above, is applied to the sum of the magnitudes of the terms a
 * component adds up, so that a sum that nearly cancels (a ring close to its
 * balance) is judged by the size of its terms, not by its own.
 */
#define CANCEL_MAX 100.0
#define REL_TOL 1e-12

/* Two balls pressed together by this much, m (eq 2.5's force some 80 N). */
#define PRESS 5e-6

/* The paper's fixed contact angle, the reading the computation by hand below
 * follows (test_contact_line.c has the groove-centre model's). */
static int setup(void **state) { return fixture_setup(state, CF_CONTACT_FIXED_ANGLE); }

static int teardown(void **state) { return fixture_teardown(state); }

/* ---- the computation by hand -------------------------------------------- */

/* The constants, from the public parameters and the options. */
typedef struct hand {
    const cf_bearing *b;
    int n;
    double cos_a, sin_a, clearance; /* -, -, m */
    double ball_r, pitch_r, ball_mass; /* m, m, kg */
    double v1;                      /* eq 2.2's V_1, m/s */
    double k_bb, spin;              /* eq 2.5, N/m^1.5; eq 2.9's omega'_b, rad/s */
    double ring_mass, damping, radial_load, axial_load; /* kg, N s/m, N, N */
    double mu, slip;                /* -, m/s */
} hand;

static hand hand_of(const fixture *f)
{
    const cf_bearing *b = f->b;
    const double *opt = f->opt;
    hand h;
    h.b = b;
    h.n = (int)bearing_value(b, CF_PARAM_BALL_COUNT);
    double alpha = bearing_value(b, CF_PARAM_CONTACT_ANGLE);
    double d_w = bearing_value(b, CF_PARAM_BALL_DIAMETER);
    double d_m = bearing_value(b, CF_PARAM_PITCH_DIAMETER);
    h.cos_a = cos(alpha);
    h.sin_a = sin(alpha);
    h.clearance = bearing_value(b, CF_PARAM_RADIAL_CLEARANCE);
    h.ball_r = d_w / 2.0;
    h.pitch_r = d_m / 2.0;
    h.ball_mass = bearing_value(b, CF_PARAM_BALL_DENSITY) * PI * d_w * d_w * d_w / 6.0;
    /* eq 2.2: the cage speed omega_m = (omega_i / 2)(1 - D_w cos(alpha) / d_m)
     * carries the balls' centres at V_1 = omega_m d_m / 2 */
    double shaft = opt[CF_SIM_SHAFT_SPEED];
    h.v1 = shaft / 2.0 * (1.0 - d_w * h.cos_a / d_m) * d_m / 2.0;
    assert_int_equal(cf_collision_stiffness(b, &h.k_bb), CF_OK);
    double bsf;
    assert_int_equal(cf_geom_frequency(b, CF_FREQ_BSF, shaft, &bsf), CF_OK);
    h.spin = 2.0 * PI * bsf;
    h.ring_mass = opt[CF_SIM_RING_MASS];
    h.damping = opt[CF_SIM_DAMPING];
    h.radial_load = opt[CF_SIM_RADIAL_LOAD];
    /* a negative axial load asks for the automatic F_a = 2 F_r tan(alpha) */
    h.axial_load = opt[CF_SIM_AXIAL_LOAD] < 0.0 ? 2.0 * h.radial_load * tan(alpha)
                                                : opt[CF_SIM_AXIAL_LOAD];
    h.mu = opt[CF_SIM_FRICTION];
    h.slip = opt[CF_SIM_SLIP_SPEED];
    return h;
}

/*
 * The gap between two balls, 2 r_m sin(dphi / 2) - D_w, is a difference of
 * two lengths near D_w = 9.5 mm. The library forms the half-angle sine from
 * the sines and cosines of the half angles (a few roundings of numbers of
 * size 1), the computation here from the difference of the angles (one
 * rounding of up to 2 pi, for the pair across ball 0): both within a few
 * dozen ulps of 1 in the sine, which the factor 2 r_m makes some 3e-16 m.
 * A force K_bb (-gap)^1.5 then carries 1.5 gap_rounding / |gap| of relative
 * error besides its own roundings.
 */
static double gap_rounding(const hand *h) { return 32.0 * DBL_EPSILON * 2.0 * h->pitch_r; }

/* A difference that the tolerances allow to cancel by CANCEL_MAX at most. */
static void assert_not_cancelling(double difference, double magnitude, const char *what)
{
    if (!(fabs(difference) * CANCEL_MAX >= magnitude)) {
        print_error("%s %.17g cancels more than 1/%g of %.17g: choose another state\n",
                    what, difference, CANCEL_MAX, magnitude);
        fail();
    }
}

/* One ball's contact with the rings. */
typedef struct contact {
    double n[3];           /* the contact line (cos a cos phi, cos a sin phi, sin a) */
    double approach;       /* delta_j, m */
    double scale;          /* the sum of what the approach is the difference of, m */
    double force;          /* Q_j, N */
    double rolling_radius; /* R', m */
} contact;

/* Eq 3.4 as a signed approach along the contact line: the ring's
 * displacement projected on it, less the clearance's share c cos(alpha)
 * and the sink H of eq 3.2; eq 3.5's force with eq 3.8's stiffness. */
static contact contact_of(const hand *h, const double xyz[3], double phi)
{
    contact c;
    double k, sink;
    c.n[0] = h->cos_a * cos(phi);
    c.n[1] = h->cos_a * sin(phi);
    c.n[2] = h->sin_a;
    assert_int_equal(cf_stiffness_at(h->b, phi, &k), CF_OK);
    assert_int_equal(cf_geom_sink(h->b, phi, &sink), CF_OK);
    assert_int_equal(cf_geom_rolling_radius(h->b, phi, &c.rolling_radius), CF_OK);
    double along = c.n[0] * xyz[0] + c.n[1] * xyz[1] + c.n[2] * xyz[2];
    double less = h->clearance * h->cos_a + sink;
    c.approach = along - less;
    c.scale = fabs(along) + less;
    assert_not_cancelling(c.approach, c.scale, "an approach");
    c.force = c.approach > 0.0 ? k * pow(c.approach, 1.5) : 0.0;
    return c;
}

/* The traction on a ball: mu times what it presses on the outer ring with
 * (Q and its centrifugal force m v^2 / r_m), toward the rolling speed
 * V_1 R' / R of eq 2.2, regularised over the slip speed by tanh. */
static double traction(const hand *h, const contact *c, double v)
{
    double target = h->v1 * c->rolling_radius / h->ball_r;
    assert_not_cancelling(target - v, target + fabs(v), "a slip");
    return h->mu * (c->force + h->ball_mass * v * v / h->pitch_r) *
           tanh((target - v) / h->slip);
}

/* The gap between ball j and the ball ahead, 2 r_m sin(dphi / 2) - D_w:
 * ball 0 is ahead of ball N-1 by a turn more than their angles say. */
static double gap_of(const hand *h, const double *phi, int j)
{
    int ahead = (j + 1) % h->n;
    double dphi = phi[ahead] - phi[j] + (ahead == 0 ? 2.0 * PI : 0.0);
    return 2.0 * h->pitch_r * sin(dphi / 2.0) - 2.0 * h->ball_r;
}

/* Eq 2.5's Hertz force of two balls at this gap, N. */
static double pair_force(const hand *h, double gap)
{
    return gap < 0.0 ? h->k_bb * pow(-gap, 1.5) : 0.0;
}

/* Eq 2.9's load on the ring while pair p touches with force f, N: only
 * with the impact record it needs, and only when compressive. */
static double collision_ring_load(const hand *h, const cfi_pair *p, double force)
{
    if (!p->touching || !(p->dv > 0.0) || !(p->delta_max > 0.0))
        return 0.0;
    double q;
    assert_int_equal(
        cf_collision_inner_ring_load(h->b, force, h->spin, p->dv, p->delta_max, h->mu, &q),
        CF_OK);
    return q > 0.0 ? q : 0.0;
}

/* The derivative a state should have, each component with its allowance. */
typedef struct expectation {
    double want[STATE_MAX];
    double slack[STATE_MAX];      /* absolute */
    double traction[BALLS_MAX];   /* each ball's traction alone, N */
    contact contacts[BALLS_MAX];
} expectation;

/* Pair j's share: equal and opposite forces on the two balls along the
 * pitch circle, and eq 2.9's load along the trailing ball's contact line. */
static void expect_pair(const hand *h, const cfi_state_layout *L, const double *y,
                        const cfi_pair *p, int j, double ring[3], double ring_slack[3],
                        expectation *e)
{
    double gap = gap_of(h, y + L->ball_angle, j), force = pair_force(h, gap);
    if (force == 0.0)
        return;
    double rel = REL_TOL + 1.5 * gap_rounding(h) / -gap; /* the force's relative error */
    double a = force / h->ball_mass;
    size_t trailing = L->ball_speed + (size_t)j, ahead = L->ball_speed + (size_t)((j + 1) % h->n);
    e->want[trailing] -= a;
    e->want[ahead] += a;
    e->slack[trailing] += a * rel;
    e->slack[ahead] += a * rel;
    double q = collision_ring_load(h, p, force);
    const double *n = e->contacts[j].n;
    for (int i = 0; i < 3; i++) {
        ring[i] -= q * n[i];
        /* q = f / mu - (a constant): f's error over mu, and q's roundings */
        ring_slack[i] += fabs(n[i]) * (q > 0.0 ? force / h->mu * rel + REL_TOL * q : 0.0);
    }
}

/* Eqs 3.4-3.9 and 2.5-2.9 for the state y with the pair records p. */
static void expect_rhs(const hand *h, const cfi_state_layout *L, const double *y,
                       const cfi_pair *p, expectation *e)
{
    const double *pos = y + L->ring_pos, *vel = y + L->ring_vel;
    const double *phi = y + L->ball_angle, *speed = y + L->ball_speed;
    memset(e, 0, sizeof *e);
    double ring[3] = {0.0, -h->radial_load, h->axial_load};
    double magnitude[3] = {0.0, h->radial_load, h->axial_load}, ring_slack[3] = {0};
    for (int j = 0; j < h->n; j++) {
        contact *c = &e->contacts[j];
        *c = contact_of(h, pos, phi[j]);
        for (int i = 0; i < 3; i++) {
            ring[i] -= c->force * c->n[i];
            magnitude[i] += fabs(c->force * c->n[i]);
        }
        e->traction[j] = traction(h, c, speed[j]);
        size_t a = L->ball_speed + (size_t)j, w = L->ball_angle + (size_t)j;
        e->want[a] = e->traction[j] / h->ball_mass;
        e->slack[a] = REL_TOL * fabs(e->want[a]);
        e->want[w] = speed[j] / h->pitch_r;
        e->slack[w] = REL_TOL * fabs(e->want[w]);
    }
    for (int j = 0; j < h->n; j++)
        expect_pair(h, L, y, &p[j], j, ring, ring_slack, e);
    for (int i = 0; i < 3; i++) {
        e->want[L->ring_pos + (size_t)i] = vel[i]; /* exactly: slack 0 */
        double damping = h->damping * vel[i];
        e->want[L->ring_vel + (size_t)i] = (ring[i] - damping) / h->ring_mass;
        e->slack[L->ring_vel + (size_t)i] =
            (REL_TOL * (magnitude[i] + fabs(damping)) + ring_slack[i]) / h->ring_mass;
    }
}

/* What component k of the state is, for a failure's message. */
static void describe(const cfi_state_layout *L, size_t k, char *out, size_t size)
{
    if (k < L->ring_pos + 3)
        snprintf(out, size, "ring position %zu", k - L->ring_pos);
    else if (k < L->ring_vel + 3)
        snprintf(out, size, "ring velocity %zu", k - L->ring_vel);
    else if (k < L->ball_angle + (size_t)L->balls)
        snprintf(out, size, "angle of ball %zu", k - L->ball_angle);
    else
        snprintf(out, size, "speed of ball %zu", k - L->ball_speed);
}

/* The model's derivative at the fixture's state, each ball held in the
 * region it stands in (as a run holds it), checked against the
 * expectation; returned in got. */
static void check_rhs(fixture *f, const expectation *e, double *got)
{
    const cfi_state_layout *L = &f->m.state;
    for (int j = 0; j < f->m.n; j++)
        f->regions[j] = cfi_raceway_at(&f->m.recess, f->y[L->ball_angle + (size_t)j]).region;
    assert_int_equal(cfi_model_rhs(0.0, f->y, got, &f->m), 0);
    for (size_t k = 0; k < L->size; k++) {
        if (fabs(got[k] - e->want[k]) <= e->slack[k])
            continue;
        char what[48];
        describe(L, k, what, sizeof what);
        print_error("d/dt %s = %.17g, want %.17g within %.3g\n", what, got[k], e->want[k],
                    e->slack[k]);
        fail();
    }
}

/* The hand computation for the fixture's state and pairs, and the check. */
static void check_state(fixture *f, expectation *e, double *got)
{
    hand h = hand_of(f);
    expect_rhs(&h, &f->m.state, f->y, f->pairs, e);
    check_rhs(f, e, got);
}

/* ---- states ------------------------------------------------------------- */

/* The ring at xyz (m) moving at vel (m/s). */
static void set_ring(fixture *f, const double xyz[3], const double vel[3])
{
    const cfi_state_layout *L = &f->m.state;
    for (int i = 0; i < 3; i++) {
        f->y[L->ring_pos + (size_t)i] = xyz[i];
        f->y[L->ring_vel + (size_t)i] = vel[i];
    }
}

/* An uneven set of balls that stays apart: ball j at first + 2 pi j / N
 * moved by up to 0.03 rad (the free angle between neighbours is 0.21 rad),
 * each at 3-5 % above or below V_1, so that every slip is of the order of
 * the slip speed, where tanh is neither linear nor saturated. */
static void set_balls(fixture *f, double first)
{
    const cfi_state_layout *L = &f->m.state;
    hand h = hand_of(f);
    for (int j = 0; j < h.n; j++) {
        f->y[L->ball_angle + (size_t)j] = first + 2.0 * PI * j / h.n + 0.03 * sin(2.3 * j);
        double off = 0.01 * (3 + j % 3) * (j % 2 ? 1.0 : -1.0);
        f->y[L->ball_speed + (size_t)j] = h.v1 * (1.0 + off);
    }
}

static double *ball_angle(fixture *f, int j) { return &f->y[f->m.state.ball_angle + (size_t)j]; }

/* A displacement of 5-8 um loads the lower balls and leaves the upper ones
 * apart from the rings; a velocity, so that the damping counts. */
static const double groove_xyz[3] = {1.0e-6, -5.0e-6, 8.0e-6};
static const double ring_vel[3] = {1e-3, -2e-3, 5e-4};

/* The groove state: no ball within the damaged recess [psi_1, psi_4). */
static void set_groove_state(fixture *f)
{
    set_ring(f, groove_xyz, ring_vel);
    set_balls(f, 0.0);
    for (int j = 0; j < f->m.n; j++) {
        cf_region r;
        assert_int_equal(cf_geom_region(f->b, *ball_angle(f, j), &r), CF_OK);
        assert_int_equal(r, CF_REGION_CONVENTIONAL);
    }
}

/* The groove state, checked; its expectation and derivative returned. */
static void check_groove_state(fixture *f, expectation *e, double *got)
{
    set_groove_state(f);
    check_state(f, e, got);
}

/* ---- (a), (b): balls on the conventional race ---------------------------- */

/* Every ball on the groove: the ring's acceleration from eqs 3.5-3.9 with
 * the automatic axial load, each ball's traction and angle rate. */
static void rhs_on_the_groove(void **state)
{
    fixture *f = *state;
    expectation e;
    double got[STATE_MAX];
    check_groove_state(f, &e, got);
    /* both branches of eq 3.5 are exercised: loaded and unloaded balls */
    int loaded = 0;
    for (int j = 0; j < f->m.n; j++)
        loaded += e.contacts[j].force > 0.0;
    assert_in_range(loaded, 1, f->m.n - 1);
    /* on the groove eq 3.8's stiffness is the series of K_i and K_o,
     * (K_i^-2/3 + K_o^-2/3)^-3/2: formed here with pow, in the library with
     * cbrt and a square root, an ulp or two each, times 3/2: 1e-14 */
    double k_i, k_o, k;
    assert_int_equal(cf_stiffness_inner(f->b, &k_i), CF_OK);
    assert_int_equal(cf_stiffness_outer(f->b, &k_o), CF_OK);
    assert_int_equal(cf_stiffness_at(f->b, *ball_angle(f, 0), &k), CF_OK);
    assert_rel(k, pow(pow(k_i, -2.0 / 3.0) + pow(k_o, -2.0 / 3.0), -1.5), 1e-14);
}

/* A given axial load replaces the automatic one. */
static void rhs_with_a_given_axial_load(void **state)
{
    fixture *f = *state;
    f->opt[CF_SIM_AXIAL_LOAD] = 300.0;
    fixture_build(f);
    expectation e;
    double got[STATE_MAX];
    check_groove_state(f, &e, got);
}

/* A ball's rate of angle is v / r_m and its acceleration its traction over
 * its mass whatever its load: an unloaded ball (the top of the ring) is
 * still pressed on the outer ring by its centrifugal force. */
static void rhs_unloaded_ball_keeps_centrifugal_traction(void **state)
{
    fixture *f = *state;
    expectation e;
    double got[STATE_MAX];
    check_groove_state(f, &e, got);
    hand h = hand_of(f);
    const cfi_state_layout *L = &f->m.state;
    int top = -1;
    for (int j = 0; j < h.n; j++)
        if (e.contacts[j].force == 0.0)
            top = j;
    assert_true(top >= 0);
    double v = f->y[L->ball_speed + (size_t)top];
    double want = h.mu * v * v / h.pitch_r * tanh((h.v1 - v) / h.slip); /* m cancels */
    assert_rel(got[L->ball_speed + (size_t)top], want, REL_TOL);
    assert_true(want != 0.0);
}

/* ---- (c): a ball on the damaged raceway --------------------------------- */

/* One ball at each kind of place of the recess (entry ramp, the recess
 * off its centre and at it, exit ramp), the others on the groove, under a
 * displacement deep enough (40 um down) that it is loaded even at the
 * recess centre, where it sinks some 27 um. */
static void rhs_ball_on_the_recess(void **state)
{
    fixture *f = *state;
    double psi[4];
    assert_int_equal(cf_geom_boundaries(f->b, psi), CF_OK);
    const struct {
        double phi;
        cf_region region;
    } places[] = {
        {0.5 * (psi[0] + psi[1]), CF_REGION_ENTRY},
        {0.75 * psi[1] + 0.25 * psi[2], CF_REGION_RECESS},
        {0.5 * (psi[1] + psi[2]), CF_REGION_RECESS},
        {0.5 * (psi[2] + psi[3]), CF_REGION_EXIT},
    };
    static const double deep[3] = {2e-6, -40e-6, 10e-6};
    const int ball = 3;
    double r = bearing_value(f->b, CF_PARAM_BALL_DIAMETER) / 2.0;
    for (size_t c = 0; c < sizeof places / sizeof places[0]; c++) {
        set_ring(f, deep, ring_vel);
        set_balls(f, places[c].phi - 2.0 * PI * ball / f->m.n);
        *ball_angle(f, ball) = places[c].phi;
        cf_region region;
        assert_int_equal(cf_geom_region(f->b, places[c].phi, &region), CF_OK);
        assert_int_equal(region, places[c].region);
        expectation e;
        double got[STATE_MAX];
        check_state(f, &e, got);
        /* what makes the place the recess: a sink, a smaller rolling radius,
         * and still a load */
        double sink;
        assert_int_equal(cf_geom_sink(f->b, places[c].phi, &sink), CF_OK);
        assert_true(sink > 0.0);
        assert_true(e.contacts[ball].rolling_radius < r);
        assert_true(e.contacts[ball].force > 0.0);
    }
}

/* ---- (d): two balls pressed together ------------------------------------ */

/* Move the ball ahead of ball j back until the two are pressed by PRESS. */
static void press_pair(fixture *f, int j)
{
    hand h = hand_of(f);
    int ahead = (j + 1) % h.n;
    double dphi = 2.0 * asin((2.0 * h.ball_r - PRESS) / (2.0 * h.pitch_r));
    *ball_angle(f, ahead) = *ball_angle(f, j) + dphi - (ahead == 0 ? 2.0 * PI : 0.0);
}

/* An approach speed, m/s, at which eq 2.9 finds a compressive load for
 * the pressed pair; at 0.5 m/s it finds none. */
#define LOAD_SPEED 0.1

/* Pair j's record as the model keeps it, the only one: the approach speed
 * and eq 2.5's delta* for it (from the collision module), touching or not.
 * A pair that has stopped touching keeps its last record, so "not
 * touching" is tried with one. */
static void set_record(fixture *f, const hand *h, int j, int touching, double dv)
{
    cf_impact imp = CF_IMPACT_INIT;
    assert_int_equal(cf_collision_impact(f->b, dv, h->spin, h->mu, &imp), CF_OK);
    memset(f->pairs, 0, sizeof f->pairs);
    f->pairs[j] = (cfi_pair){touching, dv, imp.delta_max, 0.0, 0.0, 0};
}

/* The pairs that are tried: one inside the set and the one across ball 0,
 * whose angles differ by a turn less than their separation. */
static const int pressed_pairs[] = {3, 9};

/* A pair pressed together, not marked touching: forces K_bb (-gap)^1.5,
 * equal and opposite on the two balls, no eq 2.9 load on the ring. */
static void rhs_pressed_pair_pushes_both_balls(void **state)
{
    fixture *f = *state;
    hand h = hand_of(f);
    const cfi_state_layout *L = &f->m.state;
    for (size_t c = 0; c < sizeof pressed_pairs / sizeof pressed_pairs[0]; c++) {
        int j = pressed_pairs[c], ahead = (j + 1) % h.n;
        set_groove_state(f);
        press_pair(f, j);
        set_record(f, &h, j, 0, LOAD_SPEED);
        expectation e;
        double got[STATE_MAX];
        check_state(f, &e, got);
        /* the pair's force alone, from the accelerations less the tractions:
         * within the slack check_rhs allowed, and the rounding of that
         * subtraction */
        size_t back = L->ball_speed + (size_t)j, on = L->ball_speed + (size_t)ahead;
        double t_back = e.traction[j] / h.ball_mass, t_on = e.traction[ahead] / h.ball_mass;
        double gap = gap_of(&h, f->y + L->ball_angle, j);
        assert_abs(gap, -PRESS, gap_rounding(&h));
        double want = h.k_bb * pow(-gap, 1.5) / h.ball_mass;
        assert_true(want > 0.0);
        assert_abs(t_back - got[back], want,
                   e.slack[back] + DBL_EPSILON * (fabs(t_back) + fabs(got[back])));
        assert_abs(got[on] - t_on, want,
                   e.slack[on] + DBL_EPSILON * (fabs(t_on) + fabs(got[on])));
    }
}

/* The same pair marked touching with an impact record: eq 2.9's load along
 * the trailing ball's contact line, from cf_collision_inner_ring_load; at an
 * approach speed where eq 2.9 gives no compressive load, or with no
 * approach speed, none. */
static void rhs_touching_pair_loads_the_ring(void **state)
{
    fixture *f = *state;
    hand h = hand_of(f);
    const cfi_state_layout *L = &f->m.state;
    for (size_t c = 0; c < sizeof pressed_pairs / sizeof pressed_pairs[0]; c++) {
        int j = pressed_pairs[c];
        set_groove_state(f);
        press_pair(f, j);
        set_record(f, &h, j, 0, LOAD_SPEED);
        expectation apart_e, touch_e;
        double apart[STATE_MAX], touch[STATE_MAX];
        check_state(f, &apart_e, apart);
        /* m/s: a load, none by eq 2.9, no approach (so no record) */
        const double speeds[] = {LOAD_SPEED, 0.5, 0.0};
        for (size_t s = 0; s < sizeof speeds / sizeof speeds[0]; s++) {
            set_record(f, &h, j, 1, speeds[s]);
            check_state(f, &touch_e, touch);
            double force = pair_force(&h, gap_of(&h, f->y + L->ball_angle, j)), q;
            if (speeds[s] > 0.0) {
                assert_int_equal(cf_collision_inner_ring_load(f->b, force, h.spin, speeds[s],
                                                              f->pairs[j].delta_max, h.mu, &q),
                                 CF_OK);
            } else {
                q = 0.0;
            }
            const double *n = touch_e.contacts[j].n;
            for (int i = 0; i < 3; i++) {
                size_t k = L->ring_vel + (size_t)i;
                if (q > 0.0) /* the extra acceleration -q n / m_i */
                    assert_abs(touch[k] - apart[k], -q * n[i] / h.ring_mass,
                               touch_e.slack[k] + apart_e.slack[k]);
                else /* no load: the very same ring acceleration */
                    assert_memory_equal(&touch[k], &apart[k], sizeof touch[k]);
            }
            /* the balls do not feel eq 2.9: it is the ring's load */
            assert_memory_equal(touch + L->ball_speed, apart + L->ball_speed,
                                (size_t)h.n * sizeof *touch);
            /* the first speed is chosen for a load, the second for none */
            if (s == 0)
                assert_true(q > 0.0);
            if (s == 1)
                assert_true(q < 0.0);
        }
    }
}

/* ---- the event functions ------------------------------------------------ */

/* The slots of state.h, each with a sentinel around, at the state y. */
static void events_at(fixture *f, double *g)
{
    size_t count = cfi_event_count(f->m.n, 0);
    assert_true(count < SLOTS_MAX);
    for (size_t k = 0; k < SLOTS_MAX; k++)
        g[k] = NAN;
    cfi_model_events(0.0, f->y, g, &f->m);
    for (size_t k = 0; k < count; k++)
        assert_false(isnan(g[k])); /* every slot written */
    assert_true(isnan(g[count]));  /* and none beyond */
}

/* The approach slot is the approach of eq 3.4 (within the roundings of the
 * terms it is the difference of), the gap slot cfi_pair_gap (which forms
 * it the other way round: gap_rounding) and the hand's gap. A pressed pair
 * makes one gap negative. */
static void events_approach_and_gap_slots(void **state)
{
    fixture *f = *state;
    set_groove_state(f);
    press_pair(f, pressed_pairs[0]);
    hand h = hand_of(f);
    const double *pos = f->y + f->m.state.ring_pos, *phi = f->y + f->m.state.ball_angle;
    double g[SLOTS_MAX];
    events_at(f, g);
    int pressed = 0;
    for (int j = 0; j < h.n; j++) {
        contact c = contact_of(&h, pos, phi[j]);
        assert_abs(g[cfi_event_index(j, CFI_SLOT_APPROACH)], c.approach, REL_TOL * c.scale);
        double gap = g[cfi_event_index(j, CFI_SLOT_GAP)];
        assert_abs(gap, cfi_pair_gap(&f->m, f->y, j), gap_rounding(&h));
        assert_abs(gap, gap_of(&h, phi, j), gap_rounding(&h));
        pressed += gap < 0.0;
    }
    assert_int_equal(pressed, 1);
}

/* A boundary slot changes sign as a ball crosses its psi_k, rising, and no
 * other slot of any ball does: the set is laid out with ball 2 a hair
 * (1e-9 rad, far above the angles' rounding of 1e-15 rad) before psi_k, then
 * as far after it. */
static void events_boundary_slots(void **state)
{
    fixture *f = *state;
    const int ball = 2;
    const double hair = 1e-9;
    double psi[4];
    assert_int_equal(cf_geom_boundaries(f->b, psi), CF_OK);
    set_ring(f, groove_xyz, ring_vel);
    for (int k = 0; k < 4; k++) {
        double before[SLOTS_MAX], after[SLOTS_MAX];
        set_balls(f, psi[k] - hair - 2.0 * PI * ball / f->m.n);
        *ball_angle(f, ball) = psi[k] - hair;
        events_at(f, before);
        for (int j = 0; j < f->m.n; j++)
            *ball_angle(f, j) += 2.0 * hair;
        events_at(f, after);
        for (int j = 0; j < f->m.n; j++) {
            for (int l = 0; l < 4; l++) {
                size_t slot = cfi_event_index(j, CFI_SLOT_BOUNDARY + l);
                if (j == ball && l == k) {
                    assert_true(before[slot] < 0.0);
                    assert_true(after[slot] > 0.0);
                } else {
                    assert_true((before[slot] < 0.0) == (after[slot] < 0.0));
                }
            }
        }
    }
}

#define TEST(f) cmocka_unit_test_setup_teardown(f, setup, teardown)

int main(void)
{
    const struct CMUnitTest tests[] = {
        TEST(rhs_on_the_groove),
        TEST(rhs_with_a_given_axial_load),
        TEST(rhs_unloaded_ball_keeps_centrifugal_traction),
        TEST(rhs_ball_on_the_recess),
        TEST(rhs_pressed_pair_pushes_both_balls),
        TEST(rhs_touching_pair_loads_the_ring),
        TEST(events_approach_and_gap_slots),
        TEST(events_boundary_slots),
    };
    return cmocka_run_group_tests_name("model", tests, NULL, NULL);
}
