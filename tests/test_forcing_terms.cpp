// The recurrences' O(order) part (taylor_series.hpp) in place, with the forcing's coefficients kept
// (ForcingTerms: the amplitudes f Omega^k / k! across expansions, a box's terms shared with its
// center's series), gives the bits of the expressions it replaced: the loop below, written as the
// recurrences were before (issue 19), in double, Real and Interval, over a sequence of forcings that
// change f, Omega, the phase and the precision between expansions (a kept value that should have been
// recomputed shows as a wrong bit).
#include <gtest/gtest.h>

#include <mpfi.h>
#include <mpfr.h>

#include <string>
#include <vector>

#include "qwell/dynamics/interval_taylor.hpp"
#include "qwell/dynamics/taylor_series.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::Forcing;
using qwell::ForcingPhase;
using qwell::Interval;
using qwell::Real;

bool same_end(mpfr_srcptr a, mpfr_srcptr b) {
  if (mpfr_nan_p(a) || mpfr_nan_p(b)) return false;
  return mpfr_equal_p(a, b) && mpfr_signbit(a) == mpfr_signbit(b) && mpfr_get_prec(a) == mpfr_get_prec(b);
}
bool identical(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }
bool identical(const Real& a, const Real& b) { return same_end(a.backend().data(), b.backend().data()); }
bool identical(const Interval& a, const Interval& b) {
  return same_end(&a.backend().data()->left, &b.backend().data()->left) &&
         same_end(&a.backend().data()->right, &b.backend().data()->right);
}

// The recurrences as expressions, every operation a temporary (the code before the in-place form).
template <class S>
void expression_series(const Forcing<S>& forcing, const S& theta0, const S& q0, const S& p0, int order,
                       std::vector<S>& q, std::vector<S>& p) {
  using std::cos;
  using std::sin;
  q.assign(static_cast<std::size_t>(order + 1), S(0));
  p = q;
  q[0] = q0;
  p[0] = p0;
  const S c0 = cos(theta0), s0 = sin(theta0);
  const std::array<S, 4> cycle = forcing.phase == ForcingPhase::cosine ? std::array<S, 4>{c0, -s0, -c0, s0}
                                                                        : std::array<S, 4>{s0, c0, -s0, -c0};
  S amplitude = forcing.f;
  std::vector<S> square(static_cast<std::size_t>(order + 1), S(0));
  S scratch = 0;
  for (int k = 0; k < order; ++k) {
    // The sums as the series' own loops (add_product: a product a_i b_j, not a square, for i = j).
    S acc = 0;
    for (int i = 0; 2 * i < k; ++i) qwell::add_product(acc, q[i], q[k - i], scratch);
    acc *= 2;
    if (k % 2 == 0) qwell::add_product(acc, q[k / 2], q[k / 2], scratch);
    square[k] = acc;
    S cube = 0;
    for (int i = 0; i <= k; ++i) qwell::add_product(cube, square[i], q[k - i], scratch);
    const S forcing_k = amplitude * cycle[static_cast<std::size_t>(k % 4)];
    amplitude = amplitude * forcing.Omega / (k + 1);
    p[k + 1] = (forcing_k - 4 * cube) / (k + 1);
    q[k + 1] = p[k] / (k + 1);
  }
}

// The series' sums here are MPFI's or MPFR's own (add_product), as the reference's are: this compares
// the O(order) part alone.
template <class S>
void check_sequence(const std::vector<Forcing<S>>& forcings, const std::vector<S>& phases, const S& q0, const S& p0,
                    int order, const std::string& what) {
  qwell::TaylorSeries<S> series, center;
  series.resize(order, false);
  center.resize(order, false);
  if constexpr (std::is_same_v<S, Interval>) series.fixed_limb_sums = center.fixed_limb_sums = false;
  std::vector<S> q, p;
  for (std::size_t i = 0; i < forcings.size(); ++i)
    for (const S& theta0 : phases) {
      series.compute(forcings[i], theta0, q0, p0);
      expression_series(forcings[i], theta0, q0, p0, order, q, p);
      // Another state at the same phase, on the first series' forcing terms.
      const S q1 = q0 / 3;
      center.compute(forcings[i], theta0, q1, p0, nullptr, &series.forcing_terms());
      std::vector<S> q_center, p_center;
      expression_series(forcings[i], theta0, q1, p0, order, q_center, p_center);
      for (int k = 0; k <= order; ++k) {
        const auto j = static_cast<std::size_t>(k);
        ASSERT_TRUE(identical(series.q[j], q[j])) << what << ": q_" << k << ", forcing " << i;
        ASSERT_TRUE(identical(series.p[j], p[j])) << what << ": p_" << k << ", forcing " << i;
        ASSERT_TRUE(identical(center.q[j], q_center[j])) << what << ": shared terms, q_" << k << ", forcing " << i;
        ASSERT_TRUE(identical(center.p[j], p_center[j])) << what << ": shared terms, p_" << k << ", forcing " << i;
      }
    }
}

