# fuzzyface plot heatmap: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 560,360 noenhanced font 'Sans,10'
set termoption noenhanced
$map << EOD
1 0.3 0.35 0.05
0.3 1 0.82 0.1
0.35 0.82 1 0.15
0.05 0.1 0.15 1
EOD
$tree << EOD
0 1
0.18 1
0.18 2
0 2

0 0
0.675 0
0.675 1.5
0.18 1.5

0.675 0.75
0.9 0.75
0.9 3
0 3

EOD
set multiplot title 'Similarity: plot-matrix.csv (clustered, average linkage)' font ',12'
set lmargin at screen 0.04107142857
set rmargin at screen 0.2196428571
set bmargin at screen 0.3166666667
set tmargin at screen 0.85
unset border
unset xtics
unset ytics
unset key
set xrange [0.918:0]
set yrange [3.5:-0.5]
plot $tree with lines lw 1.5 lc rgb '#555555' notitle
set border
set lmargin at screen 0.4196428571
set rmargin at screen 0.7625
set bmargin at screen 0.3166666667
set tmargin at screen 0.85
set xtics ('anger' 0, 'sadness' 1, 'disappointment' 2, 'joy, broad' 3)
set ytics ('anger' 0, 'sadness' 1, 'disappointment' 2, 'joy, broad' 3)
set xtics rotate by 45 right scale 0 nomirror
set ytics scale 0 nomirror
set xrange [-0.5:3.5]
set yrange [3.5:-0.5]
set cbrange [0:1]
set cblabel 'similarity'
set palette defined (0 '#fff7ec', 0.35 '#fdbb84', 0.7 '#d7301f', 1 '#7f0000')
unset key
plot $map matrix with image pixels, \
     $map matrix using 1:2:(sprintf('%.2f', $3)):($3 > 0.6 ? 0xffffff : 0x000000) with labels tc rgb variable font ',8'
unset multiplot
