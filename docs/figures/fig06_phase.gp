# fig06_phase.gp: written by examples/figures/fig_phase.c; in this directory, `gnuplot fig06_phase.gp`
# draws fig06_phase.png and `gnuplot -e svg=1 fig06_phase.gp` draws fig06_phase.svg
if (exists('svg')) {
    set terminal svg size 1900,700 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig06_phase.svg'
} else {
    set terminal pngcairo size 1900,700 enhanced font 'Sans,12'
    set output 'fig06_phase.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 1,3 title "Fig. 6: phase portraits of the inner ring, Table 1 bearing (N = 10), w_d = 0.10 mm, 1800 r/min, 500 N\n0-1 test: K_x = -0.19, K_y = -0.67 on the section (300 points); K_x = 0.05, K_y = -0.01 on 4 s of displacement resampled coarsely, 0.13, 0.10 on its periodic control"
set key bottom left font ',10'
set title '(a) x direction'
set offsets 0, 0, 0, graph 0.3
set xlabel 'displacement x (µm)'
set ylabel 'velocity v_x (mm/s)'
plot 'fig06_portrait.csv' skip 1 using ($2*1e6):($3*1e3) with lines lw 0.6 lc rgb '#3060b0' title 'trajectory, t = 0.2-0.7 s', \
     'fig06_section.csv' skip 1 using ($2*1e6):($3*1e3) with points pt 7 ps 0.6 lc rgb '#e02020' title 'Poincare section (ball 0 enters the recess)'
set title '(b) y direction'
set offsets 0, 0, 0, graph 0.3
set xlabel 'displacement y (µm)'
set ylabel 'velocity v_y (mm/s)'
plot 'fig06_portrait.csv' skip 1 using ($4*1e6):($5*1e3) with lines lw 0.6 lc rgb '#3060b0' title 'trajectory, t = 0.2-0.7 s', \
     'fig06_section.csv' skip 1 using ($4*1e6):($5*1e3) with points pt 7 ps 0.6 lc rgb '#e02020' title 'Poincare section (ball 0 enters the recess)'
set title '(c) the section in (x, y): 300 cage revolutions from t = 1 s'
set xlabel 'x (µm)'
set ylabel 'y (µm)'
set cblabel 'time (s)'
unset key
set offsets 0, 0, 0, 0
plot 'fig06_section.csv' skip 1 using ($2*1e6):($4*1e6):1 with points pt 7 ps 0.7 palette notitle
unset multiplot
