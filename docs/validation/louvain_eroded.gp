# Made by isph with gnuplot; `gnuplot louvain_eroded.gp` in this folder makes louvain_eroded.png and louvain_eroded.svg anew.
# The data are in the axes' units (s; cm²/m).
set encoding utf8
$s0 << EOD
0.05 0.166541
0.1 0.690786
0.15 1.17972
0.2 1.10703
0.25 1.73431
0.3 1.87023
0.35 2.44967
0.4 2.53685
0.45 2.84456
0.5 3.38819
0.55 3.45293
0.6 3.53449
0.65 3.59432
0.7 3.42326
0.75 4.18991
0.8 4.51023
0.85 4.57836
0.9 4.63649
0.95 4.68229
1 4.97521
EOD
$s1 << EOD
0.05 0.164562
0.1 0.687456
0.15 1.17425
0.2 1.34507
0.25 1.72443
0.3 1.82919
0.35 2.14851
0.4 2.22258
0.45 2.29191
0.5 3.10669
0.55 2.92289
0.6 3.22139
0.65 3.28483
0.7 3.32563
0.75 3.63748
0.8 3.69325
0.85 4.00247
0.9 4.55298
0.95 4.36374
1 4.41105
EOD
set title 'Louvain erosional dam break: eroded area'
set xlabel 'time [s]'
set ylabel 'eroded area [cm²/m]'
set key outside right top vertical Left reverse samplen 2.5 spacing 1.2
set grid lt 1 lc rgb '#e6e6e6' lw 1
set border 3 lc rgb '#444444'
set tics nomirror
set autoscale xfix
set yrange [0:*]
set offsets 0, 0, graph 0.05, 0
set terminal pngcairo size 960,540 font 'DejaVu Sans,12' noenhanced
set output 'louvain_eroded.png'
plot $s0 using 1:2 with linespoints lw 2 pt 7 ps 0.7 pi 1 lc rgb '#0072B2' title 'suspension', \
     $s1 using 1:2 with linespoints lw 2 pt 5 ps 0.7 pi 1 lc rgb '#D55E00' title 'no_suspension'
set terminal svg size 960,540 dynamic font 'DejaVu Sans,12' noenhanced
set output 'louvain_eroded.svg'
replot
