#include "qwell/model/action_angle.hpp"

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {
// xi^(p/4) for xi >= 0, enclosed; exact at xi = 0.
Interval quarter_power(const Interval& xi, int p) {
  require_nonnegative(xi, "xi");
  if (upper_end_is_zero(xi)) return Interval(0);
  Interval r = sqrt(sqrt(xi));
  Interval out(1);
  for (int i = 0; i < p; ++i) out *= r;
  return out;
}
}  // namespace

Interval beta_from_k(const Interval& k_inv_sqrt2) { return 4 * k_inv_sqrt2 / (3 * pi_interval()); }

Interval omega_coefficient_from_k(const Interval& k_inv_sqrt2) { return pi_interval() / k_inv_sqrt2; }

Interval alpha_closed_form(const Interval& k_i, const Interval& eta) {
  return 2 * pi_interval() * eta / (k_i * (1 + eta * eta));
}

Interval averaged_action(const Interval& xi, const Interval& beta) { return beta * quarter_power(xi, 3); }

Interval response_frequency(const Interval& xi, const Interval& beta) {
  return 4 * quarter_power(xi, 1) / (3 * beta);
}

Interval first_fourier_amplitude(const Interval& xi, const Interval& alpha) {
  return alpha * quarter_power(xi, 1);
}

}  // namespace qwell
