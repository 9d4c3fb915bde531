# fuzzyface plot membership: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 1320,1060 noenhanced font 'Sans,10'
set output 'membership-disappointment-joy.png'
set termoption noenhanced
$fap3 << EOD
-28.95 0 0 0
-24 0 0 0
-8 1 0 0
0 1 0 0
0 1 1 1
8 1 1 1
24 0 1 0
60 0 1 0
75 0 0 0
79.95 0 0 0
EOD
$fap19 << EOD
-30.415 0 0 0
-26.3 0 0 0
-8.766666667 0 1 0
8.766666667 0 1 0
20 0 0.3593155894 0
22.42873832 0.2207943925 0.2207943925 0.2207943925
26.3 0.5727272727 0 0
31 1 0 0
45 1 0 0
56 0 0 0
60.115 0 0 0
EOD
$fap20 << EOD
-30.415 0 0 0
-26.3 0 0 0
-8.766666667 0 1 0
8.766666667 0 1 0
20 0 0.3593155894 0
22.42873832 0.2207943925 0.2207943925 0.2207943925
26.3 0.5727272727 0 0
31 1 0 0
45 1 0 0
56 0 0 0
60.115 0 0 0
EOD
$fap21 << EOD
-11.74 0 0 0
-8.8 0 0 0
-2.933333333 1 0 0
2.933333333 1 0 0
8.8 0 0 0
18 0 0 0
28 0 1 0
40 0 1 0
50 0 0 0
52.94 0 0 0
EOD
$fap22 << EOD
-11.74 0 0 0
-8.8 0 0 0
-2.933333333 1 0 0
2.933333333 1 0 0
8.8 0 0 0
18 0 0 0
28 0 1 0
40 0 1 0
50 0 0 0
52.94 0 0 0
EOD
$fap31 << EOD
-34.94 0 0 0
-28.8 0 0 0
-9.6 0 1 0
9.6 0 1 0
28.8 0 0 0
34 0 0 0
52 1 0 0
75 1 0 0
94 0 0 0
100.14 0 0 0
EOD
$fap32 << EOD
-34.94 0 0 0
-28.8 0 0 0
-9.6 0 1 0
9.6 0 1 0
28.8 0 0 0
34 0 0 0
52 1 0 0
75 1 0 0
94 0 0 0
100.14 0 0 0
EOD
$fap37 << EOD
-12.9 0 0 0
-10 0 0 0
-3.333333333 0 1 0
3.333333333 0 1 0
10 0 0 0
17 0 0 0
27 1 0 0
38 1 0 0
48 0 0 0
50.9 0 0 0
EOD
$fap38 << EOD
-12.9 0 0 0
-10 0 0 0
-3.333333333 0 1 0
3.333333333 0 1 0
10 0 0 0
17 0 0 0
27 1 0 0
38 1 0 0
48 0 0 0
50.9 0 0 0
EOD
$fap41 << EOD
-13.64 0 0 0
-8.8 0 0 0
-2.933333333 1 0 0
2.933333333 1 0 0
8.8 0 0 0
32 0 0 0
49 0 1 0
70 0 1 0
88 0 0 0
92.84 0 0 0
EOD
$fap42 << EOD
-13.64 0 0 0
-8.8 0 0 0
-2.933333333 1 0 0
2.933333333 1 0 0
8.8 0 0 0
32 0 0 0
49 0 1 0
70 0 1 0
88 0 0 0
92.84 0 0 0
EOD
$fap52 << EOD
-19.51 0 0 0
-16.2 0 0 0
-5.4 0 1 0
5.4 0 1 0
16.2 0 0 0
18 0 0 0
28 1 0 0
40 1 0 0
50 0 0 0
53.31 0 0 0
EOD
$fap53 << EOD
-11.335 0 0 0
-8.7 0 0 0
-2.9 1 0 0
2.9 1 0 0
8.7 0 0 0
16 0 0 0
24 0 1 0
35 0 1 0
44 0 0 0
46.635 0 0 0
EOD
$fap54 << EOD
-11.335 0 0 0
-8.7 0 0 0
-2.9 1 0 0
2.9 1 0 0
8.7 0 0 0
16 0 0 0
24 0 1 0
35 0 1 0
44 0 0 0
46.635 0 0 0
EOD
$fap59 << EOD
-98.65 0 0 0
-85 0 0 0
-68 1 0 0
-48 1 0 0
-31 0 0 0
68 0 0 0
105 0 1 0
150 0 1 0
188 0 0 0
201.65 0 0 0
EOD
$fap60 << EOD
-98.65 0 0 0
-85 0 0 0
-68 1 0 0
-48 1 0 0
-31 0 0 0
68 0 0 0
105 0 1 0
150 0 1 0
188 0 0 0
201.65 0 0 0
EOD
set yrange [0:1.15]
set ytics 0,0.25,1
set ylabel 'membership'
set grid ytics lc rgb '#dddddd'
set multiplot layout 4,4 title 'Fuzzy sets per FAP: disappointment vs joy' font ',12' margins 0.05909090909,0.9878787879,0.04528301887,0.9169811321 spacing 0.07272727273,0.08301886792
unset key
set object 1 rect from screen 0.3522727273,0.9594339623 to screen 0.3734848485,0.9688679245 fc rgb '#9e9e9e' fs transparent solid 0.45 noborder
set label 1 'overlap (min)' at screen 0.3795454545,0.9641509434 left
set arrow 1 from screen 0.4666666667,0.9641509434 to screen 0.4878787879,0.9641509434 nohead lw 2 lc rgb '#0072b2'
set label 2 'disappointment' at screen 0.4939393939,0.9641509434 left
set arrow 2 from screen 0.5863636364,0.9641509434 to screen 0.6075757576,0.9641509434 nohead lw 2 lc rgb '#d55e00' dt 2
set label 3 'joy' at screen 0.6136363636,0.9641509434 left
set title 'FAP 3 open_jaw   S = 0.192'
set xlabel 'value (MNS)'
set xrange [-28.95:79.95]
set xtics 50
plot $fap3 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap3 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap3 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
unset object
unset arrow
unset label
set title 'FAP 19 close_t_l_eyelid   S = 0.012'
set xlabel 'value (IRISD)'
set xrange [-30.415:60.115]
set xtics 50
plot $fap19 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap19 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap19 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 20 close_t_r_eyelid   S = 0.012'
set xlabel 'value (IRISD)'
set xrange [-30.415:60.115]
set xtics 50
plot $fap20 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap20 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap20 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 21 close_b_l_eyelid   S = 0.000'
set xlabel 'value (IRISD)'
set xrange [-11.74:52.94]
set xtics 20
plot $fap21 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap21 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap21 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 22 close_b_r_eyelid   S = 0.000'
set xlabel 'value (IRISD)'
set xrange [-11.74:52.94]
set xtics 20
plot $fap22 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap22 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap22 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 31 raise_l_i_eyebrow   S = 0.000'
set xlabel 'value (ENS)'
set xrange [-34.94:100.14]
set xtics 50
plot $fap31 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap31 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap31 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 32 raise_r_i_eyebrow   S = 0.000'
set xlabel 'value (ENS)'
set xrange [-34.94:100.14]
set xtics 50
plot $fap32 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap32 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap32 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 37 squeeze_l_eyebrow   S = 0.000'
set xlabel 'value (ES)'
set xrange [-12.9:50.9]
set xtics 20
plot $fap37 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap37 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap37 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 38 squeeze_r_eyebrow   S = 0.000'
set xlabel 'value (ES)'
set xrange [-12.9:50.9]
set xtics 20
plot $fap38 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap38 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap38 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 41 lift_l_cheek   S = 0.000'
set xlabel 'value (ENS)'
set xrange [-13.64:92.84]
set xtics 50
plot $fap41 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap41 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap41 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 42 lift_r_cheek   S = 0.000'
set xlabel 'value (ENS)'
set xrange [-13.64:92.84]
set xtics 50
plot $fap42 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap42 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap42 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 52 raise_b_midlip_o   S = 0.000'
set xlabel 'value (MNS)'
set xrange [-19.51:53.31]
set xtics 20
plot $fap52 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap52 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap52 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 53 stretch_l_cornerlip_o   S = 0.000'
set xlabel 'value (MW)'
set xrange [-11.335:46.635]
set xtics 20
plot $fap53 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap53 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap53 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 54 stretch_r_cornerlip_o   S = 0.000'
set xlabel 'value (MW)'
set xrange [-11.335:46.635]
set xtics 20
plot $fap54 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap54 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap54 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 59 raise_l_cornerlip_o   S = 0.000'
set xlabel 'value (MNS)'
set xrange [-98.65:201.65]
set xtics 100
plot $fap59 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap59 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap59 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 60 raise_r_cornerlip_o   S = 0.000'
set xlabel 'value (MNS)'
set xrange [-98.65:201.65]
set xtics 100
plot $fap60 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap60 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap60 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
unset multiplot
