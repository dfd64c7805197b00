/*
 * dynamics.c - the forces of eqs 3.4-3.9 on the inner ring and the balls.
 *
 * Each ball presses on the rings along its contact line with the Hertz force
 * of eq 3.5, its approach reduced by the recess's sink H (eqs 3.2, 3.4) and
 * its stiffness switched by region (eq 3.8); the ring sums the forces
 * (eq 3.6) with the loads and the damping (eq 3.9). Balls are pushed by
 * their neighbours through the ball-ball Hertz contact of eq 2.5 (with Hunt
 * and Crossley's damping when the restitution is below 1); while a
 * collision lasts, the trailing ball loads the ring as eq 2.9 says. By ball
 * model: each ball is driven toward the rolling speed of eq 2.2 by a
 * traction of at most mu Q_j and keeps its momentum when unloaded
 * (orbital); or that, but a ball touching no other is carried at the
 * rolling speed (paper); or the traction at each race contact and between
 * touching balls acts on the ball's orbit and its spin (spin, spin.h). The
 * event functions of state.h locate every switch of these terms.
 * docs/model.md gives the reasoning.
 */
#include <string.h>

#include "model/collision_internal.h"
#include "model/model.h"
#include "model/spin.h"

/* The approach speed below which an impact is damped as one at this speed,
 * m/s: less than its restitution asks. Balls pressed together part and
 * touch again at vanishing speeds, and Hunt and Crossley's damping,
 * 1.5 (1 - e) / v_in, would then be as stiff as the integrator can take;
 * the bearing's impacts come at 0.01-0.2 m/s (eq 2.2's Delta V is
 * 0.22 m/s at the paper's speed). */
#define IMPACT_FLOOR 1e-3


/* An angle held as the sine and cosine of its half. The contact normal
 * (cos phi = (c - s)(c + s), sin phi = 2 s c), the chord to the ball ahead
 * and the boundary functions all follow from it by products, so an
 * evaluation costs one sincos per ball: the trigonometry, not the physics,
 * is what the right-hand side spends its time on. */
typedef struct half_angle {
    double s, c;
} half_angle;

static half_angle half_of(double phi)
{
    return (half_angle){sin(0.5 * phi), cos(0.5 * phi)};
}

/* sin((a - b) / 2) from the halves of a and b. */
static double half_sine_between(half_angle a, half_angle b) { return a.s * b.c - a.c * b.s; }

static void halves_of(const cfi_model *d, const double *y, half_angle *h)
{
    const double *phi = y + d->state.ball_angle;
    for (int j = 0; j < d->n; j++)
        h[j] = half_of(phi[j]);
}

/* The half angle of the ball ahead of ball j. Ball 0 is ahead of ball N-1
 * by a turn more than their angles say, and a turn flips both signs of a
 * half angle. */
static half_angle ahead_of(const cfi_model *d, const half_angle *h, int j)
{
    if (j + 1 < d->n)
        return h[j + 1];
    return (half_angle){-h[0].s, -h[0].c};
}

static double cos_of(half_angle h) { return (h.c - h.s) * (h.c + h.s); }

static double sin_of(half_angle h) { return 2.0 * h.s * h.c; }

/* With the ball's balance: its two contacts from its own balance between
 * the grooves (ball_balance.h), the outer one on the groove or on both
 * recess edges (eq 3.8's two regimes, as the series stiffness has them), at
 * the ball's orbital speed, its gyroscopic friction held at held unless
 * NULL. The contact comes and goes by value, so that the hot caller's copy
 * stays in registers. */
CFI_NOINLINE static cfi_ball_contact balance_ball(const cfi_model *d, cfi_ball_contact c,
                                                  half_angle h, double speed,
                                                  const double *held)
{
    double spun = d->ball_mass * speed * speed / d->pitch_r, fc = d->centrifugal ? spun : 0.0;
    c.push[0] = c.push[1] = 0.0;
    if (!(c.line.centres[0] > 0.0)) {
        /* past the groove centre (contact.h): the ball is loose on the ring,
         * its centrifugal force on the outer race alone */
        c.force = 0.0;
        c.outer_load = fc;
        c.outer_line[0] = 1.0;
        c.outer_line[1] = 0.0;
        c.plane_hess[0] = c.plane_hess[1] = c.plane_hess[2] = 0.0;
        memset(c.plane_stiff, 0, sizeof c.plane_stiff);
        c.energy = 0.0;
        return c;
    }
    cfi_ball_springs k = d->springs;
    k.a_o += c.raceway.sink; /* the recess lowers the outer race under the ball */
    if (c.raceway.region != CF_REGION_CONVENTIONAL) {
        k.k_i = d->k.inner;
        k.k_o = cfi_edge_equivalent(d->k.edge, c.raceway.offset, d->ball_r);
    }
    k.fc = fc;
    k.gyro = d->gyroscopic ? 0.4 * spun : 0.0;
    cfi_ball_balance b = cfi_ball_balance_at(&k, c.line.centres[0], c.line.centres[1], held);
    c.force = b.load_i;
    c.line.approach = b.approach_i;
    c.line.normal[0] = b.n_i[0] * cos_of(h);
    c.line.normal[1] = b.n_i[0] * sin_of(h);
    c.line.normal[2] = b.n_i[1];
    c.outer_load = b.load_o;
    memcpy(c.outer_line, b.n_o, sizeof c.outer_line);
    memcpy(c.plane_hess, b.hess, sizeof c.plane_hess);
    memcpy(c.plane_stiff, b.stiff, sizeof c.plane_stiff);
    memcpy(c.push, b.push, sizeof c.push);
    c.energy = b.energy;
    return c;
}

/* A ball's contact (contact.h), its approach reduced by the sink H of
 * eqs 3.2 and 3.4, with eq 3.8's stiffness and eq 3.5's force; or with the
 * ball's balance, at its orbital speed (m/s), the gyroscopic friction held
 * at held unless NULL. */
