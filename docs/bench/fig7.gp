# Draws fig7.png: gnuplot fig7.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1500,850 font ',10'
} else {
  set terminal png size 1500,850
}
set output 'fig7.png'
set termoption noenhanced
set datafile separator comma
set datafile columnheaders
set grid
set key top left opaque font ',9'
set logscale y
set format y '%g'
set multiplot layout 2,3 title 'fig7: random 4-contact grasps of the bar, by the number of cone edges k (ratio = qhull / ours)'
set xlabel 'k (cone edges)'
set logscale x 2
set title 'median points added'
plot 'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 1 lc rgb '#1f4fd1' title 'quickhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 1 lc rgb '#1a9a3a' title 'pqh fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 1 lc rgb '#e07b00' title 'pqh-heap fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 1 lc rgb '#c0392b' title 'pqh-fast fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'qhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 1 lc rgb '#000000' title 'qhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 2 lc rgb '#1f4fd1' title 'quickhull nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 2 lc rgb '#1a9a3a' title 'pqh nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 2 lc rgb '#e07b00' title 'pqh-heap nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 2 lc rgb '#c0392b' title 'pqh-fast nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'qhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'points_added_median' with linespoints pt 7 dt 2 lc rgb '#000000' title 'qhull nfc'
set title 'median hyperplanes created'
plot 'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 1 lc rgb '#1f4fd1' title 'quickhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 1 lc rgb '#1a9a3a' title 'pqh fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 1 lc rgb '#e07b00' title 'pqh-heap fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 1 lc rgb '#c0392b' title 'pqh-fast fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'qhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 1 lc rgb '#000000' title 'qhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 2 lc rgb '#1f4fd1' title 'quickhull nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 2 lc rgb '#1a9a3a' title 'pqh nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 2 lc rgb '#e07b00' title 'pqh-heap nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 2 lc rgb '#c0392b' title 'pqh-fast nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'qhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'hyperplanes_created_median' with linespoints pt 7 dt 2 lc rgb '#000000' title 'qhull nfc'
set title 'median compute seconds'
plot 'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 1 lc rgb '#1f4fd1' title 'quickhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 1 lc rgb '#1a9a3a' title 'pqh fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 1 lc rgb '#e07b00' title 'pqh-heap fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 1 lc rgb '#c0392b' title 'pqh-fast fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'qhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 1 lc rgb '#000000' title 'qhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 2 lc rgb '#1f4fd1' title 'quickhull nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 2 lc rgb '#1a9a3a' title 'pqh nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 2 lc rgb '#e07b00' title 'pqh-heap nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 2 lc rgb '#c0392b' title 'pqh-fast nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'qhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'seconds_median' with linespoints pt 7 dt 2 lc rgb '#000000' title 'qhull nfc'
set title 'qhull / ours: points added (median and interquartile range)'
plot 'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 1 lc rgb '#1f4fd1' title 'quickhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 1 lc rgb '#1a9a3a' title 'pqh fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 1 lc rgb '#e07b00' title 'pqh-heap fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 1 lc rgb '#c0392b' title 'pqh-fast fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 2 lc rgb '#1f4fd1' title 'quickhull nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 2 lc rgb '#1a9a3a' title 'pqh nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 2 lc rgb '#e07b00' title 'pqh-heap nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_points_added_median':'ratio_points_added_q1':'ratio_points_added_q3' with yerrorlines pt 7 dt 2 lc rgb '#c0392b' title 'pqh-fast nfc'
set title 'qhull / ours: hyperplanes created (median and interquartile range)'
plot 'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 1 lc rgb '#1f4fd1' title 'quickhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 1 lc rgb '#1a9a3a' title 'pqh fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 1 lc rgb '#e07b00' title 'pqh-heap fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 1 lc rgb '#c0392b' title 'pqh-fast fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 2 lc rgb '#1f4fd1' title 'quickhull nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 2 lc rgb '#1a9a3a' title 'pqh nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 2 lc rgb '#e07b00' title 'pqh-heap nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_hyperplanes_median':'ratio_hyperplanes_q1':'ratio_hyperplanes_q3' with yerrorlines pt 7 dt 2 lc rgb '#c0392b' title 'pqh-fast nfc'
set title 'qhull / ours: compute seconds (median and interquartile range)'
plot 'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 1 lc rgb '#1f4fd1' title 'quickhull fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 1 lc rgb '#1a9a3a' title 'pqh fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 1 lc rgb '#e07b00' title 'pqh-heap fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'fc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 1 lc rgb '#c0392b' title 'pqh-fast fc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'quickhull' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 2 lc rgb '#1f4fd1' title 'quickhull nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 2 lc rgb '#1a9a3a' title 'pqh nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-heap' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 2 lc rgb '#e07b00' title 'pqh-heap nfc', \
     'fig7_summary.csv' using (strcol('algorithm') eq 'pqh-fast' && strcol('closure') eq 'nfc' ? column('group_value') : NaN):'ratio_seconds_median':'ratio_seconds_q1':'ratio_seconds_q3' with yerrorlines pt 7 dt 2 lc rgb '#c0392b' title 'pqh-fast nfc'
unset multiplot
