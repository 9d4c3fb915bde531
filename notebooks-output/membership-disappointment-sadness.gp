# fuzzyface plot membership: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 990,810 noenhanced font 'Sans,10'
set output 'membership-disappointment-sadness.png'
set termoption noenhanced
$fap19 << EOD
17.25 0 0 0
20 0 0 0
27 0.6363636364 0 0
31 1 0.2666666667 0.2666666667
42 1 1 1
45 1 1 1
56 0 1 0
60 0 1 0
75 0 0 0
77.75 0 0 0
EOD
$fap20 << EOD
17.25 0 0 0
20 0 0 0
27 0.6363636364 0 0
31 1 0.2666666667 0.2666666667
42 1 1 1
45 1 1 1
56 0 1 0
60 0 1 0
75 0 0 0
77.75 0 0 0
EOD
$fap31 << EOD
29.45 0 0 0
34 0 0 0
45 0.6111111111 0 0
52 1 0.28 0.28
70 1 1 1
75 1 1 1
94 0 1 0
100 0 1 0
125 0 0 0
129.55 0 0 0
EOD
$fap32 << EOD
29.45 0 0 0
34 0 0 0
45 0.6111111111 0 0
52 1 0.28 0.28
70 1 1 1
75 1 1 1
94 0 1 0
100 0 1 0
125 0 0 0
129.55 0 0 0
EOD
$fap37 << EOD
14.75 0 0 0
17 0 0 0
22 0.5 0 0
27 1 0.3846153846 0.3846153846
35 1 1 1
38 1 1 1
48 0 1 0
50 0 1 0
62 0 0 0
64.25 0 0 0
EOD
$fap38 << EOD
14.75 0 0 0
17 0 0 0
22 0.5 0 0
27 1 0.3846153846 0.3846153846
35 1 1 1
38 1 1 1
48 0 1 0
50 0 1 0
62 0 0 0
64.25 0 0 0
EOD
$fap52 << EOD
-8.35 0 0 0
-5 0 0 0
0 0 1 0
18 0 1 0
28 1 1 1
40 1 1 1
50 0 1 0
62 0 0 0
65.35 0 0 0
EOD
$fap59 << EOD
-116.05 0 0 0
-112 0 0 0
-90 0 1 0
-85 0 1 0
-68 1 1 1
-63 1 1 1
-48 1 0.347826087 0.347826087
-40 0.5294117647 0 0
-31 0 0 0
-26.95 0 0 0
EOD
$fap60 << EOD
-116.05 0 0 0
-112 0 0 0
-90 0 1 0
-85 0 1 0
-68 1 1 1
-63 1 1 1
-48 1 0.347826087 0.347826087
-40 0.5294117647 0 0
-31 0 0 0
-26.95 0 0 0
EOD
set yrange [0:1.15]
set ytics 0,0.25,1
set ylabel 'membership'
set grid ytics lc rgb '#dddddd'
set multiplot layout 3,3 title 'Fuzzy sets per FAP: disappointment vs sadness' font ',12' margins 0.07878787879,0.9838383838,0.05925925926,0.8913580247 spacing 0.09696969697,0.1086419753
unset key
set object 1 rect from screen 0.2888888889,0.9469135802 to screen 0.3171717172,0.9592592593 fc rgb '#9e9e9e' fs transparent solid 0.45 noborder
set label 1 'overlap (min)' at screen 0.3252525253,0.9530864198 left
set arrow 1 from screen 0.4414141414,0.9530864198 to screen 0.4696969697,0.9530864198 nohead lw 2 lc rgb '#0072b2'
set label 2 'disappointment' at screen 0.4777777778,0.9530864198 left
set arrow 2 from screen 0.601010101,0.9530864198 to screen 0.6292929293,0.9530864198 nohead lw 2 lc rgb '#d55e00' dt 2
set label 3 'sadness' at screen 0.6373737374,0.9530864198 left
set title 'FAP 19 close_t_l_eyelid   S = 0.381'
set xlabel 'value (IRISD)'
set xrange [17.25:77.75]
set xtics 20
plot $fap19 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap19 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap19 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
unset object
unset arrow
unset label
set title 'FAP 20 close_t_r_eyelid   S = 0.381'
set xlabel 'value (IRISD)'
set xrange [17.25:77.75]
set xtics 20
plot $fap20 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap20 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap20 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 31 raise_l_i_eyebrow   S = 0.388'
set xlabel 'value (ENS)'
set xrange [29.45:129.55]
set xtics 50
plot $fap31 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap31 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap31 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 32 raise_r_i_eyebrow   S = 0.388'
set xlabel 'value (ENS)'
set xrange [29.45:129.55]
set xtics 50
plot $fap32 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap32 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap32 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 37 squeeze_l_eyebrow   S = 0.426'
set xlabel 'value (ES)'
set xrange [14.75:64.25]
set xtics 20
plot $fap37 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap37 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap37 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 38 squeeze_r_eyebrow   S = 0.426'
set xlabel 'value (ES)'
set xrange [14.75:64.25]
set xtics 20
plot $fap38 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap38 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap38 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 52 raise_b_midlip_o   S = 0.376'
set xlabel 'value (MNS)'
set xrange [-8.35:65.35]
set xtics 20
plot $fap52 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap52 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap52 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 59 raise_l_cornerlip_o   S = 0.407'
set xlabel 'value (MNS)'
set xrange [-116.05:-26.95]
set xtics 50
plot $fap59 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap59 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap59 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
set title 'FAP 60 raise_r_cornerlip_o   S = 0.407'
set xlabel 'value (MNS)'
set xrange [-116.05:-26.95]
set xtics 50
plot $fap60 using 1:4 with filledcurves y=0 fs transparent solid 0.45 noborder lc rgb '#9e9e9e' notitle, \
     $fap60 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle, \
     $fap60 using 1:3 with lines lw 2 dt 2 lc rgb '#d55e00' notitle
unset multiplot
