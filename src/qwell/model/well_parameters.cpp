#include "qwell/model/well_parameters.hpp"

#include <optional>
#include <stdexcept>

#include "qwell/model/constants.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

WellParameters well_parameters(const Precision& precision) {
  // The engine memoizes per precision; the last precision's pair is kept per
  // thread as well, which spares the engine's locks on every row of `qwell check`.
  thread_local std::optional<WellParameters> last;
  if (!last || !(last->precision == precision))
    last = WellParameters{precision, constant_value(Constant::beta, precision), constant_value(Constant::alpha, precision)};
  return *last;
}

std::string mechanism_name(Mechanism m) {
  switch (m) {
    case Mechanism::none: return "none";
    case Mechanism::maximum_zero: return "MM0";
    case Mechanism::saddle: return "SM";
    case Mechanism::maximum_pi: return "MMpi";
  }
  return "none";
}

void require_positive(const Interval& x, const char* name) {
  if (!(lower_end_sign(x) > 0))
    throw std::domain_error(std::string(name) + " must be > 0");
}

void require_nonnegative(const Interval& x, const char* name) {
  if (lower_end_sign(x) < 0) throw std::domain_error(std::string(name) + " must be >= 0");
}

void require_energy_in_well(const Interval& xi) {
  if (lower_end_sign(xi) < 0 || upper_end_above(xi, 1))
    throw std::domain_error("xi must lie in [0, 1]");
}

}  // namespace qwell
