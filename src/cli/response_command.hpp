// `qwell response --f F --Omega A:B:N`: the first-beat maximal energy by
// simulation (reference mode over the LPT's first slow-flow period) beside
// xi_tilde(Omega, f) of Eq. (28), Fig. 15(b); a row where the analytic branch
// changes (the SM jump) is marked.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "escape_command.hpp"

namespace qwell::cli {

struct ResponseOptions {
  std::string f, Omega, threads, out;
  DynamicsOptions dynamics;
};
void setup_response(CLI::App& app, ResponseOptions& options);
int run_response(const ResponseOptions& options);

}  // namespace qwell::cli
