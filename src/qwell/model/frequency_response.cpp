#include "qwell/model/frequency_response.hpp"

#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

Interval saddle_jump_frequency(const Interval& f, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_positive(f, "f");
  return cbrt(27 * w.alpha * f / 8) / w.beta;
}

}  // namespace qwell
