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
