// The two number types every layer of qwell computes with.
//
// Real     - an MPFR point value (variable precision), used for estimates and
//            for the endpoints of intervals.
// Interval - an MPFI interval (variable precision). Every arithmetic operation
//            rounds outward, so an Interval computed from enclosures of the
//            inputs encloses the exact result. This is what "certified" means
//            throughout qwell.
// Expression templates are off: lambdas returning `a*b + c` then return a
// number, not an expression, and compile times stay bearable.
#pragma once

#include <boost/multiprecision/mpfi.hpp>
#include <boost/multiprecision/mpfr.hpp>

namespace qwell {

using Real = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>,
                                           boost::multiprecision::et_off>;
using Interval = boost::multiprecision::number<boost::multiprecision::mpfi_float_backend<0>,
                                               boost::multiprecision::et_off>;

}  // namespace qwell
