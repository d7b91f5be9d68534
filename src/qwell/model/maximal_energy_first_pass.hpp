// xi_tilde(Omega, f) (Eq. (28)) certified at the precision of its context w
// from a double-precision seed, for the cheap first pass of `qwell check`.
//
// The seed is the root of the cubic s^3 - beta Omega s^2 +- (alpha/2) f in
// double (Boost.Math cubic_roots); a small interval Y around it is proved to
// hold exactly one root by the interval Newton inclusion N(Y) inside Y
// (0 not in g'(Y)), and Y lies inside the branch's monotone bracket ((0, s_c)
// for MMpi, (s_c, inf) for MM0), so the root is the same one
// maximal_transient_energy encloses; a few Newton steps then narrow it to the
// context's precision. Nothing when anything is undecided at that precision
// (the side of f_s, the seed's ball, the well's edge): the caller then takes
// the full certified path. Eq. (28) is maximal_energy_equation.hpp's, in
// SmallInterval (precision/small_interval.hpp), whose numbers keep their
// limbs in the object: the pass makes no multiprecision allocation of its own.
#pragma once

#include <optional>

#include "qwell/model/maximal_energy.hpp"

namespace qwell {

std::optional<MaximalEnergy> maximal_transient_energy_from_seed(const Interval& Omega, const Interval& f,
                                                                const WellParameters& w);

}  // namespace qwell
