#include "qwell/check/trajectory_check.hpp"

#include <algorithm>

#include "qwell/check/check_text.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/dynamics/validated_step.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {

using boost::multiprecision::lower;
using boost::multiprecision::upper;

// The correctly rounded decimal with as many of `digits` as the enclosure
// decides, else its bounds.
std::string rounded(const Interval& x, long digits) {
  for (long d = std::max(1L, digits); d >= 1; --d)
    if (auto r = round_to_digits(x, d)) return *r;
  return "[" + lower_string(x, 3) + ", " + upper_string(x, 3) + "]";
}

std::string bounds(const Interval& x, long digits) {
  return "[" + lower_string(x, digits) + ", " + upper_string(x, digits) + "]";
}

}  // namespace

struct TrajectoryChecker::State {
  explicit State(const TrajectoryCheckSetup& s)
      : scope(bits_for_digits(s.digits)),
        setup(s),
        forcing{s.problem.Omega.to_interval(), s.problem.f.to_interval(), s.problem.phi.to_interval(), s.problem.phase},
        horizon(s.problem.T.to_interval()),
        edge(1),
        flow(forcing, LohnerSet::point(s.q0.to_interval(), s.p0.to_interval()), taylor_order(s.digits), FlowSettings{}) {}

  PrecisionScope scope;  // first: every number below lives at the run's precision
  TrajectoryCheckSetup setup;
  IntervalForcing forcing;
  Interval horizon, edge;
  ValidatedFlow flow;
  const StepEnclosure* step = nullptr;
  std::optional<Interval> escape;  // the proved first crossing of |q| = 1
  std::string stopped;             // why the run stopped (nothing decided beyond)
  Interval stopped_at;

  enum class Where { in_step, straddles, past_escape, stopped };

  // Steps until the step holding the time interval ts is enclosed.
  Where advance(const Interval& ts) {
    for (;;) {
      if (step) {
        const Interval end = step->t + point(step->h);
        if (lower(ts) > upper(end)) {
          if (escape) return Where::past_escape;
          if (step->last) return Where::straddles;  // past the horizon: cannot happen (the horizon covers every sample)
          flow.move();
          step = nullptr;
        } else {
          return lower(ts) >= upper(step->t) && upper(ts) <= lower(end) ? Where::in_step : Where::straddles;
        }
      }
      if (!stopped.empty()) return Where::stopped;
      if (hull_width(flow.set()) > setup.max_hull_width) {
        stop("the enclosure grew wider than the limit (raise --certify-digits)");
        return Where::stopped;
      }
      const StepEnclosure* next = flow.enclose(&horizon);
      if (!next) {
        stop(flow.reason());
        return Where::stopped;
      }
      const EscapeScanResult scan = scan_for_escape(*next, edge, setup.max_bisections);
      if (scan.outcome == ScanOutcome::unresolved) {
        stop("a grazing approach to |q| = 1 could not be resolved at this precision");
        return Where::stopped;
      }
      if (scan.outcome == ScanOutcome::escaped) escape = next->t + scan.crossing;
      step = next;
    }
  }

  void stop(const std::string& why) {
    stopped = why;
    stopped_at = flow.time();
  }

  std::string stopped_reason() const {
    return "the certified run stopped at t = " + upper_string(stopped_at, 10) + ": " + stopped;
  }

  CellVerdict cell(const std::string& column, const std::string& text, const Interval& x) const {
    CellVerdict c;
    c.column = column;
    c.value = text;
    const ExactDecimal theirs = *ExactDecimal::parse(text);
    c.supplied_digits = theirs.significant_digits();
    const Tolerance& tolerance = setup.tolerance;
    const long asked = tolerance.kind == Tolerance::Kind::digits ? tolerance.digits : c.supplied_digits;
    c.reference = rounded(x, asked);
    const Decision d = decide(x, theirs, tolerance, scope.precision());
    const Interval error = abs(theirs.to_interval() - x);
    c.absolute_error = upper_string(error, 3);
    const long cap = std::max(c.supplied_digits, tolerance.digits);
    c.correct_digits = boost::multiprecision::zero_in(x) ? (upper(error) == 0 ? cap : 0)
                                                        : correct_significant_digits(x, upper(error), cap);
    if (d.verdict) {
      c.verdict = *d.verdict;
      c.reason = d.reason;
    } else {
      c.verdict = Verdict::uncertified;
      c.reason = "the certified enclosure " + bounds(x, 3) + " does not decide the cell at " +
                 std::to_string(setup.digits) + " digits (raise --certify-digits)";
    }
    return c;
  }
};

TrajectoryChecker::TrajectoryChecker(const TrajectoryCheckSetup& setup) : state_(std::make_unique<State>(setup)) {}
TrajectoryChecker::~TrajectoryChecker() = default;

