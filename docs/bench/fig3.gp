# Draws fig3.png: gnuplot fig3.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1500,850 font ',10'
} else {
  set terminal png size 1500,850
}
set output 'fig3.png'
set termoption noenhanced
$d0 << EOD
1 2481
1 2486
1 2501
1 2525
1 2537
1 2555
1 2566
1 2575
1 2598
1 2683
EOD
$d1 << EOD
0.05 0.6889915319
0.15 0.6984718599
0.25 0.7109156337
0.35 0.7112236945
0.45 0.7130097087
0.55 0.7226924627
0.65 0.7232952306
0.75 0.7247524752
0.85 0.7385518591
0.95 0.7453740949
EOD
$d2 << EOD
2 170
2 185
2 189
2 191
2 193
2 196
2 198
2 200
2 200
2 206
EOD
$d3 << EOD
0.05 8.90776699
0.15 8.95
0.25 8.965
0.35 9.407407407
0.45 9.454081633
0.55 9.464646465
0.65 9.581151832
0.75 9.777202073
0.85 9.864864865
0.95 10.8
EOD
$d4 << EOD
3 170
3 185
3 189
3 191
3 193
3 196
3 198
3 200
3 200
3 206
EOD
$d5 << EOD
0.05 8.90776699
0.15 8.95
0.25 8.965
0.35 9.407407407
0.45 9.454081633
0.55 9.464646465
0.65 9.581151832
0.75 9.777202073
0.85 9.864864865
0.95 10.8
EOD
$d6 << EOD
4 170
4 185
4 189
4 191
4 193
4 196
4 198
4 200
4 200
4 206
EOD
$d7 << EOD
0.05 8.90776699
0.15 8.95
0.25 8.965
0.35 9.407407407
0.45 9.454081633
0.55 9.464646465
0.65 9.581151832
0.75 9.777202073
0.85 9.864864865
0.95 10.8
EOD
$d8 << EOD
5 1778
5 1790
5 1793
5 1825
5 1830
5 1835
5 1836
5 1853
5 1874
5 1887
EOD
$d9 << EOD
1 996847
1 1046043
1 1046043
1 1063411
1 1065987
1 1091391
1 1092745
1 1093307
1 1107765
1 1150909
EOD
$d10 << EOD
0.05 1.030371333
0.15 1.06461569
0.25 1.074342068
0.35 1.077024111
0.45 1.120274287
0.55 1.127997088
0.65 1.133565419
0.75 1.156727324
0.85 1.165378479
0.95 1.218076596
EOD
$d11 << EOD
2 30135
2 36999
2 37457
2 38241
2 38435
2 38577
2 41139
2 42355
2 43061
2 48281
EOD
$d12 << EOD
0.05 25.0277749
0.15 27.84426868
0.25 28.19804463
0.35 28.95821483
0.45 29.13155507
0.55 29.25817614
0.65 32.54494487
0.75 33.94843231
0.85 34.16330171
0.95 39.07476356
EOD
$d13 << EOD
3 30135
3 36999
3 37457
3 38241
3 38435
3 38577
3 41139
3 42355
3 43061
3 48281
EOD
$d14 << EOD
0.05 25.0277749
0.15 27.84426868
0.25 28.19804463
0.35 28.95821483
0.45 29.13155507
0.55 29.25817614
0.65 32.54494487
0.75 33.94843231
0.85 34.16330171
0.95 39.07476356
EOD
$d15 << EOD
4 30135
4 36999
4 37457
4 38241
4 38435
4 38577
4 41139
4 42355
4 43061
4 48281
EOD
$d16 << EOD
0.05 25.0277749
0.15 27.84426868
0.25 28.19804463
0.35 28.95821483
0.45 29.13155507
0.55 29.25817614
0.65 32.54494487
0.75 33.94843231
0.85 34.16330171
0.95 39.07476356
EOD
$d17 << EOD
5 1123808
5 1124538
5 1177518
5 1179344
5 1191312
5 1208366
5 1214236
5 1219036
5 1264008
5 1298222
EOD
$d18 << EOD
1 0.686991772
1 0.726266915
1 0.796770465
1 0.846230011
1 0.888980232
1 0.891664442
1 0.922691975
1 0.927398471
1 0.977125728
1 1.004802081
EOD
$d19 << EOD
0.05 1.583055722
0.15 1.650866413
0.25 1.651945553
0.35 1.667539069
0.45 1.775683301
0.55 1.832003647
0.65 1.8956297
0.75 1.967200418
0.85 2.028570986
0.95 2.193375535
EOD
$d20 << EOD
2 0.032075412
2 0.036246137
2 0.036898061
2 0.038352544
2 0.038615234
2 0.03975538
2 0.040858473
2 0.045146371
2 0.045375427
2 0.069196026
EOD
$d21 << EOD
0.05 25.25602908
0.15 30.78786902
0.25 34.10826381
0.35 35.93759081
0.45 36.1830303
0.55 38.82635115
0.65 40.1179363
0.75 43.74643158
0.85 49.32593875
0.95 51.34044663
EOD
$d22 << EOD
3 0.028496838
3 0.032704372
3 0.033543462
3 0.034204392
3 0.034379827
3 0.035687091
3 0.036710423
3 0.040825661
3 0.040858763
3 0.042263623
EOD
$d23 << EOD
0.05 37.96228597
0.15 40.01239588
0.25 40.03443651
0.35 40.63466355
0.45 41.35037938
0.55 43.03110431
0.65 44.98325586
0.75 46.61748245
0.85 48.12140443
0.95 57.78767378
EOD
$d24 << EOD
4 0.028736595
4 0.033084386
4 0.033554283
4 0.035427846
4 0.036326049
4 0.036540118
4 0.036949057
4 0.038612019
4 0.041079164
4 0.043377868
EOD
$d25 << EOD
0.05 35.47027523
0.15 37.71710807
0.25 38.23229862
0.35 39.765476
0.45 40.32739047
0.55 42.53684028
0.65 45.26095476
0.75 48.10588565
0.85 52.43434724
0.95 57.30553596
EOD
$d26 << EOD
5 1.393611576
5 1.397012703
5 1.407305243
5 1.428712579
5 1.538624917
5 1.614158501
5 1.63353251
5 1.646765978
5 1.747616845
5 1.904732667
EOD
set style boxplot outliers pointtype 7
set pointsize 0.5
set boxwidth 0.5
set grid
set key top left opaque font ',9'
set logscale y
set format y '%g'
set multiplot layout 2,3 title 'fig3: 10000 points uniform in [-0.5, 0.5]^6, origin inside (ratio = qhull / ours)'
unset key
set xlabel 'algorithm'
set xrange [0.4:5.6]
set xtics ('quickhull' 1, 'pqh' 2, 'pqh-heap' 3, 'pqh-fast' 4, 'qhull' 5)
set title 'points added per input'
plot $d0 using 1:2 with boxplot lc rgb '#1f4fd1' fs solid 0.35 border notitle, \
     $d2 using 1:2 with boxplot lc rgb '#1a9a3a' fs solid 0.35 border notitle, \
     $d4 using 1:2 with boxplot lc rgb '#e07b00' fs solid 0.35 border notitle, \
     $d6 using 1:2 with boxplot lc rgb '#c0392b' fs solid 0.35 border notitle, \
     $d8 using 1:2 with boxplot lc rgb '#000000' fs solid 0.35 border notitle
