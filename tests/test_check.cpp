// `qwell check` against files made from the committed reference tables:
// correct, perturbed in the last digits, with a wrong mechanism, malformed.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "scratch_folder.hpp"

using qwell::testing::CommandResult;
using qwell::testing::run;

namespace {

std::string read(const std::filesystem::path& p) { return qwell::testing::read_text(p); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

// A shell command line with its stderr sent to `stderr_file`.
CommandResult run_shell(const std::string& command, const std::string& stderr_file) {
  return qwell::testing::run_shell(command + " 2>" + stderr_file);
}

// value + units * (the unit of its last digit), exactly (digit string
// arithmetic, no floating point): "0.7869" +2 -> "0.7871", "-0.7869" +2 ->
// "-0.7867". Empty when the result would change sign.
std::string add_units(const std::string& value, int units) {
  const auto e_at = value.find_first_of("eE");
  std::string mantissa = value.substr(0, e_at), exponent = e_at == std::string::npos ? "" : value.substr(e_at);
  const bool negative = !mantissa.empty() && mantissa[0] == '-';
  if (negative) mantissa.erase(0, 1);
  const auto dot = mantissa.find('.');
  const std::size_t fraction = dot == std::string::npos ? 0 : mantissa.size() - dot - 1;
  std::string digits = mantissa;
  if (dot != std::string::npos) digits.erase(dot, 1);
  int carry = negative ? -units : units;
  for (std::size_t i = digits.size(); i-- > 0 && carry != 0;) {
    int d = digits[i] - '0' + carry;
    carry = 0;
    while (d < 0) { d += 10; --carry; }
    while (d > 9) { d -= 10; ++carry; }
    digits[i] = static_cast<char>('0' + d);
  }
  if (carry > 0) digits.insert(0, std::to_string(carry));
  if (carry < 0) return "";  // crossed zero: not used by the tests
  if (fraction) digits.insert(digits.size() - fraction, ".");
  return (negative ? "-" : "") + digits + exponent;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

class CheckFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& content) { return dir_.write(name, content); }
  static std::string table(const std::string& name) {
    return read(std::filesystem::path(QWELL_SOURCE_DIR) / "tables" / (name + ".csv"));
  }
  qwell::testing::ScratchFolder dir_{"qwell-check"};
};

}  // namespace

TEST_F(CheckFiles, CommittedTablesPassAsTheyAre) {
  for (const char* name : {"saddle", "envelope_near_Omega_hat", "frequency_response_jumps", "fourier_coefficients"}) {
    CommandResult r = run("check " + write(std::string(name) + ".csv", table(name)));
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.output.substr(0, 2000);
  }
}

TEST_F(CheckFiles, APerturbedLastDigitFailsThatCellOnly) {
  auto lines = lines_of(table("saddle"));
  // Row 3, column f_s (index 3): change its last three digits.
  std::vector<std::string> cells;
  std::stringstream row(lines[3]);
  for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
  std::string& value = cells[3];
  const std::string tail = value.substr(value.size() - 3);
  value.replace(value.size() - 3, 3, tail == "500" ? "900" : "500");
  lines[3] = cells[0];
  for (std::size_t i = 1; i < cells.size(); ++i) lines[3] += "," + cells[i];
  CommandResult r = run("check " + write("saddle.csv", join(lines)));
  EXPECT_EQ(r.exit_code, 1) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("1 failed"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("saddle.csv:4 FAIL f_s = f_s("), std::string::npos) << r.output.substr(0, 2000);
  // A looser tolerance accepts it.
  CommandResult loose = run("check " + write("saddle2.csv", join(lines)) + " --digits 20");
  EXPECT_EQ(loose.exit_code, 0) << loose.output.substr(0, 2000);
}

TEST_F(CheckFiles, AWrongMechanismRegionFails) {
  auto lines = lines_of(table("maximal_energy"));
  std::size_t changed = 0;
  for (std::size_t i = 1; i < lines.size() && !changed; ++i) {
    const auto at = lines[i].find(",MMpi,");
    if (at != std::string::npos) {
      lines[i].replace(at, 6, ",MM0,");
      changed = i;
    }
  }
  ASSERT_NE(changed, 0U);
  CommandResult r = run("check " + write("maximal_energy.csv", join(lines)));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("maximal_energy.csv:" + std::to_string(changed + 1) + " FAIL mechanism"), std::string::npos)
      << r.output.substr(0, 2000);
}

TEST_F(CheckFiles, RowsAndJsonFilesAreChecked) {
  // Values taken from qwell's own JSON output, as another tool would store them.
  CommandResult beta = run("eval beta --digits 17 --format json", false);
  const auto at = beta.output.find("\"value\": \"") + 10;
  const std::string value = beta.output.substr(at, beta.output.find('"', at) - at);
  EXPECT_EQ(run("check " + write("ok.csv", "expr,value\nbeta," + value + "\n")).exit_code, 0);
  EXPECT_EQ(run("check " + write("ok.json", "[{\"expr\": \"beta\", \"value\": " + value + "}]")).exit_code, 0);
  // 0.78 is within one unit of its last digit of beta = 0.7868... (|error|
  // 0.0069 < 0.01), a faithful rounding; 0.70 is not.
  EXPECT_EQ(run("check " + write("near.csv", "expr,value\nbeta,0.78\n")).exit_code, 0);
  EXPECT_EQ(run("check " + write("off.csv", "expr,value\nbeta,0.70\n")).exit_code, 1);
  EXPECT_EQ(run("check " + write("off4.csv", "expr,value\nbeta,0.78\n") + " --digits 2").exit_code, 1);
  EXPECT_EQ(run("check " + write("off2.csv", "expr,value\nbeta,0.78\n") + " --rel-tol 0.01").exit_code, 0);
  EXPECT_EQ(run("check " + write("off3.csv", "expr,value\nbeta,0.78\n") + " --abs-tol 0.001").exit_code, 1);
}

