// Fig. 12: energy-based frequency response curves xi_tilde(Omega) at fixed f
// (Sec. 6): the MM0 branch left of the jump, the MMpi branch right of it,
// the saddle-mechanism jump where f_s(Omega) = f, and the escape level.
#include <string>

#include "qwell/figures/figures.hpp"

namespace qwell::figures {

Figure frequency_response_figure(const FigureInputs& in) {
  const Table& response = table(in, "frequency_response");
  const Table& jumps = table(in, "frequency_response_jumps");
  const std::size_t r_f = column(response, "f"), r_Omega = column(response, "Omega"), r_xi = column(response, "xi_tilde"),
                    r_mech = column(response, "mechanism");

  std::vector<DataBlock> branches, jump_blocks;
  std::vector<std::string> amplitudes;
  for (const auto& jump : jumps.rows) {
    const std::string& f = jump[0];
    amplitudes.push_back(f);
    const std::string Omega_jump = cell(jumps, f, "Omega_jump");
    const std::string xi_saddle = cell(jumps, f, "xi_saddle_side"), xi_mm0 = cell(jumps, f, "xi_mm0_side");
    DataBlock left{"f = " + f + ": MM0 branch, Omega below the jump", {}};
    DataBlock right{"f = " + f + ": MMpi branch, Omega above the jump", {{Omega_jump, xi_saddle}}};
    for (const auto& row : response.rows) {
      if (row[r_f] != f) continue;
      if (row[r_mech] == "MM0") left.rows.push_back({row[r_Omega], row[r_xi]});
      else right.rows.push_back({row[r_Omega], row[r_xi]});
    }
    left.rows.push_back({Omega_jump, xi_mm0});
    branches.push_back(std::move(left));
    branches.push_back(std::move(right));
    jump_blocks.push_back({"f = " + f + ": the jump at f_s(Omega) = f", {{Omega_jump, xi_saddle}, {Omega_jump, xi_mm0}}});
  }

  Figure fig;
  fig.id = "fig12";
  fig.title = "Fig. 12: frequency response curves ξ̃(Ω) at fixed f, Sec. 6";
  fig.caption = "data: fig12_response.dat (tables/frequency_response.csv), fig12_jumps.dat (tables/frequency_response_jumps.csv)";
  fig.data.push_back(data_file(
      "fig12_response.dat",
      {"Fig. 12: xi_tilde(Omega) at each f, copied from tables/frequency_response.csv, split at the saddle-mechanism "
       "jump; each branch ends at the jump's value from tables/frequency_response_jumps.csv (certified: see the "
       "tables' radius columns)",
       "xi_edge = 1 is the well's edge (escape, Eq. (3))"},
      {"Omega", "xi_tilde"}, branches));
  fig.data.push_back(data_file("fig12_jumps.dat",
                               {"Fig. 12: the jumps at Omega_jump, where f_s(Omega_jump) = f, from the saddle-side energy to "
                                "the MM0-side energy, copied from tables/frequency_response_jumps.csv"},
                               {"Omega", "xi_tilde"}, jump_blocks));
  fig.data.push_back(data_file("fig12_levels.dat", {"Fig. 12: the well's edge, U(q) = 1 (Eq. (1)): escape"}, {"xi_edge"},
                               {{"well's edge", {{"1"}}}}));

  static const char* const kColours[] = {"#1a9a1a", "#d01010", "#1f4ebf"};  // the paper's green, red, blue
  fig.script = script_frame(fig, 960, 640);
  fig.script +=
      "stats \"fig12_levels.dat\" using 1 nooutput prefix \"lv\"\n"
      "xi_edge = lv_min\n"
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"forcing frequency Ω\"\n"
      "set ylabel \"maximal transient energy ξ̃\"\n"
      "set yrange [0:1.1]\n"
      "set key right center\n"
      "plot ";
  for (std::size_t i = 0; i < amplitudes.size(); ++i) {
    const std::string colour = kColours[i % 3];
    fig.script += std::string(i ? "     " : "") + "\"fig12_response.dat\" index " + std::to_string(2 * i) + ":" +
                  std::to_string(2 * i + 1) + " using 1:2 with lines lw 2.5 lc rgb \"" + colour + "\" title \"f = " +
                  amplitudes[i] + "\", \\\n";
    fig.script += "     \"fig12_jumps.dat\" index " + std::to_string(i) + " using 1:2 with lines lw 1.5 dt 2 lc rgb \"" +
                  colour + "\" notitle, \\\n";
  }
  fig.script +=
      "     NaN with lines lw 1.5 dt 2 lc rgb \"#606060\" title \"saddle-mechanism jump\", \\\n"
      "     xi_edge with lines lw 1.5 dt 2 lc rgb \"black\" title \"escape ξ̃ = 1\"\n";
  return fig;
}

}  // namespace qwell::figures
