/*
 * model.h - the bearing as an ODE system (internal): the contract between
 * the model and the simulation driver.
 *
 * The model owns everything that knows what the state means: its layout
 * (state.h), the constants of the right-hand side built from the bearing and
 * the options, the right-hand side of eqs 3.4-3.9 and its event functions,
 * the discrete state beside the ODE (which ball pairs touch, which region
 * each ball is in) and its update after a step, the start patterns of the
 * balls and the quasi-static equilibrium. The driver (lib/sim) integrates,
 * samples and reports, and never indexes the state itself.
 */
#ifndef CAGEFREE_MODEL_H
#define CAGEFREE_MODEL_H

#include "model/ball_balance.h"
#include "model/contact.h"
#include "model/sensor.h"
#include "model/state.h"
#include "model/stiffness_internal.h"

/* The contact of ball j with the ball ahead of it, while they touch. */
typedef struct cfi_pair {
    int touching;      /* the gap was closed at the last accepted step */
    double dv;         /* approach speed at first touch, m/s */
    double delta_max;  /* delta* of eqs 2.4-2.7 for that speed, m */
    double t_start;    /* s */
    double peak_force; /* largest force seen so far, N */
    int slip;          /* spin ball model under Coulomb's law: the direction (+1, -1)
                        * of the surface slip of ball j on the ball ahead, (omega_j +
                        * omega_ahead) R, while they touch */
} cfi_pair;

/* How the two race contacts of a ball hold, in the spin ball model under
 * Coulomb's law: 0 sticks (the force is what keeps the slip 0), +1 or -1
 * slips that way (the force is -mu Q times it). */
typedef struct cfi_grip {
    signed char inner, outer;
} cfi_grip;

/* Everything the right-hand side needs, built once per change of options,
 * and the discrete state it reads. */
typedef struct cfi_model {
    const cf_bearing *bearing;
    int n;                   /* balls */
    cfi_state_layout state;
    cfi_recess recess;
    double boundary_half[4][2]; /* sin and cos of half of psi_1..psi_4, rad: the
                                 * event functions' boundaries, by products */
    cfi_contact_frame contact;
    double tilt[2];          /* the ring's tilts about x and y when held, rad */
    int free_tilts;          /* the tilts are free: a 5-DOF ring */
    int centrifugal;         /* each ball's centrifugal force pushes it outward */
    int gyroscopic;          /* the friction that holds its gyroscopic moment acts */
    int balanced;            /* either: each ball balanced between its grooves */
    cfi_ball_springs springs; /* its two contacts on the groove (fc, gyro unset) */
    double moment[2];        /* moment loads about x and y, N m */
    cfi_ball_stiffness k;    /* N/m^1.5 */
    double k_bb;             /* ball-ball contact, N/m^1.5 */
    double ball_mass, ball_r, pitch_r;    /* kg, m, m */
    double rolling_speed;    /* V_1, m/s */
    double spin;             /* omega'_b of eq 2.9, rad/s */
    double ring_mass, damping, radial_load, axial_load; /* kg, N s/m, N, N */
    double tilt_inertia, tilt_damping; /* free tilts: kg m^2, N m s/rad */
    double mu, slip_speed;   /* traction coefficient, m/s */
    cf_ball_model ball_model;
    int stick_slip;          /* spin under Coulomb's law: grips and their events */
    double impact_damping;   /* Hunt and Crossley's 1.5 (1 - e); 0 when elastic */
    double gravity;          /* along -y, m/s^2 */
    double inner_speed;      /* U_i, the inner ring's surface speed at the contact, m/s */
    double ball_inertia;     /* (2/5) m R^2, kg m^2 */
    double per_mass, per_inertia; /* 1/m and 1/I, 1/kg and 1/(kg m^2), formed
                                   * once: the right-hand side multiplies by them,
                                   * as its divisions would cost more than the rest */
    double contact_floor;    /* half the shortest ball-ball contact (eq 2.7 at the
                              * fastest approach two balls can have), s */
    cfi_pair *pairs;         /* n, owned by the caller */
    int *regions;            /* n: each ball's cf_region, the one its right-hand side
                              * reads (cfi_raceway_in), switched at the located crossing */
    cfi_grip *grips;         /* n: each ball's race contacts at the last accepted step */
    /* with a housing (state.housing): its mass, its pedestal's stiffness and
     * damping, kg, N/m, N s/m */
    double housing_mass, housing_stiffness, housing_damping;
    cfi_sensor sensor;       /* the measurement chain */
    double record_rate;      /* Hz, the driver's sample rate, which an automatic cutoff
                              * follows; 0 before any record */
} cfi_model;

