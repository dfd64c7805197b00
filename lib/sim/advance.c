/*
 * advance.c - the driver: the advance loop, the fixed-rate sampling and the
 * hand-over to the model after every accepted step.
 *
 * The integrator steps as it would over the whole run, whatever the calls:
 * its steps are bounded by the stop time alone, never by the end of a call.
 * A call steps until the integrator has passed its end; its samples and the
 * state it ends with (the caller's time `now`) are read from the dense output
 * of the step that covers them, so recording a run in chunks gives bitwise
 * the samples of one call. After each accepted step its located roots go to
 * the model, which updates its discrete state (touching pairs, regions) and
 * reports the changes; the driver counts them, passes them to the caller's
 * callback and restarts the integrator when the right-hand side changed, so
 * no step ever straddles a change of the model.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/jacobian.h"
#include "sim/simulation_internal.h"

/* The bound of a step when no stop time lies ahead: none, in effect. */
#define HORIZON DBL_MAX

static void keep_counters(cf_sim *s)
{
    if (!s->ode.mem)
        return;
    s->base_steps += s->ode.n_accepted;
    s->base_rejected += s->ode.n_rejected;
    s->base_rhs += s->ode.n_rhs;
    cfi_ode_free(&s->ode);
}

/* The ODE layer's step type of a cf_integrator. */
static int method_of(double integrator)
{
    if (integrator == CF_INTEGRATOR_RK4)
        return CFI_ODE_RK4;
    return integrator == CF_INTEGRATOR_ROS34PW2 ? CFI_ODE_ROS34PW2 : CFI_ODE_DOPRI5;
}

/* The largest step of the adaptive methods: the option's, or with 0 the
 * model's own. Under the spin model the collision horizon keeps a longer
 * step from passing a collision, and 0.1 ms holds rms and peak a_y within
 * 0.25 % of a converged run (docs/performance.md); the orbital and paper
 * models, which have no horizon, keep 20 us, half a ball-ball contact at the
 * paper's speed. */
static double max_step_of(const cf_sim *s)
{
    if (s->opt[CF_SIM_MAX_STEP] > 0.0)
        return s->opt[CF_SIM_MAX_STEP];
    return s->model.state.spins ? 1e-4 : 2e-5;
}

static int build_integrator(cf_sim *s)
{
    int method = method_of(s->opt[CF_SIM_INTEGRATOR]), rk4 = method == CFI_ODE_RK4;
    double h_max = max_step_of(s);
    size_t index[CFI_STATE_MAX];
    cfi_arrow_shape shape;
    cfi_ode_opts o = cfi_ode_default_opts();
    /* the adaptive methods' first trial step, within their largest */
    o.h = rk4 ? s->opt[CF_SIM_STEP] : fmin(s->opt[CF_SIM_STEP], h_max);
    o.rtol = s->opt[CF_SIM_RTOL];
    o.h_max = rk4 ? 0.0 : h_max;
    /* the spin model's balls say how long a step can be without a
     * collision inside it (the orbital and paper models keep 1.1's steps) */
    o.horizon = s->model.state.spins ? cfi_model_horizon : NULL;
    o.rhs_end = cfi_model_rhs_end;
    o.atol_vec = s->work; /* copied by cfi_ode_init */
    cfi_model_fill_atol(&s->model, s->opt[CF_SIM_ATOL], s->work);
    if (method == CFI_ODE_ROS34PW2) {
        cfi_sim_jacobian_shape(&s->model, index, &shape);
        o.jacobian = cfi_sim_jacobian;
        o.shape = &shape; /* copied by cfi_ode_init */
    }
    int *dir = NULL;
    if (s->opt[CF_SIM_LOCATE_EVENTS] != 0.0) {
        o.n_events = cfi_event_count(s->model.n, s->model.stick_slip);
        o.events = cfi_model_events;
        if (!(dir = malloc(o.n_events * sizeof *dir)))
            return CF_ENOMEM;
        cfi_model_event_directions(&s->model, dir);
        o.directions = dir; /* copied by cfi_ode_init */
    }
    keep_counters(s);
    int rc = cfi_ode_init(&s->ode, s->model.state.size, method, &o);
    free(dir);
    return rc;
}

