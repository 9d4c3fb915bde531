# fuzzyface plot curves: a gnuplot (>= 5.0) script, data inline.
reset
set termoption noenhanced
$s1 << EOD
0.08 120
0.12 200
0.16 80
EOD
$s2 << EOD
0 0
0.04 4000
0.08 9000
0.12 9000
0.16 4000
0.2 0
EOD
set title 'FAP curves of plot-anim.fap (25 fps)' font ',12'
set xlabel 'time (s)'
set ylabel 'value (FAPU)'
set grid xtics ytics lc rgb '#dddddd'
set key below Left reverse samplen 3 height 1
set offsets 0, 0, graph 0.05, graph 0.05
plot $s1 using 1:2 with lines lw 2 lc rgb '#0072b2' title 'FAP 3 open_jaw (MNS)', \
     $s2 using 1:2 with lines lw 2 lc rgb '#d55e00' title 'FAP 48 head_pitch (AU)'
