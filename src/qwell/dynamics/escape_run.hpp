// One escape question, "does the particle starting from rest leave the well
// before T?", and its answer from one integrator, in printable form. Shared by
// the reference mode, the double-precision Taylor run and the Boost.Odeint
// peers, so that the commands and tables treat them alike.
#pragma once

#include <string>

#include "qwell/dynamics/taylor_series.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell {

struct EscapeProblem {
  ExactDecimal Omega = *ExactDecimal::parse("1");
  ExactDecimal f = *ExactDecimal::parse("0");
  ExactDecimal T = *ExactDecimal::parse("2000");
  ExactDecimal phi = *ExactDecimal::parse("0");  // forcing f g(Omega t + phi)
  ForcingPhase phase = ForcingPhase::cosine;
  double first_beat_end = -1;  // >= 0: report max H0 on [0, first_beat_end]
};

enum class Integrator { reference, taylor_double, dopri5, rkf78 };
std::string integrator_name(Integrator i);  // "reference", "taylor-double", "dopri5", "rkf78"

// How far a result can be trusted (docs/dynamics.md, "Verdict classes"):
//   converged  - the reference mode: two runs, the second at about twice the
//                digits, agree on the verdict and on every number to the tolerance;
//   unresolved - the reference mode ran out of its digit budget without that;
//   estimate   - one double-precision run (taylor-double, dopri5, rkf78).
enum class ResultClass { converged, unresolved, estimate };
std::string result_class_name(ResultClass c);

struct EscapeResult {
  Integrator integrator = Integrator::reference;
  ResultClass result_class = ResultClass::estimate;
  bool escaped = false;
  double t_escape = 0;  // when escaped (else the end time T)
  long t_escape_digits = 0;  // significant digits the two reference runs agree on (0 for estimates)
  std::string t_escape_text;  // t_escape to those digits (at most kShownDigits)
  double max_abs_q = 0, max_energy = 0, first_beat_max_energy = -1;
  long digits_used = 0;  // reference: digits of the higher run of the agreeing pair (or the last run)
  double log10_variational_growth = 0;  // reference and taylor-double: log10 of the first variation's growth
  double agreement = 0;  // reference: largest relative difference between the last two runs
  long steps = 0;
};

constexpr long kShownDigits = 15;

}  // namespace qwell
