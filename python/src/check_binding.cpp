#include "check_binding.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <stdexcept>

#include "qwell/check/check_input.hpp"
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

namespace {

// `qwell check --format json`'s row (check_command.cpp), field for field.
std::string json_row(const CheckItem& item, const ItemVerdict& verdict, const BinaryFormat& format) {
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
    j["ulps"] = verdict.ulps.text(format);
    j["correctly_rounded"] = verdict.ulps.correctly_rounded ? nlohmann::ordered_json(*verdict.ulps.correctly_rounded)
                                                            : nlohmann::ordered_json(nullptr);
    j["faithful"] =
        verdict.ulps.faithful ? nlohmann::ordered_json(*verdict.ulps.faithful) : nlohmann::ordered_json(nullptr);
  }
  j["reference_digits"] = verdict.reference_digits;
  j["verdict"] = verdict.verdict == Verdict::uncertified ? "uncertified" : (pass ? "pass" : "fail");
  j["pass"] = pass;
  if (!pass) j["reason"] = verdict.reason;
  return j.dump();
}

// `qwell check`'s per-function summary in ulps (FunctionUlps in
// check_command.cpp), for its JSON "functions": the largest error in ulps and
// its row, how many rows are correctly rounded and faithful.
struct FunctionUlps {
  std::string function;
  long rows = 0;
  std::string max_ulps;       // the largest upper bound shown; empty: none known
  bool max_infinite = false;  // a row not representable, or a value read as infinity
  long max_line = 0;
  long correctly_rounded = 0, faithful = 0, undecided_correctly_rounded = 0, undecided_faithful = 0;
  void add(const UlpFigures& f, long line, const BinaryFormat& format) {
    ++rows;
    if (f.correctly_rounded) correctly_rounded += *f.correctly_rounded;
    else ++undecided_correctly_rounded;
    if (f.faithful) faithful += *f.faithful;
    else ++undecided_faithful;
    if (!f.known || max_infinite) return;
    if (!f.representable || f.value_overflows) {
      max_infinite = true;
      max_ulps = f.text(format);
      max_line = line;
      return;
    }
    const auto shown = ExactDecimal::parse(f.ulps);
    if (!shown) return;
    if (max_ulps.empty() || shown->compare_exact(*ExactDecimal::parse(max_ulps)) > 0) {
      max_ulps = f.ulps;
      max_line = line;
    }
  }
  nlohmann::ordered_json json() const {
    nlohmann::ordered_json j;
    j["function"] = function;
    j["rows"] = rows;
    j["max_ulps"] = max_ulps.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(max_ulps);
    j["max_ulps_line"] = max_line;
    j["correctly_rounded"] = correctly_rounded;
    j["faithful"] = faithful;
    j["undecided_correctly_rounded"] = undecided_correctly_rounded;
    j["undecided_faithful"] = undecided_faithful;
    return j;
  }
};

// `qwell check`'s note when the decimal default fails values with a double's
// digits that are faithful in binary64 (the same text, so the JSON is identical).
std::string double_hint(long n) {
  return std::to_string(n) + " failed " + (n == 1 ? "row has" : "rows have") +
         " 16 or 17 significant digits, as a shortest round-trip double has, and " + (n == 1 ? "is" : "are") +
         " faithful in binary64 (one of the two doubles that bracket the true value): to judge a double-precision "
         "implementation as doubles, use --faithful-binary64 (or --ulps 1)";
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
  const BinaryFormat& format = binary_format(tolerance.format_bits);
  report.ulps_format = format.name;
  std::vector<FunctionUlps> functions;  // in order of first appearance
  std::map<std::string, std::size_t> function_at;
  long double_hints = 0;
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
    if (v.item.kind == CheckItem::Kind::value) {
      auto [it, added] = function_at.emplace(v.call.name, functions.size());
      if (added) {
        functions.emplace_back();
        functions.back().function = v.call.name;
      }
      functions[it->second].add(verdict.ulps, v.item.line, format);
      if (tolerance.kind == Tolerance::Kind::faithful && format.precision == 53 && verdict.verdict == Verdict::fail &&
          (verdict.supplied_digits == 16 || verdict.supplied_digits == 17) && verdict.ulps.faithful.value_or(false))
        ++double_hints;
    }
    report.rows.push_back(json_row(v.item, verdict, format));
  }
  nlohmann::ordered_json summary = nlohmann::ordered_json::array();
  for (const FunctionUlps& f : functions) summary.push_back(f.json());
  report.functions = summary.dump();
  if (double_hints) report.hint = double_hint(double_hints);
  return report;
}

}  // namespace qwell::python