TEST_F(CheckFiles, MalformedInputIsExitTwoWithFileAndLine) {
  struct Bad {
    const char* name;
    const char* content;
    const char* says;
  };
  for (const Bad& b : std::vector<Bad>{
           {"unknown.csv", "expr,value\nbeta,0.78\nbetta,0.78\n", "unknown.csv:3: unknown name 'betta'; closest: beta"},
           {"arity.csv", "expr,value\n\"f_s(1, 2)\",1\n", "arity.csv:2: f_s takes f_s(Omega)"},
           {"domain.csv", "expr,value\n\"f_s(-1)\",1\n", "domain.csv:2: f_s(Omega): Omega must satisfy Omega > 0, got -1"},
           {"number.csv", "expr,value\nbeta,0.7.8\n", "number.csv:2: column value: expected a decimal"},
           {"fields.csv", "expr,value\nbeta\n", "fields.csv:2: expected 2 fields"},
           {"quote.csv", "expr,value\n\"beta,0.7\n", "quote.csv:2: unterminated quoted field"},
           {"header.csv", "name,val\nbeta,0.7\n", "header.csv:1: the header is neither"},
           {"json.json", "[{\"expr\": \"beta\", \"value\": 0.7},\n{\"expr\": \"beta\" \"value\": 1}]", "json.json:2: malformed JSON"},
           {"missing.json", "[{\"expr\": \"beta\"}]", "missing.json:1: object without \"value\""},
           {"empty.csv", "", "empty.csv:1: empty input"},
           {"table.csv", "Omega,xi_s,xi_s_radius,f_s,f_s_radius\n0.5,x,0,1,0\n", "table.csv:2: column xi_s"},
       }) {
    CommandResult r = run("check " + write(b.name, b.content));
    EXPECT_EQ(r.exit_code, 2) << b.name << ": " << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.name << ": " << r.output;
  }
  EXPECT_EQ(run("check /no/such/file.csv").exit_code, 2);
  EXPECT_EQ(run("check " + write("t.csv", "expr,value\nbeta,0.7\n") + " --rel-tol x").exit_code, 2);
  EXPECT_EQ(run("check " + write("t2.csv", "expr,value\nbeta,0.7\n") + " --rel-tol 1 --digits 3").exit_code, 2);
}

namespace {
// The certified value of `expr` to `digits` digits, as `qwell eval` prints it.
std::string certified(const std::string& expr, long digits) {
  CommandResult r = run("eval \"" + expr + "\" --digits " + std::to_string(digits) + " --format json", false);
  const auto j = nlohmann::json::parse(r.output);
  return j.at("value").get<std::string>();
}

nlohmann::json check_json(const std::string& file, const std::string& options = "") {
  CommandResult r = run("check " + file + " --format json " + options, false);
  return nlohmann::json::parse(r.output);
}
}  // namespace

// Issue 8 §3: values with few digits were waved through by "digits supplied
// minus one" (0 digits asked of a one-digit value).
TEST_F(CheckFiles, FewDigitsAreJudgedAtTheirOwnLastDigit) {
  for (const char* row : {"beta,-9", "beta,0", "beta,1e400", "\"f_s(1.184)\",7e9", "\"b(2)\",5", "beta,-0.7869"}) {
    CommandResult r = run("check " + write("few.csv", std::string("expr,value\n") + row + "\n"));
    EXPECT_EQ(r.exit_code, 1) << row << "\n" << r.output;
    EXPECT_NE(r.output.find(" FAIL "), std::string::npos) << row << "\n" << r.output;
  }
}

// Faithful rounding, from its definition: the correctly rounded p-digit value
// passes, and so does the other p-digit neighbour of the true value (the
// truncation); a value two units of the last digit away is off by more than
// 1.5 units and fails.
TEST_F(CheckFiles, DefaultToleranceIsFaithfulRounding) {
  std::string rows = "expr,value\n";
  std::vector<std::pair<long, bool>> expected;  // line, pass
  long line = 1;
  for (const char* expr : {"beta", "f_s(1.184)", "xi_tilde(1.184, 0.25)", "b(2)"}) {
    for (long p : {1L, 2L, 3L, 7L, 17L, 40L}) {
      const std::string rounded = certified(expr, p);
      rows += "\"" + std::string(expr) + "\"," + rounded + "\n";
      expected.emplace_back(++line, true);
      for (int units : {2, -2}) {
        const std::string moved = add_units(rounded, units);
        if (moved.empty()) continue;
        rows += "\"" + std::string(expr) + "\"," + moved + "\n";
        expected.emplace_back(++line, false);
      }
    }
  }
  const auto report = check_json(write("faithful.csv", rows));
  ASSERT_EQ(report["rows"].size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(report["rows"][i]["line"].get<long>(), expected[i].first);
    EXPECT_EQ(report["rows"][i]["verdict"].get<std::string>(), expected[i].second ? "pass" : "fail")
        << report["rows"][i].dump();
  }
}

