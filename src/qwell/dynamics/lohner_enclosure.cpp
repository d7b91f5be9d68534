#include "qwell/dynamics/lohner_enclosure.hpp"

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {

Interval mid_point(const Interval& x) { return point(midpoint(x)); }

IntervalMatrix2 product(const IntervalMatrix2& a, const IntervalMatrix2& b) {
  return {a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2],
          a[2] * b[1] + a[3] * b[3]};
}

IntervalVector2 times_vector(const IntervalMatrix2& a, const IntervalVector2& x) {
  return {a[0] * x[0] + a[1] * x[1], a[2] * x[0] + a[3] * x[1]};
}

// Q of the QR factorisation of a point matrix (Gram-Schmidt on the columns),
// approximately orthogonal; only its inverse must be rigorous, and is.
IntervalMatrix2 orthogonal_factor(const IntervalMatrix2& b) {
  Real b00 = midpoint(b[0]), b10 = midpoint(b[2]), b01 = midpoint(b[1]), b11 = midpoint(b[3]);
  Real n0 = sqrt(b00 * b00 + b10 * b10);
  if (n0 == 0) return {Interval(1), Interval(0), Interval(0), Interval(1)};
  const Real q00 = b00 / n0, q10 = b10 / n0;
  // The second column is the first turned by 90 degrees, on the side of b's second column.
  const Real side = (b01 * -q10 + b11 * q00) >= 0 ? Real(1) : Real(-1);
  return {point(q00), point(Real(-q10 * side)), point(q10), point(Real(q00 * side))};
}

IntervalMatrix2 inverse(const IntervalMatrix2& a) {
  const Interval det = a[0] * a[3] - a[1] * a[2];
  return {a[3] / det, -a[1] / det, -a[2] / det, a[0] / det};
}

}  // namespace

LohnerSet LohnerSet::point(const Interval& q, const Interval& p) {
  LohnerSet s;
  s.center = {mid_point(q), mid_point(p)};
  s.A = {Interval(1), Interval(0), Interval(0), Interval(1)};
  s.r = {q - s.center[0], p - s.center[1]};
  return s;
}

IntervalVector2 LohnerSet::box() const {
  const IntervalVector2 ar = times_vector(A, r);
  return {center[0] + ar[0], center[1] + ar[1]};
}

LohnerSet lohner_step(const LohnerSet& set, const IntervalVector2& image_of_center, const IntervalMatrix2& jacobian) {
  LohnerSet next;
  next.center = {mid_point(image_of_center[0]), mid_point(image_of_center[1])};
  const IntervalVector2 residue{image_of_center[0] - next.center[0], image_of_center[1] - next.center[1]};
  const IntervalMatrix2 ja = product(jacobian, set.A);
  next.A = orthogonal_factor(ja);
  const IntervalMatrix2 a_inverse = inverse(next.A);
  const IntervalVector2 moved = times_vector(product(a_inverse, ja), set.r);
  const IntervalVector2 added = times_vector(a_inverse, residue);
  next.r = {moved[0] + added[0], moved[1] + added[1]};
  return next;
}

double hull_width(const LohnerSet& set) {
  const IntervalVector2 b = set.box();
  double w = 0;
  for (const Interval& x : b) w = std::max(w, (upper(x) - lower(x)).convert_to<double>());
  return w;
}

}  // namespace qwell
