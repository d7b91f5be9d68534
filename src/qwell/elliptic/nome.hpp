// Nomes Q = exp(-pi K'/K) of the two moduli, derived from the elliptic layer.
//
// For k = i the complementary modulus is k' = sqrt(1 - k^2) = sqrt2 > 1, so
// K'(i) = K(sqrt2) is complex and so is Q(i); (A.7) uses eta = sqrt(|Q(i)|).
// For k = 1/sqrt2 (self-complementary) the nome is real.
#pragma once

#include "qwell/elliptic/complex_interval.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// Everything below takes enclosures of K(1/sqrt2) and K(i) so callers decide
// which route of K feeds them.

// K'(i)/K(i), complex.
ComplexInterval period_ratio_imaginary_modulus(const Interval& k_inv_sqrt2, const Interval& k_i);

// Q(i)^s = exp(-s pi K'(i)/K(i)) for a real exponent s (s = 1: the nome;
// s = 1/2: the square root on the branch (A.5) needs).
ComplexInterval nome_power_imaginary_modulus(const Interval& k_inv_sqrt2, const Interval& k_i,
                                             const Interval& s);

// q(1/sqrt2) = exp(-pi K'(1/sqrt2)/K(1/sqrt2)) with K' = K(k') computed as its
// own evaluation of K at k' = sqrt(1 - 1/2), real.
Interval nome_inv_sqrt2(const Interval& k_inv_sqrt2, const Interval& k_prime_inv_sqrt2);

}  // namespace qwell
