// `qwell atlas`: the escape atlas (issue 14) over a grid of (Omega, f) and a
// set of horizons, with optional phase ensembles and lines of fixed Omega,
// computed in chunks through the work queue (chunk_distribution.hpp: threads,
// or MPI ranks under mpirun), committed chunk by chunk into --out so a killed
// run resumes with --resume and ends byte-identical to an uninterrupted one.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct AtlasOptions {
  std::string Omega = "0.8:1.6:9", f = "0.05:0.4:8", T, out;
  std::string ensemble = "0", seed, ensemble_T;     // seed: 1 when not given
  std::string lines, line_f, line_levels, line_T;  // line_levels: 6 when not given
  std::string threads, max_digits = "400";
  bool resume = false, quiet = false;
};
void setup_atlas(CLI::App& app, AtlasOptions& options);
int run_atlas(const AtlasOptions& options);

}  // namespace qwell::cli
