#!/bin/sh
# sweep.sh CAGEFREE - black-box tests of `cagefree sweep`, `cagefree merge`
# and of SIGINT and SIGTERM in the long-running commands.
#
# A sweep's rows must be the same bytes whatever --threads and --shard, and
# the merge of its shards the serial file; a point's row must hold what
# `simulate` prints for the same settings, and its dominant frequency the
# peak of a Hann-windowed DFT computed here in awk from simulate's CSV.
# Refused values and failed simulations are rows with the status of
# core.h, by name; bad command lines and bad part sets exit 2 with one stderr line
# and no file. A sweep or simulation stopped by a signal must leave a file
# of complete rows and no temporary file, with status 128 + the signal.
# Points simulate 0.02 s (0.2 s for the 0-1 test), so this stays within
# seconds; the signal tests wait a second each.
set -u

suite=sweep
# shellcheck source=tests/clilib.sh
. "$(dirname "$0")/clilib.sh"
dir="$tmp/files"
mkdir "$dir"


# The columns the issue asks for, after index, value, points and status.
measures="t_end_s,rms_ax_m_s2,rms_ay_m_s2,rms_az_m_s2,peak_ax_m_s2,peak_ay_m_s2,peak_az_m_s2"
measures="$measures,collisions,min_gap_mm,zero_one_k,dominant_hz"
measures="$measures,first_collision_s,collisions_per_s,gap_spread_mm"
fields=18

# column FILE NAME: the values of column NAME, one a row, by the header.
column() {
    awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
        { print $c }' "$1"
}

# cell FILE INDEX NAME: the value of column NAME in the row of point INDEX.
cell() {
    awk -F, -v index_="$2" -v name="$3" '
        NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
        $1 == index_ { print $c }' "$1"
}

rows() { echo $(($(wc -l <"$1") - 1)); }

# empty_measures FILE INDEX FROM: point INDEX's fields from FROM on are empty.
empty_measures() {
    awk -F, -v i="$2" -v from="$3" '$1 == i && NR > 1 {
        for (c = from; c <= NF; c++) if ($c != "") bad = 1; seen = 1 }
        END { exit bad || !seen }' "$1"
}

# complete FILE POINTS: every row has all its fields, status 0, every
# measure a number but zero_one_k (empty or a number), the points column
# POINTS, and the indices increase; complete_with FILE POINTS FIELDS: of
# a file of FIELDS fields.
complete() { complete_with "$1" "$2" "$fields"; }
complete_with() {
    awk -F, -v n="$3" -v k="$2" '
        function num(s) { return s ~ /^-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
        NR > 1 { if (NF != n || $3 != k || $4 != 0 || $1 <= last && NR > 2) bad = 1
                 last = $1
                 for (i = 5; i <= NF; i++) if (!num($i) && !(i == 14 && $i == "")) bad = 1 }
        END { exit bad }' "$1"
}

# --- a serial sweep: its rows, points and values ------------------------

# 7 points of w_d from 0.1 mm to 0.7 mm: the paper's range of damage widths.
sweep7() {
    run sweep --param damage_width --from 0.0001 --to 0.0007 --steps 7 --duration 0.02 "$@"
}

sweep7 --out "$dir/serial.csv"
check "sweep runs" ran_ok
check "sweep prints points = 7" [ "$(value points)" = 7 ]
check "sweep prints failed_points = 0" [ "$(value failed_points)" = 0 ]
header="index,damage_width,points,status,$measures"
check "sweep header" [ "$(head -n 1 "$dir/serial.csv")" = "$header" ]
check "sweep writes 7 rows" [ "$(rows "$dir/serial.csv")" -eq 7 ]
check "sweep rows are complete, in index order" complete "$dir/serial.csv" 7
check "sweep indices are 0..6" \
    [ "$(column "$dir/serial.csv" index | tr '\n' ' ')" = "0 1 2 3 4 5 6 " ]
# A + i (B - A) / (K - 1) in awk's doubles rounds as the driver's C does, and
# the printed value reads back as the same double, so they compare exactly;
# the last point is B itself.
values_ok() {
    awk -F, -v a="$2" -v b="$3" -v k="$4" 'NR > 1 {
        i = $1; want = (i == k - 1) ? b : a + i * (b - a) / (k - 1)
        if ($2 + 0 != want) bad = 1 } END { exit bad }' "$1"
}
check "sweep values are A + i (B - A) / (K - 1)" values_ok "$dir/serial.csv" 0.0001 0.0007 7
check "sweep ends at B exactly" [ "$(cell "$dir/serial.csv" 6 damage_width)" = 0.0007 ]
check "sweep leaves no temporary file" no_tmp "$dir"
# 0.02 s is under 99 shaft periods at 1800 r/min: no 0-1 test.
check "a short point has an empty zero_one_k" \
    [ "$(column "$dir/serial.csv" zero_one_k | sort -u)" = "" ]

run sweep --param damage_width --from 0.0005 --to 0.0001 --steps 3 --duration 0.02 \
    --out "$dir/down.csv"
check "a descending sweep's values follow the formula" values_ok "$dir/down.csv" 0.0005 0.0001 3
run sweep --param damage_width --from 0.0003 --to 0.0009 --steps 1 --duration 0.02 \
    --out "$dir/one.csv"
check "--steps 1 is the point A alone" [ "$(column "$dir/one.csv" damage_width)" = 0.0003 ]

# --- threads and shards change nothing ----------------------------------

sweep7 --threads 3 --out "$dir/threads.csv"
check "sweep --threads 3 runs" ran_ok
check "sweep --threads 3 writes the serial file" cmp -s "$dir/threads.csv" "$dir/serial.csv"
sweep7 --threads 8 --out "$dir/threads8.csv"
check "more threads than points writes the serial file" cmp -s "$dir/threads8.csv" "$dir/serial.csv"

