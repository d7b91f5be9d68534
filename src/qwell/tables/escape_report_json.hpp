// An escape report (dynamics/escape_report.hpp) as `qwell escape --format
// json` writes it: the fields of escape_report_fields in order, booleans and
// counts as JSON values, every number a decimal string with the digits that
// are right (right_digits), enclosures as [lower, upper] decimal strings, null
// where a field has no value; the notes beside the fields they qualify, then
// first_beat_end and the agreement. Written from the typed report, never from
// text parsed back.
#pragma once

#include <string>

#include "qwell/dynamics/escape_report.hpp"

namespace qwell {

// The JSON document, indented by two, newline-terminated.
std::string escape_report_json(const EscapeReport& report);

}  // namespace qwell
