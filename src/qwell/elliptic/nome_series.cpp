#include "qwell/elliptic/nome_series.hpp"

#include <stdexcept>

#include "qwell/elliptic/complex_interval.hpp"
#include "qwell/elliptic/nome.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {
Interval power(const Interval& x, long n) {
  Interval result(1), base = x;
  for (long e = n; e > 0; e >>= 1) {
    if (e & 1) result *= base;
    if (e > 1) base *= base;
  }
  return result;
}
}  // namespace

ComplexCoefficient fourier_coefficient_complex_nome(long n, const Interval& k_inv_sqrt2,
                                                    const Interval& k_i) {
  if (n < 0) throw std::domain_error("fourier coefficient index must be >= 0");
  const Interval half_odd = rational(2 * n + 1, 2);
  ComplexInterval numerator = nome_power_imaginary_modulus(k_inv_sqrt2, k_i, half_odd);
  ComplexInterval q_odd = numerator * numerator;
  ComplexInterval denominator = ComplexInterval{Interval(1), Interval(0)} - q_odd;
  ComplexInterval ratio = numerator / denominator;
  // 2 pi / (K i) = -i 2 pi / K, and -i (x + iy) = y - ix.
  Interval scale = 2 * pi_interval() / k_i;
  return {scale * ratio.im, -scale * ratio.re};
}

Interval fourier_coefficient_sd_series(long n, const Interval& k_inv_sqrt2, const Interval& real_nome) {
  if (n < 0) throw std::domain_error("fourier coefficient index must be >= 0");
  Interval root = sqrt(real_nome);
  Interval q_half_odd = power(root, 2 * n + 1);
  Interval value = 2 * sqrt(Interval(2)) * pi_interval() / k_inv_sqrt2 * q_half_odd /
                   (1 + q_half_odd * q_half_odd);
  return (n % 2 == 0) ? value : Interval(-value);
}

Interval sn_imaginary_modulus(const Interval& u, long terms, const Interval& k_i, const Interval& eta,
                              const std::function<Interval(long)>& coefficient) {
  if (terms < 1) throw std::domain_error("sn_imaginary_modulus: need at least one term");
  const Interval zeta = pi_interval() * u / (2 * k_i);
  Interval sum(0);
  for (long n = 0; n < terms; ++n) sum += coefficient(n) * sin((2 * n + 1) * zeta);
  Interval eta2 = eta * eta;
  Interval bound = 2 * pi_interval() / k_i * power(eta, 2 * terms + 1) / (1 - eta2);
  Real b = boost::multiprecision::upper(bound);
  return sum + from_bounds(Real(-b), b);
}

}  // namespace qwell
