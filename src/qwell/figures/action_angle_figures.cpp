// Figs. 2-3: the free oscillator's averaged action, response frequency and
// first Fourier amplitude against the averaged energy xi (Sec. 3).
#include "qwell/figures/figures.hpp"

namespace qwell::figures {

namespace {

constexpr long kSampleDigits = 10;

// xi from 0 to 1: finer below 0.01, where xi^(1/4) is steep.
std::vector<std::string> energy_grid() {
  std::vector<std::string> xi = decimal_steps(0, 9, 1, 3);
  for (const auto& x : decimal_steps(1, 100, 1, 2)) xi.push_back(x);
  return xi;
}

std::vector<std::vector<std::string>> sampled(const std::vector<std::string>& functions) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& xi : energy_grid()) {
    std::vector<std::string> row{xi};
    for (const auto& fn : functions) row.push_back(sample(fn + "(" + xi + ")", kSampleDigits));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string sampled_note() {
  return "each value is `qwell eval` at the exact decimal xi, correctly rounded to " +
         std::to_string(kSampleDigits) + " significant digits (certified)";
}

}  // namespace

Figure action_and_frequency_figure(const FigureInputs&) {
  Figure fig;
  fig.id = "fig02";
  fig.title = "Fig. 2: averaged action J(ξ) and response frequency ω(ξ), Eqs. (12), (13)";
  fig.caption = "data: fig02_action_frequency.dat, qwell eval J(xi) and omega(xi)";
  fig.data.push_back(data_file("fig02_action_frequency.dat",
                               {"Fig. 2: J(xi) = beta xi^(3/4) (Eq. (12)) and omega(xi) = (pi/K(1/sqrt2)) xi^(1/4) (Eq. (13))",
                                sampled_note()},
                               {"xi", "J", "omega"}, {{"J and omega against xi", sampled({"J", "omega"})}}));
  fig.script = script_frame(fig, 1100, 480);
  fig.script +=
      "set multiplot layout 1,2 title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"averaged energy ξ\"\n"
      "set key left top\n"
      "set title \"a) averaged action\"\n"
      "set ylabel \"J\"\n"
      "plot \"fig02_action_frequency.dat\" using 1:2 with lines lw 2 lc rgb \"#1f4e9c\" title \"J(ξ) = β ξ^{3/4}\"\n"
      "set title \"b) response frequency\"\n"
      "set ylabel \"ω\"\n"
      "plot \"fig02_action_frequency.dat\" using 1:3 with lines lw 2 lc rgb \"#b22222\" title \"ω(ξ) = (π / K(1/√2)) ξ^{1/4}\"\n"
      "unset multiplot\n";
  return fig;
}

Figure first_fourier_amplitude_figure(const FigureInputs&) {
  Figure fig;
  fig.id = "fig03";
  fig.title = "Fig. 3: first Fourier amplitude a_1(ξ) of the free orbit, Eq. (16)";
  fig.caption = "data: fig03_first_fourier_amplitude.dat, qwell eval a1(xi)";
  fig.data.push_back(data_file("fig03_first_fourier_amplitude.dat",
                               {"Fig. 3: a_1(xi) = alpha xi^(1/4), alpha = 2 pi eta / (K(i) (1 + eta^2)) (Eq. (16))",
                                sampled_note()},
                               {"xi", "a1"}, {{"a1 against xi", sampled({"a1"})}}));
  fig.script = script_frame(fig, 800, 560);
  fig.script +=
      "set title \"" + fig.title + "\\n{/*0.8 " + literal(fig.caption) + "}\"\n"
      "set xlabel \"averaged energy ξ\"\n"
      "set ylabel \"a_1\"\n"
      "set key left top\n"
      "plot \"fig03_first_fourier_amplitude.dat\" using 1:2 with lines lw 2 lc rgb \"#1f4e9c\" title \"a_1(ξ) = α ξ^{1/4}\"\n";
  return fig;
}

}  // namespace qwell::figures
