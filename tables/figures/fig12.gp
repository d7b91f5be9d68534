# Fig. 12: frequency response curves ξ̃(Ω) at fixed f, Sec. 6
# data: fig12_response.dat (tables/frequency_response.csv), fig12_jumps.dat (tables/frequency_response_jumps.csv)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig12.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 960,640 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 960,640 font "DejaVu Sans,12" enhanced
}
set output "fig12." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
stats "fig12_levels.dat" using 1 nooutput prefix "lv"
xi_edge = lv_min
set title "Fig. 12: frequency response curves ξ̃(Ω) at fixed f, Sec. 6\n{/*0.8 data: fig12\\_response.dat (tables/frequency\\_response.csv), fig12\\_jumps.dat (tables/frequency\\_response\\_jumps.csv)}"
set xlabel "forcing frequency Ω"
set ylabel "maximal transient energy ξ̃"
set yrange [0:1.1]
set key right center
plot "fig12_response.dat" index 0:1 using 1:2 with lines lw 2.5 lc rgb "#1a9a1a" title "f = 0.1", \
     "fig12_jumps.dat" index 0 using 1:2 with lines lw 1.5 dt 2 lc rgb "#1a9a1a" notitle, \
     "fig12_response.dat" index 2:3 using 1:2 with lines lw 2.5 lc rgb "#d01010" title "f = 0.25", \
     "fig12_jumps.dat" index 1 using 1:2 with lines lw 1.5 dt 2 lc rgb "#d01010" notitle, \
     "fig12_response.dat" index 4:5 using 1:2 with lines lw 2.5 lc rgb "#1f4ebf" title "f = 0.5", \
     "fig12_jumps.dat" index 2 using 1:2 with lines lw 1.5 dt 2 lc rgb "#1f4ebf" notitle, \
     NaN with lines lw 1.5 dt 2 lc rgb "#606060" title "saddle-mechanism jump", \
     xi_edge with lines lw 1.5 dt 2 lc rgb "black" title "escape ξ̃ = 1"
