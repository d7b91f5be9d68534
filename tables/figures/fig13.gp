# Fig. 13: time history of Eq. (2) from rest at Ω = 1.115, f = 0.219, Sec. 7
# data: fig13_history.dat (tables/simulation/fig13_history.csv), fig13_levels.dat (qwell eval, tables/simulation/fig13_fig14_escape.csv)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig13.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 960,720 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 960,720 font "DejaVu Sans,12" enhanced
}
set output "fig13." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set datafile missing "NaN"
stats "fig13_levels.dat" using 1 nooutput prefix "s"
stats "fig13_levels.dat" using 2 nooutput prefix "x"
stats "fig13_levels.dat" using 3 nooutput prefix "e"
set multiplot layout 2,1 title "Fig. 13: time history of Eq. (2) from rest at Ω = 1.115, f = 0.219, Sec. 7\n{/*0.8 data: fig13\\_history.dat (tables/simulation/fig13\\_history.csv), fig13\\_levels.dat (qwell eval, tables/simulation/fig13\\_fig14\\_escape.csv)}"
unset title
set arrow 1 from e_min, graph 0 to e_min, graph 1 nohead dt 3 lc rgb "#606060"
set ylabel "displacement q"
set yrange [-1.15:1.15]
set key outside right top
plot "fig13_history.dat" using 1:2 with lines lw 1 lc rgb "#1f4ebf" title "q(t)", \
     1 with lines dt 2 lc rgb "black" title "well's edge |q| = 1", \
     -1 with lines dt 2 lc rgb "black" notitle
set xlabel "time t"
set ylabel "energy H_0"
set yrange [0:1.15]
plot "fig13_history.dat" using 1:3 with lines lw 0.8 lc rgb "#9db7e8" title "H_0(t)", \
     "fig13_history.dat" using 1:4 with lines lw 2 lc rgb "#1f4ebf" title "H_0 over a forcing period", \
     s_min with lines dt 2 lw 1.5 lc rgb "#d01010" title "ξ_s(Ω), Eq. (20)", \
     x_min with lines dt 4 lw 1.5 lc rgb "#1a9a1a" title "ξ̃(Ω, f), Eq. (28)", \
     NaN with lines dt 3 lc rgb "#606060" title "escape time"
unset multiplot
