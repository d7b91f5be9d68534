#include "qwell/dynamics/slow_flow.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include <array>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>

namespace qwell {

namespace {
// d tau / ds on the rising half of the LPT (Eqs. (10), (17)) is
// 6 beta s / (f alpha sqrt((1 - c)(1 + c))), with an inverse square root at
// s_max = r, where |c| = 1. Evaluating 1 -+ c there cancels every digit (and
// a double r can lie a rounding past the true root, where the gap is
// negative), so the factor that vanishes is taken in closed form: with
// q(s) = s^2 + (r - beta Omega) s + r (r - beta Omega), Eq. (28) gives
//   1 + c = 2 (r - s) (-q(s)) / (f alpha)   (MMpi: r < beta Omega, c(r) = -1)
//   1 - c = 2 (r - s) q(s) / (f alpha)      (MM0: r > beta Omega, c(r) = +1)
// (polynomial division of s^3 - beta Omega s^2 -+ (alpha/2) f by s - r), and
// s = r - u^2 removes the endpoint: d tau / du = 12 beta s / sqrt(2 f alpha
// |q(s)| (2 - n(s))), n the vanishing factor, smooth on [0, sqrt(r)] unless
// q(r) = 0 (f = f_s, the saddle: the beat is infinite).
double dtau_du(const LptSlowFlow& w, double u) {
  const double r = w.s_max, s = r - u * u;
  const double fa = w.f * w.alpha;
  const double q = std::abs(s * s + (r - w.beta * w.Omega) * s + r * (r - w.beta * w.Omega));
  const double vanishing = 2 * u * u * q / fa;  // 1 -+ c, in [0, 2] on the LPT
  const double other = std::max(2 - vanishing, 0.0);
  return 12 * w.beta * s / std::sqrt(2 * fa * q * other);
}

bool usable(const LptSlowFlow& w) {
  for (double x : {w.Omega, w.f, w.beta, w.alpha, w.s_max})
    if (!std::isfinite(x) || !(x > 0)) return false;
  return true;
}
}  // namespace

namespace {
// The untransformed integrand, as the committed atlas and time histories
// record it: d tau / ds with 1 - c^2 evaluated directly (zero past the
// rounded root). Its integral is accurate to about sqrt(eps) relative (the
// singularity sits at the double-rounded root, a rounding from r: 3.7e-8 at
// (1.184, 0.25)), and where tanh-sinh lands on the singular point Boost throws.
double dtau_ds(const LptSlowFlow& w, double s) {
  const double c = 2 * s * s * (s - w.beta * w.Omega) / (w.f * w.alpha);
  const double gap = 1 - c * c;
  return 6 * w.beta * s / (w.f * w.alpha * std::sqrt(gap > 0 ? gap : 0));
}
}  // namespace

double lpt_time_to(const LptSlowFlow& flow, double s) {
  if (s <= 0) return 0;
  if (!usable(flow)) return std::nan("");
  const double r = flow.s_max;
  boost::math::quadrature::tanh_sinh<double> integrator;
  // The committed tables' route first, where Boost evaluates it without meeting the singular point...
  try {
    const double t = integrator.integrate([&](double x) { return dtau_ds(flow, x); }, 0.0, std::min(s, r));
    if (std::isfinite(t) && t >= 0) return t;
  } catch (const std::exception&) {
  }
  // ... and otherwise the transformed integrand (smooth at the turning point, accurate to ~1e-12).
  try {
    const double low = s >= r ? 0 : std::sqrt(r - s);
    const double t = integrator.integrate([&](double u) { return dtau_du(flow, u); }, low, std::sqrt(r));
    return std::isfinite(t) && t >= 0 ? t : std::nan("");
  } catch (const std::exception&) {
    return std::nan("");  // Boost could not estimate it (an infinite or lost integrand): say so, never abort
  }
}

double lpt_first_beat_duration(const LptSlowFlow& flow) { return 2 * lpt_time_to(flow, flow.s_max); }

std::vector<double> lpt_energy_at(const LptSlowFlow& flow, const std::vector<double>& times) {
  const double beat = lpt_first_beat_duration(flow);
  std::vector<double> out;
  out.reserve(times.size());
  if (!std::isfinite(beat) || !(beat > 0)) return std::vector<double>(times.size(), std::nan(""));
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

SlowFlowRun integrate_lpt_slow_flow(const LptSlowFlow& w) {
  using State = std::array<double, 2>;  // (s, nu)
  // Eq. (10) with J = beta s^3, a_1 = alpha s: C(nu, s) = s^4 - (f/2) alpha s cos nu - Omega beta s^3 (Eq. (17)),
  // dJ/dtau = -dC/dnu, dnu/dtau = dC/dJ.
  auto rhs = [&](const State& x, State& dx, double) {
    const double s = x[0], nu = x[1];
    dx[0] = -(w.f * w.alpha / (6 * w.beta)) * std::sin(nu) / s;
    dx[1] = (4 * s * s * s - w.f * w.alpha / 2 * std::cos(nu) - 3 * w.Omega * w.beta * s * s) / (3 * w.beta * s * s);
  };
  auto C = [&](const State& x) {
    const double s = x[0];
    return s * s * s * s - w.f * w.alpha / 2 * s * std::cos(x[1]) - w.Omega * w.beta * s * s * s;
  };
  const double s0 = 1e-3 * w.s_max;
  const double c0 = 2 * s0 * s0 * (s0 - w.beta * w.Omega) / (w.f * w.alpha);
  State x{s0, -std::acos(c0)};  // on C = 0, leaving xi = 0 with sin nu < 0
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(1e-13, 1e-13, odeint::runge_kutta_dopri5<State>());
  stepper.initialize(x, 0.0, 1e-4);
  SlowFlowRun run;
  const double scale = std::pow(w.s_max, 4);
  for (int i = 0; i < 1000000; ++i) {
    const auto [t0, t1] = stepper.do_step(rhs);
    const State& y = stepper.current_state();
    run.largest_C = std::max(run.largest_C, std::abs(C(y)) / scale);
    if (std::sin(y[1]) >= 0) {
      auto sine = [&](double t) {
        State z;
        stepper.calc_state(t, z);
        return std::sin(z[1]);
      };
      std::uintmax_t iterations = 200;
      const auto r = boost::math::tools::toms748_solve(sine, t0, t1, boost::math::tools::eps_tolerance<double>(50), iterations);
      State z;
      run.tau_max = (r.first + r.second) / 2;
      stepper.calc_state(run.tau_max, z);
      run.xi_max = std::pow(z[0], 4);
      return run;
    }
  }
  return run;
}

}  // namespace qwell