# The progress line, forced on: the same file, a line that ends at 100 %.
sweep7 --threads 2 --progress --out "$dir/progress.csv"
check "sweep --progress writes the serial file" cmp -s "$dir/progress.csv" "$dir/serial.csv"
check "sweep --progress: the line reaches every point" \
    grep -q 'sweep: 100% (7 of 7 points) in ' "$tmp/err"
sweep7 --progress --quiet --out "$dir/quiet.csv"
check "sweep --quiet wins over --progress" ran_ok

for i in 0 1 2; do
    sweep7 --threads 2 --shard "$i/3" --out "$dir/part$i.csv"
    check "shard $i/3 runs" ran_ok
    # The serial file's header and its rows i mod 3 = I, byte for byte.
    awk -F, -v i="$i" 'NR == 1 || ($1 % 3) == i' "$dir/serial.csv" >"$dir/want$i.csv"
    check "shard $i/3 holds the serial rows i mod 3 = $i" \
        cmp -s "$dir/part$i.csv" "$dir/want$i.csv"
done
check "shard 2/3 prints its own point count" [ "$(value points)" = 2 ]
run merge --out "$dir/merged.csv" "$dir/part2.csv" "$dir/part0.csv" "$dir/part1.csv"
check "merge runs" ran_ok
check "merge of the shards, in any order, is the serial file" \
    cmp -s "$dir/merged.csv" "$dir/serial.csv"
check "merge prints points = 7" [ "$(value points)" = 7 ]
check "merge prints failed_points = 0" [ "$(value failed_points)" = 0 ]
check "merge leaves no temporary file" no_tmp "$dir"
run merge --out "$dir/merged1.csv" "$dir/serial.csv"
check "merge of the serial file alone is the serial file" \
    cmp -s "$dir/merged1.csv" "$dir/serial.csv"
run merge --out "$dir/dash.csv" -- "$dir/part0.csv" "$dir/part1.csv" "$dir/part2.csv"
check "merge takes its parts after --" cmp -s "$dir/dash.csv" "$dir/serial.csv"

# Shard 8 of 9 has no point of seven: a valid file of the header alone.
sweep7 --shard 8/9 --out "$dir/empty.csv"
check "a shard without points runs" ran_ok
check "a shard without points writes the header alone" [ "$(rows "$dir/empty.csv")" -eq 0 ]
check "a shard without points prints points = 0" [ "$(value points)" = 0 ]
run merge --out "$dir/merged2.csv" "$dir/part0.csv" "$dir/empty.csv" "$dir/part1.csv" \
    "$dir/part2.csv"
check "merge takes an empty shard" cmp -s "$dir/merged2.csv" "$dir/serial.csv"

# --- a point is the simulation it names ---------------------------------

