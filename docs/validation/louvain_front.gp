# Made by isph with gnuplot; `gnuplot louvain_front.gp` in this folder makes louvain_front.png and louvain_front.svg anew.
# The data are in the axes' units (s; m).
set encoding utf8
$s0 << EOD
0.05 1.025
0.1 1.07
0.15 1.135
0.2 1.185
0.25 1.2
0.3 1.27
0.35 1.305
0.4 1.33
0.45 1.37
0.5 1.385
0.55 1.445
0.6 1.465
0.65 1.505
0.7 1.53
0.75 1.57
0.8 1.6
0.85 1.62
0.9 1.66
0.95 1.68
1 1.725
EOD
$s1 << EOD
0.05 1.025
0.1 1.07
0.15 1.14
0.2 1.2
0.25 1.25
0.3 1.295
0.35 1.315
0.4 1.36
0.45 1.38
0.5 1.4
0.55 1.42
0.6 1.46
0.65 1.48
0.7 1.55
0.75 1.56
0.8 1.585
0.85 1.635
0.9 1.67
0.95 1.705
1 1.73
EOD
set title 'Louvain erosional dam break: wave front'
set xlabel 'time [s]'
set ylabel 'front x [m]'
set key outside right top vertical Left reverse samplen 2.5 spacing 1.2
set grid lt 1 lc rgb '#e6e6e6' lw 1
set border 3 lc rgb '#444444'
set tics nomirror
set autoscale xfix
set yrange [0:*]
set offsets 0, 0, graph 0.05, 0
set terminal pngcairo size 960,540 font 'DejaVu Sans,12' noenhanced
set output 'louvain_front.png'
plot $s0 using 1:2 with linespoints lw 2 pt 7 ps 0.7 pi 1 lc rgb '#0072B2' title 'suspension', \
     $s1 using 1:2 with linespoints lw 2 pt 5 ps 0.7 pi 1 lc rgb '#D55E00' title 'no_suspension'
set terminal svg size 960,540 dynamic font 'DejaVu Sans,12' noenhanced
set output 'louvain_front.svg'
replot
