/*
 * test_ode.c - the ODE layer (lib/sim/ode.h) against analytic solutions and
 * properties: convergence orders, tolerance proportionality, dense output,
 * event location, exact restore after failures, landing on t_end,
 * determinism and argument checks, the combined end hook (rhs_end) against
 * the separate ones; for the linearly implicit ROS34PW2 its
 * order with exact and with wrong Jacobians (a W-method) and its
 * L-stability on a stiff problem.
 */
#include <float.h>
#include <string.h>

#include "testutil.h"
#include "sim/ode.h"

#define PI 3.14159265358979323846
#define PERIODS4 (8.0 * PI) /* four periods of the unit oscillator */

/* ---- systems ------------------------------------------------------------ */

/* y'' = -y as (y, y'); exact (cos t, -sin t) from (1, 0). */
static int oscillator(double t, const double *y, double *dydt, void *ctx)
{
    (void)t;
    (void)ctx;
    dydt[0] = y[1];
    dydt[1] = -y[0];
    return 0;
}

/* The oscillator with a call counter that can fail or poison a call. */
typedef struct counted {
    unsigned long calls;
    unsigned long stop_at; /* return CF_ESTOPPED on this call (1-based), 0 = never */
    double nan_after;      /* return NaN derivatives for t > nan_after */
} counted;

static int counted_oscillator(double t, const double *y, double *dydt, void *ctx)
{
    counted *c = ctx;
    c->calls++;
    if (c->calls == c->stop_at)
        return CF_ESTOPPED;
    oscillator(t, y, dydt, NULL);
    if (t > c->nan_after)
        dydt[0] = dydt[1] = NAN;
    return 0;
}

static counted no_failure(void) { return (counted){0, 0, INFINITY}; }

/* y' = a, with a in the context. */
static int constant_rate(double t, const double *y, double *dydt, void *ctx)
{
    (void)t;
    (void)y;
    dydt[0] = ctx ? *(const double *)ctx : 1.0;
    return 0;
}

static void y_minus_03(double t, const double *y, double *g, void *ctx)
{
    (void)t;
    (void)ctx;
    g[0] = y[0] - 0.3;
}

static void height(double t, const double *y, double *g, void *ctx)
{
    (void)t;
    (void)ctx;
    g[0] = y[0];
}

#define GRAVITY 9.81

/* A falling ball (height, velocity). */
static int ball(double t, const double *y, double *dydt, void *ctx)
{
    (void)t;
    (void)ctx;
    dydt[0] = y[1];
    dydt[1] = -GRAVITY;
    return 0;
}

/* y' = cos t: y = sin t from 0. */
static int cosine(double t, const double *y, double *dydt, void *ctx)
{
    (void)y;
    (void)ctx;
    dydt[0] = cos(t);
    return 0;
}

/* y - 1/2, counting its calls in the context. */
static void y_minus_half(double t, const double *y, double *g, void *ctx)
{
    (void)t;
    ++*(unsigned long *)ctx;
    g[0] = y[0] - 0.5;
}

/*
 * y'' = -y - C sign(y): a spring plus a force of constant size C towards
 * y = 0 that switches sign there. With mode != 0 the sign comes from the
 * context (switched by the caller at the located event), else from y itself.
 * From (1, 0) the energy y'^2/2 + y^2/2 + C|y| is conserved and the motion
 * is symmetric: y = -C + (1 + C) cos t reaches 0 at t_q = acos(C / (1 + C)),
 * so the period is 4 t_q and (1, 0) recurs at every multiple of it.
 */
#define SWITCH_FORCE 0.5
typedef struct switched {
    int use_mode;
    int mode;
} switched;

static int switched_force(double t, const double *y, double *dydt, void *ctx)
{
    (void)t;
    const switched *s = ctx;
    int sign = s->use_mode ? s->mode : (y[0] > 0) - (y[0] < 0);
    dydt[0] = y[1];
    dydt[1] = -y[0] - SWITCH_FORCE * sign;
    return 0;
}

/* The oscillator's Jacobian [[0, 1], [-1, 0]] times the factor in the
 * context (1: exact; anything else: the wrong J a W-method tolerates). */
static int oscillator_jacobian(double t, const double *y, const double *f, cfi_jacobian *J,
                               void *ctx)
{
    (void)t;
    (void)y;
    (void)f;
    double scale = ctx ? *(const double *)ctx : 1.0;
    J->border[1] = scale;
    J->border[2] = -scale;
    return 0;
}

/* J = 0: exact for a constant rate, an explicit W-method otherwise. */
static int zero_jacobian(double t, const double *y, const double *f, cfi_jacobian *J,
                         void *ctx)
{
    (void)t;
    (void)y;
    (void)f;
    (void)J;
    (void)ctx;
    return 0;
}

/* y' = -STIFF (y - cos t), the Prothero-Robinson test: the solution is
 * drawn to within 1/STIFF of cos t in 1/STIFF s, then follows it. */
#define STIFF 1e6
static int prothero_robinson(double t, const double *y, double *dydt, void *ctx)
{
    (void)ctx;
    dydt[0] = -STIFF * (y[0] - cos(t));
    return 0;
}

static int prothero_robinson_jacobian(double t, const double *y, const double *f,
                                      cfi_jacobian *J, void *ctx)
{
    (void)y;
    (void)f;
    (void)ctx;
    J->border[0] = -STIFF;
    J->dfdt[0] = -STIFF * sin(t);
    return 0;
}

/* Its exact solution from y(0) = 1: the particular one, (L^2 cos t + L sin
 * t) / (L^2 + 1), plus what is left of the start, 1/(L^2 + 1) e^(-L t). */
static double prothero_robinson_exact(double t)
{
    double l2 = STIFF * STIFF;
    return (l2 * cos(t) + STIFF * sin(t) + exp(-STIFF * t)) / (l2 + 1.0);
}

/* ---- helpers ------------------------------------------------------------ */

static void init_ok(cfi_ode *o, size_t n, int method, const cfi_ode_opts *opts)
{
    assert_int_equal(cfi_ode_init(o, n, method, opts), CF_OK);
}

