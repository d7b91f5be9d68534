// What every subcommand shares: exit codes, input validation, output helpers.
#pragma once

#include <filesystem>
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace qwell::cli {

// Exit codes, the same for every subcommand (docs/exit-codes.md).
constexpr int kExitOk = 0;
constexpr int kExitCheckFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 3;  // a bug: please report it
constexpr int kExitWriteFailed = 4;    // the system refused a write (full disk, I/O error, closed output)
constexpr int kExitToolFailed = 5;     // an external program (gnuplot) failed or wrote nothing

// Unusable input: the message names the input and what was expected.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An external program the command runs (gnuplot) failed: exit 5.
struct ToolFailed : std::runtime_error {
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

// An option whose empty value ('') is refused rather than taken for "not
// given" (--threads '', --lines ''): CLI11 then exits 2 naming the option.
CLI::Option* refuse_empty(CLI::Option* option);

// Echoed input made safe for a terminal and a log: control characters (but
// newline and tab), DEL and bytes that are not UTF-8 shown as \xNN. Every
// message main() prints goes through it.
std::string printable(const std::string& text);

// Output files (--out FILE, --summary FILE), through qwell/io/output_file.hpp:
// checked before any work (UsageError naming the option: a missing or
// read-only folder, a folder given as the file, a full file system) ...
void require_output_file(const std::string& path, const std::string& option);
// ... two options naming one file refused (the second would replace the first) ...
void require_distinct_outputs(const std::string& path_a, const std::string& option_a, const std::string& path_b,
                              const std::string& option_b);
// ... and written whole: a regular file replaced through a temporary file and
// a rename, a device or FIFO written through, a symbolic link followed; a
// write the system refuses throws io::WriteFailed naming the option (exit 4).
void write_output_file(const std::string& path, const std::string& content, const std::string& option);

}  // namespace qwell::cli
