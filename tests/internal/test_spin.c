/*
 * test_spin.c - the spin ball model's switches from stick to slip, seen
 * inside a run (the discrete state of lib/model is not public): each is
 * located where the traction a contact needs to keep rolling crosses
 * mu Q, computed here from the equations of docs/model.md.
 *
 * The run: the paper's bearing under the spin model with gravity along -y
 * (a horizontal shaft, 100 m/s^2 so that it matters) and a low friction
 * (0.005), so that the balls' rolling needs a traction that some contacts
 * cannot give as the balls go round: near the top, where the ring barely
 * loads them and gravity pulls them along the orbit. On the groove, with
 * both contacts sticking, v and omega cannot change, so
 *     F_i + F_o = -P,   R F_i - R F_o = 0:   F_i = F_o = -P / 2,
 * P the other forces along the orbit: gravity's -m g cos(phi) and the
 * part of the ring force that the ring's sideways shift leans into the
 * orbit, -Q (d delta / d phi) / r_m. With one contact slipping at
 * -mu Q sgn, the sticking one keeps its slip's rate 0:
 *     F_k (1/m + R^2/I) = -(P + F_l)/m + R^2 F_l / I   (k, l the two contacts;
 *     the arms are +R inner, -R outer, so R^2 enters with a k-l sign),
 * solved below by hand for either. Q_i is the model's contact force (its
 * own tests check it), Q_o = Q_i + m v^2 / r_m - m g sin(phi).
 *
 * Then, at the defaults, that a sticking contact begins to slip only where
 * its friction gives out, never on the integrator's drift alone; and that
 * sticking holds the slip's rate at 0 wherever a ball stands, on the part
 * of the groove the outline's window reaches included.
 *
 * And the model's end-of-step call (cfi_model_rhs_end), which shares one
 * solution of the balls among the right-hand side, the event functions and
 * the collision horizon, against the three called apart, and the ring's
 * rows the samples take (cfi_model_ring_derivative) against the
 * right-hand side's; and the settling
 * after a step read from the event values against the settling solved.
 */
#include <string.h>

#include "model_fixture.h"
#include "sim/simulation_internal.h"

#define PI 3.14159265358979323846

/*
 * The switch is a root of mu Q_k - |F_k|, bracketed to 1e-12 s on the
 * step's dense output, and the step ends there with the dense output's
 * state: the one on which the margin has crossed 0. So at the switch
 * |F_k| / (mu Q_k) - 1 lies in [0, 1e-12 s times its rate], and the rate of
 * a load that changes by all of itself within a step (0.1 ms) at the most is
 * 1e4 /s: 1e-8, far above the rounding of the hand formula against the
 * model's (some 1e-14).
 */
#define SWITCH_TOL 1e-8

typedef struct ball_at {
    double phi, v, omega, q_i, q_o, push; /* rad, m/s, rad/s, N, N, N */
} ball_at;

/* Ball j at the integrator's state, from the layout and the model's own
 * contact. */
static ball_at ball_of(const cf_sim *s, int j)
{
    const cfi_model *m = &s->model;
    const cfi_state_layout *L = &m->state;
    const double *y = s->y;
    ball_at b;
    b.phi = y[L->ball_angle + j];
    b.v = y[L->ball_speed + j];
    b.omega = y[L->ball_spin + j];
    cfi_ball_contact c = cfi_model_ball_contact(m, y, j);
    double weight = m->ball_mass * m->gravity, pose[CFI_POSE];
    cfi_model_pose(m, y, pose);
    /* d delta / d phi of the ring's shift: its radial part along the
     * turned radial direction, n_r (-x sin phi + y cos phi) */
    double lean = -pose[0] * c.line.normal[1] + pose[1] * c.line.normal[0];
    b.q_i = c.force;
    b.q_o = c.force + m->ball_mass * b.v * b.v / m->pitch_r - weight * sin(b.phi);
    b.push = -weight * cos(b.phi) - c.force * lean / m->pitch_r;
    return b;
}

