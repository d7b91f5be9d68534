// The maxima observer of a validated run (validated_step.hpp): enclosures of
// max |q| and max H0 = p^2/2 + q^4 (Eq. (4)) over the steps it is shown, by
// branch and bound on each step's Taylor enclosure. The lower ends are values
// proved attained (at points up to the run's last time), the upper ends
// bounds of the ranges over every step seen.
#pragma once

#include "qwell/dynamics/validated_step.hpp"
#include "qwell/precision/interval_matrix2.hpp"

namespace qwell {

class TrajectoryMaxima {
 public:
  // From the start box (q, p): |q| and H0 there.
  explicit TrajectoryMaxima(const IntervalVector2& start);

  // Both maxima over the step [0, h]; values count as attained only at
  // points up to last_point (T on the last step, else unlimited). The step's
  // upper end of max |q| is capped by abs_q_cap (the escape search's proof
  // that |q| < edge on the step, when it has one). Ranges are refined to
  // `tolerance`, with at most max_depth bisections.
  void observe(const StepEnclosure& step, const Real& last_point, const Real* abs_q_cap, const Real& tolerance,
               int max_depth);
  // max H0 over the step up to the escape crossing: the ranges up to its
  // upper end, the values attained up to its lower end.
  void observe_energy_until(const StepEnclosure& step, const Interval& crossing, const Real& tolerance, int max_depth);

  Interval abs_q() const;   // [lower, upper] of max |q|
  Interval energy() const;  // [lower, upper] of max H0
  const Interval& start_abs_q() const { return start_abs_q_; }
  const Interval& start_energy() const { return start_energy_; }

 private:
  Interval start_abs_q_, start_energy_;
  Real q_lower_, q_upper_, e_lower_, e_upper_;
};

}  // namespace qwell