# Point 3 of the serial sweep simulated alone: the same recorder sums the
# same samples, so the printed numbers are the same strings, the gap in mm
# in both.
v3=$(cell "$dir/serial.csv" 3 damage_width)
run simulate --duration 0.02 --set damage_width="$v3" --out "$dir/sim3.csv"
cp "$tmp/out" "$tmp/sim3"
# same_as_simulate FILE INDEX SUMMARY: point INDEX's row of FILE holds the
# numbers of simulate's SUMMARY.
same_as_simulate() {
    for key in rms_ax_m_s2 rms_ay_m_s2 rms_az_m_s2 peak_ax_m_s2 peak_ay_m_s2 peak_az_m_s2 \
        collisions min_gap_mm first_collision_s collisions_per_s gap_spread_mm; do
        [ "$(cell "$1" "$2" $key)" = "$(sed -n "s/^$key = //p" "$3")" ] || return 1
    done
}
check "a point's row is simulate's summary for its value" \
    same_as_simulate "$dir/serial.csv" 3 "$tmp/sim3"
check "a point's t_end_s is its duration" [ "$(cell "$dir/serial.csv" 3 t_end_s)" = 0.02 ]

# Every point has the command line's recess table (a rectangle of the
# default recess): point 1 is simulate with the table, and a recess length
# the table does not span is refused (CF_EINFEASIBLE).
printf 'x_m,half_width_m\n-0.00575,0.00175\n0.00575,0.00175\n' >"$dir/rectangle.csv"
run sweep --param recess_length --from 0.011 --to 0.0115 --steps 2 --duration 0.02 \
    --recess-table "$dir/rectangle.csv" --out "$dir/table.csv"
run simulate --duration 0.02 --recess-table "$dir/rectangle.csv"
cp "$tmp/out" "$tmp/sim_table"
check "a point's row has the command line's recess table" \
    same_as_simulate "$dir/table.csv" 1 "$tmp/sim_table"
check "a point the table does not fit is refused" \
    [ "$(cell "$dir/table.csv" 0 status)" = CF_EINFEASIBLE ]

# A simulation option: point 1 of shaft_speed 150..250 rad/s is
# `simulate --set shaft_speed=200`, and the swept value wins over --rpm.
run sweep --param shaft_speed --from 150 --to 250 --steps 3 --duration 0.02 --rpm 5000 \
    --out "$dir/speed.csv"
run simulate --duration 0.02 --set shaft_speed=200
check "a swept simulation option is simulate's --set of it" \
    [ "$(cell "$dir/speed.csv" 1 rms_ay_m_s2)" = "$(value rms_ay_m_s2)" ]

# The dominant frequency: a_y of simulate's CSV (column 9, or COLUMN) less its mean,
# Hann window w_j = (1 - cos(2 pi j / n)) / 2, DFT magnitude at every bin
# k = 1 .. n/2. The sweep's frequency must be a bin, k fs / n, whose
# magnitude is the largest; 1e-9 for a near tie: the FFT and this direct
# sum differ by roundings of order n eps log n, under 1e-12 here.
dominant_ok() { # dominant_ok CSV FREQUENCY [COLUMN]
    data "$1" | awk -F, -v f="$2" -v c="${3:-9}" -v fs=20000 'NR > 1 { a[n++] = $c; s += $c }
        END {
            pi = atan2(0, -1); m = s / n
            for (j = 0; j < n; j++) x[j] = (a[j] - m) * (1 - cos(2 * pi * j / n)) / 2
            for (k = 1; k <= int(n / 2); k++) {
                re = 0; im = 0
                for (j = 0; j < n; j++) { re += x[j] * cos(2 * pi * j * k / n)
                                          im -= x[j] * sin(2 * pi * j * k / n) }
                mag[k] = sqrt(re * re + im * im); if (mag[k] > best) best = mag[k] }
            k = f * n / fs; r = int(k + 0.5)
            exit !(r >= 1 && r <= n / 2 && (k - r < 1e-9 && r - k < 1e-9) &&
                   mag[r] >= best * (1 - 1e-9)) }'
}
check "dominant_hz is the largest peak of the Hann spectrum of a_y" \
    dominant_ok "$dir/sim3.csv" "$(cell "$dir/serial.csv" 3 dominant_hz)"

# --- the housing and the sensor -----------------------------------------

# With a housing and a sensor, each row gains their measures after the
# ring's, and point 1 holds simulate's summary of them (the same strings)
# and the dominant frequencies of simulate's hax, hay and sensor columns
# (12, 13 and 15 of its CSV with both).
measured="rms_hax_m_s2,rms_hay_m_s2,peak_hax_m_s2,peak_hay_m_s2,dominant_hax_hz"
measured="$measured,dominant_hay_hz,rms_sensor_m_s2,peak_sensor_m_s2,dominant_sensor_hz"
rig="--set housing_mass=5 --set sensor_frequency=3000 --set antialias_order=4"
rig="$rig --set sensor_noise=0.5 --set sensor_seed=3"
# shellcheck disable=SC2086 # $rig is split on purpose
sweep_rig() {
    run sweep --param damage_width --from 0.0001 --to 0.0003 --steps 2 --duration 0.02 \
        $rig "$@"
}
sweep_rig --out "$dir/rig.csv"
check "a sweep with a housing and a sensor runs" complete_with "$dir/rig.csv" 2 27
check "its header adds the housing's and the sensor's measures" \
    [ "$(head -n 1 "$dir/rig.csv")" = "$header,$measured" ]
v1=$(cell "$dir/rig.csv" 1 damage_width)
# shellcheck disable=SC2086
run simulate --duration 0.02 $rig --set damage_width="$v1" --out "$dir/rig1.csv"
cp "$tmp/out" "$tmp/rig1"
same_measured() { # same_measured FILE INDEX SUMMARY
    for key in rms_hax_m_s2 rms_hay_m_s2 peak_hax_m_s2 peak_hay_m_s2 rms_sensor_m_s2 \
        peak_sensor_m_s2; do
        [ "$(cell "$1" "$2" $key)" = "$(sed -n "s/^$key = //p" "$3")" ] || return 1
    done
}
check "a point's measured columns are simulate's summary" same_measured "$dir/rig.csv" 1 "$tmp/rig1"
check "and its ring's columns too" same_as_simulate "$dir/rig.csv" 1 "$tmp/rig1"
check "dominant_hax_hz is the largest peak of hax's spectrum" \
    dominant_ok "$dir/rig1.csv" "$(cell "$dir/rig.csv" 1 dominant_hax_hz)" 13
check "dominant_hay_hz is the largest peak of hay's spectrum" \
    dominant_ok "$dir/rig1.csv" "$(cell "$dir/rig.csv" 1 dominant_hay_hz)" 14
check "dominant_sensor_hz is the largest peak of the sensor's spectrum" \
    dominant_ok "$dir/rig1.csv" "$(cell "$dir/rig.csv" 1 dominant_sensor_hz)" 15
for i in 0 1; do
    sweep_rig --shard "$i/2" --out "$dir/rig_part$i.csv"
done
run merge --out "$dir/rig_merged.csv" "$dir/rig_part1.csv" "$dir/rig_part0.csv"
check "merge takes the measured rows" ran_ok
check "a measured sweep's shards merge into its serial file, byte for byte" \
    cmp -s "$dir/rig_merged.csv" "$dir/rig.csv"

# housing_mass varied from 0: the sweep has the housing's columns (no
# sensor's), empty at the rigid point 0, whose ring measures are simulate's
# without a housing; a name that cannot turn the housing on adds nothing.
run sweep --param housing_mass --from 0 --to 5 --steps 2 --duration 0.02 --out "$dir/hm.csv"
check "a swept housing_mass gives the housing's columns" \
    [ "$(head -n 1 "$dir/hm.csv")" = \
      "index,housing_mass,points,status,$measures,$(echo "$measured" | cut -d, -f1-6)" ]
check "the rigid point has them empty" empty_measures "$dir/hm.csv" 0 19
check "the heavy point has them" [ -n "$(cell "$dir/hm.csv" 1 dominant_hay_hz)" ]
run simulate --duration 0.02
check "the rigid point's ring is simulate's without a housing" \
    same_as_simulate "$dir/hm.csv" 0 "$tmp/out"
run sweep --param housing_stiffness --from 1e7 --to 5e7 --steps 2 --duration 0.02 \
    --set sensor_damping=0.1 --out "$dir/hk.csv"
check "without a housing or a sensor the header is the ring's" \
    [ "$(head -n 1 "$dir/hk.csv")" = "index,housing_stiffness,points,status,$measures" ]
check "and its rows have the ring's fields" complete "$dir/hk.csv" 2

# The 0-1 test needs 100 points of the section at the shaft period: at
# 30000 r/min (T = 2 ms), 0.2 s gives 101, 0.19 s gives 96.
zero_one() {
    run sweep --param damage_width --from 0.0001 --to 0.0001 --steps 1 --rpm 30000 \
        --duration "$1" --out "$dir/k.csv"
    column "$dir/k.csv" zero_one_k
}
k=$(zero_one 0.2)
check "100 section points give a K in [-1, 1]" \
    awk -v k="$k" 'BEGIN { exit !(k != "" && k >= -1 && k <= 1) }'
check "96 section points give no K" [ "$(zero_one 0.19)" = "" ]

# --- failing points are rows --------------------------------------------

# Ball counts 13 to 16 in halves: 13.5, 14.5, 15.5 are not integers (CF_EDOM,
# bearing.h); 16 balls of 9.525 mm do not fit on the 46 mm pitch circle
# (46 sin(pi / 16) = 8.97 mm < D_w: CF_EINFEASIBLE); 13, 14, 15 fit.
run sweep --param ball_count --from 13 --to 16 --steps 7 --duration 0.02 --out "$dir/balls.csv"
check "a sweep with refused values exits 0" ran_ok
check "it counts the refused points" [ "$(value failed_points)" = 4 ]
check "each refused point is a row" [ "$(rows "$dir/balls.csv")" -eq 7 ]
want="0 CF_EDOM 0 CF_EDOM 0 CF_EDOM CF_EINFEASIBLE "
check "a refused value's row has the library's status" \
    [ "$(column "$dir/balls.csv" status | tr '\n' ' ')" = "$want" ]
run merge --out "$dir/balls_merged.csv" "$dir/balls.csv"
check "merge counts the rows with a named status as failed" [ "$(value failed_points)" = 4 ]
check "a refused value's row has no measures" empty_measures "$dir/balls.csv" 6 5
check "a refused value's row has all its fields" \
    [ "$(awk -F, 'NR == 8 { print NF }' "$dir/balls.csv")" -eq "$fields" ]

# An end out of range: a note before the work, with the range and the mm
# hint; its points are rows named CF_EDOM.
run sweep --param damage_width --from 0 --to 0.59 --steps 3 --duration 0.01 --out "$dir/mm.csv"
note_ok() {
    [ "$rc" -eq 0 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] &&
        grep -qF "cagefree: note: --to 0.59: outside the allowed range of damage_width (allowed: [0, 0.1] m): its points fail; hint: 0.59 looks like mm typed as m: 0.59 mm is 0.00059 m" "$tmp/err"
}
check "a sweep to 0.59 m of damage_width: a note with the range and the hint" note_ok
check "its points out of range are CF_EDOM" \
    [ "$(column "$dir/mm.csv" status | tr '\n' ' ')" = "0 CF_EDOM CF_EDOM " ]

# RK4 is stable for h omega < 2.8 only: a 1e-4 kg ring on contacts of about
# 1e8 N/m rings at about 1e6 rad/s, so a 1e-5 s step, undamped, must blow
# up, its events not located (cli.sh's failing simulation says why); 1 kg is
# the default ring.
run sweep --param ring_mass --from 1e-4 --to 1 --steps 2 --integrator rk4 --set damping=0 \
    --set step=1e-5 --set locate_events=0 --duration 0.01 --out "$dir/blowup.csv"
failed_run_ok() {
    s=$(cell "$dir/blowup.csv" 0 status)
    t=$(cell "$dir/blowup.csv" 0 t_end_s)
    { [ "$s" = CF_ENONFINITE ] || [ "$s" = CF_ESTEPSIZE ]; } &&
        awk -v t="$t" 'BEGIN { exit !(t != "" && t >= 0 && t < 0.01) }'
}
check "a failed simulation's row: its status and the time reached" failed_run_ok
check "a failed simulation's row has no other measure" empty_measures "$dir/blowup.csv" 0 6
check "the next point runs" [ "$(cell "$dir/blowup.csv" 1 status)" = 0 ]

# A step limit that a point's run reaches marks the point CF_ESTOPPED (the
# library's stop; a signal would abandon the sweep instead), and the next
# point runs: 0.1 s of the default run takes some 1200 steps, some 120 in
# each call of the CLI's (0.01 s), more than 50 and fewer than 10^6.
run sweep --param step_limit --from 50 --to 1000000 --steps 2 --duration 0.1 \
    --out "$dir/limited.csv"
check "a point stopped at the step limit is CF_ESTOPPED, the next runs" \
    [ "$(column "$dir/limited.csv" status | tr '\n' ' ')" = "CF_ESTOPPED 0 " ]

# --- a grid of two names -------------------------------------------------

# damage_width in 2 steps by shaft_speed in 3 (rad/s: 600, 1200, 1800 r/min):
# point i has damage_width's step i / 3 and shaft_speed's i mod 3, the last
# name fastest.
grid="--param damage_width --from 0.0001 --to 0.0006 --steps 2
    --param shaft_speed --from 62.83185307179586 --to 188.49555921538757 --steps 3
    --duration 0.02"
g="$dir/grid"
mkdir "$g"
# shellcheck disable=SC2086
run sweep $grid --out "$g/serial.csv"
check "a grid sweep runs" ran_ok
check "a grid sweep: 6 points" [ "$(value points)" = 6 ] && [ "$(rows "$g/serial.csv")" -eq 6 ]
check "a grid sweep: a column per name, in their order" \
    [ "$(head -n 1 "$g/serial.csv" | cut -d, -f1-4)" = "index,damage_width,shaft_speed,points" ]
grid_values_ok() {
    awk -F, 'NR > 1 {
        i = $1; d = int(i / 3); s = i % 3
        wd = d == 1 ? 0.0006 : 0.0001
        sp = s == 2 ? 188.49555921538757 : 62.83185307179586 + s * (188.49555921538757 - 62.83185307179586) / 2
        if ($2 != wd || $3 != sp || $4 != 6) bad = 1 }
        END { exit bad || NR != 7 }' "$g/serial.csv"
}
check "a grid sweep: row-major values, the last name fastest, each from its own index" grid_values_ok
# Point 4 (damage_width 0.0006, the middle speed) measures what a one-name
# sweep of the speed measures at that damage width.
# shellcheck disable=SC2086
run sweep --param shaft_speed --from 62.83185307179586 --to 188.49555921538757 --steps 3 \
    --duration 0.02 --set damage_width=0.0006 --out "$g/line.csv"
check "a grid's point measures what a one-name sweep's point does" \
    [ "$(sed -n 6p "$g/serial.csv" | cut -d, -f5-)" = "$(sed -n 3p "$g/line.csv" | cut -d, -f4-)" ]
for k in 0 1 2 3; do
    # shellcheck disable=SC2086
    run sweep $grid --shard $k/4 --out "$g/part-$k.csv"
done
run merge --out "$g/merged.csv" "$g"/part-0.csv "$g"/part-1.csv "$g"/part-2.csv "$g"/part-3.csv
check "a grid's shards merge into the serial file, byte for byte" cmp -s "$g/merged.csv" "$g/serial.csv"
# shellcheck disable=SC2086
run sweep $grid --threads 2 --out "$g/threads.csv"
check "a grid on 2 threads: the serial file, byte for byte" cmp -s "$g/threads.csv" "$g/serial.csv"
awk -F, 'NR == 3 { $3 = "100" } { print }' OFS=, "$g/part-0.csv" >"$g/off.csv"
check "merge refuses a grid row off the grid" rejected "not on the grid" \
    merge --out "$g/bad.csv" "$g/off.csv" "$g"/part-1.csv "$g"/part-2.csv "$g"/part-3.csv
check "a grid needs a --from, --to and --steps per --param" rejected "for each --param" \
    sweep --param damage_width --from 0 --to 1e-4 --steps 2 --param rtol --from 1e-6 \
    --steps 2 --out "$g/bad.csv"
check "a grid takes each name once" rejected "given twice" \
    sweep --param rtol --from 1e-6 --to 1e-5 --steps 2 --param rtol --from 1e-6 --to 1e-5 \
    --steps 2 --out "$g/bad.csv"
check "a grid's axis of equal ends over several steps is refused" rejected "one step" \
    sweep --param rtol --from 1e-6 --to 1e-6 --steps 2 --param atol --from 1e-10 --to 1e-9 \
    --steps 2 --out "$g/bad.csv"
check "a refused grid writes nothing" [ ! -e "$g/bad.csv" ]

# --- a sampled study ------------------------------------------------------

# 8 samples of damage_width (uniform) and friction (log-uniform) at each of
# 2 speeds: the sample's index runs fastest, and the samples are the same at
# every grid point.
study="--param shaft_speed --from 62.83185307179586 --to 188.49555921538757 --steps 2
    --sample damage_width=0.0001:0.0007 --sample friction=0.05:0.2:log --samples 8
    --duration 0.01"
st="$dir/study"
mkdir "$st"
# shellcheck disable=SC2086
run sweep $study --out "$st/serial.csv"
check "a sampled study runs: 2 speeds x 8 samples" ran_ok && [ "$(value points)" = 16 ]
check "a sampled study's columns: the grid's, sample, the sampled names" \
    [ "$(head -n 1 "$st/serial.csv" | cut -d, -f1-6)" = \
      "index,shaft_speed,sample,damage_width,friction,points" ]
# lhs_ok FILE: among the rows of the first speed, each sampled name takes
# each of the 8 strata of its range once (the friction's in log), and the
# second speed's rows repeat the first's samples.
lhs_ok() {
    awk -F, 'NR > 1 {
        if ($3 != ($1 % 8)) bad = 1
        if ($1 < 8) {
            a = int(($4 - 0.0001) / 0.0006 * 8); b = int(log($5 / 0.05) / log(4) * 8)
            if (a < 0 || a > 7 || b < 0 || b > 7 || seen_a[a]++ || seen_b[b]++) bad = 1
            d[$3] = $4; f[$3] = $5
        } else if ($4 != d[$3] || $5 != f[$3]) bad = 1 }
        END { exit bad || NR != 17 }' "$1"
}
check "a Latin hypercube: each name's strata taken once, the same samples at every speed" \
    lhs_ok "$st/serial.csv"