/* The forces at both contacts under the grips g (0 sticks), by hand. */
static void forces_by_hand(const cfi_model *m, const ball_at *b, cfi_grip g, double f[2])
{
    const double arm[2] = {m->ball_r, -m->ball_r}, load[2] = {b->q_i, b->q_o};
    const int mode[2] = {g.inner, g.outer};
    double per_m = 1.0 / m->ball_mass, per_i = 1.0 / m->ball_inertia;
    if (mode[0] == 0 && mode[1] == 0) {
        f[0] = f[1] = -b->push / 2.0;
        return;
    }
    for (int k = 0; k < 2; k++)
        f[k] = -m->mu * load[k] * mode[k];
    for (int k = 0; k < 2; k++) {
        if (mode[k] != 0)
            continue;
        int l = 1 - k;
        f[k] = (-(b->push + f[l]) * per_m - arm[k] * arm[l] * f[l] * per_i) /
               (per_m + arm[k] * arm[k] * per_i);
    }
}

static int mode_of(cfi_grip g, int k) { return k == 0 ? g.inner : g.outer; }

static void stick_to_slip_located(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    d.ball_model = CF_BALL_MODEL_SPIN;
    d.gravity = 100.0;
    d.friction = 0.005;
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create_from(b, &d, &s), CF_OK);
    const cfi_model *m = &s->model;
    double steps = -1.0, worst = 0.0;
    int checked = 0;
    for (int k = 1; k <= 40000 && checked < 20; k++) {
        assert_int_equal(cf_sim_advance(s, k * 1e-6), CF_OK);
        double now = (double)(s->base_steps + s->ode.n_accepted);
        if (now == steps)
            continue; /* no new step: nothing switched */
        steps = now;
        for (int j = 0; j < m->n; j++) {
            for (int c = 0; c < 2; c++) {
                size_t slot = cfi_spin_event_index(m->n, j, CFI_SLOT_INNER + c);
                if (mode_of(s->grips_before[j], c) != 0 || mode_of(m->grips[j], c) == 0 ||
                    !cfi_root_direction(s->ode.fired, s->ode.n_fired, slot) ||
                    m->regions[j] != CF_REGION_CONVENTIONAL)
                    continue;
                ball_at at = ball_of(s, j);
                double f[2], limit = m->mu * (c == 0 ? at.q_i : at.q_o);
                forces_by_hand(m, &at, s->grips_before[j], f);
                double excess = fabs(f[c]) / limit - 1.0;
                worst = fmax(worst, fabs(excess));
                checked++;
                assert_true(excess >= -SWITCH_TOL && excess <= SWITCH_TOL);
                /* it slips against the force it could not get */
                assert_int_equal(mode_of(m->grips[j], c), f[c] > 0.0 ? -1 : 1);
            }
        }
    }
    print_message("%d switches from stick to slip on the groove, |F| / (mu Q) - 1 within %.2g\n",
                  checked, worst);
    assert_true(checked >= 3);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* cfi_model_rhs_end at the states of a run of bunched balls (collisions,
 * pairs touching and stuck, contacts switching), the tilts free and
 * gravity on: bitwise what cfi_model_rhs, cfi_model_events and
 * cfi_model_horizon give one by one, under each ball model and traction
 * law; and cfi_model_ring_derivative bitwise the ring's rows of it. */
