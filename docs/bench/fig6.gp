# Draws fig6.png from the CSV files beside it: gnuplot fig6.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1500,850 font ',10'
} else {
  set terminal png size 1500,850
}
set output 'fig6.png'
set datafile separator comma
set datafile columnheaders
set termoption noenhanced
set grid
set key top left opaque font ',9'
set logscale y
set format y '%g'
set multiplot layout 2,3 title 'fig6: random 4-contact grasps of the bar, 32 cone edges, force closure or not (ratio = qhull / ours)'
set xlabel 'input'
set title 'points added'
plot 'fig6.csv' using 'index':'quickhull_points_added' with linespoints pt 7 ps 0.5 lc rgb '#1f4fd1' title 'quickhull', \
     'fig6.csv' using 'index':'pqh_points_added' with linespoints pt 7 ps 0.5 lc rgb '#1a9a3a' title 'pqh', \
     'fig6.csv' using 'index':'pqh-heap_points_added' with linespoints pt 7 ps 0.5 lc rgb '#e07b00' title 'pqh-heap', \
     'fig6.csv' using 'index':'pqh-fast_points_added' with linespoints pt 7 ps 0.5 lc rgb '#c0392b' title 'pqh-fast', \
     'fig6.csv' using 'index':'qhull_points_added' with linespoints pt 7 ps 0.5 lc rgb '#000000' title 'qhull'
set title 'hyperplanes created'
plot 'fig6.csv' using 'index':'quickhull_hyperplanes_created' with linespoints pt 7 ps 0.5 lc rgb '#1f4fd1' title 'quickhull', \
     'fig6.csv' using 'index':'pqh_hyperplanes_created' with linespoints pt 7 ps 0.5 lc rgb '#1a9a3a' title 'pqh', \
     'fig6.csv' using 'index':'pqh-heap_hyperplanes_created' with linespoints pt 7 ps 0.5 lc rgb '#e07b00' title 'pqh-heap', \
     'fig6.csv' using 'index':'pqh-fast_hyperplanes_created' with linespoints pt 7 ps 0.5 lc rgb '#c0392b' title 'pqh-fast', \
     'fig6.csv' using 'index':'qhull_hyperplanes_created' with linespoints pt 7 ps 0.5 lc rgb '#000000' title 'qhull'
set title 'compute seconds'
plot 'fig6.csv' using 'index':'quickhull_seconds' with linespoints pt 7 ps 0.5 lc rgb '#1f4fd1' title 'quickhull', \
     'fig6.csv' using 'index':'pqh_seconds' with linespoints pt 7 ps 0.5 lc rgb '#1a9a3a' title 'pqh', \
     'fig6.csv' using 'index':'pqh-heap_seconds' with linespoints pt 7 ps 0.5 lc rgb '#e07b00' title 'pqh-heap', \
     'fig6.csv' using 'index':'pqh-fast_seconds' with linespoints pt 7 ps 0.5 lc rgb '#c0392b' title 'pqh-fast', \
     'fig6.csv' using 'index':'qhull_seconds' with linespoints pt 7 ps 0.5 lc rgb '#000000' title 'qhull'
set title 'qhull / ours: points added'
plot 'fig6.csv' using 'index':'quickhull_ratio_points_added' with linespoints pt 7 ps 0.5 lc rgb '#1f4fd1' title 'quickhull', \
     'fig6.csv' using 'index':'pqh_ratio_points_added' with linespoints pt 7 ps 0.5 lc rgb '#1a9a3a' title 'pqh', \
     'fig6.csv' using 'index':'pqh-heap_ratio_points_added' with linespoints pt 7 ps 0.5 lc rgb '#e07b00' title 'pqh-heap', \
     'fig6.csv' using 'index':'pqh-fast_ratio_points_added' with linespoints pt 7 ps 0.5 lc rgb '#c0392b' title 'pqh-fast'
set title 'qhull / ours: hyperplanes created'
plot 'fig6.csv' using 'index':'quickhull_ratio_hyperplanes' with linespoints pt 7 ps 0.5 lc rgb '#1f4fd1' title 'quickhull', \
     'fig6.csv' using 'index':'pqh_ratio_hyperplanes' with linespoints pt 7 ps 0.5 lc rgb '#1a9a3a' title 'pqh', \
     'fig6.csv' using 'index':'pqh-heap_ratio_hyperplanes' with linespoints pt 7 ps 0.5 lc rgb '#e07b00' title 'pqh-heap', \
     'fig6.csv' using 'index':'pqh-fast_ratio_hyperplanes' with linespoints pt 7 ps 0.5 lc rgb '#c0392b' title 'pqh-fast'
set title 'qhull / ours: compute seconds'
plot 'fig6.csv' using 'index':'quickhull_ratio_seconds' with linespoints pt 7 ps 0.5 lc rgb '#1f4fd1' title 'quickhull', \
     'fig6.csv' using 'index':'pqh_ratio_seconds' with linespoints pt 7 ps 0.5 lc rgb '#1a9a3a' title 'pqh', \
     'fig6.csv' using 'index':'pqh-heap_ratio_seconds' with linespoints pt 7 ps 0.5 lc rgb '#e07b00' title 'pqh-heap', \
     'fig6.csv' using 'index':'pqh-fast_ratio_seconds' with linespoints pt 7 ps 0.5 lc rgb '#c0392b' title 'pqh-fast'
unset multiplot
