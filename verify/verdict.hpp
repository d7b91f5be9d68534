// What the checker concludes about one claim, and the evidence for it.
#pragma once

#include <memory>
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
// wording: right in substance, but its wording or terminology is inconsistent
// with the paper's own (the result carries the replacement text and a class
// of kWordingClasses); not an erratum. definition: the paper defines
// something there is nothing to check but its consistency. vacuous: the
// record's check gave holds or erratum, but no perturbation of what it
// decides from flips it (qwell verify --mutations): its verdict could not have
// come out otherwise, so it is counted as neither.
enum class Verdict { holds, erratum, wording, definition, undecided, vacuous, awaiting, unverified };
inline const std::vector<Verdict> kVerdicts = {Verdict::holds,     Verdict::erratum, Verdict::wording,
                                               Verdict::definition, Verdict::undecided, Verdict::vacuous,
                                               Verdict::awaiting,  Verdict::unverified};

// What kind of slip an erratum is.
inline const std::vector<std::string> kErratumClasses = {
    "typo", "sign", "missing factor", "wrong rounding", "wrong citation", "wrong claim",
    "approximation stated as equality"};
// What kind of inconsistency a `wording` verdict is (not counted among the errata).
inline const std::vector<std::string> kWordingClasses = {"terminology", "wording"};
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
  std::string correction;  // erratum: the statement that holds; wording: the replacement text
  std::string erratum_class;  // errata: one of kErratumClasses; wording: one of kWordingClasses
  std::string detail;         // printed numbers: truncated, off by k units, wrong
  long digits = 0;         // digits of the numeric verification (0: exact/symbolic only)
  // Filled by checks that evaluate their own robustness set (simulation records) or mutations.
  std::vector<Perturbation> perturbations;
  // erratum: the record as it would have to read for its statement to hold (the correction in the catalogue's
  // own fields), when the fields can express it; qwell verify --mutations checks that it does hold, so an
  // erratum whose check could not have said holds is shown vacuous.
  std::shared_ptr<const Claim> corrected;
};

struct CheckContext {
  long digits = 50;  // working digits for numeric verification
  // A rule perturbation (qwell verify --mutations): the name of one of the
  // perturbations the record's check declares (rule_perturbations), applied to
  // the rule or boundary it tests; empty in a normal run.
  std::string rule;
};

}  // namespace qwell::verify
