// Ordinary double-precision integrations of Eq. (2) from Boost.Odeint, to
// measure how often such a run gets the escape verdict wrong: dopri5 with its
// dense output, and rkf78 (odeint has no dense output for it: a state inside
// a step is obtained by re-stepping from the step's start, which is the
// method's own continuous extension). In both, turning points (p = 0) and the
// crossing |q| = 1 are refined inside each step (TOMS 748 on the
// interpolant), not tested at step ends only. Results are estimates.
#pragma once

#include "qwell/dynamics/escape_run.hpp"

namespace qwell {

constexpr double kPeerTolerance = 1e-10;  // absolute and relative, both peers

// integrator: Integrator::dopri5 or Integrator::rkf78.
EscapeResult odeint_escape(const EscapeProblem& problem, Integrator integrator, double tolerance = kPeerTolerance);

}  // namespace qwell
