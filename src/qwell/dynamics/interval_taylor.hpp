// Taylor coefficients of Eq. (2) in MPFI intervals, and the a priori
// enclosure of one step with its Lagrange remainder. Certified: every
// coefficient encloses the exact Taylor coefficient of every solution through
// every point of the input box, about every time in the input time interval.
//
// The recurrences are those of taylor_series.hpp (Cauchy products for q^2 and
// q^3, the forcing's coefficients f Omega^k / k! g^(k)(theta0) in closed
// form), here with outward rounding; theta0 = Omega t0 + phi is an interval,
// so the expansion point may be a whole time interval (the remainder needs it).
//
// A priori enclosure: the high-order enclosure (HOE) test of Nedialkov and
// Jackson, in the form CAPD uses (capd/dynsys/highOrderEnclosure.h): with
// Y = sum_{k<n} x_k([x], t0) [0,h]^k and a candidate W = Y + E, if
// [0,h]^n x_n(W, t0 + [0,h]) lies inside E then every solution from [x]
// exists on [t0, t0 + h] and stays in W, and x(t0 + s) - sum_{k<n} x_k s^k
// lies in s^n x_n(W, t0 + [0,h]) (Lagrange's form of the remainder).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "qwell/dynamics/taylor_series.hpp"
#include "qwell/precision/interval_matrix2.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// f g(Omega t + phi), with enclosures of the exact inputs.
using IntervalForcing = Forcing<Interval>;


// The reference integrator's recurrences (taylor_series.hpp) in interval
// arithmetic; the first variation's columns start at the identity.
struct IntervalSeries : TaylorSeries<Interval> {
  // Coefficients 0..order about the time interval t0, for every state in (q0, p0).
  void compute(const IntervalForcing& forcing, const Interval& t0, const Interval& q0, const Interval& p0);
};

// sum_{k <= degree} c[k] s^k (Horner; encloses the range over the interval s).
Interval evaluate_interval_polynomial(const std::vector<Interval>& c, int degree, const Interval& s);

// Switches that break the proof on purpose, so tests can show they catch it.
struct ProofMutation {
  bool skip_a_priori_check = false;  // no validated W: the remainder's coefficient at the step's start
  double remainder_scale = 1;        // < 1 shrinks the Lagrange remainder (unsound)
};

// One validated step from the box (q, p) at time t: the step h (a point, at
// most h_trial; shrunk until the HOE test passes), W, and the remainder
// coefficient x_n(W, t + [0,h]) (n = series.order).
struct AprioriEnclosure {
  Interval h;
  IntervalVector2 enclosure;              // W: every solution from the box on [t, t + h]
  IntervalVector2 remainder_coefficient;  // x_n(W, t + [0,h]), scaled by the mutation
};

// What one flow's a priori enclosures learned from its last step, to size
// the next step's first candidate W so that the HOE test usually passes on
// its first series. The validated remainder [0,h]^n x_n(W, t + [0,h]) is
// measured against the series' envelope (h / rho)^n, rho = min over the two
// last orders j of |x_j(box, t)|^(-1/j) (Jorba-Zou; steadier along the
// trajectory, unlike x_n(box) alone, which passes through zeros). A guess
// only: the test decides. One per flow (TaylorStepMap), never shared: a
// trajectory's steps depend on its own history alone, at any thread count
// and shard split.
struct AprioriHistory {
  // log(|remainder| / envelope) of the last validated step, per component
  // (q, p); NaN before the first step (the first candidate is then x_n(box)'s).
  std::array<double, 2> log_remainder_over_envelope{std::nan(""), std::nan("")};
  int series_computed = 0;     // x_n(W) series computed by the last call
  IntervalSeries at_enclosure;  // scratch: the series about W
};

// `at_box` holds the coefficients about (t, box). Returns nullopt when no
// step down to h_trial * 2^-20 passes. h_trial is a point at the working
// precision (the last step of a run ends exactly at T). `history` sizes the
// first candidate W and is updated from the step that passes.
std::optional<AprioriEnclosure> a_priori_enclosure(const IntervalForcing& forcing, const Interval& t,
                                                   const IntervalSeries& at_box, const Real& h_trial,
                                                   const ProofMutation& mutation, AprioriHistory& history);

}  // namespace qwell
