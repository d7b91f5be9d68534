// `qwell check FILE`: another implementation's values against the certified
// references, row by row. FILE `-` is standard input.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "tolerance_options.hpp"

namespace qwell::cli {

struct CheckOptions {
  std::string file;
  ToleranceOptions tolerance;  // --ulps, --faithful-binary64/32, --format-bits, --rel-tol, --abs-tol, --digits
  std::string format = "text";
  bool no_first_pass = false;  // every row by the full path (the output is the same)
};

void setup_check(CLI::App& app, CheckOptions& options);
int run_check(const CheckOptions& options);

}  // namespace qwell::cli
