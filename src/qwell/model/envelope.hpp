// The escape envelope (Sec. 5): the smallest forcing amplitude at which the
// limiting phase trajectory reaches the well's edge xi = 1, and the mechanism
// that governs it.
//
// Built from where each mechanism exists: the saddle lies inside the well only
// for Omega <= Omega_hat (Eq. (21)), so
//   Omega <= Omega_hat:  f_esc = max(f_m0, f_s)   (MM0 or SM, Eqs. (29), (22))
//   Omega >  Omega_hat:  f_esc = f_mpi            (MMpi, Eq. (30)).
// The paper's Sec. 5.3 writes f_esc = max{f_m0, f_s, f_mpi} over all Omega;
// escape_amplitude_paper_max evaluates that formula so the checker can
// compare the two.
#pragma once

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

struct EscapeThreshold {
  Interval f;
  Mechanism mechanism = Mechanism::none;
};

EscapeThreshold escape_amplitude(const Interval& Omega, const WellParameters& w);

// max{f_m0(Omega), f_s(Omega), f_mpi(Omega)} exactly as printed in Sec. 5.3.
Interval escape_amplitude_paper_max(const Interval& Omega, const WellParameters& w);

}  // namespace qwell
