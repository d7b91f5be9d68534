#include "qwell/precision/working_precision.hpp"

#include <boost/multiprecision/detail/digits.hpp>
#include <cmath>

#include "qwell/precision/types.hpp"

namespace qwell {

namespace {
constexpr double kLog2Of10 = 3.32192809488736234787;
// Boost sets precision in decimal digits and maps d digits to about d*3.32+2
// bits; asking for one more digit than bits/3.32 always gives at least `bits`.
unsigned digits10_covering(long bits) {
  return static_cast<unsigned>(std::ceil(static_cast<double>(bits) / kLog2Of10)) + 1;
}
}  // namespace

long bits_for_digits(long digits, long guard_bits) {
  return static_cast<long>(std::ceil(static_cast<double>(digits) * kLog2Of10)) + guard_bits;
}

long digits_for_bits(long bits) {
  return static_cast<long>(std::floor(static_cast<double>(bits) / kLog2Of10));
}

Precision Precision::of_bits(long bits) {
  const unsigned digits10 = digits10_covering(bits);
  // The map mpfr_float_backend and mpfi_float_backend apply to a decimal
  // precision when they allocate (boost/multiprecision/mpfi.hpp).
  return {digits10, static_cast<long>(boost::multiprecision::detail::digits10_2_2(digits10))};
}

long Precision::digits() const { return digits_for_bits(bits_); }

PrecisionScope::PrecisionScope(const Precision& precision)
    : precision_(precision),
      saved_real_digits10_(Real::thread_default_precision()),
      saved_interval_digits10_(Interval::thread_default_precision()) {
  Real::thread_default_precision(precision.boost_digits10());
  Interval::thread_default_precision(precision.boost_digits10());
}

PrecisionScope::~PrecisionScope() {
  Real::thread_default_precision(saved_real_digits10_);
  Interval::thread_default_precision(saved_interval_digits10_);
}

}  // namespace qwell
