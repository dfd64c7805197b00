#!/bin/sh
# cli.sh CAGEFREE - black-box tests of the cagefree command-line driver.
#
# Each subcommand on the defaults must print its keys with finite numbers;
# a few outputs are checked against the formulas the public headers state
# (recomputed here in awk from the `params` listing, so a wrong unit
# conversion in the driver shows); bad input must give exit status 2,
# exactly one line on stderr and nothing on stdout; --help must exit 0.
# `simulate` runs for 0.05 s at most each time, so the whole file stays
# within seconds; its CSV is checked against its own summary and against
# the sample grid simulation.h promises, and its file against the rule that
# it appears complete or not at all. Requests too large to start are
# refused at once. Every command that writes a file (simulate, sweep,
# merge) is run against what may stand at its --out: a link, a FIFO, -, a
# directory, and as root device nodes made here with mknod and a small
# tmpfs that fills mid-run (skipped, with a line saying so, when not root).
set -u

suite=cli
# shellcheck source=tests/clilib.sh
. "$(dirname "$0")/clilib.sh"
include="$(dirname "$0")/../include/cagefree"

# param NAME: the SI value of a bearing parameter on the defaults.
param() { sed -n "s/^$1 = \([^ ]*\) .*/\1/p" "$tmp/params"; }

# setting NAME: the `value unit` the last run's params listing gives NAME,
# without the comment after it.
setting() { sed -n "s/^$1 = \([^#]*[^ #]\) *# .*/\1/p" "$tmp/out"; }

# keys_ok KEY...: each KEY printed once, with a finite number as its value.
keys_ok() {
    for key in "$@"; do
        [ "$(grep -c "^$key = " "$tmp/out")" -eq 1 ] || return 1
        is_number "$(value "$key")" || return 1
    done
}

# named KEY...: the last run's stdout mentions every KEY.
named() {
    for key in "$@"; do grep -qF "$key" "$tmp/out" || return 1; done
}

# listed NAME...: each NAME in the params listing once, with a finite number.
listed() {
    for name in "$@"; do
        [ "$(grep -c "^$name = " "$tmp/params")" -eq 1 ] || return 1
        is_number "$(param "$name")" || return 1
    done
}

# params_numeric: every value of the params listing is a finite number.
params_numeric() {
    while read -r _ _ v _; do is_number "$v" || return 1; done <"$tmp/params"
}

# keys_of COMMAND: the keys COMMAND must print with a number.
keys_of() {
    case $1 in
    geometry) echo "$geometry_keys" ;;
    frequencies) echo "$frequencies_keys" ;;
    collision) echo "$collision_keys" ;;
    stiffness) echo "$stiffness_keys" ;;
    simulate) echo "$simulate_keys" ;;
    esac
}

# --- every subcommand on the defaults ------------------------------------

geometry_keys="theta_h_deg theta_d_deg psi1_deg psi2_deg psi3_deg psi4_deg
    discrete_spacing_mm free_gap_mm"
frequencies_keys="ftf_hz bpfo_hz bpfi_hz bsf_hz ball_speed_mm_s recess_ball_speed_mm_s
    speed_difference_mm_s"
collision_keys="dv_m_s spin_rad_s time_constant k_bb_n_m1_5 delta_max_um t_star_us
    contact_time_us peak_force_n inner_ring_load_n"
stiffness_keys="k_inner_n_m1_5 k_outer_n_m1_5 k_edge_n_m1_5 k_edge_eq_n_m1_5
    k_conventional_n_m1_5 k_recess_n_m1_5"
simulate_keys="rms_ax_m_s2 rms_ay_m_s2 rms_az_m_s2 peak_ax_m_s2 peak_ay_m_s2 peak_az_m_s2
    collisions min_gap_mm first_collision_s collisions_per_s gap_spread_mm steps rejected_steps
    rhs_evals duration_s samples"
# The simulation options the issue names, which `params` must list.
sim_options="shaft_speed radial_load axial_load ring_mass damping friction slip_speed
    integrator step max_step rtol atol locate_events start_at_equilibrium
    ball_start first_ball_angle bunch_angle stop_time contact_model misalignment_x
    misalignment_y ring_tilts moment_x moment_y tilt_inertia
    centrifugal gyroscopic ball_model traction restitution gravity
    housing_mass housing_stiffness housing_damping sensor_frequency sensor_damping
    antialias_order antialias_cutoff sensor_noise sensor_seed step_limit"

run params
cp "$tmp/out" "$tmp/params"
check "params runs" ran_ok
# The parameter and option counts from the public headers, not from the driver.
names=$(($(grep -c 'CF_PARAM_[A-Z_]* = [0-9][0-9]*' "$include/bearing.h") +
    $(grep -c 'CF_SIM_[A-Z_]* = [0-9][0-9]*' "$include/simulation.h")))
check "params prints $names lines" [ "$(wc -l <"$tmp/params")" -eq "$names" ]
# A unit may have blanks in it (N s/m); the comment gives the range and
# what the setting is.
check "params lines are 'name = number unit  # range; meaning'" \
    [ "$(grep -Ecv '^[a-z_]+ = [^ ]+ [^ #]+( [^ #]+)* +# [^;]+; .+$' "$tmp/params")" -eq 0 ]
check "params names are distinct" \
    [ "$(cut -d' ' -f1 "$tmp/params" | sort -u | wc -l)" -eq "$names" ]
check "params values are numbers" params_numeric
# Table 1 of the paper: d_m = 46 mm, N = 10, printed with the fewest digits
# that read back (0.046, not 0.045999999999999999).
check "params pitch_diameter is Table 1's 46 mm" [ "$(param pitch_diameter)" = 0.046 ]
check "params ball_count is Table 1's 10" [ "$(param ball_count)" = 10 ]

# Printed with enough digits, every value reads back exactly: setting all of them to
# what params printed must change nothing.
set --
while read -r name _ v _; do set -- "$@" --set "$name=$v"; done <"$tmp/params"
run params "$@"
check "params round-trips through --set" cmp -s "$tmp/out" "$tmp/params"

run params --set damage_width=0.0001
check "params shows a --set value" [ "$(setting damage_width)" = "0.0001 m" ]

# shellcheck disable=SC2086
check "params lists the simulation options" listed $sim_options
# shellcheck disable=SC2086
n_sim=$(printf '%s\n' $sim_options | wc -l)
# shellcheck disable=SC2086
check "params lists the simulation options after the bearing, in simulation.h's order" \
    [ "$(tail -n "$n_sim" "$tmp/params" | cut -d' ' -f1 | tr '\n' ' ')" = \
    "$(printf '%s ' $sim_options)" ]
run params --set rtol=1e-8 --set integrator=0
check "params shows a --set simulation option" [ "$(setting rtol)" = "1e-08 1" ]
check "params shows --set integrator=0" [ "$(setting integrator)" = "0 1" ]

# not_in_err TEXT: the last run's stderr does not mention TEXT.
not_in_err() { ! grep -qF -- "$1" "$tmp/err"; }

# differs A B: files A and B are not the same.
differs() { ! cmp -s "$1" "$2"; }

# A bearing is made from all of its --set values at once, so their order never
# matters. The 209 bearing of Harris & Kotzalas (d_m 65 mm, D 12.7 mm, bore
# 45 mm, outer 85 mm) needs the larger outer ring before the larger pitch circle
# fits, which setting the values one at a time, pitch first, would refuse.
b209_pitch_first="--set pitch_diameter=0.065 --set ball_diameter=0.0127
    --set bore_diameter=0.045 --set outer_diameter=0.085"
b209_outer_first="--set outer_diameter=0.085 --set bore_diameter=0.045
    --set ball_diameter=0.0127 --set pitch_diameter=0.065"
# shellcheck disable=SC2086 # the --set lists are split on purpose
run params $b209_pitch_first
cp "$tmp/out" "$tmp/params209"
check "params of the 209 bearing, pitch diameter first" ran_ok
# shellcheck disable=SC2086
run params $b209_outer_first
check "the 209 bearing is the same in either order" cmp -s "$tmp/out" "$tmp/params209"
check "the 209 bearing's pitch diameter" [ "$(setting pitch_diameter)" = "0.065 m" ]
# shellcheck disable=SC2086
run simulate --duration 0.01 $b209_pitch_first
cp "$tmp/out" "$tmp/sim209"
check "simulate the 209 bearing" ran_ok
# shellcheck disable=SC2086
run simulate --duration 0.01 $b209_outer_first
check "its simulation does not depend on the order of --set" cmp -s "$tmp/out" "$tmp/sim209"
check "an infeasible bearing says what is allowed" \
    rejected "must be at least ball_diameter" geometry --set ball_count=100

# The start patterns of the balls: --start is --set ball_start, the group of
# a bunched start is centred on bunch_angle, an even one starts at
# first_ball_angle; each start changes the run.
run simulate --duration 0.01
cp "$tmp/out" "$tmp/sim_even"
run simulate --duration 0.01 --start bunched
cp "$tmp/out" "$tmp/sim_bunched"
check "simulate --start bunched" ran_ok
check "a bunched start differs from an even one" differs "$tmp/sim_bunched" "$tmp/sim_even"
run simulate --duration 0.01 --set ball_start=1
check "--start bunched is --set ball_start=1" cmp -s "$tmp/out" "$tmp/sim_bunched"
run simulate --duration 0.01 --set ball_start=1 --start even
check "the later of --set ball_start and --start wins" cmp -s "$tmp/out" "$tmp/sim_even"
run simulate --duration 0.01 --start bunched --set bunch_angle=4.5
check "a bunch centred elsewhere runs" ran_ok
check "bunch_angle moves the group" differs "$tmp/out" "$tmp/sim_bunched"
run simulate --duration 0.01 --set first_ball_angle=0.3
check "simulate with first_ball_angle" ran_ok
check "first_ball_angle turns the set" differs "$tmp/out" "$tmp/sim_even"
# A group of balls above the ring cannot carry the radial load along -y
# on the paper's fixed contact lines.
check "a bunch away from the load line has no equilibrium, and says so" \
    rejected "no equilibrium" simulate --duration 0.01 --start bunched --set bunch_angle=1.5708 \
    --set contact_model=1
