# fig15_load.gp: written by examples/figures/fig_speed_load.c; in this directory, `gnuplot fig15_load.gp`
# draws fig15_load.png and `gnuplot -e svg=1 fig15_load.gp` draws fig15_load.svg
if (exists('svg')) {
    set terminal svg size 1600,1000 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig15_load.svg'
} else {
    set terminal pngcairo size 1600,1000 enhanced font 'Sans,12'
    set output 'fig15_load.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 3,1 title 'Fig. 15: the sensor on the housing at 1800 r/min against radial load, w_d = 0.59 mm, N = 10'
set xlabel 'time after 0.2 s (s)'
set ylabel 'sensor (m/s^2)'
unset key
set yrange [-22.2:22.2]
set title '1800 r/min, F_r = 300 N: sensor rms 4.18, peak 17.56 m/s^2 (bare ring a_y rms 25.0; the paper measured 1.20-1.50 "mm/s^2")'
plot 'fig15_16_traces.csv' skip 1 using 1:2 with lines lw 0.8 lc rgb '#3060b0'
set title '1800 r/min, F_r = 500 N: sensor rms 4.31, peak 17.54 m/s^2 (bare ring a_y rms 20.2; the paper measured 1.25-1.45 "mm/s^2")'
plot 'fig15_16_traces.csv' skip 1 using 1:4 with lines lw 0.8 lc rgb '#3060b0'
set title '1800 r/min, F_r = 800 N: sensor rms 4.98, peak 20.18 m/s^2 (bare ring a_y rms 18.1; the paper measured 1.15-1.35 "mm/s^2")'
plot 'fig15_16_traces.csv' skip 1 using 1:3 with lines lw 0.8 lc rgb '#3060b0'
unset multiplot
