// The escape atlas figure (issue 14): the map of P(escape from rest before
// the ensemble's horizon) over (Omega, f) from the committed atlas
// (tables/atlas/ensemble.csv; estimates from converged runs), the certified
// escape envelope f_esc(Omega) of Sec. 5 over it (the rows Fig. 11 draws),
// and, per Omega, the lowest f that escapes from rest (escape.csv) at the
// ensemble's horizon if the atlas has it, else at its smallest horizon.
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "qwell/figures/figures.hpp"

namespace qwell::figures {

namespace {

// An atlas layer (written by `qwell atlas`) by file name, with rows.
CsvTable atlas_table(const FigureInputs& in, const std::string& name) {
  const auto it = in.atlas.find(name);
  if (it == in.atlas.end()) throw std::logic_error("figures: no atlas layer " + name);
  CsvTable t = parse_plain_csv("atlas layer " + name, it->second);
  if (t.rows.empty()) throw std::runtime_error("figures: atlas layer " + name + " has no rows");
  return t;
}

// "100.000000" -> "100": the horizon as the escape layer and a title print it.
std::string trimmed(std::string decimal) {
  if (decimal.find('.') == std::string::npos) return decimal;
  while (decimal.back() == '0') decimal.pop_back();
  if (decimal.back() == '.') decimal.pop_back();
  return decimal;
}

}  // namespace

bool atlas_figure_available(const FigureInputs& in) { return in.atlas.count("ensemble.csv") && in.atlas.count("escape.csv"); }

Figure atlas_figure(const FigureInputs& in) {
  // The map: one cell per grid point, P(escape) of its phase ensemble.
  const CsvTable ensemble = atlas_table(in, "ensemble.csv");
  const std::size_t n_Omega = ensemble.column("Omega"), n_f = ensemble.column("f"), n_T = ensemble.column("T"),
                    n_samples = ensemble.column("samples"), n_p = ensemble.column("p_escape"),
                    n_lo = ensemble.column("p_lower95"), n_hi = ensemble.column("p_upper95"),
                    n_esc = ensemble.column("escapes"), n_unres = ensemble.column("unresolved"),
                    n_est = ensemble.column("estimate");
  const std::string T = trimmed(ensemble.rows.front()[n_T]), samples = ensemble.rows.front()[n_samples];
  DataBlock map{"Omega, f, P(escape before T = " + T + ") over " + samples + " phases, Wilson 95 % bounds, escapes", {}};
  double Omega_min = 1e300, Omega_max = -1e300;
  std::size_t not_converged = 0;
  for (const auto& r : ensemble.rows) {
    if (trimmed(r[n_T]) != T || r[n_samples] != samples)
      throw std::runtime_error("figures: atlas ensemble.csv mixes horizons or ensemble sizes");
    map.rows.push_back({r[n_Omega], r[n_f], r[n_p], r[n_lo], r[n_hi], r[n_esc]});
    if (r[n_unres] != "0" || r[n_est] != "0") ++not_converged;
    Omega_min = std::min(Omega_min, std::stod(r[n_Omega]));
    Omega_max = std::max(Omega_max, std::stod(r[n_Omega]));
  }

  // The lowest escaping f per Omega, from the converged runs from rest (the
  // escape layer's rows in their order: Omega outer, f inner, ascending).
  const CsvTable escape = atlas_table(in, "escape.csv");
  const std::size_t e_Omega = escape.column("Omega"), e_f = escape.column("f"), e_T = escape.column("T"),
                    e_escaped = escape.column("escaped"), e_class = escape.column("class");
  std::string T_from_rest;
  for (const auto& r : escape.rows)
    if (r[e_T] == T) T_from_rest = T;
  if (T_from_rest.empty()) {
    double smallest = 1e300;
    for (const auto& r : escape.rows)
      if (std::stod(r[e_T]) < smallest) {
        smallest = std::stod(r[e_T]);
        T_from_rest = r[e_T];
      }
  }
  std::vector<std::string> order;
  std::map<std::string, std::string> lowest;
  for (const auto& r : escape.rows) {
    if (r[e_T] != T_from_rest) continue;
    if (!lowest.count(r[e_Omega])) {
      order.push_back(r[e_Omega]);
      lowest[r[e_Omega]] = "NaN";
    }
    if (r[e_class] == "converged" && r[e_escaped] == "true" &&
        (lowest[r[e_Omega]] == "NaN" || std::stod(r[e_f]) < std::stod(lowest[r[e_Omega]])))
      lowest[r[e_Omega]] = r[e_f];
  }
  DataBlock threshold{"Omega, lowest f escaping from rest before T = " + T_from_rest + " (NaN: none in the grid)", {}};
  for (const auto& Omega : order) threshold.rows.push_back({Omega, lowest[Omega]});

  // The envelope over the atlas' span of Omega, with its corner (Omega*, f*).
  const Table& points = table(in, "special_points");
  const std::string Omega_star = cell(points, "Omega_star", "value"), f_star = cell(points, "f_star", "value");
  DataBlock envelope{"Omega, f_esc(Omega) (Sec. 5), and (Omega*, f*) in its place", {}};
  bool corner = std::stod(Omega_star) < Omega_min || std::stod(Omega_star) > Omega_max;
  for (const auto& r : envelope_rows(in)) {
    const double Omega = std::stod(r.Omega);
    if (Omega < Omega_min || Omega > Omega_max) continue;
    if (!corner && Omega > std::stod(Omega_star)) {
      envelope.rows.push_back({Omega_star, f_star});
      corner = true;
    }
    envelope.rows.push_back({r.Omega, r.f_esc});
  }

  Figure fig;
  fig.id = "atlas";
  fig.title = "Escape atlas: P(escape from rest before T = " + T + ") over " + samples + " forcing phases";
  fig.caption = "data: atlas_map.dat (atlas ensemble.csv), atlas_lowest_escape.dat (escape.csv), atlas_envelope.dat "
                "(tables/envelope*.csv)";
  fig.data.push_back(data_file(
      "atlas_map.dat",
      {"escape atlas: per grid point, the fraction of " + samples + " forcing phases phi whose run from rest escapes "
       "before T = " + T + ", copied from the atlas folder's ensemble.csv (committed: tables/atlas/)",
       "grade: estimate (a sample fraction, Wilson 95 % interval) from converged reference runs; " +
           std::to_string(not_converged) + " points have unresolved or estimated samples"},
      {"Omega", "f", "p_escape", "p_lower95", "p_upper95", "escapes"}, {map}));
  fig.data.push_back(data_file(
      "atlas_lowest_escape.dat",
      {"escape atlas: per Omega, the lowest grid f whose run from rest (phi = 0) escapes before T = " + T_from_rest +
       ", from the atlas folder's escape.csv (committed: tables/atlas/)",
       "grade: converged reference runs (only rows of class converged count); the grid's resolution in f applies"},
      {"Omega", "lowest_escaping_f"}, {threshold}));
  fig.data.push_back(data_file(
      "atlas_envelope.dat",
      {"escape atlas: the escape envelope f_esc(Omega) of Sec. 5, the rows Fig. 11 draws (tables/envelope.csv and "
       "its refinement near Omega_star) within the atlas' span of Omega, and the corner (Omega_star, f_star) of "
       "tables/special_points.csv",
       "grade: certified (see the tables' radius columns)"},
      {"Omega", "f_esc"}, {envelope}));

  fig.script = script_frame(fig, 960, 720);
  fig.script +=
      "set datafile missing \"NaN\"\n"
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"forcing frequency Ω\"\n"
      "set ylabel \"forcing amplitude f\"\n"
      "set cblabel \"P(escape), estimate\"\n"
      "set cbrange [0:1]\n"
      "set palette defined (0 \"#f4f4f4\", 0.35 \"#fdd49e\", 0.7 \"#ef6548\", 1 \"#7f0000\")\n"
      "set key inside top right font \",10\"\n"
      "set autoscale xfix\n"
      "set autoscale yfix\n"
      "plot \"atlas_map.dat\" using 1:2:3 with image notitle, \\\n"
      "     \"atlas_envelope.dat\" using 1:2 with lines lw 3 lc rgb \"#1f4ebf\" title \"envelope f_{esc}(Ω), Sec. 5 (certified)\", \\\n"
      "     \"atlas_lowest_escape.dat\" using 1:2 with points pt 9 ps 2.0 lc rgb \"white\" notitle, \\\n"
      "     \"atlas_lowest_escape.dat\" using 1:2 with points pt 8 ps 2.0 lw 1.5 lc rgb \"black\" title \"lowest f escaping from rest (φ = 0) before T = " +
      T_from_rest + "\"\n";
  return fig;
}

}  // namespace qwell::figures
