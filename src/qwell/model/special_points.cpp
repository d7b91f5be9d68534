#include "qwell/model/special_points.hpp"

#include "qwell/model/mechanisms.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {
// c/2 - 1/(2c) with c = cbrt(1 + sqrt2): the real root of 4 y^3 + 3 y - 1 = 0.
Interval cardano_root() {
  Interval c = cbrt(1 + sqrt(Interval(2)));
  return c / 2 - 1 / (2 * c);
}
}  // namespace

Interval saddle_vanishing_frequency(const Interval& beta) { return 3 / (2 * beta); }

Interval saddle_vanishing_frequency_root(const Interval& beta, const Precision& precision) {
  auto g = [&](const Interval& w, long bits) -> Interval {
    return saddle_energy(w, at_precision(beta, bits)) - 1;
  };
  // d/dOmega (2 beta Omega / 3)^4 = 4 (2 beta / 3)^4 Omega^3.
  auto dg = [&](const Interval& w, long bits) -> Interval {
    Interval b = at_precision(beta, bits);
    return 4 * saddle_energy(w, b) / w;
  };
  return certified_root(g, dg, hull(rational(1, 2), Interval(4)), "xi_s(Omega) = 1", precision);
}

Interval saddle_vanishing_amplitude(const Interval& alpha) { return 1 / alpha; }

Interval coexistence_frequency(const Interval& beta) { return 3 / beta * cardano_root(); }

Interval coexistence_frequency_root(const Interval& beta, const Interval& alpha, const Precision& precision) {
  auto g = [&](const Interval& w, long bits) -> Interval {
    Interval b = at_precision(beta, bits), a = at_precision(alpha, bits);
    return critical_amplitude_maximum_zero(w, Interval(1), b, a) - critical_amplitude_saddle(w, b, a);
  };
  // d/dOmega [ (2/alpha)(1 - beta Omega) - 8 beta^3 Omega^3 / (27 alpha) ].
  auto dg = [&](const Interval& w, long bits) -> Interval {
    Interval b = at_precision(beta, bits), a = at_precision(alpha, bits);
    return -2 * b / a - 3 * critical_amplitude_saddle(w, b, a) / w;
  };
  return certified_root(g, dg, hull(rational(1, 2), Interval(2)), "f_m0(Omega) = f_s(Omega)", precision);
}

Interval coexistence_amplitude(const Interval& alpha) {
  Interval y = cardano_root();
  return 8 / alpha * y * y * y;
}

}  // namespace qwell
