# Draws fig5.png: gnuplot fig5.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1500,850 font ',10'
} else {
  set terminal png size 1500,850
}
set output 'fig5.png'
set termoption noenhanced
$d0 << EOD
0.82 2394
0.82 2479
0.82 2498
0.82 2546
0.82 2601
0.82 2613
EOD
$d1 << EOD
0.08333333333 0.6995286724
0.25 0.7068503636
0.4166666667 0.7208765859
0.5833333333 0.7260992336
0.75 0.7393915132
0.9166666667 0.7468671679
EOD
$d2 << EOD
1.18 2490
1.18 2520
1.18 2619
1.18 2666
EOD
$d3 << EOD
0.125 0.6995498875
0.375 0.7178571429
0.625 0.7258495609
0.875 0.7341365462
EOD
$d4 << EOD
1.82 33
1.82 43
1.82 54
1.82 76
1.82 204
1.82 215
EOD
$d5 << EOD
0.08333333333 8.28372093
0.25 8.764705882
0.4166666667 24.67105263
0.5833333333 34.2037037
0.75 42.95348837
0.9166666667 54.54545455
EOD
$d6 << EOD
2.18 2490
2.18 2520
2.18 2619
2.18 2666
EOD
$d7 << EOD
0.125 0.6995498875
0.375 0.7178571429
0.625 0.7258495609
0.875 0.7341365462
EOD
$d8 << EOD
2.82 33
2.82 43
2.82 54
2.82 76
2.82 204
2.82 215
EOD
$d9 << EOD
0.08333333333 8.28372093
0.25 8.764705882
0.4166666667 24.67105263
0.5833333333 34.2037037
0.75 42.95348837
0.9166666667 54.54545455
EOD
$d10 << EOD
3.18 2490
3.18 2520
3.18 2619
3.18 2666
EOD
$d11 << EOD
0.125 0.6995498875
0.375 0.7178571429
0.625 0.7258495609
0.875 0.7341365462
EOD
$d12 << EOD
3.82 33
3.82 43
3.82 54
3.82 76
3.82 204
3.82 215
EOD
$d13 << EOD
0.08333333333 8.28372093
0.25 8.764705882
0.4166666667 24.67105263
0.5833333333 34.2037037
0.75 42.95348837
0.9166666667 54.54545455
EOD
$d14 << EOD
4.82 1781
4.82 1788
4.82 1800
4.82 1847
4.82 1847
4.82 1875
EOD
$d15 << EOD
5.18 1809
5.18 1828
5.18 1865
5.18 1901
EOD
$d16 << EOD
0.82 979677
0.82 983165
0.82 1066237
0.82 1068811
0.82 1094247
0.82 1130071
EOD
$d17 << EOD
0.08333333333 1.043099062
0.25 1.112384958
0.4166666667 1.123073675
0.5833333333 1.148212359
0.75 1.197809116
0.9166666667 1.252778212
EOD
$d18 << EOD
1.18 1024957
1.18 1031213
1.18 1131067
1.18 1159669
EOD
$d19 << EOD
0.125 1.067063224
0.375 1.11518028
0.625 1.17908361
0.875 1.184178244
EOD
$d20 << EOD
1.82 2061
1.82 3943
1.82 5509
1.82 9835
1.82 42887
1.82 44203
EOD
$d21 << EOD
0.08333333333 27.80173291
0.25 28.61748315
0.4166666667 120.5964413
0.5833333333 222.7667453
0.75 298.9540959
0.9166666667 571.3944687
EOD
$d22 << EOD
2.18 1024957
2.18 1031213
2.18 1131067
2.18 1159669
EOD
$d23 << EOD
0.125 1.067063224
0.375 1.11518028
0.625 1.17908361
0.875 1.184178244
EOD
$d24 << EOD
2.82 2061
2.82 3943
2.82 5509
2.82 9835
2.82 42887
2.82 44203
EOD
$d25 << EOD
0.08333333333 27.80173291
0.25 28.61748315
0.4166666667 120.5964413
0.5833333333 222.7667453
0.75 298.9540959
0.9166666667 571.3944687
EOD
$d26 << EOD
3.18 1024957
3.18 1031213
3.18 1131067
3.18 1159669
EOD
$d27 << EOD
0.125 1.067063224
0.375 1.11518028
0.625 1.17908361
0.875 1.184178244
EOD
$d28 << EOD
3.82 2061
3.82 3943
3.82 5509
3.82 9835
3.82 42887
3.82 44203
EOD
$d29 << EOD
0.08333333333 27.80173291
0.25 28.61748315
0.4166666667 120.5964413
0.5833333333 222.7667453
0.75 298.9540959
0.9166666667 571.3944687
EOD
$d30 << EOD
4.82 1177644
4.82 1178776
4.82 1186066
4.82 1227222
4.82 1227318
4.82 1228920
EOD
$d31 << EOD
5.18 1206920
5.18 1208510
5.18 1221140
5.18 1293240
EOD
$d32 << EOD
0.82 0.872872055
0.82 0.881189974
0.82 1.008317166
0.82 1.069570231
0.82 1.082454066
0.82 1.106080831
EOD
$d33 << EOD
0.08333333333 1.24908918
0.25 1.275017094
0.4166666667 1.343588545
0.5833333333 1.454186441
0.75 1.492315603
0.9166666667 1.53980737
EOD
$d34 << EOD
1.18 0.822222401
1.18 0.952402011
1.18 1.014118741
1.18 1.141519825
EOD
$d35 << EOD
0.125 1.347696349
0.375 1.382488611
0.625 1.496234245
0.875 1.682834265
EOD
$d36 << EOD
1.82 0.006582817
1.82 0.009258776
1.82 0.011194121
1.82 0.015612175
1.82 0.04520088
1.82 0.045217523
EOD
$d37 << EOD
0.08333333333 30.00745565
0.25 32.43921691
0.4166666667 92.04754046
0.5833333333 123.2921672
0.75 149.2198967
0.9166666667 197.8789
EOD
$d38 << EOD
2.18 0.81751263
2.18 0.951234151
2.18 1.020187426
2.18 1.053526862
EOD
$d39 << EOD
0.125 1.374264742
0.375 1.460259018
0.625 1.498071219
0.875 1.69252924
EOD
$d40 << EOD
2.82 0.006524165
2.82 0.00916737
2.82 0.011042841
2.82 0.015120114
2.82 0.044239575
2.82 0.044561771
EOD
$d41 << EOD
0.08333333333 30.44903256
0.25 33.14410572
0.4166666667 95.04308698
0.5833333333 124.9811926
0.75 150.7077382
0.9166666667 199.657824
EOD
$d42 << EOD
3.18 0.829854111
3.18 0.959506043
3.18 1.01433344
3.18 1.063632505
EOD
$d43 << EOD
0.125 1.382195987
0.375 1.446385
0.625 1.485156362
0.875 1.667358168
EOD
$d44 << EOD
3.82 0.006880846
3.82 0.009441335
3.82 0.011446712
3.82 0.015596165
3.82 0.04457203
3.82 0.04527395
EOD
$d45 << EOD
0.08333333333 29.97005598
0.25 32.89688962
0.4166666667 92.14203043
0.5833333333 120.5715177
0.75 146.3345595
0.9166666667 189.3082024
EOD
$d46 << EOD
4.18 0.0014360965
4.18 0.0015477395
4.18 0.0016162055
4.18 0.00183304
EOD
$d47 << EOD
0.125 754.84661
0.375 881.7050208
0.625 976.2628138
0.875 993.9799953
EOD
$d48 << EOD
4.82 1.302600587
4.82 1.356862816
4.82 1.380147438
4.82 1.381593598
4.82 1.43706231
4.82 1.466281151
EOD
$d49 << EOD
5.18 1.38366403
5.18 1.40200761
5.18 1.425016504
5.18 1.538422101
EOD
set style boxplot outliers pointtype 7
set pointsize 0.5
set boxwidth 0.3
set grid
set key top left opaque font ',9'
set logscale y
set format y '%g'
set multiplot layout 2,3 title 'fig5: 10000 points of a randomly shifted cube: the origin may be outside (ratio = qhull / ours)' . "\n" . 'filled boxes and solid lines: force closure (fc); open boxes and dashed lines: not (nfc)'
unset key
set xlabel 'algorithm'
set xrange [0.4:5.6]
set xtics ('quickhull' 1, 'pqh' 2, 'pqh-heap' 3, 'pqh-fast' 4, 'qhull' 5)
set title 'points added per input; not on the log scale: 4 zeros (pqh-fast nfc)'
plot $d0 using 1:2 with boxplot lc rgb '#1f4fd1' fs solid 0.35 border notitle, \
     $d2 using 1:2 with boxplot lc rgb '#1f4fd1' fs empty border notitle, \
     $d4 using 1:2 with boxplot lc rgb '#1a9a3a' fs solid 0.35 border notitle, \
     $d6 using 1:2 with boxplot lc rgb '#1a9a3a' fs empty border notitle, \
     $d8 using 1:2 with boxplot lc rgb '#e07b00' fs solid 0.35 border notitle, \
     $d10 using 1:2 with boxplot lc rgb '#e07b00' fs empty border notitle, \
     $d12 using 1:2 with boxplot lc rgb '#c0392b' fs solid 0.35 border notitle, \
     $d14 using 1:2 with boxplot lc rgb '#000000' fs solid 0.35 border notitle, \
     $d15 using 1:2 with boxplot lc rgb '#000000' fs empty border notitle
