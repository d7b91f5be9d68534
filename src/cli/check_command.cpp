#include "check_command.hpp"

#include <fmt/format.h>

#include <sys/stat.h>

#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "catalogue.hpp"
#include "common.hpp"
#include "tolerance_options.hpp"
#include "qwell/check/check_input.hpp"
#include "qwell/check/check_row_json.hpp"
#include "qwell/check/check_rows.hpp"
#include "qwell/check/check_text.hpp"
#include "qwell/check/ulp_summary_json.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::cli {

void setup_check(CLI::App& app, CheckOptions& options) {
  app.add_option("file", options.file,
                 "CSV (expr,value or a qwell table layout) or JSON [{expr, value}]; - reads standard input")
      ->required();
  add_tolerance_options(app, options.tolerance, "--ulps and of every row's ulps");
  app.add_option("--format", options.format, "text, json or junit (default text)");
  app.add_flag("--no-first-pass", options.no_first_pass,
               "decide every row by the full path, not by a first pass at the format's precision plus 64 bits "
               "(same output, slower)");
  app.footer(
      "Double-precision implementations: --faithful-binary64 (one of the two doubles that bracket the true value)\n"
      "or --ulps N. A value is read as the nearest binary64 number (exactly when it is one); the ulp is Harrison's,\n"
      "as in Muller et al.'s Handbook of Floating-Point Arithmetic, taken at the true value x: 2^(max(e, -1022) - 52)\n"
      "for 2^e <= |x| < 2^(e+1), half that at x = 2^e exactly, so --ulps 0.5 is correct rounding (binary32:\n"
      "2^(max(e, -126) - 23)); a true value at or beyond 2^1024 (binary32: 2^128) is not\n"
      "representable. Every row reports its error in ulps; the summary gives per function the largest error, its\n"
      "row, and how many rows are correctly rounded and faithful.\n"
      "Default tolerance: faithful rounding of the decimal, a value within one unit of its own last digit of the\n"
      "true value (beta = 0.78689...: 0.7869 and 0.7868 pass, 0.7870, 0 and 1e400 fail). Every verdict is decided\n"
      "with certified bounds; a row the reference cannot decide is UNCERTIFIED. Exit 0 all pass, 1 a row failed or\n"
      "is uncertified, 2 unusable input (file:line).");
}

namespace {

std::string xml(const std::string& s) { return xml_text(s); }

// Where the rows come from. A regular file is read twice: validated whole
// first (unusable input: exit 2, nothing printed), then checked. Standard
// input and other non-seekable files (pipes, FIFOs) are read once, validating
// and checking each record as it arrives.
struct Source {
  Source() = default;
  Source(Source&&) = default;
  Source& operator=(Source&&) = default;
  std::string name;  // for file:line
  bool one_pass = false;
  // A fresh stream from the start of a regular file; standard input once.
  std::istream& open() {
    if (name == "stdin") {
      std::ios::sync_with_stdio(false);  // buffered reads from the pipe
      return std::cin;
    }
    file_ = std::make_unique<std::ifstream>(name, std::ios::binary);
    if (!*file_) throw UsageError("cannot read '" + visible_text(name) + "'");
    return *file_;
  }

 private:
  std::unique_ptr<std::ifstream> file_;
};

Source source_of(const std::string& file) {
  Source s;
  if (file == "-") {
    s.name = "stdin";
    s.one_pass = true;
    return s;
  }
  s.name = file;
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) throw UsageError("cannot read '" + visible_text(file) + "'");
  if (S_ISDIR(st.st_mode)) throw UsageError("'" + visible_text(file) + "' is a folder; expected a CSV or JSON file");
  s.one_pass = !S_ISREG(st.st_mode);
  return s;
}

std::string count_text(long n, long undecided) {
  return undecided ? fmt::format("{} ({} undecided)", n, undecided) : std::to_string(n);
}

// The report, streamed in the chosen format. finish() always completes the
// document, also when checking stops at an input or internal error, so a
// reader never gets a document cut off half-way. Every text echoed from the
// input goes through check_text (valid UTF-8; XML: no control characters).
class Report {
 public:
  Report(std::ostream& out, Format format, std::string file, const Tolerance& tolerance)
      : out_(out), format_(format), file_(std::move(file)), tolerance_(tolerance),
        binary_(binary_format(tolerance.format_bits)), ulps_(tolerance, binary_) {}

  void begin(std::optional<long> items) {
    if (format_ == Format::json)
      out_ << "{\n  \"file\": " << json(file_) << ",\n  \"tolerance\": " << json(tolerance_.describe())
           << ",\n  \"ulps_format\": " << json(binary_.name) << ",\n  \"rows\": [\n";
    if (format_ == Format::junit) {
      out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"qwell check " << xml(file_)
           << "\"";
      if (items) out_ << " tests=\"" << *items << "\"";
      out_ << ">\n";
    }
  }

