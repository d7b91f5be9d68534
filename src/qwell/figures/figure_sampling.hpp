// Sampling the model at interval precision for a figure: the precision loop
// and the decimals a data file prints. Apart from figure_support.hpp so that
// only the builders that need Boost.Multiprecision include it.
#pragma once

#include <functional>
#include <string>

#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::figures {

// Runs `body` at a precision good for `digits` digits (handed to it, and in
// a PrecisionScope of it), and again at doubled precision while it throws
// PrecisionTooLow (a few times at most).
void with_rising_precision(long digits, const std::function<void(const Precision&)>& body);
// The correctly rounded `digits`-digit decimal of the value x encloses, or
// "0" for an enclosure of zero narrower than 10^(-2 digits) (no N-digit
// decimal is decidable there); throws PrecisionTooLow when x does not decide.
std::string rounded(const Interval& x, long digits);

// The exact decimal `text` enclosed at `precision`.
Interval exact(const std::string& text, const Precision& precision);

}  // namespace qwell::figures
