/*
 * spin.c - the traction on the balls of the spin ball model: the forces at
 * each ball's inner and outer race contacts, Coulomb's law with each
 * contact sticking or slipping (a sticking contact's force solves the
 * ball's 2x2 system of generalised speeds), or tanh over the slip speed;
 * and the torques of the ball pairs stuck together.
 */
#include "model/spin.h"

static int mode_of(cfi_grip g, int k) { return k == 0 ? g.inner : g.outer; }

/* The friction limit mu Q_k of contact k, N, or 0 below the floor: a limit
 * that could not change the ball's speed by 1e-6 m/s in a second. A ball
 * at rest on a vanishing load (its centrifugal force with the shaft
 * stopped) would otherwise switch between stick and slip at every
 * rounding of its slip, without end; below the floor the contact slips
 * without force, and its switches are not events. */
static double limit_of(const cfi_model *m, const cfi_spin_ball *b, int k)
{
    double limit = m->mu * b->load[k];
    return limit >= 1e-6 * m->ball_mass ? limit : 0.0;
}

static void set_mode(cfi_grip *g, int k, int mode)
{
    if (k == 0)
        g->inner = (signed char)mode;
    else
        g->outer = (signed char)mode;
}

/* The accelerations of v and omega under the forces f. */
static void accelerate(const cfi_model *m, const cfi_spin_ball *b, const double *f,
                       cfi_spin_motion *out)
{
    out->accel = (b->push + f[0] + f[1]) * m->per_mass;
    out->spin_accel = (b->twist + b->arm[0] * f[0] + b->arm[1] * f[1]) * m->per_inertia;
}

/* The Delassus matrix of the ball's two contacts, A_kl = 1/m + a_k a_l / I:
 * what a unit impulse (or force) at contact l does to the slip (or its
 * rate) at contact k. Positive definite: the arms differ in sign. */
static void delassus(const cfi_model *m, const cfi_spin_ball *b, double a[2][2])
{
    for (int k = 0; k < 2; k++)
        for (int l = 0; l < 2; l++)
            a[k][l] = m->per_mass + b->arm[k] * b->arm[l] * m->per_inertia;
}

/* A_SS x_S = -r_S over the sticking set S (stuck[k]); x left as it is
 * elsewhere. */
static void solve_sticking(double a[2][2], const double *r, const int *stuck, double *x)
{
    if (stuck[0] && stuck[1]) {
        double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        x[0] = (-r[0] * a[1][1] + r[1] * a[0][1]) / det;
        x[1] = (-r[1] * a[0][0] + r[0] * a[1][0]) / det;
    } else {
        for (int k = 0; k < 2; k++)
            if (stuck[k])
                x[k] = -r[k] / a[k][k];
    }
}

/* The forces of the sticking contacts that keep their slips' rates at 0,
 * the slipping ones' forces held. */
static void stick(const cfi_model *m, const cfi_spin_ball *b, cfi_grip g, double *f)
{
    cfi_spin_motion free_motion;
    double rate[2], a[2][2];
    int stuck[2] = {mode_of(g, 0) == 0, mode_of(g, 1) == 0};
    accelerate(m, b, f, &free_motion);
    for (int k = 0; k < 2; k++)
        rate[k] = free_motion.accel + b->arm[k] * free_motion.spin_accel + b->drift[k];
    delassus(m, b, a);
    solve_sticking(a, rate, stuck, f);
}

cfi_spin_motion cfi_spin_motion_of(const cfi_model *m, const cfi_spin_ball *b, cfi_grip g)
{
    cfi_spin_motion out;
    double f[2], limit[2];
    for (int k = 0; k < 2; k++) {
        limit[k] = limit_of(m, b, k);
        f[k] = m->stick_slip ? -limit[k] * mode_of(g, k)
                             : -limit[k] * tanh(b->slip[k] / m->slip_speed);
    }
    if (m->stick_slip)
        stick(m, b, g, f);
    accelerate(m, b, f, &out);
    for (int k = 0; k < 2; k++) {
        out.force[k] = f[k];
        int mode = mode_of(g, k);
        out.margin[k] = !(limit[k] > 0.0) ? 1.0
                        : mode == 0      ? limit[k] - fabs(f[k])
                                         : mode * b->slip[k];
    }
    return out;
}

