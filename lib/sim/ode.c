/*
 * ode.c - the integration layer under the bearing stepper: explicit
 * Runge-Kutta steps and the linearly implicit ROS34PW2, each with an
 * end-of-step evaluation reused as the next first stage, error control,
 * continuous extensions, and the location of event roots inside a step.
 * ode.h states the contract; this file knows nothing about bearings.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sim/ode.h"

#define KEND 6         /* k[KEND] = f(t1, y1), the next step's first stage */
#define SAFETY 0.9     /* the controller of ode.h: h * 0.9 err^(-1/q) */
#define STRETCH 1.01   /* as Hairer's codes: no sliver of a step before t_end */
/* ROS34PW2 keeps J for this many accepted steps: a W-method keeps its
 * order with any J, and J mostly changes slowly beside the step; 10 halves
 * the work of a new J every step where the hook costs some ten evaluations
 * of f (docs/performance.md), and more saves little. */
#define JAC_MAX_AGE 10

/*
 * An explicit Runge-Kutta method: s stages k[0..s-1], the solution
 * y1 = y0 + h sum b_j k_j, then the end stage k[KEND] = f(t1, y1). The error
 * and dense weights index k[0..6]; unused stages have weight 0 and are never
 * read. An all-zero e means no error estimate (fixed step); an all-zero d
 * leaves the dense output the cubic Hermite interpolant. An implicit
 * method has its stages in cfi_ode_ros instead; err_root is 1/q of the
 * controller (ode.h).
 */
typedef struct cfi_ode_tableau {
    int s;
    int adaptive;
    int implicit;
    double err_root;
    double c[6];
    double a[6][6];
    double b[6];
    double e[7];
    double d[7];
} tableau;

static const tableau rk4 = {
    .s = 4,
    .c = {0.0, 0.5, 0.5, 1.0},
    .a = {{0.0}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}},
    .b = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6},
};

/* Dormand & Prince (1980) as printed in Hairer, Norsett, Wanner, "Solving
 * ODEs I", Table II.5.2, with e = b - b_hat and the dense weights d of the
 * continuous extension of order 4 (Hairer's dopri5 code, CONTD5). b equals the
 * seventh row of a, so the end stage is the pair's seventh (FSAL) stage. */
static const tableau dopri5 = {
    .s = 6,
    .adaptive = 1,
    .err_root = 1.0 / 5,
    .c = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0},
    .a = {{0.0},
          {1.0 / 5},
          {3.0 / 40, 9.0 / 40},
          {44.0 / 45, -56.0 / 15, 32.0 / 9},
          {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
          {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656}},
    .b = {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
    .e = {71.0 / 57600, 0.0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525,
          -1.0 / 40},
    .d = {-12715105075.0 / 11282082432, 0.0, 87487479700.0 / 32700410799,
          -10690763975.0 / 1880347072, 701980252875.0 / 199316789632,
          -1453857185.0 / 822651844, 69997945.0 / 29380423},
};

/* ROS34PW2's steps are cfi_ode_ros's; the tableau holds what the shared
 * control needs: the error estimate's order 3 and the Hermite dense output. */
static const tableau ros34pw2 = {.s = 4, .adaptive = 1, .implicit = 1, .err_root = 1.0 / 3};

/* ROS34PW2 as Rang & Angermann (BIT 45, 2005) print it: alpha_ij, the
 * off-diagonal gamma_ij, gamma, b and the embedded b_hat. The rows of
 * alpha + gamma of stage 4 are b (stiffly accurate). */
#define ROS_GAMMA 4.3586652150845900e-01
static const double ros_alpha[4][4] = {{0.0},
                                       {8.7173304301691801e-01},
                                       {8.4457060015369423e-01, -1.1299064236484185e-01},
                                       {0.0, 0.0, 1.0}};
static const double ros_gamma[4][4] = {
    {ROS_GAMMA},
    {-8.7173304301691801e-01, ROS_GAMMA},
    {-9.0338057013044082e-01, 5.4180672388095326e-02, ROS_GAMMA},
    {2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, ROS_GAMMA}};
static const double ros_b[4] = {2.4212380706095346e-01, -1.2232505839045147e+00,
                                1.5452602553351020e+00, 4.3586652150845900e-01};
static const double ros_b_hat[4] = {3.7810903145819369e-01, -9.6042292212423178e-02,
                                    5.0000000000000000e-01, 2.1793326075422950e-01};

/* Gamma^-1 of the lower triangular Gamma, by forward substitution. */
static void invert_gamma(double inv[4][4])
{
    for (int col = 0; col < 4; col++)
        for (int i = 0; i < 4; i++) {
            double s = i == col ? 1.0 : 0.0;
            for (int j = col; j < i; j++)
                s -= ros_gamma[i][j] * inv[j][col];
            inv[i][col] = i < col ? 0.0 : s / ros_gamma[i][i];
        }
}

/* The printed coefficients in the form of cfi_ode_ros (Hairer & Wanner II,
 * IV.7): a = alpha Gamma^-1, c = diag(1/gamma) - Gamma^-1, m = b Gamma^-1,
 * e = (b - b_hat) Gamma^-1, each over k[] with u_j in k[1 + j]. */
static cfi_ode_ros ros_of_printed(void)
{
    double inv[4][4];
    cfi_ode_ros r = {.gamma = ROS_GAMMA};
    invert_gamma(inv);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            r.alpha[i] += ros_alpha[i][j];
            r.gsum[i] += ros_gamma[i][j];
            r.m[1 + j] += ros_b[i] * inv[i][j];
            r.e[1 + j] += (ros_b[i] - ros_b_hat[i]) * inv[i][j];
            r.c[i][1 + j] = j < i ? -inv[i][j] : 0.0;
            for (int l = 0; l < 4; l++)
                r.a[i][1 + j] += ros_alpha[i][l] * inv[l][j];
        }
    return r;
}

