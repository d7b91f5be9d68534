#include "independent_routes.hpp"

#include "qwell/model/action_angle.hpp"
#include "qwell/model/resonance_manifold.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell::verify {

std::pair<Interval, Interval> saddle_by_root_of_system19(const Interval& Omega, const WellParameters& w) {
  const Interval pi = pi_interval();
  auto f_of = [&](const Interval& xi) {
    return 2 * (Omega * averaged_action(xi, w.beta) - xi) / first_fourier_amplitude(xi, w.alpha);
  };
  auto h = [&](const Interval& xi, long) -> Interval { return resonance_manifold_dxi(pi, xi, Omega, f_of(xi), w); };
  // A central difference with step xi 2^(-bits/3) balances truncation
  // against cancellation, so Newton still doubles the bits at each level.
  auto dh = [&](const Interval& xi, long bits) -> Interval {
    Interval step = xi;
    mpfi_mul_2si(step.backend().data(), step.backend().data(), -bits / 3);
    return (h(xi + step, bits) - h(xi - step, bits)) / (2 * step);
  };
  const Interval xi = certified_root(h, dh, 1e-4, 1.0);
  return {xi, f_of(xi)};
}

}  // namespace qwell::verify
