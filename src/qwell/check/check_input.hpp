// Reading a file of another implementation's values for `qwell check`.
//
// Three layouts, told apart by content:
//   CSV with the header `expr,value` (RFC 4180 quoting): one expression a row;
//   JSON: an array of objects with "expr" and "value" (strings or numbers);
//   CSV in the layout of one of qwell's reference tables (the same header):
//     every value, mechanism and escape cell is checked; radius columns and
//     text columns are ignored.
// The reader streams: one record at a time goes to the callback, so a file
// of any length is read in bounded memory. Syntax only: names and domains
// are checked later (resolve / validate), with the same file:line.
#pragma once

#include <functional>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "qwell/precision/exact_decimal.hpp"
#include "qwell/tables/table_layout.hpp"

namespace qwell {

// Unusable input; the message starts with "file:line: ".
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckItem {
  enum class Kind { value, mechanism, escaped };
  long line = 0;            // where the record starts (1-based; JSON: the object's line)
  std::string expression;   // as for qwell eval
  Kind kind = Kind::value;
  std::string text;         // their value exactly as written
  std::string column;       // table layout: the column; otherwise "value"
};

// Calls `on_item` for every checkable cell, in file order. `tables` are the
// layouts a table file may have. Throws InputError on malformed input.
void read_check_input(std::istream& in, const std::string& file_name, const std::vector<TableSpec>& tables,
                      const std::function<void(const CheckItem&)>& on_item);

}  // namespace qwell
