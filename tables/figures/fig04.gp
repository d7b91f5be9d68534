# Fig. 4: saddle energy ξ_s(Ω), Eq. (20), with Ω̂ marked, Eq. (21)
# data: fig04_saddle_energy.dat (qwell eval xi_s(Omega)), fig04_Omega_hat.dat (tables/special_points.csv)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig04.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 800,560 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 800,560 font "DejaVu Sans,12" enhanced
}
set output "fig04." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
stats "fig04_Omega_hat.dat" using 1 nooutput prefix "hat"
stats "fig04_Omega_hat.dat" using 3 nooutput prefix "edge"
Omega_hat = hat_min
xi_edge = edge_min
set title "Fig. 4: saddle energy ξ_s(Ω), Eq. (20), with Ω̂ marked, Eq. (21)\n{/*0.8 data: fig04\\_saddle\\_energy.dat (qwell eval xi\\_s(Omega)), fig04\\_Omega\\_hat.dat (tables/special\\_points.csv)}"
set xlabel "forcing frequency Ω"
set ylabel "saddle energy ξ_s"
set xrange [0:*]
set yrange [0:*]
set key left top
set arrow 1 from Omega_hat, graph 0 to Omega_hat, graph 1 nohead dt 2 lw 2 lc rgb "black"
set label 1 sprintf("Ω̂ = %.6f", Omega_hat) at Omega_hat, graph 0.06 offset 1,0 left
plot "fig04_saddle_energy.dat" using 1:2 with lines lw 2 lc rgb "#1f4e9c" title "ξ_s(Ω) = (2β/3)^4 Ω^4", \
     xi_edge with lines dt 3 lw 1 lc rgb "#555555" title "well's edge ξ = 1", \
     NaN with lines dt 2 lw 2 lc rgb "black" title "Ω̂: the saddle leaves the well", \
     "fig04_Omega_hat.dat" using 1:3 with points pt 7 ps 1.4 lc rgb "black" notitle
