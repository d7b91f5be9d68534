// Figs. 13-15 (Sec. 7): the converged reference runs of Eq. (2) committed in
// tables/simulation/ beside the analysis: time histories with the analytic
// energy levels (Figs. 13, 14), the reference escape structure around
// (Omega*, f*) against the escape envelope, and the first-beat response
// against Eq. (28) (Fig. 15).
#include <stdexcept>
#include <string>

#include "qwell/figures/figures.hpp"

namespace qwell::figures {

namespace {

// A committed simulation table by file name.
CsvTable simulation_table(const FigureInputs& in, const std::string& name) {
  const auto it = in.simulation.find(name);
  if (it == in.simulation.end()) throw std::logic_error("figures: no simulation table " + name);
  return parse_plain_csv("simulation table " + name, it->second);
}

// gnuplot reads whitespace-separated fields: an empty cell becomes NaN.
std::string field(const std::string& cell) { return cell.empty() ? "NaN" : cell; }

std::string history_file(int number) { return "fig" + std::to_string(number) + "_history.csv"; }

}  // namespace

bool simulation_figure_available(const FigureInputs& in, int number) {
  if (number == 13 || number == 14)
    return in.simulation.count(history_file(number)) && in.simulation.count("fig13_fig14_escape.csv");
  return in.simulation.count("fig15a_T300.csv") && in.simulation.count("fig15b_response_f0.25.csv");
}

Figure time_history_figure(const FigureInputs& in, int number) {
  const std::string source = "Fig. " + std::to_string(number);
  const ParameterSet& p = parameter_set(in, source);
  const CsvTable history = simulation_table(in, history_file(number));
  const CsvTable escapes = simulation_table(in, "fig13_fig14_escape.csv");
  const std::size_t e_Omega = escapes.column("Omega"), e_f = escapes.column("f");
  const std::vector<std::string>* run = nullptr;
  for (const auto& r : escapes.rows)
    if (r[e_Omega] == p.Omega && r[e_f] == p.f) run = &r;
  if (!run) throw std::logic_error("figures: no reference run at " + source + "'s parameters");
  const std::string t_escape = (*run)[escapes.column("escaped")] == "true" ? (*run)[escapes.column("t_escape")] : "NaN";

  DataBlock rows{"t, q, p, H0, H0 averaged over one forcing period", {}};
  const std::size_t t = history.column("t"), q = history.column("q"), h = history.column("H0"),
                    avg = history.column("H0_period_average");
  for (const auto& r : history.rows) rows.rows.push_back({r[t], r[q], r[h], field(r[avg])});

  Figure fig;
  fig.id = "fig" + std::to_string(number);
  fig.title = source + ": time history of Eq. (2) from rest at Ω = " + p.Omega + ", f = " + p.f + ", Sec. 7";
  fig.caption = "data: " + fig.id + "_history.dat (tables/simulation/" + history_file(number) + "), " + fig.id +
                "_levels.dat (qwell eval, tables/simulation/fig13_fig14_escape.csv)";
  fig.data.push_back(data_file(fig.id + "_history.dat",
                               {source + ": the converged reference run (tables/simulation/README.md), copied from "
                                         "tables/simulation/" + history_file(number)},
                               {"t", "q", "H0", "H0_period_average"}, {rows}));
  fig.data.push_back(data_file(
      fig.id + "_levels.dat",
      {source + ": the analytic levels, certified (qwell eval, 10 digits): xi_s(Omega) (Eq. (20)) and "
                "xi_tilde(Omega, f) (Eq. (28)); t_escape from the converged run (fig13_fig14_escape.csv)"},
      {"xi_s", "xi_tilde", "t_escape"},
      {{"levels",
        {{sample("xi_s(" + p.Omega + ")", 10), sample("xi_tilde(" + p.Omega + ", " + p.f + ")", 10), t_escape}}}}));

  fig.script = script_frame(fig, 960, 720);
  fig.script +=
      "set datafile missing \"NaN\"\n"
      "stats \"" + fig.id + "_levels.dat\" using 1 nooutput prefix \"s\"\n"
      "stats \"" + fig.id + "_levels.dat\" using 2 nooutput prefix \"x\"\n"
      "stats \"" + fig.id + "_levels.dat\" using 3 nooutput prefix \"e\"\n"
      "set multiplot layout 2,1 title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "unset title\n"
      "set arrow 1 from e_min, graph 0 to e_min, graph 1 nohead dt 3 lc rgb \"#606060\"\n"
      "set ylabel \"displacement q\"\n"
      "set yrange [-1.15:1.15]\n"
      "set key outside right top\n"
      "plot \"" + fig.id + "_history.dat\" using 1:2 with lines lw 1 lc rgb \"#1f4ebf\" title \"q(t)\", \\\n"
      "     1 with lines dt 2 lc rgb \"black\" title \"well's edge |q| = 1\", \\\n"
      "     -1 with lines dt 2 lc rgb \"black\" notitle\n"
      "set xlabel \"time t\"\n"
      "set ylabel \"energy H_0\"\n"
      "set yrange [0:1.15]\n"
      "plot \"" + fig.id + "_history.dat\" using 1:3 with lines lw 0.8 lc rgb \"#9db7e8\" title \"H_0(t)\", \\\n"
      "     \"" + fig.id + "_history.dat\" using 1:4 with lines lw 2 lc rgb \"#1f4ebf\" title \"H_0 over a forcing period\", \\\n"
      "     s_min with lines dt 2 lw 1.5 lc rgb \"#d01010\" title \"ξ_s(Ω), Eq. (20)\", \\\n"
      "     x_min with lines dt 4 lw 1.5 lc rgb \"#1a9a1a\" title \"ξ̃(Ω, f), Eq. (28)\", \\\n"
      "     NaN with lines dt 3 lc rgb \"#606060\" title \"escape time\"\n"
      "unset multiplot\n";
  return fig;
}

Figure simulation_envelope_figure(const FigureInputs& in) {
  // (a): the T = 300 reference grid by verdict, the lowest escaping f per
  // Omega at each horizon, and the envelope f_esc sampled on the same span.
  const CsvTable grid = simulation_table(in, "fig15a_T300.csv");
  const std::size_t g_Omega = grid.column("Omega"), g_f = grid.column("f"), g_escaped = grid.column("escaped"),
                    g_class = grid.column("class");
  DataBlock escaped{"T = 300: converged, escaped", {}}, stayed{"T = 300: converged, no escape", {}},
      unresolved{"T = 300: unresolved", {}};
  for (const auto& r : grid.rows) {
    DataBlock& b = r[g_class] != "converged" ? unresolved : r[g_escaped] == "true" ? escaped : stayed;
    b.rows.push_back({r[g_Omega], r[g_f]});
  }
  if (unresolved.rows.empty()) unresolved.rows.push_back({"NaN", "NaN"});
  std::vector<DataBlock> thresholds;
  for (const char* T : {"300", "1000", "2000"}) {
    const std::string name = std::string("fig15a_T") + T + "_summary.csv";
    DataBlock b{std::string("T = ") + T + ": lowest escaping f", {}};
    if (in.simulation.count(name)) {
      const CsvTable s = simulation_table(in, name);
      for (const auto& r : s.rows) b.rows.push_back({r[s.column("Omega")], field(r[s.column("lowest_escaping_f")])});
    }
    if (b.rows.empty()) b.rows.push_back({"NaN", "NaN"});
    thresholds.push_back(std::move(b));
  }
  // Sampled every 0.005, with the corner (Omega*, f*) itself in its place.
  DataBlock envelope{"f_esc(Omega), certified (qwell eval, 10 digits), and (Omega*, f*)", {}};
  const std::string Omega_star = sample("Omega_star", 10);
  bool corner = false;
  for (const auto& Omega : decimal_steps(1080, 1200, 5, 3)) {
    if (!corner && std::stod(Omega) > std::stod(Omega_star)) {
      envelope.rows.push_back({Omega_star, sample("f_star", 10)});
      corner = true;
    }
    envelope.rows.push_back({Omega, sample("f_esc(" + Omega + ")", 10)});
  }

  // (b): both first-beat energies by simulation beside xi_tilde, like for like (issue 24): the instantaneous
  // maximum of H0 and the maximum of the averaged energy (H0 with its first-order fast part removed).
  std::vector<DataBlock> response;
  for (const char* f : {"0.1", "0.25", "0.5"}) {
    const std::string name = std::string("fig15b_response_f") + f + ".csv";
    const std::string averaged_name = std::string("fig15b_averaged_f") + f + ".csv";
    DataBlock b{std::string("f = ") + f + ": Omega, first-beat maximum of H0 (simulation), xi_tilde (Eq. (28)), "
                "first-beat maximum of the averaged energy (simulation)", {}};
    if (in.simulation.count(name)) {
      const CsvTable s = simulation_table(in, name);
      const bool averaged = in.simulation.count(averaged_name) > 0;
      const CsvTable a = averaged ? simulation_table(in, averaged_name) : CsvTable{};
      for (std::size_t i = 0; i < s.rows.size(); ++i) {
        const auto& r = s.rows[i];
        const bool matched = averaged && i < a.rows.size() && a.rows[i][a.column("Omega")] == r[s.column("Omega")];
        b.rows.push_back({r[s.column("Omega")], field(r[s.column("first_beat_max_energy")]), field(r[s.column("xi_tilde")]),
                          matched ? field(a.rows[i][a.column("first_beat_max_averaged_energy")]) : std::string("NaN")});
      }
    }
    if (b.rows.empty()) b.rows.push_back({"NaN", "NaN", "NaN", "NaN"});
    response.push_back(std::move(b));
  }

  Figure fig;
  fig.id = "fig15";
  fig.title = "Fig. 15: the analysis against the reference simulations of Eq. (2), Sec. 7";
  fig.caption = "data: fig15_grid.dat, fig15_thresholds.dat, fig15_response.dat (tables/simulation/fig15a_*.csv, "
                "fig15b_*.csv), fig15_envelope.dat (qwell eval)";
  fig.data.push_back(data_file("fig15_grid.dat",
                               {"Fig. 15(a): the T = 300 reference grid from rest (tables/simulation/fig15a_T300.csv), "
                                "by verdict class"},
                               {"Omega", "f"}, {escaped, stayed, unresolved}));
  fig.data.push_back(data_file("fig15_thresholds.dat",
                               {"Fig. 15(a): per Omega, the lowest escaping f of the converged reference runs "
                                "(tables/simulation/fig15a_T*_summary.csv)"},
                               {"Omega", "lowest_escaping_f"}, thresholds));
  fig.data.push_back(data_file("fig15_envelope.dat", {"Fig. 15(a): the escape envelope f_esc(Omega) of Sec. 5"},
                               {"Omega", "f_esc"}, {envelope}));
  fig.data.push_back(data_file("fig15_response.dat",
                               {"Fig. 15(b): first-beat maxima of H0 and of the averaged energy (first-order fast "
                                "part removed) of the converged reference runs beside xi_tilde(Omega, f) "
                                "(tables/simulation/fig15b_response_f*.csv, fig15b_averaged_f*.csv)"},
                               {"Omega", "first_beat_max_energy", "xi_tilde", "first_beat_max_averaged_energy"}, response));

  static const char* const kColours[] = {"#1a9a1a", "#d01010", "#1f4ebf"};
  fig.script = script_frame(fig, 1200, 560);
  fig.script +=
      "set datafile missing \"NaN\"\n"
      "set multiplot layout 1,2 title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "unset title\n"
      "set xlabel \"forcing frequency Ω\"\n"
      "set ylabel \"forcing amplitude f\"\n"
      "set key left top font \",9\"\n"
      "plot \"fig15_grid.dat\" index 0 using 1:2 with points pt 7 ps 0.6 lc rgb \"#d01010\" title \"escapes by T = 300\", \\\n"
      "     \"fig15_grid.dat\" index 1 using 1:2 with points pt 6 ps 0.6 lc rgb \"#606060\" title \"no escape by T = 300\", \\\n"
      "     \"fig15_grid.dat\" index 2 using 1:2 with points pt 2 ps 0.8 lc rgb \"black\" title \"unresolved\", \\\n"
      "     \"fig15_thresholds.dat\" index 1 using 1:2 with linespoints pt 8 ps 1.8 lc rgb \"#e08000\" title \"lowest escaping f, T = 1000\", \\\n"
      "     \"fig15_thresholds.dat\" index 2 using 1:2 with linespoints pt 5 lc rgb \"#8a2be2\" title \"lowest escaping f, T = 2000\", \\\n"
      "     \"fig15_envelope.dat\" using 1:2 with lines lw 2.5 lc rgb \"#1f4ebf\" title \"envelope f_{esc}(Ω), Sec. 5\"\n"
      "set ylabel \"maximal energy\"\n"
      // Room above the curves (which stop at the escape level 1) for the nine-entry key.
      "set yrange [0:1.6]\n"
      "set ytics 0, 0.2, 1.2\n"
      "set key right top font \",9\"\n"
      "plot ";
  const char* const amplitudes[] = {"0.1", "0.25", "0.5"};
  for (int i = 0; i < 3; ++i) {
    fig.script += std::string(i ? "     " : "") + "\"fig15_response.dat\" index " + std::to_string(i) +
                  " using 1:3 with lines lw 2 lc rgb \"" + kColours[i] + "\" title \"ξ̃, f = " + amplitudes[i] +
                  "\", \\\n     \"fig15_response.dat\" index " + std::to_string(i) +
                  " using 1:2 with points pt 7 ps 0.7 lc rgb \"" + kColours[i] + "\" title \"max H_0, f = " +
                  amplitudes[i] + "\", \\\n     \"fig15_response.dat\" index " + std::to_string(i) +
                  " using 1:4 with points pt 6 ps 0.9 lc rgb \"" + kColours[i] + "\" title \"max averaged energy, f = " +
                  amplitudes[i] + "\"" + (i < 2 ? ", \\\n" : "\n");
  }
  fig.script += "unset multiplot\n";
  return fig;
}

}  // namespace qwell::figures
