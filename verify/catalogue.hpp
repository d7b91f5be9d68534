// The claims catalogue: what the paper states, one record per equation and
// printed number (verify/claims.json, compiled into the library). Records
// hold only what the paper says; verdicts are computed by the checker.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qwell/tables/reference_tables.hpp"

namespace qwell::verify {

struct Claim {
  std::string id;         // stable, never reused
  std::string source;     // "Eq. (22)", "Fig. 7", "(A.5)", "Sec. 5.3"
  std::string section;    // "Sec. 4.1"
  std::string kind;       // derivation | constant | printed | parameter_set | simulation
  std::string statement;  // what the paper says
  std::string check;      // derivation: the route that decides it
  std::string closed_form;  // derivation: the printed formula, in GiNaC syntax (xi, beta, alpha, Omega, f, K, Pi)
  std::string constant;   // constant: its name in the constants catalogue
  std::string quantity;   // printed: the qwell eval expression the number claims
  std::string printed;    // printed: the decimal exactly as printed
  std::string Omega, f;   // parameter_set / simulation: exact decimals as printed
  std::string mechanism;  // parameter_set / simulation: MM0, SM or MMpi
  std::string coexistence;  // parameter_set: Omega_star or Omega_hat
  std::optional<bool> escape;
};

// All claims in the paper's order. Throws std::runtime_error if the
// catalogue is malformed (a build-time file, so this is a bug, not input).
const std::vector<Claim>& claims();

// The (Omega, f) sets the figure captions use, for the reference tables.
std::vector<ParameterSet> figure_parameter_sets();

}  // namespace qwell::verify