  // Which rows row() prints with their fields; the others it only counts.
  // (An uncertified row always has its fields: no first pass decides it.)
  CheckDetail detail(bool first_pass) const {
    CheckDetail d;
    d.first_pass = first_pass;
    if (format_ == Format::text) {
      d.pass_fields = passes_.size() < kShown;
      d.fail_fields = failures_.size() < kShown;
    } else if (format_ == Format::junit) {
      d.pass_fields = false;  // a passing test case is its name only
    }
    return d;
  }

  void row(const ValidatedItem& v, const ItemVerdict& verdict) {
    const CheckItem& item = v.item;
    switch (verdict.verdict) {
      case Verdict::pass: ++passed_; break;
      case Verdict::fail: ++failed_; break;
      case Verdict::uncertified: ++uncertified_; break;
    }
    const bool pass = verdict.verdict == Verdict::pass;
    if (item.kind == CheckItem::Kind::value) {
      ulps_.add(v.call.name, item.line, verdict);
    }
    const std::string ulps = verdict.ulps.text(binary_);
    if (format_ == Format::text) {
      std::vector<std::string>& list =
          pass ? passes_ : (verdict.verdict == Verdict::fail ? failures_ : uncertain_);
      if (list.size() >= kShown) {
        first_ = false;
        return;  // counted only
      }
    }
    const std::string name = verdict_name(verdict.verdict);
    const std::string where = fmt::format("{}:{}", file_, item.line);
    const std::string what = item.column == "value" ? item.expression : item.column + " = " + item.expression;
    if (format_ == Format::json) {
      out_ << (first_ ? "" : ",\n") << "    " << check_row_json(item, verdict, binary_).dump();
    } else if (format_ == Format::junit) {
      out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"" << xml("line " + std::to_string(item.line) + ": " + what)
           << "\"";
      if (pass) {
        out_ << "/>\n";
      } else {
        const char* element = verdict.verdict == Verdict::fail ? "failure" : "error";
        std::string body = fmt::format("value {}, reference {}", item.text, verdict.reference.empty() ? "-" : verdict.reference);
        if (item.kind == CheckItem::Kind::value) body += fmt::format(", error {} ulps of {}", ulps, binary_.name);
        out_ << "><" << element << " type=\"" << (verdict.verdict == Verdict::fail ? "fail" : "uncertified")
             << "\" message=\"" << xml(verdict.reason) << "\">" << xml(body) << "</" << element << "></testcase>\n";
      }
    } else {
      std::string line;
      if (verdict.verdict == Verdict::uncertified) {
        line = fmt::format("{} UNCERTIFIED {}: value {} ({})", where, what, item.text, verdict.reason);
      } else if (item.kind == CheckItem::Kind::value) {
        line = fmt::format("{} {} {}: value {} reference {} abs err {} rel err {} ulps {} correct digits {}/{}{}", where,
                           name, what, item.text, verdict.reference, verdict.absolute_error,
                           verdict.relative_error.empty() ? "-" : verdict.relative_error, ulps, verdict.correct_digits,
                           verdict.supplied_digits, pass ? "" : " (" + verdict.reason + ")");
      } else {
        line = fmt::format("{} {} {}: {} (reference {})", where, name, what, item.text, verdict.reference);
      }
      line = visible_text(line);
      if (pass) passes_.push_back(line);
      else if (verdict.verdict == Verdict::fail) failures_.push_back(line);
      else uncertain_.push_back(line);
    }
    first_ = false;
  }

  // `error`: the input or internal error checking stopped at, if any.
  void finish(const std::optional<std::string>& error) {
    const long rows = passed_ + failed_ + uncertified_;
    if (format_ == Format::json) {
      out_ << (first_ ? "" : "\n") << "  ],\n";
      if (error) out_ << "  \"error\": " << json(*error) << ",\n";
      nlohmann::ordered_json functions = nlohmann::ordered_json::array();
      for (const auto& f : ulps_.functions()) functions.push_back(function_ulps_json(f));
      out_ << "  \"functions\": " << functions.dump() << ",\n";
      if (ulps_.double_precision_rows()) out_ << "  \"hint\": " << json(ulps_.double_precision_hint()) << ",\n";
      out_ << "  \"summary\": {\"rows\": " << rows << ", \"passed\": " << passed_ << ", \"failed\": " << failed_
           << ", \"uncertified\": " << uncertified_ << ", \"complete\": " << (error ? "false" : "true") << "}\n}\n";
    } else if (format_ == Format::junit) {
      if (error)
        out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"stopped\"><error type=\"input\" message=\""
             << xml(*error) << "\"/></testcase>\n";
      if (!ulps_.functions().empty()) out_ << "<system-out>" << xml_block(ulp_table()) << "</system-out>\n";
      out_ << "</testsuite>\n</testsuites>\n";
    } else {
      // Uncertified rows first: they need a person.
      auto print = [&](const std::vector<std::string>& lines, long count, const char* more) {
        for (const auto& l : lines) out_ << l << "\n";
        if (count > static_cast<long>(lines.size()))
          out_ << "... " << count - static_cast<long>(lines.size()) << " more " << more << "\n";
      };
      print(uncertain_, uncertified_, "uncertified");
      print(failures_, failed_, "failed");
      print(passes_, passed_, "passes");
      if (error) out_ << "stopped: " << visible_text(*error) << "\n";
      if (!ulps_.functions().empty()) out_ << ulp_table();
      if (ulps_.double_precision_rows()) out_ << "note: " << ulps_.double_precision_hint() << "\n";
      out_ << visible_text(fmt::format("{}: {} cells checked against {}{}; {} passed, {} failed, {} uncertified",
                                       file_, rows, tolerance_.describe(), error ? " before the error" : "", passed_,
                                       failed_, uncertified_))
           << "\n";
    }
    out_.flush();
  }

