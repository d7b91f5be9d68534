#include <cctype>

#include "qwell/figures/figures.hpp"

namespace qwell::figures {

namespace {

FigureEntry portrait(int number, const char* what) {
  return {"fig" + std::string(number < 10 ? "0" : "") + std::to_string(number), number, what,
          [number](const FigureInputs& in) { return phase_portrait_figure(in, number); }, {}};
}

FigureEntry simulated(int number, const char* what) {
  FigureEntry e{"fig" + std::to_string(number), number, what,
                [number](const FigureInputs& in) {
                  return number == 15 ? simulation_envelope_figure(in) : time_history_figure(in, number);
                },
                "it is drawn from the reference simulations in tables/simulation/ (scripts/simulation-tables.sh), "
                "which are not in the --simulation folder"};
  e.needs_simulation = true;
  return e;
}

FigureEntry atlas() {
  FigureEntry e{"atlas", 0, "escape atlas: P(escape) over (Omega, f) with the envelope and the lowest escaping f",
                atlas_figure,
                "it is drawn from the committed escape atlas in tables/atlas/ (scripts/atlas-tables.sh), "
                "which is not in the --atlas folder"};
  e.needs_atlas = true;
  return e;
}

}  // namespace

const std::vector<FigureEntry>& figure_catalogue() {
  static const std::vector<FigureEntry> all = {
      {"fig02", 2, "averaged action J(xi) and response frequency omega(xi)", action_and_frequency_figure, {}},
      {"fig03", 3, "first Fourier amplitude a_1(xi)", first_fourier_amplitude_figure, {}},
      {"fig04", 4, "saddle energy xi_s(Omega) with Omega_hat", saddle_energy_figure, {}},
      portrait(5, "phase portrait: escape through the saddle mechanism"),
      portrait(6, "phase portrait: escape through MM0"),
      portrait(7, "phase portrait: MMpi"),
      {"fig08", 8, "maximal transient energy xi_tilde(Omega, f) with iso-energy lines", maximal_energy_map_figure, {}},
      portrait(9, "phase portrait: SM and MMpi coexist at (Omega_hat, f_hat)"),
      portrait(10, "phase portrait: SM and MM0 coexist at (Omega_star, f_star)"),
      {"fig11", 11, "escape envelope with its three mechanisms", escape_envelope_figure, {}},
      {"fig12", 12, "frequency response curves for f = 0.1, 0.25, 0.5", frequency_response_figure, {}},
      simulated(13, "time histories: escape through MM0"),
      simulated(14, "time histories: escape through the saddle mechanism"),
      simulated(15, "analytic envelope and response against the reference simulations"),
      atlas(),
  };
  return all;
}

const FigureEntry* find_figure(const std::string& name) {
  for (const auto& e : figure_catalogue())
    if (e.number == 0 && e.id == name) return &e;
  std::string digits;
  for (char c : name)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  std::string rest;
  for (char c : name)
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != ' ' && c != '.') rest += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (digits.empty() || digits.size() > 3 || !(rest.empty() || rest == "fig")) return nullptr;
  const int number = std::stoi(digits);
  for (const auto& e : figure_catalogue())
    if (e.number != 0 && e.number == number) return &e;
  return nullptr;
}

}  // namespace qwell::figures
