// The ends and set predicates of an enclosure, for the layers above the
// precision layer (the model's domain checks, the validated integrator), so
// that they need not reach into MPFI's internals.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// The ends of x, each rounded outward into a Real at the current default
// precision (so a lower end never exceeds x's, an upper end is never below it),
// and whether x is empty (an intersection that found no common point).
Real lower_end(const Interval& x);
Real upper_end(const Interval& x);
bool is_empty(const Interval& x);
// True when inner lies in the interior of outer (the interval Newton and a
// priori enclosure tests: N(X) inside int X proves a unique root in X).
bool strictly_inside(const Interval& inner, const Interval& outer);
// True when a and b have the same two ends (the same set, not merely overlapping).
bool same_ends(const Interval& a, const Interval& b);
// Exact tests of one end, without a copy (the model's domain checks): the sign (-1, 0, 1) of the lower
// end, whether the upper end is zero, whether the upper end exceeds n.
int lower_end_sign(const Interval& x);
bool upper_end_is_zero(const Interval& x);
bool upper_end_above(const Interval& x, unsigned long n);

}  // namespace qwell
