#include "qwell/dynamics/reference_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

std::string integrator_name(Integrator i) {
  switch (i) {
    case Integrator::reference: return "reference";
    case Integrator::taylor_double: return "taylor-double";
    case Integrator::dopri5: return "dopri5";
    case Integrator::rkf78: return "rkf78";
  }
  return "?";
}

std::string result_class_name(ResultClass c) {
  switch (c) {
    case ResultClass::converged: return "converged";
    case ResultClass::unresolved: return "unresolved";
    case ResultClass::estimate: return "estimate";
  }
  return "?";
}

namespace {

// An estimate, to 12 significant digits (glibc prints doubles correctly rounded).
std::string fmt_double(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", x);
  return buffer;
}

Real exact(const ExactDecimal& d) { return midpoint(d.to_interval()); }

// The problem's forcing at the current working precision.
Forcing<Real> forcing_at_precision(const EscapeProblem& problem) {
  return {exact(problem.Omega), exact(problem.f), exact(problem.phi), problem.phase};
}

// One run at `digits`, its numbers kept at its own precision.
struct PrecisionRun {
  long digits = 0;
  Trajectory<Real> trajectory;
};

// variational: the lower run of a pair (with its first variation); fixed_point:
// the higher run, by the scaled fixed-point series (IntegrationOptions).
PrecisionRun run_at(const EscapeProblem& problem, long digits, bool variational, bool fixed_point = false) {
  PrecisionScope scope(bits_for_digits(digits));
  const Forcing<Real> forcing = forcing_at_precision(problem);
  IntegrationOptions options;
  options.digits = digits;
  options.variational = variational;
  options.scaled_fixed_point = fixed_point;
  options.energy_checkpoint = problem.first_beat_end;
  PrecisionRun r;
  r.digits = digits;
  r.trajectory = integrate_taylor(forcing, Real(0), Real(0), exact(problem.T), options);
  return r;
}

// |a - b| / max(|b|, tiny), at the higher of the two precisions.
double relative_difference(const Real& a, const Real& b) {
  const Real scale = std::max(Real(abs(b)), Real("1e-300"));
  return Real(abs(a - b) / scale).convert_to<double>();
}

struct Comparison {
  bool same_verdict = false;
  double largest = 0;       // the largest relative difference
  double time_difference = 0;
};

Comparison compare(const PrecisionRun& lower, const PrecisionRun& higher) {
  PrecisionScope scope(bits_for_digits(higher.digits));
  const auto& a = lower.trajectory;
  const auto& b = higher.trajectory;
  Comparison c;
  c.same_verdict = a.escaped == b.escaped;
  c.time_difference = relative_difference(a.t_end, b.t_end);
  c.largest = std::max({c.time_difference, relative_difference(a.max_abs_q, b.max_abs_q),
                        relative_difference(a.max_energy, b.max_energy),
                        relative_difference(a.max_energy_to_checkpoint, b.max_energy_to_checkpoint)});
  return c;
}

long agreeing_digits(double relative, long cap) {
  if (relative <= 0) return cap;
  return std::clamp(static_cast<long>(std::floor(-std::log10(relative))), 0L, cap);
}

EscapeResult from_run(const PrecisionRun& run, Integrator integrator) {
  EscapeResult r;
  r.integrator = integrator;
  const auto& t = run.trajectory;
  r.escaped = t.escaped;
  r.t_escape = t.t_end.convert_to<double>();
  r.max_abs_q = t.max_abs_q.convert_to<double>();
  r.max_energy = t.max_energy.convert_to<double>();
  r.steps = t.steps;
  r.digits_used = run.digits;
  return r;
}

}  // namespace

