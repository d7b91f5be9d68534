#include "qwell/tables/escape_report_text.hpp"

#include <cstdio>
#include <cstdlib>

#include "qwell/tables/csv.hpp"

namespace qwell {

const char* const kEscapeMaxAbsQNote =
    "exactly 1: over [0, t_escape] max |q| is the edge, reached at the crossing; max_energy_enclosure is over [0, t_escape]";

namespace {
std::string ten_digits(const CertifiedDigits& v) {
  return v.certified ? v.digits : "NOT CERTIFIED (" + v.reason + ")";
}
std::string bracketed(const std::optional<DecimalEnclosure>& x) {
  return x ? "[" + x->lower + ", " + x->upper + "]" : std::string();
}
}  // namespace

EscapeAnalysisText escape_analysis_text(const EscapeAnalysis& a) {
  return {ten_digits(a.xi_tilde), ten_digits(a.f_esc), a.mechanism ? mechanism_name(*a.mechanism) : "NOT CERTIFIED"};
}

std::string significant_digits(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

std::string max_abs_q_digits(const EscapeResult& r, int digits) {
  const std::string rounded = significant_digits(r.max_abs_q, digits);
  if (r.escaped || std::strtod(rounded.c_str(), nullptr) < 1) return rounded;
  return "0." + std::string(static_cast<std::size_t>(digits), '9');
}

std::string variational_growth_text(const EscapeResult& r) {
  if (!(r.log10_variational_growth > 0)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "1e%.1f", r.log10_variational_growth);
  return buffer;
}

std::string first_beat_end_text(const EscapeAnalysis& a) {
  return a.first_beat_end >= 0 ? number_text(a.first_beat_end) : a.first_beat_note;
}

std::string first_beat_truncated_note(const EscapeReport& report) {
  return first_beat_truncated(report)
             ? "over [0, T] only: T = " + report.problem.T.text() + " ends before first_beat_end"
             : std::string();
}

std::vector<std::string> escape_report_fields(bool with_certified) {
  std::vector<std::string> fields{"Omega",      "f",         "T",          "phase",
                                  "escaped",    "t_escape",  "t_escape_digits", "max_abs_q",
                                  "max_energy", "first_beat_max_energy", "class", "digits_used",
                                  "variational_growth", "xi_tilde", "f_esc", "mechanism",
                                  "integrator"};
  if (with_certified)
    for (const char* name : {"certified", "certified_verdict", "t_escape_enclosure", "no_escape_until",
                             "max_abs_q_enclosure", "max_energy_enclosure", "enclosed_until", "certified_digits_used",
                             "undecided_reason"})
      fields.emplace_back(name);
  return fields;
}

std::vector<std::string> escape_report_cells(const EscapeReport& report) {
  const EscapeProblem& p = report.problem;
  const EscapeResult& r = report.result;
  const EscapeAnalysisText a = escape_analysis_text(report.analysis);
  std::vector<std::string> cells{p.Omega.text(),
                                 p.f.text(),
                                 p.T.text(),
                                 p.phase == ForcingPhase::cosine ? "cos" : "sin",
                                 r.escaped ? "true" : "false",
                                 r.escaped ? r.t_escape_text : "",
                                 r.escaped && r.t_escape_digits > 0 ? std::to_string(r.t_escape_digits) : "",
                                 max_abs_q_digits(r, 11),  // number_text's %.11g, where that does not contradict the verdict
                                 number_text(r.max_energy),
                                 r.first_beat_max_energy >= 0 ? number_text(r.first_beat_max_energy) : "",
                                 result_class_name(r.result_class),
                                 std::to_string(r.digits_used),
                                 variational_growth_text(r),
                                 a.xi_tilde,
                                 a.f_esc,
                                 a.mechanism,
                                 integrator_name(r.integrator)};
  if (report.certified) {
    const CertifiedEscapeDecimals& c = *report.certified;
    const bool proved = c.verdict != CertifiedVerdict::undecided;
    for (std::string cell : {std::string(proved ? "true" : "false"), certified_verdict_name(c.verdict),
                             bracketed(c.t_escape),
                             c.verdict == CertifiedVerdict::no_escape ? p.T.text() : std::string(),
                             bracketed(c.max_abs_q), bracketed(c.max_energy), c.enclosed_until,
                             std::to_string(c.digits), c.reason})
      cells.push_back(std::move(cell));
  }
  return cells;
}

std::string escape_report_csv_header(bool with_certified) { return csv_line(escape_report_fields(with_certified)); }

std::string escape_report_csv_row(const EscapeReport& report) { return csv_line(escape_report_cells(report)); }

namespace {
// "name" padded to 22 columns, a space, the value.
std::string text_line(const std::string& name, const std::string& value) {
  std::string line = name;
  if (line.size() < 22) line.append(22 - line.size(), ' ');
  return line + " " + value + "\n";
}
}  // namespace

std::string escape_report_text(const EscapeReport& report) {
  const std::vector<std::string> fields = escape_report_fields(report.certified.has_value());
  const std::vector<std::string> cells = escape_report_cells(report);
  const std::string truncated = first_beat_truncated_note(report);
  const bool escape_proved = report.certified && report.certified->verdict == CertifiedVerdict::escape;
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    out += text_line(fields[i], cells[i].empty() ? "-" : cells[i]);
    if (fields[i] == "first_beat_max_energy" && !truncated.empty()) out += text_line("first_beat_max_energy_note", truncated);
    if (fields[i] == "max_abs_q_enclosure" && escape_proved) out += text_line("max_abs_q_enclosure_note", kEscapeMaxAbsQNote);
  }
  out += text_line("first_beat_end", first_beat_end_text(report.analysis));
  if (report.result.result_class != ResultClass::estimate) out += text_line("agreement", number_text(report.result.agreement));
  return out;
}

}  // namespace qwell
