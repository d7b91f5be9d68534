#include "qwell/model/maximal_energy_first_pass.hpp"

#include <boost/math/tools/cubic_roots.hpp>

#include <cmath>
#include <stdexcept>

#include "qwell/model/maximal_energy_equation.hpp"
#include "qwell/precision/small_interval.hpp"

namespace qwell {

namespace {

using Equation = MaximalEnergyEquation<SmallInterval>;

// One interval Newton step on x: N = m - g(m) / g'(x), for the slope g'(x)
// (which must not contain 0).
SmallInterval newton(const Equation& g, const SmallInterval& x, const SmallInterval& slope) {
  const SmallInterval m = SmallInterval::midpoint_of(x);
  return m - g.value(m) / slope;
}

}  // namespace

std::optional<MaximalEnergy> maximal_transient_energy_from_seed(const Interval& Omega_in, const Interval& f_in,
                                                                const WellParameters& w) {
  MaximalEnergy out;
  const auto p = static_cast<mpfr_prec_t>(w.precision.bits());
  if (p > SmallInterval::max_precision) return std::nullopt;  // the full path
  // The inputs at p bits (themselves where they have p bits, as every caller's do).
  const SmallInterval Omega = SmallInterval::operand(Omega_in, p), f = SmallInterval::operand(f_in, p),
                      beta = SmallInterval::operand(w.beta, p), alpha = SmallInterval::operand(w.alpha, p);
  if (f.lower_sign() < 0 || !(Omega.lower_sign() > 0)) return std::nullopt;
  if (f.upper_is_zero()) {  // f = 0: s = 0, as maximal_transient_energy
    out.xi = Interval(0);
    return out;
  }
  // Eq. (28) on the MMpi branch, and Eq. (22): f_s = 8 (beta Omega)^3 / (27 alpha);
  // the branch is the side of f_s.
  Equation g = maximal_energy_equation(Omega, f, 1, beta, alpha);
  const SmallInterval& bO = g.beta_Omega;
  const SmallInterval f_s = 8 * (bO * bO * bO) / (27 * alpha);
  bool pi_branch = false;
  if (certainly_below(f, f_s))
    pi_branch = true;
  else if (!certainly_below(f_s, f))
    return std::nullopt;
  out.mechanism = pi_branch ? Mechanism::maximum_pi : Mechanism::maximum_zero;
  // The MM0 branch's sign, -(alpha/2) f: the same bits as sign = -1 (negation is exact).
  if (!pi_branch) g.constant = -g.constant;
  const SmallInterval s_c = 2 * bO / 3;  // the saddle

  // The seed: MMpi the smallest positive root of the cubic, MM0 the largest.
  const auto roots = boost::math::tools::cubic_roots(1.0, -g.beta_Omega.to_double(), 0.0, g.constant.to_double());
  double seed = std::nan("");
  for (double r : roots) {
    if (!std::isfinite(r) || !(r > 0)) continue;
    if (std::isnan(seed) || (pi_branch ? r < seed : r > seed)) seed = r;
  }
  if (!std::isfinite(seed)) return std::nullopt;
  // Y = seed (1 +- 2^-40): far wider than the seed's error where the root is
  // simple and well separated, which is where this pass is meant to decide.
  SmallInterval x = SmallInterval::point(seed, p).widened_relative(-40);
  // Inside the branch's bracket, where g is monotone.
  if (pi_branch ? !(x.lower_sign() > 0 && certainly_below(x, s_c)) : !certainly_below(s_c, x)) return std::nullopt;
  // The proof: N(Y) strictly inside Y.
  {
    const SmallInterval slope = g.slope(x);
    if (slope.contains_zero()) return std::nullopt;
    SmallInterval n = newton(g, x, slope);
    if (!strictly_inside(n, x)) return std::nullopt;
    x = n;
  }
  // Narrowing: N(X) ∩ X keeps the one root; stop when a step gains little.
  for (int step = 0; step < 8; ++step) {
    // Within 2^8 units of the last bit: at the working precision already.
    const std::optional<double> before = x.width_above_ulps(8);
    if (!before) break;
    const SmallInterval slope = g.slope(x);
    if (slope.contains_zero()) break;
    const SmallInterval next = intersect(newton(g, x, slope), x);
    // The one root lies in both (N(X) holds every root in X).
    if (next.is_empty()) throw std::logic_error("maximal_transient_energy_from_seed: empty Newton intersection");
    x = next;
    if (!(x.width_upper() < 0.5 * *before)) break;
  }
  // The well's edge s = 1 (xi clipped to 1 beyond it).
  if (certainly_above(x, 1)) {
    out.escaped = true;
    out.xi = Interval(1);
    return out;
  }
  if (!certainly_below(x, 1)) return std::nullopt;
  out.xi = sqr(sqr(x)).to_interval();
  return out;
}

}  // namespace qwell
