// Printing enclosures as decimals that are correct.
//
// round_to_digits(x, N) returns the N-significant-digit decimal that the true
// value (any point of x) rounds to, or nothing when x straddles a rounding
// boundary and so does not decide it. Rounding to nearest is monotone, so if
// both endpoints round to the same decimal, every point of x does.
#pragma once

#include <optional>
#include <string>

#include "qwell/precision/types.hpp"

namespace qwell {

// The correctly rounded N-digit decimal of the value enclosed by x, formatted
// plainly ("0.125") when its decimal exponent is in [-5, N), otherwise in
// scientific notation ("1.23e-69"). An exact zero prints as "0".
std::optional<std::string> round_to_digits(const Interval& x, long digits);

// The N-digit truncation (toward zero) of the value enclosed by x, or nothing
// when x straddles a truncation boundary.
std::optional<std::string> truncate_to_digits(const Interval& x, long digits);

// A radius r, printed with two significant digits rounded up, such that the
// whole enclosure x lies within [v - r, v + r] for the printed decimal v.
std::string radius_string(const Interval& x, const std::string& printed_value);

// The correctly rounded N-digit decimal and its radius (as round_to_digits
// and radius_string give them) decided in one pass: x is scaled once by an
// exact power of ten and both endpoints are rounded to integers, so a
// 10^6-digit value is converted to decimal once instead of three times. The
// radius's two digits may exceed radius_string's by one unit (it is rounded
// up from a scaled enclosure); it is never smaller than the true distance.
struct RoundedDecimal {
  std::string value;
  std::string radius;
};
std::optional<RoundedDecimal> round_with_radius(const Interval& x, long digits);

// Format a Real to N significant digits (round to nearest). For estimates and
// diagnostics only: no claim of correctness beyond the Real itself.
std::string format_real(const Real& x, long digits);

// Lower and upper bound of x, rounded outward to N significant digits.
std::string lower_string(const Interval& x, long digits);
std::string upper_string(const Interval& x, long digits);

}  // namespace qwell
