// Intervals of doubles, rounded outward by widening: every end computed in round-to-nearest and moved
// one ulp outward, which holds the exact end (|RN(x) - x| <= ulp(x) / 2, subnormals included). No
// rounding-mode switch (Boost.Interval's way), so nothing depends on -frounding-math or on the compiler
// keeping the FPU's mode: the guarantee holds in any translation unit at any optimisation.
//
// Finite ends only: an operation on finite ends gives finite ends or an infinite one (overflow), never
// NaN, and finite() says which; a caller that sees a non-finite end stops using the value.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "qwell/precision/types.hpp"

namespace qwell {

// The next double below (above) x, for finite or infinite x.
inline double next_down(double x) {
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  if (x == -std::numeric_limits<double>::infinity()) return x;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? bits - 1 : bits + 1);
}
inline double next_up(double x) { return -next_down(-x); }

struct DoubleInterval {
  double lo = 0, hi = 0;

  DoubleInterval() = default;
  DoubleInterval(double lower, double upper) : lo(lower), hi(upper) {}
  DoubleInterval(int x) : lo(x), hi(x) {}  // NOLINT: exact, as the recurrences' S(0) and `= 0`

  static DoubleInterval point(double x) { return {x, x}; }
  // The smallest double interval holding an MPFI interval of any precision.
  static DoubleInterval enclosing(mpfi_srcptr x) {
    return {mpfr_get_d(&x->left, MPFR_RNDD), mpfr_get_d(&x->right, MPFR_RNDU)};
  }
  // The smallest double interval holding x.
  static DoubleInterval enclosing(const Interval& x) { return enclosing(x.backend().data()); }
  // The same interval at `like`'s precision (exact: it has at least a double's 53 bits).
  Interval to_interval(const Interval& like) const {
    Interval out = like;
    mpfi_interv_d(out.backend().data(), lo, hi);
    return out;
  }
  bool finite() const { return std::isfinite(lo) && std::isfinite(hi); }
};

inline DoubleInterval operator+(const DoubleInterval& a, const DoubleInterval& b) {
  return {next_down(a.lo + b.lo), next_up(a.hi + b.hi)};
}
inline DoubleInterval operator*(const DoubleInterval& a, const DoubleInterval& b) {
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  return {next_down(std::min(std::min(p1, p2), std::min(p3, p4))), next_up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
// a c for a double c, a / d for an integer d > 0.
inline DoubleInterval operator*(const DoubleInterval& a, double c) {
  const double x = a.lo * c, y = a.hi * c;
  return {next_down(std::min(x, y)), next_up(std::max(x, y))};
}
inline DoubleInterval operator*(double c, const DoubleInterval& a) { return a * c; }
inline DoubleInterval& operator*=(DoubleInterval& a, double c) { return a = a * c; }
inline DoubleInterval operator/(const DoubleInterval& a, int d) {
  const double x = a.lo / d, y = a.hi / d;
  return {next_down(x), next_up(y)};
}
inline DoubleInterval operator-(const DoubleInterval& a) { return {-a.hi, -a.lo}; }  // exact

// f over x (an MPFI function: mpfi_cos, mpfi_sin), MPFI's enclosure at 64 bits from x's exact ends,
// rounded outward.
inline DoubleInterval through_mpfi(int (*f)(mpfi_ptr, mpfi_srcptr), const DoubleInterval& x) {
  mpfi_t t;
  mpfi_init2(t, 64);
  mpfi_interv_d(t, x.lo, x.hi);
  f(t, t);
  const DoubleInterval out = DoubleInterval::enclosing(t);
  mpfi_clear(t);
  return out;
}
inline DoubleInterval cos(const DoubleInterval& x) { return through_mpfi(mpfi_cos, x); }
inline DoubleInterval sin(const DoubleInterval& x) { return through_mpfi(mpfi_sin, x); }

}  // namespace qwell
