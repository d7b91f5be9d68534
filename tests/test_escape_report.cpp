// The escape report's two serializers (tables/escape_report_text.hpp for text and
// CSV, tables/escape_report_json.hpp) write one report alike: the JSON's fields
// are the CSV header's, in its order (the notes beside the fields they
// qualify), and every JSON value is the CSV cell in JSON form (null for an
// empty cell, booleans, counts, an enclosure "[a, b]" as the array of its two
// decimals); the numbers carry the digits that are right (the JSON) or the
// tables' 11 (the CSV) of one value. A hand-made report: no computation.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "qwell/tables/escape_report_json.hpp"
#include "qwell/tables/escape_report_text.hpp"

namespace {

qwell::EscapeReport hand_made(qwell::CertifiedVerdict verdict) {
  qwell::EscapeReport r;
  r.problem.Omega = *qwell::ExactDecimal::parse("1.2");
  r.problem.f = *qwell::ExactDecimal::parse("0.3");
  r.problem.T = *qwell::ExactDecimal::parse("50");
  r.analysis.xi_tilde = {"0.5000000001", true, ""};
  r.analysis.f_esc = {"", false, "past the precision budget"};
  r.analysis.mechanism = qwell::Mechanism::saddle;
  r.analysis.first_beat_end = 12.5;
  r.result.result_class = qwell::ResultClass::converged;
  r.result.escaped = verdict == qwell::CertifiedVerdict::escape;
  r.result.t_escape_text = "12.25";
  r.result.t_escape_digits = 4;
  r.result.max_abs_q = r.result.escaped ? 1 : 0.75;
  r.result.max_energy = 0.123456789012345;
  r.result.first_beat_max_energy = 0.0987654321098765;
  r.result.digits_used = 60;
  r.result.log10_variational_growth = 7.25;
  r.result.agreement = 3e-13;  // 12 digits right
  qwell::CertifiedEscapeDecimals c;
  c.verdict = verdict;
  if (r.result.escaped) c.t_escape = qwell::DecimalEnclosure{"12.2", "12.3"};
  if (verdict != qwell::CertifiedVerdict::undecided) {
    c.max_abs_q = r.result.escaped ? qwell::DecimalEnclosure{"1", "1"} : qwell::DecimalEnclosure{"0.74", "0.76"};
    c.max_energy = qwell::DecimalEnclosure{"0.12", "0.13"};
  } else {
    c.reason = "the set grew wider than 1e-6";
  }
  c.enclosed_until = "12.3";
  c.digits = 40;
  r.certified = c;
  return r;
}

// The JSON form of a CSV cell of a field that is not a number with its own digits.
nlohmann::ordered_json json_of_cell(const std::string& field, const std::string& cell) {
  if (cell.empty()) return nullptr;
  if (field == "escaped" || field == "certified") return cell == "true";
  if (field == "t_escape_digits" || field == "digits_used" || field == "certified_digits_used") return std::stol(cell);
  if (cell.front() == '[' && cell.back() == ']') {
    const auto comma = cell.find(", ");
    return nlohmann::ordered_json::array({cell.substr(1, comma - 1), cell.substr(comma + 2, cell.size() - comma - 3)});
  }
  return cell;
}

}  // namespace

TEST(EscapeReport, JsonHasTheCsvFieldsAndValues) {
  for (auto verdict : {qwell::CertifiedVerdict::escape, qwell::CertifiedVerdict::no_escape, qwell::CertifiedVerdict::undecided}) {
    const qwell::EscapeReport report = hand_made(verdict);
    const std::vector<std::string> fields = qwell::escape_report_fields(true);
    const std::vector<std::string> cells = qwell::escape_report_cells(report);
    ASSERT_EQ(fields.size(), cells.size());
    const auto j = nlohmann::ordered_json::parse(qwell::escape_report_json(report));
    std::vector<std::string> keys;
    for (const auto& item : j.items())
      if (item.key().find("_note") == std::string::npos) keys.push_back(item.key());
    std::vector<std::string> expected_keys = fields;
    expected_keys.push_back("first_beat_end");
    expected_keys.push_back("agreement");
    EXPECT_EQ(keys, expected_keys);
    EXPECT_EQ(j.contains("max_abs_q_enclosure_note"), verdict == qwell::CertifiedVerdict::escape);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& k = fields[i];
      if (k == "max_abs_q" || k == "max_energy" || k == "first_beat_max_energy") {
        // 12 digits right (agreement 3e-13) in the JSON, 11 in the CSV: one value, within half a unit of each.
        const double x = k == "max_abs_q" ? report.result.max_abs_q
                         : k == "max_energy" ? report.result.max_energy : report.result.first_beat_max_energy;
        const double scale = std::pow(10.0, std::floor(std::log10(x)));
        EXPECT_LE(std::fabs(std::stod(j.at(k).get<std::string>()) - x), 0.5e-11 * scale * (1 + 1e-9)) << k;
        EXPECT_LE(std::fabs(std::stod(cells[i]) - x), 0.5e-10 * scale * (1 + 1e-9)) << k;
        continue;
      }
      EXPECT_EQ(j.at(k), json_of_cell(k, cells[i])) << k << " = '" << cells[i] << "'";
    }
    EXPECT_EQ(j.at("f_esc"), "NOT CERTIFIED (past the precision budget)");
    EXPECT_FALSE(qwell::escape_report_answered(report));  // an uncertified analysis column exits 1
  }
}

TEST(EscapeReport, TextHasOneLinePerCsvCell) {
  const qwell::EscapeReport report = hand_made(qwell::CertifiedVerdict::no_escape);
  const std::vector<std::string> fields = qwell::escape_report_fields(true);
  const std::vector<std::string> cells = qwell::escape_report_cells(report);
  const std::string text = qwell::escape_report_text(report);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    std::string line = fields[i];
    line.resize(std::max<std::size_t>(line.size(), 22), ' ');
    line += " " + (cells[i].empty() ? std::string("-") : cells[i]) + "\n";
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }
}
