/*
 * jacobian.h - the bearing's Jacobian for the ODE layer's linearly
 * implicit method (internal): its arrow shape over the model's state
 * layout and the hook that fills it (arrow.h, ode.h).
 *
 * The border is the ring (its displacement and velocity, and with free
 * tilts theirs); each ball is a block of its angle, speed and, with spins,
 * spin. The balls' coupling through their neighbours (the ball-ball
 * contacts, the stuck pairs of the spin model, eq 2.9's load on the ring)
 * is left out: the W-method keeps its order without it, and what it costs
 * is stability while balls touch, where the stiffness of their Hertz
 * contact then bounds the step as it bounds an explicit method's (the
 * collisions are short and few: docs/performance.md).
 */
#ifndef CAGEFREE_JACOBIAN_H
#define CAGEFREE_JACOBIAN_H

#include "model/model.h"
#include "sim/arrow.h"

/* The shape of the model's Jacobian, its index list into index (the
 * state's size). */
void cfi_sim_jacobian_shape(const cfi_model *m, size_t *index, cfi_arrow_shape *shape);

/* cfi_jac of the ODE layer, ctx a cfi_model: forward differences, the
 * ring's columns from whole right-hand sides, the balls' from each ball's
 * own terms (cfi_model_ball_terms), one component of every ball at a time.
 * It costs as many right-hand sides as the ring has components, and as
 * many sweeps over the balls as a ball has, plus one; it reports them all
 * as evaluations of f. Always returns 0. */
int cfi_sim_jacobian(double t, const double *y, const double *f, cfi_jacobian *J, void *ctx);

#endif /* CAGEFREE_JACOBIAN_H */
