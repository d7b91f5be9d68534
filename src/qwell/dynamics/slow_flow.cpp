#include "qwell/dynamics/slow_flow.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace qwell {

namespace {
// d tau / ds on the rising half of the LPT (Eqs. (10), (17)).
double dtau_ds(const LptSlowFlow& w, double s) {
  const double c = 2 * s * s * (s - w.beta * w.Omega) / (w.f * w.alpha);
  const double gap = 1 - c * c;
  return 6 * w.beta * s / (w.f * w.alpha * std::sqrt(gap > 0 ? gap : 0));
}
}  // namespace

double lpt_time_to(const LptSlowFlow& flow, double s) {
  if (s <= 0) return 0;
  boost::math::quadrature::tanh_sinh<double> integrator;
  return integrator.integrate([&](double x) { return dtau_ds(flow, x); }, 0.0, std::min(s, flow.s_max));
}

double lpt_first_beat_duration(const LptSlowFlow& flow) { return 2 * lpt_time_to(flow, flow.s_max); }

std::vector<double> lpt_energy_at(const LptSlowFlow& flow, const std::vector<double>& times) {
  const double beat = lpt_first_beat_duration(flow);
  std::vector<double> out;
  out.reserve(times.size());
  for (double t : times) {
    double phase = std::fmod(t, beat);
    if (phase > beat / 2) phase = beat - phase;  // the falling half mirrors the rising one
    // tau(s) is increasing on [0, s_max]: bisect (TOMS 748) for tau(s) = phase.
    auto g = [&](double s) { return lpt_time_to(flow, s) - phase; };
    double s = 0;
    if (phase > 0) {
      std::uintmax_t iterations = 100;
      auto r = boost::math::tools::toms748_solve(g, 0.0, flow.s_max, g(0.0), g(flow.s_max),
                                                 boost::math::tools::eps_tolerance<double>(40), iterations);
      s = (r.first + r.second) / 2;
    }
    out.push_back(s * s * s * s);
  }
  return out;
}

}  // namespace qwell