namespace {
// The first p significant digits of a decimal string (plain or scientific),
// as "[-]d.ddd...e<E>": the truncation toward zero of the value it prints.
std::string truncated(const std::string& value, long p) {
  const auto e_at = value.find_first_of("eE");
  std::string mantissa = value.substr(0, e_at);
  long exponent = e_at == std::string::npos ? 0 : std::stol(value.substr(e_at + 1));
  const bool negative = mantissa[0] == '-';
  if (negative) mantissa.erase(0, 1);
  const auto dot = mantissa.find('.');
  long point = dot == std::string::npos ? static_cast<long>(mantissa.size()) : static_cast<long>(dot);
  std::string digits = mantissa;
  if (dot != std::string::npos) digits.erase(dot, 1);
  const auto first = digits.find_first_not_of('0');
  point -= static_cast<long>(first);
  digits = digits.substr(first);
  exponent += point - 1;  // value = d.ddd x 10^exponent
  std::string out = digits.substr(0, 1);
  if (p > 1) out += "." + digits.substr(1, static_cast<std::size_t>(p - 1));
  return (negative ? "-" : "") + out + "e" + std::to_string(exponent);
}
}  // namespace

// Faithful rounding from its definition, with the digits taken from a
// 60-digit certified value: the truncation t of the true value to p digits
// and t + 1 unit (toward larger magnitude) bracket it and pass; t - 1 unit
// and t + 2 units do not. Values of every sign and magnitude.
TEST_F(CheckFiles, BothNeighboursOfTheTrueValuePassAndNothingElse) {
  std::string rows = "expr,value\n";
  std::vector<std::string> expected;
  for (const char* expr : {"beta", "xi_s(0.01)", "f_s(1000)", "C(0.5, 0.3, 1.1, 0.2)", "b(3)"}) {
    const std::string precise = certified(expr, 60);
    for (long p : {1L, 2L, 5L, 12L, 25L}) {
      const std::string t = truncated(precise, p);
      if (t.substr(0, t.find('e')).find_first_not_of("-9.") == std::string::npos)
        continue;  // all nines: t + 1 unit changes the decade; not this test's case
      for (const auto& [units, verdict] : std::vector<std::pair<int, const char*>>{
               {0, "pass"}, {1, "pass"}, {-1, "fail"}, {2, "fail"}}) {
        const std::string v = add_units(t, t[0] == '-' ? -units : units);  // toward larger magnitude
        if (v.empty()) continue;
        rows += "\"" + std::string(expr) + "\"," + v + "\n";
        expected.push_back(verdict);
      }
    }
  }
  const auto report = check_json(write("neighbours.csv", rows));
  ASSERT_EQ(report["rows"].size(), expected.size()) << report.dump();
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(report["rows"][i]["verdict"].get<std::string>(), expected[i]) << report["rows"][i].dump();
}

// A reference not certified at the accuracy needed decides nothing.
TEST_F(CheckFiles, AnUncertifiedReferenceNeitherPassesNorFails) {
  const std::string file = write("huge.csv", "expr,value\n\"C(1e10000, 0.5, 1, 0.25)\",0.5\n");
  CommandResult r = run("check " + file);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("UNCERTIFIED C(1e10000, 0.5, 1, 0.25)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 passed, 0 failed, 1 uncertified"), std::string::npos) << r.output;
  const auto report = check_json(file, "--rel-tol 10");  // any value would do at this tolerance
  EXPECT_EQ(report["rows"][0]["verdict"], "uncertified") << report.dump();
  EXPECT_EQ(report["summary"]["uncertified"], 1);
}

// --digits far above the digits supplied: the 6-digit value is refuted by a
// reference of about as many digits, not one of 100000.
TEST_F(CheckFiles, ReferenceAccuracyIsBoundedByWhatDecidesTheRow) {
  const std::string value = certified("beta", 6);
  const auto report = check_json(write("d.csv", "expr,value\nbeta," + value + "\n"), "--digits 100000");
  EXPECT_EQ(report["rows"][0]["verdict"], "fail") << report.dump();
  EXPECT_LE(report["rows"][0]["reference_digits"].get<long>(), 20) << report.dump();
  // And a value that does supply the digits is decided at about that many.
  const std::string long_value = certified("beta", 60);
  const auto exact = check_json(write("e.csv", "expr,value\nbeta," + long_value + "\n"), "--digits 3");
  EXPECT_EQ(exact["rows"][0]["verdict"], "pass") << exact.dump();
  EXPECT_LE(exact["rows"][0]["reference_digits"].get<long>(), 10) << exact.dump();
}

TEST_F(CheckFiles, StandardInputAndPipesAreReadInOnePass) {
  const std::string rows = write("rows.csv", "expr,value\nbeta,0.78\n\"f_s(1.184)\"," + certified("f_s(1.184)", 12) + "\n");
  const std::string err = (dir_ / "stderr.txt").string();
  CommandResult piped = run_shell("cat " + rows + " | " + QWELL_CLI + " check -", err);
  EXPECT_EQ(piped.exit_code, 0) << piped.output << read(err);
  EXPECT_NE(piped.output.find("stdin:3 PASS f_s(1.184)"), std::string::npos) << piped.output;
  EXPECT_NE(piped.output.find("stdin: 2 cells checked"), std::string::npos) << piped.output;
  // A FIFO is not seekable either: read once, the same verdicts.
  const std::string fifo = (dir_ / "rows.fifo").string();
  ASSERT_EQ(std::system(("mkfifo " + fifo).c_str()), 0);
  CommandResult from_fifo =
      run_shell("(cat " + rows + " > " + fifo + " &) ; " + QWELL_CLI + " check " + fifo + " --format json", err);
  EXPECT_EQ(from_fifo.exit_code, 0) << from_fifo.output << read(err);
  const auto j = nlohmann::json::parse(from_fifo.output);
  EXPECT_EQ(j["summary"]["passed"], 2);
  EXPECT_EQ(j["summary"]["complete"], true);
}

