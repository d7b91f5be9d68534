// Working precision: how many bits a computation carries for N requested
// decimal digits, and a scope that makes Boost.Multiprecision allocate new
// Real and Interval values at that precision.
#pragma once

namespace qwell {

// Bits needed to hold `digits` significant decimal digits plus `guard_bits`.
long bits_for_digits(long digits, long guard_bits = 32);

// Decimal digits that `bits` bits represent (floor).
long digits_for_bits(long bits);

// While alive, new Real and Interval values default to at least `bits` bits.
// Restores the previous defaults on destruction. Per thread: it sets Boost
// 1.81's thread-local default precision, so threads working at different
// precisions do not see each other's scopes (tests/test_threads.cpp).
class PrecisionScope {
 public:
  explicit PrecisionScope(long bits);
  ~PrecisionScope();
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;
  long bits() const { return bits_; }

 private:
  long bits_;
  unsigned saved_real_digits10_;
  unsigned saved_interval_digits10_;
};

// The precision (bits) currently in force for new Interval values.
long current_bits();

}  // namespace qwell
