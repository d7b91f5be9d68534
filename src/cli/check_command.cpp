#include "check_command.hpp"

#include <fmt/format.h>

#include <sys/stat.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "catalogue.hpp"
#include "common.hpp"
#include "qwell/check/check_input.hpp"
#include "qwell/check/check_rows.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::cli {

void setup_check(CLI::App& app, CheckOptions& options) {
  app.add_option("file", options.file,
                 "CSV (expr,value or a qwell table layout) or JSON [{expr, value}]; - reads standard input")
      ->required();
  options.rel_tol_option = app.add_option("--rel-tol", options.rel_tol, "pass when the relative error is at most X");
  options.abs_tol_option = app.add_option("--abs-tol", options.abs_tol, "pass when the absolute error is at most X");
  options.digits_option = app.add_option("--digits", options.digits, "pass with at least D correct significant digits");
  app.add_option("--format", options.format, "text, json or junit (default text)");
  app.add_flag("--no-first-pass", options.no_first_pass,
               "decide every row by the full path, not by a first pass at 64 bits (same output, slower)");
  app.footer(
      "Default tolerance: faithful rounding, a value within one unit of its own last digit of the true value\n"
      "(beta = 0.78689...: 0.7869 and 0.7868 pass, 0.7870, 0 and 1e400 fail). Every verdict is decided with\n"
      "certified bounds; a row the reference cannot decide is UNCERTIFIED. Exit 0 all pass, 1 a row failed or\n"
      "is uncertified, 2 unusable input (file:line).");
}

namespace {

bool given(const CLI::Option* option, const std::string& value) {
  return option ? option->count() > 0 : !value.empty();
}

Tolerance parse_tolerance(const CheckOptions& o) {
  const bool relative = given(o.rel_tol_option, o.rel_tol), absolute = given(o.abs_tol_option, o.abs_tol),
             digits = given(o.digits_option, o.digits);
  if (relative + absolute + digits > 1) throw UsageError("give at most one of --rel-tol, --abs-tol, --digits");
  Tolerance t;
  auto bound = [](const std::string& option, const std::string& text) {
    auto d = ExactDecimal::parse(text);
    if (!d || d->negative()) throw UsageError(option + ": expected a non-negative decimal such as 1e-12, got '" + text + "'");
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
  }
  return t;
}

std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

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
    if (!*file_) throw UsageError("cannot read '" + name + "'");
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
  if (::stat(file.c_str(), &st) != 0) throw UsageError("cannot read '" + file + "'");
  if (S_ISDIR(st.st_mode)) throw UsageError("'" + file + "' is a folder; expected a CSV or JSON file");
  s.one_pass = !S_ISREG(st.st_mode);
  return s;
}

// The report, streamed in the chosen format. finish() always completes the
// document, also when checking stops at an input or internal error, so a
// reader never gets a document cut off half-way.
class Report {
 public:
  Report(std::ostream& out, Format format, std::string file, const Tolerance& tolerance)
      : out_(out), format_(format), file_(std::move(file)), tolerance_(tolerance) {}

  void begin(std::optional<long> items) {
    if (format_ == Format::json)
      out_ << "{\n  \"file\": " << nlohmann::json(file_).dump() << ",\n  \"tolerance\": "
           << nlohmann::json(tolerance_.describe()).dump() << ",\n  \"rows\": [\n";
    if (format_ == Format::junit) {
      out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"qwell check " << xml(file_)
           << "\"";
      if (items) out_ << " tests=\"" << *items << "\"";
      out_ << ">\n";
    }
  }

  // Which rows row() prints with their fields; the others it only counts.
  CheckDetail detail(bool first_pass) const {
    CheckDetail d;
    d.first_pass = first_pass;
    if (format_ == Format::text) {
      d.pass_fields = passes_.size() < kShown;
      d.fail_fields = not_passed_.size() < kShown;
    } else if (format_ == Format::junit) {
      d.pass_fields = false;  // a passing test case is its name only
    }
    return d;
  }