// One pass: rows before an invalid one stand as reported, the document is
// completed with the error, and the exit code is 2.
TEST_F(CheckFiles, AnInvalidRowInAStreamIsAnInputErrorAndTheDocumentIsComplete) {
  const std::string rows = write("bad.csv", "expr,value\nbeta,0.78\nbeta,0.77\n\"f_s(-1)\",1\nbeta,0.78\n");
  const std::string err = (dir_ / "stderr.txt").string();
  CommandResult json = run_shell("cat " + rows + " | " + QWELL_CLI + " check - --format json", err);
  EXPECT_EQ(json.exit_code, 2) << json.output;
  EXPECT_NE(read(err).find("stdin:4: "), std::string::npos) << read(err);
  const auto j = nlohmann::json::parse(json.output);  // well-formed although cut short
  EXPECT_EQ(j["rows"].size(), 2U);
  EXPECT_EQ(j["summary"]["complete"], false);
  EXPECT_NE(j["error"].get<std::string>().find("stdin:4: "), std::string::npos);
  CommandResult junit = run_shell("cat " + rows + " | " + QWELL_CLI + " check - --format junit", err);
  EXPECT_EQ(junit.exit_code, 2);
  EXPECT_NE(junit.output.find("<error type=\"input\" message=\"stdin:4: "), std::string::npos) << junit.output;
  EXPECT_NE(junit.output.find("</testsuites>"), std::string::npos) << junit.output;
  CommandResult text = run_shell("cat " + rows + " | " + QWELL_CLI + " check -", err);
  EXPECT_EQ(text.exit_code, 2);
  EXPECT_NE(text.output.find("stopped: stdin:4: "), std::string::npos) << text.output;
  // The same file read from disk is validated first: nothing is printed.
  CommandResult file = run("check " + rows, false);
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_EQ(file.output, "");
}

TEST_F(CheckFiles, EmptyOptionValuesAreErrors) {
  const std::string f = write("t.csv", "expr,value\nbeta,0.78\n");
  for (const char* option : {"--digits ''", "--rel-tol ''", "--abs-tol ''", "--format ''"}) {
    CommandResult r = run("check " + f + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
  }
}

TEST_F(CheckFiles, AByteOrderMarkIsExactlyEfBbBf) {
  EXPECT_EQ(run("check " + write("bom.csv", "\xEF\xBB\xBF" "expr,value\nbeta,0.78\n")).exit_code, 0);
  CommandResult r = run("check " + write("notbom.csv", "\xEF" "abexpr,value\nbeta,0.78\n"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("notbom.csv:1: "), std::string::npos) << r.output;
  EXPECT_EQ(run("check " + write("short.csv", "\xEF\xBB")).exit_code, 2);
}

// A row evaluation would refuse (Omega_jump needs f > 0) is an input error
// with file:line and exit 2, never a document cut off half-way: rejected by
// the first pass (FunctionSpec::validate applies evaluation's domain rules),
// or else reported in a completed document.
TEST_F(CheckFiles, ARowOutsideTheDomainIsAnInputErrorWithFileAndLine) {
  const std::string file = write("jump.csv", "expr,value\nbeta,0.78\n\"Omega_jump(0)\",1\n");
  const std::string err = (dir_ / "stderr.txt").string();
  CommandResult r = run_shell(std::string(QWELL_CLI) + " check " + file + " --format json", err);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(read(err).find("jump.csv:3: "), std::string::npos) << read(err);
  if (!r.output.empty()) {
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["summary"]["complete"], false);
  }
}

// ---- errors in ulps (issue 22) ----

#include <gmp.h>
#include <mpfr.h>

#include <cmath>
#include <random>

#include "qwell/check/check_rows.hpp"
#include "qwell/check/check_text.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

qwell::ItemVerdict check_value(const std::string& expr, const std::string& value, const qwell::Tolerance& t,
                               bool counted_only = false) {
  qwell::CheckItem item;
  item.line = 1;
  item.expression = expr;
  item.text = value;
  item.column = "value";
  qwell::CheckDetail detail;
  if (counted_only) detail.pass_fields = detail.fail_fields = false;
  return qwell::check_item(qwell::validate_item(item, "test"), t, detail);
}

qwell::Tolerance ulps(const std::string& n, int bits = 64) { return {qwell::Tolerance::Kind::ulps, 0, n, bits}; }
qwell::Tolerance faithful_binary(int bits = 64) { return {qwell::Tolerance::Kind::faithful_binary, 0, "", bits}; }

std::string shortest(double d) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", d);
  return s;
}
std::string shortest(float f) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", static_cast<double>(f));
  return s;
}

