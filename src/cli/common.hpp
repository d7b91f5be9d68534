// What every subcommand shares: exit codes, input validation, output helpers.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace qwell::cli {

// Exit codes, the same for every subcommand (README).
constexpr int kExitOk = 0;
constexpr int kExitCheckFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 3;  // a bug: please report it

// Unusable input: the message names the input and what was expected.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The project version (CMake's PROJECT_VERSION), for --version and manifests.
constexpr const char* kQwellVersion = QWELL_VERSION;

constexpr long kMaxDigits = 1000000;

// A whole number from `lowest` to `highest` ("--threads 2"); throws UsageError naming the option.
long parse_whole_number(const std::string& text, const std::string& option, long lowest, long highest);
// "--threads N": 1 to 9999 threads, or `fallback` when not given.
int parse_threads(const std::string& text, int fallback);

// "--digits N": a whole number from 1 to kMaxDigits.
long parse_digits(const std::string& text, const std::string& option = "--digits");

// The limits every evaluation enforces, for --help and eval --list.
std::string limits_text();

enum class Format { text, csv, json, markdown, junit };
// Parses one of `allowed`; throws UsageError naming the option otherwise.
Format parse_format(const std::string& text, const std::vector<Format>& allowed);
std::string format_name(Format f);



// Writes `content` to `path` through a temporary file and a rename, so a
// reader never sees half a file (one file; a set of files: StagedFolder).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace qwell::cli