static void check_rhs_end(double ball_model, double traction)
{
    cf_bearing *b = paper_bearing();
    cf_sim_def d = cf_sim_default_def();
    d.ball_model = ball_model;
    d.traction = traction;
    d.ball_start = CF_START_BUNCHED;
    d.restitution = 0.9;
    d.gravity = 9.81;
    d.ring_tilts = 1.0;
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create_from(b, &d, &s), CF_OK);
    int touching = 0;
    for (int k = 1; k <= 60; k++) {
        assert_int_equal(cf_sim_advance(s, k * 5e-4), CF_OK);
        void *m = &s->model;
        size_t n = s->model.state.size, events = cfi_event_count(s->model.n, 1);
        double f[2][CFI_STATE_MAX], g[2][CFI_STATE_MAX], horizon[2];
        memset(f, 0, sizeof f);
        memset(g, 0, sizeof g);
        cfi_model_rhs(s->t, s->y, f[0], m);
        cfi_model_events(s->t, s->y, g[0], m);
        horizon[0] = cfi_model_horizon(s->t, s->y, m);
        cfi_model_rhs_end(s->t, s->y, f[1], g[1], &horizon[1], m);
        assert_memory_equal(f[0], f[1], n * sizeof f[0][0]);
        /* the ring's rows alone: the balls' rows of f[1] are left as they were */
        cfi_model_ring_derivative(m, s->y, f[1]);
        assert_memory_equal(f[0], f[1], n * sizeof f[0][0]);
        assert_memory_equal(g[0], g[1], events * sizeof g[0][0]);
        assert_memory_equal(&horizon[0], &horizon[1], sizeof horizon[0]);
        for (int j = 0; j < s->model.n; j++)
            touching += s->model.pairs[j].touching;
    }
    assert_true(touching > 0); /* the states had balls in contact */
    cf_sim_free(s);
    cf_bearing_free(b);
}

static void rhs_end_is_the_three_calls(void **state)
{
    (void)state;
    check_rhs_end(CF_BALL_MODEL_SPIN, CF_TRACTION_COULOMB);
    check_rhs_end(CF_BALL_MODEL_SPIN, CF_TRACTION_TANH);
    check_rhs_end(CF_BALL_MODEL_ORBITAL, CF_TRACTION_COULOMB);
}

/* The model of s with its discrete state as it was before the last step
 * (the driver's record), in copies of its own (pairs, grips: n each). */
static cfi_model before_last_step(const cf_sim *s, cfi_pair *pairs, cfi_grip *grips)
{
    cfi_model m = s->model;
    memcpy(pairs, s->pairs_before, (size_t)m.n * sizeof *pairs);
    memcpy(grips, s->grips_before, (size_t)m.n * sizeof *grips);
    m.pairs = pairs;
    m.grips = grips;
    return m;
}

/* The settling at the end of each step of a run, redone from the discrete
 * state before the step with no root fired: read from the event values
 * (which skips the balls' solution where every margin holds) and solved
 * again, bitwise the same grips, pairs, state and answer; some of the
 * steps switch something, so both ways are taken. */
static int check_settling(const cf_sim_def *d, int steps)
{
    cf_bearing *b = paper_bearing();
    cf_sim *s = NULL;
    int switched = 0;
    assert_int_equal(cf_sim_create_from(b, d, &s), CF_OK);
    for (int k = 1; k <= steps; k++) {
        assert_int_equal(cf_sim_advance(s, k * 2e-5), CF_OK);
        cfi_pair pairs[2][CFI_MAX_BALLS];
        cfi_grip grips[2][CFI_MAX_BALLS];
        cfi_model m[2] = {before_last_step(s, pairs[0], grips[0]),
                          before_last_step(s, pairs[1], grips[1])};
        double y[2][CFI_STATE_MAX], g[CFI_STATE_MAX];
        size_t n = m[0].state.size;
        memcpy(y[0], s->y, n * sizeof *s->y);
        memcpy(y[1], s->y, n * sizeof *s->y);
        cfi_model_events(s->t, s->y, g, &m[0]);
        int by_margins = cfi_model_settle_spins(&m[0], y[0], NULL, 0, NULL, g);
        int solved = cfi_model_settle_spins(&m[1], y[1], NULL, 0, NULL, NULL);
        assert_int_equal(by_margins, solved);
        assert_memory_equal(grips[0], grips[1], (size_t)m[0].n * sizeof grips[0][0]);
        assert_memory_equal(pairs[0], pairs[1], (size_t)m[0].n * sizeof pairs[0][0]);
        assert_memory_equal(y[0], y[1], n * sizeof y[0][0]);
        switched += solved;
    }
    cf_sim_free(s);
    cf_bearing_free(b);
    return switched;
}

