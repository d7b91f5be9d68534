// The slow flow Eq. (10) along the limiting phase trajectory (LPT), the
// contour C = 0 of Eq. (17) through xi = 0.
//
// On the LPT, with s = xi^(1/4), Eq. (17) gives cos nu = c(s) =
// 2 s^2 (s - beta Omega) / (f alpha), and Eq. (10) with J = beta s^3 gives
//   ds/dtau = (f alpha / (6 beta s)) sqrt(1 - c(s)^2)
// on the way up (the LPT leaves xi = 0 at nu = -pi/2). The energy rises until
// |c| = 1, at the root s_max of Eq. (28), and by the symmetry nu -> -nu falls
// back to 0 in the same time: the first beat lasts 2 * int_0^s_max ds / (ds/dtau).
// These are estimates (double-precision tanh-sinh quadrature, Boost.Math, of
// the integrand with its inverse-square-root endpoint transformed away; see
// slow_flow.cpp). Where no estimate can be made (f = f_s, where the beat is
// infinite; values outside double's range) the result is NaN, never a throw.
#pragma once

#include <vector>

namespace qwell {

struct LptSlowFlow {
  double Omega, f, beta, alpha;
  double s_max;  // the root of Eq. (28) where the LPT turns (unclipped)
};

// Time along the LPT from xi = 0 to xi = s^4 (s <= s_max); NaN where it cannot be estimated.
double lpt_time_to(const LptSlowFlow& flow, double s);

// The first slow-flow period of the LPT: xi = 0 -> xi_tilde -> 0 (NaN: not estimated).
double lpt_first_beat_duration(const LptSlowFlow& flow);

// The averaged energy xi(tau) on the LPT at the given times (over repeated
// beats), by inverting lpt_time_to; NaN at every time where the beat is not estimated.
std::vector<double> lpt_energy_at(const LptSlowFlow& flow, const std::vector<double>& times);

// Eq. (10) integrated as an ODE in (s, nu), s = xi^(1/4), from a point of the
// LPT near xi = 0 (Odeint dopri5 with dense output, rtol = atol = 1e-13: an
// estimate) until ds/dtau changes sign: the largest energy it reaches, and how
// far C of Eq. (17) drifts from 0 on the way (its conservation law, Eq. (11)).
struct SlowFlowRun {
  double xi_max = 0;
  double tau_max = 0;     // when it is reached
  double largest_C = 0;   // max |C(nu, xi)| along the run
};
SlowFlowRun integrate_lpt_slow_flow(const LptSlowFlow& flow);

}  // namespace qwell
