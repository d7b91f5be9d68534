# Fig. 8: maximal transient energy ξ̃(Ω, f), Eq. (28), with iso-energy lines
# data: fig08_*.dat, from tables/maximal_energy.csv, envelope.csv and the qwell model
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig08.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 960,680 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 960,680 font "DejaVu Sans,12" enhanced
}
set output "fig08." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set title "Fig. 8: maximal transient energy ξ̃(Ω, f), Eq. (28), with iso-energy lines\n{/*0.8 data: fig08\\_*.dat, from tables/maximal\\_energy.csv, envelope.csv and the qwell model}"
set xlabel "forcing frequency Ω"
set ylabel "forcing amplitude f"
set cblabel "maximal transient energy ξ̃"
# the map's own extent (the table's grid)
stats "fig08_maximal_energy.dat" using 1:2 nooutput prefix "map"
set xrange [map_min_x:map_max_x]
set yrange [map_min_y:map_max_y]
set cbrange [0:1]
set palette defined (0 "#30123b", 0.25 "#3e62cf", 0.5 "#1fc8b5", 0.75 "#a4e34a", 0.97 "#e8d53a", 1 "#ffe600")
set key opaque box top right
plot "fig08_maximal_energy.dat" using 1:2:3 with image notitle, \
     "fig08_iso_energy.dat" using 1:2 with lines lw 1 lc rgb "black" title "iso-energy lines, labelled by ξ̃", \
     "fig08_iso_energy.dat" index 1:17:2 every ::0::0 using 1:2:(sprintf("%.1f", $3)) with labels font ",9" offset 1.6,-0.4 tc rgb "black" notitle, \
     "fig08_saddle_curve.dat" using 1:2 with lines lw 2.5 lc rgb "#202020" dt 1 title "f_s(Ω): saddle mechanism", \
     "fig08_escape_curve.dat" using 1:2 with lines lw 3 lc rgb "#cc0000" title "escape curve ξ̃ = 1"
