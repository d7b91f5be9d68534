// The a priori enclosure of one validated step (interval_taylor.hpp): the
// first candidate W is only a guess, sized from the flow's history; the
// high-order enclosure test decides. Here the history is planted so that the
// first candidate is far too small, and the HOE conclusion is checked on what
// comes back by recomputing x_n(W, t + [0,h]) from the returned W: the step's
// Taylor polynomial over [0, h] plus [0,h]^n x_n(W) must lie inside W. The
// same check flags the W of ProofMutation::skip_a_priori_check, which accepts
// the first candidate unchecked.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "qwell/dynamics/interval_taylor.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::Interval;
using qwell::Real;

constexpr long kDigits = 30;

struct Step {
  qwell::IntervalForcing forcing;
  Interval t;
  qwell::IntervalSeries at_box;
  Real h_trial;
};

// A step of Eq. (2) at (Omega, f) = (1.184, 0.19) from a box of width 1e-20
// about (q, p) = (0.3, -0.2) at t = 1, at the order the certified run uses at
// 30 digits, with its trial step: exp(-2) |x_n|^(-1/n) (validated_step.cpp),
// where the remainder is far above the few-ulp floor of the allowance.
Step a_step() {
  Step s{{qwell::rational(1184, 1000), qwell::rational(19, 100), Interval(0)}, Interval(1), {}, Real(0)};
  const Interval width = qwell::ball(Real(0), Real("1e-20"));
  const int n = qwell::taylor_order(kDigits);
  s.at_box.resize(n, true);
  s.at_box.compute(s.forcing, s.t, qwell::rational(3, 10) + width, qwell::rational(-2, 10) + width);
  const double x_n = std::max(std::abs(qwell::midpoint(s.at_box.q[static_cast<std::size_t>(n)]).convert_to<double>()),
                              std::abs(qwell::midpoint(s.at_box.p[static_cast<std::size_t>(n)]).convert_to<double>()));
  s.h_trial = std::ldexp(std::floor(std::ldexp(std::exp(-2.0) * std::pow(x_n, -1.0 / n), 24)), -24);
  return s;
}

// The HOE conclusion, recomputed from the returned W: sum_{k<n} x_k [0,h]^k + [0,h]^n x_n(W, t + [0,h]) in W.
bool holds_its_remainder(const Step& s, const qwell::AprioriEnclosure& e) {
  const int n = s.at_box.order;
  const Interval range = qwell::from_bounds(Real(0), qwell::midpoint(e.h));
  Interval range_n(1);
  for (int k = 0; k < n; ++k) range_n *= range;
  qwell::IntervalSeries at_w;
  at_w.resize(n, false);
  at_w.compute(s.forcing, s.t + range, e.enclosure[0], e.enclosure[1]);
  const std::array<const std::vector<Interval>*, 2> box{&s.at_box.q, &s.at_box.p}, w{&at_w.q, &at_w.p};
  for (std::size_t i = 0; i < 2; ++i) {
    const Interval image = qwell::evaluate_interval_polynomial(*box[i], n - 1, range) +
                           range_n * (*w[i])[static_cast<std::size_t>(n)];
    if (!qwell::strictly_inside(image, e.enclosure[i])) return false;
  }
  return true;
}

}  // namespace

TEST(AprioriEnclosure, TooSmallFirstCandidateIsRejected) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kDigits));
  const Step s = a_step();
  const qwell::ProofMutation sound;

  qwell::AprioriHistory fresh;
  const auto from_fresh = qwell::a_priori_enclosure(s.forcing, s.t, s.at_box, s.h_trial, sound, fresh);
  ASSERT_TRUE(from_fresh);
  EXPECT_TRUE(holds_its_remainder(s, *from_fresh));

  // A history predicting a remainder e^-2000 times the envelope: the first allowance is only the
  // few-ulp floor, far too small; the HOE test must reject it and resize.
  qwell::AprioriHistory planted;
  planted.log_remainder_over_envelope = {-2000, -2000};
  const auto from_planted = qwell::a_priori_enclosure(s.forcing, s.t, s.at_box, s.h_trial, sound, planted);
  ASSERT_TRUE(from_planted);
  EXPECT_GE(planted.series_computed, 2);
  EXPECT_TRUE(holds_its_remainder(s, *from_planted));

  // The same planted candidate accepted unchecked: the recomputation above catches it.
  qwell::ProofMutation unchecked;
  unchecked.skip_a_priori_check = true;
  qwell::AprioriHistory planted_again;
  planted_again.log_remainder_over_envelope = {-2000, -2000};
  const auto from_unchecked = qwell::a_priori_enclosure(s.forcing, s.t, s.at_box, s.h_trial, unchecked, planted_again);
  ASSERT_TRUE(from_unchecked);
  EXPECT_EQ(planted_again.series_computed, 1);
  EXPECT_FALSE(holds_its_remainder(s, *from_unchecked));
}