template <class S>
std::vector<Forcing<S>> forcing_sequence() {
  // f changes, then Omega, then the phase, then back to the first (amplitudes kept from another forcing
  // must not survive the change).
  return {{S("1.115"), S("0.219"), S(0), ForcingPhase::cosine},
          {S("1.115"), S("0.25"), S(0), ForcingPhase::cosine},
          {S("1.184"), S("0.25"), S(0), ForcingPhase::cosine},
          {S("1.184"), S("0.25"), S(0), ForcingPhase::sine},
          {S("1.115"), S("0.219"), S(0), ForcingPhase::cosine}};
}

TEST(ForcingTerms, InPlaceRecurrencesAreTheExpressionsBits) {
  for (const long digits : {30L, 60L, 120L}) {
    const int order = static_cast<int>(static_cast<double>(digits) * 1.2) + 2;
    {
      qwell::PrecisionScope scope(qwell::Precision::for_digits(digits));
      check_sequence<Real>(forcing_sequence<Real>(), {Real("17.25"), Real("0.3")}, Real("-0.8125"), Real("0.0625"),
                           order, "Real at " + std::to_string(digits) + " digits");
      Interval t0, q0, p0;
      mpfi_interv_d(t0.backend().data(), 17.25, 17.5);
      mpfi_interv_d(q0.backend().data(), -0.8125, -0.8124999);
      mpfi_interv_d(p0.backend().data(), -1e-3, 2e-3);
      check_sequence<Interval>(forcing_sequence<Interval>(), {t0, Interval("0.3")}, q0, p0, order,
                               "Interval at " + std::to_string(digits) + " digits");
    }
  }
  const std::vector<Forcing<double>> doubles{{1.115, 0.219, 0, ForcingPhase::cosine},
                                             {1.115, 0.25, 0, ForcingPhase::cosine},
                                             {1.184, 0.25, 0, ForcingPhase::sine}};
  check_sequence<double>(doubles, {17.25, 0.3}, -0.8125, 0.0625, 38, "double");
}

// The same forcing's values at a new precision: the kept amplitudes are recomputed there.
TEST(ForcingTerms, APrecisionChangeRecomputesTheAmplitudes) {
  qwell::TaylorSeries<Real> series;
  std::vector<Real> q, p;
  for (const long digits : {30L, 60L, 30L}) {
    qwell::PrecisionScope scope(qwell::Precision::for_digits(digits));
    const int order = 40;
    series.resize(order, false);
    // Binary fractions: the same values at every precision, so only the precision differs.
    const Forcing<Real> forcing{Real("1.125"), Real("0.25"), Real(0), ForcingPhase::cosine};
    series.compute(forcing, Real("0.3"), Real("0.5"), Real("0.25"));
    expression_series(forcing, Real("0.3"), Real("0.5"), Real("0.25"), order, q, p);
    for (int k = 0; k <= order; ++k)
      ASSERT_TRUE(identical(series.p[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(k)]))
          << "p_" << k << " at " << digits << " digits";
  }
}

// Shared terms of a lower order than the series asks for are not used: the series computes its own.
TEST(ForcingTerms, TooFewSharedTermsAreNotUsed) {
  qwell::PrecisionScope scope(qwell::Precision::for_digits(30));
  const Forcing<Real> forcing{Real("1.115"), Real("0.219"), Real(0), ForcingPhase::cosine};
  qwell::TaylorSeries<Real> short_series, series;
  short_series.resize(10, false);
  series.resize(40, false);
  short_series.compute(forcing, Real("0.3"), Real("0.5"), Real("0.25"));
  series.compute(forcing, Real("0.3"), Real("0.5"), Real("0.25"), nullptr, &short_series.forcing_terms());
  std::vector<Real> q, p;
  expression_series(forcing, Real("0.3"), Real("0.5"), Real("0.25"), 40, q, p);
  for (int k = 0; k <= 40; ++k)
    ASSERT_TRUE(identical(series.p[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(k)])) << "p_" << k;
}

}  // namespace