check "--start takes even or bunched only" rejected --start simulate --start loose
check "ball_start is 0 or 1" rejected ball_start=2 simulate --set ball_start=2
check "first_ball_angle within two turns" rejected first_ball_angle=7 \
    simulate --set first_ball_angle=7

run geometry
check "geometry runs" ran_ok
# shellcheck disable=SC2086 # the key lists are split on purpose
check "geometry keys" keys_ok $geometry_keys
check "geometry discrete_failure is 0 or 1" grep -Eq '^discrete_failure = [01]$' "$tmp/out"
check "geometry critical_damage_width_mm is a number or none" \
    grep -Eq '^critical_damage_width_mm = (none|[0-9.]+(e-?[0-9]+)?)$' "$tmp/out"
theta_d=$(value theta_d_deg)
# Eq 2.1 as geometry.h states it: theta_h = L / r_c, r_c = (d_m + D_w cos a) / 2;
# 1e-12: a few roundings of 17-digit numbers in C and in awk.
r_c=$(calc "($(param pitch_diameter) + $(param ball_diameter) * cos($(param contact_angle))) / 2")
check "geometry theta_h_deg = L / r_c in degrees" \
    close "$(value theta_h_deg)" "$(calc "$(param recess_length) / $r_c * 45 / atan2(1, 1)")" 1e-12
check "geometry psi1..psi4 increase" \
    awk -v a="$(value psi1_deg)" -v b="$(value psi2_deg)" -v c="$(value psi3_deg)" \
    -v d="$(value psi4_deg)" 'BEGIN { exit !(a < b && b < c && c < d) }'

# Eq 2.3's test as geometry.h states it: failure when Delta Y' >= 2 Delta Y.
failure_ok() {
    awk -v s="$(value discrete_spacing_mm)" -v g="$(value free_gap_mm)" \
        -v f="$(value discrete_failure)" 'BEGIN { exit !(f == (s >= 2 * g)) }'
}
check "geometry discrete_failure follows eq 2.3" failure_ok
# The chord between evenly spaced centres less a diameter; 1e-12 as above.
check "geometry free_gap_mm = d_m sin(pi / N) - D_w" close "$(value free_gap_mm)" \
    "$(calc "1000 * ($(param pitch_diameter) * sin(4 * atan2(1, 1) / $(param ball_count)) - \
    $(param ball_diameter))")" 1e-12
run geometry --set ball_count=14 --set damage_width=0.001
check "geometry, 14 balls, w_d = 1 mm: discrete_failure follows eq 2.3" failure_ok
check "geometry, 14 balls, w_d = 1 mm: the criterion is met" \
    grep -q '^discrete_failure = 1$' "$tmp/out"
# Three balls leave a 30 mm gap; the widest damage the ball allows,
# w_d < (D_w - W) / 2, spans under 37 deg, a spacing under 15 mm.
run geometry --set ball_count=3
check "geometry, 3 balls: critical_damage_width_mm = none" \
    grep -q '^critical_damage_width_mm = none$' "$tmp/out"

run geometry --set damage_width=0.0001
check "geometry --set damage_width=0.0001 runs" ran_ok
check "geometry --set damage_width=0.0001 lowers theta_d_deg" \
    awk -v a="$(value theta_d_deg)" -v b="$theta_d" 'BEGIN { exit !(a < b) }'
# Eq 2.1 as geometry.h states it: theta_d = theta_h + 4 asin(w_d / (2 r_c));
# 1e-12 as above.
x=$(calc "0.0001 / (2 * $r_c)")
check "geometry theta_d_deg follows eq 2.1 for w_d = 0.1 mm" close "$(value theta_d_deg)" \
    "$(calc "$(value theta_h_deg) + 4 * atan2($x, sqrt(1 - $x * $x)) * 45 / atan2(1, 1)")" 1e-12

run frequencies
check "frequencies runs" ran_ok
# shellcheck disable=SC2086
check "frequencies keys" keys_ok $frequencies_keys
# Textbook FTF = (f_r / 2)(1 - gamma), gamma = D_w cos a / d_m, f_r = 1800/60 Hz:
# this checks the r/min conversion; 1e-12 as above.
gamma=$(calc "$(param ball_diameter) * cos($(param contact_angle)) / $(param pitch_diameter)")
check "frequencies ftf_hz at 1800 r/min" close "$(value ftf_hz)" "$(calc "15 * (1 - $gamma)")" 1e-12
# The difference cancels digits, so 1e-12 is taken of V_1, not of Delta V.
# Eq 2.2 reads the outline at its widest point, as the recess ball speed does
# at the centre when the outline is read at a point (outline_window 0; the
# default's mean over the contact is a little narrower there).
v1=$(value ball_speed_mm_s)
dv=$(value speed_difference_mm_s)
run frequencies --set outline_window=0
check "frequencies speed_difference = ball_speed - recess_ball_speed (eq 2.2)" \
    near "$dv" "$(calc "$v1 - $(value recess_ball_speed_mm_s)")" "$(calc "1e-12 * $v1")"
run frequencies
ftf=$(value ftf_hz)
bsf=$(value bsf_hz)
dv_mm_s=$(value speed_difference_mm_s)
run frequencies --rpm 3600
# The frequencies are linear in the shaft speed; 1e-12 as above.
check "frequencies --rpm 3600 doubles ftf_hz" close "$(value ftf_hz)" "$(calc "2 * $ftf")" 1e-12
run frequencies --rpm=3600
check "frequencies accepts --rpm=3600" close "$(value ftf_hz)" "$(calc "2 * $ftf")" 1e-12

run collision
check "collision runs" ran_ok
# shellcheck disable=SC2086
check "collision keys" keys_ok $collision_keys
check "collision state is a word" grep -Eq '^state = (none|hit|hit_unloaded)$' "$tmp/out"
# Eq 2.7: the paper prints C = 2.94; 0.0017 is half a unit of its last
# digit, 0.005, relative to 2.94.
check "collision time_constant is the paper's 2.94" close "$(value time_constant)" 2.94 0.0017
check "collision contact_time = 2 t_star (eq 2.7)" \
    close "$(value contact_time_us)" "$(calc "2 * $(value t_star_us)")" 1e-12
# Eq 2.5 as collision.h states it, for two balls of one material:
# E* = E / (2 (1 - nu^2)), K_bb = (4/3) E* sqrt(D_w / 4); 1e-12 as above.
e=$(param ball_elastic_modulus)
nu=$(param ball_poisson_ratio)
check "collision k_bb = (4/3) E* sqrt(D_w/4)" close "$(value k_bb_n_m1_5)" \
    "$(calc "4 / 3 * $e / (2 * (1 - $nu * $nu)) * sqrt($(param ball_diameter) / 4)")" 1e-12
# Eq 2.7 as collision.h states it: T_c = C delta* / Delta V (um / (m/s) = us).
dv=$(value dv_m_s)
check "collision contact_time = C delta* / dv (eq 2.7)" close "$(value contact_time_us)" \
    "$(calc "$(value time_constant) * $(value delta_max_um) / $dv")" 1e-12
# Energy balance of a lossless Hertz impact of two equal balls, reduced mass
# m / 2 with m = rho pi D_w^3 / 6: m dv^2 / 4 = (2/5) K_bb delta*^(5/2);
# 1e-12 as above.
d_w=$(param ball_diameter)
m=$(calc "$(param ball_density) * atan2(1, 1) * 4 / 6 * $d_w ^ 3")
check "collision delta_max from the energy balance" close "$(value delta_max_um)" \
    "$(calc "1e6 * (5 * $m * $dv ^ 2 / (8 * $(value k_bb_n_m1_5))) ^ 0.4")" 1e-12
check "collision peak_force = K_bb delta*^1.5" close "$(value peak_force_n)" \
    "$(calc "$(value k_bb_n_m1_5) * ($(value delta_max_um) * 1e-6) ^ 1.5")" 1e-12
check "collision default dv is the speed difference at 1800 r/min" \
    close "$(value dv_m_s)" "$(calc "$dv_mm_s / 1000")" 1e-12
check "collision spin is 2 pi bsf" close "$(value spin_rad_s)" "$(calc "8 * atan2(1, 1) * $bsf")" 1e-12
# Eq 2.9 as collision.h states it, from the printed force, delta* and spin:
# Q = f / mu - 2 I spin dv / (C delta* mu D_w), I = (2/5) m (D_w/2)^2,
# printed when compressive (state hit), else 0 (state hit_unloaded). The two
# terms cancel, so the 1e-12 is taken of their sum. impact_ok MU
impact_ok() {
    awk -v f="$(value peak_force_n)" -v w="$(value spin_rad_s)" -v v="$(value dv_m_s)" \
        -v c="$(value time_constant)" -v d="$(value delta_max_um)" -v mu="$1" \
        -v m="$m" -v dw="$d_w" -v q="$(value inner_ring_load_n)" -v s="$(value state)" 'BEGIN {
        a = f / mu; b = 2 * 0.4 * m * (dw / 2) ^ 2 * w * v / (c * d * 1e-6 * mu * dw)
        want = a > b ? a - b : 0
        e = q - want; if (e < 0) e = -e
        exit !(e <= 1e-12 * (a + b) && s == (a > b ? "hit" : "hit_unloaded")) }'
}
check "collision inner_ring_load_n and state follow eq 2.9" impact_ok 0.1
run collision --dv 5 --mu 0.2
check "collision --dv 5 --mu 0.2 loads the inner ring (eq 2.9)" impact_ok 0.2
check "collision --dv 5 --mu 0.2 is a hit" grep -q '^state = hit$' "$tmp/out"
run collision --dv 0
check "collision --dv 0: state none" grep -q '^state = none$' "$tmp/out"
run collision --dv -0.5 --mu 0.2
check "collision --dv -0.5: state none" grep -q '^state = none$' "$tmp/out"

