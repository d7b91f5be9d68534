// The Fourier coefficients of the free orbit by the three routes of (A.5).
#include <gtest/gtest.h>

#include "qwell/model/free_orbit.hpp"
#include "qwell/elliptic/complete_k.hpp"
#include "qwell/elliptic/nome.hpp"
#include "qwell/elliptic/nome_series.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "random_precision.hpp"

namespace qwell {

namespace {
struct Ks {
  Interval k, k_i, q;
};
Ks elliptic_inputs() {
  Interval k = complete_k_agm(rational(1, 2));
  Interval k_i = complete_k_agm(Interval(-1));
  return {k, k_i, nome_inv_sqrt2(k, complete_k_inv_sqrt2_theta())};
}
}  // namespace

TEST(NomeSeries, ComplexAndRealRoutesAgreeForEveryCoefficient) {
  for (long digits : testing::random_digits(50, 1500, 4, 5)) {
    SCOPED_TRACE("digits = " + std::to_string(digits));
    PrecisionScope scope(bits_for_digits(digits));
    const Ks in = elliptic_inputs();
    for (long n = 0; n <= 50; ++n) {
      ComplexCoefficient a = fourier_coefficient_complex_nome(n, in.k, in.k_i);
      Interval b = fourier_coefficient_sd_series(n, in.k, in.q);
      EXPECT_TRUE(overlaps(a.value, b)) << "n = " << n << ": " << lower_string(a.value, 30) << " vs "
                                        << lower_string(b, 30);
      EXPECT_TRUE(boost::multiprecision::zero_in(a.residual)) << "imaginary part of b_" << 2 * n + 1;
      EXPECT_GE(accurate_digits(a.value, digits), digits - 6) << "n = " << n;
      EXPECT_GE(accurate_digits(b, digits), digits - 6) << "n = " << n;
      // The signs alternate: b_1 > 0, b_3 < 0, ...
      EXPECT_EQ(boost::multiprecision::lower(b) > 0, n % 2 == 0) << "n = " << n;
    }
  }
}

TEST(NomeSeries, NomeOfModulusIIsMinusExpMinusPi) {
  PrecisionScope scope(bits_for_digits(200));
  const Ks in = elliptic_inputs();
  ComplexInterval q = nome_power_imaginary_modulus(in.k, in.k_i, Interval(1));
  EXPECT_TRUE(boost::multiprecision::zero_in(q.im));
  EXPECT_TRUE(overlaps(q.re, -exp(-pi_interval())));
  EXPECT_TRUE(overlaps(sqrt(abs(q)), exp(-pi_interval() / 2)));
  EXPECT_GE(accurate_digits(sqrt(abs(q)), 200), 195);
}

TEST(NomeSeries, DftOfTheIntegratedOrbitAgreesToThirtyDigits) {
  const long digits = 60;
  FreeOrbitSpectrum dft = free_orbit_spectrum(digits, 12);
  PrecisionScope scope(bits_for_digits(digits));
  const Ks in = elliptic_inputs();
  for (long n = 0; n < 12; ++n) {
    Interval b = fourier_coefficient_sd_series(n, in.k, in.q);
    EXPECT_GE(agreement_digits(dft.coefficients[static_cast<std::size_t>(n)], b, digits), 30)
        << "b_" << 2 * n + 1 << ": dft " << format_real(dft.coefficients[static_cast<std::size_t>(n)], 40)
        << " series " << lower_string(b, 40);
  }
}

TEST(NomeSeries, SeriesForSnHasAValidTailBound) {
  PrecisionScope scope(bits_for_digits(80));
  const Ks in = elliptic_inputs();
  const Interval eta = exp(-pi_interval() / 2);
  auto coefficient = [&](long n) { return fourier_coefficient_sd_series(n, in.k, in.q); };
  // sn(K(i), i) = 1 and sn(0, i) = 0; with few terms the tail bound must
  // still cover the truth, and with many it must be tight.
  for (long terms : {1L, 3L, 10L, 60L}) {
    Interval at_quarter = sn_imaginary_modulus(in.k_i, terms, in.k_i, eta, coefficient);
    EXPECT_TRUE(boost::multiprecision::in(Real(1), at_quarter)) << terms << " terms";
  }
  EXPECT_GE(accurate_digits(sn_imaginary_modulus(in.k_i, 70, in.k_i, eta, coefficient), 80), 75);
  // Maclaurin: sn(u, k) = u - (1 + k^2) u^3/3! + (1 + 14 k^2 + k^4) u^5/5! - ...,
  // so for k = i, sn(u, i) = u - u^5/10 + O(u^9).
  const Interval u = rational(1, 1000);
  const Interval u5 = u * u * u * u * u;
  Interval residual = sn_imaginary_modulus(u, 70, in.k_i, eta, coefficient) - (u - u5 / 10);
  EXPECT_LT(abs(boost::multiprecision::upper(residual)), Real("1e-25"));
  EXPECT_LT(abs(boost::multiprecision::lower(residual)), Real("1e-25"));
}

}  // namespace qwell
