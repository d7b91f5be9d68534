// First-principles route to the free orbit, using no elliptic-function theory:
// integrate q'' = -4 q^3 (Eq. (2) with f = 0) from q = 0, p = sqrt2 (energy
// xi = 1) with a high-order Taylor method in MPFR, find the period from the
// turning point p = 0 (a quarter period by symmetry), then take the
// trapezoidal-rule DFT of M equally spaced samples over one period. For an
// analytic periodic function the trapezoidal DFT converges exponentially: the
// aliasing error of b_k is of the size of b_(M-k).
//
// The result is an estimate (rounding and truncation are controlled but not
// bounded rigorously); qwell reports how many digits it agrees with the
// certified routes to.
#pragma once

#include <vector>

#include "qwell/precision/types.hpp"

namespace qwell {

struct FreeOrbitSpectrum {
  Real period;                    // T at xi = 1; omega(1) = 2 pi / T
  std::vector<Real> coefficients; // coefficients[n] = b_(2n+1)
  Real largest_other;             // max |coefficient| of the mean, cos(k theta) and even sin(k theta), k <= 2 harmonics
  long digits = 0;                // working digits of the computation
};

// `harmonics` coefficients b_1, b_3, ..., at about `digits` digits.
FreeOrbitSpectrum free_orbit_spectrum(long digits, long harmonics);

// Above this many digits the route is not run (its cost grows quickly).
constexpr long kFreeOrbitMaxDigits = 60;

}  // namespace qwell