static CFI_INLINE cfi_ball_contact contact_on(const cfi_model *d, const double *pose,
                                              cfi_raceway r, half_angle h, double speed,
                                              const double *held)
{
    cfi_ball_contact c;
    c.raceway = r;
    c.line = cfi_contact_line_at(&d->contact, pose, cos_of(h), sin_of(h), r.sink);
    if (d->balanced)
        return balance_ball(d, c, h, speed, held);
    double a = c.line.approach;
    double k = cfi_ball_stiffness_at(&d->k, r.region, r.offset, d->ball_r);
    c.force = a > 0.0 ? k * a * sqrt(a) : 0.0;
    c.outer_load = 0.0; /* the ball's balance's alone */
    return c;
}

void cfi_model_pose(const cfi_model *d, const double *y, double pose[CFI_POSE])
{
    const double *pos = y + d->state.ring_pos;
    const double *tilt = d->state.tilts ? y + d->state.ring_tilt : d->tilt;
    pose[0] = pos[0];
    pose[1] = pos[1];
    pose[2] = pos[2];
    pose[3] = tilt[0];
    pose[4] = tilt[1];
    if (d->state.housing) {
        pose[0] -= y[d->state.housing_pos];
        pose[1] -= y[d->state.housing_pos + 1];
    }
}

cfi_ball_contact cfi_ball_contact_held(const cfi_model *d, const double *pose, double phi,
                                       const double push[2])
{
    cfi_raceway r = cfi_raceway_at(&d->recess, phi);
    double speed = d->rolling_speed * r.rolling_radius / d->ball_r;
    return contact_on(d, pose, r, half_of(phi), speed, push);
}

cfi_ball_contact cfi_ball_contact_at(const cfi_model *d, const double *pose, double phi)
{
    return cfi_ball_contact_held(d, pose, phi, NULL);
}

/* The raceway under ball j at phi, in the region the model holds it in. */
static cfi_raceway raceway_of(const cfi_model *d, int j, double phi)
{
    return cfi_raceway_quick(&d->recess, phi, (cf_region)d->regions[j]);
}

/* d rho / d phi under raceway r at phi: rho' = -e e' / rho vanishes with
 * the edge offset e, so a ball on the groove costs nothing; one the
 * outline's window reaches there has its slope, whatever its region. */
static double rolling_radius_slope(const cfi_model *d, const cfi_raceway *r, double phi)
{
    return r->offset == 0.0 ? 0.0 : cfi_rolling_radius_slope(&d->recess, phi, r->region);
}

cfi_ball_contact cfi_model_ball_contact(const cfi_model *d, const double *y, int j)
{
    double pose[CFI_POSE], phi = y[d->state.ball_angle + j];
    cfi_model_pose(d, y, pose);
    return contact_on(d, pose, raceway_of(d, j, phi), half_of(phi), y[d->state.ball_speed + j],
                      NULL);
}

/* The chord between the centres, 2 r_m sin(dphi / 2), less a diameter. */
static double gap_of(const cfi_model *d, double half_sine)
{
    return 2.0 * d->pitch_r * half_sine - 2.0 * d->ball_r;
}

/* One pair on its own costs one sine of the angle between the balls. */
double cfi_pair_gap(const cfi_model *d, const double *y, int j)
{
    const double *phi = y + d->state.ball_angle;
    int ahead = (j + 1) % d->n;
    double dphi = phi[ahead] - phi[j] + (ahead == 0 ? 2.0 * CFI_PI : 0.0);
    return gap_of(d, sin(0.5 * dphi));
}

/* cos((a - b) / 2) from the halves of a and b: the cosine between the
 * chord from b to a and either ball's orbit. */
static double along_orbit(half_angle a, half_angle b) { return a.c * b.c + a.s * b.s; }

/* Where every ball's half angle is at hand, a pair costs two products; the
 * two ways round differ by rounding, some 1e-17 m. */
static double pair_gap(const cfi_model *d, const half_angle *h, int j)
{
    return gap_of(d, half_sine_between(ahead_of(d, h, j), h[j]));
}

double cfi_pair_force(const cfi_model *d, double gap)
{
    return gap < 0.0 ? d->k_bb * (-gap) * sqrt(-gap) : 0.0;
}

/* The quotients the per-ball terms need, formed once per evaluation (1/m
 * once per build, in the model): five divisions per ball, each on the way
 * to the next, cost as much as all the rest of a ball's arithmetic. */
typedef struct per_eval {
    double v1_per_r;       /* V_1 / R, 1/s */
    double per_pitch;      /* 1 / r_m, 1/m */
    double per_slip;       /* 1 / v_s, s/m */
    double centrifugal;    /* m / r_m, kg/m */
} per_eval;

static per_eval per_eval_of(const cfi_model *d)
{
    per_eval e;
    e.v1_per_r = d->rolling_speed / d->ball_r;
    e.per_pitch = 1.0 / d->pitch_r;
    e.per_slip = 1.0 / d->slip_speed;
    e.centrifugal = d->ball_mass / d->pitch_r;
    return e;
}

/* Friction drives a ball toward the speed its rolling radius gives, limited
 * by mu times what it presses on the outer ring with: its ring force and its
 * centrifugal force, less what gravity lifts off it (N). tanh regularises
 * Coulomb's law over the slip speed. */
static double traction(const cfi_model *d, const per_eval *e, double force, double outer_load,
                       double rolling_radius, double speed, double lift)
{
    double target = e->v1_per_r * rolling_radius;
    double load = d->balanced ? outer_load : force + e->centrifugal * speed * speed;
    if (lift != 0.0)
        load = fmax(0.0, load - lift);
    return d->mu * load * tanh((target - speed) * e->per_slip);
}