set title 'hyperplanes created per input'
plot $d9 using 1:2 with boxplot lc rgb '#1f4fd1' fs solid 0.35 border notitle, \
     $d11 using 1:2 with boxplot lc rgb '#1a9a3a' fs solid 0.35 border notitle, \
     $d13 using 1:2 with boxplot lc rgb '#e07b00' fs solid 0.35 border notitle, \
     $d15 using 1:2 with boxplot lc rgb '#c0392b' fs solid 0.35 border notitle, \
     $d17 using 1:2 with boxplot lc rgb '#000000' fs solid 0.35 border notitle
set title 'compute seconds per input'
plot $d18 using 1:2 with boxplot lc rgb '#1f4fd1' fs solid 0.35 border notitle, \
     $d20 using 1:2 with boxplot lc rgb '#1a9a3a' fs solid 0.35 border notitle, \
     $d22 using 1:2 with boxplot lc rgb '#e07b00' fs solid 0.35 border notitle, \
     $d24 using 1:2 with boxplot lc rgb '#c0392b' fs solid 0.35 border notitle, \
     $d26 using 1:2 with boxplot lc rgb '#000000' fs solid 0.35 border notitle
set key top left opaque font ',9'
set xlabel 'fraction of inputs, sorted by ratio'
set xrange [0:1]
set xtics autofreq
set title 'qhull / ours: points added, per input, sorted'
plot $d1 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1f4fd1' title 'quickhull', \
     $d3 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1a9a3a' title 'pqh', \
     $d5 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#e07b00' title 'pqh-heap', \
     $d7 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#c0392b' title 'pqh-fast', \
     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'
set title 'qhull / ours: hyperplanes created, per input, sorted'
plot $d10 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1f4fd1' title 'quickhull', \
     $d12 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1a9a3a' title 'pqh', \
     $d14 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#e07b00' title 'pqh-heap', \
     $d16 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#c0392b' title 'pqh-fast', \
     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'
set title 'qhull / ours: compute seconds, per input, sorted'
plot $d19 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1f4fd1' title 'quickhull', \
     $d21 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#1a9a3a' title 'pqh', \
     $d23 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#e07b00' title 'pqh-heap', \
     $d25 using 1:2 with linespoints pt 7 ps 0.4 dt 1 lc rgb '#c0392b' title 'pqh-fast', \
     1 with lines dt 3 lc rgb '#808080' title 'qhull = ours'
unset multiplot
