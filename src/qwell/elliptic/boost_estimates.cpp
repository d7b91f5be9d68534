// Boost.Math cross-checks for K, kept in one translation unit because the
// special-function templates are heavy to compile.
#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>

#include "qwell/elliptic/complete_k.hpp"
#include "qwell/precision/fixed_precision.hpp"

namespace qwell {

namespace {
using Fixed = Fixed110;
}  // namespace

Real complete_k_inv_sqrt2_boost_estimate() {
  const Fixed k = 1 / sqrt(Fixed(2));
  return to_real(boost::math::ellint_1(k));
}

Real complete_k_i_boost_estimate() {
  return to_real(boost::math::ellint_rf(Fixed(0), Fixed(2), Fixed(1)));
}

}  // namespace qwell