/* ---- options ------------------------------------------------------------ */

cfi_ode_opts cfi_ode_default_opts(void)
{
    cfi_ode_opts o = {0};
    o.rtol = 1e-6;
    o.atol = 1e-9;
    o.facmin = 0.2;
    o.facmax = 10.0;
    return o;
}

static int check_opts(const cfi_ode_opts *p, size_t n, int method)
{
    const double v[] = {p->h, p->rtol, p->atol, p->h_min, p->h_max,
                        p->facmin, p->facmax, p->t_tol};
    if (!cfi_all_finite(v, sizeof v / sizeof v[0]))
        return CF_EINVAL;
    if ((p->n_events > 0) != (p->events != NULL))
        return CF_EINVAL;
    if (method == CFI_ODE_ROS34PW2 && !p->jacobian)
        return CF_EINVAL;
    if (p->atol_vec && !cfi_all_finite(p->atol_vec, n))
        return CF_EINVAL;
    if (p->h < 0 || (method == CFI_ODE_RK4 && p->h == 0) || p->rtol < 0 ||
        p->atol <= 0 || p->h_min < 0 || p->h_max < 0 || p->t_tol < 0)
        return CF_EDOM;
    if (!(p->facmin > 0 && p->facmin <= 1 && p->facmax >= 1))
        return CF_EDOM;
    if (p->h_max > 0 && (p->h_min > p->h_max || p->h > p->h_max))
        return CF_EDOM;
    for (size_t i = 0; p->atol_vec && i < n; i++)
        if (p->atol_vec[i] <= 0)
            return CF_EDOM;
    for (size_t k = 0; p->directions && k < p->n_events; k++)
        if (p->directions[k] < -1 || p->directions[k] > 1)
            return CF_EDOM;
    return CF_OK;
}

/* ---- workspace ---------------------------------------------------------- */

/* Hands out consecutive blocks of one allocation. */
static double *take(double **cursor, size_t count)
{
    double *p = *cursor;
    *cursor += count;
    return p;
}

static void carve(cfi_ode *o)
{
    size_t n = o->n, m = o->m;
    double *c = o->mem;
    o->y0 = take(&c, n);
    o->y1 = take(&c, n);
    o->ytmp = take(&c, n);
    o->y_last = take(&c, n);
    o->atol = take(&c, n);
    for (int j = 0; j < 7; j++)
        o->k[j] = take(&c, n);
    for (int j = 0; j < 5; j++) {
        o->r[j] = take(&c, n);
        o->r_new[j] = take(&c, n);
    }
    o->g0 = take(&c, m);
    o->g1 = take(&c, m);
    o->ga = take(&c, m);
    o->gc = take(&c, m);
    o->g_end = take(&c, m);
    o->side = o->ints;
    o->dir = m ? o->ints + m : NULL; /* no events: ints may be NULL, and NULL + 0 is UB */
}

#define N_VECTORS 22 /* y0 y1 ytmp y_last atol, 7 stages, 2 x 5 dense */
#define M_VECTORS 5  /* g0 g1 ga gc g_end */

