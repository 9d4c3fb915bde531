# fuzzyface plot heatmap: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 560,360 noenhanced font 'Sans,10'
set termoption noenhanced
$map << EOD
1 0.04207670897 0 0
0.04207670897 1 0 0
0 0 1 0
0 0 0 1
EOD
set title 'Similarity of the expressions of plot-lib.xml (clustered, average linkage)' font ',12'
set xtics ('smile' 0, 'grin' 1, 'frown' 2, 'neutral' 3)
set ytics ('smile' 0, 'grin' 1, 'frown' 2, 'neutral' 3)
set xtics rotate by 45 right scale 0
set ytics scale 0
set xrange [-0.5:3.5]
set yrange [3.5:-0.5]
set cbrange [0:1]
set cblabel 'similarity (resemblance, mean)'
set palette defined (0 '#fff7ec', 0.35 '#fdbb84', 0.7 '#d7301f', 1 '#7f0000')
set size ratio 1
unset key
set tics nomirror
plot $map matrix with image pixels, \
     $map matrix using 1:2:(sprintf('%.2f', $3)):($3 > 0.6 ? 0xffffff : 0x000000) with labels tc rgb variable font ',8'
