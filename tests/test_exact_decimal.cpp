#include <gtest/gtest.h>

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

TEST(ExactDecimal, KeepsTheTypedValueExactly) {
  auto d = ExactDecimal::parse("1.184");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->rational_string(), "148/125");
  EXPECT_EQ(d->significant_digits(), 4);
  EXPECT_EQ(ExactDecimal::parse("-0.2500")->rational_string(), "-1/4");
  EXPECT_EQ(ExactDecimal::parse("-0.2500")->significant_digits(), 4);
  EXPECT_EQ(ExactDecimal::parse("12e-3")->rational_string(), "3/250");
  EXPECT_EQ(ExactDecimal::parse("+7E2")->rational_string(), "700");
  EXPECT_EQ(ExactDecimal::parse(".5")->rational_string(), "1/2");
  EXPECT_EQ(ExactDecimal::parse("0")->rational_string(), "0");
}

TEST(ExactDecimal, EnclosesTheDecimalNotTheNearestDouble) {
  PrecisionScope scope(300);
  Interval x = ExactDecimal::parse("0.1")->to_interval();
  // The double nearest 0.1 lies outside a 300-bit enclosure of 1/10.
  EXPECT_FALSE(boost::multiprecision::in(Real(0.1), x));
  EXPECT_TRUE(overlaps(x, rational(1, 10)));
  EXPECT_LT(boost::multiprecision::width(x), Real("1e-85"));
}

TEST(ExactDecimal, RejectsWhatIsNotADecimal) {
  for (const char* bad : {"", "abc", "1e", "1.2.3", "inf", "nan", "0x1p3", "--1", "1e+", "1,5", " 1", "1 ",
                          "e5", ".", "1e100001"}) {
    EXPECT_FALSE(ExactDecimal::parse(bad)) << "accepted '" << bad << "'";
  }
}

TEST(DecimalOutput, FormatsPlainAndScientific) {
  PrecisionScope scope(200);
  EXPECT_EQ(*round_to_digits(rational(1, 8), 3), "0.125");
  EXPECT_EQ(*round_to_digits(rational(-1, 3), 5), "-0.33333");
  EXPECT_EQ(*round_to_digits(rational(12345, 1), 3), "1.23e4");
  EXPECT_EQ(*round_to_digits(rational(1, 3000000), 2), "3.3e-7");
  EXPECT_EQ(*round_to_digits(Interval(0), 5), "0");
  EXPECT_EQ(*round_to_digits(rational(7, 1), 1), "7");
}

}  // namespace qwell
