# fig12_accel_n14.gp: written by examples/figures/fig_accel.c; in this directory, `gnuplot fig12_accel_n14.gp`
# draws fig12_accel_n14.png and `gnuplot -e svg=1 fig12_accel_n14.gp` draws fig12_accel_n14.svg
if (exists('svg')) {
    set terminal svg size 1600,1000 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig12_accel_n14.svg'
} else {
    set terminal pngcairo size 1600,1000 enhanced font 'Sans,12'
    set output 'fig12_accel_n14.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 2,1 title "Fig. 12: vertical acceleration of the inner ring, w_d = 0.59 mm, N = 14 (the discussion of Fig. 12), 1800 r/min, 500 N\npeak |a_y| = 85.8 m/s^2 after 0.1 s; a ball crosses the damaged recess in 6.29 ms"
set xlabel 'time (s)'
set ylabel 'a_y (m/s^2)'
set key top right
set title '(a) 0-0.7 s'
set xrange [0:0.7]
unset key
plot 'fig12_accel_n14.csv' skip 1 using 1:3 with lines lw 0.7 lc rgb '#3060b0' notitle
set arrow from 0.45328332, graph 0 to 0.45328332, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.453617403, graph 0 to 0.453617403, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.4592357, graph 0 to 0.4592357, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.459570072, graph 0 to 0.459570072, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.465188176, graph 0 to 0.465188176, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.46552245, graph 0 to 0.46552245, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.471140549, graph 0 to 0.471140549, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.471474919, graph 0 to 0.471474919, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.477092793, graph 0 to 0.477092793, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.477427277, graph 0 to 0.477427277, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set title '(b) enlarged 0.45-0.48 s'
set xrange [0.45:0.48]
set key top right
set offsets 0, 0, graph 0.35, 0
plot 'fig12_accel_n14.csv' skip 1 using 1:3 with lines lw 1.5 lc rgb '#3060b0' title 'a_y', \
     NaN with lines dt 2 lc rgb '#e02020' title 'a ball enters the damaged recess ({/Symbol y}_1)', \
     NaN with lines dt 3 lw 2 lc rgb '#20a020' title 'a ball leaves it ({/Symbol y}_4)'
unset multiplot
