#include "qwell/dynamics/certified_escape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "qwell/dynamics/lohner_enclosure.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/dynamics/trajectory_maxima.hpp"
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

CertifiedEscapeResult certified_escape(const EscapeProblem& problem, const CertifiedEscapeOptions& options) {
  PrecisionScope scope(bits_for_digits(options.digits));
  CertifiedEscapeResult out;
  out.digits_used = options.digits;
  const IntervalForcing forcing{problem.Omega.to_interval(), problem.f.to_interval(), problem.phi.to_interval(),
                                problem.phase};
  const Interval T = problem.T.to_interval(), edge = options.edge.to_interval();
  // The maxima are refined to the set's own width (what the enclosure can
  // resolve; the branch and bound also stops where a range is as narrow as a
  // point value), never coarser than max_tolerance, never finer than the precision.
  const Real precision_floor = pow(Real(10), Real(5 - options.digits));
  auto tolerance_for = [&](double width) {
    return std::min(Real(options.max_tolerance), std::max(Real(2 * width), precision_floor));
  };

  // The set, the step map, and the two observers of every step.
  LohnerSet set = LohnerSet::point(options.q0.to_interval(), options.p0.to_interval());
  TrajectoryMaxima maxima(set.box());
  if (!(upper_end(maxima.start_abs_q()) < lower_end(edge))) {
    out.reason = "the start is not inside the well";
    out.enclosed_until = set.time;
    return out;
  }
  out.max_abs_q = maxima.start_abs_q();
  out.max_energy = maxima.start_energy();
  TaylorStepMap step_map(forcing, taylor_order(options.digits), FlowSettings{options.step_factor, options.mutation});
  const Real no_limit = std::numeric_limits<double>::infinity();

  for (;;) {
    out.enclosed_until = set.time;
    out.final_width = hull_width(set);
    if (out.final_width > options.max_hull_width) {
      out.reason = "the enclosure grew wider than the limit (raise the digits)";
      return out;
    }
    const StepEnclosure* step = step_map.step(set, &T);
    if (!step) {
      out.reason = step_map.reason();
      return out;
    }

    const EscapeScanResult scan = scan_for_escape(*step, edge, options.max_bisections);
    if (scan.outcome == ScanOutcome::unresolved) {
      out.reason = "a grazing approach to |q| = edge could not be resolved at this precision";
      return out;
    }
    if (scan.outcome == ScanOutcome::escaped) {
      const Interval when = set.time + scan.crossing;
      if (step->last && lower_end(when) > upper_end(T)) {
        // The crossing lies beyond T: no escape on [0, T]; the maxima below are then over [0, lower(when)].
      } else if (step->last && lower_end(when) <= upper_end(T) && upper_end(when) >= lower_end(T)) {
        out.reason = "the escape time cannot be separated from T at this precision";
        return out;
      } else {
        // Over [0, t_escape]: max |q| is the edge itself, reached at the
        // crossing (|q| < edge before it); max H0 over the step up to the crossing.
        maxima.observe_energy_until(*step, scan.crossing, tolerance_for(out.final_width), options.max_bisections);
        out.verdict = CertifiedVerdict::escape;
        out.t_escape = when;
        out.escape_unique = scan.unique;
        out.enclosed_until = when;
        out.max_abs_q = edge;
        out.max_energy = maxima.energy();
        out.steps += 1;
        return out;
      }
    }

    // max |q| and max H0 over the step (over [0, T] on the last one).
    const Real last_point = step->last ? Real(lower_end(T) - upper_end(set.time)) : no_limit;
    maxima.observe(*step, last_point, scan.outcome == ScanOutcome::inside ? &scan.abs_q_upper : nullptr,
                   tolerance_for(out.final_width), options.max_bisections);

    const bool last = step->last;
    set.move(step->image);
    ++out.steps;
    if (last) {
      out.verdict = CertifiedVerdict::no_escape;
      out.enclosed_until = set.time;
      out.final_width = hull_width(set);
      const IntervalVector2 b = set.box();
      out.q_end = b[0];
      out.p_end = b[1];
      out.max_abs_q = maxima.abs_q();
      out.max_energy = maxima.energy();
      return out;
    }
  }
}

}  // namespace qwell