/* Step to t_end, checking that no step passes it. */
static int integrate(cfi_ode *o, cfi_rhs f, void *ctx, double *t, double *y, double t_end)
{
    while (*t < t_end) {
        int st = cfi_ode_step(o, f, ctx, t, y, t_end);
        if (st)
            return st;
        assert_true(*t <= t_end);
    }
    return CF_OK;
}

/* Max-norm error of the oscillator at t against (cos t, -sin t). */
static double oscillator_error(double t, const double *y)
{
    return fmax(fabs(y[0] - cos(t)), fabs(y[1] + sin(t)));
}

/* Error at t_end of the oscillator started at (1, 0) from t = 0. */
static double oscillator_run(int method, const cfi_ode_opts *opts, double t_end, cfi_ode *stats)
{
    cfi_ode o;
    init_ok(&o, 2, method, opts);
    double t = 0.0, y[2] = {1.0, 0.0};
    assert_int_equal(integrate(&o, oscillator, NULL, &t, y, t_end), CF_OK);
    assert_true(t == t_end);
    if (stats)
        *stats = o;
    cfi_ode_free(&o);
    return oscillator_error(t, y);
}

/* DOPRI5 forced to the fixed step h: h_max = h, and a tolerance so loose
 * (rtol = atol = 1) that no step of the oscillator is rejected. */
static cfi_ode_opts fixed_dopri5(double h)
{
    cfi_ode_opts p = cfi_ode_default_opts();
    p.h = h;
    p.h_max = h;
    p.rtol = 1.0;
    p.atol = 1.0;
    return p;
}

/* ROS34PW2 at the fixed step h, as fixed_dopri5, with the oscillator's
 * exact Jacobian. */
static cfi_ode_opts fixed_ros(double h)
{
    cfi_ode_opts p = fixed_dopri5(h);
    p.jacobian = oscillator_jacobian;
    return p;
}

static cfi_ode_opts rk4_opts(double h)
{
    cfi_ode_opts p = cfi_ode_default_opts();
    p.h = h;
    return p;
}

/* ---- convergence ---------------------------------------------------------- */

static void test_rk4_order(void **state)
{
    (void)state;
    double err[2];
    for (int i = 0; i < 2; i++) {
        int steps = 200 << i;
        cfi_ode_opts p = rk4_opts(PERIODS4 / steps);
        cfi_ode s;
        err[i] = oscillator_run(CFI_ODE_RK4, &p, PERIODS4, &s);
        assert_int_equal(s.n_accepted, steps);
        /* f(t1, y1) is reused as the next first stage: 4 calls a step, +1 to start */
        assert_int_equal(s.n_rhs, 4 * steps + 1);
    }
    /* order 4: halving h divides the global error by 2^4 = 16; 25 % (the
     * brief's margin) covers the O(h^5) terms at h = 8 pi / 200 */
    assert_rel(err[0] / err[1], 16.0, 0.25);
}

static void test_dopri5_order_at_fixed_step(void **state)
{
    (void)state;
    double err[2];
    for (int i = 0; i < 2; i++) {
        cfi_ode_opts p = fixed_dopri5(PERIODS4 / (200 << i));
        cfi_ode s;
        err[i] = oscillator_run(CFI_ODE_DOPRI5, &p, PERIODS4, &s);
        assert_int_equal(s.n_rejected, 0);
    }
    /* the propagated solution has order 5: ratio 2^5 = 32, within 25 % */
    assert_rel(err[0] / err[1], 32.0, 0.25);
}

static void test_dopri5_tolerance_proportionality(void **state)
{
    (void)state;
    double prev = INFINITY;
    unsigned long work[2] = {0, 0};
    for (int i = 0; i < 4; i++) {
        double tol = pow(10.0, -4 - 2 * i);
        cfi_ode_opts p = cfi_ode_default_opts();
        p.rtol = p.atol = tol;
        cfi_ode s;
        double err = oscillator_run(CFI_ODE_DOPRI5, &p, PERIODS4, &s);
        /* Each step's estimated error is held near its scale atol + rtol|y| <=
         * 2 tol; with local extrapolation the propagated 5th-order solution's
         * local error is about h times that estimate, and on the neutrally
         * stable oscillator local errors add, so err <~ sum h * 2 tol =
         * 2 T tol, T = 8 pi: C = 50 */
        assert_true(err <= 2.0 * PERIODS4 * tol);
        assert_true(err < prev);
        prev = err;
        if (i == 0)
            work[0] = s.n_rhs;
        if (i == 3)
            work[1] = s.n_rhs;
    }
    /* err ~ h^5 per step at the controller's target gives h ~ tol^(1/5), so
     * work ~ tol^(-1/5): over tol 1e-4 -> 1e-10 the exponent is 0.2; 10 %
     * allows for the fixed start-up steps, a larger share at loose tol */
    double exponent = log((double)work[1] / (double)work[0]) / log(1e6);
    assert_rel(exponent, 0.2, 0.1);
}

/* The slope of log err against log h over the runs of PERIODS4 / (steps 2^i),
 * i < count, by least squares: the order of convergence. */
