// One escape question answered whole, as the commands (`escape`,
// `escape-scan`) and the Python module give it: the analysis beside it
// (escape_analysis.hpp), the run of the chosen integrator (reference mode,
// taylor-double or a Boost.Odeint peer: converged, unresolved or an estimate)
// and, when asked, the certified verdict (certified_escape.hpp) in decimal
// form. Typed: the serializers (tables/escape_report_text.hpp, tables/escape_report_json.hpp)
// write it; nothing here is text to be parsed back.
#pragma once

#include <optional>
#include <string>

#include "qwell/dynamics/certified_escape.hpp"
#include "qwell/dynamics/escape_analysis.hpp"
#include "qwell/dynamics/escape_run.hpp"
#include "qwell/dynamics/reference_run.hpp"

namespace qwell {

// Which integrator answers, and the reference mode's settings.
struct EscapeRunOptions {
  Integrator integrator = Integrator::reference;
  ReferenceOptions reference;
};

// One point by the chosen integrator. Thread-safe (plain data in, its own precision scopes).
EscapeResult escape_point(const EscapeProblem& problem, const EscapeRunOptions& options);

// The limit of a certified run's digits (its interval series and Lohner set
// take about 1 GB at 20000 digits, growing): the automatic choice stays
// within it, and the commands refuse more.
constexpr long kMaxCertifiedEscapeDigits = 2000;

// The digits of the certified run for a point whose reference (or
// taylor-double) run is `reference`: certified_digits_for_growth of its
// decades of variational growth, within kMaxCertifiedEscapeDigits (beyond it
// the run is undecided).
long certified_digits_for_reference(const EscapeResult& reference);

// An enclosure's ends as decimals rounded outward ([lower, upper] contains the value).
struct DecimalEnclosure {
  std::string lower, upper;
};

// The certified verdict in decimal form, taken at its own precision (a
// CertifiedEscapeResult's intervals round to the current default when
// copied, so they are written out inside the run's scope).
struct CertifiedEscapeDecimals {
  CertifiedVerdict verdict = CertifiedVerdict::undecided;
  std::optional<DecimalEnclosure> t_escape;    // escape: 20 digits
  // no_escape: max |q| over [0, T], its upper end below the edge (1) as the
  // proof has it (20 digits at least, more where needed); escape: the edge, 20 digits.
  std::optional<DecimalEnclosure> max_abs_q;
  std::optional<DecimalEnclosure> max_energy;  // escape or no_escape: 20 digits
  std::string enclosed_until;  // the upper end of the time the last enclosure is valid at, 20 digits
  long digits = 0;             // the working digits of the run
  std::string reason;          // undecided: why
};

// digits > 0: at those digits; 0: certified_digits_for_reference(reference). Thread-safe.
CertifiedEscapeDecimals certified_escape_decimals(const EscapeProblem& problem, const EscapeResult& reference,
                                                 long digits);

struct EscapeReport {
  EscapeProblem problem;  // first_beat_end from the analysis
  EscapeAnalysis analysis;
  EscapeResult result;
  std::optional<CertifiedEscapeDecimals> certified;  // when asked
};

// The analysis part: the problem (its first_beat_end set) and the analysis.
// Thread-safe, like escape_analysis; the commands call it serially (see there).
EscapeReport prepare_escape_report(const EscapeProblem& problem);

// The integration part: the run and, when certify_digits is given (0: auto),
// the certified verdict. Thread-safe.
void run_escape_report(EscapeReport& report, const EscapeRunOptions& options, std::optional<long> certify_digits);

// Everything asked is answered: the run is not unresolved, the analysis is
// certified and a certified verdict (when asked) is not undecided. Otherwise a command exits 1.
bool escape_report_answered(const EscapeReport& report);

// The run stopped at T before the first beat ended (without an escape): its
// first_beat_max_energy is then over [0, T] only.
bool first_beat_truncated(const EscapeReport& report);

// The digits of a run's numbers that are right: for a converged reference
// run, those its two runs agree on (at most the double's kShownDigits kept
// in EscapeResult); for an estimate or an unresolved run, the tables' 11.
int right_digits(const EscapeResult& result);

}  // namespace qwell
