// FixedLimbFloat's products and sums bit for bit MPFR's (mpfr_mul, mpfr_add in MPFR_RNDN, and in
// MPFR_RNDD and MPFR_RNDU, the roundings of an interval's ends) at every limb count and a spread of precisions per limb count: random operands, sparse mantissas (exact ties),
// exponent gaps around the limb and precision boundaries, cancellations to a few ulps and to zero,
// signed zeros. A fixed seed, so a failure reproduces; the operands are printed with it.
#include <gtest/gtest.h>

#include <mpfr.h>

#include <random>
#include <string>
#include <tuple>

#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/fixed_limb_float.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

std::string hex(mpfr_srcptr x) {
  char* s = nullptr;
  mpfr_asprintf(&s, "%Ra", x);
  std::string out = s;
  mpfr_free_str(s);
  return out;
}

bool identical(mpfr_srcptr a, mpfr_srcptr b) {
  if (mpfr_zero_p(a) || mpfr_zero_p(b)) return mpfr_zero_p(a) && mpfr_zero_p(b) && mpfr_signbit(a) == mpfr_signbit(b);
  return mpfr_equal_p(a, b) && mpfr_signbit(a) == mpfr_signbit(b);
}

struct Operands {
  std::mt19937_64 random{20261217};

  // A random regular number of precision p: dense, sparse (a few bits: exact ties), or all ones.
  void draw(mpfr_ptr x, long exponent_spread) {
    const mpfr_prec_t p = mpfr_get_prec(x);
    const int kind = static_cast<int>(random() % 4);
    mpfr_set_ui(x, 0, MPFR_RNDN);
    if (kind == 0 || kind == 1) {  // dense: uniform bits
      do mpfr_urandomb(x, state_);
      while (mpfr_zero_p(x));
      mpfr_mul_2si(x, x, 1 - mpfr_get_exp(x), MPFR_RNDN);  // into [1, 2)
    } else if (kind == 2) {  // sparse: the leading bit and a few others
      mpfr_set_ui(x, 1, MPFR_RNDN);
      const int count = static_cast<int>(random() % 4);
      for (int i = 0; i < count; ++i) {
        const long bit = static_cast<long>(random() % static_cast<unsigned long>(p));
        mpfr_set_prec(one_, 2);
        mpfr_set_ui_2exp(one_, 1, -bit, MPFR_RNDN);
        mpfr_add(x, x, one_, MPFR_RNDN);
      }
      if (mpfr_cmp_ui(x, 2) >= 0) mpfr_set_ui(x, 1, MPFR_RNDN);
    } else {  // 2 - 2^(1-p): every bit set
      mpfr_set_ui(x, 2, MPFR_RNDN);
      mpfr_set_prec(one_, 2);
      mpfr_set_ui_2exp(one_, 1, 1 - p, MPFR_RNDN);
      mpfr_sub(x, x, one_, MPFR_RNDN);
    }
    const long shift = exponent_spread > 0 ? static_cast<long>(random() % static_cast<unsigned long>(2 * exponent_spread + 1)) - exponent_spread : 0;
    mpfr_mul_2si(x, x, shift, MPFR_RNDN);
    if (random() & 1) mpfr_neg(x, x, MPFR_RNDN);
  }
  Operands() {
    mpfr_init2(one_, 2);
    gmp_randinit_default(state_);
    gmp_randseed_ui(state_, 20261217);
  }
  ~Operands() {
    mpfr_clear(one_);
    gmp_randclear(state_);
  }
  Operands(const Operands&) = delete;
  Operands& operator=(const Operands&) = delete;
  gmp_randstate_t state_;
  mpfr_t one_;
};

