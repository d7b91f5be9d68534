// Fig. 4: the saddle's energy xi_s(Omega) (Eq. (20)) and the frequency
// Omega_hat at which it reaches the well's edge (Eq. (21)).
#include "qwell/figures/figures.hpp"

namespace qwell::figures {

Figure saddle_energy_figure(const FigureInputs& in) {
  constexpr long kSampleDigits = 10;
  Figure fig;
  fig.id = "fig04";
  fig.title = "Fig. 4: saddle energy ξ_s(Ω), Eq. (20), with Ω̂ marked, Eq. (21)";
  fig.caption = "data: fig04_saddle_energy.dat (qwell eval xi_s(Omega)), fig04_Omega_hat.dat (tables/special_points.csv)";

  std::vector<std::vector<std::string>> curve;
  for (const auto& w : decimal_steps(1, 210, 1, 2)) curve.push_back({w, sample("xi_s(" + w + ")", kSampleDigits)});
  fig.data.push_back(data_file(
      "fig04_saddle_energy.dat",
      {"Fig. 4: xi_s(Omega) = (2 beta/3)^4 Omega^4 (Eq. (20))",
       "each value is `qwell eval xi_s(Omega)` at the exact decimal Omega, correctly rounded to " +
           std::to_string(kSampleDigits) + " significant digits (certified)"},
      {"Omega", "xi_s"}, {{"xi_s against Omega", curve}}));

  const Table& points = table(in, "special_points");
  fig.data.push_back(data_file(
      "fig04_Omega_hat.dat",
      {"Omega_hat = 3/(2 beta) (Eq. (21)), where xi_s reaches the well's edge xi = 1: copied from "
       "tables/special_points.csv (certified: the true value lies within the radius)",
       "xi_edge is the well's edge, U(q) = 1 (Eq. (1)), where xi_s(Omega_hat) = 1"},
      {"Omega_hat", "Omega_hat_radius", "xi_edge"},
      {{"Omega_hat", {{cell(points, "Omega_hat", "value"), cell(points, "Omega_hat", "value_radius"), "1"}}}}));

  fig.script = script_frame(fig, 800, 560);
  fig.script +=
      "stats \"fig04_Omega_hat.dat\" using 1 nooutput prefix \"hat\"\n"
      "stats \"fig04_Omega_hat.dat\" using 3 nooutput prefix \"edge\"\n"
      "Omega_hat = hat_min\n"
      "xi_edge = edge_min\n"
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"forcing frequency Ω\"\n"
      "set ylabel \"saddle energy ξ_s\"\n"
      "set xrange [0:*]\n"
      "set yrange [0:*]\n"
      "set key left top\n"
      "set arrow 1 from Omega_hat, graph 0 to Omega_hat, graph 1 nohead dt 2 lw 2 lc rgb \"black\"\n"
      "set label 1 sprintf(\"Ω̂ = %.6f\", Omega_hat) at Omega_hat, graph 0.06 offset 1,0 left\n"
      "plot \"fig04_saddle_energy.dat\" using 1:2 with lines lw 2 lc rgb \"#1f4e9c\" title \"ξ_s(Ω) = (2β/3)^4 Ω^4\", \\\n"
      "     xi_edge with lines dt 3 lw 1 lc rgb \"#555555\" title \"well's edge ξ = 1\", \\\n"
      "     NaN with lines dt 2 lw 2 lc rgb \"black\" title \"Ω̂: the saddle leaves the well\", \\\n"
      "     \"fig04_Omega_hat.dat\" using 1:3 with points pt 7 ps 1.4 lc rgb \"black\" notitle\n";
  return fig;
}

}  // namespace qwell::figures