run stiffness
check "stiffness runs" ran_ok
# shellcheck disable=SC2086
check "stiffness keys" keys_ok $stiffness_keys
# Eq 3.8's series rule as stiffness.h states it; 1e-12 as above.
check "stiffness k_conventional = series(k_inner, k_outer)" close "$(value k_conventional_n_m1_5)" \
    "$(calc "($(value k_inner_n_m1_5) ^ (-2/3) + $(value k_outer_n_m1_5) ^ (-2/3)) ^ (-3/2)")" 1e-12
check "stiffness k_recess = series(k_inner, k_edge_eq)" close "$(value k_recess_n_m1_5)" \
    "$(calc "($(value k_inner_n_m1_5) ^ (-2/3) + $(value k_edge_eq_n_m1_5) ^ (-2/3)) ^ (-3/2)")" 1e-12

# --- static --------------------------------------------------------------

static_keys="x_m y_m z_m tilt_x_rad tilt_y_rad max_load_n inner_contact_angle_deg
    outer_contact_angle_deg loaded_balls kxx_n_m kxy_n_m kxz_n_m kxrx_n_rad kxry_n_rad
    kyy_n_m kyz_n_m kyrx_n_rad kyry_n_rad kzz_n_m kzrx_n_rad kzry_n_rad krxrx_n_m_rad
    krxry_n_m_rad kryry_n_m_rad"
run static
check "static runs" ran_ok
# shellcheck disable=SC2086
check "static keys" keys_ok $static_keys
check "static: the ring sinks under the radial load along -y" close "$(calc "($(value y_m) < 0)")" 1 0
check "static: the tilts are held at 0 by default" [ "$(value tilt_x_rad)" = 0 ]
# The deep-groove bearing of the issue: a zero contact angle with clearance.
run static --set contact_angle=0 --set radial_clearance=7.5e-6
check "static: a deep-groove bearing with clearance has an equilibrium" ran_ok
check "static: its contact angles stay 0 under a radial load" [ "$(value inner_contact_angle_deg)" = 0 ]
run static --set ring_tilts=1 --set moment_x=5
check "static: a moment load tilts a free ring" close "$(calc "($(value tilt_x_rad) > 0)")" 1 0
run static --contact fixed_angle
check "static --contact fixed_angle keeps the nominal angle" \
    close "$(value inner_contact_angle_deg)" 15 1e-12
check "static: a bunch above the ring on fixed lines has no equilibrium" \
    rejected "no equilibrium" static --start bunched --set bunch_angle=1.5708 --contact fixed_angle
check "static: --contact takes groove or fixed_angle" rejected --contact static --contact loose
# At speed the centrifugal force parts the two contact lines (Jones; Harris).
run static --rpm 20000 --set centrifugal=1
check "static --rpm 20000 with centrifugal=1: the inner angle above the outer" \
    close "$(calc "($(value inner_contact_angle_deg) > $(value outer_contact_angle_deg))")" 1 0
outer_spun=$(value outer_contact_angle_deg)
# The friction that holds the gyroscopic moment turns the outer line further.
run static --rpm 20000 --set centrifugal=1 --set gyroscopic=1
check "static --rpm 20000 with gyroscopic=1: the outer angle below centrifugal=1's" \
    close "$(calc "($(value outer_contact_angle_deg) < $outer_spun)")" 1 0
check "static with gyroscopic=1 prints the whole unsymmetric matrix (25 entries)" \
    [ "$(grep -c '^k' "$tmp/out")" -eq 25 ] && [ -n "$(value kzy_n_m)" ]
check "centrifugal=1 needs the groove-centre model" rejected "need the groove-centre model" \
    static --set centrifugal=1 --contact fixed_angle
check "gyroscopic=1 needs the groove-centre model" rejected "need the groove-centre model" \
    static --set gyroscopic=1 --contact fixed_angle

# --- a recess outline from a table (--recess-table) ----------------------

# table FILE [AWK-BODY]: FILE with the header and the points an awk program
# prints from l = L/2 and b = W/2 of the defaults.
table() {
    awk -v l="$(calc "$(param recess_length) / 2")" -v b="$(calc "$(param recess_width) / 2")" \
        "BEGIN { print \"x_m,half_width_m\"; $2 }" >"$1"
}
# The ellipse at 1023 points to 17 digits, with x = 0 among them: eq 2.1's
# spacing and critical width read the widest point, which the table holds
# exactly, and nothing else geometry prints reads the outline.
table "$tmp/ellipse.csv" 'n = 1023; for (k = 0; k < n; k++) { u = (2 * k - (n - 1)) / (n - 1);
    printf "%.17g,%.17g\n", l * u, b * sqrt(1 - u * u) }'
run geometry
cp "$tmp/out" "$tmp/geometry0"
run geometry --recess-table "$tmp/ellipse.csv"
check "geometry of the sampled ellipse is the ellipse's" cmp -s "$tmp/out" "$tmp/geometry0"
run params --recess-table "$tmp/ellipse.csv"
check "--recess-table chooses recess_shape 3" [ "$(setting recess_shape)" = "3 1" ]
run params --recess-table "$tmp/ellipse.csv" --set recess_shape=0
check "a later --set recess_shape wins" [ "$(setting recess_shape)" = "0 1" ]
# A constant table (a rectangle, CR LF lines, no last newline) is the slot
# where the slot is flat: at the recess centre, where stiffness reads the edges
# (bitwise with the outline read at a point; the two means over the ball's
# contact round differently).
printf 'x_m,half_width_m\r\n%s,%s\r\n%s,%s' "$(calc "-$(param recess_length) / 2")" \
    "$(calc "$(param recess_width) / 2")" "$(calc "$(param recess_length) / 2")" \
    "$(calc "$(param recess_width) / 2")" >"$tmp/rectangle.csv"
run stiffness --set recess_shape=2 --set outline_window=0
cp "$tmp/out" "$tmp/stiffness_slot"
run stiffness --recess-table "$tmp/rectangle.csv" --set outline_window=0
check "stiffness of a rectangle is the slot's at the centre" cmp -s "$tmp/out" "$tmp/stiffness_slot"
run simulate --duration 0.01 --recess-table "$tmp/rectangle.csv"
# shellcheck disable=SC2086
check "simulate runs on a table" keys_ok $simulate_keys
table "$tmp/unsorted.csv" 'print -l ",0"; print "0," b; print "0," b; print l ",0"'
check "--recess-table x not increasing: its line" \
    rejected "unsorted.csv: line 4: value outside its allowed range: x must increase" \
    geometry --recess-table "$tmp/unsorted.csv"
table "$tmp/short.csv" 'print -0.9 * l ",0"; print l ",0"'
check "--recess-table not spanning the recess" rejected "short.csv: line 2: " \
    geometry --recess-table "$tmp/short.csv"
check "--recess-table not spanning a longer recess" rejected "span the recess" \
    geometry --recess-table "$tmp/ellipse.csv" --set recess_length=0.012
table "$tmp/wide.csv" 'print -l ",0"; print "0," 1.01 * b; print l ",0"'
check "--recess-table wider than the recess" rejected "line 3: " \
    geometry --recess-table "$tmp/wide.csv"
table "$tmp/nan.csv" 'print -l ",0"; print "0,nan"; print l ",0"'
check "--recess-table not a number" rejected "nan.csv: line 3: not a finite number" \
    geometry --recess-table "$tmp/nan.csv"
table "$tmp/one.csv" 'print -l ",0"'
check "--recess-table of one point" rejected "from 2 to 1024 points" \
    geometry --recess-table "$tmp/one.csv"
table "$tmp/many.csv" 'for (k = 0; k <= 1024; k++) print -l + 2 * l * k / 1024 ",0"'
check "--recess-table of too many points" rejected "line 1026: more points than" \
    geometry --recess-table "$tmp/many.csv"
printf 'x,w\n' >"$tmp/header.csv"
check "--recess-table with another header" rejected "line 1: expected the header" \
    geometry --recess-table "$tmp/header.csv"
check "--recess-table of a missing file" failed "no_such.csv" \
    geometry --recess-table "$tmp/no_such.csv"
check "--recess-table without its file" rejected "missing file name" geometry --recess-table
check "recess_shape=3 without a table" rejected "takes its points from --recess-table" \
    geometry --set recess_shape=3
check "merge takes no --recess-table" rejected "unknown option" \
    merge --out "$tmp/m.csv" --recess-table "$tmp/ellipse.csv"

# --- simulate ------------------------------------------------------------

csv_header="t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,ax_m_s2,ay_m_s2,az_m_s2"
csv="$tmp/csv"
mkdir "$csv"

# rows FILE: the lines of FILE after its settings and column names.
rows() { echo $(($(data "$1" | wc -l) - 1)); }

# rows_ok FILE FS: the header is the issue's, and every row holds 10 numbers
# with row k at t = k / FS, the grid simulation.h promises, compared exactly:
# the driver prints digits that read back as the same double, and awk's
# k / FS rounds as the library's does.
rows_ok() {
    [ "$(data "$1" | head -n 1)" = "$csv_header" ] &&
        data "$1" | awk -F, -v fs="$2" 'NR > 1 {
            if (NF != 10 || $1 != (NR - 2) / fs) bad = 1
            for (i = 1; i <= NF; i++)
                if ($i !~ /^-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/) bad = 1 }
            END { exit bad || NR < 2 }'
}