/* Go back to the caller's time inside the last step: its interpolated
 * state, the discrete state that held inside the step, and none of the
 * events of the step's end, which the restarted run has not reached. */
static void rewind_to_now(cf_sim *s)
{
    cfi_model *m = &s->model;
    size_t n = (size_t)m->n;
    memcpy(s->y, s->y_now, m->state.size * sizeof *s->y);
    s->t = s->now;
    if (s->at_step_end) {
        memcpy(m->pairs, s->pairs_before, n * sizeof *m->pairs);
        memcpy(m->regions, s->regions_before, n * sizeof *m->regions);
        memcpy(m->grips, s->grips_before, n * sizeof *m->grips);
    }
    s->at_step_end = 0;
    s->n_pending = 0;
    cfi_dispersion_rewind(&s->dispersion, m, s->t, s->y);
}

/* At the first advance the model sets up the state; after any change of
 * options the integrator is made anew, from the state at the caller's time:
 * the one place, with the stop time, where a run is cut. */
static int prepare(cf_sim *s)
{
    if (s->ode_ready)
        return CF_OK;
    int rc = CF_OK;
    if (!s->started)
        rc = cfi_model_start(&s->model, s->y, s->opt[CF_SIM_START_AT_EQUILIBRIUM] != 0.0);
    if (!s->started && rc == CF_OK)
        cfi_dispersion_start(&s->dispersion, &s->model, s->t, s->y);
    if (s->now < s->t)
        rewind_to_now(s);
    if (rc == CF_OK)
        rc = build_integrator(s);
    if (rc != CF_OK)
        return rc;
    s->ode_ready = 1;
    s->started = 1;
    return CF_OK;
}

/* An event reaches the caller: counted, then passed to the callback, which
 * sees the state at the event (the end of its step). */
static int deliver(cf_sim *s, const cf_event *e)
{
    s->now = s->t;
    s->events++;
    if (e->type == CF_EVENT_COLLISION_START) {
        s->collisions++;
        cfi_dispersion_collision(&s->dispersion, e->time);
    }
    return s->callback && s->callback(e, s->user) != 0;
}

/* The model's report of a change at the end of a step: delivered when the
 * step ends within the call, else kept until a call reaches it, so that
 * the events, like the samples, do not depend on how the run is split. */
static int report(void *ctx, const cf_event *e)
{
    cf_sim *s = ctx;
    /* a step reports each pair and each ball once at most: the room for 2N
     * is never short, and if it were the event would go out at once */
    if (e->time <= s->deliver_until || s->n_pending == 2 * (size_t)s->model.n)
        return deliver(s, e);
    s->pending[s->n_pending++] = *e;
    return 0;
}

/* The kept events, once the call reaches their time; those after one whose
 * callback stops the run stay kept. */
static int deliver_pending(cf_sim *s, double t_end)
{
    if (s->t > t_end)
        return CF_OK;
    size_t done = 0;
    int stop = 0;
    while (done < s->n_pending && !stop)
        stop = deliver(s, &s->pending[done++]);
    memmove(s->pending, s->pending + done, (s->n_pending - done) * sizeof *s->pending);
    s->n_pending -= done;
    return stop ? CF_ESTOPPED : CF_OK;
}

