// `qwell simulate`: the time history of Eq. (2) from rest, q, p and
// H0 = p^2/2 + q^4 (Eq. (4)), its average over one forcing period, beside the
// averaged energy xi(tau) of the slow flow Eq. (10) on the LPT from the same
// start; stops at an escape.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "escape_command.hpp"

namespace qwell::cli {

struct SimulateOptions {
  std::string Omega, f, samples = "2001", format = "csv", digits = "auto";
  DynamicsOptions dynamics;
};
void setup_simulate(CLI::App& app, SimulateOptions& options);
int run_simulate(const SimulateOptions& options);

}  // namespace qwell::cli
