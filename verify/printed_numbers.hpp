// Classifying a decimal the paper prints against the certified value it
// claims: correctly rounded at its printed digits, truncated rather than
// rounded, off by k units in the last printed place, or wrong.
#pragma once

#include <string>

#include "qwell/precision/types.hpp"

namespace qwell::verify {

struct PrintedClass {
  enum class Kind { correctly_rounded, truncated, off_by_units, wrong };
  Kind kind = Kind::wrong;
  long units = 0;         // off_by_units: printed - correct, in units of the last printed place (|units| <= 3; more is wrong)
  std::string correct;    // the correctly rounded value at the printed digits
  std::string erratum_class() const;  // "" when correctly rounded
};

// `value` must enclose the true value tightly enough to decide the rounding
// at the printed digits (throws PrecisionTooLow otherwise).
PrintedClass classify_printed(const std::string& printed, const Interval& value);

}  // namespace qwell::verify
