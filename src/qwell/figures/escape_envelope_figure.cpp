// Fig. 11: the escape envelope (Sec. 5) with its three mechanisms, each solid
// where it governs and dashed where another overrules it, the coexistence
// points (Omega_star, f_star) and (Omega_hat, f_hat), and, beyond Omega_hat,
// the paper's literal f = max{f_m0, f_s, f_mpi} (Sec. 5.3) where it differs
// from the envelope (the saddle has left the well there, Eq. (21)).
#include <map>
#include <string>
#include <vector>

#include "qwell/figures/figure_sampling.hpp"
#include "qwell/figures/figures.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell::figures {

namespace {

bool positive(const std::string& decimal) { return decimal != "0" && decimal.front() != '-'; }

}  // namespace

std::vector<EnvelopeRow> envelope_rows(const FigureInputs& in) {
  // The envelope table and its two refinements, merged in order of Omega
  // (each key an exact decimal; the refinements win where keys coincide).
  std::map<double, EnvelopeRow> merged;
  for (const char* name : {"envelope", "envelope_near_Omega_star", "envelope_near_Omega_hat"}) {
    const Table& t = table(in, name);
    const std::size_t w = column(t, "Omega"), m0 = column(t, "f_m0"), s = column(t, "f_s"), pi = column(t, "f_mpi"),
                      esc = column(t, "f_esc"), mech = column(t, "mechanism");
    for (const auto& row : t.rows) merged[std::stod(row[w])] = {row[w], row[m0], row[s], row[pi], row[esc], row[mech]};
  }
  std::vector<EnvelopeRow> rows;
  for (auto& [key, r] : merged) rows.push_back(std::move(r));
  return rows;
}

