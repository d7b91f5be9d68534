// The Sec. 7 claims (Figs. 13-15), decided by reading the committed reference
// runs in tables/simulation/ (compiled in), so `qwell verify` stays fast. The
// rules (escape classification, agreement thresholds) are the ones fixed in
// tables/simulation/README.md before the runs were looked at.
#pragma once

#include <map>
#include <string>

#include "verdict.hpp"

namespace qwell::verify {

// File name -> contents of tables/simulation/*.csv at build time.
const std::map<std::string, std::string>& simulation_tables();
// File name -> contents of tables/certified/*.json and *_summary.csv at build time (the proved verdicts, issue 13).
const std::map<std::string, std::string>& certified_tables();

ClaimResult decide_simulation_claim(const Claim& claim, const CheckContext& context);

}  // namespace qwell::verify