/* Gravity on a ball at h, along -y: what it takes off the ball's load on
 * the outer race (its inward radial part, N) and its pull along the orbit
 * (N). */
static void gravity_on(const cfi_model *d, half_angle h, double *lift, double *pull)
{
    double weight = d->ball_mass * d->gravity;
    *lift = weight * sin_of(h);
    *pull = -weight * cos_of(h);
}

/* Eq 2.9 while pair j touches: the trailing ball's load on the ring at the
 * current ball-ball force, when the equation gives a compressive one. */
static double collision_load(const cfi_model *d, const cfi_pair *p, double force)
{
    if (!p->touching || !(p->dv > 0.0) || !(p->delta_max > 0.0) || !(d->mu > 0.0))
        return 0.0; /* without friction eq 2.9 has no load to give */
    double q = cfi_collision_ring_load(d->bearing, force, d->spin, p->dv, p->delta_max, d->mu);
    return q > 0.0 ? q : 0.0;
}

/* A ball's load on the ring along -normal, and with free tilts its moments
 * about x and y: its axial part at the arm R_i (contact.h). */
static CFI_INLINE void push_ring(const cfi_model *d, half_angle h, const double n[3],
                                 double load, double f[CFI_POSE])
{
    for (int i = 0; i < 3; i++)
        f[i] -= load * n[i];
    if (d->state.tilts) {
        double arm = d->contact.tilt_arm * load * n[2];
        f[3] -= arm * sin_of(h);
        f[4] += arm * cos_of(h);
    }
}

/* Eq 2.5's force of pair j at this gap, with Hunt and Crossley's damping
 * K d^1.5 (1.5 (1 - e) d' / v_in) while the pair's impact is on record
 * (v_in at least IMPACT_FLOOR):
 * d' / v_in is the ratio of the balls' speed difference now to that at
 * first touch, since both turn into the gap's rate by the same factor,
 * cos(dphi / 2), to 1e-9 over a contact. A dissipative contact never pulls. */
static double pair_normal(const cfi_model *d, const double *y, int j, double gap)
{
    double force = cfi_pair_force(d, gap);
    const cfi_pair *p = &d->pairs[j];
    if (force == 0.0 || d->impact_damping == 0.0 || !p->touching || !(p->dv > 0.0))
        return force;
    const double *v = y + d->state.ball_speed;
    double rate = v[j] - v[(j + 1) % d->n];
    return fmax(0.0, force * (1.0 + d->impact_damping * rate / fmax(p->dv, IMPACT_FLOOR)));
}

/* The slip of pair j's surfaces on each other, m/s: two balls spinning the
 * same way slide at (omega_j + omega_ahead) R along their contact line. */
static double pair_slip(const cfi_model *d, const double *y, int j)
{
    const double *w = y + d->state.ball_spin;
    return (w[j] + w[(j + 1) % d->n]) * d->ball_r;
}

/* The friction between the surfaces of pair j pressed with force, as the
 * torque it puts on each ball's spin, N m: it slows both spins alike.
 * Under Coulomb's law its direction is the pair's record, switched at the
 * slip's located zero (state.h); a stuck pair's is solved with the balls
 * (spin.h), 0 here. */
static double pair_twist(const cfi_model *d, const double *y, int j, double force)
{
    const cfi_pair *p = &d->pairs[j];
    double slip = pair_slip(d, y, j), dir;
    if (!d->stick_slip)
        dir = tanh(slip / d->slip_speed);
    else
        dir = p->touching ? p->slip : slip >= 0.0 ? 1.0 : -1.0;
    return -d->mu * force * dir * d->ball_r;
}

/* Ball-ball contacts: equal and opposite forces along the pitch circle
 * (accelerations into accel) and, with spins, each pair's normal force
 * (into normal, n) and the friction's torques (into twist); eq 2.9's load
 * on the ring acts along the trailing ball's contact line, found again for
 * the few balls that touch rather than kept for all. */
static void add_pair_forces(const cfi_model *d, const half_angle *h, const double *y,
                            const double *pose, double *accel, double *normal, double *twist,
                            double f[CFI_POSE])
{
    const double *phi = y + d->state.ball_angle, *speed = y + d->state.ball_speed;
    for (int j = 0; j < d->n; j++) {
        double force = pair_normal(d, y, j, pair_gap(d, h, j));
        if (normal)
            normal[j] = force;
        if (force == 0.0)
            continue;
        int ahead = (j + 1) % d->n;
        /* the orbital models push along the pitch circle as 1.2 did; the
         * spin model takes the force's part along each ball's orbit, the
         * chord's cos(dphi / 2), so that the contact is conservative */
        double along = twist ? force * along_orbit(ahead_of(d, h, j), h[j]) : force;
        accel[j] -= along * d->per_mass;
        accel[ahead] += along * d->per_mass;
        if (twist) {
            double t = pair_twist(d, y, j, force);
            twist[j] += t;
            twist[ahead] += t;
        }
        cfi_ball_contact c =
            contact_on(d, pose, raceway_of(d, j, phi[j]), h[j], speed[j], NULL);
        push_ring(d, h[j], c.line.normal, collision_load(d, &d->pairs[j], force), f);
    }
}

/* The paper's ball model: a ball touching no other is carried at the
 * rolling speed of where it stands, its speed following it there; its
 * angle's and its speed's rates into rate. */
static void carry_ball(const cfi_model *d, const per_eval *e, int j, double phi,
                       double rate[2])
{
    double slope, v = cfi_rolling_speed_at(d, j, phi, &slope);
    rate[0] = v * e->per_pitch;
    rate[1] = slope * rate[0];
}

static void carry_free_balls(const cfi_model *d, const per_eval *e, const double *y,
                             double *dydt)
{
    const cfi_state_layout *L = &d->state;
    for (int j = 0; j < d->n; j++) {
        if (cfi_ball_touching(d, j))
            continue;
        double rate[2];
        carry_ball(d, e, j, y[L->ball_angle + j], rate);
        dydt[L->ball_angle + j] = rate[0];
        dydt[L->ball_speed + j] = rate[1];
    }
}

