# fuzzyface plot membership: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 660,560 noenhanced font 'Sans,10'
set termoption noenhanced
$fap12 << EOD
45.3 0 0 0
48 0 0 0
56 1 0 0
64 1 0 0
72 0 0 0
78 0 0 0
86 0 1 0
94 0 1 0
102 0 0 0
104.7 0 0 0
EOD
$fap13 << EOD
46.9 0 0 0
49 0 0 0
56.33333333 1 0 0
63.66666667 1 0 0
69 0.2727272727 0 0
70 0.1363636364 0.1363636364 0.1363636364
71 0 0.2727272727 0
76.33333333 0 1 0
83.66666667 0 1 0
91 0 0 0
93.1 0 0 0
EOD
$fap41 << EOD
7.75 0 0 0
10 0 0 0
20 1 0 0
25 1 0 0
30 1 0.5 0.5
32.5 0.75 0.75 0.75
35 0.5 1 0.5
40 0 1 0
45 0 1 0
55 0 0 0
57.25 0 0 0
EOD
$fap53 << EOD
-3.2 0 0 0
-2 0 0 0
-0.6666666667 1 0 0
0.6666666667 1 0 0
2 0 0 0
18 0 0 0
19.33333333 0 1 0
20.66666667 0 1 0
22 0 0 0
23.2 0 0 0
EOD
set yrange [0:1.15]
set ytics 0,0.25,1
set ylabel 'membership'
set grid ytics lc rgb '#dddddd'
set multiplot layout 2,2 title 'Fuzzy sets per FAP: smile vs grin' font ',12' margins 0.1181818182,0.9757575758,0.08571428571,0.8428571429 spacing 0.1454545455,0.1571428571
unset key
set object 1 rect from screen 0.246969697,0.9232142857 to screen 0.2893939394,0.9410714286 fc rgb '#9e9e9e' fs transparent solid 0.45 noborder
set label 1 'overlap (min)' at screen 0.3015151515,0.9321428571 left
set arrow 1 from screen 0.4757575758,0.9321428571 to screen 0.5181818182,0.9321428571 nohead lw 2 lc rgb '#0072b2'
set label 2 'smile' at screen 0.5303030303,0.9321428571 left
set arrow 2 from screen 0.6196969697,0.9321428571 to screen 0.6621212121,0.9321428571 nohead lw 2 lc rgb '#d55e00' dt 2
set label 3 'grin' at screen 0.6742424242,0.9321428571 left
set title 'FAP 12 raise_l_cornerlip   S = 0.000'
set xlabel 'value (MNS)'
set xrange [45.3:104.7]
set xtics 20
plot $fap12 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap12 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap12 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
unset object
unset arrow
unset label
set title 'FAP 13 raise_r_cornerlip   S = 0.005'
set xlabel 'value (MNS)'
set xrange [46.9:93.1]
set xtics 20
plot $fap13 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap13 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap13 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 41 lift_l_cheek   S = 0.164'
set xlabel 'value (ENS)'
set xrange [7.75:57.25]
set xtics 20
plot $fap41 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap41 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap41 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 53 stretch_l_cornerlip_o   S = 0.000'
set xlabel 'value (MW)'
set xrange [-3.2:23.2]
set xtics 10
plot $fap53 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap53 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap53 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
unset multiplot
