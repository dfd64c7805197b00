/*
 * model.c - the model's constants, its start and its discrete state.
 *
 * The constants of the right-hand side come from the bearing and the
 * options once per change of options. Beside the ODE state the model keeps
 * what switches between steps: which ball pairs touch (with the impact
 * record eq 2.9 needs), which region each ball is in and, in the spin ball
 * model under Coulomb's law, whether each race contact sticks or slips and
 * which way each touching pair slides. After every accepted step the
 * driver hands over the step's located roots; the model updates that
 * discrete state and reports each change of a pair or a region as a
 * cf_event. The paper's ball model resets there the speed of a ball that
 * has just left its last contact.
 */
#include <string.h>

#include "model/collision_internal.h"
#include "model/model.h"

/* An angular-contact bearing under a radial load F_r stays seated only with
 * an axial load above F_r tan(alpha) / cos(2 pi / N) while the recess unloads
 * the bottom ball and its two neighbours carry F_r (1.24 F_r tan(alpha) for
 * N = 10, 1.41 for N = 8, 2 for N = 6): the automatic choice of a negative
 * CF_SIM_AXIAL_LOAD, 2 F_r tan(alpha), keeps it seated for N >= 6. */
#define AUTO_AXIAL_FACTOR 2.0

/* Absolute tolerances by kind of component: atol (m) for the ring's
 * displacement; the same error at the ring's contact frequency, of order
 * 1e4 rad/s for the paper's bearing, for its velocity; the same arc on the
 * pitch circle for the balls' angles; the velocity tolerance for their speeds. */
#define VELOCITY_SCALE 1e4

/* The region a ball enters as it passes psi_1 .. psi_4 going round. */
static const cf_region past_boundary[4] = {CF_REGION_ENTRY, CF_REGION_RECESS, CF_REGION_EXIT,
                                           CF_REGION_CONVENTIONAL};

void cfi_model_init(cfi_model *m, const cf_bearing *b, cfi_discrete state)
{
    *m = (cfi_model){0};
    m->bearing = b;
    m->n = (int)b->v[CF_PARAM_BALL_COUNT];
    m->state = cfi_state_layout_of(m->n, 0, 0);
    m->ball_r = cfi_ball_radius(b);
    m->pitch_r = 0.5 * b->v[CF_PARAM_PITCH_DIAMETER];
    m->pairs = state.pairs;
    m->regions = state.regions;
    m->grips = state.grips;
}

/* The ball model's options: its state, its traction law, the impact
 * damping of Hunt and Crossley (1975), gravity. */
static void build_balls(cfi_model *m, const double *opt, double alpha)
{
    m->ball_model = (cf_ball_model)opt[CF_SIM_BALL_MODEL];
    int spins = m->ball_model == CF_BALL_MODEL_SPIN;
    m->stick_slip = spins && opt[CF_SIM_TRACTION] == CF_TRACTION_COULOMB;
    m->state = cfi_state_layout_with(m->n, m->free_tilts, spins, m->housing_mass > 0.0,
                                     cfi_sensor_states(&m->sensor));
    m->impact_damping = 1.5 * (1.0 - opt[CF_SIM_RESTITUTION]);
    m->gravity = opt[CF_SIM_GRAVITY];
    m->ball_inertia = 0.4 * m->ball_mass * m->ball_r * m->ball_r;
    m->per_mass = 1.0 / m->ball_mass;
    m->per_inertia = 1.0 / m->ball_inertia;
    m->inner_speed = opt[CF_SIM_SHAFT_SPEED] * (m->pitch_r - m->ball_r * cos(alpha));
}

/* The ball's two contacts on the groove for its balance: K_i and K_o scaled
 * together where the bearing gives its own series K, so that in series they
 * are that K; the friction's Coulomb limit. */
