// RFC 4180 output: quoting a field only where it needs it.
#pragma once

#include <string>
#include <vector>

namespace qwell {

// The field as it must appear in a CSV record.
std::string csv_field(const std::string& s);
// A record: the fields quoted as needed, comma-separated, newline-terminated.
std::string csv_line(const std::vector<std::string>& cells);
// A double result as a cell: 11 significant digits (%.11g), byte-identical on
// every machine (glibc prints correctly rounded decimals).
std::string number_text(double x);

}  // namespace qwell