EscapeResult reference_escape(const EscapeProblem& problem, const ReferenceOptions& options) {
  const long tolerance_digits = static_cast<long>(std::ceil(-std::log10(options.tolerance)));
  auto digits_for = [&](double log10_growth) {
    return std::max(options.min_digits,
                    tolerance_digits + static_cast<long>(std::ceil(std::max(0.0, log10_growth))) + options.guard_digits);
  };
  long P = options.start_digits > 0 ? options.start_digits
                                    : digits_for(taylor_double_escape(problem).log10_variational_growth);
  PrecisionRun lower = run_at(problem, P, true);
  double log10_growth = lower.trajectory.log10_variational_growth;
  // The accurate trajectory's own sensitivity may ask for more than the pilot's.
  if (options.start_digits == 0 && digits_for(log10_growth) > P && 2 * digits_for(log10_growth) <= options.max_digits) {
    P = digits_for(log10_growth);
    lower = run_at(problem, P, true);
    log10_growth = lower.trajectory.log10_variational_growth;
  }
  for (;;) {
    const long higher_digits = 2 * lower.digits;
    if (higher_digits > options.max_digits) {
      EscapeResult r = from_run(lower, Integrator::reference);
      r.result_class = ResultClass::unresolved;
      r.log10_variational_growth = log10_growth;
      r.agreement = 1;
      r.t_escape_digits = 0;
      r.t_escape_text = format_real(lower.trajectory.t_end, 6);
      if (problem.first_beat_end >= 0)
        r.first_beat_max_energy = lower.trajectory.max_energy_to_checkpoint.convert_to<double>();
      return r;
    }
    // The higher run's last bits lie below every digit the pair prints (its
    // error is ~10^-P of the lower run's), so it takes the faster arithmetic;
    // a lower run keeps MPFR's, whose rounding the committed agreements and
    // agreeing digits record.
    PrecisionRun higher = run_at(problem, higher_digits, false, true);
    const Comparison c = compare(lower, higher);
    if (c.same_verdict && c.largest <= options.tolerance) {
      EscapeResult r = from_run(higher, Integrator::reference);
      r.result_class = ResultClass::converged;
      r.log10_variational_growth = log10_growth;
      r.agreement = c.largest;
      r.t_escape_digits = agreeing_digits(c.time_difference, lower.digits);
      {
        PrecisionScope scope(bits_for_digits(higher.digits));
        r.t_escape_text = format_real(higher.trajectory.t_end, std::min(r.t_escape_digits, kShownDigits));
      }
      if (problem.first_beat_end >= 0)
        r.first_beat_max_energy = higher.trajectory.max_energy_to_checkpoint.convert_to<double>();
      return r;
    }
    // Not converged: the higher run becomes the lower of the next pair, by
    // MPFR as before (a rerun, only on this rare path).
    lower = run_at(problem, higher_digits, false);
  }
}

EscapeResult taylor_double_escape(const EscapeProblem& problem) {
  double Omega = 0, f = 0, phi = 0, T = 0;
  {
    PrecisionScope scope(bits_for_digits(20));
    Omega = to_double(problem.Omega.to_interval());
    f = to_double(problem.f.to_interval());
    phi = to_double(problem.phi.to_interval());
    T = to_double(problem.T.to_interval());
  }
  IntegrationOptions options;
  options.variational = true;
  options.energy_checkpoint = problem.first_beat_end;
  const auto t = integrate_taylor(Forcing<double>{Omega, f, phi, problem.phase}, 0.0, 0.0, T, options);
  EscapeResult r;
  r.integrator = Integrator::taylor_double;
  r.result_class = ResultClass::estimate;
  r.escaped = t.escaped;
  r.t_escape = t.t_end;
  r.t_escape_text = fmt_double(t.t_end);
  r.max_abs_q = t.max_abs_q;
  r.max_energy = t.max_energy;
  if (problem.first_beat_end >= 0) r.first_beat_max_energy = t.max_energy_to_checkpoint;
  r.log10_variational_growth = t.log10_variational_growth;
  r.digits_used = 16;
  r.steps = t.steps;
  return r;
}

History simulate_history(const EscapeProblem& problem, double interval, long digits) {
  PrecisionScope scope(bits_for_digits(digits));
  const Forcing<Real> forcing = forcing_at_precision(problem);
  IntegrationOptions options;
  options.digits = digits;
  options.sample_interval = interval;
  const auto t = integrate_taylor(forcing, Real(0), Real(0), exact(problem.T), options);
  History h;
  for (const auto& s : t.samples) {
    h.t.push_back(s.t);
    h.q.push_back(s.q);
    h.p.push_back(s.p);
  }
  h.escaped = t.escaped;
  h.t_end = t.t_end.convert_to<double>();
  return h;
}

}  // namespace qwell