SampleVerdict TrajectoryChecker::check(const TrajectoryRow& row, const std::string& file_name) {
  State& s = *state_;
  SampleVerdict out;
  out.line = row.line;
  out.t = row.t;
  const Interval ts = ExactDecimal::parse(row.t)->to_interval();
  const State::Where where = s.advance(ts);
  if (where == State::Where::past_escape)
    throw InputError(visible_text(file_name + ":" + std::to_string(row.line)) + ": the sample at t = " + row.t +
                     " lies past the true escape at t = " + rounded(*s.escape, 15) +
                     ": the truncated well has no dynamics beyond |q| = 1 (outside the model), so it is not compared");
  if (where != State::Where::in_step) {
    out.verdict = Verdict::uncertified;
    out.reason = where == State::Where::stopped
                     ? s.stopped_reason()
                     : "the sample time cannot be separated from a step's end at this precision";
    return out;
  }
  const StepEnclosure& step = *s.step;
  const Interval S = boost::multiprecision::intersect(ts - step.t, from_bounds(Real(0), step.h));
  out.cells.push_back(s.cell("q", row.q, step.q(S)));
  if (row.p) out.cells.push_back(s.cell("p", *row.p, step.p(S)));
  if (row.H) out.cells.push_back(s.cell("H", *row.H, step.energy_at(S)));
  bool all_pass = true, any_fail = false;
  out.correct_digits = -1;
  double largest = -1;
  for (const CellVerdict& c : out.cells) {
    all_pass = all_pass && c.verdict == Verdict::pass;
    if (c.verdict == Verdict::fail && !any_fail) {
      any_fail = true;
      out.reason = c.column + ": " + c.reason;
    }
    if (c.verdict == Verdict::uncertified && out.reason.empty()) out.reason = c.column + ": " + c.reason;
    out.correct_digits = out.correct_digits < 0 ? c.correct_digits : std::min(out.correct_digits, c.correct_digits);
    const double e = std::stod(c.absolute_error);
    if (e > largest) {
      largest = e;
      out.absolute_error = c.absolute_error;
    }
  }
  out.verdict = any_fail ? Verdict::fail : (all_pass ? Verdict::pass : Verdict::uncertified);
  if (out.verdict == Verdict::pass) out.reason.clear();
  return out;
}

EscapeVerdict TrajectoryChecker::finish(const std::optional<EscapeClaim>& claim, const std::string& last_sample_time) {
  State& s = *state_;
  // Cover the whole horizon (or up to the escape, or where the run stops).
  s.advance(s.horizon);
  EscapeVerdict out;
  // What is proved: |q| < 1 on [0, horizon] (no escape), before the escape, or
  // before the time the run stopped at.
  if (s.escape) {
    out.t_escape = rounded(*s.escape, 15);
    out.proved = "escape at t = " + out.t_escape + " (enclosure " + bounds(*s.escape, 20) + ")";
  } else if (!s.stopped.empty()) {
    out.proved = "undecided: " + s.stopped_reason();
  } else {
    out.proved = "no escape up to t = " + s.setup.problem.T.text();
  }
  // |q| < 1 proved at every time in the interval x.
  auto inside_at = [&](const Interval& x) {
    if (s.escape) return upper(x) < lower(*s.escape);
    if (!s.stopped.empty()) return upper(x) < lower(s.stopped_at);
    return upper(x) <= upper(s.horizon);  // the last step reaches sup horizon at least (ValidatedFlow::enclose)
  };
  if (!claim) return out;
  out.stated = true;
  const Tolerance& tolerance = s.setup.tolerance;
  if (!claim->at) {
    out.theirs = "no escape up to t = " + last_sample_time;
    const Interval L = ExactDecimal::parse(last_sample_time)->to_interval();
    if (s.escape && upper(*s.escape) < lower(L)) {
      out.verdict = Verdict::fail;
      out.message = "your trajectory sees no escape up to t = " + last_sample_time +
                    ", which is wrong: the true orbit escapes at t = " + out.t_escape;
    } else if (inside_at(L)) {
      out.verdict = Verdict::pass;
      out.message = "no escape up to t = " + last_sample_time + ", proved";
    } else {
      out.verdict = Verdict::uncertified;
      out.message = s.escape ? "the true escape time cannot be separated from your last sample at this precision"
                             : s.stopped_reason();
    }
    return out;
  }
  const std::string& at = *claim->at;
  out.theirs = "escape at t = " + at;
  const ExactDecimal theirs = *ExactDecimal::parse(at);
  if (s.escape) {
    const Decision d = decide(*s.escape, theirs, tolerance, s.scope.precision());
    const Interval error = abs(theirs.to_interval() - *s.escape);
    out.correct_digits = correct_significant_digits(*s.escape, upper(error), std::max(theirs.significant_digits(), tolerance.digits));
    if (!d.verdict) {
      out.verdict = Verdict::uncertified;
      out.message = "the escape time's enclosure " + bounds(*s.escape, 20) + " does not decide your escape at t = " + at;
    } else if (*d.verdict == Verdict::pass) {
      out.verdict = Verdict::pass;
      out.message = "your escape at t = " + at + " is right (" + std::to_string(out.correct_digits) +
                    " correct digits): the true orbit escapes at t = " + out.t_escape;
    } else {
      out.verdict = Verdict::fail;
      out.message = "your escape at t = " + at + " is wrong (" + std::to_string(out.correct_digits) +
                    " correct digits; " + d.reason + "): the true orbit escapes at " + out.t_escape;
    }
  } else if (inside_at(theirs.to_interval())) {
    out.verdict = Verdict::fail;
    out.message = "your escape at t = " + at + " is wrong: the true orbit stays in the well through t = " +
                  (s.stopped.empty() ? s.setup.problem.T.text() : lower_string(s.stopped_at, 10)) +
                  " (proved; --horizon runs on to find its escape)";
  } else {
    out.verdict = Verdict::uncertified;
    out.message = s.stopped_reason();
  }
  return out;
}

}  // namespace qwell