static int allocate(cfi_ode *o)
{
    size_t n = o->n, m = o->m, cap = SIZE_MAX / sizeof(double);
    /* m first, so that cap - M_VECTORS * m cannot wrap */
    if (m > cap / (2 * M_VECTORS) || n > (cap - M_VECTORS * m) / N_VECTORS ||
        m > SIZE_MAX / (2 * sizeof(int) + sizeof(cfi_root)))
        return CF_ENOMEM;
    /* calloc: unused stages and RK4's fifth dense term stay 0.0 */
    o->mem = calloc(N_VECTORS * n + M_VECTORS * m, sizeof(double));
    o->ints = m ? calloc(2 * m, sizeof(int)) : NULL;
    o->fired = m ? calloc(m, sizeof(cfi_root)) : NULL;
    if (!o->mem || (m && (!o->ints || !o->fired))) {
        cfi_ode_free(o);
        return CF_ENOMEM;
    }
    carve(o);
    return CF_OK;
}

/* ROS34PW2's J in the caller's shape, or dense on every component. */
static int allocate_jacobian(cfi_ode *o, const cfi_arrow_shape *shape)
{
    if (shape)
        return cfi_arrow_init(&o->arrow, o->n, shape);
    size_t *all = malloc(o->n * sizeof *all);
    if (!all)
        return CF_ENOMEM;
    for (size_t i = 0; i < o->n; i++)
        all[i] = i;
    cfi_arrow_shape dense = {o->n, 0, 0, all};
    int st = cfi_arrow_init(&o->arrow, o->n, &dense);
    free(all);
    return st;
}

static const tableau *tableau_of(int method)
{
    switch (method) {
    case CFI_ODE_RK4:
        return &rk4;
    case CFI_ODE_DOPRI5:
        return &dopri5;
    case CFI_ODE_ROS34PW2:
        return &ros34pw2;
    default:
        return NULL;
    }
}

int cfi_ode_init(cfi_ode *o, size_t n, int method, const cfi_ode_opts *opts)
{
    cfi_ode_opts def = cfi_ode_default_opts();
    const cfi_ode_opts *p = opts ? opts : &def;
    if (!o || !tableau_of(method))
        return CF_EINVAL;
    if (n == 0)
        return CF_EDOM;
    int st = check_opts(p, n, method);
    if (st)
        return st;
    cfi_ode w = {0};
    w.n = n;
    w.m = p->n_events;
    w.tab = tableau_of(method);
    w.rtol = p->rtol;
    w.h_min = p->h_min;
    w.h_max = p->h_max;
    w.horizon = p->horizon;
    w.rhs_end = p->rhs_end;
    w.facmin = p->facmin;
    w.facmax = p->facmax;
    w.t_tol = p->t_tol;
    w.events = p->events;
    w.h_next = p->h;
    st = allocate(&w);
    if (st)
        return st;
    if (w.tab->implicit) {
        w.jac = p->jacobian;
        w.ros = ros_of_printed();
        st = allocate_jacobian(&w, p->shape);
        if (st) {
            cfi_ode_free(&w);
            return st;
        }
    }
    for (size_t i = 0; i < n; i++)
        w.atol[i] = p->atol_vec ? p->atol_vec[i] : p->atol;
    for (size_t k = 0; p->directions && k < w.m; k++)
        w.dir[k] = p->directions[k];
    *o = w;
    return CF_OK;
}

void cfi_ode_free(cfi_ode *o)
{
    if (!o)
        return;
    free(o->mem);
    free(o->ints);
    free(o->fired);
    cfi_arrow_free(&o->arrow);
    memset(o, 0, sizeof *o);
}

void cfi_ode_restart(cfi_ode *o)
{
    if (o)
        o->have_state = 0;
}

/* ---- one Runge-Kutta step ----------------------------------------------- */

/* out = sum_j w_j k_j over j < count, skipping zero weights so that stages
 * a method does not use are never read; out is none of the k_j summed.
 * Stage by stage over all components, each component summed from 0 in the
 * order of j. */
static void stage_sums(const cfi_ode *o, double *out, const double *w, int count)
{
    for (size_t i = 0; i < o->n; i++)
        out[i] = 0.0;
    for (int j = 0; j < count; j++) {
        if (w[j] == 0.0)
            continue;
        const double *kj = o->k[j];
        for (size_t i = 0; i < o->n; i++)
            out[i] += w[j] * kj[i];
    }
}

/* out = y0 + h sum_j w_j k_j */
static void combine(const cfi_ode *o, double *out, double h, const double *w, int count)
{
    stage_sums(o, out, w, count);
    for (size_t i = 0; i < o->n; i++)
        out[i] = o->y0[i] + h * out[i];
}

/* f's contract allows only 0 or a negative status; anything else is turned
 * into CF_EINVAL so that cfi_ode_step still returns a cf_status. */
static int rhs_status(int st) { return st > 0 ? CF_EINVAL : st; }

static int call_rhs(cfi_ode *o, cfi_rhs f, void *ctx, double t, const double *y, double *dydt)
{
    o->n_rhs++;
    return rhs_status(f(t, y, dydt, ctx));
}

