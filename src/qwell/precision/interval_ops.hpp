// Small, rigorous building blocks on Interval that MPFI or Boost do not offer
// directly: construction from directed-rounded MPFR results, balls, and the
// comparisons qwell reports (overlap, digits of agreement).
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// The point x as an interval, exactly (Boost's generic Real -> Interval
// conversion is far slower than mpfi_set_fr).
Interval point(const Real& x);

// [lo, hi]; both endpoints are taken exactly.
Interval from_bounds(const Real& lo, const Real& hi);

// The interval [mid - rad, mid + rad], endpoints rounded outward.
Interval ball(const Real& mid, const Real& rad);

// The exact rational p/q, enclosed.
Interval rational(long p, long q = 1);

// pi, enclosed (MPFR's correctly rounded constant, rounded down and up).
Interval pi_interval();

// Real cube root, enclosed (mpfi_cbrt).
Interval cbrt(const Interval& x);

// exp(x) enclosed with one correctly rounded MPFR call at the midpoint:
// |exp(x) - exp(m)| <= exp(sup x) |x - m|, plus half an ulp for the rounding.
// Half the cost of mpfi_exp, which matters at 10^5 digits and beyond.
Interval exp_ball(const Interval& x);

// Gamma(p/q) for an exact rational argument in (0, 1], enclosed by calling
// mpfr_gamma with downward and upward rounding on an exact-argument bracket.
Interval gamma_of_rational(long p, long q);

// cos(x), enclosed. Throws PrecisionTooLow when x is known only to within
// more than pi, where any enclosure is [-1, 1]: a huge argument needs as
// many bits as its exponent, and MPFR's reduction of it would cost time in
// that exponent only to return [-1, 1].
Interval cos_enclosure(const Interval& x);

// -1 if a < b, +1 if a > b, for every pair of points; throws PrecisionTooLow
// (certify.hpp) when the enclosures overlap, naming `what`.
int certified_compare(const Interval& a, const Interval& b, const char* what);

// The smallest interval containing a and b.
Interval hull(const Interval& a, const Interval& b);

// The pointwise maximum: encloses max(a, b) for every a in x, b in y.
Interval interval_max(const Interval& x, const Interval& y);

// True when the intervals share a point.
bool overlaps(const Interval& a, const Interval& b);

// The midpoint of x as a Real at the precision of x.
Real midpoint(const Interval& x);

// The midpoint as a double: for brackets and starting guesses only.
double to_double(const Interval& x);

// Relative accuracy of an enclosure in decimal digits: -log10(width / |mid|),
// clamped to [0, cap]. Returns 0 for an enclosure that contains zero.
long accurate_digits(const Interval& x, long cap);

// Decimal digits to which `estimate` agrees with the value enclosed by `x`:
// -log10(dist(estimate, x) / |mid x|), clamped to [0, cap].
long agreement_digits(const Real& estimate, const Interval& x, long cap);
long agreement_digits(const Interval& a, const Interval& b, long cap);

}  // namespace qwell