// The true value rounded to nearest in binary64 and binary32 by MPFR's own
// conversions (mpfr_get_d, mpfr_get_flt: correctly rounded, subnormals
// included), from a 40-digit certified enclosure; nothing when its two ends
// round apart. `side`: the sign of (true value - rounded).
struct Rounded {
  double d;
  float f;
  int side_d, side_f;
};
std::optional<Rounded> rounded(const std::string& expr) {
  const qwell::CallResult r = qwell::evaluate_call(qwell::parse_call(expr), 40);
  if (!r.value.certified) return std::nullopt;
  const auto* x = r.value.enclosure.backend().data();
  Rounded out{};
  out.d = mpfr_get_d(&x->left, MPFR_RNDN);
  out.f = mpfr_get_flt(&x->left, MPFR_RNDN);
  if (out.d != mpfr_get_d(&x->right, MPFR_RNDN) || out.f != mpfr_get_flt(&x->right, MPFR_RNDN)) return std::nullopt;
  auto side = [&](double v) {
    const int lo = mpfr_cmp_d(&x->left, v), hi = mpfr_cmp_d(&x->right, v);
    return lo > 0 && hi > 0 ? 1 : (lo < 0 && hi < 0 ? -1 : 0);
  };
  out.side_d = side(out.d);
  out.side_f = side(static_cast<double>(out.f));
  if (out.side_d == 0 || out.side_f == 0) return std::nullopt;
  return out;
}

bool power_of_two(double v) {
  int e = 0;
  return std::frexp(std::fabs(v), &e) == 0.5;
}

std::vector<std::string> catalogue_points() {
  std::mt19937 generator(22);
  std::uniform_real_distribution<double> unit(0.01, 0.99), Omega(0.3, 2.5), f(0.05, 0.4), nu(-3, 3);
  auto d = [&](std::uniform_real_distribution<double>& g) {
    char s[32];
    std::snprintf(s, sizeof s, "%.6f", g(generator));
    return std::string(s);
  };
  std::vector<std::string> out = {"beta", "alpha", "K_inv_sqrt2", "eta", "Omega_hat", "Omega_m0_zero"};
  for (int i = 0; i < 3; ++i) {
    out.push_back("J(" + d(unit) + ")");
    out.push_back("omega(" + d(unit) + ")");
    out.push_back("a1(" + d(unit) + ")");
    out.push_back("a(3, " + d(unit) + ")");
    out.push_back("b(" + std::to_string(2 * i + 1) + ")");
    out.push_back("C(" + d(nu) + ", " + d(unit) + ", " + d(Omega) + ", " + d(f) + ")");
    out.push_back("xi_s(" + d(Omega) + ")");
    out.push_back("f_s(" + d(Omega) + ")");
    out.push_back("f_m0(" + d(Omega) + ")");
    out.push_back("f_m0(" + d(Omega) + ", " + d(unit) + ")");
    out.push_back("f_mpi(" + d(Omega) + ")");
    out.push_back("f_esc(" + d(Omega) + ")");
    out.push_back("xi_tilde(" + d(Omega) + ", " + d(f) + ")");
    out.push_back("xi_jump_saddle(" + d(f) + ")");
  }
  return out;
}

}  // namespace

TEST(CheckUlps, CorrectlyRoundedValuesPassHalfAnUlpTheirNeighboursOneUlp) {
  int tried = 0;
  for (const std::string& expr : catalogue_points()) {
    const auto r = rounded(expr);
    if (!r || power_of_two(r->d) || power_of_two(r->f) || r->d == 0) continue;
    ++tried;
    for (bool counted_only : {false, true}) {
      const std::string where = expr + (counted_only ? " (first pass)" : "");
      // binary64: the nearest double, its neighbour on the true value's side
      // (between 1/2 and 1 ulp away) and the one on the other side (more than 1).
      const double near = std::nextafter(r->d, r->side_d > 0 ? INFINITY : -INFINITY);
      const double far = std::nextafter(r->d, r->side_d > 0 ? -INFINITY : INFINITY);
      EXPECT_EQ(check_value(expr, shortest(r->d), ulps("0.5"), counted_only).verdict, qwell::Verdict::pass) << where;
      EXPECT_EQ(check_value(expr, shortest(near), ulps("0.5"), counted_only).verdict, qwell::Verdict::fail) << where;
      EXPECT_EQ(check_value(expr, shortest(near), ulps("1"), counted_only).verdict, qwell::Verdict::pass) << where;
      EXPECT_EQ(check_value(expr, shortest(far), ulps("1"), counted_only).verdict, qwell::Verdict::fail) << where;
      EXPECT_EQ(check_value(expr, shortest(r->d), faithful_binary(), counted_only).verdict, qwell::Verdict::pass) << where;
      EXPECT_EQ(check_value(expr, shortest(near), faithful_binary(), counted_only).verdict, qwell::Verdict::pass) << where;
      EXPECT_EQ(check_value(expr, shortest(far), faithful_binary(), counted_only).verdict, qwell::Verdict::fail) << where;
      // binary32 the same.
      const float near_f = std::nextafter(r->f, r->side_f > 0 ? INFINITY : -INFINITY);
      const float far_f = std::nextafter(r->f, r->side_f > 0 ? -INFINITY : INFINITY);
      EXPECT_EQ(check_value(expr, shortest(r->f), ulps("0.5", 32), counted_only).verdict, qwell::Verdict::pass) << where;
      EXPECT_EQ(check_value(expr, shortest(near_f), ulps("0.5", 32), counted_only).verdict, qwell::Verdict::fail) << where;
      EXPECT_EQ(check_value(expr, shortest(near_f), ulps("1", 32), counted_only).verdict, qwell::Verdict::pass) << where;
      EXPECT_EQ(check_value(expr, shortest(far_f), faithful_binary(32), counted_only).verdict, qwell::Verdict::fail) << where;
      EXPECT_EQ(check_value(expr, shortest(near_f), faithful_binary(32), counted_only).verdict, qwell::Verdict::pass) << where;
    }
    // The figures: the nearest double is correctly rounded and faithful,
    // within half an ulp; the far neighbour neither.
    const auto v = check_value(expr, shortest(r->d), qwell::Tolerance{});
    EXPECT_EQ(v.ulps.correctly_rounded, std::optional<bool>(true)) << expr;
    EXPECT_EQ(v.ulps.faithful, std::optional<bool>(true)) << expr;
    EXPECT_LE(std::stod(v.ulps.ulps), 0.5) << expr;
    const double far = std::nextafter(r->d, r->side_d > 0 ? -INFINITY : INFINITY);
    const auto w = check_value(expr, shortest(far), qwell::Tolerance{});
    EXPECT_EQ(w.ulps.correctly_rounded, std::optional<bool>(false)) << expr;
    EXPECT_EQ(w.ulps.faithful, std::optional<bool>(false)) << expr;
    EXPECT_GT(std::stod(w.ulps.ulps), 1.0) << expr;
  }
  EXPECT_GT(tried, 40);
}