set title 'hyperplanes created per input; not on the log scale: 4 zeros (pqh-fast nfc)'
plot $d16 using 1:2 with boxplot lc rgb '#1f4fd1' fs solid 0.35 border notitle, \
     $d18 using 1:2 with boxplot lc rgb '#1f4fd1' fs empty border notitle, \
     $d20 using 1:2 with boxplot lc rgb '#1a9a3a' fs solid 0.35 border notitle, \
     $d22 using 1:2 with boxplot lc rgb '#1a9a3a' fs empty border notitle, \
     $d24 using 1:2 with boxplot lc rgb '#e07b00' fs solid 0.35 border notitle, \
     $d26 using 1:2 with boxplot lc rgb '#e07b00' fs empty border notitle, \
     $d28 using 1:2 with boxplot lc rgb '#c0392b' fs solid 0.35 border notitle, \
     $d30 using 1:2 with boxplot lc rgb '#000000' fs solid 0.35 border notitle, \
     $d31 using 1:2 with boxplot lc rgb '#000000' fs empty border notitle
set title 'compute seconds per input'
plot $d32 using 1:2 with boxplot lc rgb '#1f4fd1' fs solid 0.35 border notitle, \
     $d34 using 1:2 with boxplot lc rgb '#1f4fd1' fs empty border notitle, \
     $d36 using 1:2 with boxplot lc rgb '#1a9a3a' fs solid 0.35 border notitle, \
     $d38 using 1:2 with boxplot lc rgb '#1a9a3a' fs empty border notitle, \
     $d40 using 1:2 with boxplot lc rgb '#e07b00' fs solid 0.35 border notitle, \
     $d42 using 1:2 with boxplot lc rgb '#e07b00' fs empty border notitle, \
     $d44 using 1:2 with boxplot lc rgb '#c0392b' fs solid 0.35 border notitle, \
     $d46 using 1:2 with boxplot lc rgb '#c0392b' fs empty border notitle, \
     $d48 using 1:2 with boxplot lc rgb '#000000' fs solid 0.35 border notitle, \
     $d49 using 1:2 with boxplot lc rgb '#000000' fs empty border notitle
