# Fig. 3: first Fourier amplitude a_1(ξ) of the free orbit, Eq. (16)
# data: fig03_first_fourier_amplitude.dat, qwell eval a1(xi)
# Written by `qwell plot`. Every number drawn is read from the data files named
# here; this script holds styling only. Run: gnuplot -e "format='png'" fig03.gp
if (!exists("format")) format = "svg"
if (format eq "png") {
  set terminal pngcairo size 800,560 font "DejaVu Sans,12" enhanced
} else {
  set terminal svg size 800,560 font "DejaVu Sans,12" enhanced
}
set output "fig03." . format
set encoding utf8
set key box opaque
set grid lc rgb "#dddddd"
set title "Fig. 3: first Fourier amplitude a_1(ξ) of the free orbit, Eq. (16)\n{/*0.8 data: fig03\\_first\\_fourier\\_amplitude.dat, qwell eval a1(xi)}"
set xlabel "averaged energy ξ"
set ylabel "a_1"
set key left top
plot "fig03_first_fourier_amplitude.dat" using 1:2 with lines lw 2 lc rgb "#1f4e9c" title "a_1(ξ) = α ξ^{1/4}"
