// Numeric routes that re-derive a closed form from its defining equations
// without using the closed form, shared by the checker and the tests.
#pragma once

#include <utility>

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/types.hpp"

namespace qwell::verify {

// System (19) at Omega: f eliminated with its first equation,
// f = 2 (Omega J - xi) / a_1, and the second, dC/dxi(pi, xi) = 0, solved by a
// certified root in xi. Returns (xi_s, f_s) from the model's C and dC/dxi,
// never from Eqs. (20), (22).
std::pair<Interval, Interval> saddle_by_root_of_system19(const Interval& Omega, const WellParameters& w);

}  // namespace qwell::verify
