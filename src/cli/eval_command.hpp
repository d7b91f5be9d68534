// `qwell eval EXPR`: one certified value at a point.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct EvalOptions {
  std::string expression;
  std::string digits = "50";
  std::string format = "text";
  bool list = false;
};

void setup_eval(CLI::App& app, EvalOptions& options);
int run_eval(const EvalOptions& options);

}  // namespace qwell::cli
