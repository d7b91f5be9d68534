#include <gtest/gtest.h>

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
  CertifiedValue above = certify([] { return near_tie(+1); }, 4);
  EXPECT_TRUE(above.certified);
  EXPECT_EQ(above.value, "0.1235");
  // 10^-60 below the first working precision: the loop had to go past 200 bits.
  EXPECT_GT(above.bits, 200);
  CertifiedValue below = certify([] { return near_tie(-1); }, 4);
  EXPECT_TRUE(below.certified);
  EXPECT_EQ(below.value, "0.1234");
}

TEST(Certify, AnExactTieIsNeverClaimed) {
  CertifiedValue tie = certify([] { return rational(12345, 100000); }, 4);
  EXPECT_FALSE(tie.certified);
}

TEST(Certify, TheRadiusCoversThePrintedRounding) {
  CertifiedValue third = certify([] { return rational(1, 3); }, 10);
  ASSERT_TRUE(third.certified);
  EXPECT_EQ(third.value, "0.3333333333");
  // |1/3 - 0.3333333333| = 3.3e-11: the radius must cover it but stay within
  // one unit in the last place.
  PrecisionScope scope(200);
  Real r(third.radius);
  EXPECT_GE(r, Real("3.33333333333e-11"));
  EXPECT_LE(r, Real("1e-10"));
}

}  // namespace qwell