template <int N, qwell::Rounding R = qwell::Rounding::nearest>
void check_precision(mpfr_prec_t p, Operands& operands, int rounds) {
  constexpr mpfr_rnd_t rnd = R == qwell::Rounding::nearest ? MPFR_RNDN : (R == qwell::Rounding::down ? MPFR_RNDD : MPFR_RNDU);
  const char* mode = R == qwell::Rounding::nearest ? "RNDN" : (R == qwell::Rounding::down ? "RNDD" : "RNDU");
  qwell::FixedLimbArithmetic<N> arithmetic(p);
  using Number = typename qwell::FixedLimbArithmetic<N>::Number;
  mpfr_t a, b, expected, got, tiny;
  mpfr_inits2(p, a, b, expected, got, tiny, static_cast<mpfr_ptr>(nullptr));
  Number x, y, r;
  auto both = [&](const char* what) {
    arithmetic.from_mpfr(x, a);
    arithmetic.from_mpfr(y, b);
    {
      mpfr_mul(expected, a, b, rnd);
      arithmetic.template multiply<R>(r, x, y);
      ASSERT_TRUE(arithmetic.to_mpfr(got, r));
      ASSERT_TRUE(identical(expected, got)) << mode << " " << what << " product at p = " << p << ": " << hex(a) << " * " << hex(b)
                                            << " = " << hex(expected) << ", fixed limbs " << hex(got);
    }
    {
      mpfr_add(expected, a, b, rnd);
      arithmetic.template add<R>(r, x, y);
      ASSERT_TRUE(arithmetic.to_mpfr(got, r));
      ASSERT_TRUE(identical(expected, got)) << mode << " " << what << " sum at p = " << p << ": " << hex(a) << " + " << hex(b)
                                            << " = " << hex(expected) << ", fixed limbs " << hex(got);
      mpfr_add(expected, b, a, rnd);
      arithmetic.template add<R>(r, y, x);
      ASSERT_TRUE(arithmetic.to_mpfr(got, r));
      ASSERT_TRUE(identical(expected, got)) << mode << " " << what << " sum at p = " << p << ": " << hex(b) << " + " << hex(a);
    }
    if (R == qwell::Rounding::nearest) {  // fused as the Cauchy sums use it: acc += a b, acc starting at a
      mpfr_mul(tiny, a, b, MPFR_RNDN);
      mpfr_add(expected, a, tiny, MPFR_RNDN);
      Number acc = x;
      arithmetic.add_product(acc, x, y);
      ASSERT_TRUE(arithmetic.to_mpfr(got, acc));
      ASSERT_TRUE(identical(expected, got)) << what << " a + a b at p = " << p << ": " << hex(a) << ", " << hex(b);
    }
    ASSERT_FALSE(arithmetic.out_of_range);
  };
  for (int round = 0; round < rounds; ++round) {
    // Random operands, exponents within a few limbs of each other.
    operands.draw(a, 3 * 64);
    operands.draw(b, 3 * 64);
    both("random");
    if (::testing::Test::HasFatalFailure()) break;
    // Exponent gaps at the boundaries: 0, 1, 2, limb edges, p - 1 .. p + 2, beyond the buffer.
    operands.draw(a, 0);
    operands.draw(b, 0);
    const long gaps[] = {0, 1, 2, 3, 63, 64, 65, 127, 128, 129, p - 2, p - 1, p, p + 1, p + 2, p + 64, 64 * N + 64, 64 * N + 65, 5 * p};
    const long gap = gaps[static_cast<std::size_t>(round) % (sizeof gaps / sizeof gaps[0])];
    mpfr_mul_2si(b, b, -gap, MPFR_RNDN);
    both("gap");
    if (::testing::Test::HasFatalFailure()) break;
    // Cancellation: b = -(a + k ulp), k small, or exactly -a.
    operands.draw(a, 64);
    mpfr_neg(b, a, MPFR_RNDN);
    const int ulps = static_cast<int>(operands.random() % 5);
    for (int i = 0; i < ulps; ++i) (operands.random() & 1) ? mpfr_nextabove(b) : mpfr_nextbelow(b);
    both("cancellation");
    if (::testing::Test::HasFatalFailure()) break;
    // Half an ulp and a quarter ulp below a: ties and near-ties in the sum.
    operands.draw(a, 0);
    mpfr_set(b, a, MPFR_RNDN);
    mpfr_mul_2si(b, b, -(p + static_cast<long>(operands.random() % 3) - 1), MPFR_RNDN);
    if (operands.random() & 1) mpfr_neg(b, b, MPFR_RNDN);
    both("tie");
    if (::testing::Test::HasFatalFailure()) break;
  }
  // Signed zeros.
  for (int sa = 0; sa < 2; ++sa)
    for (int sb = 0; sb < 2; ++sb) {
      mpfr_set_zero(a, sa ? -1 : 1);
      mpfr_set_zero(b, sb ? -1 : 1);
      both("zeros");
      operands.draw(b, 4);
      both("zero and number");
    }
  mpfr_clears(a, b, expected, got, tiny, static_cast<mpfr_ptr>(nullptr));
}

