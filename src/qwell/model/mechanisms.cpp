#include "qwell/model/mechanisms.hpp"

#include "qwell/model/well_parameters.hpp"

namespace qwell {

Interval saddle_energy(const Interval& Omega, const Interval& beta) {
  Interval x = 2 * beta * Omega / 3;
  Interval x2 = x * x;
  return x2 * x2;
}

Interval critical_amplitude_saddle(const Interval& Omega, const Interval& beta, const Interval& alpha) {
  Interval x = beta * Omega;
  return 8 * x * x * x / (27 * alpha);
}

Interval critical_amplitude_maximum_zero(const Interval& Omega, const Interval& xi, const Interval& beta,
                                         const Interval& alpha) {
  require_nonnegative(xi, "xi");
  Interval half = sqrt(xi);
  Interval three_quarter = half * sqrt(half);
  return 2 * (three_quarter - beta * Omega * half) / alpha;
}

Interval critical_amplitude_maximum_pi(const Interval& Omega, const Interval& xi, const Interval& beta,
                                       const Interval& alpha) {
  return -critical_amplitude_maximum_zero(Omega, xi, beta, alpha);
}

}  // namespace qwell
