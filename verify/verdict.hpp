// What the checker concludes about one claim, and the evidence for it.
#pragma once

#include <string>
#include <vector>

#include "catalogue.hpp"

namespace qwell::verify {

// holds: the statement is right. erratum: it is wrong or inconsistent (the
// result carries the statement that holds). undecided: a final verdict -- the
// evidence does not force either reading (it flips inside the record's
// robustness set, or the comparators disagree); the evidence names what
// flipped it and what would decide it. awaiting: deciding it needs a
// capability qwell does not have yet. unverified: the checker could not
// decide -- a failure of ours, never counted as a pass.
enum class Verdict { holds, erratum, undecided, awaiting, unverified };

// What kind of slip an erratum is.
inline const std::vector<std::string> kErratumClasses = {
    "typo", "sign", "missing factor", "wrong rounding", "wrong citation", "wrong claim",
    "approximation stated as equality"};
std::string verdict_name(Verdict v);

// One perturbation of what a record decides from (a printed digit, a coefficient, a rule or cutoff, a point of
// a simulation record's robustness set) and the verdict the record's check gives under it. A record whose
// check no perturbation flips is vacuous: its verdict could not have come out otherwise.
struct Perturbation {
  std::string what;  // e.g. "printed 0.2217 -> 0.2218", "f = 0.2185 (low end of the printed box)", "phase sin (Eq. (4))"
  Verdict verdict = Verdict::unverified;
};

struct ClaimResult {
  const Claim* claim = nullptr;
  Verdict verdict = Verdict::unverified;
  std::string evidence;    // one line: a residual, a route agreement, a rounding class
  std::string correction;  // erratum: the statement that holds
  std::string erratum_class;  // errata: one of kErratumClasses
  std::string detail;         // printed numbers: truncated, off by k units, wrong
  long digits = 0;         // digits of the numeric verification (0: exact/symbolic only)
  // Filled by checks that evaluate their own robustness set (simulation records) or mutations.
  std::vector<Perturbation> perturbations;
};

struct CheckContext {
  long digits = 50;  // working digits for numeric verification
};

}  // namespace qwell::verify