/* The contact of one ball with the rings at a pose of the ring. */
typedef struct cfi_ball_contact {
    cfi_raceway raceway;
    cfi_contact_line line; /* its (inner contact's) approach delta_j and line of action */
    double force;          /* Q_j, N: on the inner ring */
    /* with the ball's balance (model.balanced) only: */
    double outer_load;     /* Q_o, N */
    double outer_line[2];  /* unit (r, z) of the outer contact's line */
    double plane_hess[3];  /* the ball's stiffness in its radial plane: rr, rz, zz, N/m,
                            * its gyroscopic friction held */
    double plane_stiff[4]; /* the same with the friction turning, row-major */
    double push[2];        /* its gyroscopic friction, (r, z), N */
    double energy;         /* its share of the contact potential, J */
} cfi_ball_contact;

/* model.c */

/* The discrete state beside the ODE state, n entries each, the caller's,
 * zeroed at the start. */
typedef struct cfi_discrete {
    cfi_pair *pairs;
    int *regions;
    cfi_grip *grips;
} cfi_discrete;

/* The sizes a model of bearing b has before any option is known: the ball
 * count, the state layout and the lengths the ball gaps need. */
void cfi_model_init(cfi_model *m, const cf_bearing *b, cfi_discrete state);

/* The constants of the right-hand side from the bearing and the options
 * (opt indexed by cf_sim_option). CF_OK, or the refusal of a stiffness. */
int cfi_model_build(cfi_model *m, const double *opt);

/* The driver records at fs (Hz) from now on: whether the sensor chain's
 * right-hand side changed with it (an automatic cutoff). */
int cfi_model_set_rate(cfi_model *m, double fs);

/* Whether two layouts hold the same blocks: a state of one is a state of
 * the other. */
int cfi_model_same_layout(const cfi_state_layout *a, const cfi_state_layout *b);

/* Per-component absolute tolerances for an error of atol (m) in the ring's
 * displacement. */
void cfi_model_fill_atol(const cfi_model *m, double atol, double *tol);

/* The state at the start: the ring at rest at its quasi-static equilibrium
 * (or at 0), each ball whose speed is NaN at the rolling speed of where it
 * stands, and with spins each spin rolling the ball on the outer race; the
 * regions and grips recorded. CF_OK or CF_ENOROOT. */
int cfi_model_start(cfi_model *m, double *y, int at_equilibrium);

/* The wanted direction of each event function (ode.h): the spin slots fire
 * falling only, the others both ways. */
void cfi_model_event_directions(const cfi_model *m, int *dir);

/* Reports one change of the discrete state; non-zero stops the update. */
typedef int (*cfi_report)(void *ctx, const cf_event *e);

/* What an accepted step hands the model: where it ended, the roots that
 * ended it, and where to report the changes. */
typedef struct cfi_step_end {
    double t;
    double *y; /* the paper's ball model resets the speeds of balls set free */
    const cfi_root *roots;
    size_t n_roots;
    const double *g; /* the event functions at y, the discrete state before this
                      * update; NULL when the run locates no events */
    cfi_report report;
    void *ctx;
} cfi_step_end;

/* After an accepted step: each pair's touching state (a located root
 * decides, else the gap's sign), its peak force and eq 2.9's impact record,
 * then each ball's region; every change is reported in that order. Then,
 * by ball model, each ball's grips and each touching pair's slip direction
 * (spin), or the speed of each ball no longer touching any (paper).
 * *changed is set when a pair or a grip changed or a speed was reset (the
 * right-hand side or the state then differs),
 * *min_gap lowered to the smallest gap. Returns CF_OK, CF_ESTOPPED when a
 * report asked to stop, or CF_ENONFINITE when the ring has moved a ball's
 * diameter: the state has diverged. */
int cfi_model_after_step(cfi_model *m, const cfi_step_end *end, int *changed, double *min_gap);

/* placement.c */

/* The balls' angles of a start pattern (opt indexed by cf_sim_option), their
 * speeds NaN (the rolling speed, at the start). */
void cfi_model_lay_out(const cfi_model *m, const double *opt, double *y);

/* Whether the balls' angles in y are in order and apart: ball j+1 ahead of
 * ball j within one turn, and no gap negative. */
int cfi_model_balls_apart(const cfi_model *m, const double *y);

/* dynamics.c */

/* The ring's pose (contact.h) in state y: its displacement relative to the
 * outer ring (which moves with a housing), and its tilts, held or free. */
void cfi_model_pose(const cfi_model *m, const double *y, double pose[CFI_POSE]);

/* What a sample measures of state y with rates dydt (the right-hand side
 * there): the housing's hx, hy, hax, hay (0 when rigid) and the sensor
 * chain's output, noise aside, into out[5]. */
void cfi_model_measure(const cfi_model *m, const double *y, const double *dydt, double out[5]);

/* The contact of a ball at phi with the rings at a pose of the ring, the
 * ball orbiting at the rolling speed of where it stands. */
cfi_ball_contact cfi_ball_contact_at(const cfi_model *m, const double *pose, double phi);

/* The same with the ball's gyroscopic friction held at push (N, in its
 * radial plane: r, z), a conservative force (ball_balance.h). */
