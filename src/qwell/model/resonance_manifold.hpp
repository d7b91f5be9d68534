// The resonance manifold C(nu, xi) (Eq. (17)), its stationary points
// (Eq. (18)) and the limiting phase trajectory (LPT), its zero level through
// xi = 0 (Sec. 3-4).
//
// With s = xi^(1/4), C = s^4 - (f alpha / 2) s cos(nu) - Omega beta s^3, so
// away from s = 0 the LPT is s^3 - beta Omega s^2 = (f alpha / 2) cos(nu):
// starting at s = 0 (cos nu = 0) it runs while |cos nu| <= 1 and ends where
// cos nu reaches -1 (nu = pi, below the saddle: MMpi) or +1 (nu = 0: MM0).
#pragma once

#include <vector>

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// Eq. (17): C(nu, xi) = xi - (f/2) a_1(xi) cos(nu) - Omega J(xi).
Interval resonance_manifold(const Interval& nu, const Interval& xi, const Interval& Omega, const Interval& f,
                            const WellParameters& w);

// dC/dxi = 1 - (f/2) a_1'(xi) cos(nu) - Omega J'(xi), for xi > 0.
Interval resonance_manifold_dxi(const Interval& nu, const Interval& xi, const Interval& Omega,
                                const Interval& f, const WellParameters& w);

struct StationaryPoint {
  bool at_pi = false;  // on the line nu = pi (else nu = 0)
  Interval xi;
  bool saddle = false;  // det of the Hessian < 0
};

// Eq. (18) on nu = 0 and nu = pi, for 0 < xi <= 1: with s = xi^(1/4),
// s^3 - (3/4) beta Omega s^2 -+ f alpha / 8 = 0. Certified roots; the
// classification is decided by interval signs.
std::vector<StationaryPoint> stationary_points(const Interval& Omega, const Interval& f, const WellParameters& w);

struct PhasePoint {
  Interval nu;  // in [0, pi]; the LPT is symmetric in nu -> -nu
  Interval xi;
};

// The LPT sampled at `samples` + 1 points equally spaced in s = xi^(1/4) from
// 0 to the LPT's end (not clipped at the well's edge).
std::vector<PhasePoint> limiting_phase_trajectory(const Interval& Omega, const Interval& f, int samples,
                                                  const WellParameters& w);

}  // namespace qwell
