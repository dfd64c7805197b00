/*
 * ode.h - the library's ODE integration layer (internal, never exported).
 *
 * A system is a flat state y of n doubles and a right-hand side f(t, y); the
 * layer knows nothing about bearings. In the spirit of GSL odeiv2 it has a
 * step type (classical RK4 at a fixed step, the paper's method, the
 * Dormand-Prince 5(4) pair with error control, or the linearly implicit
 * ROS34PW2 for stiff systems), a controller and an evolve
 * call that advances by one accepted step; like SUNDIALS CVODE it locates
 * event roots inside a step and offers a continuous extension (dense output)
 * of the last accepted step.
 *
 * One call of cfi_ode_step:
 *  - tries steps from (t, y) until one is accepted, never passing t_end;
 *  - when m > 0 events are configured, compares the sign of each g_k at both
 *    ends of the accepted step; if some sign changed (in a wanted direction),
 *    finds the earliest root t* on the dense output and ends the step there,
 *    with the dense output's state at t*, then reports the events that fired;
 *  - writes y and t only when it returns CF_OK. On any failure y and t are
 *    bitwise what they were, and so are the layer's caches (but ROS34PW2's
 *    J, below).
 *
 * Events. Each g_k has a side, the sign it had at the start of the step; it
 * crosses when g_k(t1) has the opposite sign (a g_k that only touches 0 has
 * not crossed). Only wanted directions are located; a crossing in an
 * unwanted one just moves the side. The earliest root is bracketed on the
 * dense output to opts.t_tol and t* is the bracket's right end, so at t*
 * the events have fired. The step ends there with the dense value at t*:
 * the state the root was located on, so the events have fired in it, and
 * within the tolerance the trial step was accepted at, which f switching
 * through the context at the event (never on y inside a step) keeps smooth
 * up to its end; the step's dense output stays valid on [t0, t*].
 * After an event the FSAL stage is dropped, since f may change there. When
 * the caller changes y at an event (an impact), it should put y on the
 * surface (g_k = 0): a g_k exactly 0 at a (re)start takes the sign of g_k
 * just after t0, from an Euler probe y + delta f(t, y) (delta = t_tol), so
 * the state counts on the side it moves to and never fires again at once.
 * Only the signs at the ends of each step are compared: two crossings
 * inside one step go unseen; h_max bounds the step if that matters, and a
 * horizon hook bounds it by what the state allows (an event function that
 * cannot cross twice in less than that).
 *
 * Error control (DOPRI5, ROS34PW2): the scaled error of a step from y0 to
 * y1 is
 *     err = sqrt( mean_i ( e_i / (atol_i + rtol max(|y0_i|, |y1_i|)) )^2 ),
 * e_i the difference of the solution and the embedded one (orders 5 and 4,
 * or 3 and 2); a step is accepted when err <= 1. The next step is
 * (I-controller, no PI term)
 *     h_new = h min(facmax, max(facmin, 0.9 err^(-1/q))),
 * q = 5 (DOPRI5) or 3 (ROS34PW2), the order of the error estimate, with
 * facmax replaced by 1 right after a rejection; ROS34PW2 keeps h where
 * the factor is in [1, 1.2], which keeps its factorisation too. A step whose stages or
 * error are not finite is rejected with h halved. A rejection that asks for
 * h below max(h_min, 16 DBL_EPSILON |t|, DBL_MIN) returns CF_ESTEPSIZE.
 * The first step is opts.h, or Hairer's estimate (one extra evaluation).
 * RK4 takes opts.h always (shorter only to land on t_end or an event).
 *
 * ROS34PW2 (Rang & Angermann, "New Rosenbrock W-methods of order 3 for
 * partial differential algebraic equations of index 1", BIT 45 (2005)
 * 761-787; the coefficients as printed there): four stages, each a linear solve with sigma I - J,
 * sigma = 1/(gamma h), gamma = 0.4358665215. It is L-stable (its stability
 * function vanishes at infinity) and stiffly accurate, and as a W-method it
 * keeps order 3 with any approximation J of the Jacobian: a hook the caller
 * gives (opts.jacobian) fills J in the arrow shape of arrow.h (opts.shape;
 * NULL: dense), with d f / dt for a non-autonomous f, at the start of a
 * step, and J is kept for the next steps: it is made anew after 10
 * accepted steps, after a rejection with a J made at an earlier step, after
 * an event, and whenever the caches are recomputed (a changed state, a
 * restart). A failed call may thus leave a new J made at the same (t, y). Couplings the hook leaves out cost stability where they
 * are stiff, never order. A step costs the evaluations of f below, the
 * hook's work (counted in n_rhs as the evaluations of f the hook reports)
 * and one factorisation per attempt. A singular sigma I - J rejects the
 * step with h halved.
 *
 * Every method evaluates f(t1, y1) at the end of a step and reuses it as
 * the first stage of the next (first same as last, FSAL): after the first
 * step RK4 costs 4 evaluations per step, DOPRI5 6 and ROS34PW2 4. The
 * layer notices when the caller changed t or y between two calls (it keeps
 * a copy of the last state) and then recomputes f, the event values and J;
 * if the caller changed what f computes (the context), it must call
 * cfi_ode_restart. With opts.rhs_end every evaluation of f where a step
 * may start (the end of each attempt, and a restart's f(t0, y0)) also gives
 * the event values and the horizon there, which the layer then takes
 * instead of calling the events and the horizon hooks: the events of an
 * accepted step's end and of a restart, and the horizon of a step that
 * starts where the last one ended (as FSAL) or at a restart.
 *
 * Dense output: DOPRI5 uses Hairer's continuous extension (order 4, local
 * error O(h^5)); RK4 and ROS34PW2 use the cubic Hermite interpolant of y
 * and f at both ends of the step (local error O(h^4), i.e. order 3: for
 * ROS34PW2 the order of the method itself).
 *
 * No global state: two cfi_ode structs are independent (may run on two
 * threads). Nothing here allocates after cfi_ode_init.
 */
