// The reference tables: deterministic grids of certified values that other
// implementations regression-test against (Boost.Math keeps its reference
// data the same way: generated at high precision, checked in).
#pragma once

#include <string>
#include <vector>

namespace qwell {

struct Table {
  std::string name;         // file stem: "envelope"
  std::string title;        // one line for the summary
  std::string description;  // what the rows are, units, where in the paper
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // cells as printed
};

// A parameter set (Omega, f) the paper's figures use, as exact decimals.
struct ParameterSet {
  std::string id;      // stable claim id
  std::string source;  // "Fig. 5"
  std::string Omega;
  std::string f;
  std::string caption;  // what the caption says happens there
};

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

std::vector<TableSpec> table_specs(const std::vector<ParameterSet>& figure_parameters);

// The header of a spec's CSV (keys, then each value column with its radius).
std::vector<std::string> table_columns(const TableSpec& spec);

// Substitutes {key} placeholders with the row's key values.
std::string expand(const std::string& expression, const std::vector<std::string>& keys,
                   const std::vector<std::string>& row);

// Every table at `digits` significant digits. Numeric cells come in pairs:
// the correctly rounded value and its certified radius (column "<name>_radius").
std::vector<Table> reference_tables(long digits, const std::vector<ParameterSet>& figure_parameters);

// One table as CSV (RFC 4180), with a header line of column names.
std::string table_csv(const Table& table);
// All tables as one JSON document (numbers as strings, to keep their digits).
std::string tables_json(const std::vector<Table>& tables, long digits);
// A Markdown summary: each table's description, columns and first rows.
std::string tables_markdown(const std::vector<Table>& tables, long digits);

}  // namespace qwell