# summary_ok FILE: the printed RMS and peak of a_x, a_y, a_z recomputed from
# the CSV's columns 8-10; 1e-12: the same 17-digit values summed in the same
# order, leaving room for a few roundings in awk.
summary_ok() {
    data "$1" | awk -F, -v rx="$(value rms_ax_m_s2)" -v ry="$(value rms_ay_m_s2)" \
        -v rz="$(value rms_az_m_s2)" -v px="$(value peak_ax_m_s2)" \
        -v py="$(value peak_ay_m_s2)" -v pz="$(value peak_az_m_s2)" '
        function off(g, w) { d = g - w; if (d < 0) d = -d; return d > 1e-12 * w }
        NR > 1 { for (i = 0; i < 3; i++) { a = $(8 + i); s[i] += a * a
                 if (a < 0) a = -a; if (a > p[i]) p[i] = a } }
        END { n = NR - 1
              exit off(rx, sqrt(s[0] / n)) || off(ry, sqrt(s[1] / n)) ||
                   off(rz, sqrt(s[2] / n)) || off(px, p[0]) || off(py, p[1]) ||
                   off(pz, p[2]) }'
}

differ() { differs "$1" "$2"; }

run simulate --duration 0.02
cp "$tmp/out" "$tmp/sim"
check "simulate runs" ran_ok
# shellcheck disable=SC2086
check "simulate keys" keys_ok $simulate_keys
check "simulate duration_s is --duration" [ "$(value duration_s)" = 0.02 ]
# Stepper.h: sample k at t = k / fs, t_end included when on the grid:
# 0.02 s at the default 20000 Hz is k = 0..400.
check "simulate samples = duration fs + 1" [ "$(value samples)" -eq 401 ]

run simulate --duration 0.02 --out "$csv/a.csv"
check "simulate --out runs" ran_ok
check "simulate --out prints the summary it prints without" cmp -s "$tmp/out" "$tmp/sim"
check "simulate --out writes one row per sample" [ "$(rows "$csv/a.csv")" -eq "$(value samples)" ]
check "simulate --out rows are complete, on the grid t = k / fs" rows_ok "$csv/a.csv" 20000
check "simulate summary agrees with its CSV" summary_ok "$csv/a.csv"
check "simulate --out leaves no temporary file" no_tmp "$csv"
run simulate --duration 0.02 --out "$csv/b.csv"
check "simulate twice writes byte-identical CSV files" cmp -s "$csv/a.csv" "$csv/b.csv"
run simulate --duration 0.01 --fs 5000 --out "$csv/c.csv"
check "simulate --fs 5000: duration fs + 1 rows" [ "$(rows "$csv/c.csv")" -eq 51 ]
check "simulate --fs 5000 rows are on its grid" rows_ok "$csv/c.csv" 5000
# 10001 samples span three of the driver's 4096-sample chunks: none may be
# lost or repeated where one chunk ends and the next begins.
run simulate --duration 0.01 --fs 1e6 --out "$csv/c.csv"
check "simulate across chunks: duration fs + 1 samples" [ "$(value samples)" -eq 10001 ]
check "simulate across chunks: as many rows" [ "$(rows "$csv/c.csv")" -eq 10001 ]
check "simulate across chunks: rows on the grid" rows_ok "$csv/c.csv" 1e6

# measured_ok FILE COLUMNS KEY...: the header is the ring's columns then
# COLUMNS, every row as long, and each measure KEY printed once, the RMS of
# its column recomputed from the CSV (1e-12, as summary_ok).
measured_ok() {
    file=$1 columns=$2
    shift 2
    [ "$(data "$file" | head -n 1)" = "$csv_header,$columns" ] || return 1
    # shellcheck disable=SC2086
    keys_ok "$@" || return 1
    for key in "$@"; do
        column=${key#rms_}
        case $key in rms_*) ;; *) continue ;; esac
        data "$file" | awk -F, -v col="$column" -v want="$(value "$key")" '
            NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; width = NF; next }
            { if (NF != width) bad = 1; s += $c * $c }
            END { got = sqrt(s / (NR - 1)); d = got - want; if (d < 0) d = -d
                  exit bad || !c || d > 1e-12 * want }' || return 1
    done
}
run simulate --duration 0.02 --set housing_mass=5 --out "$csv/h.csv"
check "simulate with a housing runs" ran_ok
check "simulate with a housing: its columns and measures" measured_ok "$csv/h.csv" \
    "hx_m,hy_m,hax_m_s2,hay_m_s2" rms_hax_m_s2 rms_hay_m_s2 peak_hax_m_s2 peak_hay_m_s2
check "simulate with a housing has no sensor measure" [ -z "$(value rms_sensor_m_s2)" ]
run simulate --duration 0.02 --set sensor_noise=0.1 --out "$csv/s.csv"
check "simulate with a sensor: its column and measures" measured_ok "$csv/s.csv" \
    "sensor_m_s2" rms_sensor_m_s2 peak_sensor_m_s2
check "simulate with a sensor alone has no housing measure" [ -z "$(value rms_hay_m_s2)" ]
check "simulate without either has neither" sh -c "! grep -q 'hay\|sensor' '$tmp/sim'"
run simulate --duration 0.02 --set housing_mass=5 --set sensor_frequency=30000 \
    --set antialias_order=4 --out "$csv/hs.npy"
check "simulate with a housing and a sensor writes .npy" ran_ok

run simulate --duration 0.02 --integrator rk4
cp "$tmp/out" "$tmp/rk4"
check "simulate --integrator rk4 runs" ran_ok
# shellcheck disable=SC2086
check "simulate --integrator rk4 keys" keys_ok $simulate_keys
check "simulate rk4 rejects no step" [ "$(value rejected_steps)" -eq 0 ]
# A fixed step h covers the duration in no fewer than duration / h steps;
# 1e-12 for the rounding of the quotient.
check "simulate rk4 takes at least duration / step steps" \
    awk -v n="$(value steps)" -v h="$(param step)" 'BEGIN { exit !(n >= 0.02 / h * (1 - 1e-12)) }'
check "simulate rk4 and dopri5 differ" differ "$tmp/rk4" "$tmp/sim"
# --integrator and --set integrator= apply in command-line order.
run simulate --duration 0.02 --integrator rk4 --set integrator=1
check "simulate --set integrator=1 after --integrator rk4 wins" cmp -s "$tmp/out" "$tmp/sim"
run simulate --duration 0.02 --set integrator=1 --integrator rk4
check "simulate --integrator rk4 after --set integrator=1 wins" cmp -s "$tmp/out" "$tmp/rk4"
run simulate --duration 0.02 --integrator ros34pw2
cp "$tmp/out" "$tmp/ros"
check "simulate --integrator ros34pw2 runs" ran_ok
# shellcheck disable=SC2086
check "simulate --integrator ros34pw2 keys" keys_ok $simulate_keys
check "simulate ros34pw2 and dopri5 differ" differ "$tmp/ros" "$tmp/sim"
run simulate --duration 0.02 --set integrator=2
check "simulate --set integrator=2 is --integrator ros34pw2" cmp -s "$tmp/out" "$tmp/ros"

# --rpm R is shaft_speed = 2 pi R / 60 (simulation.h wants rad/s), computed here
# as the driver does, so the two runs must agree to the bit; the later of the
# two forms wins.
w3000=$(calc "8 * atan2(1, 1) * 3000 / 60")
run simulate --duration 0.01
cp "$tmp/out" "$tmp/sim1800"
run simulate --duration 0.01 --rpm 3000
cp "$tmp/out" "$tmp/sim3000"
check "simulate --rpm changes the result" differ "$tmp/sim3000" "$tmp/sim1800"
run simulate --duration 0.01 --set shaft_speed="$w3000"
check "simulate --rpm 3000 is --set shaft_speed=2 pi 3000/60" cmp -s "$tmp/out" "$tmp/sim3000"
run simulate --duration 0.01 --set shaft_speed="$w3000" --rpm 1800
check "simulate --rpm after --set shaft_speed wins" cmp -s "$tmp/out" "$tmp/sim1800"
run simulate --duration 0.01 --rpm 1800 --set shaft_speed="$w3000"
check "simulate --set shaft_speed after --rpm wins" cmp -s "$tmp/out" "$tmp/sim3000"

check "simulate bad --integrator word" rejected bogus simulate --integrator bogus
check "simulate --set rtol=-1, refused by the library" rejected rtol=-1 simulate --set rtol=-1
check "simulate --set integrator=3, refused by the library" \
    rejected integrator=3 simulate --set integrator=3
check "simulate --set unknown name" rejected nosuch simulate --set nosuch=1
check "simulate --duration 0" rejected --duration simulate --duration 0
check "simulate --fs -1" rejected --fs simulate --fs -1
check "simulate --out without a file name" rejected --out simulate --out ""
check "a simulation option where nothing is simulated" rejected rtol geometry --set rtol=1e-8
check "simulate --duration -1 --out writes nothing" \
    rejected --duration simulate --duration -1 --out "$csv/none.csv"
check "a rejected simulate leaves no file" [ ! -e "$csv/none.csv" ]
# Work bounded before it starts (bounds.h): a run over 1e5 simulated seconds
# or 1e9 samples is refused at once, naming the limit and the options.
check "simulate --duration 1e300 is refused at once, naming the limit" \
    at_once rejected "over the limit of 100000 s" simulate --duration 1e300 --out "$csv/big.csv"
check "simulate --duration 1e300 names the option to change" grep -qF "lower --duration" "$tmp/err"
check "a refused --duration leaves no file" [ ! -e "$csv/big.csv" ]
check "simulate of 10^10 samples is refused at once, naming the limit" \
    at_once rejected "10000000001 samples, over the limit of 1000000000" \
    simulate --fs 1e12 --duration 0.01
check "simulate of 10^10 samples names the options to change" \
    grep -qF "lower --duration or --fs" "$tmp/err"
check "one sample over the limit is refused" \
    at_once rejected "1000000001 samples" simulate --fs 1e9 --duration 1
check "a long duration at a low rate is refused for its time" \
    at_once rejected "--duration 200000" simulate --fs 1e-3 --duration 2e5
check "simulate --out into a missing directory" \
    failed "$tmp/nodir/x.csv" simulate --duration 0.01 --out "$tmp/nodir/x.csv"
check "simulate --out into a missing directory leaves nothing" [ ! -e "$tmp/nodir" ]

