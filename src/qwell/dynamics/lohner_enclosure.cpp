#include "qwell/dynamics/lohner_enclosure.hpp"

#include <algorithm>

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {

// Q of the QR factorisation of a point matrix (Gram-Schmidt on the columns),
// approximately orthogonal; only its inverse must be rigorous, and is.
IntervalMatrix2 orthogonal_factor(const IntervalMatrix2& b) {
  Real b00 = midpoint(b[0]), b10 = midpoint(b[2]), b01 = midpoint(b[1]), b11 = midpoint(b[3]);
  Real n0 = sqrt(b00 * b00 + b10 * b10);
  if (n0 == 0) return IntervalMatrix2::identity();
  const Real q00 = b00 / n0, q10 = b10 / n0;
  // The second column is the first turned by 90 degrees, on the side of b's second column.
  const Real side = (b01 * -q10 + b11 * q00) >= 0 ? Real(1) : Real(-1);
  return {point(q00), point(Real(-q10 * side)), point(q10), point(Real(q00 * side))};
}

}  // namespace

LohnerSet LohnerSet::point(const Interval& q, const Interval& p) {
  LohnerSet s;
  s.center = midpoints(IntervalVector2{q, p});
  s.A = IntervalMatrix2::identity();
  s.r = IntervalVector2{q, p} - s.center;
  return s;
}

IntervalVector2 LohnerSet::box() const { return center + A * r; }

void LohnerSet::move(const StepImage& step) {
  *this = lohner_step(*this, step.image_of_center, step.jacobian);
  time += step.h;
}

LohnerSet lohner_step(const LohnerSet& set, const IntervalVector2& image_of_center, const IntervalMatrix2& jacobian) {
  LohnerSet next;
  next.center = midpoints(image_of_center);
  const IntervalVector2 residue = image_of_center - next.center;
  const IntervalMatrix2 ja = jacobian * set.A;
  next.A = orthogonal_factor(ja);
  const IntervalMatrix2 a_inverse = inverse(next.A);
  next.r = (a_inverse * ja) * set.r + a_inverse * residue;
  next.time = set.time;
  return next;
}

double hull_width(const LohnerSet& set) {
  const IntervalVector2 b = set.box();
  double w = 0;
  for (const Interval& x : b) w = std::max(w, (upper(x) - lower(x)).convert_to<double>());
  return w;
}

}  // namespace qwell
