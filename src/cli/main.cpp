// The qwell command: assembles the subcommands, one file each.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "common.hpp"
#include "qwell/io/output_file.hpp"
#include "qwell/model/constants.hpp"
#include "atlas_command.hpp"
#include "check_command.hpp"
#include "check_trajectory_command.hpp"
#include "constants_command.hpp"
#include "escape_command.hpp"
#include "escape_scan_command.hpp"
#include "eval_command.hpp"
#include "plot_command.hpp"
#include "response_command.hpp"
#include "simulate_command.hpp"
#include "tables_command.hpp"
#include "verify_command.hpp"

namespace {

// Standard output, flushed and checked once for every command: a write the
// system refused (`> /dev/full`, a closed pipe, a full disk) is exit 4, not a
// silent success with the output lost.
int with_standard_output_checked(const std::string& command, int code) {
  using namespace qwell::cli;
  errno = 0;
  std::cout.flush();
  const bool stream_failed = !std::cout;
  const bool flush_failed = std::fflush(stdout) != 0;
  const int error = errno;
  if (!stream_failed && !flush_failed && !std::ferror(stdout)) return code;
  std::cerr << "qwell " << command << ": cannot write standard output"
            << (error != 0 ? std::string(": ") + std::strerror(error) : std::string()) << "\n";
  return kExitWriteFailed;
}

int run(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  std::string command = "qwell";
  for (int i = 1; i < argc; ++i)
    if (argv[i][0] != '-') {
      command = qwell::cli::printable(argv[i]);
      break;
    }
  return with_standard_output_checked(command, run(argc, argv));
}

namespace {

int run(int argc, char** argv) {
  using namespace qwell::cli;
  CLI::App app{"qwell: certified analytics of the truncated quartic well (Farid)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("qwell ") + kQwellVersion);

  ConstantsOptions constants_options;
  auto* constants = app.add_subcommand("constants", "the paper's constants, certified, each by several routes");
  setup_constants(*constants, constants_options);

  EvalOptions eval_options;
  auto* eval = app.add_subcommand("eval", "one certified value at a point, e.g. f_s(1.184)");
  setup_eval(*eval, eval_options);

  VerifyOptions verify_options;
  auto* verify = app.add_subcommand("verify", "check every closed form and printed number of the paper");
  setup_verify(*verify, verify_options);

  CheckOptions check_options;
  auto* check = app.add_subcommand("check", "check another implementation's values against the certified references");
  setup_check(*check, check_options);

  CheckTrajectoryOptions check_trajectory_options;
  auto* check_trajectory = app.add_subcommand(
      "check-trajectory", "check another implementation's simulation of Eq. (2) against a certified run");
  setup_check_trajectory(*check_trajectory, check_trajectory_options);

  TablesOptions tables_options;
  auto* tables = app.add_subcommand("tables", "write the reference tables");
  setup_tables(*tables, tables_options);

  EscapeOptions escape_options;
  auto* escape = app.add_subcommand("escape", "integrate Eq. (2) from rest: escape before T? (reference verdict)");
  setup_escape(*escape, escape_options);

  EscapeScanOptions escape_scan_options;
  auto* escape_scan = app.add_subcommand("escape-scan", "a grid of escape results (CSV), threads and shards");
  setup_escape_scan(*escape_scan, escape_scan_options);

  ResponseOptions response_options;
  auto* response = app.add_subcommand("response", "first-beat maximal energy by simulation beside xi_tilde (Fig. 15(b))");
  setup_response(*response, response_options);

  SimulateOptions simulate_options;
  auto* simulate = app.add_subcommand("simulate", "time history of Eq. (2) from rest beside the slow flow Eq. (10)");
  setup_simulate(*simulate, simulate_options);

  AtlasOptions atlas_options;
  auto* atlas = app.add_subcommand("atlas", "the escape atlas: grid, horizons, ensembles, lines; chunked, resumable");
  setup_atlas(*atlas, atlas_options);

  PlotOptions plot_options;
  auto* plot = app.add_subcommand("plot", "draw the paper's figures with gnuplot from the tables and the model");
  setup_plot(*plot, plot_options);

  // CLI11 reports an unknown first word as "a subcommand is required".
  const auto all = app.get_subcommands([](CLI::App*) { return true; });
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(all.begin(), all.end(), [&](CLI::App* sub) { return sub->check_name(argv[1]); })) {
    std::string known;
    for (const CLI::App* sub : all) known += (known.empty() ? "" : ", ") + sub->get_name();
    std::cerr << "qwell: unknown subcommand '" << printable(argv[1]) << "'; expected one of " << known << "\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 names the option or subcommand; say which subcommand it was for.
    std::string where = "qwell";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::cerr << where << ": " << printable(e.what()) << (app.get_subcommands().empty() ? " (qwell --help lists the subcommands)" : "")
              << "\n";
    return kExitBadInput;
  }
  try {
    if (constants->parsed()) return run_constants(constants_options);
    if (eval->parsed()) return run_eval(eval_options);
    if (tables->parsed()) return run_tables(tables_options);
    if (verify->parsed()) return run_verify(verify_options);
    if (check->parsed()) return run_check(check_options);
    if (check_trajectory->parsed()) return run_check_trajectory(check_trajectory_options);
    if (plot->parsed()) return run_plot(plot_options);
    if (escape->parsed()) return run_escape(escape_options);
    if (escape_scan->parsed()) return run_escape_scan(escape_scan_options);
    if (response->parsed()) return run_response(response_options);
    if (simulate->parsed()) return run_simulate(simulate_options);
    if (atlas->parsed()) return run_atlas(atlas_options);
  } catch (const UsageError& e) {
    std::cerr << "qwell " << app.get_subcommands().front()->get_name() << ": " << printable(e.what()) << "\n";
    return kExitBadInput;
  } catch (const qwell::RoutesDisagree& e) {
    std::cerr << "qwell " << app.get_subcommands().front()->get_name() << ": check failed: " << printable(e.what()) << "\n";
    return kExitCheckFailed;
  } catch (const qwell::io::WriteFailed& e) {
    std::cerr << "qwell " << app.get_subcommands().front()->get_name() << ": " << printable(e.what()) << "\n";
    return kExitWriteFailed;
  } catch (const ToolFailed& e) {
    std::cerr << "qwell " << app.get_subcommands().front()->get_name() << ": " << printable(e.what()) << "\n";
    return kExitToolFailed;
  } catch (const std::exception& e) {
    std::cerr << "qwell: internal error (a bug: please report it with the command line): " << printable(e.what()) << "\n";
    return kExitInternalError;
  }
  return kExitOk;
}

}  // namespace
