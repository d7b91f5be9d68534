#include "check_command.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "catalogue.hpp"
#include "common.hpp"
#include "qwell/check/check_input.hpp"
#include "qwell/check/check_rows.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::cli {

void setup_check(CLI::App& app, CheckOptions& options) {
  app.add_option("file", options.file, "CSV (expr,value or a qwell table layout) or JSON [{expr, value}]")->required();
  app.add_option("--rel-tol", options.rel_tol, "pass when the relative error is at most X");
  app.add_option("--abs-tol", options.abs_tol, "pass when the absolute error is at most X");
  app.add_option("--digits", options.digits, "pass with at least D correct significant digits");
  app.add_option("--format", options.format, "text, json or junit (default text)");
}

namespace {

Tolerance parse_tolerance(const CheckOptions& o) {
  const int given = !o.rel_tol.empty() + !o.abs_tol.empty() + !o.digits.empty();
  if (given > 1) throw UsageError("give at most one of --rel-tol, --abs-tol, --digits");
  Tolerance t;
  auto bound = [](const std::string& option, const std::string& text) {
    auto d = ExactDecimal::parse(text);
    if (!d || d->negative()) throw UsageError(option + ": expected a non-negative decimal such as 1e-12, got '" + text + "'");
    return text;
  };
  if (!o.rel_tol.empty()) {
    t.kind = Tolerance::Kind::relative;
    t.bound = bound("--rel-tol", o.rel_tol);
  } else if (!o.abs_tol.empty()) {
    t.kind = Tolerance::Kind::absolute;
    t.bound = bound("--abs-tol", o.abs_tol);
  } else if (!o.digits.empty()) {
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

std::ifstream open(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UsageError("cannot read '" + file + "'");
  return in;
}

}  // namespace

int run_check(const CheckOptions& options) {
  const Tolerance tolerance = parse_tolerance(options);
  const Format format = parse_format(options.format, {Format::text, Format::json, Format::junit});
  const auto tables = table_specs(verify::figure_parameter_sets());

  // Pass 1: every record parsed and validated before anything is checked, so
  // unusable input is reported (exit 2) with nothing printed.
  long items = 0;
  {
    std::ifstream in = open(options.file);
    try {
      read_check_input(in, options.file, tables, [&](const CheckItem& item) {
        validate_item(item, options.file);
        ++items;
      });
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
  if (items == 0) throw UsageError(options.file + ": no rows to check");

  // Pass 2: check and report, streaming.
  long passed = 0, failed = 0;
  std::vector<std::string> failures;  // text format: shown first, at most kShown
  std::vector<std::string> passes;
  constexpr std::size_t kShown = 200;
  bool first = true;
  std::ostream& out = std::cout;
  if (format == Format::json)
    out << "{\n  \"file\": " << nlohmann::json(options.file).dump() << ",\n  \"tolerance\": "
        << nlohmann::json(tolerance.describe()).dump() << ",\n  \"rows\": [\n";
  if (format == Format::junit)
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"qwell check " << xml(options.file)
        << "\" tests=\"" << items << "\">\n";
  std::ifstream in = open(options.file);
  read_check_input(in, options.file, tables, [&](const CheckItem& item) {
    const ValidatedItem v = validate_item(item, options.file);
    const ItemVerdict verdict = check_item(v, tolerance);
    (verdict.pass ? passed : failed)++;
    const std::string where = fmt::format("{}:{}", options.file, item.line);
    const std::string what = item.column == "value" ? item.expression : item.column + " = " + item.expression;
    if (format == Format::json) {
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
      j["pass"] = verdict.pass;
      if (!verdict.pass) j["reason"] = verdict.reason;
      out << (first ? "" : ",\n") << "    " << j.dump();
    } else if (format == Format::junit) {
      out << "<testcase classname=\"" << xml(options.file) << "\" name=\"" << xml("line " + std::to_string(item.line) + ": " + what) << "\"";
      if (verdict.pass) {
        out << "/>\n";
      } else {
        out << "><failure message=\"" << xml(verdict.reason) << "\">" << xml(fmt::format("value {}, reference {}", item.text, verdict.reference))
            << "</failure></testcase>\n";
      }
    } else {
      const std::string line =
          item.kind == CheckItem::Kind::value
              ? fmt::format("{} {} {}: value {} reference {} abs err {} rel err {} correct digits {}/{}{}", where,
                            verdict.pass ? "PASS" : "FAIL", what, item.text, verdict.reference, verdict.absolute_error,
                            verdict.relative_error.empty() ? "-" : verdict.relative_error, verdict.correct_digits,
                            verdict.supplied_digits, verdict.pass ? "" : " (" + verdict.reason + ")")
              : fmt::format("{} {} {}: {} (reference {})", where, verdict.pass ? "PASS" : "FAIL", what, item.text,
                            verdict.reference);
      if (!verdict.pass && failures.size() < kShown) failures.push_back(line);
      if (verdict.pass && passes.size() < kShown) passes.push_back(line);
    }
    first = false;
  });
  if (format == Format::json) {
    out << "\n  ],\n  \"summary\": {\"rows\": " << passed + failed << ", \"passed\": " << passed << ", \"failed\": " << failed
        << "}\n}\n";
  } else if (format == Format::junit) {
    out << "</testsuite>\n</testsuites>\n";
  } else {
    for (const auto& l : failures) out << l << "\n";
    if (failed > static_cast<long>(failures.size())) out << "... " << failed - static_cast<long>(failures.size()) << " more failures\n";
    for (const auto& l : passes) out << l << "\n";
    if (passed > static_cast<long>(passes.size())) out << "... " << passed - static_cast<long>(passes.size()) << " more passes\n";
    out << fmt::format("{}: {} cells checked against {}; {} passed, {} failed\n", options.file, passed + failed,
                       tolerance.describe(), passed, failed);
  }
  return failed == 0 ? kExitOk : kExitCheckFailed;
}

}  // namespace qwell::cli
