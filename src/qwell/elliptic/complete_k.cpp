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

Interval complete_k_inv_sqrt2_theta_from_exp_half_pi(const Interval& exp_minus_half_pi) {
  Interval t = theta3(exp_minus_half_pi * exp_minus_half_pi);
  return pi_interval() / 2 * t * t;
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