# shellcheck disable=SC2086
run sweep $study --out "$st/again.csv"
check "the same seed draws the same study, byte for byte" cmp -s "$st/again.csv" "$st/serial.csv"
# shellcheck disable=SC2086
run sweep $study --seed 2 --out "$st/seed2.csv"
check "another seed draws other samples" \
    [ "$(sed -n 2p "$st/seed2.csv" | cut -d, -f4)" != "$(sed -n 2p "$st/serial.csv" | cut -d, -f4)" ]
check "another seed's draw is a Latin hypercube too" lhs_ok "$st/seed2.csv"
for k in 0 1 2; do
    # shellcheck disable=SC2086
    run sweep $study --shard $k/3 --threads 2 --out "$st/part-$k.csv"
done
run merge --out "$st/merged.csv" "$st"/part-0.csv "$st"/part-1.csv "$st"/part-2.csv
check "a study's shards on 2 threads merge into the serial file, byte for byte" \
    cmp -s "$st/merged.csv" "$st/serial.csv"
# summarize: the study by speed. Each group's statistics of rms_ay against
# awk's of the same rows in file order (the sums in that order, the sorted
# values interpolated as numpy.percentile's default), equal as doubles.
run summarize "$st/serial.csv"
cp "$tmp/out" "$st/summary.csv"
check "summarize: by the grid's columns, a row per speed and measure" \
    [ "$(head -n 1 "$st/summary.csv")" = "shaft_speed,measure,n,mean,std,p5,p50,p95" ] &&
    [ "$(grep -c ',rms_ay_m_s2,' "$st/summary.csv")" -eq 2 ]
