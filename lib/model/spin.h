/*
 * spin.h - the traction on one ball of the spin ball model (internal): its
 * orbit and its spin driven by the forces at its two race contacts, under
 * Coulomb's law with exact stick and slip or under tanh.
 *
 * A ball has two generalised speeds, its centre's orbital speed v and its
 * spin omega about its rolling axis, with mass m and inertia I = (2/5) m R^2.
 * Contact k slips at s_k = v + a_k omega - (the race's surface speed), a_k
 * = +R at the inner race and -rho at the outer one (rho the rolling radius:
 * R on the groove, Delta r' on the recess edges), so a force F_k there (on
 * the ball, forward) acts on v with F_k and on omega with a_k F_k. A
 * sticking contact's force is what keeps its slip's rate at 0; a slipping
 * one's is -mu Q_k times its direction.
 *
 * Touching balls rub: their surfaces slide at (omega_j + omega_ahead) R, and
 * the friction there puts one torque on both spins. A sliding pair's is
 * -mu F R times the slip's direction; a stuck pair's (cfi_pair.slip 0) is
 * what keeps that slip at 0, solved over each run of stuck pairs from each
 * ball's spin compliance under its own grips (a tridiagonal system).
 * docs/model.md gives the equations.
 */
#ifndef CAGEFREE_SPIN_H
#define CAGEFREE_SPIN_H

#include "model/model.h"

enum { CFI_RACE_CONTACTS = 2 }; /* the inner race, the outer race (or both edges) */

/* One ball's traction problem at a state. */
typedef struct cfi_spin_ball {
    double load[CFI_RACE_CONTACTS]; /* normal loads Q_k, N */
    double arm[CFI_RACE_CONTACTS];  /* a_k: +R, -rho, m */
    double slip[CFI_RACE_CONTACTS]; /* s_k, m/s */
    double drift[CFI_RACE_CONTACTS]; /* the rate of s_k at fixed v and omega, m/s^2:
                                      * the outer one's -(d rho/dt) omega */
    double surface;                 /* |v| + |omega| R, the scale of the slips, m/s */
    double push;                    /* the other forces along the orbit, N */
    double twist;                   /* the other torques on the spin, N m */
} cfi_spin_ball;

/* What the traction does to the ball. */
typedef struct cfi_spin_motion {
    double force[CFI_RACE_CONTACTS]; /* F_k, N */
    double accel;                    /* dv/dt, m/s^2 */
    double spin_accel;               /* d omega/dt, rad/s^2 */
    double margin[CFI_RACE_CONTACTS]; /* Coulomb: mu Q_k - |F_k| where sticking, the slip
                                       * times its direction where slipping (both fall
                                       * through 0 where the contact switches), m/s or N */
} cfi_spin_motion;

/* The motion under the model's traction law, the grips g for Coulomb's. */
cfi_spin_motion cfi_spin_motion_of(const cfi_model *m, const cfi_spin_ball *b, cfi_grip g);

/* Every ball at once: the torques of the stuck pairs (pair j: ball j and
 * the ball ahead) that keep their slips at 0 into twist (n; 0 for the
 * others), added to the balls' own b[j].twist, and each ball's motion into
 * motion (n), under the model's grips. */
void cfi_spin_solve(const cfi_model *m, cfi_spin_ball *b, cfi_spin_motion *motion,
                    double *twist);

/* The changes of v (m/s) and omega (rad/s) by the impulses at the
 * contacts that stick in `now` but did not in `was`, or that carry more
 * slip than they may (with any other contact sticking in `now`), that
 * bring their slips to 0: A J = -s over the sticking set, A the Delassus
 * matrix. Whether there are any. */
int cfi_spin_stick_impulse(const cfi_model *m, const cfi_spin_ball *b, cfi_grip was,
                           cfi_grip now, double *dv, double *dw);

/* The slip, m/s, that a sticking contact (or a stuck pair) may carry at
 * surface speeds of surface (m/s) without being set right: past it, a
 * stuck pair slips, and a contact slips where its rolling radius may have
 * jumped, and is given the impulse that takes the slip away elsewhere. */
double cfi_spin_slip_allowed(const cfi_model *m, double surface);

/* The grips that hold for b, from g: a sticking contact whose force would
 * pass mu Q slips against it; a slipping one whose slip has passed 0 (or
 * whose root fired) sticks if its force then stays within mu Q, and slips
 * the other way if not. A sticking contact that carries more slip than it
 * may slips too, the way it slides, where the ball has just crossed into
 * another region (`crossed`: its rolling radius may have jumped) or the run
 * starts; elsewhere that slip is the integrator's drift off the sticking
 * constraint, and it goes on sticking. known: b's motion under g as
 * cfi_spin_motion_of gives it, where the caller has it at hand (else NULL).
 * Returns whether g changed. */
int cfi_spin_settle(const cfi_model *m, const cfi_spin_ball *b, cfi_grip *g,
                    const int fired[CFI_RACE_CONTACTS], int crossed,
                    const cfi_spin_motion *known);

#endif /* CAGEFREE_SPIN_H */