static double fitted_order(int method, cfi_ode_opts (*opts)(double), int steps, int count)
{
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    for (int i = 0; i < count; i++) {
        cfi_ode_opts p = opts(PERIODS4 / (steps << i));
        cfi_ode s;
        double x = log(PERIODS4 / (steps << i)), y = log(oscillator_run(method, &p, PERIODS4, &s));
        assert_int_equal(s.n_rejected, 0);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return (count * sxy - sx * sy) / (count * sxx - sx * sx);
}

static void test_ros34pw2_order(void **state)
{
    (void)state;
    /* order 3 over h = 8 pi / 400 .. 8 pi / 3200, printed to one decimal:
     * the fit must round to 3.0 */
    double order = fitted_order(CFI_ODE_ROS34PW2, fixed_ros, 400, 4);
    print_message("ROS34PW2, exact J: order %.1f (%.4f)\n", order, order);
    assert_abs(order, 3.0, 0.05);
}

/* The same with J twice the true one, and with J = 0 (an explicit method):
 * a W-method's order conditions hold for any J. */
static cfi_ode_opts fixed_ros_zero_j(double h)
{
    cfi_ode_opts p = fixed_dopri5(h);
    p.jacobian = zero_jacobian;
    return p;
}

static int doubled_jacobian(double t, const double *y, const double *f, cfi_jacobian *J,
                            void *ctx)
{
    (void)ctx;
    double two = 2.0;
    return oscillator_jacobian(t, y, f, J, &two);
}

static cfi_ode_opts fixed_ros_doubled_j(double h)
{
    cfi_ode_opts p = fixed_dopri5(h);
    p.jacobian = doubled_jacobian;
    return p;
}

static void test_ros34pw2_order_with_wrong_jacobian(void **state)
{
    (void)state;
    double order = fitted_order(CFI_ODE_ROS34PW2, fixed_ros_zero_j, 400, 4);
    print_message("ROS34PW2, J = 0: order %.1f (%.4f)\n", order, order);
    assert_abs(order, 3.0, 0.05);
    order = fitted_order(CFI_ODE_ROS34PW2, fixed_ros_doubled_j, 400, 4);
    print_message("ROS34PW2, J = 2 x exact: order %.1f (%.4f)\n", order, order);
    assert_abs(order, 3.0, 0.05);
}

/* y' = -1e6 (y - cos t) over [0, 1]: an explicit method is held to steps of
 * about 3e-6 s (DOPRI5's stability interval along the negative axis is
 * some 3.3 / 1e6); an L-stable one takes steps set by cos t alone. */
static void test_ros34pw2_l_stable(void **state)
{
    (void)state;
    cfi_ode_opts p = cfi_ode_default_opts();
    p.jacobian = prothero_robinson_jacobian;
    p.rtol = 1e-6;
    p.atol = 1e-9;
    cfi_ode o;
    init_ok(&o, 1, CFI_ODE_ROS34PW2, &p);
    double t = 0.0, y[1] = {1.0};
    assert_int_equal(integrate(&o, prothero_robinson, NULL, &t, y, 1.0), CF_OK);
    print_message("ROS34PW2 on y' = -1e6 (y - cos t): %lu steps, %lu rejected, error %.2e\n",
                  o.n_accepted, o.n_rejected, fabs(y[0] - prothero_robinson_exact(1.0)));
    /* the mean step is above 1e-3 s, 1000 times the time constant (DOPRI5
     * would need some 3e5 steps) */
    assert_true(o.n_accepted < 1000);
    /* the problem contracts errors at once, so the error stays of the size
     * of one step's, the tolerance: 10 x rtol covers the controller's
     * safety margin */
    assert_abs(y[0], prothero_robinson_exact(1.0), 1e-5);
    cfi_ode_free(&o);
    /* ten fixed steps of 0.1 s, h/tau = 1e5: R(-1e5) ~ 3e-6 damps the
     * start's transient, and what is left is the error on cos t that the
     * stiffness damps too, of the order h^2 / STIFF = 1e-8 or below (the
     * order-reduced error of a stiffly accurate method on this problem;
     * 4.8e-10 measured) */
    p = fixed_dopri5(0.1);
    p.jacobian = prothero_robinson_jacobian;
    init_ok(&o, 1, CFI_ODE_ROS34PW2, &p);
    t = 0.0;
    y[0] = 1.0;
    assert_int_equal(integrate(&o, prothero_robinson, NULL, &t, y, 1.0), CF_OK);
    assert_int_equal(o.n_accepted, 10);
    print_message("ten steps of 0.1 s: error %.2e\n", fabs(y[0] - prothero_robinson_exact(1.0)));
    assert_abs(y[0], prothero_robinson_exact(1.0), 1e-8);
    cfi_ode_free(&o);
}

/* Largest dense-output error inside one step of size h from t0 = 0.7 (where
 * no derivative of the solution vanishes), at theta = 0.1 .. 0.9. */
static double dense_error(int method, double h)
{
    cfi_ode_opts p = method == CFI_ODE_RK4      ? rk4_opts(h)
                     : method == CFI_ODE_DOPRI5 ? fixed_dopri5(h)
                                                : fixed_ros(h);
    cfi_ode o;
    init_ok(&o, 2, method, &p);
    double t0 = 0.7, t = t0, y[2] = {cos(t0), -sin(t0)}, yd[2];
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, 10.0), CF_OK);
    double err = 0.0;
    for (int j = 1; j < 10; j++) {
        double tj = t0 + 0.1 * j * h;
        assert_int_equal(cfi_ode_dense(&o, tj, yd), CF_OK);
        err = fmax(err, oscillator_error(tj, yd));
    }
    /* the ends of the interpolant are the step's own values */
    assert_int_equal(cfi_ode_dense(&o, t, yd), CF_OK);
    assert_memory_equal(yd, y, sizeof y);
    assert_int_equal(cfi_ode_dense(&o, t0, yd), CF_OK);
    assert_true(yd[0] == cos(t0) && yd[1] == -sin(t0));
    cfi_ode_free(&o);
    return err;
}

static void test_dense_output_order(void **state)
{
    (void)state;
    /* DOPRI5's continuous extension has order 4 (local error O(h^5), ratio
     * 32 per halving); RK4's cubic Hermite interpolant has local error
     * O(h^4) (ratio 16). 25 %, as for the global orders; the steps are small
     * enough for the leading term to dominate at that margin */
    for (int i = 0; i < 2; i++) {
        double h = 0.2 / (1 << i);
        assert_rel(dense_error(CFI_ODE_DOPRI5, h) / dense_error(CFI_ODE_DOPRI5, 0.5 * h), 32.0,
                   0.25);
        assert_rel(dense_error(CFI_ODE_RK4, 0.5 * h) / dense_error(CFI_ODE_RK4, 0.25 * h), 16.0,
                   0.25);
        /* ROS34PW2's Hermite interpolant: O(h^4) too, its step's own local
         * error O(h^4) included */
        assert_rel(dense_error(CFI_ODE_ROS34PW2, 0.5 * h) /
                       dense_error(CFI_ODE_ROS34PW2, 0.25 * h),
                   16.0, 0.25);
    }
}

