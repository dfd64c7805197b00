# work_precision.gp - the work-precision diagrams of the bench's stiff
# figure: the ring's displacement error at 0.05 s against right-hand-side
# evaluations and against wall time, per method, for the orbital model,
# the spin model under Coulomb's law and under tanh traction. Reads DIR/work_precision.csv (tests/bench/stiff.c),
# writes DIR/work_precision.png:
#   gnuplot -e "dir='build/bench'" tests/bench/work_precision.gp
if (!exists("dir")) dir = "build/bench"
csv = dir . "/work_precision.csv"
set terminal pngcairo size 1100,1200 font ",10"
set output dir . "/work_precision.png"
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid
set key bottom left
set multiplot layout 3,2
methods = "rk4 dopri5 ros34pw2"
do for [m = 0:2] {
    do for [col in "6 7"] {
        set title (m == 0 ? "orbital ball model" : m == 1 ? "spin ball model, Coulomb's law" : \
                   "spin ball model, tanh traction")
        set xlabel (col eq "6" ? "right-hand-side evaluations" : "wall time, s")
        set ylabel "error of the ring's displacement at 0.05 s, m"
        plot for [k = 1:3] csv using (strcol(1) eq sprintf("%d", m) && \
             strcol(2) eq word(methods, k) ? column(int(col)) : NaN):4 \
             with linespoints pointtype k title word(methods, k)
    }
}
unset multiplot
