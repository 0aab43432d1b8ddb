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
0.82 0.93317177
0.82 0.975195595
0.82 1.05626536
0.82 1.117014153
0.82 1.141022666
0.82 1.15503671
EOD
$d33 << EOD
0.08333333333 1.367280205
0.25 1.41822067
0.4166666667 1.522907334
0.5833333333 1.548355008
0.75 1.688222026
0.9166666667 1.712275601
EOD
$d34 << EOD
1.18 0.912301788
1.18 1.013886758
1.18 1.14497968
1.18 1.150857191
EOD
$d35 << EOD
0.125 1.56057509
0.375 1.611879136
0.625 1.716122575
0.875 1.844099426
EOD
$d36 << EOD
1.82 0.00677307
1.82 0.009399994
1.82 0.011454577
1.82 0.01624325
1.82 0.046184909
1.82 0.046431349
EOD
$d37 << EOD
0.08333333333 33.92968694
0.25 34.8294345
0.4166666667 108.7656817
0.5833333333 138.3003982
0.75 168.0063657
0.9166666667 246.5357104
EOD
$d38 << EOD
2.18 0.923424552
2.18 0.999711427
2.18 1.127468361
2.18 1.161969645
EOD
$d39 << EOD
0.125 1.584813223
0.375 1.596463989
0.625 1.740456203
0.875 1.821887019
EOD
$d40 << EOD
2.82 0.006687478
2.82 0.009421165
2.82 0.011234977
2.82 0.015587807
2.82 0.044890068
2.82 0.045345387
EOD
$d41 << EOD
0.08333333333 34.74225804
0.25 35.83407944
0.4166666667 113.3391092
0.5833333333 141.0036318
0.75 167.6288262
0.9166666667 249.6910829
EOD
$d42 << EOD
3.18 0.913187038
3.18 1.001337911
3.18 1.119790593
3.18 1.16367482
EOD
$d43 << EOD
0.125 1.594124633
0.375 1.595679387
0.625 1.737629161
0.875 1.842311743
EOD
$d44 << EOD
3.82 0.007133058
3.82 0.009857128
3.82 0.01158131
3.82 0.015887059
3.82 0.045322332
3.82 0.046114915
EOD
$d45 << EOD
0.08333333333 34.16250764
0.25 35.49231013
0.4166666667 111.2042297
0.5833333333 136.7869921
0.75 160.2149054
0.9166666667 234.0936558
EOD
$d46 << EOD
4.18 0.0015225915
4.18 0.0015812085
4.18 0.0016326165
4.18 0.001894867
EOD
$d47 << EOD
0.125 887.8592556
0.375 1065.745663
0.625 1173.180321
0.875 1173.543112
EOD
$d48 << EOD
4.82 1.575401136
4.82 1.57925883
4.82 1.58417256
4.82 1.608594263
4.82 1.669803624
4.82 1.766708159
EOD
$d49 << EOD
5.18 1.682375204
5.18 1.739953954
5.18 1.786826767
5.18 1.855042695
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