static cfi_ball_springs springs_of(const cfi_model *m)
{
    const double *v = m->bearing->v;
    double d_w = v[CF_PARAM_BALL_DIAMETER];
    double scale = m->k.groove / cfi_series(m->k.inner, m->k.outer);
    return (cfi_ball_springs){scale * m->k.inner, scale * m->k.outer,
                              (v[CF_PARAM_INNER_GROOVE_RATIO] - 0.5) * d_w,
                              (v[CF_PARAM_OUTER_GROOVE_RATIO] - 0.5) * d_w, 0.0, 0.0, m->mu};
}

/* The fastest approach two balls can have: one at rest against one at the
 * inner race's surface speed 2 V_1; 1 m/s with the shaft at rest, where
 * only a placement moves them. */
#define FASTEST_APPROACH(v1) fmax(2.0 * (v1), 1.0)

/* Half the contact time of eq 2.7 at the fastest approach: the shortest
 * any collision lasts is twice this (T_c falls as dv^(-1/5)). */
static int contact_floor_of(cfi_model *m)
{
    cf_impact imp = CF_IMPACT_INIT; /* mu = 1: only eq 2.9's load depends on it */
    int rc = cf_collision_impact(m->bearing, FASTEST_APPROACH(m->rolling_speed), 0.0, 1.0, &imp);
    m->contact_floor = 0.5 * imp.contact_time;
    return rc;
}

int cfi_model_build(cfi_model *m, const double *opt)
{
    const cf_bearing *b = m->bearing;
    double hz, alpha = b->v[CF_PARAM_CONTACT_ANGLE];
    int rc;
    if ((rc = cfi_ball_stiffness_of(b, &m->k)) || (rc = cf_collision_stiffness(b, &m->k_bb)) ||
        (rc = cf_geom_frequency(b, CF_FREQ_BSF, opt[CF_SIM_SHAFT_SPEED], &hz)))
        return rc;
    m->recess = cfi_recess_layout(b);
    for (int k = 0; k < 4; k++) {
        double psi = m->recess.centre + m->recess.off[k];
        m->boundary_half[k][0] = sin(0.5 * psi);
        m->boundary_half[k][1] = cos(0.5 * psi);
    }
    m->contact = cfi_contact_frame_of(b, (cf_contact_model)opt[CF_SIM_CONTACT_MODEL]);
    m->tilt[0] = opt[CF_SIM_MISALIGNMENT_X];
    m->tilt[1] = opt[CF_SIM_MISALIGNMENT_Y];
    m->centrifugal = opt[CF_SIM_CENTRIFUGAL] != 0.0;
    m->gyroscopic = opt[CF_SIM_GYROSCOPIC] != 0.0;
    m->balanced = m->centrifugal || m->gyroscopic;
    if (m->balanced && m->contact.model != CF_CONTACT_GROOVE)
        return CF_EDOM; /* a fixed line has no room for the ball to move along */
    m->mu = opt[CF_SIM_FRICTION];
    m->springs = springs_of(m);
    m->free_tilts = opt[CF_SIM_RING_TILTS] != 0.0;
    m->moment[0] = opt[CF_SIM_MOMENT_X];
    m->moment[1] = opt[CF_SIM_MOMENT_Y];
    m->ball_mass = cfi_ball_mass(b);
    m->rolling_speed = cfi_conventional_speed(b, opt[CF_SIM_SHAFT_SPEED]);
    m->spin = 2.0 * CFI_PI * hz;
    m->ring_mass = opt[CF_SIM_RING_MASS];
    m->damping = opt[CF_SIM_DAMPING];
    m->tilt_inertia = opt[CF_SIM_TILT_INERTIA] > 0.0
                          ? opt[CF_SIM_TILT_INERTIA]
                          : 0.5 * m->ring_mass * m->contact.tilt_arm * m->contact.tilt_arm;
    m->tilt_damping = m->damping * m->tilt_inertia / m->ring_mass;
    m->radial_load = opt[CF_SIM_RADIAL_LOAD];
    m->axial_load = opt[CF_SIM_AXIAL_LOAD] >= 0.0
                        ? opt[CF_SIM_AXIAL_LOAD]
                        : AUTO_AXIAL_FACTOR * m->radial_load * tan(alpha);
    m->slip_speed = opt[CF_SIM_SLIP_SPEED];
    m->housing_mass = opt[CF_SIM_HOUSING_MASS];
    m->housing_stiffness = opt[CF_SIM_HOUSING_STIFFNESS];
    m->housing_damping = opt[CF_SIM_HOUSING_DAMPING];
    m->sensor = cfi_sensor_of(opt, m->record_rate);
    if ((rc = contact_floor_of(m)))
        return rc;
    build_balls(m, opt, alpha);
    return CF_OK;
}

