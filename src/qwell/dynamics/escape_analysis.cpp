#include "qwell/dynamics/escape_analysis.hpp"

#include <cmath>

#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {
CertifiedDigits digits_of(const CertifiedValue& v) { return {v.certified ? v.value : std::string(), v.certified, v.reason}; }
}  // namespace

bool EscapeAnalysis::first_beat_estimated() const { return std::isfinite(first_beat_end) && first_beat_end >= 0; }

EscapeAnalysis escape_analysis(const ExactDecimal& Omega, const ExactDecimal& f) {
  // Each column through the certify loop: an evaluation that the first
  // precision cannot decide (a root of Eq. (28) at 1e-40, f within rounding
  // of f_s) is retried at higher precision, as `qwell eval` does, and past the
  // budget is not certified, never an exception. The well's constants at each
  // precision come from the constants cache (locked; the commands call this serially).
  EscapeAnalysis a;
  std::optional<MaximalEnergy> m;
  const CertifiedValue xi = certify(
      [&](const Precision& p) {
        m = maximal_transient_energy(Omega.to_interval(p), f.to_interval(p), well_parameters(p));
        return m->xi;
      },
      kEscapeAnalysisDigits);
  Mechanism threshold = Mechanism::none;
  const CertifiedValue f_esc = certify(
      [&](const Precision& p) {
        const EscapeThreshold t = escape_amplitude(Omega.to_interval(p), well_parameters(p));
        threshold = t.mechanism;
        return t.f;
      },
      kEscapeAnalysisDigits);
  a.xi_tilde = digits_of(xi);
  a.f_esc = digits_of(f_esc);
  if (!m || !f_esc.enclosed) {
    a.first_beat_note = "not estimated: the end of the LPT (Eq. (28)) is not certified";
    return a;
  }
  // Beyond the envelope the escape is through the mechanism that sets it; below, the LPT's own branch.
  a.mechanism = m->escaped ? threshold : m->mechanism;
  const WellParameters w = well_parameters(Precision::for_digits(30));
  const LptSlowFlow flow{to_double(Omega.to_interval(w.precision)), to_double(f.to_interval(w.precision)), to_double(w.beta),
                         to_double(w.alpha), to_double(m->s)};
  const double beat = lpt_first_beat_duration(flow);
  if (std::isfinite(beat) && beat >= 0) a.first_beat_end = beat;
  else a.first_beat_note = "not estimated: the slow-flow quadrature has no finite value in double precision";
  return a;
}

}  // namespace qwell
