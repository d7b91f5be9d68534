// `qwell check-trajectory FILE`: another implementation's simulation of
// Eq. (2), sample by sample, against one certified run; and its escape
// verdict against the proved one. FILE `-` is standard input.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "tolerance_options.hpp"

namespace qwell::cli {

struct CheckTrajectoryOptions {
  std::string file;
  std::string Omega, f, phase = "cos", phi = "0", q0 = "0", p0 = "0";
  ToleranceOptions tolerance;  // as `qwell check`'s
  std::string format = "text";
  std::string certify_digits = "auto";
  std::string escape_time;  // T or none; else the file's escape record, if any
  std::string horizon;      // the certified run's end; default: the last sample (or the stated escape)
};

void setup_check_trajectory(CLI::App& app, CheckTrajectoryOptions& options);
int run_check_trajectory(const CheckTrajectoryOptions& options);

}  // namespace qwell::cli
