// The fixed-precision MPFR type the Boost.Math estimates run in. Boost.Math
// relies on numeric_limits, which a variable-precision mpfr_float only
// approximates; a fixed 110-digit type gives it a well-defined epsilon.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

using Fixed110 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<110>,
                                               boost::multiprecision::et_off>;

// The same value as a variable-precision Real.
inline Real to_real(const Fixed110& x) {
  Real r;
  mpfr_set_prec(r.backend().data(), mpfr_get_prec(x.backend().data()));
  mpfr_set(r.backend().data(), x.backend().data(), MPFR_RNDN);
  return r;
}

}  // namespace qwell