  bool all_passed() const { return failed_ == 0 && uncertified_ == 0; }

 private:
  static std::string json(const std::string& s) { return nlohmann::json(valid_utf8(s)).dump(); }
  // XML element text: lines kept (a control character other than a newline shown as \xNN).
  static std::string xml_block(const std::string& s) {
    std::string out;
    std::size_t start = 0;
    for (std::size_t at; (at = s.find('\n', start)) != std::string::npos; start = at + 1)
      out += xml(s.substr(start, at - start)) + "\n";
    return out + xml(s.substr(start));
  }

  // The per-function table in ulps, as Markdown (what a maintainer pastes
  // into a bug report).
  std::string ulp_table() const {
    std::string t = fmt::format("errors in ulps of {} (ulp at the true value; upper bounds):\n\n", binary_.name);
    t += "| function | rows | max error (ulps) | at line | correctly rounded | faithful |\n";
    t += "|---|---:|---:|---:|---:|---:|\n";
    for (const auto& f : ulps_.functions())
      t += fmt::format("| {} | {} | {} | {} | {} | {} |\n", f.function, f.rows, f.max_ulps.empty() ? "-" : f.max_ulps,
                       f.max_ulps.empty() ? "-" : std::to_string(f.max_line),
                       count_text(f.correctly_rounded, f.undecided_correctly_rounded),
                       count_text(f.faithful, f.undecided_faithful));
    return t + "\n";
  }

  static constexpr std::size_t kShown = 200;  // text: lines kept per verdict, so memory stays bounded
  std::ostream& out_;
  Format format_;
  std::string file_;
  const Tolerance& tolerance_;
  const BinaryFormat& binary_;
  UlpSummary ulps_;
  long passed_ = 0, failed_ = 0, uncertified_ = 0;
  bool first_ = true;
  std::vector<std::string> uncertain_, failures_, passes_;
};

}  // namespace

int run_check(const CheckOptions& options) {
  const Tolerance tolerance = parse_tolerance(options.tolerance);
  const Format format = parse_format(options.format, {Format::text, Format::json, Format::junit});
  const auto tables = table_specs(verify::figure_parameter_sets());
  Source source = source_of(options.file);

  std::optional<long> items;
  if (!source.one_pass) {
    // Pass 1: every record parsed and validated before anything is checked.
    long count = 0;
    try {
      read_check_input(source.open(), source.name, tables, [&](const CheckItem& item) {
        validate_item(item, source.name);
        ++count;
      });
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
    if (count == 0) throw UsageError(visible_text(source.name + ": no rows to check"));
    items = count;
  }

  // Pass 2 (or the only pass): validate, check and report, streaming.
  Report report(std::cout, format, source.name, tolerance);
  report.begin(items);
  long rows = 0;
  try {
    read_check_input(source.open(), source.name, tables, [&](const CheckItem& item) {
      const ValidatedItem v = validate_item(item, source.name);
      ItemVerdict verdict;
      try {
        verdict = check_item(v, tolerance, report.detail(!options.no_first_pass));
      } catch (const ExpressionError& e) {
        throw InputError(visible_text(source.name + ":" + std::to_string(item.line) + ": " + e.what()));
      }
      report.row(v, verdict);
      ++rows;
    });
    if (rows == 0) throw InputError(visible_text(source.name + ": no rows to check"));
  } catch (const InputError& e) {
    // One pass: the rows before it stand as reported; the document is
    // completed with the error, and the exit code is 2.
    report.finish(std::string(e.what()));
    throw UsageError(e.what());
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    report.finish(std::string("stopped by an internal error: ") + e.what());
    throw;  // main: exit 3
  }
  report.finish(std::nullopt);
  return report.all_passed() ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
