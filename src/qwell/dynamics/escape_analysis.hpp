// The analysis of Secs. 4-5 at one point (Omega, f), beside an escape run:
// the maximal transient energy xi~ (Eq. (28)), the escape envelope f_esc
// (Sec. 5) and the mechanism that sets them, each certified to 10 digits
// through the certify loop; and the end of the LPT's first beat (slow_flow.hpp),
// an estimate, for the run's first-beat maximal energy.
#pragma once

#include <optional>
#include <string>

#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell {

// A value as the certify loop left it: its correctly rounded digits when
// certified, otherwise why not (never a midpoint passed off as digits).
struct CertifiedDigits {
  std::string digits;  // correctly rounded (only when certified)
  bool certified = false;
  std::string reason;  // why not certified, when not
};

constexpr long kEscapeAnalysisDigits = 10;

struct EscapeAnalysis {
  CertifiedDigits xi_tilde;  // Eq. (28) at (Omega, f), clipped at 1
  CertifiedDigits f_esc;     // the escape envelope at Omega
  // Beyond the envelope the mechanism that sets it, below it the LPT's own
  // branch; empty where the end of the LPT is not certified.
  std::optional<Mechanism> mechanism;
  double first_beat_end = -1;  // an estimate; -1 where none can be made ...
  std::string first_beat_note;  // ... and then why
  // xi_tilde and f_esc both certified (a command whose analysis is not exits 1).
  bool certified() const { return xi_tilde.certified && f_esc.certified; }
  bool first_beat_estimated() const;  // first_beat_end finite and >= 0
};

// Past the precision budget a column is not certified, never an exception.
// Thread-safe (the constants cache is locked; tests/test_threads.cpp). The
// commands call it serially, before their parallel map: which thread fills a
// cache entry first can change a constant's enclosure, never its digits.
EscapeAnalysis escape_analysis(const ExactDecimal& Omega, const ExactDecimal& f);

}  // namespace qwell
