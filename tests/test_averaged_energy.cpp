// The first-order averaged energy of a computed trajectory against a numerically averaged one (issue 24): within
// its stated error where the corrected form applies, while the instantaneous H0 is not (so the test can fail).
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/numeric/odeint.hpp>

#include <array>
#include <iostream>
#include <cmath>
#include <vector>

#include "qwell/dynamics/averaged_energy.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::AveragedEnergyForcing;
using qwell::ForcingPhase;
using State = std::array<double, 2>;

double beta() {
  return qwell::to_double(qwell::well_parameters(qwell::Precision::for_digits(20)).beta);
}

struct Trajectory {
  std::vector<double> t, q, p;
};

// Eq. (2) (or Eq. (4)) from rest, sampled every dt (an estimate: dopri5 at 1e-12).
Trajectory integrate(const AveragedEnergyForcing& g, double T, double dt) {
  namespace ode = boost::numeric::odeint;
  const double shift = g.phase == ForcingPhase::sine ? boost::math::constants::half_pi<double>() : 0.0;
  auto rhs = [&](const State& x, State& dx, double t) {
    dx[0] = x[1];
    dx[1] = -4 * x[0] * x[0] * x[0] + g.f * std::cos(g.Omega * t + g.phi - shift);
  };
  Trajectory out;
  State x{0, 0};
  auto observe = [&](const State& s, double t) {
    out.t.push_back(t);
    out.q.push_back(s[0]);
    out.p.push_back(s[1]);
  };
  ode::integrate_const(ode::make_dense_output(1e-12, 1e-12, ode::runge_kutta_dopri5<State>()), rhs, x, 0.0, T, dt, observe);
  return out;
}

// H0 averaged over one period of the fast phase theta + Omega t centred on sample i (trapezoidal, on the samples).
double numerical_average(const Trajectory& x, std::size_t i, double window, double dt) {
  const auto half = static_cast<std::size_t>(std::llround(window / dt / 2));
  if (i < half || i + half >= x.t.size()) return std::nan("");
  auto H0 = [&](std::size_t j) { return x.p[j] * x.p[j] / 2 + std::pow(x.q[j], 4); };
  double sum = (H0(i - half) + H0(i + half)) / 2;
  for (std::size_t j = i - half + 1; j < i + half; ++j) sum += H0(j);
  return sum / static_cast<double>(2 * half);
}

struct Comparison {
  double corrected = 0, instantaneous = 0;  // largest departure / stated error, over the compared samples
};
Comparison compare(const AveragedEnergyForcing& g, double T) {
  const double dt = 1e-3;
  const Trajectory x = integrate(g, T, dt);
  Comparison c;
  for (std::size_t i = 0; i < x.t.size(); i += 50) {
    const double H0 = x.p[i] * x.p[i] / 2 + std::pow(x.q[i], 4);
    if (H0 < 0.02) continue;  // near rest the orbit's frequency, and so the fast period, is not defined
    const double window = 2 * boost::math::constants::pi<double>() / (qwell::free_frequency(H0, g.beta) + g.Omega);
    const double average = numerical_average(x, i, window, dt);
    if (std::isnan(average)) continue;
    const double error = qwell::averaged_energy_error(g, H0);
    c.corrected = std::max(c.corrected, std::abs(qwell::averaged_energy(g, x.t[i], x.q[i], x.p[i]) - average) / error);
    c.instantaneous = std::max(c.instantaneous, std::abs(H0 - average) / error);
  }
  return c;
}

TEST(AveragedEnergy, FreeFrequencyIsTheQuarticOrbitsOwn) {
  // The free period at H0 = 1 by quadrature of 4 int_0^1 dq / sqrt(2 (1 - q^4)) (Boost tanh-sinh), not Eq. (13).
  const double b = beta();
  double period = 0;
  {
    const double h = 1e-5;
    double sum = 0;  // substitution q = 1 - u^2 removes the endpoint singularity
    for (double u = h / 2; u < 1; u += h) {
      const double q = 1 - u * u;
      sum += 2 * u / std::sqrt(2 * (1 - std::pow(q, 4))) * h;
    }
    period = 4 * sum;
  }
  EXPECT_NEAR(qwell::free_frequency(1, b), 2 * boost::math::constants::pi<double>() / period, 1e-6);
  EXPECT_NEAR(qwell::free_frequency(0.0625, b), qwell::free_frequency(1, b) / 2, 1e-14);
}

TEST(AveragedEnergy, CorrectedEnergyEqualsTheNumericalAverageWithinItsStatedError) {
  const double b = beta();
  for (const auto& g : {AveragedEnergyForcing{1.0, 0.1, 0, ForcingPhase::cosine, b},
                        AveragedEnergyForcing{1.1, 0.25, 0, ForcingPhase::cosine, b},
                        AveragedEnergyForcing{1.1, 0.25, 0, ForcingPhase::sine, b},
                        AveragedEnergyForcing{0.9, 0.5, 0, ForcingPhase::cosine, b}}) {
    const Comparison c = compare(g, g.f < 0.2 ? 150 : 60);
    std::cout << "Omega " << g.Omega << " f " << g.f << " phase " << (g.phase == ForcingPhase::sine ? "sin" : "cos")
              << ": largest |E - numerical average| / stated error " << c.corrected << ", for H0 " << c.instantaneous
              << "\n";
    EXPECT_LE(c.corrected, 1) << "Omega " << g.Omega << " f " << g.f;
    // The instantaneous energy carries the whole fast part: it must be much further from the numerical average
    // (and, at f >= 0.25, outside the bound), else the test proves nothing.
    EXPECT_GT(c.instantaneous, 2.5 * c.corrected) << "Omega " << g.Omega << " f " << g.f;
    if (g.f >= 0.25) {
      EXPECT_GT(c.instantaneous, 2) << "Omega " << g.Omega << " f " << g.f;
    }
  }
}

TEST(AveragedEnergy, WrongSignOrConventionFails) {
  const double b = beta();
  AveragedEnergyForcing g{1.1, 0.25, 0, ForcingPhase::cosine, b};
  const double dt = 1e-3;
  const Trajectory x = integrate(g, 40, dt);
  AveragedEnergyForcing swapped = g;
  swapped.phase = ForcingPhase::sine;  // the correction of the other convention on this trajectory
  double worst = 0;
  for (std::size_t i = 0; i < x.t.size(); i += 50) {
    const double H0 = x.p[i] * x.p[i] / 2 + std::pow(x.q[i], 4);
    if (H0 < 0.02) continue;
    const double window = 2 * boost::math::constants::pi<double>() / (qwell::free_frequency(H0, b) + g.Omega);
    const double average = numerical_average(x, i, window, dt);
    if (std::isnan(average)) continue;
    worst = std::max(worst, std::abs(qwell::averaged_energy(swapped, x.t[i], x.q[i], x.p[i]) - average) /
                                qwell::averaged_energy_error(g, H0));
  }
  EXPECT_GT(worst, 2);
}

}  // namespace
