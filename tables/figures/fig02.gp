# Fig. 2: averaged action J(ξ) and response frequency ω(ξ), Eqs. (12), (13)
# data: fig02_action_frequency.dat, qwell eval J(xi) and omega(xi)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig02.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 1100,480 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 1100,480 font "DejaVu Sans,12" enhanced
}
set output "fig02." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set multiplot layout 1,2 title "Fig. 2: averaged action J(ξ) and response frequency ω(ξ), Eqs. (12), (13)\n{/*0.8 data: fig02\\_action\\_frequency.dat, qwell eval J(xi) and omega(xi)}"
set xlabel "averaged energy ξ"
set key left top
set title "a) averaged action"
set ylabel "J"
plot "fig02_action_frequency.dat" using 1:2 with lines lw 2 lc rgb "#1f4e9c" title "J(ξ) = β ξ^{3/4}"
set title "b) response frequency"
set ylabel "ω"
plot "fig02_action_frequency.dat" using 1:3 with lines lw 2 lc rgb "#b22222" title "ω(ξ) = (π / K(1/√2)) ξ^{1/4}"
unset multiplot
