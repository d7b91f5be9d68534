// `qwell constants`: the paper's constants, certified, with their routes.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct ConstantsOptions {
  std::string digits = "50";
  std::string format = "text";
  std::vector<std::string> only;
  std::string routes = "all";
  bool estimates = false;
  bool timings = false;
  std::string threads = "1";
};

void setup_constants(CLI::App& app, ConstantsOptions& options);
int run_constants(const ConstantsOptions& options);

}  // namespace qwell::cli
