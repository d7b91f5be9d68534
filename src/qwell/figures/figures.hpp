// The paper's figures (Figs. 2-12), one builder per figure, and the catalogue
// `qwell plot` draws from. Each builder lives in the file of its family.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "qwell/figures/figure.hpp"
#include "qwell/figures/figure_support.hpp"

namespace qwell::figures {

// action_angle_figures.cpp
Figure action_and_frequency_figure(const FigureInputs& in);  // Fig. 2: J(xi), omega(xi)
Figure first_fourier_amplitude_figure(const FigureInputs& in);  // Fig. 3: a_1(xi)
// saddle_energy_figure.cpp
Figure saddle_energy_figure(const FigureInputs& in);  // Fig. 4: xi_s(Omega), Omega_hat
// phase_portraits.cpp: C(nu, xi) at the caption's (Omega, f); Figs. 5-7, 9, 10
Figure phase_portrait_figure(const FigureInputs& in, int figure_number);
// maximal_energy_map.cpp
Figure maximal_energy_map_figure(const FigureInputs& in);  // Fig. 8
// escape_envelope_figure.cpp
Figure escape_envelope_figure(const FigureInputs& in);  // Fig. 11
// The certified envelope rows Fig. 11 draws: tables/envelope.csv and its two
// refinements near Omega_star and Omega_hat, merged in order of Omega.
struct EnvelopeRow {
  std::string Omega, f_m0, f_s, f_mpi, f_esc, mechanism;
};
std::vector<EnvelopeRow> envelope_rows(const FigureInputs& in);
// frequency_response_figure.cpp
Figure frequency_response_figure(const FigureInputs& in);  // Fig. 12
// simulation_figures.cpp: from FigureInputs::simulation (tables/simulation/)
Figure time_history_figure(const FigureInputs& in, int figure_number);  // Figs. 13, 14
Figure simulation_envelope_figure(const FigureInputs& in);               // Fig. 15
// Whether the simulation tables Fig. 13, 14 or 15 is drawn from are at hand.
bool simulation_figure_available(const FigureInputs& in, int figure_number);
// atlas_figure.cpp: from FigureInputs::atlas (tables/atlas/): the ensemble's
// P(escape) map with the envelope and the lowest escaping f from rest.
Figure atlas_figure(const FigureInputs& in);
bool atlas_figure_available(const FigureInputs& in);

struct FigureEntry {
  std::string id;  // "fig11"
  int number = 0;
  std::string what;  // one line for help and listings
  // Empty when the figure cannot be drawn yet; then `unavailable` says why.
  std::function<Figure(const FigureInputs&)> build;
  std::string unavailable;
  bool needs_simulation = false;  // drawn from FigureInputs::simulation
  bool needs_atlas = false;       // drawn from FigureInputs::atlas
};

// Figs. 2-15 in order, then the atlas figure (number 0, id "atlas"). Figs.
// 13-15 are drawn from the committed reference simulations (needs_simulation),
// the atlas figure from the committed escape atlas (needs_atlas).
const std::vector<FigureEntry>& figure_catalogue();

// "fig11", "fig011", "11", "Fig. 11" or "atlas" -> the entry; nullptr if none.
const FigureEntry* find_figure(const std::string& name);

}  // namespace qwell::figures
