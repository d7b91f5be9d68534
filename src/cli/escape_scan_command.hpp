// `qwell escape-scan`: a grid of `qwell escape` results, one CSV row per
// point, in a fixed order (Omega outer, f inner) whatever the thread count or
// sharding; with --summary, one row per Omega (lowest escaping f, highest
// non-escaping f, escape/no-escape alternations along f) beside f_esc.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "escape_command.hpp"

namespace qwell::cli {

struct EscapeScanOptions {
  std::string Omega, f, threads, shard = "1/1", out, summary;
  bool quiet = false;
  DynamicsOptions dynamics;
  bool certify = false;                 // --certify: the certified verdict's columns per point
  std::string certify_digits = "auto";
};
void setup_escape_scan(CLI::App& app, EscapeScanOptions& options);
int run_escape_scan(const EscapeScanOptions& options);

// Limits: points per grid axis (N of A:B:N), and points one escape-scan run
// computes (after --shard): its rows are held in memory until written whole.
constexpr long kMaxGridPoints = 100000;
constexpr long kMaxScanPoints = 1000000;

// "A:B:N": N exact decimals from A to B inclusive (the step must be a finite
// decimal). Throws UsageError naming `option`.
std::vector<ExactDecimal> parse_grid(const std::string& text, const std::string& option);

}  // namespace qwell::cli
