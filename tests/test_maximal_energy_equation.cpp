// Eq. (28)'s one implementation (maximal_energy_equation.hpp) against exact
// rational arithmetic (GMP mpq, no interval code): at random exact points, in
// both number types it is instantiated with (Boost's Interval and the first
// pass's SmallInterval), g(s) and g'(s) enclose the exact values within a few
// units of the last bit; and SmallInterval's arithmetic gives the bits MPFI
// gives Boost's Interval at the same precision.
#include <gmp.h>
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "qwell/model/maximal_energy_equation.hpp"
#include "qwell/precision/small_interval.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::Interval;
using qwell::SmallInterval;

// A random rational n / 2^k as mpq and as an exact Interval at `bits` (n fits in 40 bits).
struct Exact {
  mpq_t q;
  Interval x;
};
Exact random_dyadic(std::mt19937_64& g, long bits, bool positive) {
  std::uniform_int_distribution<long> n_of(positive ? 1 : -(1L << 40), 1L << 40);
  const long n = n_of(g);
  Exact e;
  mpq_init(e.q);
  mpq_set_si(e.q, n, 1);
  mpq_div_2exp(e.q, e.q, 38);
  mpfi_set_prec(e.x.backend().data(), bits);
  mpfi_set_q(e.x.backend().data(), e.q);  // exact: 40 bits fit
  return e;
}

bool contains(mpfi_srcptr x, const mpq_t v) {
  return mpfr_cmp_q(&x->left, v) <= 0 && mpfr_cmp_q(&x->right, v) >= 0;
}

// width(x) <= 2^(e - bits + slack) with e the exponent of the upper end's magnitude.
bool narrow(mpfi_srcptr x, long bits, long slack) {
  mpfr_t w;
  mpfr_init2(w, 64);
  mpfi_diam_abs(w, x);
  const long scale = std::max(mpfr_get_exp(&x->left), mpfr_get_exp(&x->right));
  const bool ok = mpfr_zero_p(w) || mpfr_get_exp(w) <= scale - bits + slack;
  mpfr_clear(w);
  return ok;
}

}  // namespace

TEST(MaximalEnergyEquation, EnclosesTheExactCubicInBothNumberTypes) {
  std::mt19937_64 generator(28);
  for (long bits : {64L, 117L, 200L}) {
    qwell::PrecisionScope scope(bits);
    for (int i = 0; i < 300; ++i) {
      Exact Omega = random_dyadic(generator, bits, true), f = random_dyadic(generator, bits, true);
      Exact beta = random_dyadic(generator, bits, true), alpha = random_dyadic(generator, bits, true);
      Exact s = random_dyadic(generator, bits, true);
      const int sign = i % 2 == 0 ? 1 : -1;
      // Exact: g = s^3 - beta Omega s^2 + sign alpha f / 2, g' = 3 s^2 - 2 beta Omega s.
      mpq_t bO, s2, g, dg, t;
      for (mpq_ptr v : {bO, s2, g, dg, t}) mpq_init(v);
      mpq_mul(bO, beta.q, Omega.q);
      mpq_mul(s2, s.q, s.q);
      mpq_mul(g, s2, s.q);
      mpq_mul(t, bO, s2);
      mpq_sub(g, g, t);
      mpq_mul(t, alpha.q, f.q);
      mpq_div_2exp(t, t, 1);
      if (sign > 0) mpq_add(g, g, t); else mpq_sub(g, g, t);
      mpq_set_ui(t, 3, 1);
      mpq_mul(dg, t, s2);
      mpq_mul(t, bO, s.q);
      mpq_mul_2exp(t, t, 1);
      mpq_sub(dg, dg, t);

      const auto boost_equation = qwell::maximal_energy_equation(Omega.x, f.x, sign, beta.x, alpha.x);
      const Interval g_boost = boost_equation.value(s.x), dg_boost = boost_equation.slope(s.x);
      const SmallInterval O_s(Omega.x, bits), f_s(f.x, bits), b_s(beta.x, bits), a_s(alpha.x, bits), s_s(s.x, bits);
      const auto small_equation = qwell::maximal_energy_equation(O_s, f_s, sign, b_s, a_s);
      const Interval g_small = small_equation.value(s_s).to_interval(), dg_small = small_equation.slope(s_s).to_interval();
      const std::string where = "bits " + std::to_string(bits) + ", draw " + std::to_string(i);
      for (const Interval* x : {&g_boost, &g_small}) {
        EXPECT_TRUE(contains(x->backend().data(), g)) << where;
        // |terms| up to 2^8 beside a value that may cancel: 2^12 units of the terms' scale.
        EXPECT_TRUE(narrow(x->backend().data(), bits, 16)) << where;
      }
      for (const Interval* x : {&dg_boost, &dg_small}) EXPECT_TRUE(contains(x->backend().data(), dg)) << where;
      for (mpq_ptr v : {bO, s2, g, dg, t}) mpq_clear(v);
      for (Exact* e : {&Omega, &f, &beta, &alpha, &s}) mpq_clear(e->q);
    }
  }
}

TEST(SmallInterval, ArithmeticIsMpfisAtTheSamePrecision) {
  std::mt19937_64 generator(5);
  for (long bits : {53L, 64L, 130L, 256L}) {
    qwell::PrecisionScope scope(bits);
    for (int i = 0; i < 200; ++i) {
      Exact a = random_dyadic(generator, bits, false), b = random_dyadic(generator, bits, false);
      // Widen a and b to proper intervals (ends at bits) by one division each.
      Interval x = a.x / 3, y = b.x / 7;
      mpfi_round_prec(x.backend().data(), bits);
      mpfi_round_prec(y.backend().data(), bits);
      const SmallInterval sx(x, bits), sy(y, bits);
      auto same = [&](const SmallInterval& small, mpfi_srcptr expected, const char* op) {
        const Interval got = small.to_interval();
        EXPECT_TRUE(mpfr_equal_p(&got.backend().data()->left, &expected->left) &&
                    mpfr_equal_p(&got.backend().data()->right, &expected->right))
            << op << " at " << bits << " bits, draw " << i;
      };
      mpfi_t r;
      mpfi_init2(r, bits);
      mpfi_add(r, x.backend().data(), y.backend().data());
      same(sx + sy, r, "+");
      mpfi_sub(r, x.backend().data(), y.backend().data());
      same(sx - sy, r, "-");
      mpfi_mul(r, x.backend().data(), y.backend().data());
      same(sx * sy, r, "*");
      if (!mpfi_has_zero(y.backend().data())) {
        mpfi_div(r, x.backend().data(), y.backend().data());
        same(sx / sy, r, "/");
      }
      mpfi_mul_si(r, x.backend().data(), -3);
      same(-3 * sx, r, "-3 *");
      mpfi_mul_si(r, x.backend().data(), 27);
      same(27 * sx, r, "27 *");
      mpfi_div_si(r, x.backend().data(), 2);
      same(sx / 2, r, "/ 2");
      mpfi_div_si(r, x.backend().data(), 3);
      same(sx / 3, r, "/ 3");
      mpfi_sqr(r, x.backend().data());
      same(sqr(sx), r, "sqr");
      mpfi_clear(r);
      const SmallInterval copy = sx;
      same(copy, x.backend().data(), "copy");
      const SmallInterval view = SmallInterval::operand(x, bits);
      same(view, x.backend().data(), "view");
      mpq_clear(a.q);
      mpq_clear(b.q);
    }
  }
}
