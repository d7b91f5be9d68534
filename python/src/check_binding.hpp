// qwell.check: rows of another implementation against the certified
// references, by the check library (src/qwell/check), with the verdicts and
// the JSON row form of `qwell check --format json`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "qwell/check/check_rows.hpp"

namespace qwell::python {

// qwell.check's tolerance keyword arguments, as given (None: not given).
struct TolerancePicks {
  std::optional<std::string> tolerance;  // None or "faithful"
  std::optional<long> digits;
  std::optional<std::string> rel_tol, abs_tol, ulps;  // decimal strings
  bool faithful_binary64 = false, faithful_binary32 = false;
  std::optional<long> format_bits;  // 64 or 32: of ulps and of every row's ulp figures
};

// The tolerance from the keyword arguments, one small function so that new
// modes of the check library are added here only; the same rules and
// messages as `qwell check`'s options, with the keywords' names.
// Throws std::invalid_argument (ValueError) for more than one, or a bad value.
Tolerance tolerance_from(const TolerancePicks& picks);

struct CheckRow {
  std::string expr, value;  // as the JSON input of `qwell check` has them
};

struct CheckReport {
  std::string tolerance;          // Tolerance::describe()
  std::string ulps_format;        // "binary64" or "binary32": the format of every row's ulps
  std::vector<std::string> rows;  // each row exactly as the CLI's JSON report prints it
  std::string functions;          // the JSON report's "functions": per function, the errors in ulps
  std::string hint;               // its "hint" ('' when it has none)
  long passed = 0, failed = 0, uncertified = 0;
};

// The rows, read by the check library's own reader (as the JSON array
// [{"expr": ..., "value": ...}] with row i on line i + 1, file name "rows"),
// validated whole first (std::invalid_argument "rows:LINE: ..."), then checked.
// Call without the GIL.
CheckReport check_rows(const std::vector<CheckRow>& rows, const Tolerance& tolerance);

}  // namespace qwell::python
