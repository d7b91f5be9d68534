// The three escape mechanisms (Sec. 4-5): critical forcing amplitudes and the
// saddle energy, as closed forms in beta and alpha.
#pragma once

#include "qwell/precision/types.hpp"

namespace qwell {

// Eq. (20): xi_s(Omega) = (2 beta / 3)^4 Omega^4.
Interval saddle_energy(const Interval& Omega, const Interval& beta);

// Eq. (22): f_s(Omega) = 8 beta^3 Omega^3 / (27 alpha).
Interval critical_amplitude_saddle(const Interval& Omega, const Interval& beta, const Interval& alpha);

// Eq. (25): f_m0(Omega | xi) = (2 / alpha) (xi^(3/4) - beta Omega xi^(1/2));
// at xi = 1 this is Eq. (29).
Interval critical_amplitude_maximum_zero(const Interval& Omega, const Interval& xi, const Interval& beta,
                                         const Interval& alpha);

// Eq. (27): f_mpi(Omega | xi) = -f_m0(Omega | xi); at xi = 1, Eq. (30).
Interval critical_amplitude_maximum_pi(const Interval& Omega, const Interval& xi, const Interval& beta,
                                       const Interval& alpha);

}  // namespace qwell