/* The slip a sticking contact may carry, m/s. Sticking holds the slip's
 * rate at 0, so the slip stays where the stick began: at a located zero,
 * within the root's 1e-12 s times the slip's rate (some 1e-8 m/s), then
 * moved only by the integrator's error where the rolling radius varies, a
 * fraction of its tolerance per step, but more where a step passes a kink
 * of the outline's mean. A slip past this bound just after a region's
 * boundary (a rolling radius that jumps, as at the square end of a tabled
 * recess) or at the start (one that is not rolling) is slipping; anywhere
 * else it is that error, and it is taken away. */
double cfi_spin_slip_allowed(const cfi_model *m, double surface)
{
    return 1e-6 * (1.0 + surface + m->inner_speed);
}

static double slip_allowed(const cfi_model *m, const cfi_spin_ball *b)
{
    return cfi_spin_slip_allowed(m, b->surface);
}

/* Contact k of a sticking grip g: it goes on sticking, or slips against
 * the force it would need, or, just after a crossing, the way it already
 * slips. known is the motion under g when the caller has it, else NULL. */
static int settle_stick(const cfi_model *m, const cfi_spin_ball *b, cfi_grip *g, int k,
                        int crossed, const cfi_spin_motion *known)
{
    double f = (known ? *known : cfi_spin_motion_of(m, b, *g)).force[k];
    if (crossed && fabs(b->slip[k]) > slip_allowed(m, b)) {
        set_mode(g, k, b->slip[k] > 0.0 ? 1 : -1);
        return 1;
    }
    if (fabs(f) <= limit_of(m, b, k))
        return 0;
    set_mode(g, k, f > 0.0 ? -1 : 1);
    return 1;
}

/* Contact k of a slipping grip g whose slip has reached 0: it sticks if
 * the force that takes stays within mu Q, else it slips against that
 * force (the other way, where the slip has passed 0; the same way, where
 * it only hovers at 0 after a switch from sticking). Whether g changed. */
static int settle_reversal(const cfi_model *m, const cfi_spin_ball *b, cfi_grip *g, int k)
{
    cfi_grip trial = *g;
    int was = mode_of(*g, k);
    set_mode(&trial, k, 0);
    double f = cfi_spin_motion_of(m, b, trial).force[k];
    set_mode(g, k, fabs(f) <= limit_of(m, b, k) ? 0 : f > 0.0 ? -1 : 1);
    return mode_of(*g, k) != was;
}

/* Each switch changes the other contact's force, so the check goes round
 * until nothing moves. Two contacts agree within a few passes; grips that
 * have not agreed by the last are checked again at the next step's end. */
#define SETTLE_PASSES 4

/* A contact without a friction limit (no load, or no friction) cannot
 * stick: it slips, with no force, the way it slides. */
static int settle_unloaded(cfi_grip *g, int k, double slip)
{
    int mode = mode_of(*g, k), now = mode != 0 ? mode : slip >= 0.0 ? 1 : -1;
    set_mode(g, k, now);
    return now != mode;
}

int cfi_spin_settle(const cfi_model *m, const cfi_spin_ball *b, cfi_grip *g,
                    const int fired[CFI_RACE_CONTACTS], int crossed,
                    const cfi_spin_motion *known)
{
    cfi_grip was = *g;
    for (int pass = 0; pass < SETTLE_PASSES; pass++) {
        int moved = 0;
        for (int k = 0; k < 2; k++) {
            int mode = mode_of(*g, k);
            if (!(limit_of(m, b, k) > 0.0)) {
                moved |= settle_unloaded(g, k, b->slip[k]);
            } else if (mode == 0) {
                moved |= settle_stick(m, b, g, k, crossed, moved ? NULL : known);
            } else if ((pass == 0 && fired[k]) || mode * b->slip[k] < 0.0) {
                moved |= settle_reversal(m, b, g, k);
            }
        }
        if (!moved)
            break;
        known = NULL; /* it was the motion under the grips this call began with */
    }
    return g->inner != was.inner || g->outer != was.outer;
}

static int stuck(const cfi_model *m, int p)
{
    return m->stick_slip && m->pairs[p].touching && m->pairs[p].slip == 0;
}