static void test_dense_output_range(void **state)
{
    (void)state;
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, NULL);
    double t = 0.0, y[2] = {1.0, 0.0}, yd[2] = {7.0, 7.0};
    assert_int_equal(cfi_ode_dense(&o, 0.0, yd), CF_EDOM); /* no step yet */
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, 1.0), CF_OK);
    assert_int_equal(cfi_ode_dense(&o, t + 1e-3, yd), CF_EDOM);
    assert_int_equal(cfi_ode_dense(&o, -1e-3, yd), CF_EDOM);
    assert_int_equal(cfi_ode_dense(&o, NAN, yd), CF_EINVAL);
    assert_int_equal(cfi_ode_dense(NULL, 0.0, yd), CF_EINVAL);
    assert_int_equal(cfi_ode_dense(&o, 0.0, NULL), CF_EINVAL);
    assert_true(yd[0] == 7.0 && yd[1] == 7.0); /* untouched on error */
    cfi_ode_free(&o);
}

/* ---- events ------------------------------------------------------------- */

static cfi_ode_opts with_events(cfi_events g, const int *directions)
{
    cfi_ode_opts p = cfi_ode_default_opts();
    p.n_events = 1;
    p.events = g;
    p.directions = directions;
    return p;
}

static void check_event_on_a_line(int method)
{
    cfi_ode_opts p = with_events(y_minus_03, NULL);
    p.h = method == CFI_ODE_RK4 ? 0.07 : 0.0; /* RK4 steps past 0.3 at 0.35 */
    p.jacobian = zero_jacobian;               /* ROS34PW2's, exact for y' = 1 */
    cfi_ode o;
    init_ok(&o, 1, method, &p);
    double t = 0.0, y[1] = {0.0}, t_event = NAN;
    int fired = 0;
    while (t < 1.0) {
        assert_int_equal(cfi_ode_step(&o, constant_rate, NULL, &t, y, 1.0), CF_OK);
        if (o.n_fired) {
            assert_int_equal(o.fired[0].k, 0);
            assert_int_equal(o.fired[0].direction, 1);
            t_event = t;
            /* every method is exact for y' = 1: y = t up to a few roundings */
            assert_abs(y[0], t, 4 * DBL_EPSILON);
        }
        fired += (int)o.n_fired;
    }
    assert_int_equal(fired, 1);
    /* the root t = 0.3 is bracketed to the default t_tol = 1e-12 s */
    assert_abs(t_event, 0.3, 1e-12);
    cfi_ode_free(&o);
}

static void test_event_on_a_line(void **state)
{
    (void)state;
    check_event_on_a_line(CFI_ODE_DOPRI5);
    check_event_on_a_line(CFI_ODE_RK4);
    check_event_on_a_line(CFI_ODE_ROS34PW2);
}

static void test_event_zero_at_start_does_not_fire(void **state)
{
    (void)state;
    cfi_ode_opts p = with_events(y_minus_03, NULL);
    for (int i = 0; i < 2; i++) {
        double rate = i ? -1.0 : 1.0; /* leaving g = 0 upwards and downwards */
        cfi_ode o;
        init_ok(&o, 1, CFI_ODE_DOPRI5, &p);
        double t = 0.0, y[1] = {0.3};
        int fired = 0;
        while (t < 1.0) {
            assert_int_equal(cfi_ode_step(&o, constant_rate, &rate, &t, y, 1.0), CF_OK);
            fired += (int)o.n_fired;
        }
        assert_int_equal(fired, 0);
        cfi_ode_free(&o);
    }
}

/* The times at which y = sin t crosses 1/2 in the wanted direction. */
static void check_sine_crossings(int direction)
{
    cfi_ode_opts p = with_events(y_minus_half, &direction);
    p.rtol = 1e-10;
    p.atol = 1e-12;
    p.t_tol = 1e-12;
    cfi_ode o;
    init_ok(&o, 1, CFI_ODE_DOPRI5, &p);
    double t = 0.0, y[1] = {0.0}, t_end = 4.0 * PI;
    int count = 0;
    unsigned long g_calls = 0;
    while (t < t_end) {
        double t0 = t;
        unsigned long calls0 = g_calls;
        assert_int_equal(cfi_ode_step(&o, cosine, &g_calls, &t, y, t_end), CF_OK);
        if (o.n_fired) {
            /* bisection over a bracket at least as wide as the cut step needs
             * log2((t - t0) / t_tol) evaluations (34 here); the Illinois
             * iteration, superlinear, must need at most half as many (one
             * more call is g at the step's end) */
            double bisections = log2((t - t0) / p.t_tol);
            assert_true((double)(g_calls - calls0 - 1) <= 0.5 * bisections);
        }
        for (size_t i = 0; i < o.n_fired; i++) {
            assert_int_equal(o.fired[i].direction, direction);
            double first = direction > 0 ? PI / 6 : 5 * PI / 6;
            /* y's global error at rtol 1e-10 is <~ 50 rtol (the proportionality
             * test), and |y'| = cos(pi/6) = 0.87 turns it into a time error
             * below 1e-8 s */
            assert_abs(t, first + 2 * PI * count, 1e-8);
            count++;
        }
    }
    assert_int_equal(count, 2); /* two periods, one crossing of each sense per period */
    cfi_ode_free(&o);
}

static void test_event_direction_filter(void **state)
{
    (void)state;
    check_sine_crossings(1);
    check_sine_crossings(-1);
}

static void test_event_state_is_the_dense_value(void **state)
{
    (void)state;
    unsigned long g_calls = 0;
    cfi_ode_opts p = with_events(y_minus_half, NULL);
    cfi_ode o;
    init_ok(&o, 1, CFI_ODE_DOPRI5, &p);
    double t = 0.0, y[1] = {0.0}, dense[1];
    do
        assert_int_equal(cfi_ode_step(&o, cosine, &g_calls, &t, y, 10.0), CF_OK);
    while (!o.n_fired);
    /* y at the event is the step's dense output there, bitwise: the state
     * the root was located on, so the event has fired in it */
    assert_int_equal(cfi_ode_dense(&o, t, dense), CF_OK);
    assert_memory_equal(dense, y, sizeof y);
    assert_true(y[0] - 0.5 >= 0.0);
    /* and y = sin t to the tolerance (rtol 1e-6 of y and atol 1e-9, a few
     * times over for the global error of a few steps), with t* within
     * 1e-12 s of pi/6 less that error over |y'| = cos(pi/6) */
    assert_abs(y[0], sin(t), 1e-5);
    assert_abs(t, PI / 6, 1e-5 / cos(PI / 6));
    cfi_ode_free(&o);
}

