# fig13_waterfall.gp: written by examples/figures/fig_waterfall.c; in this directory, `gnuplot fig13_waterfall.gp`
# draws fig13_waterfall.png and `gnuplot -e svg=1 fig13_waterfall.gp` draws fig13_waterfall.svg
if (exists('svg')) {
    set terminal svg size 2200,1900 dynamic enhanced font 'Sans,12' background rgb 'white'
    set output 'fig13_waterfall.svg'
} else {
    set terminal pngcairo size 2200,1900 enhanced font 'Sans,12'
    set output 'fig13_waterfall.png'
}
set datafile separator ','
set grid
set key box opaque
set multiplot layout 3,1 title "Fig. 13: amplitude spectra of the vertical acceleration a_y, Table 1 bearing (N = 10), 500 N; Hann window, 1 s, 1 Hz bins\nOne trace a speed, each on the scale of its largest peak over the three widths (the tic above its 0)"
set xrange [0:3000]
set yrange [-0.4:4.3]
set xtics 100 rotate by 0
set xlabel 'frequency (Hz)'
set ylabel 'a_y amplitude (m/s^2)'
set lmargin 14
set rmargin 4
set grid noytics
set key at graph 0.6, graph 0.98 right top horizontal font ',11'
array scale[3]
set ytics ('0' 0, '9.3' 1, '0' 1.5, '38.3' 2.5, '0' 3, '303.5' 4)
scale[1] = 9.25335414
scale[2] = 38.296059
scale[3] = 303.495299
unset arrow
unset label
set title '(a) w_d = 0.10 mm'
set arrow from 119.999, -0.3 to 119.999, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 239.997, -0.3 to 239.997, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 359.996, -0.3 to 359.996, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 479.994, -0.3 to 479.994, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 599.993, -0.3 to 599.993, -0.05 nohead lw 2 lc rgb '#e02020'
set label '' at 11.9999, -0.175 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 180.001, -0.175 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 69.543, -0.175 point pt 10 ps 1.2 lc rgb '#208020'
set label '1800 r/min' at graph 0.005, first 0.85 left textcolor lt 1
set label 'largest 6.1 m/s^2 at 1438 Hz = 11.98 BPFO' at graph 0.995, first 1.12 right
set arrow from 199.998, 1.2 to 199.998, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 399.995, 1.2 to 399.995, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 599.993, 1.2 to 599.993, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 799.99, 1.2 to 799.99, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 999.988, 1.2 to 999.988, 1.45 nohead lw 2 lc rgb '#e02020'
set label '' at 19.9998, 1.32 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 300.002, 1.32 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 115.905, 1.32 point pt 10 ps 1.2 lc rgb '#208020'
set label '3000 r/min' at graph 0.005, first 2.35 left textcolor lt 2
set label 'largest 18.9 m/s^2 at 1797 Hz = 8.99 BPFO' at graph 0.995, first 2.62 right
set arrow from 533.327, 2.7 to 533.327, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 1066.65, 2.7 to 1066.65, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 1599.98, 2.7 to 1599.98, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 2133.31, 2.7 to 2133.31, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 2666.63, 2.7 to 2666.63, 2.95 nohead lw 2 lc rgb '#e02020'
set label '' at 53.3327, 2.83 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 800.006, 2.83 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 309.08, 2.83 point pt 10 ps 1.2 lc rgb '#208020'
set label '8000 r/min' at graph 0.005, first 3.85 left textcolor lt 3
set label 'largest 303.5 m/s^2 at 1598 Hz = 3.00 BPFO' at graph 0.995, first 4.12 right
plot for [s=0:2] 'fig13_spectrum_wd010.csv' skip 1 using 1:($1 < 5 ? NaN : column(s + 2) / scale[s + 1] + s * 1.5) with lines lw 1 lc s + 1 notitle, \
      NaN with lines lw 2 lc rgb '#e02020' title 'BPFO and harmonics', \
      NaN with points pt 4 ps 1.2 lc rgb '#208020' title 'FTF', \
      NaN with points pt 8 ps 1.2 lc rgb '#208020' title 'BPFI', \
      NaN with points pt 10 ps 1.2 lc rgb '#208020' title 'BSF'
