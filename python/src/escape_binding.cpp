#include "escape_binding.hpp"

#include <stdexcept>

#include "qwell/dynamics/escape_report.hpp"
#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::python {

namespace {

constexpr long kMaxHorizon = 100000;  // as `qwell escape --T`

ExactDecimal positive(const std::string& text, const std::string& name) {
  auto d = ExactDecimal::parse(text);
  if (!d || d->negative() || d->is_zero())
    throw std::invalid_argument(name + ": expected a positive decimal such as 1.184, got '" + text + "'");
  return *d;
}

Certified analysis_value(const std::string& name, const EscapeProblem& p) {
  Call call{name, {p.Omega, p.f}, name + "(" + p.Omega.text() + ", " + p.f.text() + ")"};
  if (name == "f_esc") call = Call{name, {p.Omega}, name + "(" + p.Omega.text() + ")"};
  const CallResult r = evaluate_call(call, 10);
  Certified c = certified_from(r.value, 10);
  c.mechanism = r.mechanism;
  c.escaped = r.escaped;
  return c;
}

}  // namespace

EscapeRequest escape_request(const std::string& Omega, const std::string& f, const std::string& T,
                             const std::string& phase, const std::string& phi, const std::string& integrator,
                             bool certify, long certify_digits) {
  EscapeRequest r;
  r.problem.Omega = positive(Omega, "Omega");
  r.problem.f = positive(f, "f");
  r.problem.T = positive(T, "T");
  if (r.problem.T.compare(kMaxHorizon) > 0)
    throw std::invalid_argument("T: expected a horizon of at most " + std::to_string(kMaxHorizon) + ", got '" + T + "'");
  auto offset = ExactDecimal::parse(phi);
  if (!offset) throw std::invalid_argument("phi: expected a decimal such as 0.5, got '" + phi + "'");
  r.problem.phi = *offset;
  if (phase == "cos") r.problem.phase = ForcingPhase::cosine;
  else if (phase == "sin") r.problem.phase = ForcingPhase::sine;
  else throw std::invalid_argument("phase: expected cos or sin, got '" + phase + "'");
  bool known = false;
  for (Integrator i : {Integrator::reference, Integrator::taylor_double, Integrator::dopri5, Integrator::rkf78})
    if (integrator_name(i) == integrator) {
      r.integrator = i;
      known = true;
    }
  if (!known)
    throw std::invalid_argument("integrator: expected reference, taylor-double, dopri5 or rkf78, got '" + integrator + "'");
  if (certify_digits < 0 || certify_digits > 1000000)
    throw std::invalid_argument("certify_digits: expected a whole number from 1 to 1000000, got " +
                                std::to_string(certify_digits));
  r.certify = certify;
  r.certify_digits = certify_digits;
  return r;
}

EscapeOutcome run_escape(const EscapeRequest& request) {
  EscapeOutcome out;
  out.problem = request.problem;
  out.xi_tilde = analysis_value("xi_tilde", out.problem);
  out.f_esc = analysis_value("f_esc", out.problem);
  out.mechanism = out.xi_tilde.escaped ? out.f_esc.mechanism : out.xi_tilde.mechanism;
  {
    // The first beat of the LPT (slow_flow.hpp), for first_beat_max_energy.
    const WellParameters w = well_parameters(Precision::for_digits(30));
    const Interval W = out.problem.Omega.to_interval(w.precision), F = out.problem.f.to_interval(w.precision);
    const LptEnd end = limiting_phase_trajectory_end(W, F, w);
    const LptSlowFlow flow{to_double(W), to_double(F), to_double(w.beta), to_double(w.alpha), to_double(end.s)};
    out.first_beat_end = lpt_first_beat_duration(flow);
  }
  out.problem.first_beat_end = out.first_beat_end;
  out.result = escape_point(out.problem, EscapeRunOptions{request.integrator, request.reference});
  if (request.certify) {
    // auto: the library's rule from the decades of growth (not capped at the command's 2000 digits).
    const long digits =
        request.certify_digits > 0 ? request.certify_digits : certified_digits_for_growth(out.result.log10_variational_growth);
    PrecisionScope scope(bits_for_digits(digits));
    CertifiedEscapeOptions options;
    options.digits = digits;
    out.proof = certified_escape(out.problem, options);
    out.certified_digits = digits;
    if (out.proof->verdict == CertifiedVerdict::escape) out.t_escape_enclosure = certified_enclosure(out.proof->t_escape);
    if (out.proof->verdict == CertifiedVerdict::no_escape) {
      out.max_abs_q_enclosure = certified_enclosure(out.proof->max_abs_q);
      out.max_energy_enclosure = certified_enclosure(out.proof->max_energy);
    }
    out.enclosed_until = certified_enclosure(out.proof->enclosed_until);
  }
  return out;
}

}  // namespace qwell::python
