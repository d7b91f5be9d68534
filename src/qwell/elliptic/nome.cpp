#include "qwell/elliptic/nome.hpp"

#include "qwell/elliptic/complete_k.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

ComplexInterval period_ratio_imaginary_modulus(const Interval& k_inv_sqrt2, const Interval& k_i) {
  ComplexPair kp = complete_k_sqrt2_modulus(k_inv_sqrt2);
  return ComplexInterval{kp.re, kp.im} / k_i;
}

ComplexInterval nome_power_imaginary_modulus(const Interval& k_inv_sqrt2, const Interval& k_i,
                                             const Interval& s) {
  ComplexInterval ratio = period_ratio_imaginary_modulus(k_inv_sqrt2, k_i);
  Interval scale = -s * pi_interval();
  return exp(scale * ratio);
}

Interval nome_inv_sqrt2(const Interval& k_inv_sqrt2, const Interval& k_prime_inv_sqrt2) {
  return exp_ball(-pi_interval() * k_prime_inv_sqrt2 / k_inv_sqrt2);
}

}  // namespace qwell