TEST(CheckUlps, SubnormalAndHugeValuesGetTheirUlp) {
  // xi_tilde(1.1, 1e-155) is about 3e-311, a subnormal: its ulp is 2^-1074.
  const std::string tiny = "xi_tilde(1.1, 1e-155)";
  const auto r = rounded(tiny);
  ASSERT_TRUE(r);
  ASSERT_LT(std::fabs(r->d), 2.2250738585072014e-308);
  const double near = r->d + (r->side_d > 0 ? 1 : -1) * std::ldexp(1.0, -1074);
  EXPECT_EQ(check_value(tiny, shortest(r->d), ulps("0.5")).verdict, qwell::Verdict::pass);
  EXPECT_EQ(check_value(tiny, shortest(near), ulps("0.5")).verdict, qwell::Verdict::fail);
  EXPECT_EQ(check_value(tiny, shortest(near), ulps("1")).verdict, qwell::Verdict::pass);
  EXPECT_EQ(check_value(tiny, shortest(near), faithful_binary()).verdict, qwell::Verdict::pass);
  // Below the smallest subnormal: 0 is the correctly rounded double.
  const auto zero = check_value("xi_tilde(1.1, 1e-200)", "0", ulps("0.5"));
  EXPECT_EQ(zero.verdict, qwell::Verdict::pass);
  EXPECT_EQ(zero.ulps.correctly_rounded, std::optional<bool>(true));
  // 1e-300: normal, ulp 2^(floor(log2 1e-300) - 52).
  const std::string small = "xi_tilde(1.1, 1e-150)";
  const auto s = rounded(small);
  ASSERT_TRUE(s);
  ASSERT_GT(std::fabs(s->d), 2.2250738585072014e-308);
  EXPECT_EQ(check_value(small, shortest(s->d), ulps("0.5")).verdict, qwell::Verdict::pass);
  EXPECT_EQ(check_value(small, shortest(std::nextafter(s->d, s->side_d > 0 ? INFINITY : -INFINITY)), ulps("0.5")).verdict,
            qwell::Verdict::fail);
  // Huge but representable: f_s(8e102) is about 8e307.
  const auto h = rounded("f_s(8e102)");
  ASSERT_TRUE(h);
  EXPECT_EQ(check_value("f_s(8e102)", shortest(h->d), ulps("0.5")).verdict, qwell::Verdict::pass);
  EXPECT_EQ(check_value("f_s(8e102)", shortest(std::nextafter(h->d, h->side_d > 0 ? INFINITY : -INFINITY)), ulps("0.5")).verdict,
            qwell::Verdict::fail);
  // Beyond the range: f_s(1e110) is about 1.5e329, not representable.
  const auto beyond = check_value("f_s(1e110)", "1.7976931348623157e308", faithful_binary());
  EXPECT_EQ(beyond.verdict, qwell::Verdict::fail);
  EXPECT_NE(beyond.reason.find("not representable"), std::string::npos) << beyond.reason;
  EXPECT_EQ(beyond.ulps.text(qwell::binary_format(64)), "not representable in binary64");
  // A value beyond the range reads as infinity.
  const auto infinite = check_value("f_s(8e102)", "1e400", ulps("4"));
  EXPECT_EQ(infinite.verdict, qwell::Verdict::fail);
  EXPECT_NE(infinite.reason.find("infinity"), std::string::npos) << infinite.reason;
  // binary32: f_s(1e13) is about 1.5e38 (representable), f_s(2e13) about 1.2e39 (not).
  const auto f32 = rounded("f_s(1e13)");
  ASSERT_TRUE(f32);
  EXPECT_EQ(check_value("f_s(1e13)", shortest(f32->f), ulps("0.5", 32)).verdict, qwell::Verdict::pass);
  EXPECT_NE(check_value("f_s(2e13)", "3.4e38", ulps("1", 32)).reason.find("not representable"), std::string::npos);
}

