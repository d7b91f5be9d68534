// Tolerances and certified verdicts for `qwell check` (and every command that
// judges another implementation's value against a certified enclosure).
//
// A verdict is decided from the reference's enclosure x and the supplied
// value v taken as an exact decimal: pass only when every point of x passes,
// fail only when every point fails, otherwise undecided (the caller refines
// the reference, or reports UNCERTIFIED). An enclosure that is a single point
// is decided in exact rational arithmetic, so a value exactly on a
// tolerance's boundary (a clipped 1, one unit of the last digit off) gets its
// verdict rather than "undecided".
//
// Errors in ulps use Harrison's definition, as Muller et al.'s "Handbook of
// Floating-Point Arithmetic" gives it: ulp(x) is the distance between the
// two closest format numbers a <= x <= b, a != b (the exponent unbounded
// above), taken at the true value x. For 2^e <= |x| < 2^(e+1) that is
// 2^(max(e, emin) - p + 1), except at x = 2^e exactly (e > emin), where it is
// half that; ulp(0) is the smallest subnormal. With it, an error of at most
// half an ulp means exactly "correctly rounded" (ties either way), also at a
// power of two, where Goldberg's definition would let the lower neighbour
// pass. binary64: p = 53, emin = -1022; binary32: p = 24, emin = -126. A true
// value at or beyond 2^(emax + 1) is not representable in the format. The
// supplied decimal is read as its round-to-nearest value in the format
// (exactly when representable), by MPFR with the format's precision,
// exponent range and subnormals (mpfr_subnormalize).
#pragma once

#include <optional>
#include <string>

#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// What a pybind11 module or another command fills to choose a tolerance.
struct Tolerance {
  // faithful: the value is within one unit of its own last digit of the true
  //   value, and within one unit of that digit position at the true value's
  //   magnitude: it is one of the two decimals with as many significant
  //   digits that bracket the true value (faithful rounding; the sign right);
  // digits: at least `digits` correct significant digits (Higham: |error|
  //   <= 0.5 * 10^(E - digits + 1), E the true value's decimal exponent);
  // relative / absolute: the error is within `bound`;
  // ulps: the value read in the binary format is within `bound` ulps of the
  //   true value (the ulp at the true value; `bound` 0.5: correctly rounded);
  // faithful_binary: the value read in the binary format is one of the two
  //   format numbers that bracket the true value.
  enum class Kind { faithful, digits, relative, absolute, ulps, faithful_binary };
  Kind kind = Kind::faithful;
  long digits = 0;
  std::string bound;     // an exact decimal, for relative / absolute / ulps
  int format_bits = 64;  // 64 (binary64) or 32 (binary32): for ulps, faithful_binary and every row's ulp figures
  std::string describe() const;
  bool binary() const { return kind == Kind::ulps || kind == Kind::faithful_binary; }
};

// An IEEE 754 binary interchange format.
struct BinaryFormat {
  int precision;  // p, bits of the significand including the hidden one
  long emin;      // the smallest normal exponent
  long emax;      // the largest exponent
  const char* name;
};
// 64 or 32; throws std::invalid_argument otherwise.
const BinaryFormat& binary_format(int bits);

enum class Verdict { pass, fail, uncertified };
std::string verdict_name(Verdict v);  // "PASS", "FAIL", "UNCERTIFIED"

struct Decision {
  std::optional<Verdict> verdict;  // nothing: the enclosure does not decide
  std::string reason;              // why it failed
};

// The verdict from the reference enclosure `x` and the supplied exact
// decimal, its thresholds rounded outward to `precision` (an enclosure that
// is a point: exactly).
Decision decide(const Interval& x, const ExactDecimal& theirs, const Tolerance& tolerance, const Precision& precision);

// The digit count at which the tolerance's threshold lies (for a value with
// `supplied` significant digits): how accurate a reference deciding the row
// must be, about.
long threshold_digits(const Tolerance& tolerance, long supplied);

// The number of correct significant digits (Higham): the largest d with
// |error| <= 0.5 * 10^(E - d + 1), E the decimal exponent of the reference's
// leading digit, clamped to [0, cap]. Taken from the error's upper bound and
// the reference's lower bound, so it never overstates.
long correct_significant_digits(const Interval& reference, const Real& error_bound, long cap);

// A row's error in units in the last place of a binary format, with certified
// bounds, and whether it is correctly rounded and faithful (nothing: the
// enclosure does not decide).
struct UlpFigures {
  bool known = false;               // false: the enclosure is not finite
  bool representable = true;        // false: the true value is beyond the format's range
  bool value_overflows = false;     // the supplied value rounds to infinity in the format
  std::string ulps;                 // upper bound of |error| / ulp(true value), 3 significant digits, upward
  std::optional<bool> correctly_rounded;
  std::optional<bool> faithful;
  // A short text for reports: "0.731", "not representable in binary64", ...
  std::string text(const BinaryFormat& format) const;
};
UlpFigures ulp_figures(const Interval& x, const ExactDecimal& theirs, const BinaryFormat& format);

}  // namespace qwell
