// qwell verify --mutations: every record re-decided under perturbations of
// what it decides from, to show its check can fail. A record no perturbation
// flips is vacuous: its holds or erratum could not have come out otherwise.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "verdict.hpp"

namespace qwell::verify {

// The perturbations of a record's own fields: a printed decimal by one unit in
// its last digit; each integer, sign and exponent of a printed form; each
// categorical field (mechanism, sign, region, count, root, branch, line, ...)
// to each of its other values. (what, the perturbed record).
std::vector<std::pair<std::string, Claim>> field_perturbations(const Claim& claim);

// `decimal` moved by `units` in its last printed digit ("0.2509", +1 -> "0.2510").
std::string add_last_unit(const std::string& decimal, int units);

struct MutationRow {
  const Claim* claim = nullptr;
  Verdict verdict = Verdict::unverified;  // of the normal run
  std::vector<Perturbation> perturbations;
  long flips = 0;        // perturbations whose verdict is decided and differs
  std::string vacuous;   // holds/erratum that nothing flips: why ("" otherwise)
};

// Runs every perturbation of each result's record (simulation records: the
// perturbations their own check ran over its robustness set); the results'
// verdicts become vacuous where nothing flips them.
std::vector<MutationRow> run_mutations(std::vector<ClaimResult>& results, const CheckContext& context);

std::string mutations_markdown(const std::vector<MutationRow>& rows, long digits);
std::string mutations_text(const std::vector<MutationRow>& rows);

}  // namespace qwell::verify