summary_ok() { # summary_ok SPEED_INDEX: the group of grid point SPEED_INDEX
    col=$(head -n 1 "$st/serial.csv" | tr , '\n' | grep -n '^rms_ay_m_s2$' | cut -d: -f1)
    want=$(awk -F, -v c="$col" -v g="$1" 'NR > 1 && int($1 / 8) == g { x[n++] = $c; s += $c }
        END { m = s / n; for (i = 0; i < n; i++) d += (x[i] - m) ^ 2
              for (i = 0; i < n; i++) for (j = i + 1; j < n; j++) if (x[j] < x[i]) { t = x[i]; x[i] = x[j]; x[j] = t }
              split("0.05 0.5 0.95", q, " "); out = sprintf("%d %.17g %.17g", n, m, sqrt(d / (n - 1)))
              for (k = 1; k <= 3; k++) { h = (n - 1) * q[k]; l = int(h)
                  v = l + 1 < n ? x[l] + (h - l) * (x[l + 1] - x[l]) : x[l]; out = out sprintf(" %.17g", v) }
              print out }' "$st/serial.csv")
    got=$(grep ',rms_ay_m_s2,' "$st/summary.csv" | sed -n "$(($1 + 1))p" | cut -d, -f3- | tr , ' ')
    # shellcheck disable=SC2086
    awk -v a="$want" -v b="$got" 'BEGIN { split(a, x, " "); split(b, y, " ")
        for (i = 1; i <= 6; i++) if (x[i] + 0 != y[i] + 0) exit 1 }'
}
check "summarize: the first speed's n, mean, std and percentiles of rms_ay" summary_ok 0
check "summarize: the second speed's" summary_ok 1
run summarize "$st/serial.csv" --by friction
check "summarize --by a sampled column: one group per value" \
    [ "$(grep -c ',rms_ay_m_s2,' "$tmp/out")" -eq 8 ]