static int bounded(const cfi_ode *o) { return o->horizon && o->tab->adaptive; }

/* f(t, y) where a step may start (an attempt's end, a restart); with
 * rhs_end, g and the horizon there too, into g_end and h_end. */
static int call_at_end(cfi_ode *o, cfi_rhs f, void *ctx, double t, const double *y,
                       double *dydt)
{
    if (!o->rhs_end)
        return call_rhs(o, f, ctx, t, y, dydt);
    o->n_rhs++;
    return rhs_status(o->rhs_end(t, y, dydt, o->m ? o->g_end : NULL,
                                 bounded(o) ? &o->h_end : NULL, ctx));
}

static int call_end(cfi_ode *o, cfi_rhs f, void *ctx, double t1)
{
    return call_at_end(o, f, ctx, t1, o->y1, o->k[KEND]);
}

/* The scaled error of ode.h, the error h sum_j e_j k_j, or NaN when y1 or
 * f(t1, y1) is not finite (any non-finite stage with a nonzero b or e
 * weight reaches one of them). */
static double error_norm(cfi_ode *o, const double *e, double h)
{
    const tableau *tb = o->tab;
    double sum = 0.0, *diff = o->ytmp; /* the last stage's state is spent */
    for (size_t i = 0; i < o->n; i++)
        if (!isfinite(o->y1[i]) || !isfinite(o->k[KEND][i]))
            return NAN;
    if (!tb->adaptive)
        return 0.0;
    stage_sums(o, diff, e, KEND + 1);
    for (size_t i = 0; i < o->n; i++) {
        double sk = o->atol[i] + o->rtol * fmax(fabs(o->y0[i]), fabs(o->y1[i]));
        double q = h * diff[i] / sk;
        sum += q * q;
    }
    return sqrt(sum / (double)o->n);
}

/* ---- one ROS34PW2 step -------------------------------------------------- */

/* J at (t0, y0), once per state: the attempts of a step share it. */
static int ensure_jacobian(cfi_ode *o, void *ctx, double t0)
{
    if (o->jac_ok)
        return CF_OK;
    cfi_jacobian *J = &o->arrow.jac;
    J->evals = 0;
    memset(J->dfdt, 0, o->n * sizeof *J->dfdt);
    o->n_jac++;
    int st = o->jac(t0, o->y0, o->k[0], J, ctx);
    o->n_rhs += J->evals;
    if (st)
        return st > 0 ? CF_EINVAL : st;
    o->jac_ok = 1;
    o->jac_age = 0;
    o->lu_h = 0.0;
    return CF_OK;
}

/* The right-hand side of stage i's solve, into u = k[1 + i]. */
static void stage_rhs(cfi_ode *o, int i, double h, const double *fi)
{
    const cfi_ode_ros *r = &o->ros;
    double *u = o->k[1 + i], ft = h * r->gsum[i];
    const double *dfdt = o->arrow.jac.dfdt;
    stage_sums(o, u, r->c[i], 1 + i); /* u_1..u_i, before u_(i+1) is written */
    for (size_t c = 0; c < o->n; c++)
        u[c] = fi[c] + u[c] / h + ft * dfdt[c];
}

/* The four stages and the end evaluation; a singular sigma I - J reports
 * a non-finite error, which halves h. */
static int ros_attempt(cfi_ode *o, cfi_rhs f, void *ctx, double t0, double h, double t1,
                       double *err)
{
    const cfi_ode_ros *r = &o->ros;
    int st = ensure_jacobian(o, ctx, t0);
    if (st)
        return st;
    if (o->lu_h != h) {
        o->lu_h = 0.0;
        if (cfi_arrow_factor(&o->arrow, 1.0 / (r->gamma * h)) != CF_OK) {
            *err = NAN;
            return CF_OK;
        }
        o->lu_h = h;
    }
    for (int i = 0; i < 4; i++) {
        const double *fi = o->k[0];
        if (i > 0) {
            combine(o, o->ytmp, 1.0, r->a[i], 1 + i);
            st = call_rhs(o, f, ctx, t0 + r->alpha[i] * h, o->ytmp, o->k[5]);
            if (st)
                return st;
            fi = o->k[5];
        }
        stage_rhs(o, i, h, fi);
        cfi_arrow_solve(&o->arrow, o->k[1 + i]);
    }
    combine(o, o->y1, 1.0, r->m, 5);
    st = call_end(o, f, ctx, t1);
    if (st)
        return st;
    *err = error_norm(o, r->e, 1.0);
    return CF_OK;
}

/* Stages from (t0, y0) with step h ending at t1 (t1 is passed so that a step
 * landing on t_end evaluates f there exactly); k[0] must hold f(t0, y0). */
