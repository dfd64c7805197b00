/*
 * simulation_internal.h - the simulation handle (internal): what
 * simulation.c (its life, options and getters) and advance.c (the advance
 * loop and the sampling) share.
 */
#ifndef CAGEFREE_SIMULATION_INTERNAL_H
#define CAGEFREE_SIMULATION_INTERNAL_H

#include "model/model.h"
#include "sim/dispersion.h"
#include "sim/ode.h"
#include "sim/options.h"

struct cf_sim {
    cf_bearing bearing;
    double opt[CFI_SIM_OPTION_COUNT]; /* indexed by cf_sim_option */
    cfi_model model;  /* its constants always match bearing and opt */
    cfi_ode ode;
    int ode_ready;  /* ode initialised for the current options */
    int started;    /* the state has been set up and integrated from */
    int placed;     /* the caller placed balls: the start pattern no longer applies */
    double t;       /* the integrator's time: its last accepted step ends there */
    double *y;      /* model.state.size: the integrator's state at t */
    double now;     /* the caller's time, <= t, inside the last accepted step */
    double *y_now;  /* model.state.size: the state at now, when now < t */
    double *work;   /* model.state.size: dense states and derivatives for samples */
    double *deriv;  /* model.state.size */
    cf_event_fn callback;
    void *user;
    /* The events of the last step, when it ended past the caller's time:
     * they are delivered when a call reaches that time, and dropped when a
     * restart abandons the rest of the step. 2N at most: a change of each
     * pair and of each ball's region. */
    cf_event *pending;
    size_t n_pending;
    double deliver_until; /* the current call's end: later events wait */
    /* The model's discrete state as the last step began: what holds inside
     * it, where a restart goes back to, once the model has been moved to the
     * step's end (at_step_end). */
    cfi_pair *pairs_before;
    int *regions_before;
    cfi_grip *grips_before;
    int at_step_end;
    unsigned long base_steps, base_rejected, base_rhs; /* from earlier ode inits */
    unsigned long events, collisions;
    double min_gap;
    cfi_dispersion dispersion; /* first collision, spread of the gaps */
    double fs;                  /* sample rate of the current grid, Hz */
    double grid_origin;         /* time of sample 0 of the grid, s */
    unsigned long long next_k;  /* next sample index on the grid */
};

/* The state at the caller's time: y itself or its interpolation. */
static inline const double *cfi_sim_state_now(const cf_sim *s)
{
    return s->now < s->t ? s->y_now : s->y;
}

/* The model under the discrete state that holds inside the last accepted
 * step (the right-hand side's, since a ball's region is part of it): the
 * samples of the step and the readings at a caller's time within it are
 * taken under it, whether or not the model has been moved to the step's
 * end, so that they do not depend on where a call ended. */
cfi_model cfi_sim_model_inside(const cf_sim *s);

/* The model at the caller's time: cfi_sim_model_inside's while that time
 * lies inside the last step, the model's own at its end. What the getters
 * read the state at `now` under. */
static inline cfi_model cfi_sim_model_now(const cf_sim *s)
{
    return s->now < s->t ? cfi_sim_model_inside(s) : s->model;
}

/* One sample of the ring of model m at (t, y): time, displacement,
 * velocity and the acceleration the right-hand side gives (deriv is
 * scratch of the state's size). */
void cfi_sim_sample(const cfi_model *m, double t, const double *y, double *deriv, double *row);

/* The model's constants and the current state, for tools that time or
 * check the right-hand side on the states of a real run (tests/bench/):
 * NULL, with *y untouched, before the first advance. Both stay valid until
 * the next cf_sim_set or cf_sim_free. */
const cfi_model *cfi_sim_model(const cf_sim *s, const double **y);

#endif /* CAGEFREE_SIMULATION_INTERNAL_H */