static void test_bouncing_ball(void **state)
{
    (void)state;
    const double restitution = 0.8, t_tol = 1e-12, h0 = 1.0;
    int falling = -1;
    cfi_ode_opts p = with_events(height, &falling);
    p.t_tol = t_tol;
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, &p);
    double t = 0.0, y[2] = {h0, 0.0};
    /* analytic: first impact at sqrt(2 h0 / g) with speed v1 = g t1; each
     * bounce leaves at e times the impact speed and flies 2 v / g */
    double want = sqrt(2.0 * h0 / GRAVITY), speed = GRAVITY * want;
    /* A located time is late by at most t_tol; the ball then leaves the
     * ground (y = 0, set below) with e (v + g dt), so the next impact is late
     * by dt (1 + 2e): the bound after k bounces is t_tol sum_j (1 + 2e)^j */
    double bound = t_tol, amplify = 1.0;
    int bounces = 0;
    while (bounces < 6) {
        assert_int_equal(cfi_ode_step(&o, ball, NULL, &t, y, 10.0), CF_OK);
        assert_true(o.n_fired <= 1);
        if (!o.n_fired)
            continue;
        assert_int_equal(o.fired[0].direction, -1);
        assert_abs(t, want, bound);
        /* the impact: back on the ground, velocity reversed and reduced */
        y[0] = 0.0;
        y[1] = -restitution * y[1];
        speed *= restitution;
        want += 2.0 * speed / GRAVITY;
        amplify *= 1.0 + 2.0 * restitution;
        bound += t_tol * amplify;
        bounces++;
    }
    cfi_ode_free(&o);
}

/* Error at three periods, and the rejected steps, of the switched force. */
static double switched_run(int with_event, double tol, unsigned long *rejected)
{
    cfi_ode_opts p = with_events(height, NULL);
    p.rtol = p.atol = tol;
    if (!with_event) {
        p.n_events = 0;
        p.events = NULL;
    }
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, &p);
    switched s = {with_event, 1};
    double t = 0.0, y[2] = {1.0, 0.0};
    double t_end = 3.0 * 4.0 * acos(SWITCH_FORCE / (1.0 + SWITCH_FORCE));
    int crossings = 0;
    while (t < t_end) {
        assert_int_equal(cfi_ode_step(&o, switched_force, &s, &t, y, t_end), CF_OK);
        for (size_t i = 0; i < o.n_fired; i++)
            s.mode = o.fired[i].direction; /* the new sign of y */
        crossings += (int)o.n_fired;
    }
    if (with_event)
        assert_int_equal(crossings, 6); /* two zeros of y per period */
    *rejected = o.n_rejected;
    cfi_ode_free(&o);
    return fmax(fabs(y[0] - 1.0), fabs(y[1]));
}

static void test_discontinuous_rhs(void **state)
{
    (void)state;
    double prev = INFINITY;
    for (int i = 0; i < 3; i++) {
        double tol = pow(10.0, -4 - 3 * i);
        unsigned long rej_event, rej_plain;
        double err = switched_run(1, tol, &rej_event);
        switched_run(0, tol, &rej_plain);
        /* a step across the switch fails the error test; with the event no
         * step contains it */
        assert_true(rej_event < rej_plain);
        /* between events the motion is smooth, so the error follows the
         * tolerance: 1000x tighter gives at least 100x smaller (the
         * proportionality above, with a factor 10 of margin) */
        assert_true(err <= prev / 100.0);
        prev = err;
    }
}

/* ---- failures restore the state bitwise --------------------------------- */

typedef struct snapshot {
    double t;
    double y[2];
} snapshot;

static void assert_same(const snapshot *a, double t, const double *y)
{
    assert_memory_equal(&a->t, &t, sizeof t);
    assert_memory_equal(a->y, y, sizeof a->y);
}

/* The oscillator to t_end = 2 with DOPRI5 at the defaults, uninterrupted. */
static void reference_run(snapshot *end)
{
    counted c = no_failure();
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, NULL);
    end->t = 0.0;
    end->y[0] = 1.0;
    end->y[1] = 0.0;
    assert_int_equal(integrate(&o, counted_oscillator, &c, &end->t, end->y, 2.0), CF_OK);
    cfi_ode_free(&o);
}

static void test_stop_restores_bitwise(void **state)
{
    (void)state;
    snapshot ref;
    reference_run(&ref);
    for (unsigned long j = 1; j <= 6; j++) { /* each stage of the fourth step */
        counted c = no_failure();
        cfi_ode o;
        init_ok(&o, 2, CFI_ODE_DOPRI5, NULL);
        double t = 0.0, y[2] = {1.0, 0.0};
        for (int s = 0; s < 3; s++)
            assert_int_equal(cfi_ode_step(&o, counted_oscillator, &c, &t, y, 2.0), CF_OK);
        snapshot before = {t, {y[0], y[1]}};
        c.stop_at = c.calls + j;
        assert_int_equal(cfi_ode_step(&o, counted_oscillator, &c, &t, y, 2.0), CF_ESTOPPED);
        assert_same(&before, t, y);
        /* nothing of the failed step remains: the run ends where the
         * uninterrupted one does, bitwise */
        assert_int_equal(integrate(&o, counted_oscillator, &c, &t, y, 2.0), CF_OK);
        assert_same(&ref, t, y);
        cfi_ode_free(&o);
    }
}

/* The step ending at the event y = 0.3 of y' = 1, failed on its last call,
 * leaves the state before that step. */
static int counted_constant(double t, const double *y, double *dydt, void *ctx)
{
    counted *c = ctx;
    if (++c->calls == c->stop_at)
        return CF_ESTOPPED;
    return constant_rate(t, y, dydt, NULL);
}

