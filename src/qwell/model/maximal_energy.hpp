// The maximal transient energy xi_tilde(Omega, f) (Sec. 4, Eq. (28)): the
// largest energy the limiting phase trajectory reaches.
//
// With s = xi^(1/4), Eq. (28) reads s^3 - beta Omega s^2 +- (alpha/2) f = 0.
// For f < f_s(Omega) (plus sign) there are two positive roots on either side
// of the saddle s_c = 2 beta Omega / 3; the LPT ends at the smaller (MMpi).
// For f > f_s(Omega) (minus sign) there is one positive root, above s_c
// (MM0). Both roots are certified enclosures (certified_root), and the side of
// f_s is decided by interval comparison (retried at higher precision when
// undecided). Energies reaching the well's edge are clipped to 1 (escape).
#pragma once

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

struct LptEnd {
  Interval s;  // xi^(1/4) where the LPT ends, not clipped at the well's edge
  Mechanism mechanism = Mechanism::none;
};

// The root of Eq. (28) on one branch, whatever the side of f_s: for
// Mechanism::maximum_pi the smaller positive root of s^3 - beta Omega s^2 +
// (alpha/2) f (requires f < f_s), for Mechanism::maximum_zero the positive
// root of s^3 - beta Omega s^2 - (alpha/2) f. Used at the jump of the
// frequency response, where f = f_s and both one-sided limits are wanted.
Interval branch_root(const Interval& Omega, const Interval& f, Mechanism branch, const WellParameters& w);

// Where the LPT ends. f = 0 gives s = 0 and Mechanism::none.
LptEnd limiting_phase_trajectory_end(const Interval& Omega, const Interval& f, const WellParameters& w);

struct MaximalEnergy {
  Interval xi;  // in [0, 1]
  Mechanism mechanism = Mechanism::none;  // MMpi below f_s, MM0 above
  bool escaped = false;                   // the LPT reaches xi = 1
  Interval s;                             // xi^(1/4) where the LPT ends, not clipped (LptEnd::s)
};

MaximalEnergy maximal_transient_energy(const Interval& Omega, const Interval& f, const WellParameters& w);

}  // namespace qwell
