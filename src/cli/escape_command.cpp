#include "escape_command.hpp"

#include <fmt/format.h>
#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <cstdio>
#include <stdexcept>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "qwell/dynamics/certified_escape.hpp"
#include "qwell/dynamics/odeint_peers.hpp"
#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/precision/certify.hpp"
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

namespace {
// A certified 10-digit column, or NOT CERTIFIED with the reason (never a
// midpoint passed off as digits).
std::string ten_digits(const CertifiedValue& v) {
  return v.certified ? v.value : "NOT CERTIFIED (" + v.reason + ")";
}
}  // namespace

AnalysisColumns analysis_at(const ExactDecimal& Omega, const ExactDecimal& f, const WellParameters&) {
  // Each column through the certify loop: an evaluation that the first
  // precision cannot decide (a root of Eq. (28) at 1e-40, f within rounding
  // of f_s) is retried at higher precision, as `qwell eval` does, and past the
  // budget is NOT CERTIFIED in its field, never an exception. The well's
  // constants at each precision come from the constants cache (hence: serially).
  AnalysisColumns a;
  std::optional<MaximalEnergy> m;
  const CertifiedValue xi = certify(
      [&] {
        m = maximal_transient_energy(Omega.to_interval(), f.to_interval(), well_parameters());
        return m->xi;
      },
      10);
  Mechanism threshold = Mechanism::none;
  const CertifiedValue f_esc = certify(
      [&] {
        const EscapeThreshold t = escape_amplitude(Omega.to_interval(), well_parameters());
        threshold = t.mechanism;
        return t.f;
      },
      10);
  a.xi_tilde = ten_digits(xi);
  a.f_esc = ten_digits(f_esc);
  a.certified = xi.certified && f_esc.certified;
  if (!m || !f_esc.enclosed) {
    a.mechanism = "NOT CERTIFIED";
    a.first_beat_note = "not estimated: the end of the LPT (Eq. (28)) is not certified";
    return a;
  }
  // Beyond the envelope the escape is through the mechanism that sets it; below, the LPT's own branch.
  a.mechanism = mechanism_name(m->escaped ? threshold : m->mechanism);
  PrecisionScope scope(bits_for_digits(30));
  const WellParameters w = well_parameters();
  const LptSlowFlow flow{to_double(Omega.to_interval()), to_double(f.to_interval()), to_double(w.beta),
                         to_double(w.alpha), to_double(m->s)};
  const double beat = lpt_first_beat_duration(flow);
  if (std::isfinite(beat) && beat >= 0) a.first_beat_end = beat;
  else a.first_beat_note = "not estimated: the slow-flow quadrature has no finite value in double precision";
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

namespace {
// x to `digits` significant digits (%.Ng), except where that rounding would
// contradict the verdict: a run that did not escape has max |q| < 1, so a
// rounding up to 1 prints the truncation instead, 0.99...9 (`digits` nines;
// the true value lies within 10^-digits of 1, so these digits are right).
std::string max_abs_q_digits(const EscapeResult& r, int digits) {
  const std::string rounded = fmt::format("{:.{}g}", r.max_abs_q, digits);
  if (r.escaped || std::strtod(rounded.c_str(), nullptr) < 1) return rounded;
  return "0." + std::string(static_cast<std::size_t>(digits), '9');
}

// The digits of a run's numbers that are right: for a converged reference
// run, those its two runs agree on (at most the double's 15 kept in
// EscapeResult); for an estimate or an unresolved run, the tables' 11.
int right_digits(const EscapeResult& r) {
  if (r.result_class != ResultClass::converged) return 11;
  if (!(r.agreement > 0)) return static_cast<int>(kShownDigits);
  return static_cast<int>(std::clamp(std::floor(-std::log10(r.agreement)), 1.0, static_cast<double>(kShownDigits)));
}
}  // namespace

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
          max_abs_q_digits(r, 11),  // number_text's %.11g, where that does not contradict the verdict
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
  auto* certify = app.add_flag("--certify", o.certify, "also prove the verdict by validated interval integration");
  app.add_option("--certify-digits", o.certify_digits, "digits of the certified run (default auto; needs --certify)")
      ->needs(certify);
}

