// The equation of the maximal transient energy, Eq. (28), in s = xi^(1/4):
//   g(s) = s^3 - beta Omega s^2 + sign (alpha/2) f,
// sign = +1 on the MMpi branch (f < f_s(Omega)), -1 on the MM0 branch.
// The one implementation, generic over the number type: Interval for the
// certified roots (maximal_energy.cpp), SmallInterval for the allocation-free
// first pass (maximal_energy_first_pass.cpp), and the verification of what
// Sec. 4.3 says about its roots (verify/derivations/root_statements.cpp).
// Every operation is the number type's own (outward rounding for intervals),
// in one fixed order, so an interval value encloses the exact g(s). Where a
// type's intermediate precision follows its operands (Boost's Interval), the
// coefficients are formed where the equation is made, in the caller's scope.
#pragma once

namespace qwell {

template <class N>
struct MaximalEnergyEquation {
  N beta_Omega;      // g(s) = s^3 + b s^2 + d with b = -beta Omega
  N two_beta_Omega;  // 2 beta Omega, rounded once (not twice, as 2 * beta_Omega would be)
  N constant;        // d = sign (alpha/2) f

  // g(s) = s^2 (s - beta Omega) + sign (alpha/2) f.
  N value(const N& s) const { return s * s * (s - beta_Omega) + constant; }
  // g'(s) = s (3 s - 2 beta Omega).
  N slope(const N& s) const { return s * (3 * s - two_beta_Omega); }
};

template <class N>
MaximalEnergyEquation<N> maximal_energy_equation(const N& Omega, const N& f, int sign, const N& beta, const N& alpha) {
  return {beta * Omega, 2 * beta * Omega, sign * alpha * f / 2};
}

}  // namespace qwell