/* A run of stuck pairs from `first`, `len` of them going round: row r asks
 * omega_j' + omega_k' = 0 for the pair's balls j, k, where each ball's spin
 * acceleration is a + c (its stuck pairs' torques). Thomas's algorithm;
 * the system is diagonally dominant, the compliances c being >= 0, and a
 * pair between two balls whose grips fix their spins (c = 0 on both) gets
 * no torque, since none would change them. */
static void solve_run(const cfi_model *m, const double *a, const double *c, int first, int len,
                      double *t)
{
    double diag[CFI_MAX_BALLS], rhs[CFI_MAX_BALLS], upper[CFI_MAX_BALLS];
    for (int r = 0; r < len; r++) {
        int j = (first + r) % m->n, k = (j + 1) % m->n;
        double lower = r > 0 ? c[j] : 0.0;
        diag[r] = c[j] + c[k];
        rhs[r] = -(a[j] + a[k]);
        upper[r] = r + 1 < len ? c[k] : 0.0;
        if (r > 0 && diag[r - 1] > 0.0) {
            double w = lower / diag[r - 1];
            diag[r] -= w * upper[r - 1];
            rhs[r] -= w * rhs[r - 1];
        }
    }
    for (int r = len - 1; r >= 0; r--) {
        double next = r + 1 < len ? t[(first + r + 1) % m->n] : 0.0;
        t[(first + r) % m->n] = diag[r] > 0.0 ? (rhs[r] - upper[r] * next) / diag[r] : 0.0;
    }
}

/* The stuck pairs' torques, run by run going round from a pair that is
 * not stuck. Every pair stuck (the whole ring of balls touching, which
 * needs the balls pressed by far more than their gaps) is cut at pair 0,
 * which then carries no torque. */
static void solve_stuck_pairs(const cfi_model *m, const double *a, const double *c, double *t)
{
    int n = m->n, start = n - 1;
    while (start > 0 && stuck(m, start))
        start--;
    for (int r = 1; r <= n; r++) {
        int p = (start + r) % n, len = 0;
        while (r + len <= n && stuck(m, (p + len) % n))
            len++;
        if (len > 0)
            solve_run(m, a, c, p, len, t);
        r += len;
    }
}

void cfi_spin_solve(const cfi_model *m, cfi_spin_ball *b, cfi_spin_motion *motion,
                    double *twist)
{
    int any = 0;
    for (int p = 0; p < m->n; p++) {
        twist[p] = 0.0;
        any |= stuck(m, p);
    }
    if (any) {
        double a[CFI_MAX_BALLS], c[CFI_MAX_BALLS];
        for (int j = 0; j < m->n; j++) { /* each ball's response is linear in its torque */
            cfi_spin_ball pushed = b[j];
            pushed.twist += 1.0;
            a[j] = cfi_spin_motion_of(m, &b[j], m->grips[j]).spin_accel;
            c[j] = cfi_spin_motion_of(m, &pushed, m->grips[j]).spin_accel - a[j];
        }
        solve_stuck_pairs(m, a, c, twist);
        for (int p = 0; p < m->n; p++) {
            b[p].twist += twist[p];
            b[(p + 1) % m->n].twist += twist[p];
        }
    }
    for (int j = 0; j < m->n; j++)
        motion[j] = cfi_spin_motion_of(m, &b[j], m->stick_slip ? m->grips[j] : (cfi_grip){0, 0});
}

int cfi_spin_stick_impulse(const cfi_model *m, const cfi_spin_ball *b, cfi_grip was,
                           cfi_grip now, double *dv, double *dw)
{
    int stuck[2], fresh = 0;
    for (int k = 0; k < 2; k++) {
        stuck[k] = mode_of(now, k) == 0 && limit_of(m, b, k) > 0.0;
        fresh |= stuck[k] && (mode_of(was, k) != 0 || fabs(b->slip[k]) > slip_allowed(m, b));
    }
    *dv = *dw = 0.0;
    if (!fresh)
        return 0;
    double j[2] = {0.0, 0.0}, a[2][2];
    delassus(m, b, a);
    solve_sticking(a, b->slip, stuck, j);
    *dv = (j[0] + j[1]) * m->per_mass;
    *dw = (b->arm[0] * j[0] + b->arm[1] * j[1]) * m->per_inertia;
    return 1;
}