static void test_stop_in_event_step_restores(void **state)
{
    (void)state;
    cfi_ode_opts p = with_events(y_minus_03, NULL);
    unsigned long last_call = 0;
    double t_ref = 0.0, y_ref[1] = {0.0};
    for (int pass = 0; pass < 2; pass++) {
        counted c = no_failure();
        cfi_ode o;
        init_ok(&o, 1, CFI_ODE_DOPRI5, &p);
        double t = 0.0, y[1] = {0.0};
        for (;;) {
            double t_before = t, y_before = y[0];
            unsigned long calls_before = c.calls;
            c.stop_at = pass ? last_call : 0;
            int st = cfi_ode_step(&o, counted_constant, &c, &t, y, 1.0);
            if (pass == 0 && o.n_fired) {
                /* the trial step, cut at the event on its dense output: 6 */
                assert_int_equal(c.calls - calls_before, 6);
                last_call = c.calls; /* the event step's last call */
                t_ref = t;
                y_ref[0] = y[0];
                break;
            }
            if (st == CF_ESTOPPED) {
                assert_memory_equal(&t, &t_before, sizeof t);
                assert_memory_equal(y, &y_before, sizeof y);
                /* retried, the step reaches the event the first pass found */
                c.stop_at = 0;
                assert_int_equal(cfi_ode_step(&o, counted_constant, &c, &t, y, 1.0), CF_OK);
                assert_int_equal(o.n_fired, 1);
                assert_memory_equal(&t, &t_ref, sizeof t);
                assert_memory_equal(y, y_ref, sizeof y);
                break;
            }
            assert_int_equal(st, CF_OK);
        }
        cfi_ode_free(&o);
    }
    assert_true(last_call > 0);
}

static void test_rejection_restores_bitwise(void **state)
{
    (void)state;
    /* a first step of 1 at rtol 1e-10 fails the error test several times */
    cfi_ode_opts p = cfi_ode_default_opts();
    p.h = 1.0;
    p.rtol = p.atol = 1e-10;
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, &p);
    double t = 0.0, y[2] = {1.0, 0.0};
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, 10.0), CF_OK);
    assert_true(o.n_rejected >= 1);
    cfi_ode_free(&o);
    /* started with the accepted step, a fresh integrator makes no rejection
     * and the same step: the rejected attempts left y0 and f(t0, y0) intact */
    p.h = t;
    init_ok(&o, 2, CFI_ODE_DOPRI5, &p);
    double t2 = 0.0, y2[2] = {1.0, 0.0};
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t2, y2, 10.0), CF_OK);
    assert_int_equal(o.n_rejected, 0);
    assert_memory_equal(&t2, &t, sizeof t);
    assert_memory_equal(y2, y, sizeof y);
    cfi_ode_free(&o);
}

static void test_step_below_h_min(void **state)
{
    (void)state;
    cfi_ode_opts p = cfi_ode_default_opts();
    p.h = 1.0;
    p.h_min = 0.5;
    p.rtol = p.atol = 1e-10; /* needs steps far below 0.5 */
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, &p);
    double t = 0.0, y[2] = {1.0, 0.0};
    snapshot before = {t, {y[0], y[1]}};
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, 10.0), CF_ESTEPSIZE);
    assert_same(&before, t, y);
    assert_int_equal(o.n_accepted, 0);
    cfi_ode_free(&o);
}

/* Steps until failure; returns its status with the state before the call. */
static int run_until_failure(int method, const cfi_ode_opts *p, counted *c, snapshot *before,
                             snapshot *after)
{
    cfi_ode o;
    init_ok(&o, 2, method, p);
    double t = 0.0, y[2] = {1.0, 0.0};
    int st = CF_OK;
    while (st == CF_OK && t < 1.0) {
        *before = (snapshot){t, {y[0], y[1]}};
        st = cfi_ode_step(&o, counted_oscillator, c, &t, y, 1.0);
    }
    *after = (snapshot){t, {y[0], y[1]}};
    cfi_ode_free(&o);
    return st;
}

static void test_nan_rhs(void **state)
{
    (void)state;
    snapshot before, after;
    counted c = no_failure();
    c.nan_after = 0.5;
    /* DOPRI5 rejects and halves the step until it cannot move t any more */
    assert_int_equal(run_until_failure(CFI_ODE_DOPRI5, NULL, &c, &before, &after),
                     CF_ESTEPSIZE);
    assert_same(&before, after.t, after.y);
    assert_true(after.t <= 0.5 && isfinite(after.y[0]) && isfinite(after.y[1]));
    /* RK4 cannot reject: the step that meets the NaN fails, state kept */
    cfi_ode_opts p = rk4_opts(0.1);
    c = no_failure();
    c.nan_after = 0.55;
    assert_int_equal(run_until_failure(CFI_ODE_RK4, &p, &c, &before, &after), CF_ENONFINITE);
    assert_same(&before, after.t, after.y);
    assert_true(after.t < 0.55);
    /* a derivative that is NaN at the start cannot be cured by any step */
    c = no_failure();
    c.nan_after = -1.0;
    assert_int_equal(run_until_failure(CFI_ODE_DOPRI5, NULL, &c, &before, &after),
                     CF_ENONFINITE);
    assert_same(&before, after.t, after.y);
}

static void test_lands_on_t_end(void **state)
{
    (void)state;
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, NULL);
    double t = 0.0, y[2] = {1.0, 0.0};
    const double ends[] = {1.0 / 3.0, 0.7, 2.9};
    for (int i = 0; i < 3; i++) {
        assert_int_equal(integrate(&o, oscillator, NULL, &t, y, ends[i]), CF_OK);
        assert_true(t == ends[i]);
    }
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, t), CF_EDOM);
    cfi_ode_free(&o);
    /* RK4 with a step that does not divide the interval: 14 steps of 0.07
     * and a last one of 0.02 */
    cfi_ode_opts p = rk4_opts(0.07);
    init_ok(&o, 2, CFI_ODE_RK4, &p);
    t = 0.0;
    assert_int_equal(integrate(&o, oscillator, NULL, &t, y, 1.0), CF_OK);
    assert_true(t == 1.0);
    assert_int_equal(o.n_accepted, 15);
    cfi_ode_free(&o);
}

/* ---- state, context and independence ----------------------------------- */

static void test_determinism(void **state)
{
    (void)state;
    unsigned long rej[2];
    double err[2];
    for (int i = 0; i < 2; i++)
        err[i] = switched_run(1, 1e-8, &rej[i]);
    assert_memory_equal(&err[0], &err[1], sizeof err[0]);
    assert_int_equal(rej[0], rej[1]);
    snapshot a, b;
    reference_run(&a);
    reference_run(&b);
    assert_memory_equal(&a, &b, sizeof a);
}

