/*
 * simulation.c - the public simulation handle: its creation from a bearing
 * and a definition (or the defaults), its options, the placement of the
 * balls, and what can be read of it between advances.
 *
 * The model's constants are rebuilt whenever an option changes, so that
 * they always describe the bearing and the options the handle holds; the
 * integrator is rebuilt lazily at the next advance (advance.c).
 */
#include <stdlib.h>
#include <string.h>

#include "sim/simulation_internal.h"

static void sim_free(cf_sim *s)
{
    cfi_ode_free(&s->ode);
    free(s->y);
    free(s->model.pairs);
    free(s->model.regions);
    free(s->model.grips);
    free(s->pending);
    free(s->pairs_before);
    free(s->regions_before);
    free(s->grips_before);
    free(s);
}

/* A handle of bearing b with the options opt, the balls laid out by the
 * options' start pattern, the ring at rest at 0 until the first advance. */
static int new_sim(const cf_bearing *b, const double *opt, cf_sim **out)
{
    cf_sim *s = calloc(1, sizeof *s);
    if (!s)
        return CF_ENOMEM;
    s->bearing = *b;
    memcpy(s->opt, opt, sizeof s->opt);
    size_t n = (size_t)b->v[CF_PARAM_BALL_COUNT];
    size_t size = cfi_state_max_size((int)n); /* whatever blocks are states */
    s->y = calloc(4 * size, sizeof *s->y);
    cfi_discrete d = {calloc(n, sizeof *d.pairs), calloc(n, sizeof *d.regions),
                      calloc(n, sizeof *d.grips)};
    cfi_model_init(&s->model, &s->bearing, d);
    s->pending = calloc(2 * n, sizeof *s->pending);
    s->pairs_before = calloc(n, sizeof *s->pairs_before);
    s->regions_before = calloc(n, sizeof *s->regions_before);
    s->grips_before = calloc(n, sizeof *s->grips_before);
    if (!s->y || !d.pairs || !d.regions || !d.grips || !s->pending || !s->pairs_before ||
        !s->regions_before || !s->grips_before) {
        sim_free(s);
        return CF_ENOMEM;
    }
    s->work = s->y + size;
    s->deriv = s->y + 2 * size;
    s->y_now = s->y + 3 * size;
    int rc = cfi_model_build(&s->model, s->opt);
    if (rc != CF_OK) {
        sim_free(s);
        return rc;
    }
    cfi_model_lay_out(&s->model, s->opt, s->y);
    s->min_gap = INFINITY;
    cfi_dispersion_init(&s->dispersion);
    *out = s;
    return CF_OK;
}

int cf_sim_create(const cf_bearing *b, cf_sim **out)
{
    if (!out)
        return CF_EINVAL;
    *out = NULL;
    if (!b)
        return CF_EINVAL;
    double opt[CFI_SIM_OPTION_COUNT];
    cfi_table_defaults(&cfi_sim_options, opt);
    return new_sim(b, opt, out);
}

/* Whether the ring has an equilibrium on the balls as they are laid out:
 * what the first advance would look for. */
static int check_start(const cf_sim *s)
{
    if (s->opt[CF_SIM_START_AT_EQUILIBRIUM] == 0.0)
        return CF_OK;
    double pose[CFI_POSE];
    return cfi_model_equilibrium(&s->model, s->y, pose);
}

int cf_sim_create_from(const cf_bearing *b, const cf_sim_def *def, cf_sim **out)
{
    if (!out)
        return CF_EINVAL;
    *out = NULL;
    double opt[CFI_SIM_OPTION_COUNT];
    int rc = b ? cfi_table_def_read(&cfi_sim_options, def, opt, NULL) : CF_EINVAL;
    cf_sim *s = NULL;
    if (rc == CF_OK)
        rc = new_sim(b, opt, &s);
    if (rc == CF_OK && (rc = check_start(s)) != CF_OK) {
        sim_free(s);
        return rc;
    }
    *out = s;
    return rc;
}

void cf_sim_free(cf_sim *s)
{
    if (s)
        sim_free(s);
}

