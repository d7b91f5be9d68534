#include "qwell/model/maximal_energy.hpp"

#include <array>
#include <optional>
#include <stdexcept>

#include "qwell/model/maximal_energy_equation.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

Interval branch_root(const Interval& Omega, const Interval& f, Mechanism branch, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  const bool pi_branch = branch == Mechanism::maximum_pi;
  const Interval s_c = 2 * w.beta * Omega / 3;
  // Eq. (28) with beta and alpha rounded to the search's bits, its
  // coefficients made at Precision::of_bits(bits) (the precision the root
  // search evaluates g and g' at), once per level rather than on every
  // evaluation: the same values. Two levels kept: the search takes the slope at
  // fewer bits than the residual.
  struct Level {
    long bits = -1;
    Interval beta, alpha;
    std::optional<MaximalEnergyEquation<Interval>> equation;
  };
  std::array<Level, 2> levels;
  std::size_t next_level = 0;
  auto at_bits = [&](long bits) -> const MaximalEnergyEquation<Interval>& {
    for (const Level& l : levels)
      if (l.bits == bits) return *l.equation;
    Level& l = levels[next_level];
    next_level = 1 - next_level;
    const PrecisionScope level_scope(Precision::of_bits(bits));
    l.equation.reset();
    l.beta = at_precision(w.beta, bits);
    l.alpha = at_precision(w.alpha, bits);
    l.equation.emplace(maximal_energy_equation(Omega, f, pi_branch ? 1 : -1, l.beta, l.alpha));
    l.bits = bits;
    return *l.equation;
  };
  auto g = [&](const Interval& s, long bits) -> Interval { return at_bits(bits).value(s); };
  auto dg = [&](const Interval& s, long bits) -> Interval { return at_bits(bits).slope(s); };
  if (pi_branch) {
    // g(0) = (alpha/2) f > 0 and g(s_c) < 0 below f_s; g' < 0 on (0, s_c).
    Interval s = certified_root(g, dg, hull(Interval(0), s_c), "the MMpi root of Eq. (28)", w.precision);
    // g is strictly decreasing on (0, s_c): a root there is the smaller one.
    if (certified_compare(s, s_c, "whether the MMpi root lies below the saddle") > 0)
      throw PrecisionTooLow("MMpi root not separated from the saddle");
    return s;
  }
  // g < 0 on (0, beta Omega] and increasing beyond s_c; g > 0 at
  // beta Omega + (alpha f / 2)^(1/3) + 1, so the one root lies between.
  const Interval high = w.beta * Omega + cbrt(w.alpha * f / 2) + 1;
  return certified_root(g, dg, hull(s_c, high), "the MM0 root of Eq. (28)", w.precision);
}

LptEnd limiting_phase_trajectory_end(const Interval& Omega, const Interval& f, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_positive(Omega, "Omega");
  require_nonnegative(f, "f");
  if (upper_end_is_zero(f)) return {Interval(0), Mechanism::none};
  const Interval f_s = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  const Mechanism branch = certified_compare(f, f_s, "whether f lies below f_s(Omega)") < 0
                               ? Mechanism::maximum_pi
                               : Mechanism::maximum_zero;
  return {branch_root(Omega, f, branch, w), branch};
}

MaximalEnergy maximal_transient_energy(const Interval& Omega, const Interval& f, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
  MaximalEnergy out;
  out.mechanism = end.mechanism;
  out.s = end.s;
  if (end.mechanism == Mechanism::none) {
    out.xi = Interval(0);
    return out;
  }
  out.escaped = certified_compare(end.s, Interval(1), "whether the LPT reaches the well's edge") > 0;
  if (out.escaped) {
    out.xi = Interval(1);
  } else {
    Interval s2 = end.s * end.s;
    out.xi = s2 * s2;
  }
  return out;
}

}  // namespace qwell
