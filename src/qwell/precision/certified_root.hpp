// Certified roots of a real function by the interval Newton method.
//
// Guarantee: the returned interval X contains exactly one root of g, proved
// by the inclusion N(X) = m - g(m) / g'(X) inside the interior of X
// (Moore; existence by Brouwer, uniqueness because 0 is not in g'(X)).
// Bisection takes over wherever g'(X) contains 0; a bracket that starts at 0
// or spans many binades is searched geometrically, so roots of 1e-1000 or
// 1e+30000 are found in tens of steps, all in the working type (never double).
// The precision rises through the working precision / 2^k (from about 64
// bits), each level starting from the previous level's enclosure; only the
// last level's proof is used. The outcome says which of three things holds:
// an enclosure; needs more bits (a nearly double root, a sign that an
// enclosure cannot resolve: the certify loop retries at a higher precision);
// or refuted (g has one proved sign at both ends: more bits cannot help).
#pragma once

#include <functional>

#include "qwell/precision/certify.hpp"
#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

// g(X, bits) must enclose the range of g over X (an interval extension),
// with any constants rounded to `bits` (see at_precision); dg(X, bits)
// likewise encloses g' over X.
using BitsFunction = std::function<Interval(const Interval&, long)>;

// A root of g in `bracket`, where g is continuous and changes sign between
// the bracket's ends (checked: refuted when the ends have the same proved
// sign, needs_more_bits when a sign is undecided). If g has several roots
// there, the enclosure holds one of them, and exactly one; callers that need
// a particular root choose a bracket where g is monotone. `what` names the
// root in messages. An empty interval Newton step means g or dg is not an
// enclosure (every step keeps the root the sign change proves): that throws
// std::logic_error, a bug, instead of burning the precision budget.
// `precision` is the working precision of the proof (the last level).
EnclosureOutcome certified_root_outcome(const BitsFunction& g, const BitsFunction& dg, const Interval& bracket,
                                        const char* what, const Precision& precision);

// The same for a caller whose bracket is proved: the enclosure, or
// PrecisionTooLow when more bits are needed; std::logic_error when refuted
// (the caller's proof of its bracket is wrong: a bug, exit 3).
Interval certified_root(const BitsFunction& g, const BitsFunction& dg, const Interval& bracket, const char* what,
                        const Precision& precision);

// x rounded outward to `bits` (a cheaper enclosure of the same value).
Interval at_precision(const Interval& x, long bits);

}  // namespace qwell
