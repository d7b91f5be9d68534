// Runs the qwell command as a user would, capturing what it prints.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace qwell::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout, then stderr when `merge` is set
};

// A shell command line as is (pipes, FIFOs), capturing its stdout.
inline CommandResult run_shell(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `args` is appended to the qwell binary's path and run by the shell.
inline CommandResult run(const std::string& args, bool merge = true) {
  return run_shell(std::string(QWELL_CLI) + " " + args + (merge ? " 2>&1" : " 2>/dev/null"));
}

}  // namespace qwell::testing
