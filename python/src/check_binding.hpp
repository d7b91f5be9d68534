// qwell.check: rows of another implementation against the certified
// references, by the check library (src/qwell/check), with the verdicts and
// the JSON row form of `qwell check --format json`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qwell/check/check_rows.hpp"

namespace qwell::python {

// The tolerance from the keyword arguments, one small function so that new
// modes of the check library (for example ulps) are added here only.
// Throws std::invalid_argument (ValueError) for more than one, or a bad value.
Tolerance tolerance_from(const std::optional<std::string>& tolerance, const std::optional<long>& digits,
                         const std::optional<std::string>& rel_tol, const std::optional<std::string>& abs_tol);

struct CheckRow {
  std::string expr, value;  // as the JSON input of `qwell check` has them
};

struct CheckReport {
  std::string tolerance;          // Tolerance::describe()
  std::vector<std::string> rows;  // each row exactly as the CLI's JSON report prints it
  long passed = 0, failed = 0, uncertified = 0;
};

// The rows, read by the check library's own reader (as the JSON array
// [{"expr": ..., "value": ...}] with row i on line i + 1, file name "rows"),
// validated whole first (std::invalid_argument "rows:LINE: ..."), then checked.
// Call without the GIL.
CheckReport check_rows(const std::vector<CheckRow>& rows, const Tolerance& tolerance);

}  // namespace qwell::python
