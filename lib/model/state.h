/*
 * state.h - the layout of the simulation's state vector and of its event
 * functions (internal): the one place that says which double is what.
 *
 * State, n = 6 + 2N doubles (+ 4 with free tilts, + N with spin), SI:
 *   ring_pos   inner ring x, y, z (m)        ring_vel  their velocities (m/s)
 *   ball_angle orbital angle of each ball (rad, unwrapped: it only grows)
 *   ball_speed orbital speed of each ball's centre (m/s)
 *   ring_tilt  free tilts only: the ring's tilts about x and y (rad)
 *   tilt_rate  and their rates (rad/s)
 *   ball_spin  the spin ball model only: each ball's spin about its rolling
 *              axis (rad/s, positive rolling it forward on the outer race)
 *   housing    with a housing only (housing_mass > 0): the outer ring and
 *              its housing's x, y (m) and their velocities (m/s)
 *   sensor     with a sensor mode or an anti-aliasing filter only: the
 *              sensor chain's linear states (sensor.h), in m/s^2 and their
 *              rates
 * Balls keep their order: ball j+1 is ahead of ball j, ball 0 ahead of N-1.
 * A block added later (a ball's place in the groove) gets its own offset
 * here; code that indexes through the layout is unchanged by it. The tilts,
 * the spins, the housing and the sensor come after the balls in that order,
 * so that a ring with its tilts held and balls without spin has 1.1's layout
 * and each block added later leaves the layouts without it as they were.
 *
 * Events, CFI_SLOTS_PER_BALL functions per ball, ball j's at
 * cfi_event_index(j, slot): its approach to the rings, its crossings of the
 * four recess boundaries psi_1..psi_4, and its gap to the ball ahead. With
 * spin, CFI_SPIN_SLOTS more per ball follow all of those, at
 * cfi_spin_event_index(balls, j, slot): the stick or slip margin of its
 * inner and its outer race contact, and the slip at its contact with the
 * ball ahead.
 */
#ifndef CAGEFREE_STATE_H
#define CAGEFREE_STATE_H

#include <stddef.h>

/* Doubles of the ring, of its free tilts and of each ball. */
enum { CFI_RING_STATES = 6, CFI_TILT_STATES = 4, CFI_BALL_STATES = 2, CFI_SPIN_STATES = 1 };

/* Doubles of the housing, and the most the sensor chain can have: its mode
 * (2) and an anti-aliasing filter of the highest order (sensor.h). */
enum { CFI_HOUSING_STATES = 4, CFI_SENSOR_MAX_STATES = 10 };

typedef struct cfi_state_layout {
    int balls;
    int tilts;         /* the tilts are states */
    int spins;         /* the balls' spins are states */
    size_t ring_pos;   /* 3 */
    size_t ring_vel;   /* 3 */
    size_t ball_angle; /* balls */
    size_t ball_speed; /* balls */
    size_t ring_tilt;  /* 2, with tilts */
    size_t tilt_rate;  /* 2, with tilts */
    size_t ball_spin;  /* balls, with spins */
    size_t size;       /* doubles in all */
    int housing;       /* the housing is a body */
    size_t housing_pos; /* 2, with a housing */
    size_t housing_vel; /* 2, with a housing */
    size_t sensor;     /* the sensor chain's first, sensor_states of them */
    int sensor_states;
} cfi_state_layout;

/* The layout with every block: tilts, spins, housing (flags), and the
 * sensor chain's count of states. */
static inline cfi_state_layout cfi_state_layout_with(int balls, int tilts, int spins,
                                                     int housing, int sensor_states)
{
    size_t n = (size_t)balls, end = CFI_RING_STATES + CFI_BALL_STATES * n;
    size_t spin = end + (tilts ? CFI_TILT_STATES : 0);
    size_t body = spin + (spins ? CFI_SPIN_STATES * n : 0);
    size_t sensor = body + (housing ? CFI_HOUSING_STATES : 0);
    return (cfi_state_layout){balls,    tilts,    spins,
                              0,        3,        CFI_RING_STATES,
                              CFI_RING_STATES + n, end, end + 2,
                              spin,     sensor + (size_t)sensor_states,
                              housing,  body,     body + 2,
                              sensor,   sensor_states};
}

/* The layout without a housing or a sensor chain. */
static inline cfi_state_layout cfi_state_layout_of(int balls, int tilts, int spins)
{
    return cfi_state_layout_with(balls, tilts, spins, 0, 0);
}

/* The most doubles a state of this many balls can need. */
static inline size_t cfi_state_max_size(int balls)
{
    return cfi_state_layout_with(balls, 1, 1, 1, CFI_SENSOR_MAX_STATES).size;
}

/* The same for the largest ball count, for buffers on the stack. */
#define CFI_STATE_MAX                                                                     \
    (CFI_RING_STATES + (CFI_BALL_STATES + CFI_SPIN_STATES) * CFI_MAX_BALLS + CFI_TILT_STATES + \
     CFI_HOUSING_STATES + CFI_SENSOR_MAX_STATES)

/* The event functions of one ball. */
typedef enum cfi_event_slot {
    CFI_SLOT_APPROACH = 0, /* approach to the rings: a contact opens or closes */
    CFI_SLOT_BOUNDARY = 1, /* 1..4: the crossing of psi_1..psi_4 */
    CFI_SLOT_GAP = 5,      /* gap to the ball ahead: a collision starts or ends */
    CFI_SLOTS_PER_BALL = 6
} cfi_event_slot;

static inline size_t cfi_event_index(int ball, int slot)
{
    return CFI_SLOTS_PER_BALL * (size_t)ball + (size_t)slot;
}

/* The event functions of one ball's spin, after every ball's of the slots
 * above. */
typedef enum cfi_spin_slot {
    CFI_SLOT_INNER = 0, /* inner race contact: stick margin, or slip in its direction */
    CFI_SLOT_OUTER = 1, /* outer race (or both recess edges): the same */
    CFI_SLOT_PAIR = 2,  /* slip at the contact with the ball ahead, in its direction */
    CFI_SPIN_SLOTS = 3
} cfi_spin_slot;

static inline size_t cfi_spin_event_index(int balls, int ball, int slot)
{
    return CFI_SLOTS_PER_BALL * (size_t)balls + CFI_SPIN_SLOTS * (size_t)ball + (size_t)slot;
}

/* The event functions of a state of this many balls, with spins or not. */
static inline size_t cfi_event_count(int balls, int spins)
{
    return spins ? cfi_spin_event_index(balls, balls, 0) : cfi_event_index(balls, 0);
}

#endif /* CAGEFREE_STATE_H */
