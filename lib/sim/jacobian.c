/*
 * jacobian.c - the bearing's Jacobian in the arrow shape of the ODE layer
 * (jacobian.h): the shape from the state layout, and the forward
 * differences that fill it, the ring's columns from whole right-hand
 * sides and the balls' from their own terms.
 */
#include <string.h>

#include "sim/jacobian.h"

/* The border's most components: the ring's, its free tilts', the
 * housing's and the sensor chain's. */
#define BORDER_MAX                                                                        \
    (CFI_RING_STATES + CFI_TILT_STATES + CFI_HOUSING_STATES + CFI_SENSOR_MAX_STATES)

/* sqrt(DBL_EPSILON): the relative step of a forward difference that
 * balances its truncation and its rounding (Dennis & Schnabel, "Numerical
 * Methods for Unconstrained Optimization", 5.4). */
#define FD_REL 1.4901161193847656e-08

/* The components' typical sizes, the floor of each step where a component
 * passes 0: a micrometre of the ring's displacement (the contacts'
 * approach is some micrometres), a millimetre per second of its velocity,
 * as much again per its tilt arm for the tilts; a radian of a ball's
 * angle, the rolling speed V_1 and its spin V_1 / R. */
#define RING_POS_TYPICAL 1e-6
#define RING_VEL_TYPICAL 1e-3
/* The sensor chain's states are accelerations and their rates, linear in
 * the mounted body's acceleration: its forward difference is exact at any
 * step, and 1 m/s^2 (in the unit of either) keeps it clear of rounding. */
#define SENSOR_TYPICAL 1.0

/* count components from first on into the border, each of this typical
 * size (typ NULL: not wanted). */
static size_t put(size_t *index, double *typ, size_t at, size_t first, size_t count,
                  double typical)
{
    for (size_t i = 0; i < count; i++) {
        index[at + i] = first + i;
        if (typ)
            typ[at + i] = typical;
    }
    return at + count;
}

/* The shape, and the typical size of each border component into typ. */
static void shape_of(const cfi_model *m, size_t *index, double *typ, cfi_arrow_shape *shape)
{
    const cfi_state_layout *L = &m->state;
    double arm = m->contact.tilt_arm;
    size_t at = put(index, typ, 0, L->ring_pos, 3, RING_POS_TYPICAL);
    at = put(index, typ, at, L->ring_vel, 3, RING_VEL_TYPICAL);
    if (L->tilts) {
        at = put(index, typ, at, L->ring_tilt, 2, RING_POS_TYPICAL / arm);
        at = put(index, typ, at, L->tilt_rate, 2, RING_VEL_TYPICAL / arm);
    }
    if (L->housing) {
        at = put(index, typ, at, L->housing_pos, 2, RING_POS_TYPICAL);
        at = put(index, typ, at, L->housing_vel, 2, RING_VEL_TYPICAL);
    }
    at = put(index, typ, at, L->sensor, (size_t)L->sensor_states, SENSOR_TYPICAL);
    size_t nb = at, bs = L->spins ? 3 : 2;
    for (int j = 0; j < m->n; j++) {
        index[at++] = L->ball_angle + (size_t)j;
        index[at++] = L->ball_speed + (size_t)j;
        if (L->spins)
            index[at++] = L->ball_spin + (size_t)j;
    }
    *shape = (cfi_arrow_shape){nb, (size_t)m->n, bs, index};
}

void cfi_sim_jacobian_shape(const cfi_model *m, size_t *index, cfi_arrow_shape *shape)
{
    shape_of(m, index, NULL, shape);
}

/* The typical sizes of a ball's components: angle, speed, spin. */
static void ball_typical(const cfi_model *m, double typ[CFI_BALL_TERMS])
{
    double v = m->rolling_speed > 0.0 ? m->rolling_speed : RING_VEL_TYPICAL;
    typ[0] = 1.0;
    typ[1] = v;
    typ[2] = v / m->ball_r;
}

/* A forward step for y, made exact: (y + h) - y is what the difference
 * divides by. */
static double step_for(double y, double typical)
{
    double h = FD_REL * fmax(fabs(y), typical);
    double moved = y + h;
    return moved - y;
}

