#include <gtest/gtest.h>

#include <random>
#include <string>

#include "qwell/precision/certify.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {
// 0.12345 + s * 10^-60: within 10^-60 of a rounding tie at 4 digits.
Interval near_tie(int s) {
  Interval tiny(1);
  for (int i = 0; i < 60; ++i) tiny /= 10;
  return rational(12345, 100000) + s * tiny;
}
}  // namespace

TEST(Certify, RaisesPrecisionUntilTheRoundingIsDecided) {
  CertifiedValue above = certify([](const Precision&) { return near_tie(+1); }, 4);
  EXPECT_TRUE(above.certified);
  EXPECT_EQ(above.value, "0.1235");
  // 10^-60 below the first working precision: the loop had to go past 200 bits.
  EXPECT_GT(above.bits, 200);
  CertifiedValue below = certify([](const Precision&) { return near_tie(-1); }, 4);
  EXPECT_TRUE(below.certified);
  EXPECT_EQ(below.value, "0.1234");
}

TEST(Certify, AnExactTieIsNeverClaimed) {
  CertifiedValue tie = certify([](const Precision&) { return rational(12345, 100000); }, 4);
  EXPECT_FALSE(tie.certified);
}

TEST(Certify, TheRadiusCoversThePrintedRounding) {
  CertifiedValue third = certify([](const Precision&) { return rational(1, 3); }, 10);
  ASSERT_TRUE(third.certified);
  EXPECT_EQ(third.value, "0.3333333333");
  // |1/3 - 0.3333333333| = 3.3e-11: the radius must cover it but stay within
  // one unit in the last place.
  PrecisionScope scope(200);
  Real r(third.radius);
  EXPECT_GE(r, Real("3.33333333333e-11"));
  EXPECT_LE(r, Real("1e-10"));
}

TEST(DecimalOutput, OnePassRoundingAgreesWithTheTwoPassOne) {
  // Random enclosures of random magnitude and width, positive and negative,
  // including values that round up to a power of ten: the one-pass value is
  // the two-pass value, and its radius is no smaller and at most one unit of
  // its second digit larger.
  std::mt19937_64 rng(5000);
  std::uniform_int_distribution<int> exponent(-40, 40), digits(1, 80), width_bits(8, 60), coin(0, 3);
  int decided = 0;
  for (int i = 0; i < 400; ++i) {
    const long n = digits(rng);
    PrecisionScope scope(bits_for_digits(n + 30));
    Interval x = sqrt(Interval(2 + i)) * pow(Interval(10), exponent(rng));
    if (coin(rng) == 0) x = Interval(1) - pow(Interval(10), Interval(-n - 2));  // 0.99..9: rounds to 1
    if (coin(rng) == 0) x = -x;
    Interval w = abs(x) * pow(Interval(2), Interval(-(n * 10) / 3 - width_bits(rng)));
    x = x + hull(-w, w);
    const auto two_pass = round_to_digits(x, n);
    const auto one_pass = round_with_radius(x, n);
    ASSERT_EQ(two_pass.has_value(), one_pass.has_value()) << i;
    if (!two_pass) continue;
    ++decided;
    EXPECT_EQ(*two_pass, one_pass->value) << i;
    const std::string r = radius_string(x, *two_pass);
    PrecisionScope wide(bits_for_digits(n + 60));
    const Real r2(r), r1(one_pass->radius);
    EXPECT_GE(r1, r2) << i << ": " << one_pass->radius << " vs " << r;
    EXPECT_LE(r1, r2 * Real("1.11") + Real("1e-300")) << i << ": " << one_pass->radius << " vs " << r;
  }
  EXPECT_GT(decided, 200);
}

}  // namespace qwell