#ifndef CAGEFREE_ODE_H
#define CAGEFREE_ODE_H

#include <stddef.h>

#include "common/common.h"
#include "sim/arrow.h"

/* Step types of cfi_ode_init. */
enum {
    CFI_ODE_RK4 = 0,     /* classical 4th-order Runge-Kutta, fixed step opts.h */
    CFI_ODE_DOPRI5 = 1,  /* Dormand-Prince 5(4), 7 stages with FSAL, adaptive */
    CFI_ODE_ROS34PW2 = 2 /* Rosenbrock W-method 3(2), 4 stages, L-stable, adaptive */
};

/* dydt = f(t, y). Returns 0, or a negative cf_status (e.g. CF_ESTOPPED) that
 * aborts the step and is returned unchanged by cfi_ode_step. */
typedef int (*cfi_rhs)(double t, const double *y, double *dydt, void *ctx);

/* Fills g[0..m-1]; a root of g_k is an event. Called with the ctx of
 * cfi_ode_step. */
typedef void (*cfi_events)(double t, const double *y, double *g, void *ctx);

/* Fills J (arrow.h) at (t, y), f = f(t, y) given, and adds to J->evals
 * the evaluations of f its differences cost. Returns 0 or a negative
 * cf_status, which cfi_ode_step returns unchanged. */
typedef int (*cfi_jac)(double t, const double *y, const double *f, cfi_jacobian *J,
                       void *ctx);

/* The largest step from (t, y) the caller allows, s (> 0; infinity: no
 * bound): the time within which no event function can cross twice. */
typedef double (*cfi_horizon)(double t, const double *y, void *ctx);

