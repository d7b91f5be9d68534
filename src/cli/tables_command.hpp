// `qwell tables`: writes the reference tables (CSV each, a JSON bundle, a
// Markdown summary) into a folder.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct TablesOptions {
  std::string out = "tables";
  std::string digits = "25";
};

void setup_tables(CLI::App& app, TablesOptions& options);
int run_tables(const TablesOptions& options);

}  // namespace qwell::cli
