#include "qwell/model/frequency_response.hpp"

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

Interval saddle_jump_frequency(const Interval& f, const WellParameters& w) {
  require_positive(f, "f");
  return cbrt(27 * w.alpha * f / 8) / w.beta;
}

}  // namespace qwell