static int attempt(cfi_ode *o, cfi_rhs f, void *ctx, double t0, double h, double t1,
                   double *err)
{
    const tableau *tb = o->tab;
    if (tb->implicit)
        return ros_attempt(o, f, ctx, t0, h, t1, err);
    for (int j = 1; j < tb->s; j++) {
        combine(o, o->ytmp, h, tb->a[j], j);
        int st = call_rhs(o, f, ctx, t0 + tb->c[j] * h, o->ytmp, o->k[j]);
        if (st)
            return st;
    }
    combine(o, o->y1, h, tb->b, tb->s);
    int st = call_end(o, f, ctx, t1);
    if (st)
        return st;
    *err = error_norm(o, tb->e, h);
    return CF_OK;
}

/* ---- dense output ------------------------------------------------------- */

/* Hairer's form y0 + theta (r1 + (1-theta) (r2 + theta (r3 + (1-theta) r4))):
 * r0..r3 alone are the cubic Hermite interpolant of y and h f at both ends,
 * r4 the quartic correction of DOPRI5 (zero for RK4). */
static void build_dense(cfi_ode *o, double t0, double h)
{
    double *const *r = o->r_new;
    if (o->tab->adaptive)
        stage_sums(o, r[4], o->tab->d, KEND + 1);
    for (size_t i = 0; i < o->n; i++) {
        double ydiff = o->y1[i] - o->y0[i];
        double bspl = h * o->k[0][i] - ydiff;
        r[0][i] = o->y0[i];
        r[1][i] = ydiff;
        r[2][i] = bspl;
        r[3][i] = ydiff - h * o->k[KEND][i] - bspl;
        if (o->tab->adaptive)
            r[4][i] *= h;
    }
    o->new_t0 = t0;
    o->new_h = h;
}

static void eval_dense(double *const *r, size_t n, double theta, double *out)
{
    double s1 = 1.0 - theta;
    for (size_t i = 0; i < n; i++)
        out[i] = r[0][i] + theta * (r[1][i] + s1 * (r[2][i] + theta * (r[3][i] + s1 * r[4][i])));
}

int cfi_ode_dense(const cfi_ode *o, double t, double *y_out)
{
    if (!o || !y_out || isnan(t))
        return CF_EINVAL;
    if (!o->dense_ok || !(t >= o->dense_t0 && t <= o->dense_t1))
        return CF_EDOM;
    if (t == o->dense_t1)
        memcpy(y_out, o->y_last, o->n * sizeof *y_out);
    else
        eval_dense(o->r, o->n, (t - o->dense_t0) / o->dense_h, y_out);
    return CF_OK;
}

/* ---- the start of a step: caches tied to (t0, y0) ----------------------- */

static int sign_of(double g) { return (g > 0) - (g < 0); }

/* The side of each event after g: its sign, or the old side where g is 0 or
 * NaN (a touch of zero is not a crossing). */
static void update_sides(cfi_ode *o, const double *g)
{
    for (size_t k = 0; k < o->m; k++)
        if (sign_of(g[k]))
            o->side[k] = sign_of(g[k]);
}

static double event_tol(const cfi_ode *o, double t)
{
    return o->t_tol > 0 ? o->t_tol : 1e-12 * fmax(1.0, fabs(t));
}

/* The sides at a (re)start, g at (t0, y0) given or NULL. A g_k exactly 0
 * takes its sign just after t0, from the Euler probe y0 + delta f(t0, y0)
 * (as CVODE does): a state the caller put on an event surface (an impact)
 * is then on the side it moves to, and a step that leaves and comes back
 * cannot hide the return. */
static void start_sides(cfi_ode *o, void *ctx, double t0, const double *g)
{
    if (g)
        memcpy(o->g0, g, o->m * sizeof *o->g0);
    else
        o->events(t0, o->y0, o->g0, ctx);
    memset(o->side, 0, o->m * sizeof *o->side);
    update_sides(o, o->g0);
    size_t zeros = 0;
    for (size_t k = 0; k < o->m; k++)
        zeros += o->side[k] == 0;
    if (zeros == 0)
        return;
    double delta = event_tol(o, t0);
    for (size_t i = 0; i < o->n; i++)
        o->ytmp[i] = o->y0[i] + delta * o->k[0][i];
    o->events(t0 + delta, o->ytmp, o->ga, ctx);
    for (size_t k = 0; k < o->m; k++)
        if (o->side[k] == 0)
            o->side[k] = sign_of(o->ga[k]);
}

