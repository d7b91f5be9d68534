#include "qwell/model/envelope.hpp"

#include "qwell/model/mechanisms.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

EscapeThreshold escape_amplitude(const Interval& Omega, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_positive(Omega, "Omega");
  const Interval one(1);
  const Interval Omega_hat = saddle_vanishing_frequency(w.beta);
  if (certified_compare(Omega, Omega_hat, "whether Omega lies beyond Omega_hat") > 0)
    return {critical_amplitude_maximum_pi(Omega, one, w.beta, w.alpha), Mechanism::maximum_pi};
  const Interval f_m0 = critical_amplitude_maximum_zero(Omega, one, w.beta, w.alpha);
  const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  if (certified_compare(f_m0, f_s, "whether MM0 or SM governs escape") > 0) return {f_m0, Mechanism::maximum_zero};
  return {f_s, Mechanism::saddle};
}

Interval escape_amplitude_paper_max(const Interval& Omega, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_positive(Omega, "Omega");
  const Interval one(1);
  Interval m = critical_amplitude_maximum_zero(Omega, one, w.beta, w.alpha);
  m = interval_max(m, critical_amplitude_saddle(Omega, w.beta, w.alpha));
  return interval_max(m, critical_amplitude_maximum_pi(Omega, one, w.beta, w.alpha));
}

}  // namespace qwell
