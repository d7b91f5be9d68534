#include "qwell/tables/table_layout.hpp"

namespace qwell {

std::string expand(const std::string& expression, const std::vector<std::string>& keys,
                   const std::vector<std::string>& row) {
  std::string out = expression;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string placeholder = "{" + keys[i] + "}";
    for (std::size_t at = out.find(placeholder); at != std::string::npos; at = out.find(placeholder, at))
      out.replace(at, placeholder.size(), row[i]);
  }
  return out;
}

std::vector<std::string> table_columns(const TableSpec& spec) {
  std::vector<std::string> columns = spec.keys;
  for (const auto& v : spec.values) {
    columns.push_back(v.name);
    if (v.kind == ValueColumn::Kind::value) columns.push_back(v.name + "_radius");
  }
  return columns;
}

}  // namespace qwell