  void row(const CheckItem& item, const ItemVerdict& verdict) {
    switch (verdict.verdict) {
      case Verdict::pass: ++passed_; break;
      case Verdict::fail: ++failed_; break;
      case Verdict::uncertified: ++uncertified_; break;
    }
    const bool pass = verdict.verdict == Verdict::pass;
    if (format_ == Format::text && (pass ? passes_.size() : not_passed_.size()) >= kShown) {
      first_ = false;
      return;  // counted only
    }
    const std::string name = verdict_name(verdict.verdict);
    const std::string where = fmt::format("{}:{}", file_, item.line);
    const std::string what = item.column == "value" ? item.expression : item.column + " = " + item.expression;
    if (format_ == Format::json) {
      nlohmann::ordered_json j;
      j["line"] = item.line;
      j["expr"] = item.expression;
      j["column"] = item.column;
      j["value"] = item.text;
      j["reference"] = verdict.reference;
      if (!verdict.radius.empty()) j["reference_radius"] = verdict.radius;
      if (!verdict.absolute_error.empty()) j["absolute_error"] = verdict.absolute_error;
      if (!verdict.relative_error.empty()) j["relative_error"] = verdict.relative_error;
      if (item.kind == CheckItem::Kind::value) {
        j["supplied_digits"] = verdict.supplied_digits;
        j["correct_digits"] = verdict.correct_digits;
      }
      j["reference_digits"] = verdict.reference_digits;
      j["verdict"] = name == "UNCERTIFIED" ? "uncertified" : (pass ? "pass" : "fail");
      j["pass"] = pass;
      if (!pass) j["reason"] = verdict.reason;
      out_ << (first_ ? "" : ",\n") << "    " << j.dump();
    } else if (format_ == Format::junit) {
      out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"" << xml("line " + std::to_string(item.line) + ": " + what)
           << "\"";
      if (pass) {
        out_ << "/>\n";
      } else {
        const char* element = verdict.verdict == Verdict::fail ? "failure" : "error";
        out_ << "><" << element << " type=\"" << (verdict.verdict == Verdict::fail ? "fail" : "uncertified")
             << "\" message=\"" << xml(verdict.reason) << "\">"
             << xml(fmt::format("value {}, reference {}", item.text, verdict.reference.empty() ? "-" : verdict.reference))
             << "</" << element << "></testcase>\n";
      }
    } else {
      std::string line;
      if (verdict.verdict == Verdict::uncertified) {
        line = fmt::format("{} UNCERTIFIED {}: value {} ({})", where, what, item.text, verdict.reason);
      } else if (item.kind == CheckItem::Kind::value) {
        line = fmt::format("{} {} {}: value {} reference {} abs err {} rel err {} correct digits {}/{}{}", where, name,
                           what, item.text, verdict.reference, verdict.absolute_error,
                           verdict.relative_error.empty() ? "-" : verdict.relative_error, verdict.correct_digits,
                           verdict.supplied_digits, pass ? "" : " (" + verdict.reason + ")");
      } else {
        line = fmt::format("{} {} {}: {} (reference {})", where, name, what, item.text, verdict.reference);
      }
      if (!pass && not_passed_.size() < kShown) not_passed_.push_back(line);
      if (pass && passes_.size() < kShown) passes_.push_back(line);
    }
    first_ = false;
  }

  // `error`: the input or internal error checking stopped at, if any.
  void finish(const std::optional<std::string>& error) {
    const long rows = passed_ + failed_ + uncertified_;
    if (format_ == Format::json) {
      out_ << (first_ ? "" : "\n") << "  ],\n";
      if (error) out_ << "  \"error\": " << nlohmann::json(*error).dump() << ",\n";
      out_ << "  \"summary\": {\"rows\": " << rows << ", \"passed\": " << passed_ << ", \"failed\": " << failed_
           << ", \"uncertified\": " << uncertified_ << ", \"complete\": " << (error ? "false" : "true") << "}\n}\n";
    } else if (format_ == Format::junit) {
      if (error)
        out_ << "<testcase classname=\"" << xml(file_) << "\" name=\"stopped\"><error type=\"input\" message=\""
             << xml(*error) << "\"/></testcase>\n";
      out_ << "</testsuite>\n</testsuites>\n";
    } else {
      const long not_passed = failed_ + uncertified_;
      for (const auto& l : not_passed_) out_ << l << "\n";
      if (not_passed > static_cast<long>(not_passed_.size()))
        out_ << "... " << not_passed - static_cast<long>(not_passed_.size()) << " more failed or uncertified\n";
      for (const auto& l : passes_) out_ << l << "\n";
      if (passed_ > static_cast<long>(passes_.size()))
        out_ << "... " << passed_ - static_cast<long>(passes_.size()) << " more passes\n";
      if (error) out_ << "stopped: " << *error << "\n";
      out_ << fmt::format("{}: {} cells checked against {}{}; {} passed, {} failed, {} uncertified\n", file_, rows,
                          tolerance_.describe(), error ? " before the error" : "", passed_, failed_, uncertified_);
    }
    out_.flush();
  }

  bool all_passed() const { return failed_ == 0 && uncertified_ == 0; }

 private:
  static constexpr std::size_t kShown = 200;  // text: lines kept, so memory stays bounded
  std::ostream& out_;
  Format format_;
  std::string file_;
  const Tolerance& tolerance_;
  long passed_ = 0, failed_ = 0, uncertified_ = 0;
  bool first_ = true;
  std::vector<std::string> not_passed_, passes_;
};

}  // namespace

int run_check(const CheckOptions& options) {
  const Tolerance tolerance = parse_tolerance(options);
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
    if (count == 0) throw UsageError(source.name + ": no rows to check");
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
        throw InputError(source.name + ":" + std::to_string(item.line) + ": " + e.what());
      }
      report.row(item, verdict);
      ++rows;
    });
    if (rows == 0) throw InputError(source.name + ": no rows to check");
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
