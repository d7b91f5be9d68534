// The Sec. 7 claims (Figs. 13-15), decided by reading the committed reference
// runs in tables/simulation/ (compiled in), so `qwell verify` stays fast. The
// rules (escape classification, agreement thresholds) are the ones fixed in
// tables/simulation/README.md; every record is decided over its robustness set
// (issue 24: the box of its printed digits, both forcing conventions, thresholds a
// factor 2 each way) and is undecided where the verdict flips inside it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "verdict.hpp"

namespace qwell::verify {

// File name -> contents of tables/simulation/*.csv at build time.
const std::map<std::string, std::string>& simulation_tables();
// File name -> contents of tables/certified/*.json and *_summary.csv at build time (the proved verdicts, issue 13).
const std::map<std::string, std::string>& certified_tables();

ClaimResult decide_simulation_claim(const Claim& claim, const CheckContext& context);
// The rule perturbations the simulation checks understand (qwell verify --mutations), by check name.
void add_simulation_rule_perturbations();

// A record's verdict over its robustness set (issue 24): holds or erratum only when every point of the set gives
// it (the first point is the nominal reading); undecided when they differ or the nominal point decides nothing;
// awaiting when every point awaits.
Verdict robust_verdict(const std::vector<Perturbation>& set);

// One line of fixed Omega along increasing f (escaped or not at each f): transitions between neighbours,
// alternations (transitions beyond the first crossing) and whether the line is monotone (no escape, then escape).
struct ThresholdLine {
  long transitions = 0, alternations = 0;
  bool monotone = true;
};
ThresholdLine threshold_line(const std::vector<bool>& escaped_along_f);

}  // namespace qwell::verify
