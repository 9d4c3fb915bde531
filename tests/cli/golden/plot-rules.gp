# fuzzyface plot rules: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 640,280 noenhanced font 'Sans,10'
set termoption noenhanced
$v1t1 << EOD
0 1
0.001 1
1 1
1.999 1
2 1
2.001 0.9996666667
3 0.6666666667
4 0.3333333333
4.999 0.0003333333333
5 0
5.001 0
6 0
7 0
7.999 0
8 0
8.001 0
9 0
10 0
EOD
$v1t2 << EOD
0 0
0.001 0
1 0
1.999 0
2 0
2.001 0.0003333333333
3 0.3333333333
4 0.6666666667
4.999 0.9996666667
5 1
5.001 0.9996666667
6 0.6666666667
7 0.3333333333
7.999 0.0003333333333
8 0
8.001 0
9 0
10 0
EOD
$v1t3 << EOD
0 1.266416555e-14
0.001 1.276587883e-14
1 2.289734846e-11
1.999 1.513886589e-08
2 1.522997974e-08
2.001 1.532162665e-08
3 3.726653172e-06
4 0.0003354626279
4.999 0.01107571395
5 0.01110899654
5.001 0.011142368
6 0.1353352832
7 0.6065306597
7.999 0.9999995
8 1
8.001 0.9999995
9 0.6065306597
10 0.1353352832
EOD
$v2t1 << EOD
-0.5 0
-0.5 1
EOD
$v2t2 << EOD
0.75 0
0.75 1
EOD
set yrange [0:1.5]
set ytics 0,0.5,1
set ylabel 'membership'
set grid ytics lc rgb '#dddddd'
set key top right opaque font ',8' samplen 2
set multiplot layout 1,2 title 'Terms of the rule base plotfix' font ',12'
set title 'input x'
set xrange [-0.4:10.4]
plot $v1t1 using 1:2 with lines lw 2 lc rgb '#0072b2' title 'low', \
     $v1t2 using 1:2 with lines lw 2 lc rgb '#d55e00' title 'mid', \
     $v1t3 using 1:2 with lines lw 2 lc rgb '#009e73' title 'high'
set title 'output y'
set xrange [-1.08:1.08]
plot $v2t1 using 1:2 with lines lw 4 lc rgb '#0072b2' title 'down', \
     $v2t2 using 1:2 with lines lw 4 lc rgb '#d55e00' title 'up', \
     NaN with lines lc rgb '#009e73' title 'slope (Linear: depends on the inputs)'
unset multiplot
