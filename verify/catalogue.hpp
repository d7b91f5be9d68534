// The claims catalogue: the paper as one data module (verify/claims.json,
// compiled in). Every printed equation form, printed number, parameter set
// and caption statement is a field of its record; records hold only what the
// paper says, verdicts are computed by the checker. Each kind has its own
// fields, validated when the catalogue loads.
//
// This reader does not use GiNaC: qwell check and qwell tables take the
// figure parameter sets from here (target qwell_catalogue).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "qwell/tables/reference_tables.hpp"

namespace qwell::verify {

struct Circle {
  std::string colour;
  std::vector<std::string> joins;  // the two mechanisms whose coexistence it marks
};

struct Claim {
  // Every kind.
  std::string id;         // stable, never reused
  std::string source;     // "Eq. (22)", "Fig. 7", "(A.5)", "Sec. 5.3"
  std::string section;    // "Sec. 4.1"
  std::string kind;       // see kKinds in catalogue.cpp
  std::string statement;  // what the paper says
  std::string same_as;    // an erratum that is the same slip as this one's (earlier record)
  // The qualifications of the sentence's paragraph, quoted: the record is judged with them.
  std::string context;
  std::string role;       // "definition": the paper defines it (verdict `definition`), "" otherwise

  // derivation: the route that decides it, and printed forms in GiNaC syntax
  // (xi, beta, alpha, Omega, f, K, nu, sigma, Pi).
  std::string check;
  std::string closed_form;  // the printed right-hand side
  std::string condition;    // a printed equation "expression = 0" (the first line of a system)
  std::string defines;      // the symbol the closed form gives (f, xi, Omega)
  std::vector<std::string> amplitudes;  // printed forcing amplitudes the statement is about
  // derivation: the further printed forms the check reads, in GiNaC syntax: the later lines of a printed
  // system (Eqs. (24), (26)), the steps of a printed chain ((A.1)).
  std::vector<std::string> forms;
  std::string mapping;  // derivation: what the text calls the map (Omega, f) -> xi_tilde: injective | single-valued

  std::string constant;     // constant: its name in the constants catalogue
  std::string paper_route;  // constant: the route that is the paper's own formula
  std::vector<std::string> reduces_to_paper;  // constant: routes that are the paper's formula through the engine's identities
  std::string quantity;     // printed: the qwell eval expression the number claims
  std::string printed;      // printed: the decimal exactly as printed
  std::string Omega, f;     // parameter_set / simulation / derivation: exact decimals as printed
  std::string mechanism;    // parameter_set / simulation / response_curve: MM0, SM or MMpi
  std::string coexistence;  // parameter_set: Omega_star or Omega_hat
  std::optional<bool> escape;
  // simulation: the robustness set the verdict must survive (issue 24): "box" (the parameter box the printed
  // digits allow), "phase" (Eq. (2) cos and Eq. (4) sin forcing), "thresholds" (each classifier threshold and
  // tolerance a factor 2 each way), "horizons" (every committed terminal time).
  std::vector<std::string> robustness;

  // citation: "<operation> cites[0] (into cites[1]) yields `yields`".
  std::string operation;  // substitute | solve | equate | invert
  std::vector<std::string> cites;
  std::string yields;
  std::vector<std::string> signs;  // invert: the sign of Eq. (28) the text gives each cited equation

  // stationary_points: how many of each type the text says lie on a line.
  std::string line;       // "0" or "pi" (stationary_points); "horizontal" or "vertical" (response_curve)
  std::string amplitude;  // "f_s" (at the saddle mechanism's amplitude) or "any"
  std::optional<long> saddles, centres;
  std::vector<std::string> Omega_range, f_range;  // [lo, hi] exact decimals

  // roots (Eq. (28)).
  std::string sign;    // "+" or "-"
  std::string region;  // roots: "f<f_s" | "f>f_s"; region: "escape" | "safe"
  std::optional<long> count;
  std::string root;    // "lower" | "larger"

  // monotonicity: the closed form of record `of` in `variable` over `range`.
  std::string of, variable, direction;
  std::vector<std::string> range;

  // region: a colour of a figure named as a region of the (Omega, f) plane.
  std::string figure, colour, energy;  // energy: "1" or "<1"

  // response_curve: which intersection of Fig. 12 is which bifurcation.
  std::string branch;       // "left" | "right" | "" (the line itself)
  std::string bifurcation;  // "I" | "II"

  // envelope_segments: the mechanisms along the envelope, in order of Omega,
  // separated by the special frequencies; the caption's colours and circles.
  std::vector<std::string> segments;
  std::vector<std::pair<std::string, std::string>> colours;
  std::vector<Circle> circles;

  // equality: "=" or "~" as printed, and how many harmonics the right side keeps.
  std::string relation;
  std::optional<long> terms;
  std::string equates;  // "displacement" (q = its first harmonic) or "series" (the first harmonic = the full series)
};

// A record that breaks its kind's schema; the message names the record.
struct CatalogueError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses and validates a catalogue document (throws CatalogueError).
std::vector<Claim> parse_claims(std::string_view json);

// All claims in the paper's order, from the compiled-in catalogue.
const std::vector<Claim>& claims();
// The record with this id, or nullptr.
const Claim* find_claim(std::string_view id);

// The (Omega, f) sets the figure captions use, for the reference tables.
std::vector<ParameterSet> figure_parameter_sets();

}  // namespace qwell::verify
