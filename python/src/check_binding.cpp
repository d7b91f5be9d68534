#include "check_binding.hpp"

#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>

#include "qwell/check/check_input.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell::python {

Tolerance tolerance_from(const std::optional<std::string>& tolerance, const std::optional<long>& digits,
                         const std::optional<std::string>& rel_tol, const std::optional<std::string>& abs_tol) {
  if (tolerance && *tolerance != "faithful")
    throw std::invalid_argument("tolerance: expected 'faithful' or None, got '" + *tolerance + "'");
  if (static_cast<int>(digits.has_value()) + rel_tol.has_value() + abs_tol.has_value() > 1)
    throw std::invalid_argument("give at most one of digits, rel_tol, abs_tol");
  if (tolerance && (digits || rel_tol || abs_tol))
    throw std::invalid_argument("tolerance='faithful' excludes digits, rel_tol and abs_tol");
  auto bound = [](const std::string& name, const std::string& text) {
    auto d = ExactDecimal::parse(text);
    if (!d || d->negative())
      throw std::invalid_argument(name + ": expected a non-negative decimal such as 1e-12, got '" + text + "'");
    return text;
  };
  Tolerance t;
  if (digits) {
    if (*digits < 1 || *digits > 1000000)
      throw std::invalid_argument("digits: expected a whole number from 1 to 1000000, got " + std::to_string(*digits));
    t.kind = Tolerance::Kind::digits;
    t.digits = *digits;
  } else if (rel_tol) {
    t.kind = Tolerance::Kind::relative;
    t.bound = bound("rel_tol", *rel_tol);
  } else if (abs_tol) {
    t.kind = Tolerance::Kind::absolute;
    t.bound = bound("abs_tol", *abs_tol);
  }
  return t;
}

namespace {

// `qwell check --format json`'s row (check_command.cpp), field for field.
std::string json_row(const CheckItem& item, const ItemVerdict& verdict) {
  const bool pass = verdict.verdict == Verdict::pass;
  nlohmann::ordered_json j;
  j["line"] = item.line;
  j["expr"] = item.expression;
  j["column"] = item.column;
  j["value"] = item.text;
  j["reference"] = verdict.reference;
  if (!verdict.radius.empty()) j["reference_radius"] = verdict.radius;
  if (!verdict.absolute_error.empty()) j["absolute_error"] = verdict.absolute_error;
  if (!verdict.relative_error.empty()) j["relative_error"] = verdict.relative_error;
  if (item.kind == CheckItem::Kind::value) {
    j["supplied_digits"] = verdict.supplied_digits;
    j["correct_digits"] = verdict.correct_digits;
  }
  j["reference_digits"] = verdict.reference_digits;
  j["verdict"] = verdict.verdict == Verdict::uncertified ? "uncertified" : (pass ? "pass" : "fail");
  j["pass"] = pass;
  if (!pass) j["reason"] = verdict.reason;
  return j.dump();
}

}  // namespace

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
    report.rows.push_back(json_row(v.item, verdict));
  }
  return report;
}

}  // namespace qwell::python