cfi_ball_contact cfi_ball_contact_held(const cfi_model *m, const double *pose, double phi,
                                       const double push[2]);

/* The contact of ball j in state y, at its own orbital speed. */
cfi_ball_contact cfi_model_ball_contact(const cfi_model *m, const double *y, int j);

/* Surface gap between ball j and the ball ahead, m (negative: pressed). */
double cfi_pair_gap(const cfi_model *m, const double *y, int j);

/* Force between two balls at this gap, N (0 when apart). */
double cfi_pair_force(const cfi_model *m, double gap);

/* Whether ball j touches a neighbour, by the pairs' record. */
int cfi_ball_touching(const cfi_model *m, int j);

/* The rolling speed V(phi) of eq 2.2 where ball j stands, in the region
 * the model holds it in, m/s, and its rate of change along the orbit,
 * dV/dphi, m/s per rad. */
double cfi_rolling_speed_at(const cfi_model *m, int j, double phi, double *slope);

/* Spin ball model under Coulomb's law: every ball's grips and every
 * touching pair's slip that hold in state y (spin.h), from those recorded
 * and the roots that ended the step, the slip left at a contact that has
 * just begun to stick, or that a sticking one has drifted by, taken out of
 * y; whether any of it changed. crossed (n): the balls that have just
 * changed region, whose sticking contacts may have had their rolling radius
 * jump, or NULL for every ball (at the start). g: the event functions at y
 * under the recorded discrete state, or NULL; where no root fired, their
 * margins say without solving the balls again that nothing switches,
 * unless one is at or below 0 (or is the constant of a contact without
 * friction). */
int cfi_model_settle_spins(cfi_model *m, double *y, const cfi_root *roots, size_t n_roots,
                           const unsigned char *crossed, const double *g);

/* The rows of a ball in the derivative: its angle's, its speed's and (with
 * spins) its spin's rates. */
enum { CFI_BALL_TERMS = 3 };

/* Ball j alone in state y at the ring's pose: its rows of the derivative
 * into rates (the spin's 0 without spins), its load on the ring added to
 * f, its neighbours' pushes and torques and eq 2.9's load left out. For a
 * Jacobian's blocks: one ball's terms cost about 1/N of a right-hand side. */
void cfi_model_ball_terms(const cfi_model *m, const double *y, const double *pose, int j,
                          double rates[CFI_BALL_TERMS], double f[CFI_POSE]);

/* cfi_model_rhs's rows of the bodies the balls load (cfi_model_ring_rates'
 * rows), bitwise, without solving the balls' own motion: what a sample of
 * the ring and its housing and sensor needs. The balls' rows of dydt are
 * left as they were. */
void cfi_model_ring_derivative(const cfi_model *m, const double *y, double *dydt);

/* The rows of the derivative of the bodies the balls load, in state y under
 * the forces f on the inner ring: its displacement and velocity, with free
 * tilts theirs, with a housing the housing's (which carries the balls'
 * reaction), and the sensor chain's, driven by what it is mounted on. */
void cfi_model_ring_rates(const cfi_model *m, const double *y, const double f[CFI_POSE],
                          double *dydt);

/* cfi_horizon of the ODE layer for the spin model (ctx a cfi_model): the
 * longest step from y within which no ball-ball collision can begin and
 * end, s (docs/model.md, "Integration"). */
double cfi_model_horizon(double t, const double *y, void *ctx);

/* cfi_rhs of the ODE layer: ctx is a cfi_model. Always returns 0. */
int cfi_model_rhs(double t, const double *y, double *dydt, void *ctx);

/* cfi_events of the ODE layer: the slots of state.h for every ball. */
void cfi_model_events(double t, const double *y, double *g, void *ctx);

/* cfi_rhs_end of the ODE layer: cfi_model_rhs, cfi_model_events (g not
 * NULL) and cfi_model_horizon (horizon not NULL) at one state, bitwise
 * theirs, sharing the balls' contacts (and under the spin model their
 * solution). Always returns 0. */
int cfi_model_rhs_end(double t, const double *y, double *dydt, double *g, double *horizon,
                      void *ctx);

/* equilibrium.c */

/*
 * Static equilibrium of the ring with the balls held at the angles in y and
 * the tilts held at the model's or free: the pose (contact.h: m, m, m, rad,
 * rad) where the contact forces balance the loads, by Newton's method on the
 * convex contact potential. Returns CF_OK or CF_ENOROOT.
 */
int cfi_model_equilibrium(const cfi_model *m, const double *y, double pose[CFI_POSE]);

/* The bearing's stiffness matrix at a pose, row-major over the pose's
 * coordinates: k[5 i + j] = -d F_i / d pose_j, F the contact forces (N) and
 * moments (N m) on the ring. */
void cfi_model_stiffness(const cfi_model *m, const double *y, const double *pose,
                         double k[CFI_POSE * CFI_POSE]);

#endif /* CAGEFREE_MODEL_H */
