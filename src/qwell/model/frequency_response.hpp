// Energy-based frequency response (Sec. 6): xi_tilde against Omega at fixed f.
// The curve jumps where f = f_s(Omega): below that frequency the MM0 branch
// holds (f > f_s), above it the MMpi branch (f < f_s).
#pragma once

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// The Omega at which f_s(Omega) = f (Eq. (22) inverted):
// Omega_jump = (27 alpha f / 8)^(1/3) / beta.
Interval saddle_jump_frequency(const Interval& f, const WellParameters& w);

}  // namespace qwell
