// Certified roots of a real function by the interval Newton method.
//
// Guarantee: the returned interval X contains exactly one root of g, proved
// by the inclusion N(X) = m - g(m) / g'(X) inside the interior of X
// (Moore; existence by Brouwer, uniqueness because 0 is not in g'(X)).
// Bisection takes over wherever g'(X) contains 0; a bracket that starts at 0
// or spans many binades is searched geometrically, so roots of 1e-1000 or
// 1e+30000 are found in tens of steps, all in the working type (never double).
// The precision rises from 64 bits to the working precision, each level
// starting from the previous level's enclosure; only the last level's proof
// is used. When the working precision cannot decide (a nearly double root, a
// sign that an enclosure cannot resolve), PrecisionTooLow is thrown so the
// certify loop retries at a higher precision.
#pragma once

#include <functional>

#include "qwell/precision/types.hpp"

namespace qwell {

// g(X, bits) must enclose the range of g over X (an interval extension),
// with any constants rounded to `bits` (see at_precision); dg(X, bits)
// likewise encloses g' over X.
using BitsFunction = std::function<Interval(const Interval&, long)>;

// A root of g in `bracket`, where g is continuous and changes sign between
// the bracket's ends (checked; PrecisionTooLow if undecided). If g has
// several roots there, the enclosure holds one of them, and exactly one;
// callers that need a particular root choose a bracket where g is monotone.
// `what` names the root in messages.
Interval certified_root(const BitsFunction& g, const BitsFunction& dg, const Interval& bracket, const char* what);

// x rounded outward to `bits` (a cheaper enclosure of the same value).
Interval at_precision(const Interval& x, long bits);

}  // namespace qwell