/* f at (t, y) into dydt, and there too the event functions into g (m of
 * them; NULL when m = 0) and the horizon into *horizon (NULL when the
 * layer applies none): bitwise what f, the events and the horizon hooks
 * give at (t, y), computed together by a caller whose three share work.
 * Returns what f returns. */
typedef int (*cfi_rhs_end)(double t, const double *y, double *dydt, double *g,
                           double *horizon, void *ctx);

/* Settings of cfi_ode_init; start from cfi_ode_default_opts(). */
typedef struct cfi_ode_opts {
    double h;        /* RK4: the step, > 0. DOPRI5: the first step, 0 = Hairer's
                        estimate (Solving ODEs I, II.4). s */
    double rtol;     /* relative tolerance, >= 0 (default 1e-6) */
    double atol;     /* absolute tolerance, > 0, in the units of y (default 1e-9) */
    const double *atol_vec; /* n per-component atol (> 0), or NULL for atol; copied */
    double h_min;    /* smallest step a rejection may ask for, >= 0. s */
    double h_max;    /* largest step, >= 0, 0 = unlimited. s */
    double facmin;   /* bounds of the step-size factor: 0 < facmin <= 1 <= facmax */
    double facmax;   /* (defaults 0.2 and 10, those of Hairer's DOPRI5 code) */
    size_t n_events; /* m, the number of event functions; 0 = none */
    cfi_events events; /* required when m > 0 */
    const int *directions; /* m entries: +1 rising roots only, -1 falling only,
                              0 both; NULL = all both. Copied. */
    double t_tol;    /* event time tolerance, >= 0, s; 0 = 1e-12 max(1, |t|) */
    cfi_jac jacobian; /* ROS34PW2: required; the others ignore it */
    cfi_horizon horizon; /* the adaptive methods' bound on each step; NULL = none */
    cfi_rhs_end rhs_end; /* optional: f, g and the horizon in one call where a
                            step may start (see FSAL above); NULL = f there,
                            events and horizon apart */
    const cfi_arrow_shape *shape; /* ROS34PW2: J's shape, copied; NULL = dense */
} cfi_ode_opts;

/* A linearly implicit method in the form without matrix products (Hairer &
 * Wanner, "Solving ODEs II", IV.7, (7.25)): stage i solves
 *     (sigma I - J) u_i = f(t0 + alpha_i h, y0 + sum_j a_ij u_j)
 *                         + sum_j c_ij u_j / h + gsum_i h f_t,
 * y1 = y0 + sum m_i u_i, the error sum e_i u_i. The weights index the
 * layer's stage vectors k[], u_i being k[1 + i]. */
typedef struct cfi_ode_ros {
    double gamma, alpha[4], gsum[4];
    double a[4][5], c[4][5], m[5], e[7];
} cfi_ode_ros;