static int after_step(cf_sim *s)
{
    cfi_model *m = &s->model;
    size_t n = (size_t)m->n;
    int changed = 0;
    memcpy(s->pairs_before, m->pairs, n * sizeof *m->pairs);
    memcpy(s->regions_before, m->regions, n * sizeof *m->regions);
    memcpy(s->grips_before, m->grips, n * sizeof *m->grips);
    cfi_dispersion_step(&s->dispersion, m, s->t, s->y);
    cfi_step_end end = {s->t,     s->y,   s->ode.fired, s->ode.n_fired,
                        s->ode.m ? s->ode.g0 : NULL, report, s};
    int rc = cfi_model_after_step(m, &end, &changed, &s->min_gap);
    s->at_step_end = 1;
    if (changed)
        cfi_ode_restart(&s->ode); /* the discrete state switched the right-hand side,
                                   * or the model reset a ball's speed */
    return rc;
}

cfi_model cfi_sim_model_inside(const cf_sim *s)
{
    cfi_model m = s->model;
    if (s->at_step_end) {
        m.pairs = s->pairs_before;
        m.regions = s->regions_before;
        m.grips = s->grips_before;
    }
    return m;
}

void cfi_sim_sample(const cfi_model *m, double t, const double *y, double *deriv, double *row)
{
    const cfi_state_layout *L = &m->state;
    cfi_model_ring_derivative(m, y, deriv);
    row[0] = t;
    for (int i = 0; i < 3; i++) {
        row[1 + i] = y[L->ring_pos + i];
        row[4 + i] = y[L->ring_vel + i];
        row[7 + i] = deriv[L->ring_vel + i];
    }
}

/* A measured sample: the ring's, then the housing's and the sensor's
 * (cfi_model_measure), the sensor with sample k's noise. */
static void sample_measured(const cf_sim *s, const cfi_model *m, unsigned long long k,
                            double t, const double *y, double *row)
{
    cfi_sim_sample(m, t, y, s->deriv, row);
    cfi_model_measure(m, y, s->deriv, row + CF_SAMPLE_FIELDS);
    row[CF_MEASURED_FIELDS - 1] += cfi_sensor_noise(&m->sensor, k);
}

typedef struct recorder {
    double *buf;
    size_t capacity, written;
    size_t width; /* CF_SAMPLE_FIELDS or CF_MEASURED_FIELDS */
} recorder;

static double sample_time(const cf_sim *s, unsigned long long k)
{
    return s->grid_origin + (double)k / s->fs;
}

/* The state at t within the last accepted step, into out: the step's end
 * state itself, or its dense output. */
static const double *state_at(const cf_sim *s, double t, double *out)
{
    if (t == s->t)
        return s->y;
    return cfi_ode_dense(&s->ode, t, out) == CF_OK ? out : NULL;
}

/* The samples due up to t1 (<= s->t): every one since the last recorded
 * lies in the last accepted step, which was recorded up to its start. A
 * state still finite but whose acceleration is not (a run blowing up) ends
 * the record, so that every sample written is a number. */
static int record_due(cf_sim *s, recorder *r, double t1)
{
    cfi_model inside = cfi_sim_model_inside(s);
    for (; r->written < r->capacity; r->written++, s->next_k++) {
        double tk = sample_time(s, s->next_k);
        if (tk > t1)
            return CF_OK;
        const double *y = state_at(s, tk, s->work);
        if (!y)
            return CF_ENONFINITE; /* no dense output covers tk: cannot happen */
        double *row = r->buf + r->width * r->written;
        if (r->width == CF_MEASURED_FIELDS)
            sample_measured(s, &inside, s->next_k, tk, y, row);
        else
            cfi_sim_sample(&inside, tk, y, s->deriv, row);
        if (!cfi_all_finite(row, r->width))
            return CF_ENONFINITE;
    }
    return CF_OK;
}

static int check_end(const cf_sim *s, double t_end)
{
    if (!isfinite(t_end))
        return CF_EINVAL;
    return t_end >= s->now ? CF_OK : CF_EDOM;
}

/* The stop time while it lies ahead, else no bound. */
static double step_bound(const cf_sim *s)
{
    double stop = s->opt[CF_SIM_STOP_TIME];
    return stop > s->t ? stop : HORIZON;
}

