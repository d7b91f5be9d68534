// IntervalCauchySums gives the bits of the MPFI loops it replaces (add_product: mpfi_mul into a scratch,
// then mpfi_add): both ends, zero signs included, for every sign pattern of the ends (positive, negative,
// containing zero, zero ends, points, [0, 0]), at one to eight limbs and several spare-bit counts, k rising
// from 0 as the recurrences call it; out of its reach it declines and leaves the result alone; and whole
// interval Taylor series (with the first variation, about boxes and time intervals) and powers are the
// same bits with and without it. A fixed seed, so a failure reproduces.
#include <gtest/gtest.h>

#include <mpfi.h>
#include <mpfr.h>

#include <random>
#include <string>
#include <vector>

#include "qwell/dynamics/interval_taylor.hpp"
#include "qwell/precision/interval_cauchy_sums.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::Interval;

std::string hex(mpfi_srcptr x) {
  char* s = nullptr;
  mpfr_asprintf(&s, "[%Ra, %Ra]", &x->left, &x->right);
  std::string out = s;
  mpfr_free_str(s);
  return out;
}

bool same_end(mpfr_srcptr a, mpfr_srcptr b) {
  if (mpfr_nan_p(a) || mpfr_nan_p(b)) return false;
  return mpfr_equal_p(a, b) && mpfr_signbit(a) == mpfr_signbit(b) && mpfr_get_prec(a) == mpfr_get_prec(b);
}
bool identical(const Interval& a, const Interval& b) {
  return same_end(&a.backend().data()->left, &b.backend().data()->left) &&
         same_end(&a.backend().data()->right, &b.backend().data()->right);
}

struct RandomIntervals {
  std::mt19937_64 random{20261217};

  // An interval of precision `bits` (0: the current one): sign pattern, width and exponent drawn.
  Interval draw(int spread, mpfr_prec_t bits = 0) {
    qwell::Interval x;
    mpfi_ptr v = x.backend().data();
    if (bits > 0) mpfi_set_prec(v, bits);
    const mpfr_prec_t p = mpfi_get_prec(v);
    mpfr_t a, b;
    mpfr_inits2(p, a, b, static_cast<mpfr_ptr>(nullptr));
    auto number = [&](mpfr_ptr r) {
      const int e = static_cast<int>(random() % static_cast<unsigned>(2 * spread + 1)) - spread;
      if (random() % 3 == 0) {  // a short mantissa: ties and exact products
        mpfr_set_ui(r, 1 + random() % 255, MPFR_RNDN);
      } else {
        mpfr_set_ui(r, 0, MPFR_RNDN);
        for (int i = 0; i < (p + 63) / 64 + 1; ++i) {
          mpfr_mul_2ui(r, r, 64, MPFR_RNDN);
          mpfr_add_ui(r, r, random() | 1, MPFR_RNDN);
        }
      }
      mpfr_mul_2si(r, r, e - mpfr_get_exp(r), MPFR_RNDN);
    };
    const int pattern = static_cast<int>(random() % 9);
    number(a);
    switch (pattern) {
      case 0:  // positive, narrow
      case 1:  // negative, narrow
        mpfr_set(b, a, MPFR_RNDN);
        for (int i = static_cast<int>(random() % 4); i > 0; --i) mpfr_nextabove(b);
        if (pattern == 1) {
          mpfr_neg(a, a, MPFR_RNDN);
          mpfr_neg(b, b, MPFR_RNDN);
          mpfr_swap(a, b);
        }
        break;
      case 2:  // positive, wide
        number(b);
        mpfr_abs(a, a, MPFR_RNDN);
        mpfr_abs(b, b, MPFR_RNDN);
        if (mpfr_cmp(a, b) > 0) mpfr_swap(a, b);
        break;
      case 3:  // contains zero inside
        number(b);
        mpfr_abs(b, b, MPFR_RNDN);
        mpfr_abs(a, a, MPFR_RNDN);
        mpfr_neg(a, a, MPFR_RNDN);
        break;
      case 4:  // [0, x]
        mpfr_abs(b, a, MPFR_RNDN);
        mpfr_set_zero(a, 1);
        break;
      case 5:  // [-x, 0]
        mpfr_abs(a, a, MPFR_RNDN);
        mpfr_neg(a, a, MPFR_RNDN);
        mpfr_set_zero(b, -1);
        break;
      case 6:  // a point
        mpfr_set(b, a, MPFR_RNDN);
        break;
      case 7:  // [0, 0]
        mpfr_set_zero(a, 1);
        mpfr_set_zero(b, -1);
        break;
      default:  // negative, wide
        number(b);
        mpfr_abs(a, a, MPFR_RNDN);
        mpfr_abs(b, b, MPFR_RNDN);
        mpfr_neg(a, a, MPFR_RNDN);
        mpfr_neg(b, b, MPFR_RNDN);
        if (mpfr_cmp(a, b) > 0) mpfr_swap(a, b);
        break;
    }
    mpfi_interv_fr(v, a, b);
    mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
    return x;
  }
};

