// The quadrature estimates ((A.1), (A.3)), in their own translation unit: Boost.Math's tanh-sinh
// templates are heavy to compile.
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include "qwell/model/action_angle.hpp"
#include "qwell/precision/fixed_precision.hpp"

namespace qwell {

namespace {
using Fixed = Fixed110;

// MPFR's exponent range makes the default min_complement underflow to inf
// inside tanh_sinh; an explicit one avoids that.
// Not const: in Boost 1.74 the two-argument integrate() is a non-const member.
boost::math::quadrature::tanh_sinh<Fixed>& integrator() {
  static boost::math::quadrature::tanh_sinh<Fixed> instance(15, Fixed("1e-300"));
  return instance;
}

}  // namespace

Real quarter_period_integral_estimate() {
  auto integrand = [](const Fixed& u, const Fixed& complement) -> Fixed {
    const Fixed one_minus = complement > 0 ? complement : Fixed(1 - u);
    return 1 / sqrt(one_minus * (1 + u) * (1 + u * u));
  };
  return to_real(integrator().integrate(integrand, Fixed(0), Fixed(1), Fixed("1e-95")));
}

Real beta_action_integral_estimate() {
  // sqrt(1 - u^4) = sqrt((1-u)(1+u)(1+u^2)); the complement 1-u keeps digits
  // near u = 1.
  auto integrand = [](const Fixed& u, const Fixed& complement) -> Fixed {
    // Boost passes b - u (> 0) near the right end and a - u (< 0) near the left.
    const Fixed one_minus = complement > 0 ? complement : Fixed(1 - u);
    return sqrt(one_minus * (1 + u) * (1 + u * u));
  };
  const Fixed tolerance("1e-95");
  const Fixed integral = integrator().integrate(integrand, Fixed(0), Fixed(1), tolerance);
  const Fixed pi = boost::math::constants::pi<Fixed>();
  return to_real(2 * sqrt(Fixed(2)) / pi * integral);
}

}  // namespace qwell
