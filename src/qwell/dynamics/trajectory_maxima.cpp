#include "qwell/dynamics/trajectory_maxima.hpp"

#include <algorithm>
#include <limits>

#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {

// max of a function over [0, h], by branch and bound on sub-intervals:
// `lower` rises with values proved attained, `upper` with ranges not refined
// further. Where the function is monotone (`monotone(S)`), its maximum over S
// is at an end, and the two end values bound it tightly without subdividing.
// Values count toward `lower` only at points up to last_point (T, or the
// escape crossing's lower end).
template <class Range, class Value, class Monotone>
void bound_maximum(const Range& range, const Value& value, const Monotone& monotone, const Real& a, const Real& b,
                   Real& lower, Real& upper, const Real& tolerance, int depth, int max_depth, const Real& last_point) {
  const Interval S = from_bounds(a, b);
  const Interval R = range(S);
  if (upper_end(R) <= lower) return;
  if (monotone(S)) {
    const Interval va = value(point(a)), vb = value(point(b));
    upper = std::max(upper, std::max(upper_end(va), upper_end(vb)));
    if (a <= last_point) lower = std::max(lower, lower_end(va));
    if (b <= last_point) lower = std::max(lower, lower_end(vb));
    // The last point (T, or the crossing) inside S: a value attained, the
    // best one where the maximum is at the end of the interval.
    else if (a < last_point) lower = std::max(lower, lower_end(value(point(last_point))));
    return;
  }
  const Real m = (a + b) / 2;
  const Interval vm = value(point(m));
  if (m <= last_point) lower = std::max(lower, lower_end(vm));
  // Stop at the tolerance, or where the range is as narrow as a point value
  // (the set's own width: subdividing further cannot tighten it).
  const bool resolved = upper_end(R) - lower_end(R) <= 2 * (upper_end(vm) - lower_end(vm)) + tolerance;
  if (upper_end(R) - lower <= tolerance || resolved || depth >= max_depth) {
    upper = std::max(upper, upper_end(R));
    return;
  }
  bound_maximum(range, value, monotone, a, m, lower, upper, tolerance, depth + 1, max_depth, last_point);
  bound_maximum(range, value, monotone, m, b, lower, upper, tolerance, depth + 1, max_depth, last_point);
}

}  // namespace

TrajectoryMaxima::TrajectoryMaxima(const IntervalVector2& start) {
  start_abs_q_ = abs(start[0]);
  const Interval q2 = start[0] * start[0];
  start_energy_ = start[1] * start[1] / 2 + q2 * q2;  // H0, Eq. (4)
  q_lower_ = lower_end(start_abs_q_);
  q_upper_ = upper_end(start_abs_q_);
  e_lower_ = lower_end(start_energy_);
  e_upper_ = upper_end(start_energy_);
}

void TrajectoryMaxima::observe(const StepEnclosure& step, const Real& last_point, const Real* abs_q_cap,
                               const Real& tolerance, int max_depth) {
  // The step's upper end of max |q|: the branch and bound's, capped by the
  // escape search's proof that |q| < edge on the step (both bound it).
  Real step_q_upper = 0;
  bound_maximum([&](const Interval& S) { return abs(step.q_range(S)); },
                [&](const Interval& s) { return abs(step.q(s)); },
                [&](const Interval& S) { return !boost::multiprecision::zero_in(step.p(S)); }, Real(0), step.h,
                q_lower_, step_q_upper, tolerance, 0, max_depth, last_point);
  if (abs_q_cap) step_q_upper = std::min(step_q_upper, *abs_q_cap);
  q_upper_ = std::max(q_upper_, step_q_upper);
  bound_maximum([&](const Interval& S) { return step.energy_range(S); },
                [&](const Interval& s) { return step.energy_at(s); },
                [&](const Interval& S) { return !boost::multiprecision::zero_in(step.energy_slope(S)); }, Real(0),
                step.h, e_lower_, e_upper_, tolerance, 0, max_depth, last_point);
}

void TrajectoryMaxima::observe_energy_until(const StepEnclosure& step, const Interval& crossing, const Real& tolerance,
                                            int max_depth) {
  bound_maximum([&](const Interval& S) { return step.energy_range(S); },
                [&](const Interval& s) { return step.energy_at(s); },
                [&](const Interval& S) { return !boost::multiprecision::zero_in(step.energy_slope(S)); }, Real(0),
                Real(upper_end(crossing)), e_lower_, e_upper_, tolerance, 0, max_depth, Real(lower_end(crossing)));
}

Interval TrajectoryMaxima::abs_q() const { return from_bounds(q_lower_, q_upper_); }
Interval TrajectoryMaxima::energy() const { return from_bounds(e_lower_, e_upper_); }

}  // namespace qwell
