# Escape atlas: P(escape from rest before T = 100) over 16 forcing phases
# data: atlas_map.dat (atlas ensemble.csv), atlas_lowest_escape.dat (escape.csv), atlas_envelope.dat (tables/envelope*.csv)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" atlas.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 960,720 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 960,720 font "DejaVu Sans,12" enhanced
}
set output "atlas." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set datafile missing "NaN"
set title "Escape atlas: P(escape from rest before T = 100) over 16 forcing phases\n{/*0.8 data: atlas\\_map.dat (atlas ensemble.csv), atlas\\_lowest\\_escape.dat (escape.csv), atlas\\_envelope.dat (tables/envelope*.csv)}"
set xlabel "forcing frequency Ω"
set ylabel "forcing amplitude f"
set cblabel "P(escape), estimate"
set cbrange [0:1]
set palette defined (0 "#f4f4f4", 0.35 "#fdd49e", 0.7 "#ef6548", 1 "#7f0000")
set key inside top right font ",10"
set autoscale xfix
set autoscale yfix
plot "atlas_map.dat" using 1:2:3 with image notitle, \
     "atlas_envelope.dat" using 1:2 with lines lw 3 lc rgb "#1f4ebf" title "envelope f_{esc}(Ω), Sec. 5 (certified)", \
     "atlas_lowest_escape.dat" using 1:2 with points pt 9 ps 2.0 lc rgb "white" notitle, \
     "atlas_lowest_escape.dat" using 1:2 with points pt 8 ps 2.0 lw 1.5 lc rgb "black" title "lowest f escaping from rest (φ = 0) before T = 100"
