#include "qwell/model/resonance_manifold.hpp"

#include <stdexcept>

#include "qwell/model/action_angle.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

Interval resonance_manifold(const Interval& nu, const Interval& xi, const Interval& Omega, const Interval& f,
                            const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_energy_in_well(xi);
  return xi - f / 2 * first_fourier_amplitude(xi, w.alpha) * cos_enclosure(nu) - Omega * averaged_action(xi, w.beta);
}

Interval resonance_manifold_dxi(const Interval& nu, const Interval& xi, const Interval& Omega,
                                const Interval& f, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_energy_in_well(xi);
  require_positive(xi, "xi");
  // a_1' = alpha / (4 xi^(3/4)), J' = (3/4) beta xi^(-1/4).
  const Interval quarter = sqrt(sqrt(xi));
  const Interval three_quarter = quarter * quarter * quarter;
  return 1 - f / 2 * w.alpha / (4 * three_quarter) * cos_enclosure(nu) - Omega * 3 * w.beta / (4 * quarter);
}

namespace {
// Hessian determinant sign of C at a stationary point on nu = 0 or pi:
// C_nu_nu = (f/2) a_1 cos(nu), C_xi_xi = -(f/2) a_1'' cos(nu) - Omega J'',
// a_1'' = -3 alpha / (16 xi^(7/4)), J'' = -3 beta / (16 xi^(5/4)).
bool is_saddle(bool at_pi, const Interval& s, const Interval& Omega, const Interval& f, const WellParameters& w) {
  const Interval c = at_pi ? Interval(-1) : Interval(1);
  const Interval xi = s * s * s * s;
  const Interval c_nn = f / 2 * w.alpha * s * c;
  const Interval c_xx = f / 2 * 3 * w.alpha / (16 * xi * s * s * s) * c + Omega * 3 * w.beta / (16 * xi * s);
  return certified_compare(c_nn * c_xx, Interval(0), "the type of a stationary point") < 0;
}
}  // namespace

std::vector<StationaryPoint> stationary_points(const Interval& Omega, const Interval& f, const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  require_positive(Omega, "Omega");
  require_nonnegative(f, "f");
  std::vector<StationaryPoint> out;
  // s^3 - (3/4) beta Omega s^2 + sign f alpha / 8, sign = -1 on nu = 0, +1 on nu = pi.
  // Its critical points are s = 0 and s_m = beta Omega / 2.
  const Interval s_m = w.beta * Omega / 2;
  for (bool at_pi : {false, true}) {
    const double sign = at_pi ? 1.0 : -1.0;
    auto g = [&](const Interval& s, long bits) -> Interval {
      Interval b = at_precision(w.beta, bits), a = at_precision(w.alpha, bits);
      return s * s * (s - 3 * b * Omega / 4) + sign * f * a / 8;
    };
    auto dg = [&](const Interval& s, long bits) -> Interval {
      Interval b = at_precision(w.beta, bits);
      return s * (3 * s - 3 * b * Omega / 2);
    };
    auto value_at = [&](const Interval& s) { return g(s, w.precision.bits()); };
    // Above s_m, g increases and is positive at (3/4) beta Omega + (f alpha / 8)^(1/3) + 1.
    const Interval above = 3 * w.beta * Omega / 4 + cbrt(f * w.alpha / 8) + 1;
    // g < 0 on all of s_m's enclosure where it is certified so, hence each
    // root lies strictly on its bracket's side of s_m: -1 below, +1 above.
    std::vector<std::pair<Interval, int>> brackets;
    if (at_pi) {
      // g(0) > 0; two roots iff g(s_m) < 0, one on each side of s_m.
      if (certified_compare(value_at(s_m), Interval(0), "the number of stationary points on nu = pi") < 0) {
        brackets.emplace_back(hull(Interval(0), s_m), -1);
        brackets.emplace_back(hull(s_m, above), 1);
      }
    } else {
      // g < 0 on (0, s_m]: one root above s_m.
      brackets.emplace_back(hull(s_m, above), 1);
    }
    for (const auto& [bracket, side] : brackets) {
      Interval s = certified_root(g, dg, bracket, "a stationary point, Eq. (18)", w.precision);
      if (certified_compare(s, s_m, "which side of s_m a stationary point lies") != side)
        throw std::logic_error("a stationary point on the wrong side of s_m");
      if (certified_compare(s, Interval(1), "whether a stationary point lies inside the well") > 0) continue;
      Interval s2 = s * s;
      out.push_back({at_pi, s2 * s2, is_saddle(at_pi, s, Omega, f, w)});
    }
  }
  return out;
}

std::vector<PhasePoint> limiting_phase_trajectory(const Interval& Omega, const Interval& f, int samples,
                                                  const WellParameters& w) {
  const PrecisionScope scope(w.precision);
  const LptEnd end = limiting_phase_trajectory_end(Omega, f, w);
  std::vector<PhasePoint> out;
  if (end.mechanism == Mechanism::none || samples < 1) return out;
  const Interval pi = pi_interval();
  for (int j = 0; j <= samples; ++j) {
    Interval s = end.s * j / samples;
    Interval cos_nu = 2 * s * s * (s - w.beta * Omega) / (f * w.alpha);
    // Rounding may push the end point's cosine a hair outside [-1, 1].
    cos_nu = boost::multiprecision::intersect(cos_nu, from_bounds(Real(-1), Real(1)));
    Interval nu = j == 0 ? pi / 2 : acos(cos_nu);
    Interval s2 = s * s;
    out.push_back({nu, s2 * s2});
  }
  return out;
}

}  // namespace qwell