# A failing simulation: explicit RK4 is stable for h omega below 2.8 only.
# A 1e-4 kg ring on contacts of about 1e8 N/m (lib/sim/options.c's damping note)
# rings at about 1e6 rad/s, so a 1e-5 s step (h omega ~ 10), undamped, must
# blow up. Its events are not located: the steps cut at each contact's
# opening would be short enough to be stable, and the ring's chatter would
# then take some 1e-9 s a step instead of failing. The rows computed until
# then are kept, complete and on the grid.
failed_sim() {
    failed "at t = " simulate --duration 0.01 --integrator rk4 --set ring_mass=1e-4 \
        --set damping=0 --set step=1e-5 --set locate_events=0 --out "$csv/fail.csv" &&
        grep -Eq '^cagefree: simulate: .+ at t = [0-9.e-]+ s$' "$tmp/err"
}
check "a failing simulation: status 1, one line with the time reached" failed_sim
check "a failing simulation keeps its complete rows" rows_ok "$csv/fail.csv" 20000
check "a failing simulation stops before the end" [ "$(rows "$csv/fail.csv")" -lt 201 ]
check "a failing simulation leaves no temporary file" no_tmp "$csv"

# A run cut by the library's step limit (its CF_ESTOPPED, which the CLI once
# read as a signal) fails the same way: status 1, the limit named, the rows
# recorded until then kept. 100 steps of the default run cover some 8 ms.
limited_sim() {
    failed "stopped after step_limit steps" simulate --duration 0.05 --set step_limit=100 \
        --out "$csv/limited.csv" && grep -q " at t = " "$tmp/err"
}
check "a step-limited simulation: status 1, the limit named" limited_sim
check "a step-limited simulation keeps its complete rows" rows_ok "$csv/limited.csv" 20000
check "a step-limited simulation stops before the end" \
    [ "$(rows "$csv/limited.csv")" -gt 1 ] && [ "$(rows "$csv/limited.csv")" -lt 1001 ]

# A write error half-way (a file-size limit, its signal ignored so that the
# write fails with EFBIG instead) must leave an existing file as it was and
# keep the rows written, whole, in the file the message names.
if (ulimit -f 8) 2>/dev/null; then
    echo old >"$csv/d.csv"
    (
        ulimit -f 8
        trap '' XFSZ
        exec "$bin" simulate --duration 0.05 --out "$csv/d.csv"
    ) >"$tmp/out" 2>"$tmp/err"
    rc=$?
    io_failed() {
        [ "$rc" -eq 1 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
            grep -qF "$csv/d.csv" "$tmp/err"
    }
    check "a write error: status 1, one line naming the file" io_failed
    check "a write error keeps the existing file" [ "$(cat "$csv/d.csv")" = old ]
    kept=$(sed -n 's/.*; the whole rows written are kept in //p' "$tmp/err")
    check "a write error keeps its whole rows in the file it names" rows_ok "$kept" 20000
    rm -f "$kept"
    check "a write error leaves no other temporary file" no_tmp "$csv"
fi

# --- the samples as .npy, and at --precision -----------------------------

# npy_like NPY CSV: NPY is a .npy file numpy loads, of the CSV's columns by
# name and its rows, every value the same double (the CSV's shortest digits
# read back exactly); with CSV empty, only that NPY loads with whole rows.
npy_python=$(command -v /usr/bin/python3 || command -v python3)
npy_like() {
    "$npy_python" - "$1" "$2" <<'PY'
import sys
import numpy as np
a = np.load(sys.argv[1])
if sys.argv[2]:
    lines = [l for l in open(sys.argv[2]) if not l.startswith("#")]
    names = lines[0].strip().split(",")
    rows = [[float(x) for x in l.split(",")] for l in lines[1:]]
    ok = a.dtype.names == tuple(names) and a.shape == (len(rows),) and all(
        a[n][k] == r[i] for k, r in enumerate(rows) for i, n in enumerate(names))
else:
    ok = a.dtype.names[0] == "t_s" and a.shape[0] >= 1
sys.exit(0 if ok else 1)
PY
}
npy="$tmp/npy"
mkdir "$npy"
if ! "$npy_python" -c 'import numpy' 2>/dev/null; then
    echo "cli: SKIP: no numpy for the .npy checks"
else
    run simulate --duration 0.01 --out "$npy/r.npy"
    cp "$tmp/out" "$npy/summary_npy"
    run simulate --duration 0.01 --out "$npy/r.csv"
    check "simulate --out FILE.npy: the summary of --out FILE.csv" cmp -s "$tmp/out" "$npy/summary_npy"
    check "simulate --out FILE.npy: numpy.load gives the CSV's columns and values" \
        npy_like "$npy/r.npy" "$npy/r.csv"
    check "a .npy file's data start on a multiple of 64 bytes" \
        [ $(( $(od -An -tu2 -j8 -N2 "$npy/r.npy") + 10 )) -eq \
          $(( ($(od -An -tu2 -j8 -N2 "$npy/r.npy") + 10) / 64 * 64 )) ]
    failed "at t = " simulate --duration 0.01 --integrator rk4 --set ring_mass=1e-4 \
        --set damping=0 --set step=1e-5 --set locate_events=0 --out "$npy/fail.npy"
    check "a failing simulation keeps its whole rows in FILE.npy, the count in its header" \
        npy_like "$npy/fail.npy" ""
    check "a failing simulation's FILE.npy holds fewer rows than the run" \
        "$npy_python" -c "import numpy, sys; sys.exit(numpy.load(sys.argv[1]).shape[0] >= 201)" \
        "$npy/fail.npy"
fi
mkfifo "$npy/pipe.npy" 2>/dev/null &&
    check "--out a FIFO named .npy is refused: a .npy is written again at its end" \
        at_once rejected "must be a file, not a stream" simulate --duration 0.01 --out "$npy/pipe.npy"
check "sweep --out FILE.npy is refused: only samples are written as .npy" \
    rejected "only the samples" sweep --param damage_width --from 0 --to 1e-4 --steps 2 \
    --duration 0.01 --out "$npy/s.npy"
check "a refused .npy leaves no file" [ ! -e "$npy/s.npy" ]
run simulate --duration 0.01 --precision 6 --out "$npy/p6.csv"
check "simulate --precision 6: every number in at most 6 significant digits" \
    awk -F, '/^#/ { next } !seen++ { next } { for (i = 1; i <= NF; i++) { m = $i; sub(/[eE].*/, "", m);
        gsub(/[-.]/, "", m); sub(/^0+/, "", m); if (length(m) > 6) bad = 1 } }
        END { exit bad }' "$npy/p6.csv"
check "simulate --precision 6: the summary of full precision" cmp -s "$tmp/out" "$npy/summary_npy"
check "--precision 0 is refused" rejected "--precision" simulate --precision 0 --duration 0.01
check "--precision 18 is refused" rejected "--precision" simulate --precision 18 --duration 0.01

# --- where --out writes --------------------------------------------------

# Every command that writes a file, each as a short run whose file outgrows
# the 16 KiB file system below: simulate 0.01 s (201 rows, 40 kB), a sweep
# of 100 points of 2 ms (19 kB), and the merge of that sweep's file. Each
# first writes a regular file, the reference the other targets must get.
out="$tmp/where"
mkdir "$out" "$out/links" "$out/other" "$out/dir"
writers="simulate sweep merge" # merge joins the sweep's file: in this order
sweep100="sweep --param damage_width --from 0.0001 --to 0.0007 --steps 100 --duration 0.002"
# words COMMAND: the arguments of COMMAND's short run.
words() {
    case $1 in
    simulate) echo "simulate --duration 0.01" ;;
    sweep) echo "$sweep100" ;;
    merge) echo "merge $out/ref_sweep.csv" ;;
    esac
}
# The shell splits $(words ...) into arguments on purpose below.
# shellcheck disable=SC2046
for cmd in $writers; do
    run $(words "$cmd") --out "$out/ref_$cmd.csv"
    cp "$tmp/out" "$out/summary_$cmd"
    check "$cmd writes its reference file" ran_ok

    # A link into another directory: the file appears at the link's target
    # (missing at first, then a regular file replaced), the link stays.
    ln -s "../other/$cmd.csv" "$out/links/$cmd.csv"
    for round in missing regular; do
        run $(words "$cmd") --out "$out/links/$cmd.csv"
        check "$cmd --out a link to a $round file runs" ran_ok
        check "$cmd --out a link to a $round file: the link stays" [ -L "$out/links/$cmd.csv" ]
        check "$cmd --out a link to a $round file: the link's text stays" \
            [ "$(readlink "$out/links/$cmd.csv")" = "../other/$cmd.csv" ]
        check "$cmd --out a link to a $round file: the target gets the complete file" \
            cmp -s "$out/other/$cmd.csv" "$out/ref_$cmd.csv"
        check "$cmd --out a link: no temporary file beside it" no_tmp "$out/links"
        check "$cmd --out a link: no temporary file beside its target" no_tmp "$out/other"
    done

    # A FIFO with a reader is written as a stream and stays a FIFO. A
    # reader still waiting for a writer is let go by opening the FIFO
    # read-write, which never blocks; one whose FIFO was replaced, killed.
    mkfifo "$out/fifo"
    cat "$out/fifo" >"$out/got" &
    reader=$!
    at_once run $(words "$cmd") --out "$out/fifo"
    if [ -p "$out/fifo" ]; then : <>"$out/fifo"; else kill "$reader"; fi
    wait "$reader"
    check "$cmd --out a FIFO runs" ran_ok
    check "$cmd --out a FIFO: the reader gets the complete file" \
        cmp -s "$out/got" "$out/ref_$cmd.csv"
    check "$cmd --out a FIFO: it stays a FIFO" [ -p "$out/fifo" ]
    rm -f "$out/fifo" "$out/got"

    # - is stdout; the summary goes to stderr, so the two cannot mix.
    run $(words "$cmd") --out -
    check "$cmd --out -: status 0" [ "$rc" -eq 0 ]
    check "$cmd --out -: stdout is the file" cmp -s "$tmp/out" "$out/ref_$cmd.csv"
    check "$cmd --out -: stderr is the summary" cmp -s "$tmp/err" "$out/summary_$cmd"

    check "$cmd --out a directory is refused" \
        rejected "is a directory" $(words "$cmd") --out "$out/dir"
    check "$cmd --out a directory leaves it empty" [ -z "$(ls -A "$out/dir")" ]