int cfi_model_set_rate(cfi_model *m, double fs)
{
    double was = m->sensor.omega_c;
    m->record_rate = fs;
    cfi_sensor_follow_rate(&m->sensor, fs);
    return m->sensor.omega_c != was;
}

int cfi_model_same_layout(const cfi_state_layout *a, const cfi_state_layout *b)
{
    return a->tilts == b->tilts && a->spins == b->spins && a->housing == b->housing &&
           a->sensor_states == b->sensor_states;
}

void cfi_model_fill_atol(const cfi_model *m, double atol, double *tol)
{
    const cfi_state_layout *L = &m->state;
    for (int i = 0; i < 3; i++) {
        tol[L->ring_pos + i] = atol;
        tol[L->ring_vel + i] = atol * VELOCITY_SCALE;
    }
    for (int j = 0; j < m->n; j++) {
        tol[L->ball_angle + j] = atol / m->pitch_r;
        tol[L->ball_speed + j] = atol * VELOCITY_SCALE;
    }
    for (int i = 0; L->tilts && i < 2; i++) { /* the same error at the arm R_i */
        tol[L->ring_tilt + i] = atol / m->contact.tilt_arm;
        tol[L->tilt_rate + i] = atol * VELOCITY_SCALE / m->contact.tilt_arm;
    }
    for (int j = 0; L->spins && j < m->n; j++) /* the speed's error on the surface */
        tol[L->ball_spin + j] = atol * VELOCITY_SCALE / m->ball_r;
    for (int i = 0; L->housing && i < 2; i++) {
        tol[L->housing_pos + i] = atol;
        tol[L->housing_vel + i] = atol * VELOCITY_SCALE;
    }
    /* the acceleration's error at the same frequency */
    cfi_sensor_fill_atol(&m->sensor, atol * VELOCITY_SCALE * VELOCITY_SCALE, tol + L->sensor);
}

void cfi_model_event_directions(const cfi_model *m, int *dir)
{
    size_t orbital = cfi_event_count(m->n, 0), all = cfi_event_count(m->n, m->stick_slip);
    for (size_t k = 0; k < all; k++)
        dir[k] = k < orbital ? 0 : -1;
}

/* Free tilts start at rest at the equilibrium's, or at 0 with the ring. */
static void start_tilts(const cfi_model *m, double *y, const double *tilt)
{
    const cfi_state_layout *L = &m->state;
    for (int i = 0; L->tilts && i < 2; i++) {
        y[L->ring_tilt + i] = tilt ? tilt[i] : 0.0;
        y[L->tilt_rate + i] = 0.0;
    }
}

/* A housing starts at rest, at its static deflection under the balls'
 * reaction, which balances F_r at the ring's equilibrium (the radial load
 * is the only one in x and y: (0, -F_r / k_h)), or at 0 with the ring. The
 * ring stands at its pose relative to it. The sensor chain starts at rest:
 * at the equilibrium what it is mounted on does not accelerate. */
static void start_bodies(const cfi_model *m, double *y, int at_equilibrium)
{
    const cfi_state_layout *L = &m->state;
    for (int i = 0; L->housing && i < 2; i++) {
        double h = at_equilibrium && i == 1 ? -m->radial_load / m->housing_stiffness : 0.0;
        y[L->housing_pos + i] = h;
        y[L->housing_vel + i] = 0.0;
        y[L->ring_pos + i] += h;
    }
    for (int i = 0; i < L->sensor_states; i++)
        y[L->sensor + (size_t)i] = 0.0;
}

