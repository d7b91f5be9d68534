// One function's row of a check's JSON "functions" (qwell check --format json and
// the Python module's report): header-only, for the callers that already use
// nlohmann::json, so the check library itself does not depend on it.
#pragma once

#include <nlohmann/json.hpp>

#include "qwell/check/ulp_summary.hpp"

namespace qwell {

inline nlohmann::ordered_json function_ulps_json(const FunctionUlps& f) {
  nlohmann::ordered_json j;
  j["function"] = f.function;
  j["rows"] = f.rows;
  j["max_ulps"] = f.max_ulps.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(f.max_ulps);
  j["max_ulps_line"] = f.max_line;
  j["correctly_rounded"] = f.correctly_rounded;
  j["faithful"] = f.faithful;
  j["undecided_correctly_rounded"] = f.undecided_correctly_rounded;
  j["undecided_faithful"] = f.undecided_faithful;
  return j;
}

}  // namespace qwell