done

# A socket is refused as a directory is (python3 makes one; make check
# needs it anyway).
if python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' \
    "$out/socket" 2>/dev/null; then
    check "--out a socket is refused" rejected "is a socket" simulate --duration 0.01 \
        --out "$out/socket"
    check "--out a socket leaves it a socket" [ -S "$out/socket" ]
else
    echo "cli: SKIP: no Unix socket could be made for the --out test"
fi

# The signals are caught only once the file is open, so a command waiting
# for a FIFO's reader ends at SIGTERM as any command does (timeout passes
# the signal on, and kills a command still waiting 5 s later).
mkfifo "$out/lonely"
timeout -s KILL 5 "$bin" simulate --duration 0.01 --out "$out/lonely" >"$tmp/out" 2>"$tmp/err" &
pid=$!
sleep 0.5
kill -s TERM "$pid"
{ wait "$pid"; } 2>/dev/null # without the shell's "Terminated"
rc=$?
check "SIGTERM ends a wait for a FIFO's reader" [ "$rc" -eq 143 ]
check "SIGTERM in a wait for a FIFO's reader leaves the FIFO" [ -p "$out/lonely" ]

# As root, nodes made with mknod here (never in the system's /dev): one
# like /dev/null discards the file, one like /dev/full fails as a full disk
# would; both stay the nodes they were. A block device (a loop device's
# numbers) is refused untouched.
if [ "$(id -u)" -ne 0 ]; then
    echo "cli: SKIP: not root, so no device nodes to write to"
elif ! mknod "$out/null" c 1 3 || ! mknod "$out/full" c 1 7 || ! mknod "$out/block" b 7 0
then
    echo "cli: SKIP: mknod is not permitted here"
else
    check "--out a block device is refused" rejected "is a block device" \
        simulate --duration 0.01 --out "$out/block"
    check "--out a block device leaves it a block device" [ -b "$out/block" ]
    # shellcheck disable=SC2046
    for cmd in $writers; do
        run $(words "$cmd") --out "$out/null"
        check "$cmd --out a null device: status 0, the summary" \
            cmp -s "$tmp/out" "$out/summary_$cmd"
        check "$cmd --out a null device: it stays a character device" [ -c "$out/null" ]
        check "$cmd --out a full device: status 1, one line" \
            failed "$out/full: No space left on device" $(words "$cmd") --out "$out/full"
        check "$cmd --out a full device: it stays a character device" [ -c "$out/full" ]
        check "$cmd --out a device: no temporary file" no_tmp "$out"
    done
fi

# A small file system filling during the run: an existing file stays as it
# was, and the whole rows that fit are kept in the file the message names,
# the first lines of the complete file.
small="$out/small"
mkdir "$small"
# prefix_ok KEPT FULL: KEPT is FULL's first lines, the header and a row at
# the least.
prefix_ok() {
    [ -f "$1" ] && [ "$(wc -l <"$1")" -ge 2 ] &&
        [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] &&
        head -c "$(wc -c <"$1")" "$2" | cmp -s - "$1"
}
if [ "$(id -u)" -ne 0 ]; then
    echo "cli: SKIP: not root, so no small file system to fill"
elif ! mount -t tmpfs -o size=16k cagefree-test "$small" 2>/dev/null; then
    echo "cli: SKIP: mounting a 16 KiB tmpfs is not permitted here"
else
    trap 'umount "$small"; rm -rf "$tmp"' EXIT INT TERM
    # shellcheck disable=SC2046
    for cmd in $writers; do
        echo old >"$small/$cmd.csv"
        check "$cmd filling a file system: status 1, one line naming the kept file" \
            failed "$small/$cmd.csv: No space left on device; the whole rows written are kept in" \
            $(words "$cmd") --out "$small/$cmd.csv"
        check "$cmd filling a file system keeps the existing file" \
            [ "$(cat "$small/$cmd.csv")" = old ]
        kept=$(sed -n 's/.* kept in //p' "$tmp/err")
        check "$cmd filling a file system: the kept file holds the first whole rows" \
            prefix_ok "$kept" "$out/ref_$cmd.csv"
        rm -f "$kept" "$small/$cmd.csv"
        check "$cmd filling a file system leaves no other temporary file" no_tmp "$small"
    done
    umount "$small"
    trap 'rm -rf "$tmp"' EXIT INT TERM
fi

# --- help and version ----------------------------------------------------

for args in --help -h "params --help" "geometry -h" "frequencies --help" "collision --help" \
    "stiffness -h" "simulate --help" "geometry --set damage_width=0.0001 --help"; do
    # shellcheck disable=SC2086
    run $args
    check "$args exits 0 with usage on stdout" help_ok
done
for cmd in geometry frequencies collision stiffness simulate; do
    run "$cmd" --help
    # shellcheck disable=SC2046 # the key list is split on purpose
    check "$cmd --help names every key" named $(keys_of "$cmd")
done
for cmd in $writers; do
    run "$cmd" --help
    check "$cmd --help states where --out writes" \
        named "symbolic link" FIFO "character device" "and - is stdout" "refused" \
        "kept in the temporary file"
done
for cmd in simulate sweep; do
    run "$cmd" --help
    check "$cmd --help states the bounds of a run" named "at most 1e5 s" "at most 1e9 samples"
done
run sweep --help
check "sweep --help states its memory bound" named "half the physical memory"
run geometry --help
check "geometry --help names its flag and its word" named discrete_failure critical_damage_width_mm
run collision --help
check "collision --help names the state and its words" named state none hit_unloaded
# `help` is --help, `help COMMAND` is COMMAND --help, and the list names
# every command with one line, each of which has its help.
run help
cp "$tmp/out" "$tmp/help"
check "help exits 0 with usage on stdout" help_ok
run --help
check "help is --help" cmp -s "$tmp/out" "$tmp/help"
commands=$(sed -n '/^commands:$/,/^$/s/^  \([a-z]*\)  *[^ ].*/\1/p' "$tmp/help")
check "help lists the commands, one line each" [ "$(echo "$commands" | wc -l)" -ge 10 ]
for cmd in $commands; do
    run help "$cmd"
    cp "$tmp/out" "$tmp/help_cmd"
    check "help $cmd exits 0 with usage on stdout" help_ok
    run "$cmd" --help
    check "help $cmd is $cmd --help" cmp -s "$tmp/out" "$tmp/help_cmd"
    # every option the help describes is in its usage, lines under 80 columns
    usage_names_options() {
        sed '/^$/q' "$tmp/help_cmd" >"$tmp/usage"
        for flag in $(sed -n 's/^  \(--[a-z-]*\).*/\1/p' "$tmp/help_cmd"); do
            grep -q -- "$flag" "$tmp/usage" || return 1
        done
        [ "$(awk 'length > 79' "$tmp/usage" | wc -l)" -eq 0 ]
    }
    check "help $cmd: its usage names every option it describes" usage_names_options
done
check "help of an unknown command" rejected "bogus: unknown command (see cagefree help)" help bogus
check "help of two commands" rejected "one command" help simulate sweep
check "an unknown option points to the command's help" \
    rejected "--bogus: unknown option (see cagefree help geometry)" geometry --bogus

run --version
major=$(sed -n 's/^#define CF_VERSION_MAJOR \([0-9]*\)$/\1/p' "$include/core.h")
check "--version starts with the header's major version" grep -q "^cagefree $major\." "$tmp/out"

# --- bad input -----------------------------------------------------------

check "no command" rejected "command"
check "unknown command" rejected bogus bogus
check "unknown option" rejected --bogus geometry --bogus
check "unexpected argument" rejected extra params extra
check "option without its value" rejected --rpm frequencies --rpm
check "value not a number" rejected abc frequencies --rpm abc
check "value with trailing junk" rejected 12x frequencies --rpm 12x
check "value overflows a double" rejected 1e999 frequencies --rpm 1e999
check "value underflows a double" rejected 1e-999 collision --dv 1e-999
check "value nan" rejected nan frequencies --rpm nan
check "negative speed, refused by the library" rejected --rpm frequencies --rpm -5
check "friction 0, refused by the library" rejected --mu collision --mu 0
check "--set without a value" rejected --set geometry --set
check "--set without =" rejected damage_width geometry --set damage_width
check "--set unknown name" rejected nosuch geometry --set nosuch=1
check "--set value not a number" rejected abc geometry --set damage_width=abc
check "--set empty value" rejected damage_width= geometry --set damage_width=
check "--set blank before the value" rejected damage_width stiffness --set "damage_width= 0.0001"
check "--set out of range" rejected damage_width=-1 geometry --set damage_width=-1
check "--set non-integer ball count" rejected ball_count=10.5 params --set ball_count=10.5
check "--set non-integer ball count: not whole, and the range" \
    rejected "ball_count=10.5: not a whole number (allowed: whole numbers in [3, " \
    params --set ball_count=10.5
check "--set infeasible bearing" rejected ball_count=100 collision --set ball_count=100
check "a newline in a value stays on one line" rejected nosuch geometry --set "$(printf 'nosuch\nx=1')"
check "bad --set after a good one" rejected bogus frequencies --set damage_width=0.0003 --set bogus=1

if [ -w /dev/full ]; then
    "$bin" params >/dev/full 2>"$tmp/err"
    rc=$?
    full_ok() { [ "$rc" -eq 1 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ]; }
    check "a full stdout gives status 1 and one line" full_ok
fi

# --- the settings in simulate's files, its events, its progress ----------

# The `# name = value unit` lines at the head of simulate's CSV are the
# params listing of the same settings, then the duration and the rate.
w3000=$(calc "8 * atan2(1, 1) * 3000 / 60")
run simulate --duration 0.01 --set shaft_speed="$w3000" --set damage_width=0.0003 \
    --out "$csv/settings.csv"
