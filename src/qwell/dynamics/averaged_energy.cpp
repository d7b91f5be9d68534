#include "qwell/dynamics/averaged_energy.hpp"

#include <boost/math/constants/constants.hpp>

#include <cmath>

namespace qwell {

// Derivation (first order in f). Eq. (2) is q' = p, p' = -4 q^3 + f cos(phi(t)), phi(t) = Omega t + phi0
// (phi0 = phi for cos; the sin forcing of Eq. (4) is cos with phi0 = phi - pi/2). Along it
//   dH0/dt = p p' + 4 q^3 q' = f p cos(phi(t)).                                            (i)
// To zeroth order the motion is the free orbit at energy H0, q = sum_k a_k cos(k theta) (k odd), theta' = omega(H0),
// p = -sum_k k omega a_k sin(k theta). Then
//   p cos(phi) = -sum_k (k omega a_k / 2) [sin(k theta + phi) + sin(k theta - phi)].
// Near the 1:1 resonance (omega ~ Omega) only sin(theta - phi) is slow: it drives the slow flow Eq. (10). Every
// other term is fast, and integrating (i) over them at fixed (H0, omega) gives the fast part of H0,
//   H0_fast = f sum_k (k omega a_k / 2) [cos(k theta + phi) / (k omega + Omega) + (k > 1) cos(k theta - phi) / (k omega - Omega)].
// Keeping k = 1 and writing a_1 cos(theta + phi) = a_1 cos theta cos phi - a_1 sin theta sin phi
// = q cos phi + (p / omega) sin phi (first harmonic of the orbit):
//   H0_fast = f (omega q cos phi + p sin phi) / (2 (omega + Omega)),   E = H0 - H0_fast.
// Checked: dE/dt = f p cos phi - d/dt H0_fast; with q ~ a_1 cos theta, d/dt [omega q cos phi + p sin phi] =
// -(omega + Omega) a_1 omega sin(theta + phi) + O(f), so dE/dt = -f (omega a_1 / 2) sin(theta - phi) + O(f a_3, f^2):
// only the resonant term is left (tests/test_averaged_energy.cpp integrates it and compares with a numerical
// average of H0 over the fast period 2 pi / (omega + Omega)).
// Error: the dropped k = 3 terms have amplitudes f (3 omega a_3 / 2) / (3 omega -+ Omega), and the first-harmonic
// form evaluated on the true q, p carries f omega a_3 (1 + 3) / (2 (omega + Omega)); at omega ~ Omega these add to
// less than 2.2 f |a_3| with |a_3| < 0.046 a_1 and a_1 < A = H0^(1/4) (the lemniscatic cn series, nome e^-pi):
// under 0.1 f H0^(1/4). The second-order terms are of relative size f / (A^3 (omega + Omega)) of the fast part
// (A = H0^(1/4)); averaged_energy_error states both.
// omega(H0): the free period of p^2/2 + q^4 = H0 is 4 int_0^A dq / sqrt(2 (H0 - q^4)) = (2 sqrt2 / A) int_0^1
// dx / sqrt(1 - x^4), so omega = (pi / K) H0^(1/4) with K = K(1/sqrt2), and pi / K = 4 / (3 beta) (Eq. (13)).

double free_frequency(double H0, double beta) { return 4 * std::pow(std::max(H0, 0.0), 0.25) / (3 * beta); }

namespace {
double forcing_phase(const AveragedEnergyForcing& g, double t) {
  const double shift = g.phase == ForcingPhase::sine ? boost::math::constants::half_pi<double>() : 0.0;
  return g.Omega * t + g.phi - shift;
}
}  // namespace

double averaged_energy(const AveragedEnergyForcing& g, double t, double q, double p) {
  const double H0 = p * p / 2 + q * q * q * q;
  const double omega = free_frequency(H0, g.beta);
  const double phase = forcing_phase(g, t);
  return H0 - g.f * (omega * q * std::cos(phase) + p * std::sin(phase)) / (2 * (omega + g.Omega));
}

double averaged_energy_error(const AveragedEnergyForcing& g, double H0) {
  const double omega = free_frequency(H0, g.beta);
  const double amplitude = std::pow(std::max(H0, 1e-12), 0.25);
  const double first = g.f * amplitude;  // the scale of the fast part, f a_1 omega / (2 (omega + Omega)) < f A / 2
  // Second order: the fast part's own relative size, f / (A^3 (omega + Omega)) (forcing over restoring force 4 q^3
  // at the fast frequency), times the first-order scale; constant 1/2 (measured by tests/test_averaged_energy.cpp
  // against numerically averaged trajectories, f <= 0.5).
  return 0.1 * first + 0.5 * first * g.f / (amplitude * amplitude * amplitude * (omega + g.Omega));
}

}  // namespace qwell
