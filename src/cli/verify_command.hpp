// `qwell verify`: the claims of the paper, each decided by computation.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct VerifyOptions {
  std::string digits = "50";
  std::string format = "text";
  std::vector<std::string> only;
  bool strict = false;
  bool mutations = false;
};

void setup_verify(CLI::App& app, VerifyOptions& options);
int run_verify(const VerifyOptions& options);

}  // namespace qwell::cli
