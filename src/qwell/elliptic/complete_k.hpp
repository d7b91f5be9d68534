// The complete elliptic integral of the first kind, K, at the moduli the paper
// uses: k = 1/sqrt2 (Eq. (12), (13)) and k = i, i.e. parameter m = k^2 = -1
// (Eq. (16)), plus the complementary K'(i) = K(sqrt2) needed for the nome (A.5).
// Naming: functions take or name the modulus k, as the paper does.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// K(m) = pi / (2 AGM(1, sqrt(1 - m))) for parameter m < 1, enclosed.
Interval complete_k_agm(const Interval& m);

// K(1/sqrt2) = Gamma(1/4)^2 / (4 sqrt(pi)), enclosed via mpfr_gamma rounded
// down and up. Costs tens of seconds beyond 10^4 digits.
Interval complete_k_inv_sqrt2_gamma();

// K(1/sqrt2) = (pi/2) theta_3(e^-pi)^2, enclosed (tail bound in theta3).
Interval complete_k_inv_sqrt2_theta();
// The same from an enclosure of exp(-pi/2) (shared with eta = exp(-pi/2)):
// the nome e^-pi is its square, one multiplication instead of an exponential;
// from 10^4 digits the series is summed at e^-32pi after five Gauss
// transformations (a sixth of the terms; see complete_k.cpp).
Interval complete_k_inv_sqrt2_theta_from_exp_half_pi(const Interval& exp_minus_half_pi);

// K(i) = K(1/sqrt2) / sqrt2 (imaginary-modulus transformation, DLMF 19.7.2).
Interval complete_k_i_from_inv_sqrt2(const Interval& k_inv_sqrt2);

// Real and imaginary parts of K'(i) = K(sqrt2) by DLMF 19.7.3,
// K(1/k) = k (K(k) - i K(k')), with k = k' = 1/sqrt2. The sign of the imaginary
// part is the branch for which sn(u, i) ~ u at u = 0, i.e. alpha > 0.
struct ComplexPair {
  Interval re, im;
};
ComplexPair complete_k_sqrt2_modulus(const Interval& k_inv_sqrt2);

// Estimates (not certified): Boost.Math at fixed 110-digit precision, good to
// about 100 digits. K(1/sqrt2) by ellint_1, K(i) by Carlson's R_F(0, 2, 1).
Real complete_k_inv_sqrt2_boost_estimate();
Real complete_k_i_boost_estimate();
constexpr long kBoostEstimateDigits = 100;

}  // namespace qwell
