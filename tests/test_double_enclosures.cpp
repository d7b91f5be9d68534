// The two parts of a validated step computed in DoubleInterval (interval_taylor.hpp) enclose what they
// must: the Jacobian of the Taylor polynomial over a box holds the Jacobian at points of the box
// (computed at 200 digits, by MPFI, about each point), and the a priori enclosure's remainder coefficient
// x_n(W, t + [0, h]) holds x_n at points of W and times of the step. Plus the outward rounding itself:
// one ulp out of round-to-nearest, at zero, subnormals, overflow; and cos, sin over an interval.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "qwell/dynamics/interval_taylor.hpp"
#include "qwell/precision/double_interval.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::Interval;

bool contains(const Interval& outer, const Interval& inner) {
  return qwell::lower_end(outer) <= qwell::lower_end(inner) && qwell::upper_end(inner) <= qwell::upper_end(outer);
}

Interval between(double lo, double hi) {
  Interval x;
  mpfi_interv_d(x.backend().data(), lo, hi);
  return x;
}

TEST(DoubleInterval, RoundsOutwardByOneUlp) {
  using qwell::DoubleInterval;
  EXPECT_EQ(qwell::next_down(1.0), std::nextafter(1.0, 0.0));
  EXPECT_EQ(qwell::next_up(1.0), std::nextafter(1.0, 2.0));
  EXPECT_EQ(qwell::next_down(-1.0), std::nextafter(-1.0, -2.0));
  EXPECT_EQ(qwell::next_down(0.0), -std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(qwell::next_up(-0.0), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(qwell::next_down(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::max());
  EXPECT_EQ(qwell::next_down(-std::numeric_limits<double>::infinity()), -std::numeric_limits<double>::infinity());
  // Each operation holds the exact result (MPFI at 200 bits) on operands whose results are inexact.
  {
    qwell::PrecisionScope exact(qwell::Precision::of_bits(200));
    const DoubleInterval a{1 + 0x1p-30, 1 + 0x1p-29}, b{-3 - 0x1p-40, 0x1p-60}, tiny = DoubleInterval::point(0x1p-60);
    const Interval A = between(a.lo, a.hi), B = between(b.lo, b.hi), T = between(tiny.lo, tiny.hi);
    const DoubleInterval sum = a + tiny, product = a * a, mixed = a * b, scaled = a * 3.0, quotient = a / 7;
    EXPECT_TRUE(contains(between(sum.lo, sum.hi), A + T));
    EXPECT_TRUE(contains(between(product.lo, product.hi), A * A));
    EXPECT_TRUE(contains(between(mixed.lo, mixed.hi), A * B));
    EXPECT_TRUE(contains(between(scaled.lo, scaled.hi), A * 3));
    EXPECT_TRUE(contains(between(quotient.lo, quotient.hi), A / 7));
  }
  // 1/3 in doubles holds 1/3; a product that overflows reports it.
  const DoubleInterval third = DoubleInterval::point(1.0) / 3;
  qwell::PrecisionScope scope(qwell::Precision::for_digits(40));
  EXPECT_TRUE(contains(between(third.lo, third.hi), Interval(1) / 3));
  const DoubleInterval big = DoubleInterval::point(1e300);
  EXPECT_FALSE((big * big).finite());
  EXPECT_TRUE((DoubleInterval::point(1e-300) * DoubleInterval::point(1e-300)).finite());
  EXPECT_LT((DoubleInterval::point(1e-300) * DoubleInterval::point(1e-300)).lo, 0);  // 0 is not the lower end
}

// cos and sin over a double interval hold the 200-digit values at its ends and inside it, across a
// maximum of cos (0) and of sin (pi / 2).
TEST(DoubleInterval, CosAndSinHoldTheirPoints) {
  using qwell::DoubleInterval;
  qwell::PrecisionScope exact(qwell::Precision::of_bits(200));
  for (const DoubleInterval x : {DoubleInterval{1.0, 1.0 + 0x1p-40}, DoubleInterval{-0.25, 0.5}, DoubleInterval{1.5, 1.625},
                                 DoubleInterval::point(1820.5)}) {
    const DoubleInterval c = cos(x), s = sin(x);
    for (const double point : {x.lo, x.hi, (x.lo + x.hi) / 2, 0.0, 1.5707963267948966}) {
      if (point < x.lo || point > x.hi) continue;
      const Interval at = between(point, point);
      EXPECT_TRUE(contains(between(c.lo, c.hi), cos(at))) << "cos at " << point;
      EXPECT_TRUE(contains(between(s.lo, s.hi), sin(at))) << "sin at " << point;
    }
  }
}

// A box about a point of Fig. 13's trajectory's range, a time interval, both forcings.
struct Case {
  double q_lo, q_hi, p_lo, p_hi, t;
  qwell::ForcingPhase phase;
};
const Case kCases[] = {{-0.8125, -0.8124, 0.31, 0.3101, 17.25, qwell::ForcingPhase::cosine},
                       {0.25, 0.25001, -1e-3, 2e-3, 1820.0, qwell::ForcingPhase::cosine},
                       {0.9, 0.90001, 0.05, 0.05001, 3.5, qwell::ForcingPhase::sine}};

TEST(DoubleEnclosures, TheJacobianOverTheBoxHoldsItsPoints) {
  for (const Case& c : kCases) {
    const long digits = 30;
    const int order = 38;
    qwell::PrecisionScope scope(qwell::Precision::for_digits(digits));
    const qwell::IntervalForcing forcing{Interval("1.115"), Interval("0.219"), Interval(0), c.phase};
    qwell::IntervalSeries box;
    box.resize(order, true);
    box.compute(forcing, Interval(c.t), between(c.q_lo, c.q_hi), between(c.p_lo, c.p_hi));
    const Interval h("0.0625");
    const qwell::IntervalMatrix2 J = box.polynomial_jacobian(h, order - 1);
    for (int i = 0; i <= 4; ++i) {
      const double q = c.q_lo + (c.q_hi - c.q_lo) * i / 4, p = c.p_lo + (c.p_hi - c.p_lo) * (4 - i) / 4;
      qwell::PrecisionScope fine(qwell::Precision::for_digits(200));
      const qwell::IntervalForcing exact{Interval("1.115"), Interval("0.219"), Interval(0), c.phase};
      qwell::IntervalSeries at_point;
      at_point.resize(order, true);
      at_point.variation_in_double_intervals = false;  // MPFI at 200 digits about the point
      at_point.compute(exact, Interval(c.t), Interval(q), Interval(p));
      const qwell::IntervalMatrix2 J_point = at_point.polynomial_jacobian(Interval("0.0625"), order - 1);
      for (std::size_t e = 0; e < 4; ++e)
        EXPECT_TRUE(contains(J[e], J_point[e])) << "entry " << e << " at q = " << q << ", p = " << p << ", t = " << c.t;
    }
  }
}

TEST(DoubleEnclosures, TheRemainderCoefficientHoldsItsPoints) {
  for (const Case& c : kCases) {
    const int order = 38;
    qwell::PrecisionScope scope(qwell::Precision::for_digits(30));
    const qwell::IntervalForcing forcing{Interval("1.115"), Interval("0.219"), Interval(0), c.phase};
    qwell::IntervalSeries box;
    box.resize(order, true);
    const Interval t(c.t);
    box.compute(forcing, t, between(c.q_lo, c.q_hi), between(c.p_lo, c.p_hi));
    qwell::AprioriHistory history;
    const auto apriori = qwell::a_priori_enclosure(forcing, t, box, qwell::Real("0.0625"), {}, history);
    ASSERT_TRUE(apriori);
    const double h = qwell::upper_end(apriori->h).convert_to<double>();
    const double W[2][2] = {{qwell::lower_end(apriori->enclosure[0]).convert_to<double>(), qwell::upper_end(apriori->enclosure[0]).convert_to<double>()},
                            {qwell::lower_end(apriori->enclosure[1]).convert_to<double>(), qwell::upper_end(apriori->enclosure[1]).convert_to<double>()}};
    for (int i = 0; i <= 4; ++i) {
      const double q = W[0][0] + (W[0][1] - W[0][0]) * i / 4, p = W[1][0] + (W[1][1] - W[1][0]) * ((i * 3) % 5) / 4;
      const double tau = c.t + h * ((i * 2) % 5) / 4;
      qwell::PrecisionScope fine(qwell::Precision::for_digits(200));
      const qwell::IntervalForcing exact{Interval("1.115"), Interval("0.219"), Interval(0), c.phase};
      qwell::IntervalSeries at_point;
      at_point.resize(order, false);
      at_point.compute(exact, Interval(tau), Interval(q), Interval(p));
      const auto n = static_cast<std::size_t>(order);
      EXPECT_TRUE(contains(apriori->remainder_coefficient[0], at_point.q[n])) << "q_n at q = " << q << ", p = " << p << ", t = " << tau;
      EXPECT_TRUE(contains(apriori->remainder_coefficient[1], at_point.p[n])) << "p_n at q = " << q << ", p = " << p << ", t = " << tau;
    }
  }
}

// Narrow boxes and point times: the doubles' x_n holds the 200-digit x_n and is nearly as narrow.
TEST(DoubleEnclosures, TheRemainderCoefficientInDoublesIsTight) {
  for (const Case& c : kCases) {
    const int order = 38;
    qwell::PrecisionScope scope(qwell::Precision::for_digits(30));
    const qwell::IntervalForcing forcing{Interval("1.115"), Interval("0.219"), Interval(0), c.phase};
    const qwell::IntervalVector2 W{between(c.q_lo, c.q_lo), between(c.p_lo, c.p_lo)};
    const auto x = qwell::remainder_coefficient_in_doubles(forcing, Interval(c.t), W, order);
    ASSERT_TRUE(x);
    qwell::PrecisionScope fine(qwell::Precision::for_digits(200));
    const qwell::IntervalForcing exact{Interval("1.115"), Interval("0.219"), Interval(0), c.phase};
    qwell::IntervalSeries at_point;
    at_point.resize(order, false);
    at_point.compute(exact, Interval(c.t), Interval(c.q_lo), Interval(c.p_lo));
    const auto n = static_cast<std::size_t>(order);
    for (std::size_t i = 0; i < 2; ++i) {
      const Interval& exact_n = i == 0 ? at_point.q[n] : at_point.p[n];
      EXPECT_TRUE(contains((*x)[i], exact_n)) << "component " << i << " at t = " << c.t;
      const double width = (qwell::upper_end((*x)[i]) - qwell::lower_end((*x)[i])).convert_to<double>();
      EXPECT_LT(width, 1e-9 * std::abs(qwell::upper_end(exact_n).convert_to<double>())) << "component " << i;
    }
  }
  // Past a double's range: nothing (the caller then uses MPFI).
  qwell::PrecisionScope scope(qwell::Precision::for_digits(30));
  const qwell::IntervalForcing forcing{Interval("1.115"), Interval("0.219"), Interval(0), qwell::ForcingPhase::cosine};
  EXPECT_FALSE(qwell::remainder_coefficient_in_doubles(forcing, Interval(0), {between(1e100, 1e100), Interval(0)}, 38));
}

}  // namespace