/* What the event functions and the collision horizon read of a ball's
 * contact: its approach (m), and what it presses on its race contacts
 * with, its inner load and its outer one (N), for the traction's bound. */
typedef struct contact_reading {
    double approach, pressing;
} contact_reading;

static contact_reading reading_of(const cfi_model *d, const per_eval *e,
                                  const cfi_ball_contact *c, double v)
{
    double outer = d->balanced ? c->outer_load : c->force + e->centrifugal * v * v;
    return (contact_reading){c->line.approach, c->force + outer};
}

/* One ball of the orbital and the paper's ball models under the tanh
 * traction toward its rolling speed, its neighbours left out: its
 * acceleration (m/s^2), its load added to the ring's forces f, its
 * contact's reading into *read unless NULL. */
static CFI_INLINE double orbital_ball(const cfi_model *d, const per_eval *e, int j,
                                      half_angle h, double phi, double speed,
                                      const double *pose, double f[CFI_POSE],
                                      contact_reading *read)
{
    cfi_ball_contact c = contact_on(d, pose, raceway_of(d, j, phi), h, speed, NULL);
    if (read)
        *read = reading_of(d, e, &c, speed);
    double lift = 0.0, pull = 0.0;
    if (d->gravity != 0.0)
        gravity_on(d, h, &lift, &pull);
    push_ring(d, h, c.line.normal, c.force, f);
    double accel =
        traction(d, e, c.force, c.outer_load, c.raceway.rolling_radius, speed, lift) *
        d->per_mass;
    if (pull != 0.0)
        accel += pull * d->per_mass;
    return accel;
}

/* The orbital and the paper's ball models: each ball's orbit under the
 * tanh traction toward its rolling speed and its neighbours' pushes; the
 * contacts' readings into read (n) unless NULL. */
static void orbital_balls(const cfi_model *d, const per_eval *e, const half_angle *h,
                          const double *y, const double *pose, double *dydt,
                          double f[CFI_POSE], contact_reading *read)
{
    const cfi_state_layout *L = &d->state;
    const double *phi = y + L->ball_angle, *speed = y + L->ball_speed;
    double *accel = dydt + L->ball_speed;
    for (int j = 0; j < d->n; j++) {
        accel[j] = orbital_ball(d, e, j, h[j], phi[j], speed[j], pose, f, read ? &read[j] : NULL);
        dydt[L->ball_angle + j] = speed[j] * e->per_pitch;
    }
    add_pair_forces(d, h, y, pose, accel, NULL, NULL, f);
    if (d->ball_model == CF_BALL_MODEL_PAPER)
        carry_free_balls(d, e, y, dydt);
}

/* A ball's slips at its race contacts (spin.h) at the rolling radius rho
 * (m), speed v and spin w, m/s, and their scale, its surface speed. */
static void race_slips(const cfi_model *d, double rho, double v, double w, double slip[2],
                       double *surface)
{
    slip[0] = v + d->ball_r * w - d->inner_speed;
    slip[1] = v - rho * w;
    *surface = fabs(v) + fabs(w) * d->ball_r;
}

/* The traction problem of a ball of the spin model (spin.h) at its
 * contact c, its other forces along the orbit push (m/s^2, from its
 * neighbours) and torques twist (N m). The outer race carries the inner
 * load and the centrifugal force (or the ball's balance's Q_o), less what
 * gravity lifts, on the groove or split equally on both recess edges,
 * which share one slip at the rolling radius. */
static cfi_spin_ball spin_ball_of(const cfi_model *d, const per_eval *e,
                                  const cfi_ball_contact *c, half_angle h, double phi,
                                  double v, double w, double push, double twist)
{
    cfi_spin_ball b;
    double rho = c->raceway.rolling_radius, lift = 0.0, pull = 0.0;
    if (d->gravity != 0.0)
        gravity_on(d, h, &lift, &pull);
    b.load[0] = c->force;
    b.load[1] = fmax(0.0, (d->balanced ? c->outer_load : c->force + e->centrifugal * v * v) -
                              lift);
    b.arm[0] = d->ball_r;
    b.arm[1] = -rho;
    race_slips(d, rho, v, w, b.slip, &b.surface);
    b.drift[0] = 0.0;
    b.drift[1] = -rolling_radius_slope(d, &c->raceway, phi) * v * e->per_pitch * w;
    b.push = d->ball_mass * push + pull;
    b.twist = twist;
    return b;
}

/* The part along the orbit of a ball's force from the ring, N: its contact
 * line leans out of the ball's radial plane when the ring is off centre,
 * by d delta / d phi of the pose's part of the approach over r_m, so that
 * the ring's contact potential is exchanged with the ball's motion as
 * with the ring's. The recess's own slopes (of H and K) are left out. */
static double ring_pull(const cfi_model *d, const per_eval *e, const cfi_ball_contact *c,
                        half_angle h, const double *pose)
{
    const double *n = c->line.normal;
    double lean = -pose[0] * n[1] + pose[1] * n[0] +
                  n[2] * d->contact.tilt_arm * (pose[3] * cos_of(h) + pose[4] * sin_of(h));
    return -c->force * lean * e->per_pitch;
}

/* Ball j's traction problem of the spin model at angle phi, speed v and
 * spin w, its neighbours' pushes (m/s^2) and torques (N m) given; its load
 * added to the ring's forces f, its contact's reading into *read unless
 * NULL. */