int cf_sim_set(cf_sim *s, cf_sim_option o, double value)
{
    if (!s)
        return CF_EINVAL;
    int rc = cfi_table_check(&cfi_sim_options, (int)o, value);
    if (rc != CF_OK)
        return rc;
    if (cfi_sim_option_is_driver(o)) {
        s->opt[o] = value; /* the run goes on with the same steps */
        return CF_OK;
    }
    /* the tilts' and the spins' states exist from the start or not at all */
    if (o == CF_SIM_RING_TILTS && s->started && value != s->opt[o])
        return CF_EDOM;
    if (o == CF_SIM_BALL_MODEL && s->started &&
        (value == CF_BALL_MODEL_SPIN) != (s->opt[o] == CF_BALL_MODEL_SPIN))
        return CF_EDOM;
    double opt[CFI_SIM_OPTION_COUNT];
    memcpy(opt, s->opt, sizeof opt);
    opt[o] = value;
    cfi_model model = s->model;
    if ((rc = cfi_model_build(&model, opt)) != CF_OK)
        return rc;
    /* nor do the housing's and the sensor chain's */
    if (s->started && !cfi_model_same_layout(&model.state, &s->model.state))
        return CF_EDOM;
    memcpy(s->opt, opt, sizeof opt);
    s->model = model;
    s->ode_ready = 0; /* the integrator is rebuilt at the next advance */
    if (cfi_sim_option_is_start(o) && !s->started && !s->placed)
        cfi_model_lay_out(&s->model, s->opt, s->y);
    return CF_OK;
}

int cf_sim_get(const cf_sim *s, cf_sim_option o, double *value)
{
    if (!s || !value || !cfi_table_row(&cfi_sim_options, (int)o))
        return CF_EINVAL;
    *value = s->opt[o];
    return CF_OK;
}

int cf_sim_get_def(const cf_sim *s, cf_sim_def *def)
{
    return s ? cfi_table_def_write(&cfi_sim_options, def, s->opt) : CF_EINVAL;
}

int cf_sim_set_event_callback(cf_sim *s, cf_event_fn fn, void *user)
{
    if (!s)
        return CF_EINVAL;
    s->callback = fn;
    s->user = user;
    return CF_OK;
}

int cf_sim_place_ball(cf_sim *s, int ball, double angle, double speed)
{
    if (!s || !isfinite(angle) || !isfinite(speed))
        return CF_EINVAL;
    if (s->started || ball < 0 || ball >= s->model.n)
        return CF_EDOM;
    double *phi = s->y + s->model.state.ball_angle;
    double old = phi[ball];
    phi[ball] = cfi_one_turn(angle);
    if (!cfi_model_balls_apart(&s->model, s->y)) {
        phi[ball] = old;
        return CF_EDOM;
    }
    s->y[s->model.state.ball_speed + ball] = speed;
    s->placed = 1;
    return CF_OK;
}

/* The angles as the state holds them: ball 0's in [0, 2 pi), each next one
 * ahead of the one before by less than a turn. */
static void unwrap_angles(int n, const double *angle, double *phi)
{
    phi[0] = cfi_one_turn(angle[0]);
    for (int j = 1; j < n; j++)
        phi[j] = phi[j - 1] + cfi_one_turn(angle[j] - angle[j - 1]);
}

int cf_sim_place_balls(cf_sim *s, int n, const double *angle, const double *speed)
{
    if (!s || !angle || !cfi_all_finite(angle, n > 0 ? (size_t)n : 0) ||
        (speed && !cfi_all_finite(speed, n > 0 ? (size_t)n : 0)))
        return CF_EINVAL;
    const cfi_state_layout *L = &s->model.state;
    if (s->started || n != s->model.n)
        return CF_EDOM;
    memcpy(s->work, s->y, L->size * sizeof *s->y); /* a trial state */
    unwrap_angles(n, angle, s->work + L->ball_angle);
    if (!cfi_model_balls_apart(&s->model, s->work))
        return CF_EDOM;
    memcpy(s->y + L->ball_angle, s->work + L->ball_angle, (size_t)n * sizeof *s->y);
    for (int j = 0; j < n; j++)
        s->y[L->ball_speed + j] = speed ? speed[j] : NAN;
    s->placed = 1;
    return CF_OK;
}