// Zero at exactly `bits` bits.
Interval zero_at(mpfr_prec_t bits) {
  Interval x;
  mpfi_set_prec(x.backend().data(), bits);
  mpfi_set_si(x.backend().data(), 0);
  return x;
}

// The loops of taylor_series.hpp (add_product: mpfi_mul, mpfi_add), out and scratch at `bits`.
void mpfi_convolve(int k, const std::vector<Interval>& a, const std::vector<Interval>& b, Interval& out, mpfr_prec_t bits) {
  Interval scratch = zero_at(bits);
  out = zero_at(bits);
  for (int i = 0; i <= k; ++i) qwell::add_product(out, a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(k - i)], scratch);
}
void mpfi_square(int k, const std::vector<Interval>& q, Interval& out, mpfr_prec_t bits) {
  Interval scratch = zero_at(bits);
  out = zero_at(bits);
  for (int i = 0; 2 * i < k; ++i) qwell::add_product(out, q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(k - i)], scratch);
  mpfi_mul_ui(out.backend().data(), out.backend().data(), 2);
  if (k % 2 == 0) qwell::add_product(out, q[static_cast<std::size_t>(k / 2)], q[static_cast<std::size_t>(k / 2)], scratch);
}

void check_precision(mpfr_prec_t bits, RandomIntervals& draw, int vectors) {
  qwell::IntervalCauchySums sums;
  for (int round = 0; round < vectors; ++round) {
    const int order = 1 + static_cast<int>(draw.random() % 24);
    const int spread = round % 3 == 0 ? 2 : 40;  // close magnitudes (cancellations) or far apart
    std::vector<Interval> a, b;
    for (int i = 0; i <= order; ++i) {
      a.push_back(draw.draw(spread, bits));
      b.push_back(draw.draw(spread, bits));
    }
    for (int k = 0; k <= order; ++k) {  // rising k, as the recurrences ask
      Interval expected, got = zero_at(bits);
      const Interval scratch = zero_at(bits);
      mpfi_convolve(k, a, b, expected, bits);
      ASSERT_TRUE(sums.convolve(k, a, b, got, scratch)) << bits << " bits";
      ASSERT_TRUE(identical(expected, got)) << "convolution at " << bits << " bits, k = " << k << ": MPFI "
                                            << hex(expected.backend().data()) << ", fixed limbs " << hex(got.backend().data());
      mpfi_square(k, a, expected, bits);
      got = zero_at(bits);
      ASSERT_TRUE(sums.symmetric_square(k, a, got, scratch));
      ASSERT_TRUE(identical(expected, got)) << "square at " << bits << " bits, k = " << k << ": MPFI "
                                            << hex(expected.backend().data()) << ", fixed limbs " << hex(got.backend().data());
    }
  }
}

TEST(IntervalCauchySums, AreMpfiLoopsBitForBit) {
  RandomIntervals draw;
  for (long limbs = 1; limbs <= 8; ++limbs)
    for (const long unused : {0L, 1L, 7L, 40L, 63L}) {
      const mpfr_prec_t bits = 64 * limbs - unused;
      if (bits < 2) continue;
      check_precision(bits, draw, limbs <= 3 ? 60 : 25);
      if (HasFatalFailure()) return;
    }
}

TEST(IntervalCauchySums, DeclineOutsideTheirReach) {
  RandomIntervals draw;
  {  // more than eight limbs
    qwell::PrecisionScope scope(qwell::Precision::of_bits(600));
    qwell::IntervalCauchySums sums;
    const std::vector<Interval> a{draw.draw(3), draw.draw(3)};
    Interval out = 0, scratch = 0;
    const Interval before = out;
    EXPECT_FALSE(sums.convolve(1, a, a, out, scratch));
    EXPECT_TRUE(identical(before, out));
  }
  qwell::PrecisionScope scope(qwell::Precision::of_bits(200));
  qwell::IntervalCauchySums sums;
  std::vector<Interval> a{draw.draw(3), draw.draw(3)};
  Interval out = 0, scratch = 0;
  {  // an operand at another precision
    qwell::PrecisionScope other(qwell::Precision::of_bits(100));
    a[1] = Interval(3);
  }
  EXPECT_NE(mpfi_get_prec(a[1].backend().data()), mpfi_get_prec(a[0].backend().data()));
  EXPECT_FALSE(sums.convolve(1, a, a, out, scratch));
  // an exponent beyond 2^40
  a[1] = Interval(1);
  mpfi_mul_2si(a[1].backend().data(), a[1].backend().data(), 1L << 41);
  EXPECT_FALSE(sums.symmetric_square(1, a, out, scratch));
  // NaN
  mpfr_set_nan(&a[1].backend().data()->right);
  EXPECT_FALSE(sums.convolve(1, a, a, out, scratch));
  // and back in reach: the same vectors, started over at k = 0
  a[1] = Interval(2);
  EXPECT_TRUE(sums.convolve(0, a, a, out, scratch));
  EXPECT_TRUE(sums.convolve(1, a, a, out, scratch));
  Interval expected;
  mpfi_convolve(1, a, a, expected, mpfi_get_prec(out.backend().data()));
  EXPECT_TRUE(identical(expected, out));
}

