// The certify loop: evaluate an enclosure, and if it does not decide the
// correctly rounded N-digit decimal, raise the working precision and retry.
// Past the bound it says so (certified == false) instead of printing digits it
// cannot vouch for.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "qwell/precision/types.hpp"

namespace qwell {

// Thrown by an evaluation that cannot decide a comparison (which side of a
// threshold, which root) at the current precision; the certify loop retries
// at a higher precision.
struct PrecisionTooLow : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CertifiedValue {
  std::string value;    // N significant digits; correctly rounded iff certified
  std::string radius;   // the true value lies in [value - radius, value + radius]
  bool certified = false;
  bool enclosed = false;  // an enclosure was obtained (value and radius are set)
  std::string reason;     // why not certified, when not
  long bits = 0;        // working precision of the final attempt
  Interval enclosure;   // the final enclosure (at `bits`), when enclosed
};

// The precision budget of one certified evaluation: the bits for the digits
// asked (bits_for_digits) plus kPrecisionBudgetExtraBits, tried in
// kPrecisionAttempts steps of growing size (64, 256, 1024, 4096, 16384 bits).
constexpr int kPrecisionAttempts = 6;
constexpr long kPrecisionBudgetExtraBits = 21824;

// `evaluate` is called inside a PrecisionScope and must return an enclosure of
// the same true value at every precision. Never throws PrecisionTooLow: past
// the budget the result is not certified and `reason` says why.
CertifiedValue certify(const std::function<Interval()>& evaluate, long digits);

// Rounds an enclosure already in hand (no retry).
CertifiedValue describe(const Interval& enclosure, long digits);

}  // namespace qwell
