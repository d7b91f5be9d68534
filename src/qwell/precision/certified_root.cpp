#include "qwell/precision/certified_root.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

Interval at_precision(const Interval& x, long bits) {
  Interval r = x;
  mpfi_round_prec(r.backend().data(), static_cast<mpfr_prec_t>(bits));
  return r;
}

namespace {
int strict_sign(const Interval& v) {
  const auto* d = v.backend().data();
  if (mpfr_sgn(&d->left) > 0) return 1;
  if (mpfr_sgn(&d->right) < 0) return -1;
  return 0;
}
}  // namespace

Interval certified_root(const BitsFunction& g, const BitsFunction& dg, double lo, double hi) {
  const long target = current_bits();
  Real x((lo + hi) / 2);
  for (long bits = 64;; bits = std::min(2 * bits, target)) {
    PrecisionScope scope(bits);
    // Every number of this level at `bits`: a guess carried at a higher
    // precision would drag each operation up to it.
    Real guess = x, low(lo), high(hi);
    mpfr_prec_round(guess.backend().data(), static_cast<mpfr_prec_t>(bits), MPFR_RNDN);
    auto f = [&](const Real& t) -> std::pair<Real, Real> {
      Interval at = point(t);
      return {midpoint(g(at, bits)), midpoint(dg(at, bits))};
    };
    // Boost forms its tolerance as ldexp(1.0, 1 - digits) in double, which
    // underflows to 0 beyond ~1000 bits and would never stop. From the
    // previous level's root (good to bits/2) one Newton step reaches `bits`
    // (quadratic convergence), so past 1000 bits one step is taken and the
    // tolerance is not relied on; the certification below widens its bracket
    // if that step fell short.
    const bool wide = bits > 1000;
    std::uintmax_t iterations = wide ? 1 : 50;
    const int tolerance_digits = static_cast<int>(wide ? 1000 : bits - 20);
    x = boost::math::tools::newton_raphson_iterate(f, guess, low, high, tolerance_digits, iterations);
    if (bits == target) break;
  }
  // Prove a sign change on [x - delta, x + delta].
  const mpfr_exp_t e = mpfr_get_exp(x.backend().data());
  for (long slack = 8; slack < 8 + 5 * 24; slack += 24) {
    Real delta;
    mpfr_set_ui_2exp(delta.backend().data(), 1, e - static_cast<mpfr_exp_t>(target) + slack, MPFR_RNDN);
    Real left = x - delta, right = x + delta;
    const int sl = strict_sign(g(point(left), target));
    const int sr = strict_sign(g(point(right), target));
    if (sl != 0 && sr != 0 && sl != sr) return from_bounds(left, right);
  }
  throw std::runtime_error("certified_root: could not certify a sign change");
}

}  // namespace qwell