run params --set shaft_speed="$w3000" --set damage_width=0.0003
sed 's/ *#.*//' "$tmp/out" >"$tmp/want_settings"
printf 'duration_s = 0.01\nfs_hz = 20000\n' >>"$tmp/want_settings"
sed -n 's/^# \([a-z_]* = .*\)/\1/p' "$csv/settings.csv" >"$tmp/got_settings"
check "simulate's CSV starts with the run's settings as params lists them" \
    cmp -s "$tmp/got_settings" "$tmp/want_settings"
check "the settings come before the column names" \
    [ "$(grep -vn '^#' "$csv/settings.csv" | head -n 1)" = "$(grep -c '^#' "$csv/settings.csv" | \
        awk '{ print $1 + 1 }'):$csv_header" ]

# Events: each type by its name, one collision_start per collision counted,
# and the samples the same as without --events (the callback only writes).
run simulate --duration 0.02 --start bunched --out "$csv/no_events.csv"
cp "$tmp/out" "$tmp/sim_bunched02"
run simulate --duration 0.02 --start bunched --out "$csv/with_events.csv" \
    --events "$csv/events.csv"
check "simulate --events runs" ran_ok
check "simulate --events changes no sample" cmp -s "$csv/with_events.csv" "$csv/no_events.csv"
check "simulate --events changes no summary" cmp -s "$tmp/out" "$tmp/sim_bunched02"
event_rows() { data "$csv/events.csv" | awk -F, 'NR > 1'; }
check "the events' columns" [ "$(data "$csv/events.csv" | head -n 1)" = \
    "t_s,type,ball,other,speed_m_s,peak_force_n,duration_s" ]
check "every event type is a name of simulation.h's enum" \
    [ "$(event_rows | cut -d, -f2 | grep -Ecv '^(collision_start|collision_end|recess_enter|recess_leave)$')" -eq 0 ]
check "a collision_start per collision counted" \
    [ "$(event_rows | grep -c ',collision_start,')" -eq "$(value collisions)" ]
check "there are collisions and recess crossings to see" \
    [ "$(event_rows | grep -c ',collision_')" -gt 0 ] && [ "$(event_rows | grep -c ',recess_')" -gt 0 ]
fields_ok() {
    event_rows | awk -F, 'NF != 7 { bad = 1 }
        $2 == "collision_start" && ($4 == "" || $5 == "" || $6 != "" || $7 != "") { bad = 1 }
        $2 == "collision_end" && ($4 == "" || $5 != "" || $6 == "" || $7 == "") { bad = 1 }
        $2 ~ /^recess_/ && ($4 != "" || $5 != "" || $6 != "" || $7 != "") { bad = 1 }
        END { exit bad }'
}
check "each event has the fields its type has, the others empty" fields_ok
check "the events file starts with the run's settings" grep -q '^# bunch_angle = ' "$csv/events.csv"
check "--events and --out on one file is refused" \
    rejected "--out writes there too" simulate --duration 0.01 --out - --events -

# The dispersion measures: the first collision is the first collision_start
# event, the rate the collisions over the time; a run without collisions has
# -1 and 0.
run simulate --duration 0.02 --start bunched --events "$csv/events.csv"
first_event=$(event_rows | awk -F, '$2 == "collision_start" { print $1; exit }')
check "first_collision_s is the first collision_start's time" \
    [ "$(value first_collision_s)" = "$first_event" ]
check "collisions_per_s is collisions / duration_s" \
    close "$(value collisions_per_s)" "$(calc "$(value collisions) / $(value duration_s)")" 1e-15
check "a bunched start spreads the gaps" awk -v s="$(value gap_spread_mm)" 'BEGIN { exit !(s > 1) }'
run simulate --duration 0.02
check "no collision: first_collision_s = -1, collisions_per_s = 0" \
    [ "$(value first_collision_s)" = -1 ] && [ "$(value collisions_per_s)" = 0 ]

# --balls: one row per sample, beside --out's, each quantity a block of N
# columns; it changes neither the ring's samples nor the summary.
run simulate --duration 0.01 --set ball_count=14 --set damage_width=0.00059 --out "$csv/ring14.csv"
cp "$tmp/out" "$tmp/sim14"
run simulate --duration 0.01 --set ball_count=14 --set damage_width=0.00059 \
    --out "$csv/ring14b.csv" --balls "$csv/balls14.csv"
check "simulate --balls runs" ran_ok
check "simulate --balls changes no sample" cmp -s "$csv/ring14b.csv" "$csv/ring14.csv"
check "simulate --balls changes no summary" cmp -s "$tmp/out" "$tmp/sim14"
want_columns=$(awk 'BEGIN { printf "t_s"; n = split("angle_rad speed_m_s spin_rad_s gap_m load_n", q)
    for (i = 1; i <= n; i++) { u = q[i]; sub(/_/, " ", u); split(u, nu, " ")
        for (j = 0; j < 14; j++) printf ",%s_%d_%s", nu[1], j, nu[2] } }')
check "the balls' columns" [ "$(data "$csv/balls14.csv" | head -n 1)" = "$want_columns" ]
check "the balls' file starts with the run's settings" \
    grep -q '^# ball_count = 14 1$' "$csv/balls14.csv"
check "a balls row per sample, at the samples' times" \
    [ "$(data "$csv/balls14.csv" | cut -d, -f1)" = "$(data "$csv/ring14.csv" | cut -d, -f1)" ]
dm=$(param pitch_diameter)
dw=$(param ball_diameter)
# Ball j's gap from the angles of j and j+1: the chord between centres on the
# pitch circle less a diameter (simulation.h); 1e-12 m, awk's own roundings.
gaps_ok() {
    data "$csv/balls14.csv" | awk -F, -v dm="$dm" -v dw="$dw" -v n=14 'NR > 1 {
        for (j = 0; j < n; j++) {
            d = $(2 + (j + 1) % n) - $(2 + j); if (d < 0) d += 8 * atan2(1, 1)
            g = dm * sin(d / 2) - dw
            if ((g - $(2 + 3 * n + j)) ^ 2 > 1e-24) bad = 1
        } } END { exit bad }'
}
check "each ball's gap is the chord to the ball ahead less a diameter" gaps_ok
# The spin is the speed over the rolling radius: R on the groove, less on the
# recess edges, so speed / spin <= R, and = R for most balls. 1e-5: the spin
# model's balls roll on the outer race up to the slip a sticking contact
# keeps, 1e-6 (1 + surface speeds) m/s, some 8e-6 m/s of 1.7 m/s.
spins_ok() {
    data "$csv/balls14.csv" | awk -F, -v r="$(calc "$dw / 2")" -v n=14 'NR > 1 {
        for (j = 0; j < n; j++) { rho = $(2 + n + j) / $(2 + 2 * n + j)
            if (rho > r * (1 + 1e-5)) bad = 1; if (rho > r * (1 - 1e-5)) on++; else off++ } }
        END { exit bad || on <= off || off == 0 }'
}
check "spin = speed / rolling radius: R on the groove, less on the recess" spins_ok
loads_ok() {
    data "$csv/balls14.csv" | awk -F, 'NR > 1 { for (j = 0; j < 14; j++) if (!($(58 + j) >= 0)) bad = 1 }
        END { exit bad }'
}
check "every ball's load is a force >= 0" loads_ok
run simulate --duration 0.01 --balls -
check "simulate --balls -: the CSV on stdout, the summary on stderr" \
    [ "$rc" -eq 0 ] && [ "$(data "$tmp/out" | head -n 1 | cut -d, -f1-2)" = t_s,angle_0_rad ] && \
    grep -q '^gap_spread_mm = ' "$tmp/err"
check "--balls and --out on one file is refused" \
    rejected "--out writes there too" simulate --duration 0.01 --out - --balls -
check "--balls and --events on one file is refused" \
    rejected "--events writes there too: give the balls" simulate --duration 0.01 \
    --events "$csv/same.csv" --balls "$csv/same.csv"
check "--balls to a directory is refused" rejected "is a directory" \
    simulate --duration 0.01 --balls "$csv"
check "--balls refused: nothing written" [ ! -e "$csv/same.csv" ]

# The progress line: forced on for a file with --progress, it changes
# neither the file nor the summary, and ends at 100 %; --quiet wins.
run simulate --duration 0.05 --out "$csv/quiet.csv"
cp "$tmp/out" "$tmp/sim_quiet"
run simulate --duration 0.05 --out "$csv/progress.csv" --progress
check "simulate --progress: the file is the one without" cmp -s "$csv/progress.csv" "$csv/quiet.csv"
check "simulate --progress: the summary is the one without" cmp -s "$tmp/out" "$tmp/sim_quiet"
check "simulate --progress: the line reaches 100 %" \
    grep -q 'simulate: 100% (t = 0.05 of 0.05 s) in ' "$tmp/err"
check "simulate --progress: one line, ended" [ "$(wc -l <"$tmp/err")" -eq 1 ]
run simulate --duration 0.05 --progress --quiet
check "--quiet wins over --progress" ran_ok

# --- spectrum ------------------------------------------------------------

