// `qwell escape`: does the particle starting from rest leave the well before
// T (Eq. (2), criterion Eq. (3))? The reference verdict by default, with the
// analysis of Secs. 4-5 beside it (the library's escape report,
// dynamics/escape_report.hpp, written by tables/escape_report_{text,json}.hpp).
// Also the options every dynamics command shares and their limits.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "qwell/dynamics/escape_report.hpp"

namespace qwell::cli {

// The options every dynamics command takes.
struct DynamicsOptions {
  std::string T = "2000", phase = "cos", phi = "0";
  std::string integrator = "reference", precision = "auto", tolerance = "1e-10", max_digits = "400";
};
void add_dynamics_options(CLI::App& app, DynamicsOptions& options, bool with_integrator = true);

// The integrator and the reference mode's settings (EscapeRunOptions), and the problem's common part.
struct DynamicsSettings : EscapeRunOptions {
  EscapeProblem base;  // Omega and f filled per point
};
DynamicsSettings parse_dynamics_settings(const DynamicsOptions& options);  // throws UsageError

// Limits of the work of one run, checked before it starts (exit 2 naming them).
// The reference mode's higher run at D digits holds Taylor series of order
// ~1.15 D of D-digit numbers (about 4 D^2 bytes: 64 MB at 4000) and costs
// ~D^3 per step; the first run's --precision P is doubled, so 2P <= --max-digits.
// The certified run at D digits holds interval series and a Lohner set (about
// 1 GB at 20000 digits, growing): at most kMaxCertifyDigits.
constexpr long kMaxReferenceDigits = 4000;
constexpr long kMaxCertifyDigits = kMaxCertifiedEscapeDigits;
// The forcing's phase Omega T + phi: the Taylor steps are at most about one
// radian of it (the forcing's coefficients grow like Omega^k / k!), so Omega T
// bounds the step count (about 0.8 Omega T; the reference pair at Omega T =
// 1e5 takes a minute); past kMaxForcingPhase (about 160000 forcing periods) a
// run is refused. Beyond Omega = kMaxFrequency or f = kMaxAmplitude the
// double-precision runs (the reference mode's pilot, taylor-double) overflow
// their Taylor coefficients and answer wrongly (f = 1e45: "no escape"), and
// such an f leaves the well within 1e-15 anyway. |phi| is used modulo 2 pi by
// the forcing but not by the arithmetic: a run at D digits keeps about
// D - log10 |phi| of the phase, so |phi| is at most kMaxPhaseOffset (reduce it
// modulo 2 pi first).
constexpr long kMaxForcingPhase = 1000000;
constexpr long kMaxFrequency = 1000000;
constexpr const char* kMaxAmplitude = "1e30";
constexpr long kMaxPhaseOffset = 1000000;
// --max-digits: a whole number from 1 to kMaxReferenceDigits.
long parse_max_digits(const std::string& text, const std::string& option);
// --certify-digits: "auto" (returns 0) or a whole number from 1 to kMaxCertifyDigits.
long parse_certify_digits(const std::string& text, const std::string& option = "--certify-digits");
// Omega, f, Omega T and |phi| within the limits above, or UsageError naming them.
void check_work_limits(const EscapeProblem& problem);

// A positive exact decimal, or UsageError naming the option.
ExactDecimal parse_positive_decimal(const std::string& text, const std::string& option);
// A horizon T: a positive decimal up to kMaxHorizon (past about T = 18000 the
// first variation's growth exceeds the reference mode's 400-digit budget, so
// such runs would only come back unresolved after hours).
constexpr long kMaxHorizon = 100000;
ExactDecimal parse_horizon(const std::string& text, const std::string& option);

struct EscapeOptions {
  std::string Omega, f, format = "text";
  DynamicsOptions dynamics;
  bool certify = false;               // --certify: add the certified verdict (certified_escape.hpp)
  std::string certify_digits = "auto";  // auto: 25 + decades of the reference run's variational growth
};
void setup_escape(CLI::App& app, EscapeOptions& options);
int run_escape(const EscapeOptions& options);

}  // namespace qwell::cli
