# fig15_16_summary.gp: written by examples/figures/fig_speed_load.c; in this directory, `gnuplot fig15_16_summary.gp`
# draws fig15_16_summary.png and `gnuplot -e svg=1 fig15_16_summary.gp` draws fig15_16_summary.svg
if (exists('svg')) {
    set terminal svg size 1600,700 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig15_16_summary.svg'
} else {
    set terminal pngcairo size 1600,700 enhanced font 'Sans,12'
    set output 'fig15_16_summary.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 1,2 title 'Table 3: vibration relative to 1800 r/min and 500 N (Table 1 bearing, w_d = 0.59 mm): the sensor on a housing, the bare ring, and the paper''s measurements (midpoints of its ranges)'
set ylabel 'rms relative to 1800 r/min, 500 N'
set key top left
set logscale y
set yrange [0.5:20]
set title 'against radial load, 1800 r/min'
set xlabel 'radial load F_r (N)'
plot 'fig15_16_cases.csv' skip 1 every ::0::2 using 2:15:16:17 with yerrorbars pt 0 lw 2 lc rgb '#90a8d8' title 'sensor: range over the housings', '' skip 1 every ::0::2 using 2:15 smooth unique with linespoints pt 7 lw 2 lc rgb '#3060b0' title 'sensor on the rig: rms', '' skip 1 every ::0::2 using 2:12 smooth unique with linespoints pt 5 lw 1 lc rgb '#808080' title 'bare ring a_y: rms', '' skip 1 every ::0::2 using 2:14 smooth unique with linespoints pt 9 lw 2 dt 2 lc rgb '#c04040' title 'paper: measured'
set title 'against speed, 500 N'
set xlabel 'shaft speed (r/min)'
plot 'fig15_16_cases.csv' skip 1 every ::2::4 using 1:15:16:17 with yerrorbars pt 0 lw 2 lc rgb '#90a8d8' title 'sensor: range over the housings', '' skip 1 every ::2::4 using 1:15 smooth unique with linespoints pt 7 lw 2 lc rgb '#3060b0' title 'sensor on the rig: rms', '' skip 1 every ::2::4 using 1:12 smooth unique with linespoints pt 5 lw 1 lc rgb '#808080' title 'bare ring a_y: rms', '' skip 1 every ::2::4 using 1:14 smooth unique with linespoints pt 9 lw 2 dt 2 lc rgb '#c04040' title 'paper: measured'
unset multiplot