run summarize "$dir/grid/serial.csv"
check "summarize without samples: one group, no group column" \
    [ "$(head -n 1 "$tmp/out")" = "measure,n,mean,std,p5,p50,p95" ] &&
    [ "$(grep -c '^rms_ay_m_s2,6,' "$tmp/out")" -eq 1 ]
check "summarize --by a column that is no value column" rejected "not a value column" \
    summarize "$st/serial.csv" --by rms_ay_m_s2
run summarize "$st/serial.csv" --out "$st/summary_file.csv"
check "summarize --out: the table in the file, as printed" cmp -s "$st/summary_file.csv" "$st/summary.csv"
check "--sample needs --samples" rejected "go together" \
    sweep --sample friction=0.05:0.2 --out "$st/bad.csv"
check "--sample NAME=LO:HI only" rejected "expected NAME=LO:HI" \
    sweep --sample friction=0.05 --samples 2 --out "$st/bad.csv"
check "a log-uniform range needs LO > 0" rejected "0 < LO" \
    sweep --sample friction=0:0.2:log --samples 2 --out "$st/bad.csv"
check "a name both swept and sampled is refused" rejected "given twice" \
    sweep --param friction --from 0.05 --to 0.2 --steps 2 --sample friction=0.05:0.2 \
    --samples 2 --out "$st/bad.csv"
check "sweep needs --param or --sample" rejected "--param NAME or a --sample" \
    sweep --out "$st/bad.csv"
check "a refused study writes nothing" [ ! -e "$st/bad.csv" ]

# --- bad command lines --------------------------------------------------

ok7="--param damage_width --from 0.0001 --to 0.0007 --steps 7 --duration 0.02"
# shellcheck disable=SC2086 # $ok7 is split on purpose
bad() {
    what=$1
    shift
    rejected "$what" sweep $ok7 --out "$dir/bad.csv" "$@" && [ ! -e "$dir/bad.csv" ]
}
check "sweep --param unknown" rejected nosuch sweep --param nosuch --from 0 --to 1 --steps 2 \
    --out "$dir/bad.csv"
check "sweep --steps 0" bad --steps --steps 0
check "sweep --steps 2.5" bad --steps --steps 2.5
check "sweep --threads 0" bad --threads --threads 0
check "sweep --threads 257" bad --threads --threads 257
check "sweep --shard 3/3" bad --shard --shard 3/3
check "sweep --shard -1/2" bad --shard --shard -1/2
check "sweep --shard 1" bad --shard --shard 1
check "sweep --shard 1/2/3" bad --shard --shard 1/2/3
check "sweep --shard a/b" bad --shard --shard a/b
check "sweep --duration 0" bad --duration --duration 0
check "sweep --fs -1" bad --fs --fs -1
check "sweep --from nan" bad nan --from nan
check "sweep --set unknown" bad nosuch --set nosuch=1
check "sweep with an operand" bad extra extra
check "sweep without --param" rejected --param sweep --from 1 --to 2 --steps 2 --out "$dir/bad.csv"
check "sweep without --out" rejected --out sweep --param damage_width --from 0 --to 1 --steps 2
# shellcheck disable=SC2086
check "sweep --out into a missing directory" \
    failed "$tmp/nodir/x.csv" sweep $ok7 --out "$tmp/nodir/x.csv"
check "sweep --out into a missing directory leaves nothing" [ ! -e "$tmp/nodir" ]

# Work bounded before it starts (bounds.h): the rows wait in memory, each
# thread holds its point's samples, and each run is bounded as simulate's.
check "sweep --duration 1e300 is refused at once" \
    at_once bad "over the limit of 100000 s" --duration 1e300
