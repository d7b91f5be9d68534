#include "qwell/model/fourier_coefficients.hpp"

#include <stdexcept>

#include "qwell/elliptic/complete_k.hpp"
#include "qwell/elliptic/nome.hpp"
#include "qwell/elliptic/nome_series.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ends.hpp"

namespace qwell {

Interval orbit_fourier_coefficient(long k, const Precision& precision) {
  if (k < 1) throw std::domain_error("k must be a positive integer");
  const PrecisionScope scope(precision);
  if (k % 2 == 0) return Interval(0);
  const Interval K = constant_value(Constant::K_inv_sqrt2, precision);
  const Interval q = nome_inv_sqrt2(K, K);  // k' = k = 1/sqrt2: K' = K
  return fourier_coefficient_sd_series((k - 1) / 2, K, q);
}

Interval orbit_fourier_amplitude(long k, const Interval& xi, const Precision& precision) {
  require_energy_in_well(xi);
  const PrecisionScope scope(precision);
  if (upper_end_is_zero(xi)) return Interval(0);
  return orbit_fourier_coefficient(k, precision) * sqrt(sqrt(xi));
}

}  // namespace qwell
