// The layout of a reference table: its key columns, and value columns given
// as `qwell eval` expressions with {key} placeholders. Shared by the table
// generator and by `qwell check`, which re-evaluates files in these layouts.
// Needs nothing of the mathematics (the input parser's fuzz target uses it).
#pragma once

#include <string>
#include <vector>

namespace qwell {

// How a table is made, so that `qwell check` can re-evaluate any file in a
// table's layout: key columns hold exact decimal inputs (or names), value
// columns are `qwell eval` expressions with {key} placeholders.
struct ValueColumn {
  enum class Kind { value, mechanism, escaped, text };
  std::string name;        // column header; a value column is followed by "<name>_radius"
  std::string expression;  // e.g. "f_s({Omega})"; for text columns the literal text
  Kind kind = Kind::value;
};

struct TableSpec {
  std::string name, title, description;
  std::vector<std::string> keys;               // key column headers
  std::vector<std::vector<std::string>> grid;  // one row of key values per table row
  std::vector<ValueColumn> values;
  std::vector<std::string> texts;              // per-row text for Kind::text columns (caption)
};

// The header of a spec's CSV (keys, then each value column with its radius).
std::vector<std::string> table_columns(const TableSpec& spec);

// Substitutes {key} placeholders with the row's key values.
std::string expand(const std::string& expression, const std::vector<std::string>& keys,
                   const std::vector<std::string>& row);

}  // namespace qwell
