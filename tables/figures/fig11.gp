# Fig. 11: escape envelope of the quartic well, Sec. 5
# data: fig11_envelope.dat, fig11_special_points.dat (tables/envelope*.csv, special_points.csv)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig11.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 960,640 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 960,640 font "DejaVu Sans,12" enhanced
}
set output "fig11." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set title "Fig. 11: escape envelope of the quartic well, Sec. 5\n{/*0.8 data: fig11\\_envelope.dat, fig11\\_special\\_points.dat (tables/envelope*.csv, special\\_points.csv)}"
set xlabel "forcing frequency Ω"
set ylabel "critical forcing amplitude f"
set yrange [0:*]
set key top left
plot "fig11_envelope.dat" index 0 using 1:2 with lines lw 2.5 lc rgb "#1f4ebf" title "MM0: f_{m,0}(Ω), Eq. (29)", \
     "fig11_envelope.dat" index 1 using 1:2 with lines lw 1.5 dt 2 lc rgb "#1f4ebf" title "MM0 overruled", \
     "fig11_envelope.dat" index 2 using 1:2 with lines lw 2.5 lc rgb "#d01010" title "SM: f_s(Ω), Eq. (22)", \
     "fig11_envelope.dat" index 3 using 1:2 with lines lw 1.5 dt 2 lc rgb "#d01010" title "SM overruled", \
     "fig11_envelope.dat" index 4 using 1:2 with lines lw 2.5 lc rgb "black" title "MMπ: f_{m,π}(Ω), Eq. (30)", \
     "fig11_envelope.dat" index 5 using 1:2 with lines lw 1.5 dt 2 lc rgb "black" title "MMπ overruled", \
     "fig11_envelope.dat" index 6 using 1:2 with lines lw 2 dt 4 lc rgb "#ff8c00" title "paper's max\\{f_{m,0}, f_s, f_{m,π}\\} beyond Ω̂", \
     "fig11_special_points.dat" using 2:(strcol(1) eq "star" ? $3 : NaN) with points pt 6 ps 2.2 lw 2 lc rgb "#1f4ebf" title "(Ω*, f*): MM0 and SM coexist", \
     "fig11_special_points.dat" using 2:(strcol(1) eq "hat" ? $3 : NaN) with points pt 6 ps 2.2 lw 2 lc rgb "black" title "(Ω̂, f̂): SM and MMπ coexist"
