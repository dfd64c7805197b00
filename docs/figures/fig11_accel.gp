# fig11_accel.gp: written by examples/figures/fig_accel.c; in this directory, `gnuplot fig11_accel.gp`
# draws fig11_accel.png and `gnuplot -e svg=1 fig11_accel.gp` draws fig11_accel.svg
if (exists('svg')) {
    set terminal svg size 1600,1000 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig11_accel.svg'
} else {
    set terminal pngcairo size 1600,1000 enhanced font 'Sans,12'
    set output 'fig11_accel.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 2,1 title "Fig. 11: vertical acceleration of the inner ring, w_d = 0.30 mm, N = 10 (Table 1), 1800 r/min, 500 N\npeak |a_y| = 42.9 m/s^2 after 0.1 s; a ball crosses the damaged recess in 5.99 ms"
set xlabel 'time (s)'
set ylabel 'a_y (m/s^2)'
set key top right
set title '(a) 0-0.7 s'
set xrange [0:0.7]
unset key
plot 'fig11_accel.csv' skip 1 using 1:3 with lines lw 0.7 lc rgb '#3060b0' notitle
set arrow from 0.452119453, graph 0 to 0.452119453, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.458104993, graph 0 to 0.458104993, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.460452894, graph 0 to 0.460452894, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.466438437, graph 0 to 0.466438437, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.468786427, graph 0 to 0.468786427, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.474771982, graph 0 to 0.474771982, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.4771197, graph 0 to 0.4771197, graph 1 nohead dt 2 lc rgb '#e02020'
set title '(b) enlarged 0.45-0.48 s'
set xrange [0.45:0.48]
set key top right
set offsets 0, 0, graph 0.35, 0
plot 'fig11_accel.csv' skip 1 using 1:3 with lines lw 1.5 lc rgb '#3060b0' title 'a_y', \
     NaN with lines dt 2 lc rgb '#e02020' title 'a ball enters the damaged recess ({/Symbol y}_1)', \
     NaN with lines dt 3 lw 2 lc rgb '#20a020' title 'a ball leaves it ({/Symbol y}_4)'
unset multiplot
