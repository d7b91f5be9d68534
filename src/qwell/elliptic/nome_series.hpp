// Fourier coefficients of the free orbit from the nome expansion (A.5).
//
// The orbit at energy xi is q(theta, xi) = xi^(1/4) sn(2 K(i) theta / pi, i)
// (A.4) with omega from Eq. (13), so q = xi^(1/4) sum_n b_(2n+1) sin((2n+1) theta)
// and b_1 = alpha (Eq. (16)). Two routes to b_(2n+1), sharing only K:
//
// (a) the nome series (A.5) at modulus k = i with the complex nome Q(i):
//       b_(2n+1) = Re[ 2 pi / (K(i) i) * Q^(n+1/2) / (1 - Q^(2n+1)) ],
//     whose imaginary part must vanish (reported as a residual enclosure);
// (b) the real route sn(u, i) = sd(sqrt2 u, 1/sqrt2) / sqrt2 (DLMF 22.6.7 with
//     the sd Fourier series, DLMF 22.11.4) at the real nome q = q(1/sqrt2):
//       b_(2n+1) = (2 sqrt2 pi / K(1/sqrt2)) (-1)^n q^(n+1/2) / (1 + q^(2n+1)).
// Each coefficient is a closed form: no truncation. Summing the series for
// sn(u, i) truncates, and the tail is bounded (sn_imaginary_modulus).
#pragma once

#include <functional>

#include "qwell/precision/types.hpp"

namespace qwell {

struct ComplexCoefficient {
  Interval value;     // real part: the coefficient
  Interval residual;  // imaginary part: must contain 0
};

ComplexCoefficient fourier_coefficient_complex_nome(long n, const Interval& k_inv_sqrt2,
                                                    const Interval& k_i);

Interval fourier_coefficient_sd_series(long n, const Interval& k_inv_sqrt2, const Interval& real_nome);

// sn(u, i) for real u from the first `terms` coefficients given by
// `coefficient(n)` (n = 0, 1, ...) plus a rigorous tail: with eta = sqrt|Q(i)|,
// |b_(2n+1)| <= (2 pi / K(i)) eta^(2n+1), so the omitted tail is at most
// (2 pi / K(i)) eta^(2N+1) / (1 - eta^2).
Interval sn_imaginary_modulus(const Interval& u, long terms, const Interval& k_i, const Interval& eta,
                              const std::function<Interval(long)>& coefficient);

}  // namespace qwell