TEST(CheckUlps, AnExactReferenceIsDecidedExactly) {
  // xi_tilde clipped to 1 (escape): one unit of the 16th digit below it is
  // exactly one unit off, so not faithful; decided, not UNCERTIFIED.
  const auto off = check_value("xi_tilde(1.0, 0.6)", "0.9999999999999999", qwell::Tolerance{});
  EXPECT_EQ(off.verdict, qwell::Verdict::fail) << off.reason;
  EXPECT_NE(off.reason.find("exactly one unit"), std::string::npos) << off.reason;
  EXPECT_EQ(check_value("xi_tilde(1.0, 0.6)", "1.000000000000000", qwell::Tolerance{}).verdict, qwell::Verdict::pass);
  // In ulps: 1 - 2^-53, the double below 1, is one (Harrison) ulp of 1 off:
  // within 1 ulp, not within half, and not faithful (1 is a double).
  EXPECT_EQ(check_value("xi_tilde(1.0, 0.6)", "0.99999999999999988897769753748434595763683319091796875", ulps("1")).verdict,
            qwell::Verdict::pass);
  EXPECT_EQ(check_value("xi_tilde(1.0, 0.6)", "0.99999999999999988897769753748434595763683319091796875",
                        faithful_binary()).verdict,
            qwell::Verdict::fail);
  EXPECT_EQ(check_value("xi_tilde(1.0, 0.6)", "0.99999999999999988897769753748434595763683319091796875", ulps("0.5")).verdict,
            qwell::Verdict::fail);
}