unset key
unset arrow
unset label
set title '(b) w_d = 0.30 mm'
set arrow from 119.999, -0.3 to 119.999, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 239.997, -0.3 to 239.997, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 359.996, -0.3 to 359.996, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 479.994, -0.3 to 479.994, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 599.993, -0.3 to 599.993, -0.05 nohead lw 2 lc rgb '#e02020'
set label '' at 11.9999, -0.175 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 180.001, -0.175 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 69.543, -0.175 point pt 10 ps 1.2 lc rgb '#208020'
set label '1800 r/min' at graph 0.005, first 0.85 left textcolor lt 1
set label 'largest 6.7 m/s^2 at 1916 Hz = 15.97 BPFO' at graph 0.995, first 1.12 right
set arrow from 199.998, 1.2 to 199.998, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 399.995, 1.2 to 399.995, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 599.993, 1.2 to 599.993, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 799.99, 1.2 to 799.99, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 999.988, 1.2 to 999.988, 1.45 nohead lw 2 lc rgb '#e02020'
set label '' at 19.9998, 1.32 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 300.002, 1.32 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 115.905, 1.32 point pt 10 ps 1.2 lc rgb '#208020'
set label '3000 r/min' at graph 0.005, first 2.35 left textcolor lt 2
set label 'largest 28.7 m/s^2 at 1796 Hz = 8.98 BPFO' at graph 0.995, first 2.62 right
set arrow from 533.327, 2.7 to 533.327, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 1066.65, 2.7 to 1066.65, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 1599.98, 2.7 to 1599.98, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 2133.31, 2.7 to 2133.31, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 2666.63, 2.7 to 2666.63, 2.95 nohead lw 2 lc rgb '#e02020'
set label '' at 53.3327, 2.83 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 800.006, 2.83 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 309.08, 2.83 point pt 10 ps 1.2 lc rgb '#208020'
set label '8000 r/min' at graph 0.005, first 3.85 left textcolor lt 3
set label 'largest 264.3 m/s^2 at 1597 Hz = 2.99 BPFO' at graph 0.995, first 4.12 right
plot for [s=0:2] 'fig13_spectrum_wd030.csv' skip 1 using 1:($1 < 5 ? NaN : column(s + 2) / scale[s + 1] + s * 1.5) with lines lw 1 lc s + 1 notitle
unset arrow
unset label
set title '(c) w_d = 0.59 mm'
set arrow from 119.999, -0.3 to 119.999, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 239.997, -0.3 to 239.997, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 359.996, -0.3 to 359.996, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 479.994, -0.3 to 479.994, -0.05 nohead lw 2 lc rgb '#e02020'
set arrow from 599.993, -0.3 to 599.993, -0.05 nohead lw 2 lc rgb '#e02020'
set label '' at 11.9999, -0.175 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 180.001, -0.175 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 69.543, -0.175 point pt 10 ps 1.2 lc rgb '#208020'
set label '1800 r/min' at graph 0.005, first 0.85 left textcolor lt 1
set label 'largest 9.3 m/s^2 at 1795 Hz = 14.96 BPFO' at graph 0.995, first 1.12 right
set arrow from 199.998, 1.2 to 199.998, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 399.995, 1.2 to 399.995, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 599.993, 1.2 to 599.993, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 799.99, 1.2 to 799.99, 1.45 nohead lw 2 lc rgb '#e02020'
set arrow from 999.988, 1.2 to 999.988, 1.45 nohead lw 2 lc rgb '#e02020'
set label '' at 19.9998, 1.32 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 300.002, 1.32 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 115.905, 1.32 point pt 10 ps 1.2 lc rgb '#208020'
set label '3000 r/min' at graph 0.005, first 2.35 left textcolor lt 2
set label 'largest 38.3 m/s^2 at 1396 Hz = 6.98 BPFO' at graph 0.995, first 2.62 right
set arrow from 533.327, 2.7 to 533.327, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 1066.65, 2.7 to 1066.65, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 1599.98, 2.7 to 1599.98, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 2133.31, 2.7 to 2133.31, 2.95 nohead lw 2 lc rgb '#e02020'
set arrow from 2666.63, 2.7 to 2666.63, 2.95 nohead lw 2 lc rgb '#e02020'
set label '' at 53.3327, 2.83 point pt 4 ps 1.2 lc rgb '#208020'
set label '' at 800.006, 2.83 point pt 8 ps 1.2 lc rgb '#208020'
set label '' at 309.08, 2.83 point pt 10 ps 1.2 lc rgb '#208020'
set label '8000 r/min' at graph 0.005, first 3.85 left textcolor lt 3
set label 'largest 147.0 m/s^2 at 1596 Hz = 2.99 BPFO' at graph 0.995, first 4.12 right
plot for [s=0:2] 'fig13_spectrum_wd059.csv' skip 1 using 1:($1 < 5 ? NaN : column(s + 2) / scale[s + 1] + s * 1.5) with lines lw 1 lc s + 1 notitle
unset multiplot
