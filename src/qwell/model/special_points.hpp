// The escape envelope's special points (Sec. 5.3): where the saddle vanishes,
// (Omega_hat, f_hat), and where MM0 and SM coexist, (Omega_star, f_star).
// Each by its closed form and by a certified root of its defining equation.
#pragma once

#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

// Eq. (21): Omega_hat = 3 / (2 beta).
Interval saddle_vanishing_frequency(const Interval& beta);
// Root of xi_s(Omega) = 1 (Eq. (20)), certified.
Interval saddle_vanishing_frequency_root(const Interval& beta, const Precision& precision);

// Eq. (23): f_hat = 1 / alpha.
Interval saddle_vanishing_amplitude(const Interval& alpha);

// Eq. (31): Omega_star = (3/beta) (c/2 - 1/(2c)), c = cbrt(1 + sqrt2).
Interval coexistence_frequency(const Interval& beta);
// Root of f_m0(Omega) = f_s(Omega) (Eqs. (29), (22)), certified.
Interval coexistence_frequency_root(const Interval& beta, const Interval& alpha, const Precision& precision);

// Eq. (32): f_star = (8/alpha) (c/2 - 1/(2c))^3.
Interval coexistence_amplitude(const Interval& alpha);

}  // namespace qwell