template <int N>
void check_limbs(int rounds) {
  Operands operands;
  for (const int unused : {0, 1, 2, 5, 31, 62, 63}) {
    const mpfr_prec_t p = 64 * N - unused;
    if (p < 2) continue;
    check_precision<N>(p, operands, rounds);
    if (::testing::Test::HasFatalFailure()) return;
    check_precision<N, qwell::Rounding::down>(p, operands, rounds / 2);
    if (::testing::Test::HasFatalFailure()) return;
    check_precision<N, qwell::Rounding::up>(p, operands, rounds / 2);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(FixedLimbFloat, OneLimbIsMpfr) { check_limbs<1>(3000); }
TEST(FixedLimbFloat, TwoLimbsAreMpfr) { check_limbs<2>(3000); }
TEST(FixedLimbFloat, ThreeLimbsAreMpfr) { check_limbs<3>(2000); }
TEST(FixedLimbFloat, FourLimbsAreMpfr) { check_limbs<4>(2000); }
TEST(FixedLimbFloat, FiveLimbsAreMpfr) { check_limbs<5>(2000); }
TEST(FixedLimbFloat, SixLimbsAreMpfr) { check_limbs<6>(1000); }
TEST(FixedLimbFloat, EightLimbsAreMpfr) { check_limbs<8>(1000); }

// The precision the Fig. 13 pair's lower run uses (68 digits: 226 + 32 guard bits, five limbs).
TEST(FixedLimbFloat, TheLowerRunsPrecisionIsMpfr) {
  Operands operands;
  check_precision<5>(258, operands, 20000);
}

// The integrator's MPFR runs (the reference pair's lower run, with its first variation) by fixed limbs
// and by TaylorSeries<Real>: every number of the trajectory the same bits, at two to six limbs and past
// eight (where the fixed limbs step aside), Eq. (2)'s cos and Eq. (4)'s sin forcing.
TEST(FixedLimbFloat, LowerRunsAreTaylorSeriesBitForBit) {
  for (const long digits : {20L, 39L, 68L, 100L, 160L}) {
    for (const auto phase : {qwell::ForcingPhase::cosine, qwell::ForcingPhase::sine}) {
      qwell::PrecisionScope scope(qwell::bits_for_digits(digits));
      const qwell::Forcing<qwell::Real> forcing{qwell::Real("1.115"), qwell::Real("0.219"), qwell::Real(0), phase};
      qwell::IntegrationOptions options;
      options.digits = digits;
      options.variational = true;
      options.energy_checkpoint = 20;
      const auto fast = qwell::integrate_taylor(forcing, qwell::Real(0), qwell::Real(0), qwell::Real(40), options);
      options.fixed_limbs = false;
      const auto plain = qwell::integrate_taylor(forcing, qwell::Real(0), qwell::Real(0), qwell::Real(40), options);
      const auto context = "at " + std::to_string(digits) + " digits, " + (phase == qwell::ForcingPhase::cosine ? "cos" : "sin");
      EXPECT_EQ(fast.steps, plain.steps) << context;
      EXPECT_EQ(fast.escaped, plain.escaped) << context;
      EXPECT_EQ(fast.log10_variational_growth, plain.log10_variational_growth) << context;
      for (const auto& [name, a, b] : {std::tuple{"t_end", &fast.t_end, &plain.t_end}, std::tuple{"q_end", &fast.q_end, &plain.q_end},
                                       std::tuple{"p_end", &fast.p_end, &plain.p_end},
                                       std::tuple{"max_abs_q", &fast.max_abs_q, &plain.max_abs_q},
                                       std::tuple{"max_energy", &fast.max_energy, &plain.max_energy},
                                       std::tuple{"max_energy_to_checkpoint", &fast.max_energy_to_checkpoint,
                                                  &plain.max_energy_to_checkpoint}})
        EXPECT_TRUE(identical(a->backend().data(), b->backend().data()))
            << name << " " << context << ": " << hex(a->backend().data()) << " vs " << hex(b->backend().data());
    }
  }
}

}  // namespace
