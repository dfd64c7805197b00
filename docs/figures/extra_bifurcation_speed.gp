# extra_bifurcation_speed.gp: written by examples/figures/fig_bifurcation.c; in this directory, `gnuplot extra_bifurcation_speed.gp`
# draws extra_bifurcation_speed.png and `gnuplot -e svg=1 extra_bifurcation_speed.gp` draws extra_bifurcation_speed.svg
if (exists('svg')) {
    set terminal svg size 1700,1100 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'extra_bifurcation_speed.svg'
} else {
    set terminal pngcairo size 1700,1100 enhanced font 'Sans,12'
    set output 'extra_bifurcation_speed.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 2,2 title "Beyond the paper: bifurcation diagram against the shaft speed, 500 N, w_d = 0.59 mm\nPoincare section: ball 0 enters the damaged recess"
set xlabel 'shaft speed (r/min)'
set title '(a) N = 10: x on the section, 60 crossings after 1 s per value'
set ylabel 'x on the section (µm)'
unset y2tics
unset y2label
unset key
plot 'extra_bifurcation_speed_n10.csv' skip 1 using ($1*1):($2*1e6) with points pt 7 ps 0.5 lc rgb '#3060b0' notitle
set title '(b) N = 14: x on the section, 60 crossings after 1 s per value'
set ylabel 'x on the section (µm)'
unset y2tics
unset y2label
unset key
plot 'extra_bifurcation_speed_n14.csv' skip 1 using ($1*1):($2*1e6) with points pt 7 ps 0.5 lc rgb '#3060b0' notitle
set title '(c) N = 10: smallest gap met on the section, and collisions'
set ylabel 'smallest gap (mm)'
set y2label 'collisions in the run'
set y2tics
set ytics nomirror
set y2range [0:1]
set key top left
plot 'extra_bifurcation_speed_n10_summary.csv' skip 1 using ($1*1):($3*1e3) with linespoints pt 7 lw 1.5 title 'smallest gap', '' skip 1 using ($1*1):2 axes x1y2 with linespoints pt 5 lw 1.5 dt 2 title 'collisions'
set ytics mirror
set title '(d) N = 14: smallest gap met on the section, and collisions'
set ylabel 'smallest gap (mm)'
set y2label 'collisions in the run'
set y2tics
set ytics nomirror
set y2range [0:191.4]
set key top left
plot 'extra_bifurcation_speed_n14_summary.csv' skip 1 using ($1*1):($3*1e3) with linespoints pt 7 lw 1.5 title 'smallest gap', '' skip 1 using ($1*1):2 axes x1y2 with linespoints pt 5 lw 1.5 dt 2 title 'collisions'
set ytics mirror
unset multiplot