static CFI_INLINE cfi_spin_ball spin_problem(const cfi_model *d, const per_eval *e, int j,
                                             half_angle h, double phi, double v, double w,
                                             double push, double twist, const double *pose,
                                             double f[CFI_POSE], contact_reading *read)
{
    cfi_ball_contact c = contact_on(d, pose, raceway_of(d, j, phi), h, v, NULL);
    if (read)
        *read = reading_of(d, e, &c, v);
    push_ring(d, h, c.line.normal, c.force, f);
    cfi_spin_ball b = spin_ball_of(d, e, &c, h, phi, v, w, push, twist);
    b.push += ring_pull(d, e, &c, h, pose);
    return b;
}

/* Every ball's traction problem of the spin model at state y into b (n),
 * each pair's normal force into normal (n) and each ball's contact's
 * reading into read (n) unless NULL, the balls' loads and eq 2.9's added to
 * the ring's forces f. */
static void spin_problems(const cfi_model *d, const per_eval *e, const half_angle *h,
                          const double *y, const double *pose, cfi_spin_ball *b,
                          double *normal, contact_reading *read, double f[CFI_POSE])
{
    const cfi_state_layout *L = &d->state;
    const double *phi = y + L->ball_angle, *speed = y + L->ball_speed, *w = y + L->ball_spin;
    double push[CFI_MAX_BALLS], twist[CFI_MAX_BALLS];
    memset(push, 0, (size_t)d->n * sizeof *push);
    memset(twist, 0, (size_t)d->n * sizeof *twist);
    add_pair_forces(d, h, y, pose, push, normal, twist, f);
    for (int j = 0; j < d->n; j++)
        b[j] = spin_problem(d, e, j, h[j], phi[j], speed[j], w[j], push[j], twist[j], pose, f,
                            read ? &read[j] : NULL);
}

/* The spin model's balls at state y, solved (spin.h): their problems into
 * b, the pairs' normal forces and stuck torques into normal and twist, the
 * motions into motion (n each); the ring's forces added to f, the
 * contacts' readings into read (n) unless NULL. */
typedef struct spin_state {
    cfi_spin_ball b[CFI_MAX_BALLS];
    cfi_spin_motion motion[CFI_MAX_BALLS];
    double normal[CFI_MAX_BALLS], twist[CFI_MAX_BALLS];
} spin_state;

static void spin_solve_at(const cfi_model *d, const half_angle *h, const double *y,
                          const double *pose, spin_state *st, double f[CFI_POSE],
                          contact_reading *read)
{
    per_eval e = per_eval_of(d);
    spin_problems(d, &e, h, y, pose, st->b, st->normal, read, f);
    cfi_spin_solve(d, st->b, st->motion, st->twist);
}

/* The balls' rows of the derivative from their solution st at y. */
static void spin_rates(const cfi_model *d, const double *y, const spin_state *st,
                       double *dydt)
{
    const cfi_state_layout *L = &d->state;
    double per_pitch = 1.0 / d->pitch_r; /* per_eval's */
    for (int j = 0; j < d->n; j++) {
        dydt[L->ball_angle + j] = y[L->ball_speed + j] * per_pitch;
        dydt[L->ball_speed + j] = st->motion[j].accel;
        dydt[L->ball_spin + j] = st->motion[j].spin_accel;
    }
}

/* The outer ring and its housing in x and y on the pedestal: the balls'
 * reaction (their force on the inner ring, its loads taken out of f) and
 * the bearing's damping, which acts between the rings, against the
 * pedestal's spring and damper. Gravity is not applied, as it is not to the
 * inner ring: F_r stands for the ring's own load, and the housing's weight
 * is carried by its pedestal before the run. */
static void housing_rhs(const cfi_model *d, const double *y, const double *f, double *dydt)
{
    const cfi_state_layout *L = &d->state;
    const double *vel = y + L->ring_vel, *pos = y + L->housing_pos, *rate = y + L->housing_vel;
    const double balls[2] = {f[0], f[1] + d->radial_load};
    for (int i = 0; i < 2; i++) {
        double drag = d->damping * (vel[i] - rate[i]);
        dydt[L->ring_vel + i] = (f[i] - drag) / d->ring_mass;
        dydt[L->housing_pos + i] = rate[i];
        dydt[L->housing_vel + i] = (drag - balls[i] - d->housing_stiffness * pos[i] -
                                    d->housing_damping * rate[i]) /
                                   d->housing_mass;
    }
}

/* The acceleration along y of what the sensor is mounted on: the housing,
 * or the inner ring in a rigid one. */
static double mounted_accel(const cfi_model *d, const double *dydt)
{
    const cfi_state_layout *L = &d->state;
    return dydt[(L->housing ? L->housing_vel : L->ring_vel) + 1];
}

void cfi_model_ball_terms(const cfi_model *d, const double *y, const double *pose, int j,
                          double rates[CFI_BALL_TERMS], double f[CFI_POSE])
{
    const cfi_state_layout *L = &d->state;
    per_eval e = per_eval_of(d);
    double phi = y[L->ball_angle + j], v = y[L->ball_speed + j];
    half_angle h = half_of(phi);
    rates[0] = v * e.per_pitch;
    rates[2] = 0.0;
    if (L->spins) {
        contact_reading read;
        cfi_spin_ball b =
            spin_problem(d, &e, j, h, phi, v, y[L->ball_spin + j], 0.0, 0.0, pose, f, &read);
        cfi_grip g = d->stick_slip ? d->grips[j] : (cfi_grip){0, 0};
        cfi_spin_motion m = cfi_spin_motion_of(d, &b, g);
        rates[1] = m.accel;
        rates[2] = m.spin_accel;
        return;
    }
    rates[1] = orbital_ball(d, &e, j, h, phi, v, pose, f, NULL);
    if (d->ball_model == CF_BALL_MODEL_PAPER && !cfi_ball_touching(d, j))
        carry_ball(d, &e, j, phi, rates);
}

