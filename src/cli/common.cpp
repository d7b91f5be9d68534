#include "common.hpp"

#include "qwell/model/function_catalogue.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/exact_decimal.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>

#include <unistd.h>


namespace qwell::cli {

long parse_digits(const std::string& text, const std::string& option) {
  const std::string expected = "expected a whole number from 1 to " + std::to_string(kMaxDigits);
  if (text.empty() || text.size() > 8 || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw UsageError(option + ": " + expected + ", got '" + text + "'");
  const long n = std::stol(text);
  if (n < 1 || n > kMaxDigits) throw UsageError(option + ": " + expected + ", got " + text);
  return n;
}

long parse_whole_number(const std::string& text, const std::string& option, long lowest, long highest) {
  const std::string expected =
      option + ": expected a whole number from " + std::to_string(lowest) + " to " + std::to_string(highest) + ", got '" + text + "'";
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError(expected);
  const long long n = std::stoll(text);
  if (n < lowest || n > highest) throw UsageError(expected);
  return static_cast<long>(n);
}

int parse_threads(const std::string& text, int fallback) {
  return text.empty() ? fallback : static_cast<int>(parse_whole_number(text, "--threads", 1, 9999));
}

std::string limits_text() {
  return "Limits: --digits 1 to " + std::to_string(kMaxDigits) + "; decimal exponents of arguments at most " +
         std::to_string(kMaxDecimalExponent) + " in magnitude; harmonic index k of a(k, xi), b(k) at most " +
         std::to_string(kMaxHarmonic) + "; precision budget per value: the bits for the digits asked plus " +
         std::to_string(kPrecisionBudgetExtraBits) + " bits, past which the value is NOT CERTIFIED (exit 1).";
}

std::string format_name(Format f) {
  switch (f) {
    case Format::text: return "text";
    case Format::csv: return "csv";
    case Format::json: return "json";
    case Format::markdown: return "markdown";
    case Format::junit: return "junit";
  }
  return "text";
}

Format parse_format(const std::string& text, const std::vector<Format>& allowed) {
  std::string names;
  for (Format f : allowed) {
    if (text == format_name(f)) return f;
    names += (names.empty() ? "" : ", ") + format_name(f);
  }
  throw UsageError("--format: expected one of " + names + ", got '" + text + "'");
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const auto tmp = path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace qwell::cli
