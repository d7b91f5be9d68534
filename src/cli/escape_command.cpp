#include "escape_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "qwell/dynamics/certified_escape.hpp"
#include "qwell/dynamics/odeint_peers.hpp"
#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/precision/decimal_output.hpp"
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
  if (o.precision != "auto") s.reference.start_digits = parse_digits(o.precision, "--precision");
  const auto tol = ExactDecimal::parse(o.tolerance);
  if (!tol || tol->negative() || tol->is_zero() || tol->compare(1) >= 0)
    throw UsageError("--tolerance: expected a decimal in (0, 1) such as 1e-10, got '" + o.tolerance + "'");
  {
    PrecisionScope scope(bits_for_digits(20));
    s.reference.tolerance = to_double(tol->to_interval());
  }
  s.reference.max_digits = parse_digits(o.max_digits, "--max-digits");
  return s;
}

namespace {
std::string ten_digits(const Interval& x) {
  if (auto r = round_to_digits(x, 10)) return *r;
  return format_real(midpoint(x), 10);
}
}  // namespace

AnalysisColumns analysis_at(const ExactDecimal& Omega, const ExactDecimal& f, const WellParameters& w) {
  const Interval W = Omega.to_interval(), F = f.to_interval();
  const MaximalEnergy m = maximal_transient_energy(W, F, w);
  const EscapeThreshold t = escape_amplitude(W, w);
  const LptEnd end = limiting_phase_trajectory_end(W, F, w);
  AnalysisColumns a;
  a.xi_tilde = ten_digits(m.xi);
  a.f_esc = ten_digits(t.f);
  // Beyond the envelope the escape is through the mechanism that sets it; below, the LPT's own branch.
  a.mechanism = mechanism_name(m.escaped ? t.mechanism : m.mechanism);
  const LptSlowFlow flow{to_double(W), to_double(F), to_double(w.beta), to_double(w.alpha), to_double(end.s)};
  a.first_beat_end = lpt_first_beat_duration(flow);
  return a;
}

EscapeResult escape_point(const EscapeProblem& problem, const DynamicsSettings& settings) {
  switch (settings.integrator) {
    case Integrator::reference: return reference_escape(problem, settings.reference);
    case Integrator::taylor_double: return taylor_double_escape(problem);
    case Integrator::dopri5:
    case Integrator::rkf78: return odeint_escape(problem, settings.integrator);
  }
  return {};
}

std::vector<std::string> escape_fields() {
  return {"Omega",    "f",       "T",           "phase",      "escaped",      "t_escape",          "t_escape_digits",
          "max_abs_q", "max_energy", "first_beat_max_energy", "class", "digits_used", "variational_growth",
          "xi_tilde", "f_esc",   "mechanism",   "integrator"};
}

std::vector<std::string> escape_values(const EscapeProblem& p, const EscapeResult& r, const AnalysisColumns& a) {
  const std::string growth =
      r.log10_variational_growth > 0 ? fmt::format("1e{:.1f}", r.log10_variational_growth) : "";
  return {p.Omega.text(),
          p.f.text(),
          p.T.text(),
          p.phase == ForcingPhase::cosine ? "cos" : "sin",
          r.escaped ? "true" : "false",
          r.escaped ? r.t_escape_text : "",
          r.escaped && r.t_escape_digits > 0 ? std::to_string(r.t_escape_digits) : "",
          number_text(r.max_abs_q),
          number_text(r.max_energy),
          r.first_beat_max_energy >= 0 ? number_text(r.first_beat_max_energy) : "",
          result_class_name(r.result_class),
          std::to_string(r.digits_used),
          growth,
          a.xi_tilde,
          a.f_esc,
          a.mechanism,
          integrator_name(r.integrator)};
}

void setup_escape(CLI::App& app, EscapeOptions& o) {
  app.add_option("--Omega", o.Omega, "forcing frequency, a positive decimal")->required();
  app.add_option("--f", o.f, "forcing amplitude, a positive decimal")->required();
  add_dynamics_options(app, o.dynamics);
  app.add_option("--format", o.format, "text or json (default text)");
  app.add_flag("--certify", o.certify, "also prove the verdict by validated interval integration");
  app.add_option("--certify-digits", o.certify_digits, "digits of the certified run (default auto)");
}