void cfi_model_ring_rates(const cfi_model *d, const double *y, const double f[CFI_POSE],
                          double *dydt)
{
    const cfi_state_layout *L = &d->state;
    const double *vel = y + L->ring_vel;
    for (int i = 0; i < 3; i++) {
        dydt[L->ring_pos + i] = vel[i];
        dydt[L->ring_vel + i] = (f[i] - d->damping * vel[i]) / d->ring_mass;
    }
    if (L->housing)
        housing_rhs(d, y, f, dydt);
    for (int i = 0; L->tilts && i < 2; i++) {
        double rate = y[L->tilt_rate + i];
        dydt[L->ring_tilt + i] = rate;
        dydt[L->tilt_rate + i] = (f[3 + i] - d->tilt_damping * rate) / d->tilt_inertia;
    }
    if (L->sensor_states)
        cfi_sensor_rhs(&d->sensor, mounted_accel(d, dydt), y + L->sensor, dydt + L->sensor);
}

/* A bound on what a ball's tangential acceleration can reach within the
 * next step: the friction every race contact can give (mu Q, the
 * largest ball's loads taken twice over, for the loads that rise as a ball
 * rolls into the load zone or out of the recess), and gravity; m/s^2.
 * Its neighbours' pushes act only while they touch, where the horizon is
 * the contact floor anyway. */
static double traction_bound(const cfi_model *d, const contact_reading *read)
{
    double most = 0.0;
    for (int j = 0; j < d->n; j++)
        most = fmax(most, read[j].pressing);
    return 2.0 * d->mu * most * d->per_mass + d->gravity;
}

/* The earliest a gap g (m) can close at the closing speed c (m/s, negative
 * while it opens) under a relative acceleration of at most a: the root of
 * a t^2 / 2 + c t = g, s (infinity if it never closes). */
static double time_to_close(double g, double c, double a)
{
    if (g <= 0.0)
        return 0.0;
    if (a <= 0.0)
        return c > 0.0 ? g / c : INFINITY;
    return 2.0 * g / (c + sqrt(c * c + 2.0 * a * g));
}

/*
 * A collision is seen when a step ends inside it (the gap's sign has
 * changed); one that begins and ends within a step goes unseen. So a step
 * from y may last until the earliest time any pair can touch, plus the
 * contact floor (half the shortest contact, so that a contact begun at the
 * horizon still lasts past it); while a pair touches, the floor alone.
 * The closing speed is bounded by the difference of the orbital speeds
 * (the chord closes more slowly than the arcs by cos(dphi / 2)) and its
 * rate by twice the traction bound.
 */
static double horizon_of(const cfi_model *d, const half_angle *h, const double *y,
                         const contact_reading *read)
{
    const double *speed = y + d->state.ball_speed;
    double earliest = INFINITY;
    double a = 2.0 * traction_bound(d, read);
    for (int j = 0; j < d->n && earliest > 0.0; j++) {
        int ahead = (j + 1) % d->n;
        double tc = d->pairs[j].touching ? 0.0
                                         : time_to_close(pair_gap(d, h, j),
                                                         speed[j] - speed[ahead], a);
        earliest = fmin(earliest, tc);
    }
    return earliest + d->contact_floor;
}

/* Every ball's contact's reading at state y, its halves h and the ring's
 * pose given. */
static void readings_at(const cfi_model *d, const half_angle *h, const double *y,
                        const double *pose, contact_reading *read)
{
    const double *phi = y + d->state.ball_angle, *speed = y + d->state.ball_speed;
    per_eval e = per_eval_of(d);
    for (int j = 0; j < d->n; j++) {
        cfi_ball_contact c =
            contact_on(d, pose, raceway_of(d, j, phi[j]), h[j], speed[j], NULL);
        read[j] = reading_of(d, &e, &c, speed[j]);
    }
}

double cfi_model_horizon(double t, const double *y, void *ctx)
{
    (void)t;
    const cfi_model *d = ctx;
    double pose[CFI_POSE];
    half_angle h[CFI_MAX_BALLS];
    contact_reading read[CFI_MAX_BALLS];
    halves_of(d, y, h);
    cfi_model_pose(d, y, pose);
    readings_at(d, h, y, pose, read);
    return horizon_of(d, h, y, read);
}

/* The loads on the ring before the balls' forces: F_r, F_a and the
 * moments. */
static void ring_loads(const cfi_model *d, double f[CFI_POSE])
{
    f[0] = 0.0;
    f[1] = -d->radial_load;
    f[2] = d->axial_load;
    f[3] = d->moment[0];
    f[4] = d->moment[1];
}

/* The derivative at y, the balls' halves h given; under the spin model
 * the balls' solution into st; the contacts' readings into read (n)
 * unless NULL. */
static void rates_at(const cfi_model *d, const double *y, const half_angle *h, double *dydt,
                     spin_state *st, contact_reading *read)
{
    double f[CFI_POSE], pose[CFI_POSE];
    ring_loads(d, f);
    cfi_model_pose(d, y, pose);
    if (d->state.spins) {
        spin_solve_at(d, h, y, pose, st, f, read);
        spin_rates(d, y, st, dydt);
    } else {
        per_eval e = per_eval_of(d);
        orbital_balls(d, &e, h, y, pose, dydt, f, read);
    }
    cfi_model_ring_rates(d, y, f, dydt);
}

int cfi_model_rhs(double t, const double *y, double *dydt, void *ctx)
{
    (void)t;
    const cfi_model *d = ctx;
    half_angle h[CFI_MAX_BALLS];
    spin_state st;
    halves_of(d, y, h);
    rates_at(d, y, h, dydt, &st, NULL);
    return 0;
}

/* The forces on the ring at y into f (its loads given), as rates_at adds
 * them up: the pairs' eq 2.9 loads before the balls' contacts under the
 * spin model, after them under the others, so that they are bitwise its. */
