# fuzzyface plot heatmap: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 560,360 noenhanced font 'Sans,10'
set termoption noenhanced
$map << EOD
1 0.05 0.3 0.35
0.05 1 0.1 0.15
0.3 0.1 1 0.82
0.35 0.15 0.82 1
EOD
set multiplot title 'Similarity: plot-matrix.csv (input order)' font ',12'
set lmargin at screen 0.3303571429
set rmargin at screen 0.6732142857
set bmargin at screen 0.3166666667
set tmargin at screen 0.85
set xtics ('anger' 0, 'joy, broad' 1, 'sadness' 2, 'disappointment' 3)
set ytics ('anger' 0, 'joy, broad' 1, 'sadness' 2, 'disappointment' 3)
set xtics rotate by 45 right scale 0 nomirror
set ytics scale 0 nomirror
set xrange [-0.5:3.5]
set yrange [3.5:-0.5]
set cbrange [-1:1]
set cblabel 'similarity'
set palette defined (0 '#fff7ec', 0.35 '#fdbb84', 0.7 '#d7301f', 1 '#7f0000')
unset key
plot $map matrix with image pixels, \
     $map matrix using 1:2:(sprintf('%.2f', $3)):($3 > 0.2 ? 0xffffff : 0x000000) with labels tc rgb variable font ',8'
unset multiplot
