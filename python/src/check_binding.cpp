#include "check_binding.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <stdexcept>

#include "qwell/check/check_input.hpp"
#include "qwell/check/check_row_json.hpp"
#include "qwell/check/ulp_summary_json.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell::python {

Tolerance tolerance_from(const TolerancePicks& picks) {
  // The checks and messages of `qwell check`'s options (check_command.cpp),
  // with the keyword arguments' names.
  if (picks.tolerance && *picks.tolerance != "faithful")
    throw std::invalid_argument("tolerance: expected 'faithful' or None, got '" + *picks.tolerance + "'");
  const bool ulps = picks.ulps.has_value();
  if (static_cast<int>(picks.digits.has_value()) + picks.rel_tol.has_value() + picks.abs_tol.has_value() + ulps +
          picks.faithful_binary64 + picks.faithful_binary32 >
      1)
    throw std::invalid_argument(
        "give at most one of ulps, faithful_binary64, faithful_binary32, rel_tol, abs_tol, digits");
  if (picks.tolerance && (picks.digits || picks.rel_tol || picks.abs_tol || ulps || picks.faithful_binary64 ||
                          picks.faithful_binary32))
    throw std::invalid_argument(
        "tolerance='faithful' excludes ulps, faithful_binary64, faithful_binary32, rel_tol, abs_tol and digits");
  Tolerance t;
  if (picks.format_bits) {
    if (*picks.format_bits != 64 && *picks.format_bits != 32)
      throw std::invalid_argument("format_bits: expected 64 or 32, got '" + std::to_string(*picks.format_bits) + "'");
    t.format_bits = static_cast<int>(*picks.format_bits);
  }
  if (picks.faithful_binary64 && t.format_bits != 64)
    throw std::invalid_argument("faithful_binary64 with a 32-bit format: use faithful_binary32");
  if (picks.faithful_binary32) {
    if (picks.format_bits && t.format_bits != 32)
      throw std::invalid_argument("faithful_binary32 contradicts format_bits " + std::to_string(*picks.format_bits));
    t.format_bits = 32;
  }
  auto bound = [](const std::string& name, const std::string& text) {
    auto d = ExactDecimal::parse(text);
    if (!d || d->negative())
      throw std::invalid_argument(name + ": expected a non-negative decimal such as 1e-12, got '" + text + "'");
    return text;
  };
  if (picks.digits) {
    if (*picks.digits < 1 || *picks.digits > 1000000)
      throw std::invalid_argument("digits: expected a whole number from 1 to 1000000, got " +
                                  std::to_string(*picks.digits));
    t.kind = Tolerance::Kind::digits;
    t.digits = *picks.digits;
  } else if (picks.rel_tol) {
    t.kind = Tolerance::Kind::relative;
    t.bound = bound("rel_tol", *picks.rel_tol);
  } else if (picks.abs_tol) {
    t.kind = Tolerance::Kind::absolute;
    t.bound = bound("abs_tol", *picks.abs_tol);
  } else if (ulps) {
    t.kind = Tolerance::Kind::ulps;
    t.bound = bound("ulps", *picks.ulps);
  } else if (picks.faithful_binary64 || picks.faithful_binary32) {
    t.kind = Tolerance::Kind::faithful_binary;
  }
  return t;
}


CheckReport check_rows(const std::vector<CheckRow>& rows, const Tolerance& tolerance) {
  if (rows.empty()) throw std::invalid_argument("rows: no rows to check");
  std::string text = "[";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    nlohmann::ordered_json j;
    j["expr"] = rows[i].expr;
    j["value"] = rows[i].value;
    text += (i ? ",\n" : "") + j.dump();
  }
  text += "]\n";
  const std::string name = "rows";
  std::vector<ValidatedItem> items;
  try {
    std::istringstream in(text);
    read_check_input(in, name, {}, [&](const CheckItem& item) { items.push_back(validate_item(item, name)); });
  } catch (const InputError& e) {
    throw std::invalid_argument(e.what());
  }
  CheckReport report;
  report.tolerance = tolerance.describe();
  const BinaryFormat& format = binary_format(tolerance.format_bits);
  report.ulps_format = format.name;
  UlpSummary ulps(tolerance, format);
  CheckDetail detail;  // the JSON report: every row with its fields
  for (const ValidatedItem& v : items) {
    ItemVerdict verdict;
    try {
      verdict = check_item(v, tolerance, detail);
    } catch (const ExpressionError& e) {
      throw std::invalid_argument(name + ":" + std::to_string(v.item.line) + ": " + e.what());
    }
    switch (verdict.verdict) {
      case Verdict::pass: ++report.passed; break;
      case Verdict::fail: ++report.failed; break;
      case Verdict::uncertified: ++report.uncertified; break;
    }
    if (v.item.kind == CheckItem::Kind::value) ulps.add(v.call.name, v.item.line, verdict);
    report.rows.push_back(check_row_json(v.item, verdict, format).dump());
  }
  nlohmann::ordered_json summary = nlohmann::ordered_json::array();
  for (const FunctionUlps& f : ulps.functions()) summary.push_back(function_ulps_json(f));
  report.functions = summary.dump();
  report.hint = ulps.double_precision_hint();
  return report;
}

}  // namespace qwell::python
