// `qwell check FILE`: another implementation's values against the certified
// references, row by row.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct CheckOptions {
  std::string file;
  std::string rel_tol, abs_tol, digits;
  std::string format = "text";
};

void setup_check(CLI::App& app, CheckOptions& options);
int run_check(const CheckOptions& options);

}  // namespace qwell::cli
