# Fig. 15: the analysis against the reference simulations of Eq. (2), Sec. 7
# data: fig15_grid.dat, fig15_thresholds.dat, fig15_response.dat (tables/simulation/fig15a_*.csv, fig15b_*.csv), fig15_envelope.dat (qwell eval)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig15.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 1200,560 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 1200,560 font "DejaVu Sans,12" enhanced
}
set output "fig15." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set datafile missing "NaN"
set multiplot layout 1,2 title "Fig. 15: the analysis against the reference simulations of Eq. (2), Sec. 7\n{/*0.8 data: fig15\\_grid.dat, fig15\\_thresholds.dat, fig15\\_response.dat (tables/simulation/fig15a\\_*.csv, fig15b\\_*.csv), fig15\\_envelope.dat (qwell eval)}"
unset title
set xlabel "forcing frequency Ω"
set ylabel "forcing amplitude f"
set key left top font ",9"
plot "fig15_grid.dat" index 0 using 1:2 with points pt 7 ps 0.6 lc rgb "#d01010" title "escapes by T = 300", \
     "fig15_grid.dat" index 1 using 1:2 with points pt 6 ps 0.6 lc rgb "#606060" title "no escape by T = 300", \
     "fig15_grid.dat" index 2 using 1:2 with points pt 2 ps 0.8 lc rgb "black" title "unresolved", \
     "fig15_thresholds.dat" index 1 using 1:2 with linespoints pt 8 ps 1.8 lc rgb "#e08000" title "lowest escaping f, T = 1000", \
     "fig15_thresholds.dat" index 2 using 1:2 with linespoints pt 5 lc rgb "#8a2be2" title "lowest escaping f, T = 2000", \
     "fig15_envelope.dat" using 1:2 with lines lw 2.5 lc rgb "#1f4ebf" title "envelope f_{esc}(Ω), Sec. 5"
set ylabel "maximal energy"
set yrange [0:1.6]
set ytics 0, 0.2, 1.2
set key right top font ",9"
plot "fig15_response.dat" index 0 using 1:3 with lines lw 2 lc rgb "#1a9a1a" title "ξ̃, f = 0.1", \
     "fig15_response.dat" index 0 using 1:2 with points pt 7 ps 0.7 lc rgb "#1a9a1a" title "max H_0, f = 0.1", \
     "fig15_response.dat" index 0 using 1:4 with points pt 6 ps 0.9 lc rgb "#1a9a1a" title "max averaged energy, f = 0.1", \
     "fig15_response.dat" index 1 using 1:3 with lines lw 2 lc rgb "#d01010" title "ξ̃, f = 0.25", \
     "fig15_response.dat" index 1 using 1:2 with points pt 7 ps 0.7 lc rgb "#d01010" title "max H_0, f = 0.25", \
     "fig15_response.dat" index 1 using 1:4 with points pt 6 ps 0.9 lc rgb "#d01010" title "max averaged energy, f = 0.25", \
     "fig15_response.dat" index 2 using 1:3 with lines lw 2 lc rgb "#1f4ebf" title "ξ̃, f = 0.5", \
     "fig15_response.dat" index 2 using 1:2 with points pt 7 ps 0.7 lc rgb "#1f4ebf" title "max H_0, f = 0.5", \
     "fig15_response.dat" index 2 using 1:4 with points pt 6 ps 0.9 lc rgb "#1f4ebf" title "max averaged energy, f = 0.5"
unset multiplot