static void settling_by_margins(void **state)
{
    (void)state;
    cf_sim_def d = cf_sim_default_def();
    d.ball_model = CF_BALL_MODEL_SPIN;
    d.gravity = 100.0;
    d.friction = 0.005; /* contacts switching as the balls go round (above) */
    int race = check_settling(&d, 2000);
    d = cf_sim_default_def();
    d.ball_model = CF_BALL_MODEL_SPIN;
    d.ball_start = CF_START_BUNCHED; /* pairs touching, sticking and sliding */
    int pairs = check_settling(&d, 2000);
    print_message("settling redone at 2 x 2000 steps: %d and %d switched\n", race, pairs);
    assert_true(race > 0);
    assert_true(pairs > 0);
}

/* Whether ball j of the run has a root of its own among those that ended
 * the last step. */
static int own_root(const cf_sim *s, int j)
{
    const cfi_model *m = &s->model;
    for (size_t q = 0; q < s->ode.n_fired; q++) {
        size_t k = s->ode.fired[q].k;
        int ball = k < cfi_event_count(m->n, 0)
                       ? (int)(k / CFI_SLOTS_PER_BALL)
                       : (int)((k - cfi_event_count(m->n, 0)) / CFI_SPIN_SLOTS);
        if (ball == j)
            return 1;
    }
    return 0;
}

/*
 * Over 0.1 s of the paper's scenario at the defaults (ten balls, each
 * through the recess once or more), a sticking race contact begins to slip
 * only where its friction gives out: at a step that a root of its own ball
 * ended (its margin, or its neighbour's contact whose switch moves its
 * force, or a boundary), where its ball has just crossed into another
 * region, or where its load has vanished. A slip that the integrator's
 * drift alone left on a sticking contact (passing a kink of the rolling
 * radius's slope) is projected away instead; taken for a slip, it made
 * 79 of the 133 switches of the first 0.1 s on their own, each undone within
 * microseconds.
 */
static void slips_only_where_friction_gives_out(void **state)
{
    (void)state;
    cf_bearing *b = paper_bearing();
    cf_sim *s = NULL;
    assert_int_equal(cf_sim_create(b, &s), CF_OK);
    const cfi_model *m = &s->model;
    double steps = -1.0;
    int switches = 0;
    for (int k = 1; k <= 10000; k++) {
        assert_int_equal(cf_sim_advance(s, k * 1e-5), CF_OK);
        double now = (double)(s->base_steps + s->ode.n_accepted);
        if (now == steps)
            continue;
        steps = now;
        for (int j = 0; j < m->n; j++) {
            for (int c = 0; c < 2; c++) {
                if (mode_of(s->grips_before[j], c) != 0 || mode_of(m->grips[j], c) == 0)
                    continue;
                switches++;
                int crossed = s->regions_before[j] != m->regions[j];
                int unloaded = !(cfi_model_ball_contact(m, s->y, j).force > 0.0);
                assert_true(own_root(s, j) || crossed || unloaded);
            }
        }
    }
    print_message("%d switches from stick to slip in 0.1 s, each where friction gave out\n",
                  switches);
    assert_true(switches > 0);
    cf_sim_free(s);
    cf_bearing_free(b);
}

/* The slip rate of ball 0's outer contact under both contacts sticking at
 * angle phi, rolling (both slips 0), from the right-hand side: v' - rho w'
 * - rho'(phi) phi' w, rho' by a central difference of the raceway the ball
 * is held in (step 1e-7 rad). */
