# fuzzyface plot heatmap: a gnuplot (>= 5.0) script, data inline.
reset
set terminal pngcairo size 842,640 noenhanced font 'Sans,10'
set output 'similarity-heatmap.png'
set termoption noenhanced
$map << EOD
1 0.1164 0.0606 0.0355 0.0349 0.0678 0.0266 0.0414 0.0508 0.0187
0.1164 1 0.1932 0.1663 0.0417 0.1203 0.0373 0.0003 0.0237 0.0472
0.0606 0.1932 1 0.0314 0.0168 0.0492 0.0087 0.0015 0.0346 0.0406
0.0355 0.1663 0.0314 1 0.0822 0.0244 0.0134 0.0203 0.0213 0.0213
0.0349 0.0417 0.0168 0.0822 1 0.0256 0.0714 0.0043 0.0044 0.0048
0.0678 0.1203 0.0492 0.0244 0.0256 1 0.3979 0.141 0.0199 0.0221
0.0266 0.0373 0.0087 0.0134 0.0714 0.3979 1 0.1681 0.0023 0.0026
0.0414 0.0003 0.0015 0.0203 0.0043 0.141 0.1681 1 0.0452 0.0016
0.0508 0.0237 0.0346 0.0213 0.0044 0.0199 0.0023 0.0452 1 0.0073
0.0187 0.0472 0.0406 0.0213 0.0048 0.0221 0.0026 0.0016 0.0073 1
EOD
$tree << EOD
0 5
0.6021 5
0.6021 6
0 6

0 1
0.8068 1
0.8068 2
0 2

0.6021 5.5
0.84545 5.5
0.84545 7
0 7

0.8068 1.5
0.90115 1.5
0.90115 3
0 3

0 0
0.9291666667 0
0.9291666667 2.25
0.90115 2.25

0.9291666667 1.125
0.9561 1.125
0.9561 4
0 4

0.9561 2.5625
0.9658333333 2.5625
0.9658333333 6.25
0.84545 6.25

0.9658333333 4.40625
0.974725 4.40625
0.974725 8
0 8

0.974725 6.203125
0.9815333333 6.203125
0.9815333333 9
0 9

EOD
set multiplot title 'Similarity of the bundled expressions (resemblance, mean; clustered)' font ',12'
set lmargin at screen 0.02375296912
set rmargin at screen 0.1425178147
set bmargin at screen 0.171875
set tmargin at screen 0.921875
unset border
unset xtics
unset ytics
unset key
set xrange [1.001164:0]
set yrange [9.5:-0.5]
plot $tree with lines lw 1.5 lc rgb '#555555' notitle
set border
set lmargin at screen 0.2755344418
set rmargin at screen 0.8456057007
set bmargin at screen 0.171875
set tmargin at screen 0.921875
set xtics ('anger' 0, 'fear' 1, 'surprise' 2, 'joy' 3, 'disgust' 4, 'sadness' 5, 'disappointment' 6, 'embarrassment' 7, 'contempt' 8, 'neutral' 9)
set ytics ('anger' 0, 'fear' 1, 'surprise' 2, 'joy' 3, 'disgust' 4, 'sadness' 5, 'disappointment' 6, 'embarrassment' 7, 'contempt' 8, 'neutral' 9)
set xtics rotate by 45 right scale 0 nomirror
set ytics scale 0 nomirror
set xrange [-0.5:9.5]
set yrange [9.5:-0.5]
set cbrange [0:1]
set cblabel 'similarity'
set palette defined (0 '#fff7ec', 0.35 '#fdbb84', 0.7 '#d7301f', 1 '#7f0000')
unset key
plot $map matrix with image pixels, \
     $map matrix using 1:2:(sprintf('%.2f', $3)):($3 > 0.6 ? 0xffffff : 0x000000) with labels tc rgb variable font ',8'
unset multiplot
