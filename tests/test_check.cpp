// `qwell check` against files made from the committed reference tables:
// correct, perturbed in the last digits, with a wrong mechanism, malformed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

using qwell::testing::CommandResult;
using qwell::testing::run;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

class CheckFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("qwell-check-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& content) {
    const auto p = dir_ / name;
    std::ofstream(p) << content;
    return p.string();
  }
  static std::string table(const std::string& name) {
    return read(std::filesystem::path(QWELL_SOURCE_DIR) / "tables" / (name + ".csv"));
  }
  std::filesystem::path dir_;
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
  // 0.78 has one correct digit (|error| 0.0069 <= 0.05), enough for the
  // default of two supplied minus one; 0.70 has none.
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
