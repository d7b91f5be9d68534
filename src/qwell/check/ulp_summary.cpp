#include "qwell/check/ulp_summary.hpp"

#include "qwell/precision/exact_decimal.hpp"

namespace qwell {

void FunctionUlps::add(const UlpFigures& f, long line, const BinaryFormat& format) {
  ++rows;
  if (f.correctly_rounded) correctly_rounded += *f.correctly_rounded;
  else ++undecided_correctly_rounded;
  if (f.faithful) faithful += *f.faithful;
  else ++undecided_faithful;
  if (!f.known || max_infinite) return;
  if (!f.representable || f.value_overflows) {
    max_infinite = true;
    max_ulps = f.text(format);
    max_line = line;
    return;
  }
  const auto shown = ExactDecimal::parse(f.ulps);
  if (!shown) return;
  if (max_ulps.empty() || shown->compare_exact(*ExactDecimal::parse(max_ulps)) > 0) {
    max_ulps = f.ulps;
    max_line = line;
  }
}

void UlpSummary::add(const std::string& function, long line, const ItemVerdict& verdict) {
  auto [it, added] = function_at_.emplace(function, functions_.size());
  if (added) {
    functions_.emplace_back();
    functions_.back().function = function;
  }
  functions_[it->second].add(verdict.ulps, line, format_);
  if (tolerance_.kind == Tolerance::Kind::faithful && format_.precision == 53 && verdict.verdict == Verdict::fail &&
      (verdict.supplied_digits == 16 || verdict.supplied_digits == 17) && verdict.ulps.faithful.value_or(false))
    ++double_precision_rows_;
}

std::string UlpSummary::double_precision_hint() const {
  const long n = double_precision_rows_;
  if (n == 0) return "";
  return std::to_string(n) + " failed " + (n == 1 ? "row has" : "rows have") +
         " 16 or 17 significant digits, as a shortest round-trip double has, and " + (n == 1 ? "is" : "are") +
         " faithful in binary64 (one of the two doubles that bracket the true value): to judge a double-precision "
         "implementation as doubles, use --faithful-binary64 (or --ulps 1)";
}

}  // namespace qwell
