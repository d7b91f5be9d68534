#include "escape_command.hpp"

#include <gmp.h>

#include <iostream>
#include <optional>

#include "common.hpp"
#include "qwell/tables/escape_report_json.hpp"
#include "qwell/tables/escape_report_text.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::cli {

void add_dynamics_options(CLI::App& app, DynamicsOptions& o, bool with_integrator) {
  app.add_option("--T", o.T, "end time, a positive decimal (default 2000)");
  app.add_option("--phase", o.phase, "forcing f cos(Omega t + phi) as Eq. (2) (cos, default) or f sin(...) as Eq. (4) (sin)");
  app.add_option("--phi", o.phi, "phase offset phi of the forcing (default 0)");
  if (with_integrator)
    app.add_option("--integrator", o.integrator, "reference (default), taylor-double, dopri5 or rkf78");
  app.add_option("--precision", o.precision,
                 "reference mode: auto (default: digits from the first variation) or the first run's digits");
  app.add_option("--tolerance", o.tolerance, "reference mode: relative agreement required (default 1e-10)");
  app.add_option("--max-digits", o.max_digits, "reference mode: digit budget of the higher run (default 400)");
}

ExactDecimal parse_positive_decimal(const std::string& text, const std::string& option) {
  auto d = ExactDecimal::parse(text);
  if (!d || d->negative() || d->is_zero())
    throw UsageError(option + ": expected a positive decimal such as 1.184, got '" + text + "'");
  return *d;
}

ExactDecimal parse_horizon(const std::string& text, const std::string& option) {
  const ExactDecimal T = parse_positive_decimal(text, option);
  if (T.compare_exact(*ExactDecimal::parse(std::to_string(kMaxHorizon))) > 0)
    throw UsageError(option + ": expected a horizon of at most " + std::to_string(kMaxHorizon) + ", got '" + text + "'");
  return T;
}

DynamicsSettings parse_dynamics_settings(const DynamicsOptions& o) {
  DynamicsSettings s;
  s.base.T = parse_horizon(o.T, "--T");
  auto phi = ExactDecimal::parse(o.phi);
  if (!phi) throw UsageError("--phi: expected a decimal such as 0.5, got '" + o.phi + "'");
  s.base.phi = *phi;
  if (o.phase == "cos") s.base.phase = ForcingPhase::cosine;
  else if (o.phase == "sin") s.base.phase = ForcingPhase::sine;
  else throw UsageError("--phase: expected cos or sin, got '" + o.phase + "'");
  bool known = false;
  for (Integrator i : {Integrator::reference, Integrator::taylor_double, Integrator::dopri5, Integrator::rkf78})
    if (integrator_name(i) == o.integrator) {
      s.integrator = i;
      known = true;
    }
  if (!known) throw UsageError("--integrator: expected reference, taylor-double, dopri5 or rkf78, got '" + o.integrator + "'");
  s.reference.max_digits = parse_max_digits(o.max_digits, "--max-digits");
  if (o.precision != "auto") {
    s.reference.start_digits = parse_digits(o.precision, "--precision");
    // The first run's digits are doubled for the second: above half the budget it could only end unresolved.
    if (2 * s.reference.start_digits > s.reference.max_digits)
      throw UsageError("--precision: expected at most half of --max-digits (" + std::to_string(s.reference.max_digits) +
                       "), the second run's digits being twice the first's; got " + o.precision);
  }
  const auto tol = ExactDecimal::parse(o.tolerance);
  if (!tol || tol->negative() || tol->is_zero() || tol->compare(1) >= 0)
    throw UsageError("--tolerance: expected a decimal in (0, 1) such as 1e-10, got '" + o.tolerance + "'");
  {
    PrecisionScope scope(bits_for_digits(20));
    s.reference.tolerance = to_double(tol->to_interval());
  }
  return s;
}

long parse_max_digits(const std::string& text, const std::string& option) {
  const long d = parse_digits(text, option);
  if (d > kMaxReferenceDigits)
    throw UsageError(option + ": expected at most " + std::to_string(kMaxReferenceDigits) +
                     " digits (the limit of the reference mode's memory and time), got " + text);
  return d;
}

