// The per-function summary of a check in ulps (issue 22): what a library's
// maintainer pastes into a bug report, and the one note for double-precision
// implementations judged in the decimal default. One tally for every reporter
// (the command's text, JSON and JUnit, and the Python module).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "qwell/check/check_rows.hpp"
#include "qwell/check/check_tolerance.hpp"

namespace qwell {

// One function (the name of the call) over its value rows: the largest error
// in ulps and its row, how many rows are correctly rounded and faithful.
struct FunctionUlps {
  std::string function;
  long rows = 0;
  std::string max_ulps;       // the largest upper bound shown; empty: none known
  bool max_infinite = false;  // a row not representable, or a value read as infinity
  long max_line = 0;
  long correctly_rounded = 0, faithful = 0, undecided_correctly_rounded = 0, undecided_faithful = 0;
  void add(const UlpFigures& f, long line, const BinaryFormat& format);
};

class UlpSummary {
 public:
  UlpSummary(const Tolerance& tolerance, const BinaryFormat& format) : tolerance_(tolerance), format_(format) {}
  // A value row of `function` at `line`, with its verdict.
  void add(const std::string& function, long line, const ItemVerdict& verdict);
  const std::vector<FunctionUlps>& functions() const { return functions_; }
  // Rows the decimal default failed although they have a double's 16 or 17
  // digits and are faithful in binary64; 0 outside the default.
  long double_precision_rows() const { return double_precision_rows_; }
  // The note for those rows (empty when there are none).
  std::string double_precision_hint() const;

 private:
  Tolerance tolerance_;
  const BinaryFormat& format_;
  std::vector<FunctionUlps> functions_;  // in order of first appearance
  std::map<std::string, std::size_t> function_at_;
  long double_precision_rows_ = 0;
};

}  // namespace qwell
