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
1 0.939725962
1 0.987427206
1 1.018696349
1 1.096479361
1 1.101407058
1 1.136265375
1 1.153570932
1 1.192653973
1 1.196520535
1 1.216963922
EOD
$d19 << EOD
0.05 1.203253912
0.15 1.362410096
0.25 1.364653914
0.35 1.36770337
0.45 1.379538683
0.55 1.396166544
0.65 1.408111082
0.75 1.445664918
0.85 1.550188974
0.95 1.641209738
EOD
$d20 << EOD
2 0.03860541
2 0.046103425
2 0.046105007
2 0.048302452
2 0.04880467
2 0.050221345
2 0.050649121
2 0.052210132
2 0.055552252
2 0.058582306
EOD
$d21 << EOD
0.05 27.22906164
0.15 27.93480284
0.25 28.08083799
0.35 29.54000193
0.45 30.00361646
0.55 30.47904764
0.65 32.60035191
0.75 35.23287072
0.85 35.69545513
0.95 40.09954613
EOD
$d22 << EOD
3 0.036349993
3 0.042715155
3 0.042715876
3 0.043701658
3 0.04422634
3 0.044553484
3 0.045961643
3 0.046781538
3 0.047947193
3 0.053703002
EOD
$d23 << EOD
0.05 30.40237285
0.15 30.4728806
0.25 32.1663752
0.35 33.10960391
0.45 33.30383048
0.55 33.95100805
0.65 35.18690458
0.75 38.02762774
0.85 39.45337744
0.95 42.58761258
EOD
$d24 << EOD
4 0.03652572
4 0.043233895
4 0.043315051
4 0.044790939
4 0.045794303
4 0.046229956
4 0.046537714
4 0.047176373
4 0.048157375
4 0.055187405
EOD
$d25 << EOD
0.05 29.65323642
0.15 30.14792513
0.25 32.02598564
0.35 32.50343784
0.45 32.69225055
0.55 33.11053913
0.65 34.70016584
0.75 37.57135491
0.85 37.65049133
0.95 42.38272152
EOD
$d26 << EOD
5 1.422269761
5 1.4643166
5 1.503039453
5 1.512635694
5 1.530698767
5 1.5422874
5 1.548059419
5 1.624356013
5 1.636485168
5 1.724178008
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
