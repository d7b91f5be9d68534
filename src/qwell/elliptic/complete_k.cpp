#include "qwell/elliptic/complete_k.hpp"

#include <stdexcept>

#include "qwell/elliptic/agm.hpp"
#include "qwell/elliptic/theta3.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

Interval complete_k_agm(const Interval& m) {
  Interval one(1);
  Interval complement = one - m;
  if (mpfr_sgn(&complement.backend().data()->left) <= 0)
    throw std::domain_error("complete_k_agm: parameter m must be < 1");
  return pi_interval() / (2 * agm(one, sqrt(complement)));
}

Interval complete_k_inv_sqrt2_gamma() {
  Interval g = gamma_of_rational(1, 4);
  return g * g / (4 * sqrt(pi_interval()));
}

Interval complete_k_inv_sqrt2_theta() {
  Interval q = exp_ball(-pi_interval());
  Interval t = theta3(q);
  return pi_interval() / 2 * t * t;
}

// theta_3(e^-pi)^2 from theta_3(e^(-2^J pi))^2 by J Gauss transformations,
// theta_3(q)^2 = theta_3(q^2)^2 * 2 / (1 + k'), k' the complementary modulus
// of nome q, which descends as k'_(j+1) = 2 sqrt(k'_j) / (1 + k'_j) from
// k'_0 = 1/sqrt2 (DLMF 20.7.12 with theta_4^2 = k' theta_3^2, 22.2.2). Each
// step halves the series' exponent range: sqrt(2^J) times fewer terms, for J
// square roots (no AGM code: mpfr_agm is not called).
Interval complete_k_inv_sqrt2_theta_from_exp_half_pi(const Interval& exp_minus_half_pi) {
  constexpr int kGaussSteps = 3;
  Interval q = exp_minus_half_pi * exp_minus_half_pi;  // e^-pi
  Interval k_prime = 1 / sqrt(Interval(2));
  Interval factor(1);
  for (int j = 0; j < kGaussSteps; ++j) {
    q = q * q;
    factor = factor * 2 / (1 + k_prime);
    k_prime = 2 * sqrt(k_prime) / (1 + k_prime);
  }
  Interval t = theta3(q);
  return pi_interval() / 2 * factor * t * t;
}

Interval complete_k_i_from_inv_sqrt2(const Interval& k_inv_sqrt2) {
  return k_inv_sqrt2 / sqrt(Interval(2));
}

ComplexPair complete_k_sqrt2_modulus(const Interval& k_inv_sqrt2) {
  // k = 1/sqrt2, so k * K(k) = K(1/sqrt2)/sqrt2 and k * K(k') is the same.
  Interval scaled = k_inv_sqrt2 / sqrt(Interval(2));
  return {scaled, -scaled};
}

}  // namespace qwell
