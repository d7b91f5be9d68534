// Certified roots of a real function: Boost.Math's Newton iteration finds the
// root at rising precision (64 bits, doubling up to the working precision),
// then interval evaluation at the two ends of a tiny bracket proves a sign
// change, so by the intermediate value theorem a root lies in the bracket.
#pragma once

#include <functional>

#include "qwell/precision/types.hpp"

namespace qwell {

// g(x, bits) must enclose g at x using constants rounded to `bits` (see
// at_precision); dg likewise encloses g'. g must be continuous on [lo, hi]
// with one simple root there. Returns an enclosure of that root at the
// current working precision; throws std::runtime_error if no sign change can
// be certified.
using BitsFunction = std::function<Interval(const Interval&, long)>;
Interval certified_root(const BitsFunction& g, const BitsFunction& dg, double lo, double hi);

// x rounded outward to `bits` (a cheaper enclosure of the same value).
Interval at_precision(const Interval& x, long bits);

}  // namespace qwell
