// The arithmetic-geometric mean M(a, b) of positive reals, enclosed.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// Route used in production: one correctly rounded mpfr_agm at the midpoints,
// widened by a Lipschitz bound. M is homogeneous of degree 1 and increasing in
// each argument, so a M_a + b M_b = M gives 0 <= M_a <= M/a <= max(a,b)/a and
// likewise for b; the mean value theorem over the box then bounds
// |M(a,b) - M(a~,b~)|, and MPFR's correct rounding adds half an ulp.
// Requires a, b > 0 (throws std::domain_error otherwise).
Interval agm(const Interval& a, const Interval& b);

// Reference route: the AGM iteration itself in interval arithmetic, using
// min(a_n, b_n) <= M <= max(a_n, b_n) for every n. About twice the cost of
// agm(); kept for the tests, which check that both enclose the same value.
Interval agm_bracket(const Interval& a, const Interval& b);

}  // namespace qwell
