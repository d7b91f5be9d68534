#include "tolerance_options.hpp"

#include "common.hpp"
#include "qwell/check/check_text.hpp"

namespace qwell::cli {

void add_tolerance_options(CLI::App& app, ToleranceOptions& options, const std::string& format_bits_use) {
  options.ulps_option = app.add_option(
      "--ulps", options.ulps,
      "pass when the value, read as the nearest binary64 (or --format-bits 32) number, is within N ulps of the "
      "true value (0.5: correctly rounded)");
  app.add_flag("--faithful-binary64", options.faithful_binary64,
               "pass when the value read in binary64 is one of the two doubles that bracket the true value");
  app.add_flag("--faithful-binary32", options.faithful_binary32,
               "pass when the value read in binary32 is one of the two floats that bracket the true value");
  options.format_bits_option = app.add_option("--format-bits", options.format_bits,
                                              "64 or 32: the binary format of " + format_bits_use + " (default 64)");
  app.add_flag("--binary32", options.binary32, "the same as --format-bits 32");
  options.rel_tol_option = app.add_option("--rel-tol", options.rel_tol, "pass when the relative error is at most X");
  options.abs_tol_option = app.add_option("--abs-tol", options.abs_tol, "pass when the absolute error is at most X");
  options.digits_option = app.add_option("--digits", options.digits, "pass with at least D correct significant digits");
}

namespace {

bool given(const CLI::Option* option, const std::string& value) {
  return option ? option->count() > 0 : !value.empty();
}

}  // namespace

Tolerance parse_tolerance(const ToleranceOptions& o) {
  const bool relative = given(o.rel_tol_option, o.rel_tol), absolute = given(o.abs_tol_option, o.abs_tol),
             digits = given(o.digits_option, o.digits), ulps = given(o.ulps_option, o.ulps);
  if (relative + absolute + digits + ulps + o.faithful_binary64 + o.faithful_binary32 > 1)
    throw UsageError(
        "give at most one of --ulps, --faithful-binary64, --faithful-binary32, --rel-tol, --abs-tol, --digits");
  Tolerance t;
  if (given(o.format_bits_option, o.format_bits)) {
    if (o.format_bits != "64" && o.format_bits != "32")
      throw UsageError("--format-bits: expected 64 or 32, got '" + visible_text(o.format_bits) + "'");
    t.format_bits = o.format_bits == "32" ? 32 : 64;
  }
  if (o.binary32) {
    if (given(o.format_bits_option, o.format_bits) && t.format_bits != 32)
      throw UsageError("--binary32 contradicts --format-bits " + o.format_bits);
    t.format_bits = 32;
  }
  if (o.faithful_binary64 && t.format_bits != 64)
    throw UsageError("--faithful-binary64 with a 32-bit format: use --faithful-binary32");
  if (o.faithful_binary32) {
    if (given(o.format_bits_option, o.format_bits) && t.format_bits != 32)
      throw UsageError("--faithful-binary32 contradicts --format-bits " + o.format_bits);
    t.format_bits = 32;
  }
  auto bound = [](const std::string& option, const std::string& text) {
    auto d = ExactDecimal::parse(text);
    if (!d || d->negative())
      throw UsageError(option + ": expected a non-negative decimal such as 1e-12, got '" + visible_text(text) + "'");
    return text;
  };
  if (relative) {
    t.kind = Tolerance::Kind::relative;
    t.bound = bound("--rel-tol", o.rel_tol);
  } else if (absolute) {
    t.kind = Tolerance::Kind::absolute;
    t.bound = bound("--abs-tol", o.abs_tol);
  } else if (digits) {
    t.kind = Tolerance::Kind::digits;
    t.digits = parse_digits(o.digits);
  } else if (ulps) {
    t.kind = Tolerance::Kind::ulps;
    t.bound = bound("--ulps", o.ulps);
  } else if (o.faithful_binary64 || o.faithful_binary32) {
    t.kind = Tolerance::Kind::faithful_binary;
  }
  return t;
}

}  // namespace qwell::cli
