// Fig. 8: the maximal transient energy xi_tilde(Omega, f) over the forcing
// plane (Eq. (28)), with iso-energy lines, the saddle-mechanism curve f_s
// (Eq. (22)) that divides the plane, and the escape curve xi_tilde = 1.
//
// An iso-energy line xi_tilde = c is f_m0(Omega | c) (Eq. (25)) above f_s and
// f_mpi(Omega | c) (Eq. (27)) below it, the latter only while c < xi_s(Omega)
// (the lower root of Eq. (28)). With s = c^(1/4), f_m0(Omega | c) = f_s(Omega)
// is Eq. (31) with beta Omega / s for beta Omega, so the MM0 line meets f_s at
// Omega_star c^(1/4); the MMpi line meets it where xi_s(Omega) = c, at
// Omega_hat c^(1/4) (Eq. (20)).
#include "qwell/figures/figure_sampling.hpp"
#include "qwell/figures/figures.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell::figures {

Figure maximal_energy_map_figure(const FigureInputs& in) {
  constexpr long kSampleDigits = 10;
  const std::vector<std::string> levels = decimal_steps(1, 9, 1, 1);       // c = 0.1 .. 0.9
  const std::vector<std::string> omegas = decimal_steps(10, 250, 1, 2);    // Omega = 0.10 .. 2.50

  std::vector<DataBlock> iso;
  std::vector<std::vector<std::string>> saddle_curve;
  with_rising_precision(kSampleDigits, [&](const Precision& precision) {
    iso.clear();
    saddle_curve.clear();
    const WellParameters w = well_parameters(precision);
    const Interval Omega_star = coexistence_frequency(w.beta), Omega_hat = saddle_vanishing_frequency(w.beta);
    for (const auto& w_text : omegas)
      saddle_curve.push_back({w_text, rounded(critical_amplitude_saddle(exact(w_text, precision), w.beta, w.alpha), kSampleDigits)});
    for (const auto& c_text : levels) {
      const Interval c = exact(c_text, precision), quarter = sqrt(sqrt(c));
      DataBlock mm0{"xi_tilde = " + c_text + ", MM0 branch f_m0(Omega | xi_tilde) above f_s", {}};
      DataBlock mmpi{"xi_tilde = " + c_text + ", MMpi branch f_mpi(Omega | xi_tilde) below f_s", {}};
      for (const auto& w_text : omegas) {
        const Interval Omega = exact(w_text, precision);
        const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
        const Interval f_m0 = critical_amplitude_maximum_zero(Omega, c, w.beta, w.alpha);
        if (certified_compare(f_m0, f_s, "an iso-energy line against f_s") > 0)
          mm0.rows.push_back({w_text, rounded(f_m0, kSampleDigits), c_text});
        if (certified_compare(saddle_energy(Omega, w.beta), c, "an iso-energy line against xi_s") > 0)
          mmpi.rows.push_back({w_text, rounded(critical_amplitude_maximum_pi(Omega, c, w.beta, w.alpha), kSampleDigits), c_text});
      }
      // Where each branch meets f_s, so that the lines end on the curve.
      const Interval mm0_end = Omega_star * quarter, mmpi_end = Omega_hat * quarter;
      mm0.rows.push_back({rounded(mm0_end, kSampleDigits),
                          rounded(critical_amplitude_saddle(mm0_end, w.beta, w.alpha), kSampleDigits), c_text});
      mmpi.rows.insert(mmpi.rows.begin(), {rounded(mmpi_end, kSampleDigits),
                                           rounded(critical_amplitude_saddle(mmpi_end, w.beta, w.alpha), kSampleDigits),
                                           c_text});
      iso.push_back(std::move(mm0));
      iso.push_back(std::move(mmpi));
    }
  });

  const Table& map = table(in, "maximal_energy");
  const std::size_t c_Omega = column(map, "Omega"), c_f = column(map, "f"), c_xi = column(map, "xi_tilde");
  std::vector<std::vector<std::string>> map_rows;
  for (std::size_t r = 0; r < map.rows.size(); ++r) {
    if (r > 0 && map.rows[r][c_Omega] != map.rows[r - 1][c_Omega]) map_rows.push_back({});  // scan line per Omega
    map_rows.push_back({map.rows[r][c_Omega], map.rows[r][c_f], map.rows[r][c_xi]});
  }
  const Table& envelope = table(in, "envelope");
  std::vector<std::vector<std::string>> escape_rows;
  for (const auto& row : envelope.rows)
    escape_rows.push_back({row[column(envelope, "Omega")], row[column(envelope, "f_esc")], row[column(envelope, "mechanism")]});

  Figure fig;
  fig.id = "fig08";
  fig.title = "Fig. 8: maximal transient energy ξ̃(Ω, f), Eq. (28), with iso-energy lines";
  fig.caption = "data: fig08_*.dat, from tables/maximal_energy.csv, envelope.csv and the qwell model";
  const std::string rounding =
      "certified enclosures, each printed correctly rounded to " + std::to_string(kSampleDigits) + " significant digits";
  fig.data.push_back(data_file("fig08_maximal_energy.dat",
                               {"Fig. 8: xi_tilde(Omega, f), clipped at 1 (escape), copied from tables/maximal_energy.csv "
                                "(certified: see the table's radius column)"},
                               {"Omega", "f", "xi_tilde"}, {{"xi_tilde, one scan line per Omega", map_rows}}));
  fig.data.push_back(data_file("fig08_escape_curve.dat",
                               {"Fig. 8: the escape curve xi_tilde = 1, f_esc(Omega) copied from tables/envelope.csv "
                                "(certified: see the table's radius column)"},
                               {"Omega", "f_esc", "mechanism"}, {{"escape curve", escape_rows}}));
  fig.data.push_back(data_file("fig08_iso_energy.dat",
                               {"Fig. 8: iso-energy lines xi_tilde = c: f_m0(Omega | c) (Eq. (25)) where it exceeds f_s, "
                                "f_mpi(Omega | c) (Eq. (27)) where c < xi_s(Omega); each branch extended to where it meets "
                                "f_s (Omega_star c^(1/4) and Omega_hat c^(1/4))",
                                "sides of f_s and xi_s decided by interval comparison; " + rounding},
                               {"Omega", "f", "xi_tilde"}, iso));
  fig.data.push_back(data_file("fig08_saddle_curve.dat",
                               {"Fig. 8: f_s(Omega) = 8 beta^3 Omega^3 / (27 alpha) (Eq. (22)), the curve dividing the MM0 "
                                "(above) and MMpi (below) regions; " + rounding},
                               {"Omega", "f_s"}, {{"f_s against Omega", saddle_curve}}));

  fig.script = script_frame(fig, 960, 680);
  fig.script +=
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"forcing frequency Ω\"\n"
      "set ylabel \"forcing amplitude f\"\n"
      "set cblabel \"maximal transient energy ξ̃\"\n"
      "# the map's own extent (the table's grid)\n"
      "stats \"fig08_maximal_energy.dat\" using 1:2 nooutput prefix \"map\"\n"
      "set xrange [map_min_x:map_max_x]\n"
      "set yrange [map_min_y:map_max_y]\n"
      "set cbrange [0:1]\n"
      "set palette defined (0 \"#30123b\", 0.25 \"#3e62cf\", 0.5 \"#1fc8b5\", 0.75 \"#a4e34a\", 0.97 \"#e8d53a\", 1 \"#ffe600\")\n"
      "set key opaque box top right\n"
      "plot \"fig08_maximal_energy.dat\" using 1:2:3 with image notitle, \\\n"
      "     \"fig08_iso_energy.dat\" using 1:2 with lines lw 1 lc rgb \"black\" title \"iso-energy lines, labelled by ξ̃\", \\\n"
      "     \"fig08_iso_energy.dat\" index 1:" + std::to_string(2 * levels.size() - 1) + ":2 every ::0::0 using 1:2:(sprintf(\"%.1f\", $3)) with labels font \",9\" offset 1.6,-0.4 tc rgb \"black\" notitle, \\\n"
      "     \"fig08_saddle_curve.dat\" using 1:2 with lines lw 2.5 lc rgb \"#202020\" dt 1 title \"f_s(Ω): saddle mechanism\", \\\n"
      "     \"fig08_escape_curve.dat\" using 1:2 with lines lw 3 lc rgb \"#cc0000\" title \"escape curve ξ̃ = 1\"\n";
  return fig;
}

}  // namespace qwell::figures
