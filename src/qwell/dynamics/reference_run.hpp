// The reference mode: a verdict of Eq. (2) that does not depend on the
// integrator. A double-precision pilot with the first variation gives the
// sensitivity G; the run at P = tol_digits + log10 G + guard digits is repeated
// at 2P. The result is converged when both agree on escaped-or-not and, to the
// relative tolerance, on the escape time, max |q|, max H0 (and the first-beat
// maximal energy); otherwise P is raised (from the first variation of the
// P-digit run when it asks for more, then by doubling) up to the digit
// budget, and past it the result is unresolved, with the digits reached.
#pragma once

#include <vector>

#include "qwell/dynamics/escape_run.hpp"

namespace qwell {

struct ReferenceOptions {
  double tolerance = 1e-10;   // relative
  long max_digits = 400;      // budget for the higher run
  long guard_digits = 10;     // beyond tol_digits + log10(growth)
  long min_digits = 20;
  long start_digits = 0;      // > 0: the first run's digits, instead of the pilot's estimate
};

EscapeResult reference_escape(const EscapeProblem& problem, const ReferenceOptions& options = {});

// One double-precision Taylor run (an estimate), with the first variation.
EscapeResult taylor_double_escape(const EscapeProblem& problem);

// Eq. (2)'s history from rest, sampled every `interval`, from a Real run at
// `digits` (or double when digits <= 16).
struct History {
  std::vector<double> t, q, p;
  bool escaped = false;
  double t_end = 0;
};
History simulate_history(const EscapeProblem& problem, double interval, long digits);

}  // namespace qwell