static void test_restart_after_context_change(void **state)
{
    (void)state;
    cfi_ode o;
    init_ok(&o, 1, CFI_ODE_DOPRI5, NULL);
    double rate = 1.0, t = 0.0, y[1] = {0.0};
    assert_int_equal(cfi_ode_step(&o, constant_rate, &rate, &t, y, 10.0), CF_OK);
    rate = 2.0;
    cfi_ode_restart(&o);
    double t0 = t, y0 = y[0];
    assert_int_equal(cfi_ode_step(&o, constant_rate, &rate, &t, y, 10.0), CF_OK);
    /* a stale first stage f = 1 would give a slope 2 - b_1 = 1.91; the
     * restart gives 2 exactly, up to the rounding of y0 + 2 h (a few ulps) */
    assert_rel((y[0] - y0) / (t - t0), 2.0, 1e-12);
    cfi_ode_free(&o);
}

static void test_state_change_is_noticed(void **state)
{
    (void)state;
    cfi_ode_opts p = fixed_dopri5(0.1);
    cfi_ode o, fresh;
    init_ok(&o, 2, CFI_ODE_DOPRI5, &p);
    double t = 0.0, y[2] = {1.0, 0.0};
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, 10.0), CF_OK);
    y[1] += 0.5; /* the caller's impulse */
    init_ok(&fresh, 2, CFI_ODE_DOPRI5, &p);
    double tf = t, yf[2] = {y[0], y[1]};
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, 10.0), CF_OK);
    assert_int_equal(cfi_ode_step(&fresh, oscillator, NULL, &tf, yf, 10.0), CF_OK);
    /* the same step as an integrator started at the changed state */
    assert_memory_equal(&tf, &t, sizeof t);
    assert_memory_equal(yf, y, sizeof y);
    cfi_ode_free(&o);
    cfi_ode_free(&fresh);
}

/* ---- f, g and the horizon in one call (rhs_end) ------------------------ */

/* The calls of the separate hooks, counted in the context. */
typedef struct hook_calls {
    unsigned long events, horizons;
} hook_calls;

/* A bound on the falling ball's step that varies with the state. */
static double ball_bound(const double *y) { return 0.02 + 0.01 * fabs(y[1]); }

static void counted_height(double t, const double *y, double *g, void *ctx)
{
    ++((hook_calls *)ctx)->events;
    height(t, y, g, NULL);
}

static double counted_bound(double t, const double *y, void *ctx)
{
    (void)t;
    ++((hook_calls *)ctx)->horizons;
    return ball_bound(y);
}

static int ball_end(double t, const double *y, double *dydt, double *g, double *horizon,
                    void *ctx)
{
    (void)ctx;
    ball(t, y, dydt, NULL);
    if (g)
        height(t, y, g, NULL);
    if (horizon)
        *horizon = ball_bound(y);
    return 0;
}

/* The bouncing ball with its steps bounded, the impacts changing the state
 * between steps: with rhs_end bitwise the run of the separate hooks, step by
 * step, and the hooks called only where rhs_end cannot stand in (the
 * bracketing, the starts after an impact). */
static void test_rhs_end_is_the_separate_hooks(void **state)
{
    (void)state;
    int falling = -1;
    hook_calls calls[2] = {{0, 0}, {0, 0}};
    cfi_ode o[2];
    double t[2] = {0.0, 0.0}, y[2][2] = {{1.0, 0.0}, {1.0, 0.0}};
    for (int i = 0; i < 2; i++) {
        cfi_ode_opts p = with_events(counted_height, &falling);
        p.horizon = counted_bound;
        p.rhs_end = i ? ball_end : NULL;
        init_ok(&o[i], 2, CFI_ODE_DOPRI5, &p);
    }
    int bounces = 0;
    while (bounces < 4) {
        for (int i = 0; i < 2; i++) {
            assert_int_equal(cfi_ode_step(&o[i], ball, &calls[i], &t[i], y[i], 10.0), CF_OK);
            if (o[i].n_fired)
                y[i][1] = -0.8 * y[i][1]; /* the impact, at y = 0 within t_tol */
        }
        assert_memory_equal(&t[0], &t[1], sizeof t[0]);
        assert_memory_equal(y[0], y[1], sizeof y[0]);
        assert_int_equal(o[0].n_fired, o[1].n_fired);
        assert_int_equal(o[0].n_rhs, o[1].n_rhs);
        assert_int_equal(o[0].n_rejected, o[1].n_rejected);
        bounces += (int)o[0].n_fired;
    }
    /* one call of each hook per step saved, but after an impact */
    assert_true(o[0].n_accepted > 20);
    assert_true(calls[1].events + o[0].n_accepted - bounces <= calls[0].events);
    assert_true(calls[1].horizons + o[0].n_accepted - 2 * bounces <= calls[0].horizons);
    cfi_ode_free(&o[0]);
    cfi_ode_free(&o[1]);
}

static void test_two_integrators_are_independent(void **state)
{
    (void)state;
    snapshot ref;
    reference_run(&ref);
    counted c[2] = {no_failure(), no_failure()};
    cfi_ode o[2];
    snapshot s[2] = {{0.0, {1.0, 0.0}}, {0.0, {1.0, 0.0}}};
    for (int i = 0; i < 2; i++)
        init_ok(&o[i], 2, CFI_ODE_DOPRI5, NULL);
    while (s[0].t < 2.0 || s[1].t < 2.0) /* interleaved steps */
        for (int i = 0; i < 2; i++)
            if (s[i].t < 2.0)
                assert_int_equal(
                    cfi_ode_step(&o[i], counted_oscillator, &c[i], &s[i].t, s[i].y, 2.0), CF_OK);
    for (int i = 0; i < 2; i++) {
        assert_same(&ref, s[i].t, s[i].y);
        cfi_ode_free(&o[i]);
    }
}

/* ---- arguments ---------------------------------------------------------- */

static void expect_init(int want, size_t n, int method, const cfi_ode_opts *p)
{
    cfi_ode o, copy;
    memset(&o, 0xA5, sizeof o);
    memcpy(&copy, &o, sizeof o);
    assert_int_equal(cfi_ode_init(&o, n, method, p), want);
    assert_memory_equal(&o, &copy, sizeof o); /* untouched on error */
}

