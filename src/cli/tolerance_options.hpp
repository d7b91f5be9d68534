// The tolerance options shared by every command that judges another
// implementation's values against certified enclosures (`qwell check`,
// `qwell check-trajectory`): --ulps, --faithful-binary64/32, --format-bits,
// --binary32, --rel-tol, --abs-tol, --digits; at most one tolerance, the
// default faithful rounding of the decimal.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "qwell/check/check_tolerance.hpp"

namespace qwell::cli {

struct ToleranceOptions {
  std::string rel_tol, abs_tol, digits, ulps;
  std::string format_bits;  // "64" or "32"; empty: 64
  bool binary32 = false;    // --binary32: --format-bits 32
  bool faithful_binary64 = false, faithful_binary32 = false;
  // Set by add_tolerance_options, so that an option given with an empty
  // value is an error rather than "not given".
  const CLI::Option* rel_tol_option = nullptr;
  const CLI::Option* abs_tol_option = nullptr;
  const CLI::Option* digits_option = nullptr;
  const CLI::Option* ulps_option = nullptr;
  const CLI::Option* format_bits_option = nullptr;
};

// Adds the options to `app`; `format_bits_use` says what --format-bits
// chooses the format of ("--ulps and of every row's ulps").
void add_tolerance_options(CLI::App& app, ToleranceOptions& options, const std::string& format_bits_use);

// The tolerance the options give; throws UsageError naming the option (two
// tolerances, a bound that is not a non-negative decimal, contradicting
// formats).
Tolerance parse_tolerance(const ToleranceOptions& options);

}  // namespace qwell::cli
