// Action-angle variables of the free quartic oscillator H0 = p^2/2 + q^4
// (Sec. 3, Appendix A). Closed forms in terms of K(1/sqrt2) and K(i).
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// Eq. (12): beta = 4 K(1/sqrt2) / (3 pi), J(xi) = beta xi^(3/4).
Interval beta_from_k(const Interval& k_inv_sqrt2);

// Eq. (13): omega(xi) = (pi / K(1/sqrt2)) xi^(1/4); this returns pi/K.
Interval omega_coefficient_from_k(const Interval& k_inv_sqrt2);

// Eq. (16): alpha = 2 pi eta / (K(i) (1 + eta^2)).
Interval alpha_closed_form(const Interval& k_i, const Interval& eta);

// Eq. (12): J(xi) = beta xi^(3/4).
Interval averaged_action(const Interval& xi, const Interval& beta);
// Eq. (13): omega(xi) = (4 / (3 beta)) xi^(1/4) = dxi/dJ.
Interval response_frequency(const Interval& xi, const Interval& beta);
// Eq. (16): a_1(xi) = alpha xi^(1/4).
Interval first_fourier_amplitude(const Interval& xi, const Interval& alpha);

// (A.1) by tanh-sinh quadrature (Boost.Math, fixed 110-digit type): the action
// at energy 1, I(1) = (2 sqrt2 / pi) * integral_0^1 sqrt(1 - u^4) du. An
// estimate, not an enclosure: good to about kQuadratureDigits digits.
Real beta_action_integral_estimate();
constexpr long kQuadratureDigits = 90;

// int_0^1 du / sqrt(1 - u^4) by tanh-sinh quadrature, an estimate of K(i)
// (the complete case of (A.3)); good to about kQuadratureDigits digits.
Real quarter_period_integral_estimate();

}  // namespace qwell