/* The defaults with one field changed must fail with want. */
#define EXPECT_OPT(want, field, value)                        \
    do {                                                      \
        cfi_ode_opts q_ = cfi_ode_default_opts();             \
        q_.field = value;                                     \
        expect_init(want, 2, CFI_ODE_DOPRI5, &q_);            \
    } while (0)

static void test_init_arguments(void **state)
{
    (void)state;
    cfi_ode_opts p = cfi_ode_default_opts();
    assert_int_equal(cfi_ode_init(NULL, 2, CFI_ODE_DOPRI5, &p), CF_EINVAL);
    expect_init(CF_EINVAL, 2, 7, &p);
    expect_init(CF_EDOM, 0, CFI_ODE_DOPRI5, &p);
    expect_init(CF_EDOM, 2, CFI_ODE_RK4, &p); /* RK4 needs h */
    expect_init(CF_EDOM, 2, CFI_ODE_RK4, NULL);
    const double bad_atol[2] = {1e-9, 0.0}, nan_atol[2] = {1e-9, NAN};
    EXPECT_OPT(CF_EINVAL, rtol, NAN);
    EXPECT_OPT(CF_EINVAL, h_max, INFINITY);
    EXPECT_OPT(CF_EINVAL, atol_vec, nan_atol);
    EXPECT_OPT(CF_EINVAL, n_events, 1);     /* no events function */
    EXPECT_OPT(CF_EINVAL, events, height);  /* no count */
    EXPECT_OPT(CF_EDOM, atol, 0.0);
    EXPECT_OPT(CF_EDOM, atol_vec, bad_atol);
    EXPECT_OPT(CF_EDOM, rtol, -1e-6);
    EXPECT_OPT(CF_EDOM, h, -1.0);
    EXPECT_OPT(CF_EDOM, h_min, -1.0);
    EXPECT_OPT(CF_EDOM, t_tol, -1.0);
    EXPECT_OPT(CF_EDOM, facmin, 0.0);
    EXPECT_OPT(CF_EDOM, facmin, 1.5);
    EXPECT_OPT(CF_EDOM, facmax, 0.5);
    p.h_min = 1.0;
    p.h_max = 0.5;
    expect_init(CF_EDOM, 2, CFI_ODE_DOPRI5, &p);
    const int bad_dir[1] = {2};
    p = with_events(height, bad_dir);
    expect_init(CF_EDOM, 2, CFI_ODE_DOPRI5, &p);
    expect_init(CF_EINVAL, 2, CFI_ODE_ROS34PW2, NULL); /* no Jacobian hook */
    p = fixed_ros(0.1);
    const size_t twice[2] = {0, 0};
    cfi_arrow_shape bad_shape = {2, 0, 0, twice};
    p.shape = &bad_shape; /* component 1 missing, 0 twice */
    expect_init(CF_EINVAL, 2, CFI_ODE_ROS34PW2, &p);
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, NULL);
    cfi_ode_free(&o);
    cfi_ode_free(&o); /* twice is harmless */
    cfi_ode_free(NULL);
    p.shape = NULL;
    init_ok(&o, 2, CFI_ODE_ROS34PW2, &p);
    cfi_ode_free(&o);
    cfi_ode_free(&o);
}

static void test_step_arguments(void **state)
{
    (void)state;
    cfi_ode o;
    init_ok(&o, 2, CFI_ODE_DOPRI5, NULL);
    double t = 0.0, y[2] = {1.0, 0.0}, bad[2] = {1.0, NAN};
    snapshot before = {t, {y[0], y[1]}};
    assert_int_equal(cfi_ode_step(NULL, oscillator, NULL, &t, y, 1.0), CF_EINVAL);
    assert_int_equal(cfi_ode_step(&o, NULL, NULL, &t, y, 1.0), CF_EINVAL);
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, NULL, y, 1.0), CF_EINVAL);
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, NULL, 1.0), CF_EINVAL);
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, NAN), CF_EINVAL);
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, y, -1.0), CF_EDOM);
    assert_int_equal(cfi_ode_step(&o, oscillator, NULL, &t, bad, 1.0), CF_EINVAL);
    assert_same(&before, t, y);
    assert_true(bad[0] == 1.0 && isnan(bad[1]));
    assert_int_equal(o.n_rhs, 0);
    cfi_ode_free(&o);
    cfi_ode zeroed = {0}; /* never initialised */
    assert_int_equal(cfi_ode_step(&zeroed, oscillator, NULL, &t, y, 1.0), CF_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rk4_order),
        cmocka_unit_test(test_dopri5_order_at_fixed_step),
        cmocka_unit_test(test_dopri5_tolerance_proportionality),
        cmocka_unit_test(test_ros34pw2_order),
        cmocka_unit_test(test_ros34pw2_order_with_wrong_jacobian),
        cmocka_unit_test(test_ros34pw2_l_stable),
        cmocka_unit_test(test_dense_output_order),
        cmocka_unit_test(test_dense_output_range),
        cmocka_unit_test(test_event_on_a_line),
        cmocka_unit_test(test_event_zero_at_start_does_not_fire),
        cmocka_unit_test(test_event_direction_filter),
        cmocka_unit_test(test_event_state_is_the_dense_value),
        cmocka_unit_test(test_bouncing_ball),
        cmocka_unit_test(test_discontinuous_rhs),
        cmocka_unit_test(test_stop_restores_bitwise),
        cmocka_unit_test(test_stop_in_event_step_restores),
        cmocka_unit_test(test_rejection_restores_bitwise),
        cmocka_unit_test(test_step_below_h_min),
        cmocka_unit_test(test_nan_rhs),
        cmocka_unit_test(test_lands_on_t_end),
        cmocka_unit_test(test_determinism),
        cmocka_unit_test(test_restart_after_context_change),
        cmocka_unit_test(test_state_change_is_noticed),
        cmocka_unit_test(test_rhs_end_is_the_separate_hooks),
        cmocka_unit_test(test_two_integrators_are_independent),
        cmocka_unit_test(test_init_arguments),
        cmocka_unit_test(test_step_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
