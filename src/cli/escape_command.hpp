// `qwell escape`: does the particle starting from rest leave the well before
// T (Eq. (2), criterion Eq. (3))? The reference verdict by default, with the
// analysis of Secs. 4-5 beside it. Also the pieces escape-scan and response
// share: the integration settings, the analytic columns, the output row.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "qwell/dynamics/escape_run.hpp"
#include "qwell/dynamics/reference_run.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::cli {

// The options every dynamics command takes.
struct DynamicsOptions {
  std::string T = "2000", phase = "cos", phi = "0";
  std::string integrator = "reference", precision = "auto", tolerance = "1e-10", max_digits = "400";
};
void add_dynamics_options(CLI::App& app, DynamicsOptions& options, bool with_integrator = true);

struct DynamicsSettings {
  EscapeProblem base;  // Omega and f filled per point
  Integrator integrator = Integrator::reference;
  ReferenceOptions reference;
};
DynamicsSettings parse_dynamics_settings(const DynamicsOptions& options);  // throws UsageError

// A positive exact decimal, or UsageError naming the option.
ExactDecimal parse_positive_decimal(const std::string& text, const std::string& option);
// A horizon T: a positive decimal up to kMaxHorizon (past about T = 18000 the
// first variation's growth exceeds the reference mode's 400-digit budget, so
// such runs would only come back unresolved after hours).
constexpr long kMaxHorizon = 100000;
ExactDecimal parse_horizon(const std::string& text, const std::string& option);

// The analysis at one point (certified, printed to 10 digits), and the
// first-beat duration of the LPT for first_beat_max_energy. Uses the
// constants cache: call serially, never from worker threads.
struct AnalysisColumns {
  std::string xi_tilde, f_esc, mechanism;
  double first_beat_end = -1;
};
AnalysisColumns analysis_at(const ExactDecimal& Omega, const ExactDecimal& f, const WellParameters& w);

// One point, by the chosen integrator. Thread-safe (plain data in, its own precision scopes).
EscapeResult escape_point(const EscapeProblem& problem, const DynamicsSettings& settings);

// The JSON fields of `escape`, in order, and one point's values as text.
std::vector<std::string> escape_fields();
std::vector<std::string> escape_values(const EscapeProblem& problem, const EscapeResult& r, const AnalysisColumns& a);

// --certify: the names of the certified columns, in order (a fixed list: a
// header never depends on the data).
std::vector<std::string> certified_fields();

// --certify: the certified verdict's columns (certified_escape.hpp) for one
// point whose reference result is r, as (field, text). digits_text: "auto" or
// digits (validate with parse_digits first). Thread-safe.
std::vector<std::pair<std::string, std::string>> certified_columns(const EscapeProblem& problem, const EscapeResult& r,
                                                                   const std::string& digits_text);

struct EscapeOptions {
  std::string Omega, f, format = "text";
  DynamicsOptions dynamics;
  bool certify = false;               // --certify: add the certified verdict (certified_escape.hpp)
  std::string certify_digits = "auto";  // auto: 25 + decades of the reference run's variational growth
};
void setup_escape(CLI::App& app, EscapeOptions& options);
int run_escape(const EscapeOptions& options);

}  // namespace qwell::cli