std::vector<std::string> certified_fields() {
  return {"certified",           "certified_verdict",    "t_escape_enclosure", "no_escape_until",
          "max_abs_q_enclosure", "max_energy_enclosure", "enclosed_until",     "certified_digits_used",
          "undecided_reason"};
}

std::vector<std::pair<std::string, std::string>> certified_columns(const EscapeProblem& problem, const EscapeResult& r,
                                                                   const std::string& digits_text) {
  const long digits = digits_text == "auto" ? certified_digits_for_growth(r.log10_variational_growth)
                                            : parse_digits(digits_text, "--certify-digits");
  PrecisionScope scope(bits_for_digits(digits));
  CertifiedEscapeOptions options;
  options.digits = digits;
  const CertifiedEscapeResult c = certified_escape(problem, options);
  auto bounds = [](const Interval& x) { return "[" + lower_string(x, 20) + ", " + upper_string(x, 20) + "]"; };
  const bool escaped = c.verdict == CertifiedVerdict::escape, none = c.verdict == CertifiedVerdict::no_escape;
  // In the order of certified_fields(), paired with those names.
  const std::vector<std::string> values{c.verdict == CertifiedVerdict::undecided ? "false" : "true",
                                        certified_verdict_name(c.verdict),
                                        escaped ? bounds(c.t_escape) : "",
                                        none ? problem.T.text() : "",
                                        none ? bounds(c.max_abs_q) : "",
                                        none ? bounds(c.max_energy) : "",
                                        upper_string(c.enclosed_until, 20),
                                        std::to_string(digits),
                                        c.reason};
  const std::vector<std::string> names = certified_fields();
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], values[i]);
  return out;
}

int run_escape(const EscapeOptions& o) {
  DynamicsSettings settings = parse_dynamics_settings(o.dynamics);
  const Format format = parse_format(o.format, {Format::text, Format::json});
  EscapeProblem problem = settings.base;
  problem.Omega = parse_positive_decimal(o.Omega, "--Omega");
  problem.f = parse_positive_decimal(o.f, "--f");
  AnalysisColumns analysis;
  {
    PrecisionScope scope(bits_for_digits(30));
    analysis = analysis_at(problem.Omega, problem.f, well_parameters());
  }
  problem.first_beat_end = analysis.first_beat_end;
  const EscapeResult r = escape_point(problem, settings);
  auto fields = escape_fields();
  auto values = escape_values(problem, r, analysis);
  bool proved = true;
  if (o.certify && o.certify_digits != "auto") parse_digits(o.certify_digits, "--certify-digits");
  if (o.certify) {
    for (const auto& [k, v] : certified_columns(problem, r, o.certify_digits)) {
      fields.push_back(k);
      values.push_back(v);
      if (k == "certified") proved = v == "true";
    }
  }
  if (format == Format::json) {
    nlohmann::ordered_json j;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& v = values[i];
      const std::string& k = fields[i];
      if (k == "escaped") j[k] = r.escaped;
      else if (k == "certified") j[k] = v == "true";
      else if (v.empty()) j[k] = nullptr;
      else if (k == "t_escape_digits" || k == "digits_used" || k == "certified_digits_used") j[k] = std::stol(v);
      else if (k == "max_abs_q" || k == "max_energy" || k == "first_beat_max_energy") j[k] = std::strtod(v.c_str(), nullptr);
      else j[k] = v;
    }
    j["first_beat_end"] = number_text(analysis.first_beat_end);
    j["agreement"] = r.result_class == ResultClass::estimate ? nlohmann::ordered_json() : nlohmann::ordered_json(number_text(r.agreement));
    std::cout << j.dump(2) << "\n";
  } else {
    for (std::size_t i = 0; i < fields.size(); ++i) std::cout << fmt::format("{:<22} {}\n", fields[i], values[i].empty() ? "-" : values[i]);
    std::cout << fmt::format("{:<22} {}\n", "first_beat_end", number_text(analysis.first_beat_end));
    if (r.result_class != ResultClass::estimate)
      std::cout << fmt::format("{:<22} {}\n", "agreement", number_text(r.agreement));
  }
  return r.result_class == ResultClass::unresolved || !proved ? kExitCheckFailed : kExitOk;
}

}  // namespace qwell::cli
