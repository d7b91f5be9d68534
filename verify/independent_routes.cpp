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
  // The derivative only steers and proves the interval Newton step, so it
  // may come from the closed form: eliminating f by (19) leaves
  // h = 3/4 - beta Omega / (2 xi^(1/4)), whence h' = beta Omega / (8 xi^(5/4)).
  auto dh = [&](const Interval& xi, long) -> Interval {
    const Interval quarter = sqrt(sqrt(xi));
    return w.beta * Omega / (8 * xi * quarter);
  };
  const Interval xi = certified_root(h, dh, hull(rational(1, 10000), Interval(1)), "the saddle of system (19)");
  return {xi, f_of(xi)};
}

}  // namespace qwell::verify