static void ring_forces(const cfi_model *d, const half_angle *h, const double *y,
                        const double *pose, double f[CFI_POSE])
{
    const double *phi = y + d->state.ball_angle, *speed = y + d->state.ball_speed;
    double unused[CFI_MAX_BALLS] = {0}; /* the balls' accelerations */
    if (d->state.spins)
        add_pair_forces(d, h, y, pose, unused, NULL, NULL, f);
    for (int j = 0; j < d->n; j++) {
        cfi_ball_contact c = contact_on(d, pose, raceway_of(d, j, phi[j]), h[j], speed[j], NULL);
        push_ring(d, h[j], c.line.normal, c.force, f);
    }
    if (!d->state.spins)
        add_pair_forces(d, h, y, pose, unused, NULL, NULL, f);
}

void cfi_model_ring_derivative(const cfi_model *d, const double *y, double *dydt)
{
    half_angle h[CFI_MAX_BALLS];
    double f[CFI_POSE], pose[CFI_POSE];
    halves_of(d, y, h);
    ring_loads(d, f);
    cfi_model_pose(d, y, pose);
    ring_forces(d, h, y, pose, f);
    cfi_model_ring_rates(d, y, f, dydt);
}

void cfi_model_measure(const cfi_model *d, const double *y, const double *dydt, double out[5])
{
    const cfi_state_layout *L = &d->state;
    for (int i = 0; i < 2; i++) {
        out[i] = L->housing ? y[L->housing_pos + i] : 0.0;
        out[2 + i] = L->housing ? dydt[L->housing_vel + i] : 0.0;
    }
    out[4] = cfi_sensor_output(&d->sensor, mounted_accel(d, dydt), y + L->sensor);
}

/* Pair j's margin: while it touches, mu F R less its torque where stuck,
 * its slip in the direction on record where sliding; apart, a constant
 * that never crosses. */
static double pair_margin(const cfi_model *d, const double *y, const spin_state *st, int j)
{
    const cfi_pair *p = &d->pairs[j];
    if (!p->touching)
        return 1.0;
    if (p->slip == 0)
        return d->mu * st->normal[j] * d->ball_r - fabs(st->twist[j]);
    return p->slip * pair_slip(d, y, j);
}

/* The spin slots of state.h from the balls solved at y: each race
 * contact's margin (spin.h) and each touching pair's. */
static void spin_events(const cfi_model *d, const double *y, const spin_state *st, double *g)
{
    for (int j = 0; j < d->n; j++) {
        g[cfi_spin_event_index(d->n, j, CFI_SLOT_INNER)] = st->motion[j].margin[0];
        g[cfi_spin_event_index(d->n, j, CFI_SLOT_OUTER)] = st->motion[j].margin[1];
        g[cfi_spin_event_index(d->n, j, CFI_SLOT_PAIR)] = pair_margin(d, y, st, j);
    }
}

/* Pair j after a step: a stuck pair whose torque passes mu F R (or whose
 * slip has left 0) slides against it; a sliding one whose slip has passed
 * 0 is tried stuck, which the next pass of the settling checks. */
static int settle_pair(cfi_model *d, const double *y, const spin_state *st, int j, int fired)
{
    cfi_pair *p = &d->pairs[j];
    double slip = pair_slip(d, y, j);
    if (!p->touching)
        return 0;
    if (p->slip == 0) {
        double surface = fabs(y[d->state.ball_spin + j]) * d->ball_r;
        if (fabs(slip) > cfi_spin_slip_allowed(d, surface))
            p->slip = slip > 0.0 ? 1 : -1;
        else if (fabs(st->twist[j]) > d->mu * st->normal[j] * d->ball_r)
            p->slip = st->twist[j] > 0.0 ? -1 : 1;
        return p->slip != 0;
    }
    if (!fired && p->slip * slip >= 0.0)
        return 0;
    p->slip = 0;
    return 1;
}

/* Grips and pairs together: each switch changes the forces the others
 * need, so the check goes round until nothing moves (a few passes). */
#define SETTLE_PASSES 6

/* Each ball whose contact has just begun to stick, or carries more slip
 * than a sticking contact may, gets the impulse that takes what is left of
 * its slip (spin.h): the state at the located root lies a root's tolerance
 * past it, and the integrator holds the sticking constraint (a slip's rate
 * of 0) only to its tolerance, more loosely where a step passes a kink of
 * the rolling radius's slope; the slip left would otherwise stay. The
 * impulse is the projection onto the constraint in the balls' kinetic
 * metric (the Delassus matrix), the least change of their motion that
 * restores it. */
static int stick_exactly(const cfi_model *d, double *y, const spin_state *st,
                         const cfi_grip *was)
{
    int kicked = 0;
    for (int j = 0; j < d->n; j++) {
        double dv, dw;
        if (!cfi_spin_stick_impulse(d, &st->b[j], was[j], d->grips[j], &dv, &dw))
            continue;
        y[d->state.ball_speed + j] += dv;
        y[d->state.ball_spin + j] += dw;
        kicked = 1;
    }
    return kicked;
}

/* Whether ball j's race contacts hold as they are at y by their margins g
 * (state.h's slots): a margin above 0 keeps a sticking contact's force
 * within mu Q and a slipping one's slip its way (spin.h); a sticking one
 * must also carry no more slip than it may. A sticking contact's margin of
 * exactly 1 may be one without friction, which the settling turns to
 * slipping; a slipping one without friction stays as it is. */
static int grips_hold(const cfi_model *d, const double *y, const double *g, int j)
{
    const cfi_state_layout *L = &d->state;
    cfi_grip grip = d->grips[j];
    double v = y[L->ball_speed + j], w = y[L->ball_spin + j], slip[2], surface;
    double rho = raceway_of(d, j, y[L->ball_angle + j]).rolling_radius;
    race_slips(d, rho, v, w, slip, &surface);
    for (int k = 0; k < CFI_RACE_CONTACTS; k++) {
        double margin = g[cfi_spin_event_index(d->n, j, CFI_SLOT_INNER + k)];
        int mode = k == 0 ? grip.inner : grip.outer;
        if (!(margin > 0.0) || (mode == 0 && margin == 1.0))
            return 0;
        if (mode == 0 && fabs(slip[k]) > cfi_spin_slip_allowed(d, surface))
            return 0;
    }
    return 1;
}

