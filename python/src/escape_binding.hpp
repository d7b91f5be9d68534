// qwell.escape: one escape question by the library's integrators
// (reference_run, odeint_peers, certified_escape), with the analysis of
// Secs. 4-5 beside it, as typed results (not the CLI's text).
#pragma once

#include <optional>
#include <string>

#include "certified_value.hpp"
#include "qwell/dynamics/certified_escape.hpp"
#include "qwell/dynamics/reference_run.hpp"

namespace qwell::python {

struct EscapeRequest {
  EscapeProblem problem;
  Integrator integrator = Integrator::reference;
  ReferenceOptions reference;
  bool certify = false;
  long certify_digits = 0;  // 0: auto, 25 + decades of the reference run's variational growth (at least 30)
};

struct EscapeOutcome {
  EscapeProblem problem;
  EscapeResult result;
  Certified xi_tilde, f_esc;  // Eq. (28) and the envelope at (Omega, f), 10 digits as `qwell escape`
  std::string mechanism;      // beyond the envelope the escape's, below it the LPT's branch
  double first_beat_end = -1;
  std::optional<CertifiedEscapeResult> proof;  // certify=True
  long certified_digits = 0;
  Certified t_escape_enclosure, max_abs_q_enclosure, max_energy_enclosure, enclosed_until;
};

// Parses the keyword arguments as `qwell escape` does its options (the same
// messages, with the Python names); throws std::invalid_argument.
EscapeRequest escape_request(const std::string& Omega, const std::string& f, const std::string& T,
                             const std::string& phase, const std::string& phi, const std::string& integrator,
                             bool certify, long certify_digits);

// Runs it; call without the GIL (every step sets its own precision).
EscapeOutcome run_escape(const EscapeRequest& request);

}  // namespace qwell::python