/* RMS norm of v scaled like the error test at y0 (Hairer's initial step). */
static double scaled_norm(const cfi_ode *o, const double *v)
{
    double sum = 0.0;
    for (size_t i = 0; i < o->n; i++) {
        double q = v[i] / (o->atol[i] + o->rtol * fabs(o->y0[i]));
        sum += q * q;
    }
    return sqrt(sum / (double)o->n);
}

/* Hairer, Norsett, Wanner, "Solving ODEs I", II.4 (p. 169), with the order
 * q of the error estimate (5 or 3):
 * h0 from ||y0|| / ||f0||, then an explicit Euler probe estimates ||y''||. */
static int initial_step(cfi_ode *o, cfi_rhs f, void *ctx, double t0, double span)
{
    double d0 = scaled_norm(o, o->y0), d1 = scaled_norm(o, o->k[0]);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = fmin(h0, span);
    for (size_t i = 0; i < o->n; i++)
        o->ytmp[i] = o->y0[i] + h0 * o->k[0][i];
    int st = call_rhs(o, f, ctx, t0 + h0, o->ytmp, o->k[1]);
    if (st)
        return st;
    for (size_t i = 0; i < o->n; i++)
        o->ytmp[i] = o->k[1][i] - o->k[0][i];
    double d2 = scaled_norm(o, o->ytmp) / h0;
    double dmax = fmax(d1, d2); /* fmax drops a NaN d2 */
    double h1 = dmax <= 1e-15 ? fmax(1e-6, h0 * 1e-3) : pow(0.01 / dmax, o->tab->err_root);
    double h = fmin(100.0 * h0, h1);
    o->h_next = isfinite(h) && h > 0 ? h : h0;
    return CF_OK;
}

/* Bring the caches to (t0, y): recompute them when the caller changed the
 * state since the last step or asked for a restart. */
static int begin_step(cfi_ode *o, cfi_rhs f, void *ctx, double t0, const double *y,
                      double t_end)
{
    size_t bytes = o->n * sizeof *y;
    if (!o->have_state || t0 != o->t_last || memcmp(y, o->y_last, bytes) != 0) {
        memcpy(o->y_last, y, bytes);
        o->t_last = t0;
        o->have_state = 1;
        o->fsal_ok = 0;
        o->events_ok = 0;
        o->horizon_ok = 0;
        o->jac_ok = 0;
    }
    memcpy(o->y0, y, bytes);
    const double *g = NULL; /* rhs_end's g at (t0, y0) */
    if (!o->fsal_ok) {
        int st = call_at_end(o, f, ctx, t0, o->y0, o->k[0]);
        if (st)
            return st;
        if (!cfi_all_finite(o->k[0], o->n))
            return CF_ENONFINITE; /* no step size can repair f(t0, y0) */
        o->fsal_ok = 1;
        if (o->rhs_end) {
            g = o->g_end;
            o->horizon_ok = bounded(o);
            o->horizon_next = o->h_end;
        }
    }
    if (o->m && !o->events_ok) {
        start_sides(o, ctx, t0, g);
        o->events_ok = 1;
    }
    if (o->h_next == 0.0) {
        double span = o->h_max > 0 ? fmin(o->h_max, t_end - t0) : t_end - t0;
        return initial_step(o, f, ctx, t0, span);
    }
    return CF_OK;
}

/* ---- step-size control -------------------------------------------------- */

/* A rejection must not ask for less than this: h_min, or a step that no
 * longer moves t by more than a few ulps. */
static double step_floor(const cfi_ode *o, double t0)
{
    return fmax(o->h_min, fmax(16.0 * DBL_EPSILON * fabs(t0), DBL_MIN));
}

/* ROS34PW2 keeps its step (and so its factorisation) when the controller
 * would grow it by no more than this, as Hairer & Wanner's RADAU5 does
 * (its quot2 = 1.2): a factorisation can cost as much as an evaluation of
 * f, a 20 % longer step saves less. */
#define HOLD_GROWTH 1.2

static double grow_factor(const cfi_ode *o, double err, int after_reject)
{
    double fac = err > 0 ? SAFETY * pow(err, -o->tab->err_root) : o->facmax;
    fac = fmin(after_reject ? 1.0 : o->facmax, fmax(o->facmin, fac));
    return o->tab->implicit && fac >= 1.0 && fac <= HOLD_GROWTH ? 1.0 : fac;
}

typedef struct trial {
    double h, t1;    /* the accepted step */
    double h_next;   /* the proposal for the step after it */
    double horizon;  /* with rhs_end, the horizon at its end */
} trial;

/* The caller's bound on a step from (t0, y0): the one rhs_end gave at the
 * end of the last step when that is where this one starts. */
static double horizon_at(cfi_ode *o, void *ctx, double t0)
{
    return o->horizon_ok ? o->horizon_next : o->horizon(t0, o->y0, ctx);
}

