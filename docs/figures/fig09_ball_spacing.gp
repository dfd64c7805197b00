# fig09_ball_spacing.gp: written by examples/figures/fig_balls.c; in this directory, `gnuplot fig09_ball_spacing.gp`
# draws fig09_ball_spacing.png and `gnuplot -e svg=1 fig09_ball_spacing.gp` draws fig09_ball_spacing.svg
if (exists('svg')) {
    set terminal svg size 1600,1000 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig09_ball_spacing.svg'
} else {
    set terminal pngcairo size 1600,1000 enhanced font 'Sans,12'
    set output 'fig09_ball_spacing.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 2,1 title 'Fig. 9: surface gap between adjacent balls, w_d = 0.59 mm, 1800 r/min, 500 N (0 = contact)'
set xlabel 'time (s)'
set ylabel 'gap (mm)'
set key bottom right
set offsets 0, 0, 0, graph 0.5
set title 'N = 10: smallest gap of any pair 4.297 mm, 0 collisions in 0.7 s'
plot 'fig08_balls_n10.csv' skip 1 using 1:($5*1e3) with lines lw 1.5 title 'balls 1-2', '' skip 1 using 1:($6*1e3) with lines lw 1.5 title 'balls 2-3', '' skip 1 using 1:($7*1e3) with lines lw 0.8 lc rgb 'gray40' title 'smallest of all pairs'
set title 'N = 14: smallest gap of any pair 0.380 mm, 0 collisions in 0.7 s'
plot 'fig08_balls_n14.csv' skip 1 using 1:($5*1e3) with lines lw 1.5 title 'balls 1-2', '' skip 1 using 1:($6*1e3) with lines lw 1.5 title 'balls 2-3', '' skip 1 using 1:($7*1e3) with lines lw 0.8 lc rgb 'gray40' title 'smallest of all pairs'
unset multiplot
