// The validated integrator of Eq. (2) split as CAPD splits it: the step map
// (TaylorStepMap::step: one step's Taylor enclosure with its a priori bound
// and remainder, and the Jacobian of the flow over the set), the set that
// moves (LohnerSet::move, lohner_enclosure.hpp), and whoever watches the
// trajectory (the escape search below, the maxima of trajectory_maxima.hpp,
// the samples of trajectory_check.hpp), each looking at every step.
//
// Guarantee of a step: for every s in S, a sub-interval of [0, h], every
// solution from the set satisfies q(t + s) in q(S) and p(t + s) in p(S),
// where q(S) = sum_{k<n} q_k S^k + rc_q S^n (the coefficients about the set's
// hull, rc_q from the validated a priori enclosure W, intersected with W).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "qwell/dynamics/interval_taylor.hpp"
#include "qwell/dynamics/lohner_enclosure.hpp"

namespace qwell {

// One step's enclosure of the solutions from the set at t over [t, t + h]:
// {h, the a priori enclosure W, the remainder, the Jacobian}.
struct StepEnclosure {
  const IntervalSeries* at_box = nullptr;  // coefficients about (t, hull of the set)
  AprioriEnclosure apriori;                // h, W and the remainder's coefficient
  const IntervalForcing* forcing = nullptr;
  Interval t;   // the step's start (a point)
  Real h;       // the step (a point)
  bool last = false;  // the step reaches the end time asked for
  StepImage image;    // what LohnerSet::move needs: T(c) + R and J over the hull

  // q(t + s), p(t + s) for every s in the interval s (inside [0, h]).
  Interval q(const Interval& s) const;
  Interval p(const Interval& s) const;
  // Centered forms: q(S) in q(m) + p(S)(S - m); H0(S) in H0(m) + H0'(S)(S - m),
  // H0' = p f g(Omega t + phi) along solutions of Eq. (2).
  Interval q_range(const Interval& S) const;
  Interval energy_at(const Interval& s) const;  // H0 = p^2/2 + q^4, Eq. (4)
  Interval energy_slope(const Interval& S) const;
  Interval energy_range(const Interval& S) const;

 private:
  Interval component(const std::vector<Interval>& c, std::size_t i, const Interval& s) const;
  // The observers ask for the same values several times in one step (the escape search's and the
  // maxima's ranges over [0, h], each monotonicity test, the middle and end points of the
  // sub-intervals; q(s) and p(s) share s^n): q(s), p(s), energy_slope(S) and s^n are deterministic
  // functions of their argument at the step's precision, so a kept value is the recomputed one, bit
  // for bit. A step belongs to one flow (one thread).
  struct Kept {
    int what = -1;  // 0: q, 1: p, 2: energy_slope, 3: s^n
    Interval argument, value;
  };
  mutable std::array<Kept, 16> kept_;
  mutable std::size_t next_kept_ = 0;
  const Interval* find_kept(int what, const Interval& argument) const;
  const Interval& keep(int what, const Interval& argument, Interval value) const;
};

struct FlowSettings {
  double step_factor = 1;  // scales the step heuristic (tests use > 1 to provoke the HOE test)
  ProofMutation mutation;  // tests only
};

// The step map: one validated Taylor step of Eq. (2) from a set. Not
// copyable (a step points into it); a step is valid until the next.
class TaylorStepMap {
 public:
  TaylorStepMap(const IntervalForcing& forcing, int order, const FlowSettings& settings);
  TaylorStepMap(const TaylorStepMap&) = delete;
  TaylorStepMap& operator=(const TaylorStepMap&) = delete;

  // Encloses the next step from `set` (at set.time); with `end`, the step
  // stops at it (a step that reaches it is `last` and ends at end from every
  // time in t). Nothing, with `reason` set, when no step can be validated.
  const StepEnclosure* step(const LohnerSet& set, const Interval* end);
  const std::string& reason() const { return reason_; }

 private:
  IntervalForcing forcing_;
  int order_;
  double safety_;
  FlowSettings settings_;
  IntervalSeries at_box_, at_center_;
  AprioriHistory apriori_history_;  // this flow's own, sizes each step's first candidate W
  std::optional<StepEnclosure> step_;
  std::string reason_;
};

// The step map and the set it moves, together (for observers that step
// along a trajectory, trajectory_check.hpp).
class ValidatedFlow {
 public:
  ValidatedFlow(const IntervalForcing& forcing, const LohnerSet& start, int order, const FlowSettings& settings)
      : map_(forcing, order, settings), set_(start) {}

  const StepEnclosure* enclose(const Interval* end) { return step_ = map_.step(set_, end); }
  // Moves the set over the step last enclosed.
  void move() {
    set_.move(step_->image);
    step_ = nullptr;
  }

  const LohnerSet& set() const { return set_; }
  const Interval& time() const { return set_.time; }
  const std::string& reason() const { return map_.reason(); }

 private:
  TaylorStepMap map_;
  LohnerSet set_;
  const StepEnclosure* step_ = nullptr;
};

// The escape observer: the first crossing of |q| = edge inside one step.
enum class ScanOutcome { inside, escaped, unresolved };
struct EscapeScanResult {
  ScanOutcome outcome = ScanOutcome::inside;
  Interval crossing;    // escaped: a sub-interval of [0, h] holding the first crossing
  bool unique = false;  // interval Newton proved a single crossing there
  // The proof's own bound: the largest |q| over the pieces proved inside
  // (below edge). inside: a bound on max |q| over [0, h], below edge.
  Real abs_q_upper = 0;
};
// inside: |q| < edge proved on [0, h]; escaped: |q| < edge before the crossing,
// |q| = edge in it; unresolved: a grazing approach `max_depth` bisections did not settle.
EscapeScanResult scan_for_escape(const StepEnclosure& step, const Interval& edge, int max_depth);

}  // namespace qwell
