#include "qwell/precision/interval_matrix2.hpp"

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

IntervalMatrix2 IntervalMatrix2::identity() { return {Interval(1), Interval(0), Interval(0), Interval(1)}; }

IntervalVector2 operator+(const IntervalVector2& x, const IntervalVector2& y) { return {x[0] + y[0], x[1] + y[1]}; }
IntervalVector2 operator-(const IntervalVector2& x, const IntervalVector2& y) { return {x[0] - y[0], x[1] - y[1]}; }

IntervalMatrix2 operator*(const IntervalMatrix2& a, const IntervalMatrix2& b) {
  return {a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2], a[2] * b[1] + a[3] * b[3]};
}

IntervalVector2 operator*(const IntervalMatrix2& a, const IntervalVector2& x) {
  return {a[0] * x[0] + a[1] * x[1], a[2] * x[0] + a[3] * x[1]};
}

IntervalMatrix2 inverse(const IntervalMatrix2& a) {
  const Interval det = a[0] * a[3] - a[1] * a[2];
  return {a[3] / det, -a[1] / det, -a[2] / det, a[0] / det};
}

IntervalVector2 midpoints(const IntervalVector2& x) { return {point(midpoint(x[0])), point(midpoint(x[1]))}; }

}  // namespace qwell
