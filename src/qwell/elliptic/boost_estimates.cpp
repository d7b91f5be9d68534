// Boost.Math cross-checks for K, kept in one translation unit because the
// special-function templates are heavy to compile.
#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>

#include "qwell/elliptic/complete_k.hpp"

namespace qwell {

namespace {
using Fixed = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<110>,
                                            boost::multiprecision::et_off>;
Real to_real(const Fixed& x) {
  Real r;
  mpfr_set_prec(r.backend().data(), mpfr_get_prec(x.backend().data()));
  mpfr_set(r.backend().data(), x.backend().data(), MPFR_RNDN);
  return r;
}
}  // namespace

Real complete_k_inv_sqrt2_boost_estimate() {
  const Fixed k = 1 / sqrt(Fixed(2));
  return to_real(boost::math::ellint_1(k));
}

Real complete_k_i_boost_estimate() {
  return to_real(boost::math::ellint_rf(Fixed(0), Fixed(2), Fixed(1)));
}

}  // namespace qwell