long parse_certify_digits(const std::string& text, const std::string& option) {
  if (text == "auto") return 0;
  const long d = parse_digits(text, option);
  if (d > kMaxCertifyDigits)
    throw UsageError(option + ": expected auto or at most " + std::to_string(kMaxCertifyDigits) +
                     " digits (the limit of the certified run's memory and time), got " + text);
  return d;
}

namespace {
// Sign of |a| * |b| - limit, exactly (reduced fractions, GMP).
int compare_product(const ExactDecimal& a, const ExactDecimal& b, long limit) {
  mpq_t x, y, l;
  mpq_inits(x, y, l, nullptr);
  mpq_set_str(x, a.rational_string().c_str(), 10);
  mpq_set_str(y, b.rational_string().c_str(), 10);
  mpq_canonicalize(x);
  mpq_canonicalize(y);
  mpq_abs(x, x);
  mpq_abs(y, y);
  mpq_mul(x, x, y);
  mpq_set_si(l, limit, 1);
  const int sign = mpq_cmp(x, l);
  mpq_clears(x, y, l, nullptr);
  return sign;
}
}  // namespace

void check_work_limits(const EscapeProblem& p) {
  // Exact: the products as rationals against the limits (no rounding decides them).
  if (compare_product(p.phi, *ExactDecimal::parse("1"), kMaxPhaseOffset) > 0)
    throw UsageError("--phi: expected |phi| <= " + std::to_string(kMaxPhaseOffset) +
                     " (the forcing depends on phi modulo 2 pi; larger offsets cost their digits in every run), got " +
                     p.phi.text());
  if (compare_product(p.Omega, *ExactDecimal::parse("1"), kMaxFrequency) > 0)
    throw UsageError("--Omega: expected at most " + std::to_string(kMaxFrequency) +
                     " (beyond it the double-precision runs overflow their Taylor coefficients), got " + p.Omega.text());
  if (p.f.compare_exact(*ExactDecimal::parse(kMaxAmplitude)) > 0)
    throw UsageError(std::string("--f: expected at most ") + kMaxAmplitude +
                     " (beyond it the double-precision runs overflow their Taylor coefficients), got " + p.f.text());
  if (compare_product(p.Omega, p.T, kMaxForcingPhase) > 0)
    throw UsageError("--Omega, --T: expected Omega * T <= " + std::to_string(kMaxForcingPhase) +
                     " (the forcing's phase bounds the integration's steps), got Omega = " + p.Omega.text() +
                     ", T = " + p.T.text());
}

void setup_escape(CLI::App& app, EscapeOptions& o) {
  app.add_option("--Omega", o.Omega, "forcing frequency, a positive decimal")->required();
  app.add_option("--f", o.f, "forcing amplitude, a positive decimal")->required();
  add_dynamics_options(app, o.dynamics);
  app.add_option("--format", o.format, "text or json (default text)");
  auto* certify = app.add_flag("--certify", o.certify, "also prove the verdict by validated interval integration");
  app.add_option("--certify-digits", o.certify_digits, "digits of the certified run (default auto; needs --certify)")
      ->needs(certify);
}

int run_escape(const EscapeOptions& o) {
  DynamicsSettings settings = parse_dynamics_settings(o.dynamics);
  const Format format = parse_format(o.format, {Format::text, Format::json});
  EscapeProblem problem = settings.base;
  problem.Omega = parse_positive_decimal(o.Omega, "--Omega");
  problem.f = parse_positive_decimal(o.f, "--f");
  check_work_limits(problem);
  std::optional<long> certify_digits;
  if (o.certify) certify_digits = parse_certify_digits(o.certify_digits);  // 0: auto
  EscapeReport report = prepare_escape_report(problem);
  run_escape_report(report, settings, certify_digits);
  std::cout << (format == Format::json ? escape_report_json(report) : escape_report_text(report));
  return escape_report_answered(report) ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
