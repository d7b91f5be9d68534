// A decimal number exactly as the user typed it: "1.184" means 1184/1000,
// never the nearest double. Parsing never goes through floating point.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

// The largest decimal exponent magnitude an input may carry (1e100000).
constexpr long kMaxDecimalExponent = 100000;

class ExactDecimal {
 public:
  // Accepts [+-]digits[.digits][(e|E)[+-]digits], at least one digit in the
  // mantissa, exponent magnitude at most kMaxDecimalExponent. Returns nullopt otherwise.
  static std::optional<ExactDecimal> parse(std::string_view text);

  // The exact value as a reduced fraction "p/q" (or "p"), for exact algebra.
  std::string rational_string() const;
  // Sign of (value - n), exactly: -1, 0 or 1.
  int compare(long n) const;
  // Sign of (value - other), exactly.
  int compare_exact(const ExactDecimal& other) const;
  // The tightest enclosure of the exact value at `precision`.
  Interval to_interval(const Precision& precision) const;
  // The same at the precision of the enclosing PrecisionScope (for code that
  // runs inside one its caller entered from an explicit Precision).
  Interval to_interval() const;
  // Significant digits the text supplies (leading zeros do not count;
  // trailing zeros do: "0.2500" supplies 4). Zero supplies the digits typed.
  long significant_digits() const { return significant_digits_; }
  bool is_zero() const { return digits_.find_first_not_of('0') == std::string::npos; }
  bool negative() const { return negative_ && !is_zero(); }
  // Decimal exponent of the leading significant digit (value ~ d.ddd x 10^e).
  long leading_exponent() const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  bool negative_ = false;
  std::string digits_;  // all mantissa digits, leading zeros stripped ("0" for zero)
  long exponent_ = 0;   // value = digits_ * 10^exponent_
  long significant_digits_ = 0;
};

}  // namespace qwell