std::vector<std::string> certified_fields() {
  return {"certified",           "certified_verdict",    "t_escape_enclosure", "no_escape_until",
          "max_abs_q_enclosure", "max_energy_enclosure", "enclosed_until",     "certified_digits_used",
          "undecided_reason"};
}

std::vector<std::pair<std::string, std::string>> certified_columns(const EscapeProblem& problem, const EscapeResult& r,
                                                                   const std::string& digits_text) {
  // auto: the library's rule from the reference run's decades of growth, within the limit (beyond it the run
  // is undecided).
  const long given = parse_certify_digits(digits_text);
  const long digits = given > 0 ? given
                                : std::min(certified_digits_for_growth(std::min(r.log10_variational_growth, 1e6)),
                                           kMaxCertifyDigits);
  PrecisionScope scope(bits_for_digits(digits));
  CertifiedEscapeOptions options;
  options.digits = digits;
  const CertifiedEscapeResult c = certified_escape(problem, options);
  auto bounds = [](const Interval& x) { return "[" + lower_string(x, 20) + ", " + upper_string(x, 20) + "]"; };
  // max |q| of a no-escape proof: its upper end below the edge (1) as the proof
  // has it, so with as many digits as that takes (20 at least).
  auto below_edge = [&](const Interval& x) {
    long d = 20;
    std::string upper = upper_string(x, d);
    while (upper.rfind("0.", 0) != 0 && d < digits + 20) upper = upper_string(x, ++d);
    return "[" + lower_string(x, d) + ", " + upper + "]";
  };
  const bool escaped = c.verdict == CertifiedVerdict::escape, none = c.verdict == CertifiedVerdict::no_escape;
  // In the order of certified_fields(), paired with those names.
  const std::vector<std::string> values{c.verdict == CertifiedVerdict::undecided ? "false" : "true",
                                        certified_verdict_name(c.verdict),
                                        escaped ? bounds(c.t_escape) : "",
                                        none ? problem.T.text() : "",
                                        // escape: max |q| over [0, t_escape] is exactly the edge, at the crossing
                                        none ? below_edge(c.max_abs_q) : escaped ? bounds(c.max_abs_q) : "",
                                        none || escaped ? bounds(c.max_energy) : "",
                                        upper_string(c.enclosed_until, 20),
                                        std::to_string(digits),
                                        c.reason};
  const std::vector<std::string> names = certified_fields();
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], values[i]);
  return out;
}

namespace {
// "[a, b]" (certified_columns' form, as the CSV tables print it) as the JSON
// array of its two decimal strings.
nlohmann::ordered_json enclosure_json(const std::string& text) {
  const auto comma = text.find(", ");
  if (text.size() < 6 || text.front() != '[' || text.back() != ']' || comma == std::string::npos)
    throw std::logic_error("escape: not an enclosure '[a, b]': " + text);
  return nlohmann::ordered_json::array({text.substr(1, comma - 1), text.substr(comma + 2, text.size() - comma - 3)});
}
}  // namespace

