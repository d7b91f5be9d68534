// One row of a check's JSON "rows" (qwell check --format json and the Python
// module's report): header-only, like ulp_summary_json.hpp, for the callers
// that already use nlohmann::json. Echoed text goes through valid_utf8, so a
// row with invalid UTF-8 in the input is written, never a JSON error.
#pragma once

#include <nlohmann/json.hpp>

#include "qwell/check/check_input.hpp"
#include "qwell/check/check_rows.hpp"
#include "qwell/check/check_text.hpp"
#include "qwell/check/check_tolerance.hpp"

namespace qwell {

inline nlohmann::ordered_json check_row_json(const CheckItem& item, const ItemVerdict& verdict, const BinaryFormat& format) {
  const bool pass = verdict.verdict == Verdict::pass;
  auto optional_bool = [](const std::optional<bool>& b) {
    return b ? nlohmann::ordered_json(*b) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json j;
  j["line"] = item.line;
  j["expr"] = valid_utf8(item.expression);
  j["column"] = valid_utf8(item.column);
  j["value"] = valid_utf8(item.text);
  j["reference"] = verdict.reference;
  if (!verdict.radius.empty()) j["reference_radius"] = verdict.radius;
  if (!verdict.absolute_error.empty()) j["absolute_error"] = verdict.absolute_error;
  if (!verdict.relative_error.empty()) j["relative_error"] = verdict.relative_error;
  if (item.kind == CheckItem::Kind::value) {
    j["supplied_digits"] = verdict.supplied_digits;
    j["correct_digits"] = verdict.correct_digits;
    j["ulps"] = verdict.ulps.text(format);
    j["correctly_rounded"] = optional_bool(verdict.ulps.correctly_rounded);
    j["faithful"] = optional_bool(verdict.ulps.faithful);
  }
  j["reference_digits"] = verdict.reference_digits;
  j["verdict"] = verdict.verdict == Verdict::uncertified ? "uncertified" : (pass ? "pass" : "fail");
  j["pass"] = pass;
  if (!pass) j["reason"] = valid_utf8(verdict.reason);
  return j;
}

}  // namespace qwell