// Powers s^n (the remainder's [0,h]^n and s^n of the step's polynomials): the bits of n mpfi_mul from 1,
// for every sign pattern, at one to eight limbs; through IntervalSeries::power as the step uses it.
TEST(IntervalCauchySums, PowersAreMpfiLoopsBitForBit) {
  RandomIntervals draw;
  for (const mpfr_prec_t bits : {53, 64, 132, 200, 320, 500}) {  // (of_bits rounds up: 500 stays in 8 limbs)
    qwell::PrecisionScope scope(qwell::Precision::of_bits(bits));
    qwell::IntervalCauchySums sums;
    qwell::IntervalSeries series;
    series.resize(4, false);
    for (int trial = 0; trial < 60; ++trial) {
      const Interval x = draw.draw(trial % 2 == 0 ? 2 : 40);
      for (const int n : {0, 1, 2, 3, 7, 38, 99}) {
        Interval expected(1);
        for (int i = 0; i < n; ++i) expected *= x;
        Interval direct(1);
        ASSERT_TRUE(sums.power(x, n, direct)) << "declined at " << bits << " bits";
        ASSERT_TRUE(identical(expected, direct)) << "x = " << hex(x.backend().data()) << ", n = " << n << " at " << bits << " bits";
        const Interval got = series.power(x, n);
        ASSERT_TRUE(identical(expected, got)) << "x = " << hex(x.backend().data()) << ", n = " << n << " at " << bits
                                              << " bits: MPFI " << hex(expected.backend().data()) << ", fixed limbs "
                                              << hex(got.backend().data());
      }
    }
  }
}

// Whole series, the reference (fixed_limb_sums off: every sum by MPFI) against the default, and their
// Horner sums; the first variation in MPFI on both sides (in doubles it has no Cauchy sums of Intervals).
TEST(IntervalCauchySums, IntervalSeriesAreTheSameBits) {
  for (const long digits : {20L, 30L, 60L, 84L, 120L, 150L, 200L}) {
    for (const auto phase : {qwell::ForcingPhase::cosine, qwell::ForcingPhase::sine}) {
      const auto precision = qwell::Precision::for_digits(digits);
      qwell::PrecisionScope scope(precision);
      const qwell::IntervalForcing forcing{Interval("1.115"), Interval("0.219"), Interval(0), phase};
      Interval t0, q0, p0;
      mpfi_interv_d(t0.backend().data(), 17.25, 17.5);            // a time interval
      mpfi_interv_d(q0.backend().data(), -0.8125, -0.8124999);    // a narrow box
      mpfi_interv_d(p0.backend().data(), -1e-3, 2e-3);            // p containing zero
      const int order = static_cast<int>(static_cast<double>(digits) * 1.2) + 2;
      for (const bool with_variation : {true, false}) {
        qwell::IntervalSeries fast, plain;
        fast.resize(order, with_variation);
        plain.resize(order, with_variation);
        plain.fixed_limb_sums = false;
        fast.variation_in_double_intervals = plain.variation_in_double_intervals = false;
        for (int twice = 0; twice < 2; ++twice) {  // a second expansion reuses the workspace
          fast.compute(forcing, t0, q0, p0);
          plain.compute(forcing, t0, q0, p0);
          const std::string context = std::to_string(digits) + " digits, " +
                                      (phase == qwell::ForcingPhase::cosine ? "cos" : "sin") +
                                      (with_variation ? ", with variation" : "");
          for (int k = 0; k <= order; ++k) {
            const auto i = static_cast<std::size_t>(k);
            ASSERT_TRUE(identical(fast.q[i], plain.q[i])) << "q_" << k << " at " << context;
            ASSERT_TRUE(identical(fast.p[i], plain.p[i])) << "p_" << k << " at " << context;
            if (with_variation)
              for (int c = 0; c < 2; ++c) {
                ASSERT_TRUE(identical(fast.u[c][i], plain.u[c][i])) << "u" << c << "_" << k << " at " << context;
                ASSERT_TRUE(identical(fast.v[c][i], plain.v[c][i])) << "v" << c << "_" << k << " at " << context;
              }
          }
          // Horner's sums of q and p over [0, h] and at points: evaluate_interval_polynomial's bits.
          Interval range, at;
          mpfi_interv_d(range.backend().data(), 0, 0.0625);
          mpfi_interv_d(at.backend().data(), 0.03125, 0.03125);
          for (const Interval* s : {&range, &at})
            for (const int degree : {order - 1, order, 3}) {
              ASSERT_TRUE(identical(fast.polynomial(fast.q, degree, *s), qwell::evaluate_interval_polynomial(plain.q, degree, *s)))
                  << "q's polynomial of degree " << degree << " at " << context;
              ASSERT_TRUE(identical(fast.polynomial(fast.p, degree, *s), qwell::evaluate_interval_polynomial(plain.p, degree, *s)))
                  << "p's polynomial of degree " << degree << " at " << context;
            }
          mpfi_interv_d(q0.backend().data(), 0.25, 0.75);  // then a wide box
        }
      }
    }
  }
}

}  // namespace