check "sweep of 10^10 samples a point is refused at once" \
    at_once bad "over the limit of 1000000000" --fs 1e12 --duration 0.01
# 256 threads of 1e9 samples at some 350 bytes each: about 90 TB.
check "sweep samples beyond the memory are refused at once, naming the options" \
    at_once bad "lower --duration, --fs or --threads" --fs 1e9 --duration 0.99 --threads 256
# 1e9 rows of at least 90 bytes, over half of any memory below 180 GB.
memory=$(($(getconf _PHYS_PAGES) * $(getconf PAGESIZE)))
if awk -v m="$memory" 'BEGIN { exit !(1e9 * 90 > m / 2) }'; then
    check "sweep --steps 1e9 is refused at once, naming the memory and the options" \
        at_once bad "of memory, over half of this machine's" --steps 1e9
    check "sweep --steps 1e9 names the options to change" grep -qF "lower --steps" "$tmp/err"
else
    echo "sweep: SKIP: --steps 1e9 fits in the $memory bytes of this machine's memory"
fi

# --- bad part sets ------------------------------------------------------

# bad_merge WHAT PART...: refused with status 2, and no file written.
bad_merge() {
    what=$1
    shift
    rejected "$what" merge --out "$dir/bad.csv" "$@" && [ ! -e "$dir/bad.csv" ] && no_tmp "$dir"
}
check "merge without parts" rejected "part files" merge --out "$dir/bad.csv"
check "merge without --out" rejected --out merge "$dir/part0.csv"
check "merge takes no --set" rejected --set merge --set damping=1 --out "$dir/bad.csv" \
    "$dir/part0.csv"
check "merge of a missing shard" bad_merge "point 2 of 7" "$dir/part0.csv" "$dir/part1.csv"
check "merge of a shard given twice" bad_merge "point 0 again" "$dir/part0.csv" \
    "$dir/part1.csv" "$dir/part2.csv" "$dir/part0.csv"
check "merge of sweeps of different parameters" bad_merge header "$dir/part0.csv" \
    "$dir/balls.csv"
run sweep --param damage_width --from 0.0001 --to 0.0007 --steps 8 --duration 0.02 \
    --shard 1/3 --out "$dir/other_k.csv"
check "merge of sweeps of different point counts" bad_merge "point count" "$dir/part0.csv" \
    "$dir/other_k.csv" "$dir/part2.csv"
# Same K and first point, another last point: the values are off the grid.
run sweep --param damage_width --from 0.0001 --to 0.0008 --steps 7 --duration 0.02 \
    --shard 1/3 --out "$dir/other_to.csv"
check "merge of sweeps of different ranges" bad_merge grid "$dir/part0.csv" \
    "$dir/other_to.csv" "$dir/part2.csv"
# The last newline dropped: a row that was being written when the file ended.
awk '{ if (NR > 1) printf "\n"; printf "%s", $0 }' "$dir/part1.csv" >"$dir/cut.csv"
check "merge of a truncated row" bad_merge truncated "$dir/part0.csv" "$dir/cut.csv" \
    "$dir/part2.csv"
sed '3s/,[^,]*$//' "$dir/part1.csv" >"$dir/short.csv"
check "merge of a row short of a field" bad_merge fields "$dir/part0.csv" "$dir/short.csv" \
    "$dir/part2.csv"
check "merge of a file that is not a sweep's" bad_merge header "$dir/sim3.csv"
# A points field of 10^8 in a part of a few hundred bytes: refused before merge
# allocates a slot for each claimed point.
awk -F, 'BEGIN { OFS = "," } NR == 2 { $3 = 100000000 } { print }' "$dir/part1.csv" \
    >"$dir/huge_k.csv"
check "merge of a point count the parts cannot hold" bad_merge "more points than" \
    "$dir/huge_k.csv"
check "merge of a missing file" failed "$dir/nosuch.csv" merge --out "$dir/bad.csv" \
    "$dir/part0.csv" "$dir/nosuch.csv"
# A sparse part of 1 TiB: merge would read it whole into memory.
if truncate -s 1T "$dir/huge.csv" 2>/dev/null; then
    check "merge of parts larger than the memory is refused at once" \
        at_once bad_merge "every part in memory" "$dir/part0.csv" "$dir/huge.csv"
    rm -f "$dir/huge.csv"
else
    echo "sweep: SKIP: no sparse file of 1 TiB here for the merge memory check"
fi

# --- SIGINT and SIGTERM -------------------------------------------------

# interrupt SIGNAL ARGS...: start the driver, signal it after a second,
# and keep its exit status. 200 points of 0.5 s take about 10 s on two
# threads, so the signal finds it running.
interrupt() {
    sig=$1
    shift
    "$bin" "$@" >"$tmp/out" 2>"$tmp/err" &
    pid=$!
    sleep 1
    kill -s "$sig" "$pid"
    wait "$pid"
    rc=$?
}
# one_line_only: the last run printed one line on stderr and nothing on stdout.
one_line_only() { [ "$(wc -l <"$tmp/err")" -eq 1 ] && [ ! -s "$tmp/out" ]; }
# Points short enough that some finish within the second before the signal
# even on a loaded machine (merge is then refused for the missing ones, not
# for an empty file), and enough of them that the sweep is still running.
long="--param damage_width --from 0.0001 --to 0.0007 --steps 200 --duration 0.1 --threads 2"
# 128 + the signal's number, as a shell reports a process a signal killed.
for sig in INT TERM; do
    case $sig in INT) want=130 ;; TERM) want=143 ;; esac
    # shellcheck disable=SC2086 # $long is split on purpose
    interrupt "$sig" sweep $long --out "$dir/stopped.csv"
    check "SIG$sig stops a sweep with status $want" [ "$rc" -eq "$want" ]
    check "SIG$sig: one line on stderr, nothing on stdout" one_line_only
    check "SIG$sig: the line names the signal" grep -q "interrupted by SIG$sig" "$tmp/err"
    check "SIG$sig: the file is in place" [ -f "$dir/stopped.csv" ]
    check "SIG$sig: the file has the header" [ "$(head -n 1 "$dir/stopped.csv")" = "$header" ]
    check "SIG$sig: every row is complete" complete "$dir/stopped.csv" 200
    check "SIG$sig: the sweep stopped early" [ "$(rows "$dir/stopped.csv")" -lt 200 ]
    check "SIG$sig: no temporary file remains" no_tmp "$dir"
    check "SIG$sig: the stderr line counts the rows" \
        grep -q ": $(rows "$dir/stopped.csv") of 200 points" "$tmp/err"