int run_escape(const EscapeOptions& o) {
  DynamicsSettings settings = parse_dynamics_settings(o.dynamics);
  const Format format = parse_format(o.format, {Format::text, Format::json});
  EscapeProblem problem = settings.base;
  problem.Omega = parse_positive_decimal(o.Omega, "--Omega");
  problem.f = parse_positive_decimal(o.f, "--f");
  check_work_limits(problem);
  if (o.certify) parse_certify_digits(o.certify_digits);
  AnalysisColumns analysis;
  {
    PrecisionScope scope(bits_for_digits(30));
    analysis = analysis_at(problem.Omega, problem.f, well_parameters());
  }
  problem.first_beat_end = analysis.first_beat_end;
  const EscapeResult r = escape_point(problem, settings);
  auto fields = escape_fields();
  auto values = escape_values(problem, r, analysis);
  bool proved = true, escape_proved = false;
  // An escape proof's maxima are over [0, t_escape], where |q| reaches the edge.
  static constexpr const char* kEscapeMaxNote =
      "exactly 1: over [0, t_escape] max |q| is the edge, reached at the crossing; max_energy_enclosure is over [0, t_escape]";
  if (o.certify) {
    for (const auto& [k, v] : certified_columns(problem, r, o.certify_digits)) {
      fields.push_back(k);
      values.push_back(v);
      if (k == "certified") proved = v == "true";
      if (k == "certified_verdict") escape_proved = v == "escape";
    }
  }
  // The first beat's end, an estimate; or why there is none.
  const std::string first_beat_end =
      analysis.first_beat_end >= 0 ? number_text(analysis.first_beat_end) : analysis.first_beat_note;
  // first_beat_max_energy is the maximum over [0, min(T, t_escape, first_beat_end)]: say so when the run
  // stopped at T before the first beat ended (an escape before it ends the beat too).
  std::string truncated;
  if (analysis.first_beat_end >= 0 && !r.escaped) {
    PrecisionScope scope(bits_for_digits(30));
    if (to_double(problem.T.to_interval()) < analysis.first_beat_end)
      truncated = "over [0, T] only: T = " + problem.T.text() + " ends before first_beat_end";
  }
  const int digits = right_digits(r);
  if (format == Format::json) {
    nlohmann::ordered_json j;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& v = values[i];
      const std::string& k = fields[i];
      if (k == "escaped") j[k] = r.escaped;
      else if (k == "certified") j[k] = v == "true";
      else if (v.empty()) j[k] = nullptr;
      else if (k == "t_escape_digits" || k == "digits_used" || k == "certified_digits_used") j[k] = std::stol(v);
      // Decimal strings with the digits that are right, never a double parsed back from text.
      else if (k == "max_abs_q") j[k] = max_abs_q_digits(r, digits);
      else if (k == "max_energy") j[k] = fmt::format("{:.{}g}", r.max_energy, digits);
      else if (k == "first_beat_max_energy") j[k] = fmt::format("{:.{}g}", r.first_beat_max_energy, digits);
      else if (k == "t_escape_enclosure" || k == "max_abs_q_enclosure" || k == "max_energy_enclosure")
        j[k] = enclosure_json(v);
      else j[k] = v;
      if (k == "first_beat_max_energy" && !truncated.empty()) j["first_beat_max_energy_note"] = truncated;
      if (k == "max_abs_q_enclosure" && escape_proved) j["max_abs_q_enclosure_note"] = kEscapeMaxNote;
    }
    j["first_beat_end"] = first_beat_end;
    j["agreement"] = r.result_class == ResultClass::estimate ? nlohmann::ordered_json() : nlohmann::ordered_json(number_text(r.agreement));
    std::cout << j.dump(2) << "\n";
  } else {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::cout << fmt::format("{:<22} {}\n", fields[i], values[i].empty() ? "-" : values[i]);
      if (fields[i] == "first_beat_max_energy" && !truncated.empty())
        std::cout << fmt::format("{:<22} {}\n", "first_beat_max_energy_note", truncated);
      if (fields[i] == "max_abs_q_enclosure" && escape_proved)
        std::cout << fmt::format("{:<22} {}\n", "max_abs_q_enclosure_note", kEscapeMaxNote);
    }
    std::cout << fmt::format("{:<22} {}\n", "first_beat_end", first_beat_end);
    if (r.result_class != ResultClass::estimate)
      std::cout << fmt::format("{:<22} {}\n", "agreement", number_text(r.agreement));
  }
  const bool failed = r.result_class == ResultClass::unresolved || !proved || !analysis.certified;
  return failed ? kExitCheckFailed : kExitOk;
}

}  // namespace qwell::cli
