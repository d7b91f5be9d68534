#include "qwell/dynamics/escape_report.hpp"

#include <algorithm>
#include <cmath>

#include "qwell/dynamics/odeint_peers.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

EscapeResult escape_point(const EscapeProblem& problem, const EscapeRunOptions& options) {
  switch (options.integrator) {
    case Integrator::reference: return reference_escape(problem, options.reference);
    case Integrator::taylor_double: return taylor_double_escape(problem);
    case Integrator::dopri5:
    case Integrator::rkf78: return odeint_escape(problem, options.integrator);
  }
  return {};
}

long certified_digits_for_reference(const EscapeResult& reference) {
  return std::min(certified_digits_for_growth(std::min(reference.log10_variational_growth, 1e6)),
                  kMaxCertifiedEscapeDigits);
}

CertifiedEscapeDecimals certified_escape_decimals(const EscapeProblem& problem, const EscapeResult& reference,
                                                 long digits) {
  if (digits <= 0) digits = certified_digits_for_reference(reference);
  PrecisionScope scope(bits_for_digits(digits));
  CertifiedEscapeOptions options;
  options.digits = digits;
  const CertifiedEscapeResult c = certified_escape(problem, options);
  auto bounds = [](const Interval& x) { return DecimalEnclosure{lower_string(x, 20), upper_string(x, 20)}; };
  // max |q| of a no-escape proof: its upper end below the edge (1) as the
  // proof has it, so with as many digits as that takes (20 at least).
  auto below_edge = [&](const Interval& x) {
    long d = 20;
    std::string upper = upper_string(x, d);
    while (upper.rfind("0.", 0) != 0 && d < digits + 20) upper = upper_string(x, ++d);
    return DecimalEnclosure{lower_string(x, d), upper};
  };
  CertifiedEscapeDecimals out;
  out.verdict = c.verdict;
  const bool escaped = c.verdict == CertifiedVerdict::escape, none = c.verdict == CertifiedVerdict::no_escape;
  if (escaped) out.t_escape = bounds(c.t_escape);
  // escape: max |q| over [0, t_escape] is exactly the edge, at the crossing
  if (none) out.max_abs_q = below_edge(c.max_abs_q);
  else if (escaped) out.max_abs_q = bounds(c.max_abs_q);
  if (none || escaped) out.max_energy = bounds(c.max_energy);
  out.enclosed_until = upper_string(c.enclosed_until, 20);
  out.digits = digits;
  out.reason = c.reason;
  return out;
}

EscapeReport prepare_escape_report(const EscapeProblem& problem) {
  EscapeReport report;
  report.problem = problem;
  report.analysis = escape_analysis(problem.Omega, problem.f);
  report.problem.first_beat_end = report.analysis.first_beat_end;
  return report;
}

void run_escape_report(EscapeReport& report, const EscapeRunOptions& options, std::optional<long> certify_digits) {
  report.result = escape_point(report.problem, options);
  if (certify_digits) report.certified = certified_escape_decimals(report.problem, report.result, *certify_digits);
}

bool escape_report_answered(const EscapeReport& report) {
  return report.result.result_class != ResultClass::unresolved && report.analysis.certified() &&
         (!report.certified || report.certified->verdict != CertifiedVerdict::undecided);
}

bool first_beat_truncated(const EscapeReport& report) {
  if (report.analysis.first_beat_end < 0 || report.result.escaped) return false;
  PrecisionScope scope(bits_for_digits(30));
  return to_double(report.problem.T.to_interval()) < report.analysis.first_beat_end;
}

int right_digits(const EscapeResult& r) {
  if (r.result_class != ResultClass::converged) return 11;
  if (!(r.agreement > 0)) return static_cast<int>(kShownDigits);
  return static_cast<int>(std::clamp(std::floor(-std::log10(r.agreement)), 1.0, static_cast<double>(kShownDigits)));
}

}  // namespace qwell