sp="$tmp/spectrum"
mkdir "$sp"
run frequencies
bpfo=$(value bpfo_hz)
ftf=$(value ftf_hz)
run frequencies --rpm 3000
bpfo3000=$(value bpfo_hz)
# signal FILE SECONDS AWK-EXPR [HEADER-LINES]: a CSV of t_s,ay_m_s2 at 20 kHz,
# ay the awk expression of t, after the header lines given.
signal() {
    awk -v n="$(calc "$2 * 20000")" -v pi="$(calc "4 * atan2(1, 1)")" -v h="${4-}" \
        -v bpfo="$bpfo" -v bpfo3000="$bpfo3000" "BEGIN {
        if (h != \"\") print h
        print \"t_s,ay_m_s2\"
        for (k = 0; k < n; k++) { t = k / 20000; printf \"%.17g,%.17g\\n\", t, $3 } }" >"$1"
}
# A tone of 3 m/s^2 at BPFO and one of 1 m/s^2 at 2 kHz, 1 s: bins of 1 Hz.
signal "$sp/tone.csv" 1 "3 * cos(2 * pi * bpfo * t) + cos(2 * pi * 2000 * t)"
run spectrum --in "$sp/tone.csv" --peaks 2
check "spectrum of a tone runs" ran_ok
check "spectrum: the bins are fs / n" [ "$(value resolution_hz)" = 1 ] && [ "$(value samples)" = 20000 ]
# Within one bin: the tolerance of a tone between bins (signal.h).
check "spectrum: the largest peak is the tone at BPFO, within one bin" \
    near "$(value peak1_hz)" "$bpfo" 1
check "spectrum: the peak's nearest defect frequency is BPFO itself" \
    [ "$(value peak1_nearest)" = bpfo ] && [ "$(value peak1_multiple)" = 1 ]
# Hann's scalloping loss is 1.42 dB at the worst (signal.h): 3 reads 2.54 to 3.
check "spectrum: the peak's amplitude is the tone's, less the window's scalloping" \
    awk -v a="$(value peak1_amplitude_m_s2)" 'BEGIN { exit !(a >= 2.54 && a <= 3 * (1 + 1e-9)) }'
check "spectrum: the second peak is the 2 kHz tone" near "$(value peak2_hz)" 2000 1
check "spectrum: the defect frequencies are those of frequencies" \
    [ "$(value bpfo_hz)" = "$bpfo" ] && [ "$(value ftf_hz)" = "$ftf" ]
run spectrum --in "$sp/tone.csv" --band 1000:3000 --peaks 1
check "spectrum --band keeps the peaks in the band" near "$(value peak1_hz)" 2000 1
# BPFO at 3000 r/min from the file's header: the shaft speed comes with the
# samples, and the command line overrides it.
signal "$sp/header.csv" 1 "3 * cos(2 * pi * bpfo3000 * t)" "# shaft_speed = $w3000 rad/s"
run spectrum --in "$sp/header.csv"
# 1e-15: awk's 2 pi 3000 / 60 and the driver's may part in the last bit.
check "spectrum takes the shaft speed of the file's header" \
    close "$(value bpfo_hz)" "$bpfo3000" 1e-15
check "spectrum: and finds its BPFO within one bin" near "$(value peak1_hz)" "$bpfo3000" 1
run spectrum --in "$sp/header.csv" --rpm 1800
check "spectrum --rpm overrides the header" [ "$(value bpfo_hz)" = "$bpfo" ]
run spectrum --in "$sp/header.csv" --set shaft_speed="$(calc "8 * atan2(1, 1) * 30")"
check "spectrum --set shaft_speed overrides the header" close "$(value bpfo_hz)" "$bpfo" 1e-15
# The envelope of a 3 kHz carrier modulated at BPFO by m = 0.5 reads 0.5 at
# BPFO (signal.h), less the scalloping as above.
signal "$sp/am.csv" 1 "(1 + 0.5 * cos(2 * pi * bpfo * t)) * cos(2 * pi * 3000 * t)"
run spectrum --in "$sp/am.csv" --envelope --band 2000:4000 --peaks 1 --out "$sp/env.csv"
check "spectrum --envelope finds the modulation at BPFO, within one bin" \
    near "$(value peak1_hz)" "$bpfo" 1
check "spectrum --envelope: its amplitude is the modulation depth" \
    awk -v a="$(value peak1_amplitude_m_s2)" 'BEGIN { exit !(a >= 0.42 && a <= 0.5 * (1 + 1e-6)) }'
check "spectrum --out: the header records the defect frequencies" \
    grep -qx "# bpfo_hz = $bpfo" "$sp/env.csv"
check "spectrum --out: a row per bin, n / 2 + 1" [ "$(rows "$sp/env.csv")" -eq 10001 ]
check "spectrum --out: its columns" \
    [ "$(data "$sp/env.csv" | head -n 1)" = "frequency_hz,amplitude_m_s2" ]
# A short run of simulate: the settings of its header give the speed.
run simulate --duration 0.2 --rpm 3000 --out "$sp/run.csv"
run spectrum --in "$sp/run.csv" --envelope
check "spectrum of simulate's CSV runs" ran_ok
check "spectrum of simulate's CSV: its speed is the run's" [ "$(value shaft_speed_rad_s)" = \
    "$(sed -n 's/^# shaft_speed = \([^ ]*\) .*/\1/p' "$sp/run.csv")" ]
check "spectrum of simulate's CSV: its rate and samples" \
    [ "$(value fs_hz)" = 20000 ] && [ "$(value samples)" = 4001 ]
check "spectrum of simulate's CSV: five peaks, each matched" \
    [ "$(value peaks)" = 5 ] && [ "$(grep -Ec '^peak[1-5]_nearest = (ftf|bpfo|bpfi|bsf)$' "$tmp/out")" -eq 5 ]
run spectrum --in - --column az_m_s2 <"$sp/run.csv"
check "spectrum --in - reads stdin" ran_ok
check "spectrum of a column absent" rejected "no column nosuch" spectrum --in "$sp/run.csv" --column nosuch
# Row 3 (line 5) at 3.2 sample intervals instead of 3.
awk -F, -v OFS=, 'NR == 5 { $1 = 0.00016 } { print }' "$sp/tone.csv" >"$sp/jitter.csv"
check "spectrum of rows off the grid" rejected "line 5: t_s is off the uniform grid" \
    spectrum --in "$sp/jitter.csv"
head -n 4 "$sp/tone.csv" >"$sp/short.csv"
check "spectrum of 3 samples" rejected "fewer than 4 samples" spectrum --in "$sp/short.csv"
check "spectrum --band 5:1" rejected "--band 5:1: expected LO:HI" spectrum --in "$sp/tone.csv" --band 5:1
check "spectrum of a missing file" failed "$sp/nosuch.csv" spectrum --in "$sp/nosuch.csv"
check "spectrum without --in" rejected "--in: required" spectrum

# --- ranges and hints ----------------------------------------------------

# Every range params lists is the one its refusal states: a value over the
# maximum is refused with "outside the allowed range (allowed: RANGE)".
range_refused() {
    sed -n 's/^\([a-z_]*\) = .*# \([^;]*\);.*/\1 \2/p' "$tmp/params" | while read -r name range; do
        max=$(printf '%s\n' "$range" | sed -n 's/.*, \([^]]*\)].*/\1/p')
        over=$(calc "2 * ($max) + 1")
        rejected "--set $name=$over: outside the allowed range (allowed: $range)" \
            params --set "$name=$over" || { echo "cli: $name: $(cat "$tmp/err")" >&2; return 1; }
    done
}
check "every range params lists is the one its refusal states" range_refused
check "a range below the minimum" rejected "damage_width=-1: outside the allowed range (allowed: [0, 0.1] m)" \
    geometry --set damage_width=-1
check "options of the driver's own state their range" \
    rejected "--duration 0: outside the allowed range (allowed: > 0 s)" simulate --duration 0
check "a count states that it is whole" \
    rejected "--steps 2.5: not a whole number (allowed: whole numbers in [1, 1000000000])" \
    sweep --param damage_width --from 0 --to 1 --steps 2.5 --out "$tmp/x.csv"
check "--rpm states the range of shaft_speed in r/min" \
    rejected "--rpm -5: outside the allowed range (allowed: [0, 954929.65" frequencies --rpm -5
check "--mu states its range" rejected "--mu 0: outside the allowed range (allowed: > 0)" \
    collision --mu 0
check "a word names the words allowed" \
    rejected "--integrator bogus: unknown word (allowed: rk4, dopri5, ros34pw2)" simulate --integrator bogus

# The mm hint: a length over its maximum whose thousandth is in range.
check "0.59 for damage_width hints at mm typed as m" \
    rejected "(allowed: [0, 0.1] m); hint: 0.59 looks like mm typed as m: 0.59 mm is 0.00059 m" \
    geometry --set damage_width=0.59
run geometry --set damage_width=0.00059
check "the value the hint gives is taken" ran_ok
check "no hint for a length whose thousandth is out of range too" \
    rejected "damage_width=200: outside" geometry --set damage_width=200
check "no hint for a length whose thousandth is out of range: none given" \
    not_in_err "hint"
check "no hint for a length below its minimum" rejected "damage_width=-1" geometry --set damage_width=-1
check "no hint below the minimum: none given" not_in_err "hint"

# The r/min hint: a shaft_speed of 1000 rad/s or more, whose reading as
# r/min is in range, typed with --set; a note before the run when it is
# accepted, part of the refusal when not.
run simulate --duration 0.001 --set shaft_speed=1800
note_ok() {
    [ "$rc" -eq 0 ] && [ -s "$tmp/out" ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
        grep -qF "cagefree: note: --set shaft_speed=1800: shaft_speed is in rad/s: 1800 rad/s is 17188.7 r/min; 1800 r/min is --rpm 1800" "$tmp/err"
}
check "--set shaft_speed=1800 runs, with a note naming --rpm on stderr" note_ok
run simulate --duration 0.001 --set shaft_speed=999
check "no note for 999 rad/s" ran_ok
run simulate --duration 0.001 --rpm 1800
check "no note for --rpm 1800" ran_ok
run simulate --duration 0.001 --set shaft_speed=1800 --rpm 1800
check "no note when a later --rpm sets the speed" ran_ok
check "an out-of-range shaft_speed read as r/min: the hint with the refusal" \
    rejected "shaft_speed=200000: outside the allowed range (allowed: [0, 100000] rad/s); hint: shaft_speed is in rad/s" \
    simulate --set shaft_speed=200000
check "no hint when the r/min reading is out of range too" \
    rejected "shaft_speed=7e6: outside" simulate --set shaft_speed=7e6
check "no hint when the r/min reading is out of range: none given" not_in_err "hint"

finish