Figure escape_envelope_figure(const FigureInputs& in) {
  const std::vector<EnvelopeRow> merged = envelope_rows(in);
  const Table& points = table(in, "special_points");
  auto point = [&](const char* name) { return cell(points, name, "value"); };
  const std::vector<std::string> star{point("Omega_star"), point("f_star")}, hat{point("Omega_hat"), point("f_hat")},
      m0_zero{point("Omega_m0_zero"), "0"};

  DataBlock mm0{"MM0 governs: f_m0 (Eq. (29)) for Omega < Omega_star", {}},
      mm0_over{"MM0 overruled: f_m0 from Omega_star to its zero at 1/beta", {star}},
      sm{"SM governs: f_s (Eq. (22)) from Omega_star to Omega_hat", {star}},
      sm_over{"SM overruled: f_s for Omega < Omega_star", {}},
      mmpi{"MMpi governs: f_mpi (Eq. (30)) for Omega > Omega_hat", {hat}},
      mmpi_over{"MMpi overruled: f_mpi from its zero at 1/beta to Omega_hat", {m0_zero}},
      paper{"the paper's max{f_m0, f_s, f_mpi} (Sec. 5.3) where it differs from the envelope", {hat}};
  for (const auto& r : merged) {
    if (r.mechanism == "MM0") {
      mm0.rows.push_back({r.Omega, r.f_m0});
      sm_over.rows.push_back({r.Omega, r.f_s});
    } else if (positive(r.f_m0)) {
      mm0_over.rows.push_back({r.Omega, r.f_m0});
    }
    if (r.mechanism == "SM") sm.rows.push_back({r.Omega, r.f_s});
    if (r.mechanism == "MMpi") mmpi.rows.push_back({r.Omega, r.f_mpi});
    else if (positive(r.f_mpi)) mmpi_over.rows.push_back({r.Omega, r.f_mpi});
  }
  mm0.rows.push_back(star);
  mm0_over.rows.push_back(m0_zero);
  sm.rows.push_back(hat);
  sm_over.rows.push_back(star);
  mmpi_over.rows.push_back(hat);

  // The literal formula, evaluated by the model where it certifiably differs
  // from the envelope, at the tables' digits.
  with_rising_precision(in.digits, [&](const Precision& precision) {
    paper.rows.resize(1);
    const WellParameters w = well_parameters(precision);
    for (const auto& r : merged) {
      const Interval Omega = exact(r.Omega, precision);
      const Interval literal_max = escape_amplitude_paper_max(Omega, w);
      if (!overlaps(literal_max, escape_amplitude(Omega, w).f)) paper.rows.push_back({r.Omega, rounded(literal_max, in.digits)});
    }
  });

  Figure fig;
  fig.id = "fig11";
  fig.title = "Fig. 11: escape envelope of the quartic well, Sec. 5";
  fig.caption = "data: fig11_envelope.dat, fig11_special_points.dat (tables/envelope*.csv, special_points.csv)";
  fig.data.push_back(data_file(
      "fig11_envelope.dat",
      {"Fig. 11: the three mechanisms' escape amplitudes, split where each governs or is overruled (solid, dashed)",
       "rows copied from tables/envelope.csv and its two refinements near Omega_star and Omega_hat; the branch "
       "ends are the special points of tables/special_points.csv (certified: see the tables' radius columns)",
       "the last block is qwell's evaluation of the paper's literal max{f_m0, f_s, f_mpi} where it certifiably "
       "differs from the envelope, correctly rounded to " + std::to_string(in.digits) + " digits"},
      {"Omega", "f"}, {mm0, mm0_over, sm, sm_over, mmpi, mmpi_over, paper}));
  fig.data.push_back(data_file(
      "fig11_special_points.dat",
      {"Fig. 11: (Omega_star, f_star) where MM0 and SM coexist (Eqs. (31), (32)) and (Omega_hat, f_hat) where SM "
       "and MMpi coexist (Eqs. (21), (23)), copied from tables/special_points.csv"},
      {"point", "Omega", "f"}, {{"coexistence points", {{"star", star[0], star[1]}, {"hat", hat[0], hat[1]}}}}));

  const std::string e = "\"fig11_envelope.dat\"";
  fig.script = script_frame(fig, 960, 640);
  fig.script +=
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"forcing frequency Ω\"\n"
      "set ylabel \"critical forcing amplitude f\"\n"
      "set yrange [0:*]\n"
      "set key top left\n"
      "plot " + e + " index 0 using 1:2 with lines lw 2.5 lc rgb \"#1f4ebf\" title \"MM0: f_{m,0}(Ω), Eq. (29)\", \\\n"
      "     " + e + " index 1 using 1:2 with lines lw 1.5 dt 2 lc rgb \"#1f4ebf\" title \"MM0 overruled\", \\\n"
      "     " + e + " index 2 using 1:2 with lines lw 2.5 lc rgb \"#d01010\" title \"SM: f_s(Ω), Eq. (22)\", \\\n"
      "     " + e + " index 3 using 1:2 with lines lw 1.5 dt 2 lc rgb \"#d01010\" title \"SM overruled\", \\\n"
      "     " + e + " index 4 using 1:2 with lines lw 2.5 lc rgb \"black\" title \"MMπ: f_{m,π}(Ω), Eq. (30)\", \\\n"
      "     " + e + " index 5 using 1:2 with lines lw 1.5 dt 2 lc rgb \"black\" title \"MMπ overruled\", \\\n"
      "     " + e + " index 6 using 1:2 with lines lw 2 dt 4 lc rgb \"#ff8c00\" title \"paper's max\\\\{f_{m,0}, f_s, f_{m,π}\\\\} beyond Ω̂\", \\\n"
      "     \"fig11_special_points.dat\" using 2:(strcol(1) eq \"star\" ? $3 : NaN) with points pt 6 ps 2.2 lw 2 lc rgb \"#1f4ebf\" title \"(Ω*, f*): MM0 and SM coexist\", \\\n"
      "     \"fig11_special_points.dat\" using 2:(strcol(1) eq \"hat\" ? $3 : NaN) with points pt 6 ps 2.2 lw 2 lc rgb \"black\" title \"(Ω̂, f̂): SM and MMπ coexist\"\n";
  return fig;
}

}  // namespace qwell::figures
