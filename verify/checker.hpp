// The checker: decides every claim of the catalogue by computation.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "verdict.hpp"

namespace qwell::verify {

// Runs the claims (all, or those whose id is in `only`) at `context.digits`.
// Every verdict is computed here; a check that throws is `unverified`.
std::vector<ClaimResult> run_checks(const std::vector<Claim>& claims, const CheckContext& context,
                                    const std::vector<std::string>& only = {});

// One claim, for tests that inject a corrupted record.
ClaimResult check_claim(const Claim& claim, const CheckContext& context);

std::map<Verdict, long> count_verdicts(const std::vector<ClaimResult>& results);

// Errata counted once per slip: records linked by same_as count as one.
long distinct_errata(const std::vector<ClaimResult>& results);

}  // namespace qwell::verify