int cfi_model_start(cfi_model *m, double *y, int at_equilibrium)
{
    const cfi_state_layout *L = &m->state;
    double pose[CFI_POSE];
    if (at_equilibrium) {
        int rc = cfi_model_equilibrium(m, y, pose);
        if (rc != CF_OK)
            return rc;
        memcpy(y + L->ring_pos, pose, 3 * sizeof *y);
    }
    start_bodies(m, y, at_equilibrium);
    start_tilts(m, y, at_equilibrium ? pose + 3 : NULL);
    for (int j = 0; j < m->n; j++) {
        cfi_raceway r = cfi_raceway_at(&m->recess, y[L->ball_angle + j]);
        double *v = &y[L->ball_speed + j];
        /* the paper's balls, all apart at the start, roll as eq 2.2 says */
        if (isnan(*v) || m->ball_model == CF_BALL_MODEL_PAPER)
            *v = m->rolling_speed * r.rolling_radius / m->ball_r;
        if (L->spins)
            y[L->ball_spin + j] = *v / r.rolling_radius; /* rolling on the outer race */
        m->regions[j] = r.region;
        m->grips[j] = (cfi_grip){0, 0};
    }
    if (m->stick_slip)
        cfi_model_settle_spins(m, y, NULL, 0, NULL, NULL);
    return CF_OK;
}

static cf_event new_event(int type, int ball, double t)
{
    return (cf_event){sizeof(cf_event), type, ball, -1, t, 0.0, 0.0, 0.0};
}

/* Pair j starts or stops touching: record what eq 2.9 needs, report it. */
static int pair_changed(cfi_model *m, const cfi_step_end *end, int j, int touching)
{
    cfi_pair *p = &m->pairs[j];
    const double *speed = end->y + m->state.ball_speed;
    int ahead = (j + 1) % m->n;
    cf_event e =
        new_event(touching ? CF_EVENT_COLLISION_START : CF_EVENT_COLLISION_END, j, end->t);
    e.other = ahead;
    p->touching = touching;
    if (touching) {
        p->dv = speed[j] - speed[ahead];
        if (m->state.spins) {
            const double *w = end->y + m->state.ball_spin;
            p->slip = w[j] + w[ahead] >= 0.0 ? 1 : -1;
        }
        p->t_start = end->t;
        p->peak_force = 0.0;
        p->delta_max = p->dv > 0.0 ? cfi_collision_delta_max(m->bearing, m->k_bb, p->dv) : 0.0;
        e.speed = p->dv;
    } else {
        e.peak_force = p->peak_force;
        e.duration = end->t - p->t_start;
    }
    return end->report(end->ctx, &e);
}

static int fired(const cfi_step_end *end, int ball, int slot)
{
    return cfi_root_direction(end->roots, end->n_roots, cfi_event_index(ball, slot));
}

/* released[j] is set when pair j stops touching. */
static int update_pairs(cfi_model *m, const cfi_step_end *end, int *changed, double *min_gap,
                        unsigned char *released)
{
    for (int j = 0; j < m->n; j++) {
        cfi_pair *p = &m->pairs[j];
        double gap = cfi_pair_gap(m, end->y, j);
        *min_gap = fmin(*min_gap, gap);
        int dir = fired(end, j, CFI_SLOT_GAP);
        int touching = dir != 0 ? dir < 0 : gap < 0.0; /* a located root decides */
        if (touching)
            p->peak_force = fmax(p->peak_force, cfi_pair_force(m, gap));
        if (touching != p->touching) {
            *changed = 1;
            released[j] = !touching;
            if (pair_changed(m, end, j, touching) != 0)
                return CF_ESTOPPED;
        }
    }
    return CF_OK;
}

/* Where ball j is after the step. A located boundary root decides, as a
 * located gap root does for a pair: the step ends at the crossing, and the
 * boundary's own function has fired there, but the region read from the
 * angle would need the angle past psi_k by more than the rounding of
 * either, which a root within 1e-12 s of the crossing does not give.
 * The balls go round one way, so the last boundary passed names the region
 * (two fire at once only where they coincide, for w_d = 0). */
