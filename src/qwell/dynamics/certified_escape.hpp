// The certified escape verdict for Eq. (2) with criterion Eq. (3): a proof,
// by validated interval Taylor integration (interval_taylor.hpp) of the set
// carried in Lohner's form (lohner_enclosure.hpp), of one of
//   escape     - t_escape encloses the first time |q| = edge, and |q| < edge is
//                proved on [0, lower(t_escape)]; max |q| over [0, t_escape] is
//                then exactly edge, and max_energy encloses max H0 over it;
//   no_escape  - |q| < edge is proved on [0, T], with enclosures of max |q| and
//                max H0 = p^2/2 + q^4 over [0, T] (max |q|'s upper end the
//                proof's own bound, below edge);
//   undecided  - neither at this precision; enclosed_until says how far the
//                trajectory was enclosed, and `reason` why it stopped.
// Exact inputs (ExactDecimal) enter as enclosures at the working precision.
#pragma once

#include <string>

#include "qwell/dynamics/escape_run.hpp"
#include "qwell/dynamics/interval_taylor.hpp"

namespace qwell {

enum class CertifiedVerdict { escape, no_escape, undecided };
std::string certified_verdict_name(CertifiedVerdict v);  // "escape", "no-escape", "undecided"

struct CertifiedEscapeOptions {
  long digits = 40;               // working precision (decimal digits) and the Taylor order it implies
  ExactDecimal q0 = *ExactDecimal::parse("0"), p0 = *ExactDecimal::parse("0");  // the start (rest)
  ExactDecimal edge = *ExactDecimal::parse("1");  // the well's edge, Eq. (3)
  double max_hull_width = 1e-6;   // give up (undecided) once the set is wider than this
  int max_bisections = 48;        // depth of the range-bound subdivisions in one step
  double max_tolerance = 1e-15;   // the coarsest target width of the max |q| and max H0 enclosures (refined to the set's width)
  double step_factor = 1;         // scales the step heuristic (tests use > 1 to provoke the HOE test)
  ProofMutation mutation;         // tests only
};

struct CertifiedEscapeResult {
  CertifiedVerdict verdict = CertifiedVerdict::undecided;
  Interval t_escape;         // escape: the first time |q| = edge
  bool escape_unique = false;  // escape: interval Newton proved a single crossing in t_escape
  Interval enclosed_until;   // the time the last enclosure is valid at (T for no_escape)
  Interval max_abs_q;        // no_escape: over [0, T]; escape: edge (over [0, t_escape])
  Interval max_energy;       // max H0 over [0, T] (no_escape) or [0, t_escape] (escape)
  Interval q_end, p_end;     // no_escape: the state at enclosed_until
  long digits_used = 0;
  long steps = 0;
  double final_width = 0;    // the set's largest width at the end
  std::string reason;        // undecided: why
};

// Thread-safe: works at Precision::for_digits(options.digits), under its own
// PrecisionScope. The result's intervals keep that precision wherever they
// are copied (tests/test_precision_context.cpp).
// The working digits a certified run needs when the first variation grows by
// 10^log10_growth: max(30, 25 + ceil(log10 growth)) (`escape --certify`'s rule).
long certified_digits_for_growth(double log10_growth);

CertifiedEscapeResult certified_escape(const EscapeProblem& problem, const CertifiedEscapeOptions& options = {});

}  // namespace qwell
