# fig16_speed.gp: written by examples/figures/fig_speed_load.c; in this directory, `gnuplot fig16_speed.gp`
# draws fig16_speed.png and `gnuplot -e svg=1 fig16_speed.gp` draws fig16_speed.svg
if (exists('svg')) {
    set terminal svg size 1600,1000 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig16_speed.svg'
} else {
    set terminal pngcairo size 1600,1000 enhanced font 'Sans,12'
    set output 'fig16_speed.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 3,1 title 'Fig. 16: the sensor on the housing at 500 N against speed, w_d = 0.59 mm, N = 10'
set xlabel 'time after 0.2 s (s)'
set ylabel 'sensor (m/s^2)'
unset key
set yrange [-55.5:55.5]
set title '1800 r/min, F_r = 500 N: sensor rms 4.31, peak 17.54 m/s^2 (bare ring a_y rms 20.2; the paper measured 1.25-1.45 "mm/s^2")'
plot 'fig15_16_traces.csv' skip 1 using 1:4 with lines lw 0.8 lc rgb '#3060b0'
set title '3000 r/min, F_r = 500 N: sensor rms 9.97, peak 29.20 m/s^2 (bare ring a_y rms 52.3; the paper measured 1.55-1.75 "mm/s^2")'
plot 'fig15_16_traces.csv' skip 1 using 1:5 with lines lw 0.8 lc rgb '#3060b0'
set title '8000 r/min, F_r = 500 N: sensor rms 24.94, peak 50.47 m/s^2 (bare ring a_y rms 143.6; the paper measured 1.70-2.30 "mm/s^2")'
plot 'fig15_16_traces.csv' skip 1 using 1:6 with lines lw 0.8 lc rgb '#3060b0'
unset multiplot
