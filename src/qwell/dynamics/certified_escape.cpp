#include "qwell/dynamics/certified_escape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "qwell/dynamics/lohner_enclosure.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/dynamics/validated_step.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

std::string certified_verdict_name(CertifiedVerdict v) {
  switch (v) {
    case CertifiedVerdict::escape: return "escape";
    case CertifiedVerdict::no_escape: return "no-escape";
    case CertifiedVerdict::undecided: return "undecided";
  }
  return "undecided";
}

long certified_digits_for_growth(double log10_growth) {
  return std::max(30L, 25 + static_cast<long>(std::ceil(log10_growth)));
}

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

CertifiedEscapeResult certified_escape(const EscapeProblem& problem, const CertifiedEscapeOptions& options) {
  PrecisionScope scope(bits_for_digits(options.digits));
  CertifiedEscapeResult out;
  out.digits_used = options.digits;
  const IntervalForcing forcing{problem.Omega.to_interval(), problem.f.to_interval(), problem.phi.to_interval(),
                                problem.phase};
  const Interval T = problem.T.to_interval(), edge = options.edge.to_interval();
  const int n = taylor_order(options.digits);
  // The maxima are refined to the set's own width (what the enclosure can
  // resolve; bound_maximum also stops where a range is as narrow as a point
  // value), never coarser than max_tolerance, never finer than the precision.
  const Real precision_floor = pow(Real(10), Real(5 - options.digits));
  auto tolerance_for = [&](double width) {
    return std::min(Real(options.max_tolerance), std::max(Real(2 * width), precision_floor));
  };

  LohnerSet set = LohnerSet::point(options.q0.to_interval(), options.p0.to_interval());
  Interval t = 0;
  {
    const IntervalVector2 b = set.box();
    const Interval abs_q = abs(b[0]);
    if (!(upper_end(abs_q) < lower_end(edge))) {
      out.reason = "the start is not inside the well";
      out.enclosed_until = t;
      return out;
    }
    const Interval q2 = b[0] * b[0];
    const Interval e = b[1] * b[1] / 2 + q2 * q2;
    out.max_abs_q = abs_q;
    out.max_energy = e;
  }
  Real q_lower = lower_end(out.max_abs_q), q_upper = upper_end(out.max_abs_q);
  Real e_lower = lower_end(out.max_energy), e_upper = upper_end(out.max_energy);

  ValidatedFlow flow(forcing, set, n, FlowSettings{options.step_factor, options.mutation});
  const Real no_limit = std::numeric_limits<double>::infinity();

  for (;;) {
    out.enclosed_until = t;
    out.final_width = hull_width(set);
    if (out.final_width > options.max_hull_width) {
      out.reason = "the enclosure grew wider than the limit (raise the digits)";
      return out;
    }
    const StepEnclosure* step = flow.enclose(&T);
    if (!step) {
      out.reason = flow.reason();
      return out;
    }
    const StepEnclosure& poly = *step;
    const Real& h = poly.h;
    const bool last = poly.last;

    const EscapeScanResult scan = scan_for_escape(poly, edge, options.max_bisections);
    const ScanOutcome outcome = scan.outcome;
    if (outcome == ScanOutcome::unresolved) {
      out.reason = "a grazing approach to |q| = edge could not be resolved at this precision";
      return out;
    }
    if (outcome == ScanOutcome::escaped) {
      const Interval when = t + scan.crossing;
      if (last && lower_end(when) > upper_end(T)) {
        // The crossing lies beyond T: no escape on [0, T]; the maxima below are then over [0, lower(when)].
      } else if (last && lower_end(when) <= upper_end(T) && upper_end(when) >= lower_end(T)) {
        out.reason = "the escape time cannot be separated from T at this precision";
        return out;
      } else {
        // Over [0, t_escape]: max |q| is the edge itself, reached at the
        // crossing (|q| < edge before it); max H0 by the bound below, over the
        // step up to the crossing's upper end (values attained only up to its lower end).
        const Interval& crossing = scan.crossing;
        bound_maximum([&](const Interval& S) { return poly.energy_range(S); },
                      [&](const Interval& s) { return poly.energy_at(s); },
                      [&](const Interval& S) { return !boost::multiprecision::zero_in(poly.energy_slope(S)); }, Real(0),
                      Real(upper_end(crossing)), e_lower, e_upper, tolerance_for(out.final_width), 0, options.max_bisections,
                      Real(lower_end(crossing)));
        out.verdict = CertifiedVerdict::escape;
        out.t_escape = when;
        out.escape_unique = scan.unique;
        out.enclosed_until = when;
        out.max_abs_q = edge;
        out.max_energy = from_bounds(e_lower, e_upper);
        out.steps += 1;
        return out;
      }
    }

    // max |q| and max H0 over the step (over [0, T] on the last one).
    const Real last_point = last ? Real(lower_end(T) - upper_end(t)) : no_limit;
    const Real tolerance = tolerance_for(out.final_width);
    // The step's upper end of max |q|: the branch and bound's, capped by the
    // escape scan's proof that |q| < edge on the step (both bound it).
    Real step_q_upper = 0;
    bound_maximum([&](const Interval& S) { return abs(poly.q_range(S)); },
                  [&](const Interval& s) { return abs(poly.q(s)); },
                  [&](const Interval& S) { return !boost::multiprecision::zero_in(poly.p(S)); }, Real(0), h, q_lower,
                  step_q_upper, tolerance, 0, options.max_bisections, last_point);
    if (outcome == ScanOutcome::inside) step_q_upper = std::min(step_q_upper, scan.abs_q_upper);
    q_upper = std::max(q_upper, step_q_upper);
    bound_maximum([&](const Interval& S) { return poly.energy_range(S); },
                  [&](const Interval& s) { return poly.energy_at(s); },
                  [&](const Interval& S) { return !boost::multiprecision::zero_in(poly.energy_slope(S)); }, Real(0), h, e_lower,
                  e_upper, tolerance, 0, options.max_bisections, last_point);

    // Advance the set.
    flow.move();
    set = flow.set();
    t = flow.time();
    ++out.steps;
    if (last) {
      out.verdict = CertifiedVerdict::no_escape;
      out.enclosed_until = t;
      out.final_width = hull_width(set);
      const IntervalVector2 b = set.box();
      out.q_end = b[0];
      out.p_end = b[1];
      out.max_abs_q = from_bounds(q_lower, q_upper);
      out.max_energy = from_bounds(e_lower, e_upper);
      return out;
    }
  }
}

}  // namespace qwell
