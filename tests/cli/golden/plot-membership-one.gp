# fuzzyface plot membership: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 660,310 noenhanced font 'Sans,10'
set termoption noenhanced
$fap12 << EOD
-43.2 0
-42 0
-34 1
-26 1
-18 0
-16.8 0
EOD
$fap31 << EOD
-44.4 0
-44 0
-41.33333333 1
-38.66666667 1
-36 0
-35.6 0
EOD
set yrange [0:1.15]
set ytics 0,0.25,1
set ylabel 'membership'
set grid ytics lc rgb '#dddddd'
set multiplot layout 1,2 title 'frown alone' font ',12' margins 0.1181818182,0.9757575758,0.1548387097,0.7161290323 spacing 0.1454545455,0.2838709677
unset key
set arrow 1 from screen 0.428030303,0.8774193548 to screen 0.4704545455,0.8774193548 nohead lw 2 lc rgb '#0072b2'
set label 2 'frown' at screen 0.4825757576,0.8774193548 left
set title 'FAP 12 raise_l_cornerlip'
set xlabel 'value (MNS)'
set xrange [-43.2:-16.8]
set xtics 10
plot $fap12 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle
unset object
unset arrow
unset label
set title 'FAP 31 raise_l_i_eyebrow'
set xlabel 'value (ENS)'
set xrange [-44.4:-35.6]
set xtics 5
plot $fap31 using 1:2 with lines lw 2 lc rgb '#0072b2' notitle
unset multiplot
