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
// of nome q (DLMF 20.7.12 with theta_4^2 = k' theta_3^2, 22.2.2). Written with
// k'_j = b_j / a_j, a_0 = 1, b_0 = 1/sqrt2, each factor 2/(1 + k'_j) is
// a_j / a_(j+1) for a_(j+1) = (a_j + b_j)/2, b_(j+1) = sqrt(a_j b_j): the
// product telescopes to 1 / a_J. Each step halves the series' exponent range
// (sqrt(2^J) times fewer terms) for one interval square root; the route never
// calls mpfr_agm. J = 5: theta_3(e^-32pi) - 1 ~ 2.5e-44, so the J steps fix
// the first 43 digits and the series, still 15 terms or more from 10^4 digits
// (where its cost matters), every later one.
Interval complete_k_inv_sqrt2_theta_from_exp_half_pi(const Interval& exp_minus_half_pi) {
  constexpr int gauss_steps = 5;
  Interval q = exp_minus_half_pi * exp_minus_half_pi;  // e^-pi
  Interval a(1), b = 1 / sqrt(Interval(2));
  for (int j = 0; j < gauss_steps; ++j) {
    q = q * q;
    Interval next_a = (a + b) / 2;
    b = sqrt(a * b);
    a = next_a;
  }
  Interval t = theta3(q);
  return pi_interval() / 2 * t * t / a;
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
