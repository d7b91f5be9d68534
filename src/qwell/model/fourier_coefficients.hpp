// The free orbit's Fourier coefficients as model functions (Eqs. (15)-(16),
// (A.5)-(A.8)): q(theta, xi) = xi^(1/4) sum_k b_k sin(k theta).
#pragma once

#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

// b_k for k >= 1: zero for even k (the orbit has half-wave symmetry), the
// real-nome sd-series closed form for odd k (route (b) of nome_series.hpp).
Interval orbit_fourier_coefficient(long k, const Precision& precision);

// a_k(xi) = b_k xi^(1/4); a_1 is Eq. (16).
Interval orbit_fourier_amplitude(long k, const Interval& xi, const Precision& precision);

}  // namespace qwell