/* Attempts steps from (t0, y0) until one passes the error test. */
static int accepted_step(cfi_ode *o, cfi_rhs f, void *ctx, double t0, double t_end, trial *out)
{
    double h = fmax(o->h_next, o->h_min);
    if (o->h_max > 0)
        h = fmin(h, o->h_max);
    if (bounded(o))
        h = fmax(fmin(h, horizon_at(o, ctx, t0)), o->h_min);
    double wanted = h;
    int landing = t_end - t0 <= STRETCH * h, rejected = 0;
    if (landing)
        h = t_end - t0;
    for (;;) {
        double t1 = landing ? t_end : t0 + h, err;
        int st = attempt(o, f, ctx, t0, h, t1, &err);
        if (st)
            return st;
        if (err <= 1.0) {
            out->h = h;
            out->t1 = t1;
            out->horizon = o->h_end;
            /* a step shortened to land on t_end says nothing against `wanted` */
            out->h_next = !o->tab->adaptive ? o->h_next
                                            : fmax(h * grow_factor(o, err, rejected),
                                                   landing ? wanted : 0.0);
            return CF_OK;
        }
        if (!o->tab->adaptive)
            return CF_ENONFINITE;
        o->n_rejected++;
        if (o->jac_age > 0)
            o->jac_ok = 0; /* an old J may be what failed: the retry has a new one */
        h *= isfinite(err) ? fmax(o->facmin, SAFETY * pow(err, -o->tab->err_root)) : 0.5;
        if (h < step_floor(o, t0))
            return CF_ESTEPSIZE;
        landing = 0; /* h shrank by at least SAFETY: t0 + h < t_end */
        rejected = 1;
    }
}

/* ---- events ------------------------------------------------------------- */

/* Event k has crossed, in a wanted direction, when g_k has the sign opposite
 * to its side at t0. */
static int crossed(const cfi_ode *o, size_t k, double g)
{
    int s = o->side[k];
    return s != 0 && sign_of(g) == -s && (o->dir[k] == 0 || o->dir[k] == -s);
}

static int any_crossed(const cfi_ode *o, const double *g)
{
    for (size_t k = 0; k < o->m; k++)
        if (crossed(o, k, g[k]))
            return 1;
    return 0;
}

/* The earliest of the Illinois-weighted secant roots of the crossed events. */
static double secant(const cfi_ode *o, const double *ga, const double *gb, double wa,
                     double wb, double a, double b)
{
    double frac = 0.0;
    for (size_t k = 0; k < o->m; k++) {
        if (!crossed(o, k, gb[k]))
            continue;
        double fb = wb * gb[k], fa = wa * ga[k];
        double q = fb / (fb - fa); /* in (0, 1]: the signs differ or fa = 0 */
        if (q > frac)
            frac = q;
    }
    return b - frac * (b - a);
}

static void swap_ptr(double **p, double **q)
{
    double *s = *p;
    *p = *q;
    *q = s;
}

#define HALVING_WINDOW 3 /* Illinois iterations allowed to not halve the bracket */

/*
 * The earliest root of the crossed events in (a, b], b = t1, on the trial
 * dense output, by the Illinois method; a bisection follows whenever
 * HALVING_WINDOW iterations have not halved the bracket, which bounds the
 * work by that of bisection times HALVING_WINDOW + 1. (Illinois iterates
 * converge from one side, so a bisection after every non-halving iteration
 * would double the usual count: 11 instead of 6 evaluations on sin t = 1/2.)
 * Keeping trial points tol/2 inside the bracket ends the search once the
 * iterate is within tol/2 of the root. The bracket keeps "nothing crossed at
 * a, something crossed at b"; b is returned, so the events have fired at the
 * time reported, and o->g1 ends holding g there.
 */
static double locate(cfi_ode *o, void *ctx, double a, double b)
{
    double tol = event_tol(o, b);
    double *ga = o->ga, *gb = o->g1, *gc = o->gc;
    double wa = 1.0, wb = 1.0, window_width = b - a;
    int last = 0, tries = 0;
    memcpy(ga, o->g0, o->m * sizeof *ga);
    while (b - a > tol) {
        int bisect = tries == HALVING_WINDOW;
        double c = bisect ? 0.5 * (a + b) : secant(o, ga, gb, wa, wb, a, b);
        c = fmin(fmax(c, a + 0.5 * tol), b - 0.5 * tol);
        if (!(c > a && c < b))
            break; /* a and b are neighbouring doubles */
        eval_dense(o->r_new, o->n, (c - o->new_t0) / o->new_h, o->ytmp);
        o->events(c, o->ytmp, gc, ctx);
        if (any_crossed(o, gc)) {
            swap_ptr(&gb, &gc);
            b = c;
            wb = 1.0;
            wa *= last > 0 ? 0.5 : 1.0; /* a kept twice: Illinois halving */
            last = 1;
        } else {
            swap_ptr(&ga, &gc);
            a = c;
            wa = 1.0;
            wb *= last < 0 ? 0.5 : 1.0;
            last = -1;
        }
        if (bisect || b - a <= 0.5 * window_width) {
            window_width = b - a;
            tries = 0;
        } else {
            tries++;
        }
    }
    if (gb != o->g1)
        memcpy(o->g1, gb, o->m * sizeof *gb);
    return b;
}

