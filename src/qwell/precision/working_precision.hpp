// Working precision, explicit: a Precision is passed to every computation that
// creates numbers (the certify loop hands each attempt its own, the constants
// engine and the model's parameters are keyed on it), and every Real and
// Interval keeps the precision it was made with, copies included (Boost 1.81's
// variable_precision_options::preserve_related_precision, checked in
// tests/test_precision_context.cpp). Nothing reads a thread's default back:
// PrecisionScope only sets the precision Boost gives numbers made from
// literals while a computation that was handed a Precision runs.
#pragma once

namespace qwell {

// Bits needed to hold `digits` significant decimal digits plus `guard_bits`.
long bits_for_digits(long digits, long guard_bits = 32);

// Decimal digits that `bits` bits represent (floor).
long digits_for_bits(long bits);

// A working precision: at least the bits asked for, and exactly the bits a
// number made under it carries (Boost sets precision in decimal digits; the
// bits are what those digits map to, so two requests that give the same
// numbers are the same Precision).
class Precision {
 public:
  // At least `bits` bits.
  static Precision of_bits(long bits);
  // At least bits_for_digits(digits, guard_bits) bits.
  static Precision for_digits(long digits, long guard_bits = 32) {
    return of_bits(bits_for_digits(digits, guard_bits));
  }
  // The bits every number made under this precision carries.
  long bits() const { return bits_; }
  // The decimal digits those bits represent (digits_for_bits).
  long digits() const;
  // Boost's decimal precision that gives bits().
  unsigned boost_digits10() const { return digits10_; }

  friend bool operator==(const Precision& a, const Precision& b) { return a.bits_ == b.bits_; }

 private:
  Precision(unsigned digits10, long bits) : digits10_(digits10), bits_(bits) {}
  unsigned digits10_;
  long bits_;
};

// While alive, Real and Interval values made from literals on this thread get
// `precision`; restores the previous defaults on destruction. Per thread (Boost
// 1.81's thread-local default), so threads at different precisions do not see
// each other's scopes (tests/test_threads.cpp). Entered by the code that was
// handed the Precision, never read back.
class PrecisionScope {
 public:
  explicit PrecisionScope(const Precision& precision);
  // PrecisionScope(Precision::of_bits(bits)).
  explicit PrecisionScope(long bits) : PrecisionScope(Precision::of_bits(bits)) {}
  ~PrecisionScope();
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;
  const Precision& precision() const { return precision_; }
  long bits() const { return precision_.bits(); }

 private:
  Precision precision_;
  unsigned saved_real_digits10_;
  unsigned saved_interval_digits10_;
};

}  // namespace qwell
