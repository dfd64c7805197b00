# fig15_16_envelope.gp: written by examples/figures/fig_speed_load.c; in this directory, `gnuplot fig15_16_envelope.gp`
# draws fig15_16_envelope.png and `gnuplot -e svg=1 fig15_16_envelope.gp` draws fig15_16_envelope.svg
if (exists('svg')) {
    set terminal svg size 1600,600 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig15_16_envelope.svg'
} else {
    set terminal pngcairo size 1600,600 enhanced font 'Sans,12'
    set output 'fig15_16_envelope.png'
}
set datafile separator ','
set grid
set key box opaque
set title 'Envelope spectrum of the sensor on the rig''s housing, 1800 r/min, 500 N, w_d = 0.59 mm, 1 s: largest line 120.0 Hz, BPFO 120.0 Hz'
set xlabel 'frequency (Hz)'
set ylabel 'envelope amplitude (m/s^2)'
set xrange [0:1000]
unset key
set arrow from 119.9986, graph 0 to 119.9986, graph 1 nohead dt 2 lc rgb '#c04040'
set label '1 BPFO' at 119.9986, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 239.9971, graph 0 to 239.9971, graph 1 nohead dt 2 lc rgb '#c04040'
set label '2 BPFO' at 239.9971, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 359.9957, graph 0 to 359.9957, graph 1 nohead dt 2 lc rgb '#c04040'
set label '3 BPFO' at 359.9957, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 479.9942, graph 0 to 479.9942, graph 1 nohead dt 2 lc rgb '#c04040'
set label '4 BPFO' at 479.9942, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 599.9928, graph 0 to 599.9928, graph 1 nohead dt 2 lc rgb '#c04040'
set label '5 BPFO' at 599.9928, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 719.9913, graph 0 to 719.9913, graph 1 nohead dt 2 lc rgb '#c04040'
set label '6 BPFO' at 719.9913, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 839.9899, graph 0 to 839.9899, graph 1 nohead dt 2 lc rgb '#c04040'
set label '7 BPFO' at 839.9899, graph 0.97 offset 0.5,0 tc rgb '#c04040'
set arrow from 959.9884, graph 0 to 959.9884, graph 1 nohead dt 2 lc rgb '#c04040'
set label '8 BPFO' at 959.9884, graph 0.97 offset 0.5,0 tc rgb '#c04040'
plot 'fig15_16_envelope.csv' skip 1 using 1:2 with lines lw 1.2 lc rgb '#3060b0'
