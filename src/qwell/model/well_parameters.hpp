// The context every formula of Secs. 4-6 is evaluated in: a working precision
// and what depends on it, the two constants beta (Eq. (12)) and alpha
// (Eq. (16)) certified at that precision.
#pragma once

#include <string>

#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

struct WellParameters {
  Precision precision;  // beta and alpha carry it; so do numbers made under a PrecisionScope of it
  Interval beta;
  Interval alpha;
};

// From the constants catalogue (intersection of the certified routes), at
// `precision`.
WellParameters well_parameters(const Precision& precision);

// The mechanism that sets a maximal energy or an escape threshold (Sec. 4-5).
enum class Mechanism { none, maximum_zero, saddle, maximum_pi };
// "none", "MM0", "SM", "MMpi": the paper's abbreviations.
std::string mechanism_name(Mechanism m);

// Domain checks shared by the model functions: preconditions, not input
// validation. Every input is validated where it enters, naming the input
// (exit 2): the function catalogue's validators for `eval`, `check` and the
// Python module, the options of `escape`, `escape-scan`, `response`,
// `simulate` and `atlas`. A violation here is therefore a bug in qwell: they
// throw std::domain_error (a std::logic_error) naming the argument, which
// `qwell` reports as an internal error, exit 3.
void require_positive(const Interval& x, const char* name);
void require_nonnegative(const Interval& x, const char* name);
void require_energy_in_well(const Interval& xi);

}  // namespace qwell
