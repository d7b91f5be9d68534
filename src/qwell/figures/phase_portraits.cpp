// Figs. 5-7, 9, 10: phase portraits of the resonance manifold C(nu, xi)
// (Eq. (17)) at a caption's (Omega, f): level lines of C, the LPT (the zero
// level through xi = 0) in bold, the stationary points (Eq. (18)) by type,
// and the well's edge xi = 1 (the top of the phase cylinder).
#include <stdexcept>

#include "qwell/figures/figure_sampling.hpp"
#include "qwell/figures/figures.hpp"
#include "qwell/model/resonance_manifold.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell::figures {

namespace {

constexpr long kSampleDigits = 8;
constexpr int kLptSamples = 1000;

std::string two_digit(int n) { return (n < 10 ? "0" : "") + std::to_string(n); }

}  // namespace

Figure phase_portrait_figure(const FigureInputs& in, int figure_number) {
  const std::string source = "Fig. " + std::to_string(figure_number);
  const ParameterSet& p = parameter_set(in, source);
  const std::string id = "fig" + two_digit(figure_number);
  const std::vector<std::string> x_grid = decimal_steps(0, 200, 2, 2);   // nu/pi from 0 to 2
  const std::vector<std::string> xi_grid = decimal_steps(0, 100, 1, 2);  // xi from 0 to 1

  std::vector<std::vector<std::string>> grid, lpt_left, lpt_right, stationary;
  with_rising_precision(kSampleDigits, [&](const Precision& precision) {
    grid.clear();
    lpt_left.clear();
    lpt_right.clear();
    stationary.clear();
    const WellParameters w = well_parameters(precision);
    const Interval Omega = exact(p.Omega, precision), f = exact(p.f, precision), pi = pi_interval();
    for (const auto& x : x_grid) {
      const Interval nu = pi * exact(x, precision);
      for (const auto& xi : xi_grid) grid.push_back({x, xi, rounded(resonance_manifold(nu, exact(xi, precision), Omega, f, w), kSampleDigits)});
      grid.push_back({});  // gnuplot: one scan line per nu
    }
    // The LPT is symmetric under nu -> 2 pi - nu; the model samples nu in [0, pi].
    for (const auto& point : limiting_phase_trajectory(Omega, f, kLptSamples, w)) {
      const std::string xi = rounded(point.xi, kSampleDigits);
      lpt_left.push_back({rounded(point.nu / pi, kSampleDigits), xi});
      lpt_right.push_back({rounded(2 - point.nu / pi, kSampleDigits), xi});
    }
    for (const auto& s : stationary_points(Omega, f, w)) {
      const std::string xi = rounded(s.xi, kSampleDigits), type = s.saddle ? "saddle" : "centre";
      if (s.at_pi) {
        stationary.push_back({"1", xi, type});
      } else {
        stationary.push_back({"0", xi, type});
        stationary.push_back({"2", xi, type});
      }
    }
  });

  const Table& figure_table = table(in, "figure_parameters");
  auto figure_cell = [&](const std::string& c) { return cell(figure_table, source, c); };

  Figure fig;
  fig.id = id;
  fig.title = source + ": resonance manifold C(ν, ξ) at Ω = " + p.Omega + ", f = " + p.f;
  fig.caption = "data: " + id + "_manifold.dat, _lpt.dat, _stationary_points.dat (qwell model), _levels.dat "
                "(tables/figure_parameters.csv)";
  const std::string at = "at Omega = " + p.Omega + ", f = " + p.f + " (claims catalogue, " + p.id + ")";
  const std::string rounding =
      "certified enclosures, each printed correctly rounded to " + std::to_string(kSampleDigits) + " significant digits";
  fig.data.push_back(data_file(id + "_manifold.dat",
                               {source + ": C(nu, xi) = xi - (f/2) a_1(xi) cos(nu) - Omega J(xi) (Eq. (17)) " + at,
                                "on the grid nu/pi = 0..2 step 0.02, xi = 0..1 step 0.01; " + rounding},
                               {"nu_over_pi", "xi", "C"}, {{"C on the grid, one scan line per nu", grid}}));
  fig.data.push_back(data_file(id + "_lpt.dat",
                               {source + ": the limiting phase trajectory C = 0 from xi = 0 to its end (Sec. 3-4) " + at,
                                std::to_string(kLptSamples) + " + 1 points equally spaced in xi^(1/4), not clipped at the well's "
                                "edge; " + rounding},
                               {"nu_over_pi", "xi"},
                               {{"nu in [0, pi]", lpt_left}, {"the mirror image nu -> 2 pi - nu", lpt_right}}));
  fig.data.push_back(data_file(id + "_stationary_points.dat",
                               {source + ": stationary points of C on nu = 0 (drawn at nu/pi = 0 and 2) and nu = pi, "
                                "0 < xi <= 1 (Eq. (18)) " + at,
                                "type by the sign of the Hessian (saddle or centre), decided by interval arithmetic; " + rounding},
                               {"nu_over_pi", "xi", "type"}, {{"stationary points", stationary}}));
  fig.data.push_back(data_file(
      id + "_levels.dat",
      {source + ": the LPT's maximal energy xi_tilde (Eq. (28)) and the saddle energy xi_s (Eq. (20)), copied from "
       "tables/figure_parameters.dat (certified: the true value lies within the radius)",
       "xi_edge is the well's edge, U(q) = 1 (Eq. (1)): the top of the phase cylinder"},
      {"xi_tilde", "xi_tilde_radius", "branch", "escaped", "xi_s", "xi_s_radius", "xi_edge"},
      {{"levels",
        {{figure_cell("xi_tilde"), figure_cell("xi_tilde_radius"), figure_cell("branch"), figure_cell("escaped"),
          figure_cell("xi_s"), figure_cell("xi_s_radius"), "1"}}}}));

  const std::string m = id + "_manifold.dat", lpt = id + "_lpt.dat", sp = id + "_stationary_points.dat",
                    lv = id + "_levels.dat";
  // The LPT's maximum is drawn where it lies inside the well (the table
  // says whether it escapes).
  const std::string maximum_line =
      figure_cell("escaped") == "true"
          ? std::string()
          : ",\\\n     xi_tilde with lines dt 2 lw 2 lc rgb \"#1f4e9c\" title sprintf(\"LPT's maximum ξ̃ = %.4f\", xi_tilde)";
  // One series per type of stationary point present.
  std::string points_lines;
  for (const auto& [type, style] : {std::pair<std::string, std::string>{"saddle", "pt 5 ps 1.6 lc rgb \"#008800\""},
                                    std::pair<std::string, std::string>{"centre", "pt 7 ps 1.6 lc rgb \"#8800aa\""}}) {
    bool present = false;
    for (const auto& row : stationary) present = present || row[2] == type;
    if (present)
      points_lines += ",\\\n     \"" + sp + "\" using 1:(strcol(3) eq \"" + type + "\" ? $2 : NaN) with points " + style +
                      " title \"" + type + "\"";
  }
  points_lines += "\n";
  fig.script = script_frame(fig, 900, 720);
  fig.script +=
      "stats \"" + lv + "\" using 1 nooutput prefix \"tilde\"\n"
      "stats \"" + lv + "\" using 7 nooutput prefix \"edge\"\n"
      "xi_tilde = tilde_min\n"
      "xi_edge = edge_min\n"
      "# level lines of C: gnuplot's contouring of the sampled grid\n"
      "set contour base\n"
      "unset surface\n"
      "set cntrparam linear\n"
      "set cntrparam levels auto 16\n"
      "set table $levels\n"
      "splot \"" + m + "\" using 1:2:3 with lines\n"
      "unset table\n"
      "set cntrparam levels discrete 0\n"
      "set table $zero\n"
      "splot \"" + m + "\" using 1:2:3 with lines\n"
      "unset table\n"
      "unset contour\n"
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"slow phase ν / π\"\n"
      "set ylabel \"averaged energy ξ\"\n"
      "set xrange [0:2]\n"
      "set yrange [0:1.08]\n"
      "set xtics 0.25\n"
      "set key below horizontal maxcols 4 spacing 1.1\n"
      "set bmargin 10\n"
      "plot $levels using 1:2 with lines lw 1 lc rgb \"#b0b0b0\" title \"level lines of C\", \\\n"
      "     $zero using 1:2 with lines lw 1.5 lc rgb \"#e06060\" title \"C = 0\", \\\n"
      "     \"" + lpt + "\" using 1:2 with lines lw 3.5 lc rgb \"#cc0000\" title \"LPT (C = 0 from ξ = 0)\", \\\n"
      "     xi_edge with lines dt 2 lw 2 lc rgb \"black\" title \"well's edge ξ = 1\"" +
      maximum_line + points_lines;
  return fig;
}

}  // namespace qwell::figures