done
check "merge refuses an interrupted sweep" bad_merge "of 200" "$dir/stopped.csv"

# simulate keeps the samples it recorded: rows of 10 numbers on t = k / fs.
interrupt INT simulate --duration 20 --out "$dir/sim.csv"
check "SIGINT stops simulate with status 130" [ "$rc" -eq 130 ]
check "SIGINT: simulate says when" grep -Eq 'interrupted by SIGINT at t = [0-9.e-]+ s$' "$tmp/err"
samples_ok() {
    data "$1" | awk -F, 'NR > 1 { if (NF != 10 || $1 != (NR - 2) / 20000) bad = 1 }
        END { exit bad || NR < 2 }'
}
check "SIGINT: simulate's CSV has its rows, on the grid" samples_ok "$dir/sim.csv"
check "SIGINT: simulate stopped early" [ "$(rows "$dir/sim.csv")" -lt 400001 ]
# At a low rate a chunk of samples spans minutes of simulated time; chunks of
# 0.05 s bound it, so the signal is seen within a fraction of a second.
started=$(date +%s)
interrupt INT simulate --fs 0.001 --duration 100
stopped_at_once() { [ "$rc" -eq 130 ] && [ $(($(date +%s) - started)) -le 3 ]; }
check "SIGINT stops a low-rate simulate at once" stopped_at_once
check "SIGINT: simulate leaves no temporary file" no_tmp "$dir"

# --- help ---------------------------------------------------------------

# --- --resume after SIGKILL -------------------------------------------

# A sweep killed outright leaves its journal, FILE.partial-ID, with the rows
# it had written in index order; --resume keeps them and computes the rest,
# and the file is byte for byte the uninterrupted sweep's.
rs="$tmp/resume"
mkdir -p "$rs"
killed="--param damage_width --from 0.0001 --to 0.0007 --steps 30 --duration 1"
# shellcheck disable=SC2086 # $killed is split on purpose
run sweep $killed --threads 2 --out "$rs/serial.csv"
# journal_rows: the rows in the journal, 0 while there is none.
journal_rows() {
    for f in "$rs"/r.csv.partial-*; do [ -f "$f" ] && rows "$f" && return; done
    echo 0
}
# shellcheck disable=SC2086
"$bin" sweep $killed --threads 2 --out "$rs/r.csv" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ "$(journal_rows)" -ge 3 ] && break; sleep 0.1; done
kill -s KILL "$pid"
wait "$pid" 2>/dev/null
kept=$(journal_rows)
check "SIGKILL leaves a journal with the rows written" [ "$kept" -ge 3 ]
check "SIGKILL leaves no file under the final name" [ ! -e "$rs/r.csv" ]
journal=$(ls "$rs"/r.csv.partial-*)
# shellcheck disable=SC2086
check "a sweep over a journal of its arguments is refused" rejected --resume \
    sweep $killed --out "$rs/r.csv"
check "the refusal leaves the journal as it was" [ "$(rows "$journal")" -eq "$kept" ]
# The recess table is among what the rows depend on: with one, even with
# the same definition (recess_shape set back to the ellipse), the journal is
# another sweep's.
# shellcheck disable=SC2086
check "--resume with a recess table finds no journal of its own" rejected "no unfinished" \
    sweep $killed --out "$rs/r.csv" --resume --recess-table "$dir/rectangle.csv" \
    --set recess_shape=0
# A torn last row, as a kill in the middle of a write leaves it.
head -c 40 "$rs/serial.csv" | tail -c 20 >>"$journal"
# shellcheck disable=SC2086
run sweep $killed --threads 1 --out "$rs/r.csv" --resume
check "--resume (another thread count) finishes the sweep" ran_ok
check "--resume gives the uninterrupted sweep's file, byte for byte" \
    cmp -s "$rs/r.csv" "$rs/serial.csv"
check "--resume counts every point" [ "$(value points)" = 30 ]
check "--resume leaves no journal" [ "$(journal_rows)" -eq 0 ]
# shellcheck disable=SC2086
check "--resume without a journal of these arguments is refused" rejected "no unfinished" \
    sweep $killed --steps 31 --out "$rs/r2.csv" --resume
# shellcheck disable=SC2086
check "--resume to a stream is refused" rejected "stream" sweep $killed --out - --resume

run sweep --help
check "sweep --help exits 0 with usage on stdout" help_ok
named_columns() {
    for c in $(echo "$measures,$measured" | tr ',' ' '); do
        grep -qF "$c" "$tmp/out" || return 1
    done
}
check "sweep --help names every column" named_columns
check "sweep --help names the output keys" grep -q failed_points "$tmp/out"
run merge --help
check "merge --help exits 0 with usage on stdout" help_ok
run --help
lists_commands() { grep -q "^  sweep " "$tmp/out" && grep -q "^  merge " "$tmp/out"; }
check "the top-level help lists sweep and merge" lists_commands

finish