/* The caller's time becomes t (within the last accepted step). */
static void settle(cf_sim *s, double t)
{
    s->now = t;
    if (t < s->t && !state_at(s, t, s->y_now))
        s->now = s->t; /* no dense output covers t: cannot happen */
}

static int run(cf_sim *s, double t_end, recorder *r)
{
    int rc = prepare(s);
    if (rc != CF_OK)
        return rc;
    s->deliver_until = t_end;
    if (r)
        rc = record_due(s, r, fmin(s->t, t_end)); /* those the last step covers */
    if (rc == CF_OK)
        rc = deliver_pending(s, t_end);
    double limit = s->opt[CF_SIM_STEP_LIMIT], taken = 0.0;
    while (rc == CF_OK && s->t < t_end) {
        /* between steps, where the next call goes on as this one would */
        if (limit > 0.0 && taken++ == limit) {
            rc = CF_ESTOPPED;
            break;
        }
        rc = cfi_ode_step(&s->ode, cfi_model_rhs, &s->model, &s->t, s->y, step_bound(s));
        if (rc == CF_OK)
            s->at_step_end = 0;
        if (rc == CF_OK && r)
            rc = record_due(s, r, fmin(s->t, t_end));
        if (rc == CF_OK)
            rc = after_step(s);
    }
    settle(s, fmin(s->t, t_end));
    return rc;
}

/* An advance passes the samples before the caller's time unrecorded: the
 * next record starts at the first sample at or after it. */
static void skip_passed_samples(cf_sim *s)
{
    if (!(s->fs > 0.0))
        return;
    double k = ceil((s->now - s->grid_origin) * s->fs);
    unsigned long long first = k > 0.0 ? (unsigned long long)k : 0;
    while (first > 0 && sample_time(s, first - 1) >= s->now)
        first--;
    while (sample_time(s, first) < s->now)
        first++;
    if (first > s->next_k)
        s->next_k = first;
}

int cf_sim_advance(cf_sim *s, double t_end)
{
    if (!s)
        return CF_EINVAL;
    int rc = check_end(s, t_end);
    if (rc != CF_OK)
        return rc;
    rc = run(s, t_end, NULL);
    skip_passed_samples(s);
    return rc;
}

/* A new rate starts a new grid at the caller's time; a filter whose cutoff
 * follows the rate restarts the integrator there, as a change of options
 * does. */
static void set_grid(cf_sim *s, double fs)
{
    if (fs == s->fs)
        return;
    s->fs = fs;
    s->grid_origin = s->now;
    s->next_k = 0;
    if (cfi_model_set_rate(&s->model, fs))
        s->ode_ready = 0;
}

static int record(cf_sim *s, double t_end, double fs, double *buf, size_t capacity,
                  size_t *written, size_t width)
{
    if (written)
        *written = 0;
    if (!s || !buf || !written || !isfinite(fs))
        return CF_EINVAL;
    int rc = check_end(s, t_end);
    if (rc != CF_OK)
        return rc;
    if (!(fs > 0.0) || capacity == 0)
        return CF_EDOM;
    set_grid(s, fs);
    /* stop at the last sample the buffer holds, so none is lost */
    double t_full = sample_time(s, s->next_k + capacity - 1);
    recorder r = {buf, capacity, 0, width};
    rc = run(s, fmin(t_end, t_full), &r);
    *written = r.written;
    if (rc == CF_OK && t_full < t_end)
        rc = CF_EBUFSIZE;
    return rc;
}

int cf_sim_record(cf_sim *s, double t_end, double fs, double *buf, size_t capacity,
                  size_t *written)
{
    return record(s, t_end, fs, buf, capacity, written, CF_SAMPLE_FIELDS);
}

int cf_sim_record_measured(cf_sim *s, double t_end, double fs, double *buf, size_t capacity,
                           size_t *written)
{
    return record(s, t_end, fs, buf, capacity, written, CF_MEASURED_FIELDS);
}