int cf_sim_ball(const cf_sim *s, int ball, cf_ball_quantity q, double *value)
{
    if (!s || !value || ball < 0 || ball >= s->model.n)
        return CF_EINVAL;
    const cfi_state_layout *L = &s->model.state;
    const double *y = cfi_sim_state_now(s);
    double phi = y[L->ball_angle + ball];
    switch (q) {
    case CF_BALL_ANGLE:
        *value = cfi_one_turn(phi);
        return CF_OK;
    case CF_BALL_SPEED:
        *value = y[L->ball_speed + ball];
        return CF_OK;
    case CF_BALL_GAP:
        *value = cfi_pair_gap(&s->model, y, ball);
        return CF_OK;
    case CF_BALL_FORCE: {
        cfi_model m = cfi_sim_model_now(s);
        *value = s->started ? cfi_model_ball_contact(&m, y, ball).force : 0.0;
        return CF_OK;
    }
    case CF_BALL_SPIN: /* without a spin state, rolling on the outer race */
        if (L->spins && s->started)
            *value = y[L->ball_spin + ball];
        else
            *value = y[L->ball_speed + ball] /
                     cfi_raceway_at(&s->model.recess, phi).rolling_radius;
        return CF_OK;
    case CF_BALL_REGION:
        *value = s->started ? (double)cfi_sim_model_now(s).regions[ball] : 0.0;
        return CF_OK;
    default:
        return CF_EINVAL;
    }
}

int cf_sim_ring(const cf_sim *s, double out[9])
{
    if (!s || !out)
        return CF_EINVAL;
    double row[CF_SAMPLE_FIELDS] = {0};
    double deriv[CFI_STATE_MAX];
    const cfi_state_layout *L = &s->model.state;
    if (s->started) {
        cfi_model m = cfi_sim_model_now(s);
        cfi_sim_sample(&m, s->now, cfi_sim_state_now(s), deriv, row);
    } else {
        memcpy(row + 1, s->y + L->ring_pos, 3 * sizeof *row);
        memcpy(row + 4, s->y + L->ring_vel, 3 * sizeof *row);
    }
    memcpy(out, row + 1, 9 * sizeof *out);
    return CF_OK;
}

int cf_sim_ring_tilts(const cf_sim *s, double out[4])
{
    if (!s || !out)
        return CF_EINVAL;
    const cfi_state_layout *L = &s->model.state;
    const double *y = cfi_sim_state_now(s);
    double pose[CFI_POSE];
    cfi_model_pose(&s->model, y, pose);
    out[0] = pose[3];
    out[1] = pose[4];
    out[2] = L->tilts ? y[L->tilt_rate] : 0.0;
    out[3] = L->tilts ? y[L->tilt_rate + 1] : 0.0;
    return CF_OK;
}

int cf_sim_stat(const cf_sim *s, cf_stat which, double *value)
{
    if (!s || !value)
        return CF_EINVAL;
    const cfi_ode *o = &s->ode;
    switch (which) {
    case CF_STAT_TIME: *value = s->now; return CF_OK;
    case CF_STAT_STEPS: *value = (double)(s->base_steps + o->n_accepted); return CF_OK;
    case CF_STAT_REJECTED: *value = (double)(s->base_rejected + o->n_rejected); return CF_OK;
    case CF_STAT_RHS_EVALS: *value = (double)(s->base_rhs + o->n_rhs); return CF_OK;
    case CF_STAT_EVENTS: *value = (double)s->events; return CF_OK;
    case CF_STAT_COLLISIONS: *value = (double)s->collisions; return CF_OK;
    case CF_STAT_MIN_GAP: *value = s->min_gap; return CF_OK;
    case CF_STAT_FIRST_COLLISION: *value = s->dispersion.first_collision; return CF_OK;
    case CF_STAT_COLLISION_RATE:
        *value = s->now > 0.0 ? (double)s->collisions / s->now : 0.0;
        return CF_OK;
    case CF_STAT_GAP_SPREAD:
        *value = cfi_dispersion_spread(&s->dispersion, &s->model, s->now, cfi_sim_state_now(s));
        return CF_OK;
    default: return CF_EINVAL;
    }
}

const cfi_model *cfi_sim_model(const cf_sim *s, const double **y)
{
    if (!s || !y || !s->ode_ready)
        return NULL;
    *y = s->y;
    return &s->model;
}

int cf_sim_equilibrium(const cf_sim *s, double xyz[3])
{
    if (!s || !xyz)
        return CF_EINVAL;
    double pose[CFI_POSE];
    int rc = cfi_model_equilibrium(&s->model, cfi_sim_state_now(s), pose);
    if (rc == CF_OK)
        memcpy(xyz, pose, 3 * sizeof *xyz);
    return rc;
}
