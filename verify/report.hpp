// Rendering the checker's results: a terminal table, JSON, Markdown.
#pragma once

#include <string>
#include <vector>

#include "verdict.hpp"

namespace qwell::verify {

std::string summary_line(const std::vector<ClaimResult>& results);
std::string report_text(const std::vector<ClaimResult>& results);
std::string report_json(const std::vector<ClaimResult>& results, long digits);
// Deterministic (no timings): committed as tables/verification-report.md.
std::string report_markdown(const std::vector<ClaimResult>& results, long digits);

}  // namespace qwell::verify