/* The integrator. Fields are read-only for callers; cfi_ode_init sets them. */
typedef struct cfi_ode {
    /* configuration */
    size_t n, m;
    const struct cfi_ode_tableau *tab;
    double rtol, h_min, h_max, facmin, facmax, t_tol;
    cfi_events events;
    cfi_jac jac;       /* ROS34PW2's Jacobian hook, else NULL */
    cfi_horizon horizon; /* the caller's bound on each step, or NULL */
    cfi_rhs_end rhs_end; /* the caller's f, g and horizon together, or NULL */
    cfi_ode_ros ros;   /* ROS34PW2's coefficients */
    cfi_arrow arrow;   /* ROS34PW2: J and its factorisation */
    /* workspace, one allocation each */
    double *mem;
    double *y0, *y1, *ytmp, *y_last, *atol; /* n each */
    double *k[7];                           /* stages; k[6] = f(t1, y1); ROS34PW2:
                                               k[1..4] = u_1..u_4, k[5] scratch */
    double *r[5], *r_new[5];                /* dense coefficients: last step, trial */
    double *g0, *g1, *ga, *gc;              /* m each: g at t0, at t1, bracket scratch */
    double *g_end;                          /* m: rhs_end's g at the last attempt's end */
    int *ints;
    int *side;                              /* m: sign of g_k at t0, 0 = not yet known */
    int *dir;                               /* m: wanted direction, 0 = both */
    cfi_root *fired;                        /* m: the roots that ended the last step */
    /* state carried between steps */
    double t_last;     /* the state (t_last, y_last) the caches below belong to */
    int have_state;    /* y_last, t_last are set */
    int fsal_ok;       /* k[0] = f(t_last, y_last) */
    int events_ok;     /* g0, side belong to (t_last, y_last) */
    int horizon_ok;    /* horizon_next is the horizon at (t_last, y_last) */
    double h_end, horizon_next; /* rhs_end's horizon at the last attempt's end, and
                                   at the accepted step's end */
    int jac_ok;        /* ROS34PW2: J is set (at the start of a recent step) */
    unsigned jac_age;  /* ROS34PW2: steps accepted since J was made */
    double lu_h;       /* ROS34PW2: the step sigma I - J is factored for, 0 = none */
    double h_next;     /* step to try next; 0 = not yet estimated. s */
    int dense_ok;      /* r holds the last accepted step */
    double dense_t0, dense_h, dense_t1; /* r is y(dense_t0 + theta dense_h), valid
                                           on [dense_t0, dense_t1] */
    double new_t0, new_h;                  /* the same for r_new */
    /* outputs */
    size_t n_fired;    /* events that ended the last step, in o->fired */
    unsigned long n_accepted; /* steps returned with CF_OK */
    unsigned long n_rejected; /* attempts that failed the error test */
    unsigned long n_rhs;      /* calls of f, failed ones included, and the
                                 evaluations the Jacobian hook reports */
    unsigned long n_jac;      /* calls of the Jacobian hook */
} cfi_ode;

/* The defaults documented in cfi_ode_opts. */
cfi_ode_opts cfi_ode_default_opts(void);

/*
 * Allocate the workspace for dimension n >= 1 and the given step type.
 * opts NULL means the defaults (fine for DOPRI5; RK4 needs opts->h).
 * Returns CF_OK, CF_EINVAL (o NULL, unknown method, NaN/inf option, events
 * missing for m > 0, ROS34PW2 without a Jacobian hook or with a shape that
 * does not cover 0..n-1 once), CF_EDOM (a value out of range) or CF_ENOMEM; o is
 * untouched on failure.
 */
int cfi_ode_init(cfi_ode *o, size_t n, int method, const cfi_ode_opts *opts);

/* Release the workspace; o may be NULL, and freeing twice is harmless. */
void cfi_ode_free(cfi_ode *o);

/*
 * Advance (t, y) by one accepted step towards t_end > t; a step that would end
 * within 1 % of its length short of t_end is stretched to land on it, so
 * *t == t_end exactly at the end. Events that fired are in o->fired[0 ..
 * o->n_fired - 1], and then *t is the event time. Returns CF_OK,
 * CF_EINVAL (NULL, NaN/inf in t, t_end or y, o not initialised),
 * CF_EDOM (t_end <= t), CF_ESTEPSIZE, CF_ENONFINITE (the RK4 step, or the
 * derivative f(t, y) at the start, is not finite) or a status from f.
 */
int cfi_ode_step(cfi_ode *o, cfi_rhs f, void *ctx, double *t, double *y, double t_end);

/*
 * y_out = the dense output at t within the last accepted step (at its end it
 * is that step's y, bitwise). CF_EINVAL for NULL or NaN, CF_EDOM when no
 * step was accepted or t lies outside it.
 */
int cfi_ode_dense(const cfi_ode *o, double t, double *y_out);

/* Forget f(t, y) and the event signs: the next step recomputes them. Needed
 * after changing the context in a way that changes f or g. */
void cfi_ode_restart(cfi_ode *o);

#endif /* CAGEFREE_ODE_H */
