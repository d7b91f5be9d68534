// An escape report (dynamics/escape_report.hpp) as text: the block of
// `qwell escape` (one "field value" line each) and the CSV row of
// `qwell escape-scan` (the same cells), with the decimal forms of its
// numbers that the JSON serializer (escape_report_json.hpp) shares.
#pragma once

#include <string>
#include <vector>

#include "qwell/dynamics/escape_report.hpp"

namespace qwell {

// The analysis's columns as text: a certified value's 10 digits, or
// "NOT CERTIFIED (reason)"; the mechanism's name, or "NOT CERTIFIED".
struct EscapeAnalysisText {
  std::string xi_tilde, f_esc, mechanism;
};
EscapeAnalysisText escape_analysis_text(const EscapeAnalysis& analysis);

// The fields of an escape report, in order (a fixed list: a header never
// depends on the data); with_certified: the certified verdict's after them.
std::vector<std::string> escape_report_fields(bool with_certified);
// The cells of a report in the order of escape_report_fields(report.certified), empty where a
// field has no value. Numbers to the tables' 11 digits (%.11g).
std::vector<std::string> escape_report_cells(const EscapeReport& report);

// The CSV header (escape_report_fields) and one report's row.
std::string escape_report_csv_header(bool with_certified);
std::string escape_report_csv_row(const EscapeReport& report);

// `qwell escape`'s text: a "field value" line per cell ("-" where empty),
// the notes beside the fields they qualify, first_beat_end and the agreement.
std::string escape_report_text(const EscapeReport& report);

// The decimal forms both serializers use.
// x to `digits` significant digits (%.Ng).
std::string significant_digits(double x, int digits);
// max |q| to `digits` digits, except where that rounding would contradict the
// verdict: a run that did not escape has max |q| < 1, so a rounding up to 1
// prints the truncation instead, 0.99...9 (`digits` nines; the true value
// lies within 10^-digits of 1, so these digits are right).
std::string max_abs_q_digits(const EscapeResult& result, int digits);
// The variational growth as "1e12.3" (one decimal of its decades), empty when none.
std::string variational_growth_text(const EscapeResult& result);
// The first beat's end (an estimate, 11 digits), or why there is none.
std::string first_beat_end_text(const EscapeAnalysis& analysis);
// The notes beside first_beat_max_energy (first_beat_truncated) and, for an escape proof, beside max_abs_q_enclosure.
std::string first_beat_truncated_note(const EscapeReport& report);
extern const char* const kEscapeMaxAbsQNote;

}  // namespace qwell
