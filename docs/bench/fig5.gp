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
0.82 0.73321743
0.82 0.7489896
0.82 0.884252787
0.82 0.919809188
0.82 0.938675418
0.82 0.97232929
EOD
$d33 << EOD
0.08333333333 1.734226054
0.25 1.799007035
0.4166666667 1.903382648
0.5833333333 2.041192571
0.75 2.188521063
0.9166666667 2.276309871
EOD
$d34 << EOD
1.18 0.709604758
1.18 0.858187126
1.18 0.900493078
1.18 0.938258553
EOD
$d35 << EOD
0.125 1.879873803
0.375 1.929829158
0.625 2.035779666
0.875 2.37805023
EOD
$d36 << EOD
1.82 0.005742541
1.82 0.007851514
1.82 0.009618224
1.82 0.012872059
1.82 0.035704875
1.82 0.036318175
EOD
$d37 << EOD
0.08333333333 46.94433077
0.25 50.55136645
0.4166666667 136.0115618
0.5833333333 175.5712573
0.75 214.7660678
0.9166666667 279.4341023
EOD
$d38 << EOD
2.18 0.71163551
2.18 0.840719803
2.18 0.91627095
2.18 0.928518167
EOD
$d39 << EOD
0.125 1.84750302
0.375 1.950073544
0.625 2.078076304
0.875 2.371264129
EOD
$d40 << EOD
2.82 0.005610981
2.82 0.007687702
2.82 0.009346405
2.82 0.01236411
2.82 0.034147555
2.82 0.035010651
EOD
$d41 << EOD
0.08333333333 48.6975355
0.25 52.85679224
0.4166666667 141.5992617
0.5833333333 180.6773493
0.75 219.3423715
0.9166666667 285.9859602
EOD
$d42 << EOD
3.18 0.719593007
3.18 0.857199391
3.18 0.911915553
3.18 0.920166589
EOD
$d43 << EOD
0.125 1.856326873
0.375 1.967772721
0.625 2.038125458
0.875 2.345041908
EOD
$d44 << EOD
3.82 0.00598763
3.82 0.00808046
3.82 0.009761076
3.82 0.01273133
3.82 0.03457591
3.82 0.035731154
EOD
$d45 << EOD
0.08333333333 47.71557112
0.25 52.20195853
0.4166666667 137.5150002
0.5833333333 173.0017962
0.75 208.681039
0.9166666667 267.9961502
EOD
$d46 << EOD
4.18 0.001547726
4.18 0.001598554
4.18 0.001659674
4.18 0.001953516
EOD
$d47 << EOD
0.125 863.8146593
0.375 1052.6645
0.625 1093.742269
0.875 1132.697871
EOD
$d48 << EOD
4.82 1.604661789
4.82 1.686238788
4.82 1.688683681
4.82 1.70493242
4.82 1.750748848
4.82 1.80493022
EOD
$d49 << EOD
5.18 1.687475758
5.18 1.692813347
5.18 1.747079901
5.18 1.810678713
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
