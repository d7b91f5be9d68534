#include "common.hpp"

#include "qwell/io/output_file.hpp"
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

CLI::Option* refuse_empty(CLI::Option* option) {
  return option->check(CLI::Validator(
      [](std::string& value) { return value.empty() ? std::string("expected a value, got ''") : std::string(); }, ""));
}

std::string printable(const std::string& text) {
  std::string out;
  auto escape = [&](unsigned char c) {
    static const char* hex = "0123456789abcdef";
    out += "\\x";
    out += hex[c >> 4];
    out += hex[c & 15];
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n' || c == '\t' || (c >= 0x20 && c < 0x7f)) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlongs, no surrogates) is kept.
    const std::size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool valid = n > 0 && i + n <= text.size();
    for (std::size_t k = 1; valid && k < n; ++k) valid = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (valid && n >= 3) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      if ((c == 0xe0 && c1 < 0xa0) || (c == 0xed && c1 > 0x9f) || (c == 0xf0 && c1 < 0x90) || (c == 0xf4 && c1 > 0x8f))
        valid = false;
    }
    if (!valid) {
      escape(c);
      ++i;
      continue;
    }
    out.append(text, i, n);
    i += n;
  }
  return out;
}

void require_output_file(const std::string& path, const std::string& option) {
  const std::string problem = io::output_file_problem(path);
  if (!problem.empty()) throw UsageError(option + ": " + problem);
}

void require_distinct_outputs(const std::string& path_a, const std::string& option_a, const std::string& path_b,
                              const std::string& option_b) {
  namespace fs = std::filesystem;
  if (path_a.empty() || path_b.empty()) return;
  const fs::path a = io::resolved_output(path_a), b = io::resolved_output(path_b);
  std::error_code ec;
  bool same = a == b || fs::equivalent(a, b, ec);
  // One device or FIFO named twice is written through twice, in order: that is what was asked.
  const auto status = fs::status(a, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) same = false;
  if (same)
    throw UsageError(option_b + ": '" + path_b + "' is the file " + option_a + " writes ('" + path_a +
                     "'); expected another file");
}

void write_output_file(const std::string& path, const std::string& content, const std::string& option) {
  try {
    io::write_output_file(path, content);
  } catch (const io::WriteFailed& e) {
    throw io::WriteFailed(option + ": " + e.what());
  }
}

}  // namespace qwell::cli
