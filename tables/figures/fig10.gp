# Fig. 10: resonance manifold C(ν, ξ) at Ω = 1.1362, f = 0.2217
# data: fig10_manifold.dat, _lpt.dat, _stationary_points.dat (qwell model), _levels.dat (tables/figure_parameters.csv)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig10.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 900,720 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 900,720 font "DejaVu Sans,12" enhanced
}
set output "fig10." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
stats "fig10_levels.dat" using 1 nooutput prefix "tilde"
stats "fig10_levels.dat" using 7 nooutput prefix "edge"
xi_tilde = tilde_min
xi_edge = edge_min
# level lines of C: gnuplot's contouring of the sampled grid
set contour base
unset surface
set cntrparam linear
set cntrparam levels auto 16
set table $levels
splot "fig10_manifold.dat" using 1:2:3 with lines
unset table
set cntrparam levels discrete 0
set table $zero
splot "fig10_manifold.dat" using 1:2:3 with lines
unset table
unset contour
set title "Fig. 10: resonance manifold C(ν, ξ) at Ω = 1.1362, f = 0.2217\n{/*0.8 data: fig10\\_manifold.dat, \\_lpt.dat, \\_stationary\\_points.dat (qwell model), \\_levels.dat (tables/figure\\_parameters.csv)}"
set xlabel "slow phase ν / π"
set ylabel "averaged energy ξ"
set xrange [0:2]
set yrange [0:1.08]
set xtics 0.25
set key below horizontal maxcols 4 spacing 1.1
set bmargin 10
plot $levels using 1:2 with lines lw 1 lc rgb "#b0b0b0" title "level lines of C", \
     $zero using 1:2 with lines lw 1.5 lc rgb "#e06060" title "C = 0", \
     "fig10_lpt.dat" using 1:2 with lines lw 3.5 lc rgb "#cc0000" title "LPT (C = 0 from ξ = 0)", \
     xi_edge with lines dt 2 lw 2 lc rgb "black" title "well's edge ξ = 1",\
     xi_tilde with lines dt 2 lw 2 lc rgb "#1f4e9c" title sprintf("LPT's maximum ξ̃ = %.4f", xi_tilde),\
     "fig10_stationary_points.dat" using 1:(strcol(3) eq "saddle" ? $2 : NaN) with points pt 5 ps 1.6 lc rgb "#008800" title "saddle",\
     "fig10_stationary_points.dat" using 1:(strcol(3) eq "centre" ? $2 : NaN) with points pt 7 ps 1.6 lc rgb "#8800aa" title "centre"
