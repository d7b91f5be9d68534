// (A.1) by quadrature, in its own translation unit: Boost.Math's tanh-sinh
// templates are heavy to compile.
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include "qwell/model/action_angle.hpp"

namespace qwell {

Real beta_action_integral_estimate() {
  using Fixed = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<110>,
                                              boost::multiprecision::et_off>;
  // MPFR's exponent range makes the default min_complement underflow to inf
  // inside tanh_sinh; an explicit one avoids that.
  boost::math::quadrature::tanh_sinh<Fixed> integrator(15, Fixed("1e-300"));
  // sqrt(1 - u^4) = sqrt((1-u)(1+u)(1+u^2)); the complement 1-u keeps digits
  // near u = 1.
  auto integrand = [](const Fixed& u, const Fixed& complement) -> Fixed {
    // Boost passes b - u (> 0) near the right end and a - u (< 0) near the left.
    const Fixed one_minus = complement > 0 ? complement : Fixed(1 - u);
    return sqrt(one_minus * (1 + u) * (1 + u * u));
  };
  const Fixed tolerance("1e-95");
  const Fixed integral = integrator.integrate(integrand, Fixed(0), Fixed(1), tolerance);
  const Fixed pi = boost::math::constants::pi<Fixed>();
  const Fixed action = 2 * sqrt(Fixed(2)) / pi * integral;
  Real r;
  mpfr_set_prec(r.backend().data(), mpfr_get_prec(action.backend().data()));
  mpfr_set(r.backend().data(), action.backend().data(), MPFR_RNDN);
  return r;
}

}  // namespace qwell