/* The same for pair j (settle_pair's tests): its margin not below 0, and a
 * stuck pair's slip within what it may carry. */
static int pair_holds(const cfi_model *d, const double *y, const double *g, int j)
{
    const cfi_pair *p = &d->pairs[j];
    if (!p->touching)
        return 1;
    if (!(g[cfi_spin_event_index(d->n, j, CFI_SLOT_PAIR)] >= 0.0))
        return 0;
    double surface = fabs(y[d->state.ball_spin + j]) * d->ball_r;
    return p->slip != 0 || !(fabs(pair_slip(d, y, j)) > cfi_spin_slip_allowed(d, surface));
}

/* Whether the settling's first pass would move nothing, read from the
 * event values g at y with no root fired: then it leaves y and the
 * discrete state as they are. */
static int all_hold(const cfi_model *d, const double *y, const double *g)
{
    for (int j = 0; j < d->n; j++)
        if (!grips_hold(d, y, g, j) || !pair_holds(d, y, g, j))
            return 0;
    return 1;
}

int cfi_model_settle_spins(cfi_model *d, double *y, const cfi_root *roots, size_t n_roots,
                           const unsigned char *crossed, const double *g)
{
    if (g && n_roots == 0 && all_hold(d, y, g))
        return 0;
    double pose[CFI_POSE];
    half_angle h[CFI_MAX_BALLS];
    cfi_grip was[CFI_MAX_BALLS];
    spin_state st;
    int changed = 0;
    halves_of(d, y, h);
    cfi_model_pose(d, y, pose);
    memcpy(was, d->grips, (size_t)d->n * sizeof *was);
    for (int pass = 0; pass < SETTLE_PASSES; pass++) {
        double f[CFI_POSE] = {0.0};
        int moved = 0;
        spin_solve_at(d, h, y, pose, &st, f, NULL);
        for (int j = 0; j < d->n; j++) {
            int fired[CFI_SPIN_SLOTS];
            for (int k = 0; k < CFI_SPIN_SLOTS; k++)
                fired[k] = pass == 0 && cfi_root_direction(roots, n_roots,
                                                           cfi_spin_event_index(d->n, j, k));
            moved |= cfi_spin_settle(d, &st.b[j], &d->grips[j], fired, crossed ? crossed[j] : 1,
                                     &st.motion[j]);
            moved |= settle_pair(d, y, &st, j, fired[CFI_SLOT_PAIR]);
        }
        changed |= moved;
        if (!moved)
            break;
    }
    return stick_exactly(d, y, &st, was) | changed;
}

int cfi_ball_touching(const cfi_model *d, int j)
{
    return d->pairs[j].touching || d->pairs[(j + d->n - 1) % d->n].touching;
}

double cfi_rolling_speed_at(const cfi_model *d, int j, double phi, double *slope)
{
    cfi_raceway r = raceway_of(d, j, phi);
    double per_r = d->rolling_speed / d->ball_r;
    *slope = per_r * rolling_radius_slope(d, &r, phi);
    return per_r * r.rolling_radius;
}

/* The slots of state.h for every ball at the halves h, its contact's
 * reading given. sin((phi - psi) / 2) vanishes at psi + 2 pi k only, and
 * phi only grows, so every root is one crossing of the boundary psi. */
static void ball_events(const cfi_model *d, const half_angle *h, const contact_reading *read,
                        double *g)
{
    for (int j = 0; j < d->n; j++) {
        g[cfi_event_index(j, CFI_SLOT_APPROACH)] = read[j].approach;
        for (int k = 0; k < 4; k++) {
            half_angle psi = {d->boundary_half[k][0], d->boundary_half[k][1]};
            g[cfi_event_index(j, CFI_SLOT_BOUNDARY + k)] = half_sine_between(h[j], psi);
        }
        g[cfi_event_index(j, CFI_SLOT_GAP)] = pair_gap(d, h, j);
    }
}

/* The event functions from the balls' halves h and contacts' readings at
 * y, under Coulomb's law their solution st. */
static void events_from(const cfi_model *d, const double *y, const half_angle *h,
                        const contact_reading *read, const spin_state *st, double *g)
{
    ball_events(d, h, read, g);
    if (d->stick_slip)
        spin_events(d, y, st, g);
}

/* Under Coulomb's law the balls' solution gives the readings too. */
void cfi_model_events(double t, const double *y, double *g, void *ctx)
{
    (void)t;
    const cfi_model *d = ctx;
    half_angle h[CFI_MAX_BALLS];
    double pose[CFI_POSE];
    halves_of(d, y, h);
    cfi_model_pose(d, y, pose);
    contact_reading read[CFI_MAX_BALLS];
    if (d->stick_slip) {
        double f[CFI_POSE] = {0.0};
        spin_state st;
        spin_solve_at(d, h, y, pose, &st, f, read);
        events_from(d, y, h, read, &st, g);
        return;
    }
    readings_at(d, h, y, pose, read);
    events_from(d, y, h, read, NULL, g);
}

int cfi_model_rhs_end(double t, const double *y, double *dydt, double *g, double *horizon,
                      void *ctx)
{
    (void)t;
    const cfi_model *d = ctx;
    half_angle h[CFI_MAX_BALLS];
    contact_reading read[CFI_MAX_BALLS];
    spin_state st;
    halves_of(d, y, h);
    rates_at(d, y, h, dydt, &st, read);
    if (g)
        events_from(d, y, h, read, &st, g);
    if (horizon)
        *horizon = horizon_of(d, h, y, read);
    return 0;
}

