// The 2x2 interval algebra of the validated integrator (the Lohner set, the
// Jacobian of a step): vectors (q, p) and row-major matrices of Intervals,
// every entry computed by outward-rounded interval arithmetic, so a product
// or inverse encloses the exact one for every choice of points in the inputs.
#pragma once

#include <array>

#include "qwell/precision/types.hpp"

namespace qwell {

struct IntervalVector2 {
  std::array<Interval, 2> x;  // (q, p)
  Interval& operator[](std::size_t i) { return x[i]; }
  const Interval& operator[](std::size_t i) const { return x[i]; }
  auto begin() { return x.begin(); }
  auto end() { return x.end(); }
  auto begin() const { return x.begin(); }
  auto end() const { return x.end(); }
};

struct IntervalMatrix2 {
  std::array<Interval, 4> a;  // row-major (dq/dq0, dq/dp0, dp/dq0, dp/dp0)
  Interval& operator[](std::size_t i) { return a[i]; }
  const Interval& operator[](std::size_t i) const { return a[i]; }
  static IntervalMatrix2 identity();
};

IntervalVector2 operator+(const IntervalVector2& x, const IntervalVector2& y);
IntervalVector2 operator-(const IntervalVector2& x, const IntervalVector2& y);
IntervalMatrix2 operator*(const IntervalMatrix2& a, const IntervalMatrix2& b);
IntervalVector2 operator*(const IntervalMatrix2& a, const IntervalVector2& x);
// The adjugate over the enclosed determinant: encloses the inverse of every
// point matrix in a whose determinant is not 0.
IntervalMatrix2 inverse(const IntervalMatrix2& a);
// The midpoints of the entries, as points.
IntervalVector2 midpoints(const IntervalVector2& x);

}  // namespace qwell
