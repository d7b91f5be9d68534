// K by every route, at random precisions: the enclosures must overlap (they
// enclose one number) and be tight (each pins down about the working digits).
#include <gtest/gtest.h>

#include "qwell/elliptic/agm.hpp"
#include "qwell/elliptic/complete_k.hpp"
#include "qwell/elliptic/theta3.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "random_precision.hpp"

namespace qwell {

namespace {
void expect_overlap_and_tight(const Interval& a, const Interval& b, long digits, const char* what) {
  EXPECT_TRUE(overlaps(a, b)) << what << " at " << digits << " digits:\n  " << lower_string(a, 30) << " .. "
                              << upper_string(a, 30) << "\n  " << lower_string(b, 30) << " .. "
                              << upper_string(b, 30);
  EXPECT_GE(accurate_digits(a, digits), digits - 2) << what << " (first) at " << digits << " digits";
  EXPECT_GE(accurate_digits(b, digits), digits - 2) << what << " (second) at " << digits << " digits";
}
}  // namespace

TEST(CompleteK, AllRoutesToKOfInverseSqrt2AgreeAtRandomPrecisions) {
  for (long digits : testing::random_digits(50, 2000, 6, 20261213)) {
    SCOPED_TRACE("digits = " + std::to_string(digits));
    PrecisionScope scope(bits_for_digits(digits));
    const Interval by_agm = complete_k_agm(rational(1, 2));
    expect_overlap_and_tight(by_agm, complete_k_inv_sqrt2_gamma(), digits, "AGM vs Gamma");
    expect_overlap_and_tight(by_agm, complete_k_inv_sqrt2_theta(), digits, "AGM vs theta");
  }
}

TEST(CompleteK, KOfImaginaryUnitByAgmAndByTransformation) {
  for (long digits : testing::random_digits(50, 2000, 6, 7)) {
    SCOPED_TRACE("digits = " + std::to_string(digits));
    PrecisionScope scope(bits_for_digits(digits));
    expect_overlap_and_tight(complete_k_agm(Interval(-1)),
                             complete_k_i_from_inv_sqrt2(complete_k_inv_sqrt2_theta()), digits,
                             "AGM(1, sqrt2) vs theta / sqrt2");
  }
}

// theta_3 is increasing in q: the enclosure over a wide nome must contain
// theta_3 at both ends (computed alone, at twice the precision), and be no
// wider than their gap plus rounding.
TEST(Theta3, EnclosureOverAWideNomeContainsBothEnds) {
  for (long bits : {64L, 200L, 3000L}) {
    SCOPED_TRACE("bits = " + std::to_string(bits));
    PrecisionScope scope(bits);
    const Interval low = rational(3, 10), high = rational(3, 10) + rational(1, 1000000);
    const Interval q = boost::multiprecision::hull(low, high);
    const Interval t = theta3(q);
    PrecisionScope finer(2 * bits);
    const Interval at_low = theta3(Interval(boost::multiprecision::lower(low)));
    const Interval at_high = theta3(Interval(boost::multiprecision::upper(high)));
    EXPECT_LE(boost::multiprecision::lower(t), boost::multiprecision::lower(at_low));
    EXPECT_GE(boost::multiprecision::upper(t), boost::multiprecision::upper(at_high));
    const Real gap = boost::multiprecision::upper(at_high) - boost::multiprecision::lower(at_low);
    EXPECT_LE(boost::multiprecision::width(t), 2 * gap);
  }
}

TEST(Agm, BallAndBracketIterationEncloseTheSameMean) {
  for (long digits : testing::random_digits(20, 3000, 8, 99)) {
    SCOPED_TRACE("digits = " + std::to_string(digits));
    PrecisionScope scope(bits_for_digits(digits));
    for (auto [a, b] : {std::pair{1L, 2L}, std::pair{3L, 7L}, std::pair{10L, 1L}}) {
      const Interval x = rational(a), y = sqrt(rational(b));
      expect_overlap_and_tight(agm(x, y), agm_bracket(x, y), digits, "agm vs agm_bracket");
    }
  }
}

TEST(Agm, RejectsNonPositiveArguments) {
  PrecisionScope scope(100);
  EXPECT_THROW(agm(Interval(0), Interval(1)), std::domain_error);
  EXPECT_THROW(agm_bracket(Interval(-1), Interval(1)), std::domain_error);
  EXPECT_THROW(complete_k_agm(Interval(1)), std::domain_error);
}

// Published values, typed from their sources.
TEST(CompleteK, MatchesTheLemniscateConstantOfOeisA062539) {
  // OEIS A062539, the lemniscate constant varpi = 2.62205755429211981046...;
  // K(i) = varpi / 2.
  PrecisionScope scope(bits_for_digits(60));
  const Interval varpi = 2 * complete_k_agm(Interval(-1));
  EXPECT_EQ(*round_to_digits(varpi, 50), "2.6220575542921198104648395898911194136827549514316");
}

TEST(CompleteK, MatchesGausssConstantOfOeisA014549) {
  // OEIS A014549, Gauss's constant G = 1/AGM(1, sqrt2) = 0.83462684167407318628...
  // G = 2 K(i) / pi = sqrt2 K(1/sqrt2) / pi; K here by the Gamma route.
  PrecisionScope scope(bits_for_digits(60));
  const Interval gauss = 2 * complete_k_inv_sqrt2_gamma() / (sqrt(Interval(2)) * pi_interval());
  EXPECT_EQ(*round_to_digits(gauss, 40), "0.8346268416740731862814297327990468089940");
}

}  // namespace qwell
