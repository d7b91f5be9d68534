// The reference tables: deterministic grids of certified values that other
// implementations regression-test against (Boost.Math keeps its reference
// data the same way: generated at high precision, checked in).
#pragma once

#include <string>
#include <vector>

#include "qwell/tables/table_layout.hpp"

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

std::vector<TableSpec> table_specs(const std::vector<ParameterSet>& figure_parameters);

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