static int region_after(const cfi_model *m, const cfi_step_end *end, int j, double phi)
{
    for (int k = 3; k >= 0; k--)
        if (fired(end, j, CFI_SLOT_BOUNDARY + k) != 0)
            return past_boundary[k];
    return cfi_raceway_at(&m->recess, phi).region;
}

/* crossed[j] is set when ball j changes region. */
static int update_regions(cfi_model *m, const cfi_step_end *end, unsigned char *crossed)
{
    const double *phi = end->y + m->state.ball_angle;
    for (int j = 0; j < m->n; j++) {
        int now = region_after(m, end, j, phi[j]), was = m->regions[j];
        m->regions[j] = now;
        crossed[j] = now != was;
        if ((was == CF_REGION_CONVENTIONAL) == (now == CF_REGION_CONVENTIONAL))
            continue;
        cf_event e = new_event(
            now == CF_REGION_CONVENTIONAL ? CF_EVENT_RECESS_LEAVE : CF_EVENT_RECESS_ENTER, j,
            end->t);
        if (end->report(end->ctx, &e) != 0)
            return CF_ESTOPPED;
    }
    return CF_OK;
}

/* Whether the ring is still among the balls: a displacement of a ball's
 * diameter in any direction has left the bearing, which no model of
 * contacts describes; an integrator that has gone unstable gets there
 * long before its state overflows. */
static int ring_in_bearing(const cfi_model *m, const double *y)
{
    double pos[CFI_POSE], limit = 2.0 * m->ball_r;
    cfi_model_pose(m, y, pos);
    return fabs(pos[0]) < limit && fabs(pos[1]) < limit && fabs(pos[2]) < limit;
}

/* The paper's ball model: each ball of a pair that has parted and that
 * touches no other now moves at the rolling speed of where it stands. */
static int release_balls(cfi_model *m, double *y, const unsigned char *released)
{
    int reset = 0;
    for (int j = 0; j < m->n; j++) {
        if (!released[j])
            continue;
        for (int k = j; k <= j + 1; k++) {
            int ball = k % m->n;
            double slope;
            if (!cfi_ball_touching(m, ball)) {
                y[m->state.ball_speed + ball] =
                    cfi_rolling_speed_at(m, ball, y[m->state.ball_angle + ball], &slope);
                reset = 1;
            }
        }
    }
    return reset;
}

/* The ball model's own discrete state, after the pairs'; the event values
 * at the step's end still hold for the balls unless a pair changed. */
static int update_balls(cfi_model *m, const cfi_step_end *end, const unsigned char *released,
                        const unsigned char *crossed, int pairs_changed)
{
    int changed = 0;
    if (m->stick_slip)
        changed |= cfi_model_settle_spins(m, end->y, end->roots, end->n_roots, crossed,
                                          pairs_changed ? NULL : end->g);
    if (m->ball_model == CF_BALL_MODEL_PAPER)
        changed |= release_balls(m, end->y, released);
    return changed;
}

/* A ball's region is part of the right-hand side (cfi_raceway_in), so a
 * crossing changes it as a pair's contact does. */
int cfi_model_after_step(cfi_model *m, const cfi_step_end *end, int *changed, double *min_gap)
{
    unsigned char released[CFI_MAX_BALLS] = {0}, crossed[CFI_MAX_BALLS] = {0};
    int pairs_changed = 0;
    if (!ring_in_bearing(m, end->y))
        return CF_ENONFINITE;
    int rc = update_pairs(m, end, &pairs_changed, min_gap, released);
    if (rc == CF_OK)
        rc = update_regions(m, end, crossed);
    if (pairs_changed || memchr(crossed, 1, (size_t)m->n))
        *changed = 1;
    if (rc == CF_OK && update_balls(m, end, released, crossed, pairs_changed))
        *changed = 1;
    return rc;
}
