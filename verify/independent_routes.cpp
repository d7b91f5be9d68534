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
  const Interval xi = certified_root(h, dh, hull(rational(1, 10000), Interval(1)), "the saddle of system (19)", w.precision);
  return {xi, f_of(xi)};
}

}  // namespace qwell::verify

#include <boost/multiprecision/mpfi.hpp>
#include <stdexcept>

namespace qwell::verify {

namespace {

using boost::multiprecision::zero_in;

int certified_sign(const Interval& x) {
  if (zero_in(x)) return 0;
  return boost::multiprecision::lower(x) > 0 ? 1 : -1;
}

void isolate(const Interval& b, const Interval& d, const Interval& lo, const Interval& hi, int depth,
             std::vector<Interval>& roots, const Precision& precision) {
  const Interval x = hull(lo, hi);
  if (!zero_in(x * x * x + b * x * x + d)) return;
  const Interval slope = 3 * x * x + 2 * b * x;
  if (!zero_in(slope)) {
    const int at_lo = certified_sign(lo * lo * lo + b * lo * lo + d), at_hi = certified_sign(hi * hi * hi + b * hi * hi + d);
    if (at_lo != 0 && at_hi != 0) {
      if (at_lo != at_hi) {
        // Monotone with a sign change: exactly one root, narrowed by the
        // certified interval Newton iteration.
        auto g = [&](const Interval& X, long) -> Interval { return X * X * X + b * X * X + d; };
        auto dg = [&](const Interval& X, long) -> Interval { return 3 * X * X + 2 * b * X; };
        roots.push_back(certified_root(g, dg, x, "a root of the LPT's turning cubic", precision));
      }
      return;
    }
  }
  if (depth == 0) throw std::runtime_error("the roots of a cubic are not separated after 40 bisections (a double root?)");
  const Interval mid = point(midpoint(x));
  isolate(b, d, lo, mid, depth - 1, roots, precision);
  isolate(b, d, mid, hi, depth - 1, roots, precision);
}

}  // namespace

std::vector<Interval> isolate_positive_cubic_roots(const Interval& b, const Interval& d, const Interval& bound,
                                                   const Precision& precision) {
  const PrecisionScope scope(precision);
  std::vector<Interval> roots;
  // Start just above 0 (s = 0 is a root only when d = 0, the line xi = 0 itself).
  isolate(b, d, Interval(0), bound, 40, roots, precision);
  return roots;
}

LptTurn lpt_first_turn(const Interval& Omega, const Interval& f, const WellParameters& w) {
  // c(s) = -1: s^3 - beta Omega s^2 + alpha f/2 = 0; c(s) = +1: ... - alpha f/2 = 0.
  const Interval b = -w.beta * Omega, d = w.alpha * f / 2;
  const Interval bound = 1 + w.beta * Omega + d;  // Cauchy's bound on the roots' size
  const auto minus = isolate_positive_cubic_roots(b, d, bound, w.precision);
  const auto plus = isolate_positive_cubic_roots(b, -d, bound, w.precision);
  if (plus.empty()) throw std::runtime_error("c(s) = 1 has no positive root (it always has one)");
  if (!minus.empty() && certified_compare(minus.front(), plus.front(), "the turns at nu = pi and nu = 0") < 0)
    return {minus.front(), false};
  return {plus.front(), true};
}

bool lpt_escapes(const Interval& Omega, const Interval& f, const WellParameters& w) {
  return certified_compare(lpt_first_turn(Omega, f, w).s, Interval(1), "the LPT's turn against the well's edge") > 0;
}

}  // namespace qwell::verify

namespace qwell::verify {

std::optional<Mechanism> traced_escape_mechanism(const Interval& Omega, const Interval& f_esc, const WellParameters& w) {
  const Interval d = f_esc * rational(1, 1000000);
  if (!lpt_escapes(Omega, f_esc + d, w)) return std::nullopt;
  const LptTurn below = lpt_first_turn(Omega, f_esc - d, w);
  if (certified_compare(below.s, Interval(1), "the turn below the threshold") > 0) return std::nullopt;
  if (below.at_zero) return Mechanism::maximum_zero;
  // Near the edge the turn moves continuously to s = 1 (MMpi); the saddle
  // mechanism jumps from inside (the fold at s = 2 beta Omega / 3 < 1).
  return certified_compare(below.s, rational(999, 1000), "the turn against the edge") > 0 ? Mechanism::maximum_pi
                                                                                          : Mechanism::saddle;
}

}  // namespace qwell::verify