set key top left opaque font ',9'
set xlabel 'fraction of inputs, sorted by ratio'
set xrange [0:1]
set xtics autofreq
set title 'qhull / ours: points added, per input, sorted'
plot $d1 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1f4fd1' title 'quickhull', \
     $d3 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#1f4fd1' notitle, \
     $d5 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1a9a3a' title 'pqh', \
     $d7 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#1a9a3a' notitle, \
     $d9 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#e07b00' title 'pqh-heap', \
     $d11 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#e07b00' notitle, \
     $d13 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#c0392b' title 'pqh-fast', \
     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'
set title 'qhull / ours: hyperplanes created, per input, sorted'
plot $d17 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1f4fd1' title 'quickhull', \
     $d19 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#1f4fd1' notitle, \
     $d21 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1a9a3a' title 'pqh', \
     $d23 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#1a9a3a' notitle, \
     $d25 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#e07b00' title 'pqh-heap', \
     $d27 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#e07b00' notitle, \
     $d29 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#c0392b' title 'pqh-fast', \
     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'
set title 'qhull / ours: compute seconds, per input, sorted'
plot $d33 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1f4fd1' title 'quickhull', \
     $d35 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#1f4fd1' notitle, \
     $d37 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1a9a3a' title 'pqh', \
     $d39 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#1a9a3a' notitle, \
     $d41 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#e07b00' title 'pqh-heap', \
     $d43 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#e07b00' notitle, \
     $d45 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#c0392b' title 'pqh-fast', \
     $d47 using 1:2 with linespoints pt 7 ps 0.4 dt 2 lc rgb '#c0392b' notitle, \
     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'
unset multiplot