/* The ring's columns: one whole right-hand side per border component,
 * every row of it (ring and balls) at once. */
static void ring_columns(const cfi_model *m, double t, const double *y, const double *f,
                         cfi_jacobian *J, const size_t *index, const double *typ, double *yp,
                         double *fp)
{
    size_t nb = J->nb, bs = J->bs, n = m->state.size;
    memcpy(yp, y, n * sizeof *yp);
    for (size_t c = 0; c < nb; c++) {
        size_t i = index[c];
        double h = step_for(y[i], typ[c]);
        yp[i] = y[i] + h;
        cfi_model_rhs(t, yp, fp, (void *)m);
        yp[i] = y[i];
        for (size_t r = 0; r < nb; r++)
            J->border[r * nb + c] = (fp[index[r]] - f[index[r]]) / h;
        for (size_t k = 0; k < J->nk; k++)
            for (size_t b = 0; b < bs; b++) {
                size_t row = index[nb + k * bs + b];
                J->down[(k * bs + b) * nb + c] = (fp[row] - f[row]) / h;
            }
    }
}

/* Ball j's terms at yp: its rates, and the ring's rows its load gives
 * (at y's ring, so that the damping's part is the same in every one). */
static void ball_terms(const cfi_model *m, const double *y, const double *yp,
                       const double *pose, int j, const size_t *index, size_t nb,
                       double rates[CFI_BALL_TERMS], double ring[BORDER_MAX], double *scratch)
{
    double load[CFI_POSE] = {0.0};
    cfi_model_ball_terms(m, yp, pose, j, rates, load);
    cfi_model_ring_rates(m, y, load, scratch);
    for (size_t r = 0; r < nb; r++)
        ring[r] = scratch[index[r]];
}

/* The balls' columns: component c of every ball moved at once, each
 * ball's own terms read off (they see their own state and the ring's
 * only). */
static void ball_columns(const cfi_model *m, const double *y, cfi_jacobian *J,
                         const size_t *index, double *yp, double *scratch)
{
    size_t nb = J->nb, bs = J->bs, n = m->state.size;
    double pose[CFI_POSE], typ[CFI_BALL_TERMS], rates0[CFI_MAX_BALLS][CFI_BALL_TERMS];
    double ring0[CFI_MAX_BALLS][BORDER_MAX], h[CFI_MAX_BALLS], rates[CFI_BALL_TERMS];
    double ring[BORDER_MAX];
    cfi_model_pose(m, y, pose);
    ball_typical(m, typ);
    for (int j = 0; j < m->n; j++)
        ball_terms(m, y, y, pose, j, index, nb, rates0[j], ring0[j], scratch);
    for (size_t c = 0; c < bs; c++) {
        memcpy(yp, y, n * sizeof *yp);
        for (size_t k = 0; k < J->nk; k++) {
            size_t i = index[nb + k * bs + c];
            h[k] = step_for(y[i], typ[c]);
            yp[i] = y[i] + h[k];
        }
        for (size_t k = 0; k < J->nk; k++) {
            ball_terms(m, y, yp, pose, (int)k, index, nb, rates, ring, scratch);
            for (size_t r = 0; r < bs; r++)
                J->diag[(k * bs + r) * bs + c] = (rates[r] - rates0[k][r]) / h[k];
            for (size_t r = 0; r < nb; r++)
                J->up[(k * nb + r) * bs + c] = (ring[r] - ring0[k][r]) / h[k];
        }
    }
}

int cfi_sim_jacobian(double t, const double *y, const double *f, cfi_jacobian *J, void *ctx)
{
    const cfi_model *m = ctx;
    size_t index[CFI_STATE_MAX];
    double yp[CFI_STATE_MAX], scratch[CFI_STATE_MAX], typ[BORDER_MAX];
    cfi_arrow_shape shape;
    shape_of(m, index, typ, &shape);
    ring_columns(m, t, y, f, J, index, typ, yp, scratch);
    ball_columns(m, y, J, index, yp, scratch);
    J->evals += J->nb + J->bs + 1;
    return 0;
}
