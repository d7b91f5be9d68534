// The set of states a validated run carries from step to step, in Lohner's
// representation x = c + A r (c a point, A a point matrix kept orthogonal by
// QR, r an interval vector), so that the enclosure is a rotated box that
// follows the flow and does not wrap into an axis-aligned box at every step
// (the wrapping effect, Lohner 1987; CAPD's C^0 "QR" Lohner algorithm).
//
// One step: with T the Taylor polynomial of the flow over h, J an enclosure
// of its Jacobian over the box hull of the set, and R an enclosure of the
// remainder over the set, every image lies in T(c) + R + J A r (mean value
// theorem). The new center is the midpoint of T(c) + R; the residue z joins
// r through A'^-1, A' = Q from the QR factorisation of mid(J A):
//   r' = (A'^-1 J A) r + A'^-1 z,
// with A'^-1 enclosed (2x2 adjugate over an enclosed determinant).
#pragma once

#include "qwell/precision/interval_matrix2.hpp"

namespace qwell {

// What the set needs of one step of the flow (the step map's output,
// validated_step.hpp).
struct StepImage {
  Interval h;                       // the step (a point)
  IntervalVector2 image_of_center;  // T(c) + R
  IntervalMatrix2 jacobian;         // J over the hull
};

struct LohnerSet {
  IntervalVector2 center;  // points
  IntervalMatrix2 A;       // points, row-major
  IntervalVector2 r;       // contains 0
  Interval time = 0;       // the time the set is at

  static LohnerSet point(const Interval& q, const Interval& p);  // a point start at t = 0 (r = the rounding of q, p)
  IntervalVector2 box() const;                                     // the interval hull c + A r
  // The set after the step: T(c) + R + J A r in Lohner's form, at time + h.
  void move(const StepImage& step);
};

// image_of_center: T(c) + R; jacobian: J over the hull (the time is not moved).
LohnerSet lohner_step(const LohnerSet& set, const IntervalVector2& image_of_center, const IntervalMatrix2& jacobian);

// The largest width of the hull's components.
double hull_width(const LohnerSet& set);

}  // namespace qwell
