// The qwell command: assembles the subcommands, one file each.
#include <CLI/CLI.hpp>

#include <iostream>

#include "common.hpp"
#include "constants_command.hpp"

int main(int argc, char** argv) {
  using namespace qwell::cli;
  CLI::App app{"qwell: certified analytics of the truncated quartic well (Farid)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "qwell 0.1.0");

  ConstantsOptions constants_options;
  auto* constants = app.add_subcommand("constants", "the paper's constants, certified, each by several routes");
  setup_constants(*constants, constants_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "qwell: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    if (constants->parsed()) return run_constants(constants_options);
  } catch (const UsageError& e) {
    std::cerr << "qwell " << app.get_subcommands().front()->get_name() << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "qwell: internal error: " << e.what() << "\n";
    return kExitCheckFailed;
  }
  return kExitOk;
}
