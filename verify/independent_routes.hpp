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

#include <vector>

namespace qwell::verify {

// The positive roots below `bound` of s^3 + b s^2 + d, isolated by certified
// interval bisection: each returned interval holds exactly one root (the cubic
// is monotone on it and has opposite certified signs at its ends). No closed
// form, no discriminant: throws std::runtime_error when 40 bisections do not
// separate the roots (a double root to `precision`).
std::vector<Interval> isolate_positive_cubic_roots(const Interval& b, const Interval& d, const Interval& bound,
                                                   const Precision& precision);

// The limiting phase trajectory traced along its own level set C = 0 of
// Eq. (17), from rest: with s = xi^(1/4), cos nu = c(s) = 2 s^2 (s - beta
// Omega) / (f alpha), and s grows (Eq. (10): ds/dtau ~ sqrt(1 - c^2)) until
// |c(s)| = 1 first. Where that happens and on which line (nu = 0: c = +1;
// nu = pi: c = -1) is decided from the isolated roots of c(s) = +-1, never from
// the rule f < f_s or the roots the model picks.
struct LptTurn {
  Interval s;          // the first turn, s = xi^(1/4) (may exceed 1: escape)
  bool at_zero = false;  // true: nu = 0 (cos nu = 1); false: nu = pi


};
LptTurn lpt_first_turn(const Interval& Omega, const Interval& f, const WellParameters& w);

// Escape along the traced LPT: the first turn is at s >= 1 (xi_tilde = 1).
bool lpt_escapes(const Interval& Omega, const Interval& f, const WellParameters& w);

}  // namespace qwell::verify

#include <optional>

#include "qwell/model/mechanisms.hpp"

namespace qwell::verify {

// The mechanism that sets the escape threshold at Omega, read from the traced
// LPT on both sides of a candidate threshold f_esc (checked, not trusted):
// it must escape at (1 + 1e-6) f_esc and not at (1 - 1e-6) f_esc; there the
// LPT turns at nu = 0 near the edge (MM0), at nu = pi near the edge (MMpi), or
// at nu = pi well inside the well (SM: past the fold it goes out).
// nullopt when the candidate is not the threshold.
std::optional<Mechanism> traced_escape_mechanism(const Interval& Omega, const Interval& f_esc, const WellParameters& w);

}  // namespace qwell::verify