TEST(CheckText, InvalidUtf8AndControlCharactersAreReplacedVisibly) {
  EXPECT_EQ(qwell::valid_utf8("a\xff" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(qwell::valid_utf8("\xC3\xA9"), "\xC3\xA9");          // é stays
  EXPECT_EQ(qwell::valid_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong
  EXPECT_EQ(qwell::valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(qwell::visible_text(std::string("a\x01\x1b", 3) + std::string(1, '\0')), "a\\x01\\x1B\\x00");
  EXPECT_EQ(qwell::xml_text("<\x01&\">"), "&lt;\\x01&amp;&quot;&gt;");
}

TEST_F(CheckFiles, DuplicatedOrUnknownColumnsAreInputErrors) {
  const auto twice = run("check " + write("twice.csv", "expr,value,value\nbeta,0.7869,0.1\n"));
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("column 'value' appears twice"), std::string::npos) << twice.output;
  const auto unknown = run("check " + write("unknown.csv", "expr,value,comment\nbeta,0.7869,x\n"));
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("unknown column 'comment'"), std::string::npos) << unknown.output;
  const auto key = run("check " + write("twice.json", R"([{"expr":"beta","value":0.1,"value":0.7869}])"));
  EXPECT_EQ(key.exit_code, 2) << key.output;
  EXPECT_NE(key.output.find("\"value\" appears twice"), std::string::npos) << key.output;
  const auto object = run("check " + write("object.json", R"({"expr":"beta","value":0.7869})"));
  EXPECT_EQ(object.exit_code, 2) << object.output;
  EXPECT_NE(object.output.find("a JSON object; expected a JSON array"), std::string::npos) << object.output;
}

TEST_F(CheckFiles, JsonNumbersAreReadAsTheirExactDecimalText) {
  // 1e400 as a JSON number: a value like any other (it fails), not an overflow.
  const auto huge = run("check " + write("huge.json", R"([{"expr":"beta","value":1e400}])"));
  EXPECT_EQ(huge.exit_code, 1) << huge.output;
  EXPECT_EQ(huge.output.find("overflow"), std::string::npos) << huge.output;
  // A 25-digit number keeps every digit: right to 25 digits passes the default.
  const std::string beta = lines_of(run("eval beta --digits 25").output).at(0);
  const std::string digits = beta.substr(beta.find("0.7"), 27);
  const auto exact = run("check " + write("exact.json", "[{\"expr\":\"beta\",\"value\":" + digits + "}]"));
  EXPECT_EQ(exact.exit_code, 0) << exact.output << digits;
  // Not a JSON number (a leading zero): still the parser's error.
  EXPECT_EQ(run("check " + write("bad.json", R"([{"expr":"beta","value":07}])")).exit_code, 2);
}

TEST_F(CheckFiles, InvalidUtf8AndControlCharactersGiveCompleteDocuments) {
  // A mechanism cell with invalid UTF-8 and control characters: a FAIL row
  // echoing it, in a complete JSON document and well-formed XML.
  std::string text = table("frequency_response");
  const auto at = text.find(",MM");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 1, text.find(',', at + 1) - at - 1, "M\xff\x01\x1b");
  const std::string file = write("bad\xfe.csv", text.substr(0, text.find('\n', at) + 1));
  const auto json = run("check '" + file + "' --format json", false);
  EXPECT_EQ(json.exit_code, 1) << json.output;
  EXPECT_TRUE(nlohmann::json::accept(json.output)) << json.output;
  const auto junit = run("check '" + file + "' --format junit", false);
  EXPECT_EQ(junit.exit_code, 1);
  for (unsigned char c : junit.output) EXPECT_TRUE(c >= 0x20 || c == '\n') << static_cast<int>(c);
  EXPECT_EQ(junit.output, qwell::valid_utf8(junit.output));
  EXPECT_NE(junit.output.find("\\x01\\x1B"), std::string::npos);
  // A value with them, in a stream: exit 2, the JSON document still complete.
  const auto stream = qwell::testing::run_shell("printf 'expr,value\\nbeta,0.7869\\nbeta,\\377\\001\\n' | " +
                                                std::string(QWELL_CLI) + " check - --format json 2>/dev/null");
  EXPECT_EQ(stream.exit_code, 2);
  const auto document = nlohmann::json::parse(stream.output);
  EXPECT_FALSE(document["summary"]["complete"].get<bool>());
  EXPECT_NE(document["error"].get<std::string>().find("\\x01"), std::string::npos);
}

TEST_F(CheckFiles, UncertifiedRowsAreShownFirstAndNeverHidden) {
  std::string rows = "expr,value\n";
  for (int i = 0; i < 250; ++i) rows += "beta,0.1\n";
  rows += "\"C(1e10000, 0.5, 1, 0.25)\",0.1\n";
  const auto r = run("check " + write("many.csv", rows), false);
  EXPECT_EQ(r.exit_code, 1);
  const auto uncertified = r.output.find("UNCERTIFIED C(1e10000");
  ASSERT_NE(uncertified, std::string::npos) << r.output.substr(0, 400);
  EXPECT_LT(uncertified, r.output.find(" FAIL beta"));
  EXPECT_NE(r.output.find("... 50 more failed"), std::string::npos);
}

TEST_F(CheckFiles, DoublesAreJudgedInUlpsWithAPerFunctionTable) {
  // The example model's doubles (Python repr, 16-17 digits): the default
  // decimal mode fails some and says once that --faithful-binary64 judges
  // them as doubles; that mode reports each row's error in ulps and a table.
  const std::string model = "python3 " + std::string(QWELL_SOURCE_DIR) + "/examples/python/quartic_well.py rows";
  const auto decimal = qwell::testing::run_shell(model + " | " + std::string(QWELL_CLI) + " check - 2>&1");
  EXPECT_EQ(decimal.exit_code, 1);
  const auto hint = decimal.output.find("use --faithful-binary64");
  EXPECT_NE(hint, std::string::npos) << decimal.output;
  EXPECT_EQ(decimal.output.find("use --faithful-binary64", hint + 1), std::string::npos);
  const auto binary = qwell::testing::run_shell(model + " | " + std::string(QWELL_CLI) + " check - --faithful-binary64 2>&1");
  EXPECT_EQ(binary.output.find("use --faithful-binary64"), std::string::npos);
  EXPECT_NE(binary.output.find("| function | rows | max error (ulps) | at line | correctly rounded | faithful |"),
            std::string::npos)
      << binary.output;
  EXPECT_NE(binary.output.find("| beta | 1 |"), std::string::npos);
  for (const auto& line : lines_of(binary.output))
    if (line.find("stdin:") == 0 && line.find(" cells checked") == std::string::npos) {
      EXPECT_NE(line.find(" ulps "), std::string::npos) << line;
    }
  const auto json = qwell::testing::run_shell(model + " | " + std::string(QWELL_CLI) +
                                              " check - --faithful-binary64 --format json 2>/dev/null");
  const auto document = nlohmann::json::parse(json.output);
  EXPECT_EQ(document["ulps_format"], "binary64");
  EXPECT_GT(document["functions"].size(), 5u);
  for (const auto& row : document["rows"]) {
    EXPECT_TRUE(row.contains("ulps"));
    // A row passes faithful-binary64 exactly when its figures say faithful.
    EXPECT_EQ(row["pass"].get<bool>(), row["faithful"] == true) << row.dump();
  }
}

TEST_F(CheckFiles, UlpOptionsAreValidated) {
  const std::string rows = write("rows.csv", "expr,value\nbeta,0.7869\n");
  EXPECT_EQ(run("check " + rows + " --ulps -1").exit_code, 2);
  EXPECT_EQ(run("check " + rows + " --ulps ''").exit_code, 2);
  EXPECT_EQ(run("check " + rows + " --ulps 1 --digits 3").exit_code, 2);
  EXPECT_EQ(run("check " + rows + " --format-bits 16").exit_code, 2);
  EXPECT_EQ(run("check " + rows + " --faithful-binary64 --binary32").exit_code, 2);
  EXPECT_EQ(run("check " + rows + " --faithful-binary32 --format-bits 64").exit_code, 2);
  // beta to 4 digits is millions of ulps off in binary64, a few in binary32? no: fails both.
  EXPECT_EQ(run("check " + rows + " --ulps 1 --binary32").exit_code, 1);
  EXPECT_NE(run("check " + rows + " --ulps 1 --binary32").output.find("ulps in binary32"), std::string::npos);
}

TEST_F(CheckFiles, MessagesShowControlCharactersVisibly) {
  // A NUL byte and an escape in a value and an expression: the message on
  // standard error shows them as \xNN, never raw.
  constexpr char kText[] = "expr,value\nbeta,0.78\0\x1b\n";  // 23 bytes and the terminator
  const std::string file = write("nul.csv", std::string(kText, sizeof kText - 1));
  const auto r = run("check " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("\\x00\\x1B"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\0'), std::string::npos);
  const auto e = run("check " + write("expr.csv", "expr,value\n\"be\x01ta\",0.78\n"));
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_EQ(e.output.find('\x01'), std::string::npos) << e.output;
}

TEST_F(CheckFiles, CommittedTablesPassInUlps) {
  // 25-digit references read as doubles are within one ulp (in fact half).
  for (const char* name : {"envelope", "frequency_response"}) {
    const auto r = run("check " + std::string(QWELL_SOURCE_DIR) + "/tables/" + name + ".csv --ulps 1 --format json", false);
    EXPECT_EQ(r.exit_code, 0) << name;
    const auto document = nlohmann::json::parse(r.output);
    EXPECT_FALSE(document["functions"].empty()) << name;
    for (const auto& f : document["functions"]) EXPECT_EQ(f["faithful"], f["rows"]) << f.dump();
  }
}