/*
 * End the step at t_star, with the state the trial step's dense output
 * gives there: the one the root was located on, so that the events have
 * fired in it, and within the tolerance the trial step was accepted at (its
 * right-hand side switches at the event through the context, so the trial
 * step is smooth up to its end). SUNDIALS CVODE returns the interpolated
 * state at a root, as DifferentialEquations.jl's callbacks do; integrating
 * the step again up to t_star, as 1.2 first did, costs a step's evaluations
 * and gives a state that may lie short of the root by its error.
 */
static void cut(cfi_ode *o, double t_star)
{
    eval_dense(o->r_new, o->n, (t_star - o->new_t0) / o->new_h, o->y1);
}

/* After the trial step to *t1: find the events, cut the step at the first,
 * and return how many fired (listed in o->fired). */
static void handle_events(cfi_ode *o, void *ctx, double t0, double *t1, size_t *n_fired)
{
    *n_fired = 0;
    if (o->rhs_end)
        memcpy(o->g1, o->g_end, o->m * sizeof *o->g1);
    else
        o->events(*t1, o->y1, o->g1, ctx);
    if (!any_crossed(o, o->g1))
        return;
    double t_star = locate(o, ctx, t0, *t1);
    if (t_star < *t1) {
        cut(o, t_star);
        *t1 = t_star;
    }
    for (size_t k = 0; k < o->m; k++)
        if (crossed(o, k, o->g1[k]))
            o->fired[(*n_fired)++] = (cfi_root){k, -o->side[k]};
}

/* ---- the step ----------------------------------------------------------- */

static void swap_dense(cfi_ode *o)
{
    for (int j = 0; j < 5; j++)
        swap_ptr(&o->r[j], &o->r_new[j]);
    o->dense_t0 = o->new_t0;
    o->dense_h = o->new_h;
    o->dense_ok = 1;
}

/* The only place that writes the caller's t and y. */
static void commit(cfi_ode *o, double *t, double *y, const trial *tr, size_t n_fired)
{
    memcpy(y, o->y1, o->n * sizeof *y);
    memcpy(o->y_last, o->y1, o->n * sizeof *y);
    *t = o->t_last = o->dense_t1 = tr->t1;
    swap_dense(o);
    if (o->m) {
        memcpy(o->g0, o->g1, o->m * sizeof *o->g0);
        update_sides(o, o->g0);
    }
    if (n_fired)
        o->fsal_ok = 0; /* f may change at the event (the caller's mode switch) */
    else
        swap_ptr(&o->k[0], &o->k[KEND]);
    o->horizon_ok = o->rhs_end && bounded(o) && !n_fired;
    o->horizon_next = tr->horizon;
    o->h_next = tr->h_next;
    if (++o->jac_age >= JAC_MAX_AGE || n_fired)
        o->jac_ok = 0; /* J has aged, or f may change at the event */
    o->n_fired = n_fired;
    o->n_accepted++;
}

static int check_step_args(const cfi_ode *o, cfi_rhs f, const double *t, const double *y,
                           double t_end)
{
    if (!o || !o->mem || !f || !t || !y)
        return CF_EINVAL;
    if (!isfinite(*t) || !isfinite(t_end) || !cfi_all_finite(y, o->n))
        return CF_EINVAL;
    return t_end > *t ? CF_OK : CF_EDOM;
}

int cfi_ode_step(cfi_ode *o, cfi_rhs f, void *ctx, double *t, double *y, double t_end)
{
    int st = check_step_args(o, f, t, y, t_end);
    if (st)
        return st;
    o->n_fired = 0;
    double t0 = *t;
    st = begin_step(o, f, ctx, t0, y, t_end);
    if (st)
        return st;
    trial tr;
    st = accepted_step(o, f, ctx, t0, t_end, &tr);
    if (st)
        return st;
    build_dense(o, t0, tr.h);
    size_t n_fired = 0;
    if (o->m)
        handle_events(o, ctx, t0, &tr.t1, &n_fired);
    commit(o, t, y, &tr, n_fired);
    return CF_OK;
}
