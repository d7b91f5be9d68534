#include "qwell/precision/working_precision.hpp"

#include <array>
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

PrecisionScope::PrecisionScope(long bits)
    : bits_(bits),
      saved_real_digits10_(Real::thread_default_precision()),
      saved_interval_digits10_(Interval::thread_default_precision()) {
  Real::thread_default_precision(digits10_covering(bits));
  Interval::thread_default_precision(digits10_covering(bits));
}

PrecisionScope::~PrecisionScope() {
  Real::thread_default_precision(saved_real_digits10_);
  Interval::thread_default_precision(saved_interval_digits10_);
}

long current_bits() {
  // The bits a new Interval gets, probed once per thread default (Boost's
  // digits10 -> bits map is fixed) and kept for the last few defaults: this
  // runs several times a row of `qwell check`, which alternates precisions.
  struct Probed {
    unsigned digits10 = 0;
    long bits = 0;
  };
  thread_local std::array<Probed, 4> probed{};
  thread_local std::size_t next = 0;
  const unsigned digits10 = Interval::thread_default_precision();
  for (const Probed& p : probed)
    if (p.bits != 0 && p.digits10 == digits10) return p.bits;
  Interval probe;
  const long bits = static_cast<long>(mpfi_get_prec(probe.backend().data()));
  probed[next] = {digits10, bits};
  next = (next + 1) % probed.size();
  return bits;
}

}  // namespace qwell
