# fig10_accel.gp: written by examples/figures/fig_accel.c; in this directory, `gnuplot fig10_accel.gp`
# draws fig10_accel.png and `gnuplot -e svg=1 fig10_accel.gp` draws fig10_accel.svg
if (exists('svg')) {
    set terminal svg size 1600,1000 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig10_accel.svg'
} else {
    set terminal pngcairo size 1600,1000 enhanced font 'Sans,12'
    set output 'fig10_accel.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 2,1 title "Fig. 10: vertical acceleration of the inner ring, w_d = 0.10 mm, N = 10 (Table 1), 1800 r/min, 500 N\npeak |a_y| = 35.2 m/s^2 after 0.1 s; a ball crosses the damaged recess in 5.77 ms"
set xlabel 'time (s)'
set ylabel 'a_y (m/s^2)'
set key top right
set title '(a) 0-0.7 s'
set xrange [0:0.7]
unset key
plot 'fig10_accel.csv' skip 1 using 1:3 with lines lw 0.7 lc rgb '#3060b0' notitle
set arrow from 0.452078622, graph 0 to 0.452078622, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.45784443, graph 0 to 0.45784443, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.460412048, graph 0 to 0.460412048, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.466177855, graph 0 to 0.466177855, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.468745492, graph 0 to 0.468745492, graph 1 nohead dt 2 lc rgb '#e02020'
set arrow from 0.4745113, graph 0 to 0.4745113, graph 1 nohead dt 3 lw 2 lc rgb '#20a020'
set arrow from 0.47707886, graph 0 to 0.47707886, graph 1 nohead dt 2 lc rgb '#e02020'
set title '(b) enlarged 0.45-0.48 s'
set xrange [0.45:0.48]
set key top right
set offsets 0, 0, graph 0.35, 0
plot 'fig10_accel.csv' skip 1 using 1:3 with lines lw 1.5 lc rgb '#3060b0' title 'a_y', \
     NaN with lines dt 2 lc rgb '#e02020' title 'a ball enters the damaged recess ({/Symbol y}_1)', \
     NaN with lines dt 3 lw 2 lc rgb '#20a020' title 'a ball leaves it ({/Symbol y}_4)'
unset multiplot