static double outer_slip_rate(fixture *f, double *y, double phi)
{
    cfi_model *m = &f->m;
    const cfi_state_layout *L = &m->state;
    double dydt[STATE_MAX], h = 1e-7;
    cfi_raceway r = cfi_raceway_at(&m->recess, phi);
    f->regions[0] = r.region;
    double rho = r.rolling_radius, w = m->inner_speed / (m->ball_r + rho);
    y[L->ball_angle] = phi;
    y[L->ball_speed] = rho * w;
    y[L->ball_spin] = w;
    assert_int_equal(cfi_model_rhs(0.0, y, dydt, m), 0);
    double slope = (cfi_raceway_in(&m->recess, phi + h, r.region).rolling_radius -
                    cfi_raceway_in(&m->recess, phi - h, r.region).rolling_radius) /
                   (2.0 * h);
    return dydt[L->ball_speed] - rho * dydt[L->ball_spin] - slope * dydt[L->ball_angle] * w;
}

static int setup_spin(void **state)
{
    int rc = fixture_setup(state, CF_CONTACT_GROOVE);
    fixture *f = *state;
    f->opt[CF_SIM_BALL_MODEL] = CF_BALL_MODEL_SPIN;
    fixture_build(f);
    return rc;
}

/*
 * Sticking holds both slips' rates at 0 wherever a ball stands: across the
 * recess of a damage narrower than the outline's window (w_d = 0.05 mm
 * against a = 0.2 mm), whose mean then reaches past psi_1 and psi_4 onto
 * the groove, where the rolling radius varies in the conventional region
 * too. The ring is shifted 8 um towards the recess so that ball 0 is
 * loaded. The residue is rounding: the terms are of some 100 m/s^2, and
 * the central difference's rounding, 1e-16 rho / 1e-7 rad times phi' w
 * (some 2e4 /s^2), is 2e-7 m/s^2; 1e-3 m/s^2 is allowed, where leaving out
 * rho' phi' w on the groove (as 1.2 first did) erred by up to 15 m/s^2.
 */
static void stick_holds_the_slip_rate(void **state)
{
    fixture *f = *state;
    assert_int_equal(cf_bearing_set(f->b, CF_PARAM_DAMAGE_WIDTH, 5e-5), CF_OK);
    fixture_build(f);
    cfi_model *m = &f->m;
    const cfi_state_layout *L = &m->state;
    double y[STATE_MAX] = {0}, c = m->recess.centre, worst = 0.0;
    assert_int_equal(cfi_model_start(m, y, 0), CF_OK);
    y[L->ring_pos] = 8e-6 * cos(c);
    y[L->ring_pos + 1] = 8e-6 * sin(c);
    for (int j = 0; j < m->n; j++)
        m->grips[j] = (cfi_grip){0, 0};
    double lo = m->recess.off[0] - m->recess.reach - 2e-3, hi = m->recess.off[3] + 2e-3;
    int on_reached_groove = 0;
    for (int k = 0; k <= 4000; k++) {
        double phi = c + lo + (hi - lo) * k / 4000.0;
        worst = fmax(worst, fabs(outer_slip_rate(f, y, phi)));
        cfi_raceway r = cfi_raceway_at(&m->recess, phi);
        on_reached_groove += r.region == CF_REGION_CONVENTIONAL && r.offset > 0.0;
    }
    print_message("sticking slip rate within %.2g m/s^2 across the recess, %d points on the "
                  "groove the window reaches\n", worst, on_reached_groove);
    assert_true(on_reached_groove > 10);
    assert_true(worst <= 1e-3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(stick_to_slip_located),
        cmocka_unit_test(rhs_end_is_the_three_calls),
        cmocka_unit_test(settling_by_margins),
        cmocka_unit_test(slips_only_where_friction_gives_out),
        cmocka_unit_test_setup_teardown(stick_holds_the_slip_rate, setup_spin, fixture_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
