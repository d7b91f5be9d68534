// `qwell check FILE`: another implementation's values against the certified
// references, row by row. FILE `-` is standard input.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct CheckOptions {
  std::string file;
  std::string rel_tol, abs_tol, digits, ulps;
  std::string format_bits;        // "64" or "32"; empty: 64
  bool binary32 = false;          // --binary32: --format-bits 32
  bool faithful_binary64 = false, faithful_binary32 = false;
  std::string format = "text";
  bool no_first_pass = false;  // every row by the full path (the output is the same)
  // Set by setup_check, so that an option given with an empty value is an
  // error rather than "not given".
  const CLI::Option* rel_tol_option = nullptr;
  const CLI::Option* abs_tol_option = nullptr;
  const CLI::Option* digits_option = nullptr;
  const CLI::Option* ulps_option = nullptr;
  const CLI::Option* format_bits_option = nullptr;
};

void setup_check(CLI::App& app, CheckOptions& options);
int run_check(const CheckOptions& options);

}  // namespace qwell::cli
