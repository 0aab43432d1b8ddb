# Draws meshes.png from meshes_objects.csv beside it: gnuplot meshes.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1500,700 font ',10'
} else {
  set terminal png size 1500,700
}
set output 'meshes.png'
set datafile separator comma
set datafile columnheaders
set termoption noenhanced
set grid ytics
set key top left opaque font ',9'
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set xtics rotate by -35 left font ',9'
set bmargin 7
set multiplot layout 1,3 title 'meshes: random 4-contact grasps on real object meshes, contacts uniform by area, by object and k (every answer checked)'
set yrange [0:1]
set title 'force-closure share'
set ylabel 'share of grasps'
plot 'meshes_objects.csv' every 2::0 using 'force_closure_share':xtic(1) lc rgb '#1f4fd1' title 'k = 8', \
     'meshes_objects.csv' every 2::1 using 'force_closure_share' lc rgb '#e07b00' title 'k = 32'
set yrange [0:*]
set title 'qhull failures'
set ylabel 'grasps'
plot 'meshes_objects.csv' every 2::0 using 'qhull_failures':xtic(1) lc rgb '#1f4fd1' title 'k = 8', \
     'meshes_objects.csv' every 2::1 using 'qhull_failures' lc rgb '#e07b00' title 'k = 32'
set logscale y
set yrange [*:*]
set title 'median qhull / pqh-fast time'
set ylabel 'qhull time / pqh-fast time'
plot 'meshes_objects.csv' every 2::0 using 'pqh-fast_median_ratio_seconds':xtic(1) lc rgb '#1f4fd1' title 'k = 8', \
     'meshes_objects.csv' every 2::1 using 'pqh-fast_median_ratio_seconds' lc rgb '#e07b00' title 'k = 32'
unset multiplot
