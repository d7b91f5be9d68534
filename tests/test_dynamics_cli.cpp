// The dynamics commands as a user runs them: determinism across threads and
// shards, exit codes for unusable input, and verdicts that agree across
// integrators where they must and differ where double precision cannot decide.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"

namespace qwell::testing {

namespace {
std::string without_header(const std::string& csv) { return csv.substr(csv.find('\n') + 1); }

nlohmann::json escape_json(const std::string& args) {
  const CommandResult r = run("escape " + args + " --format json", false);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  return nlohmann::json::parse(r.output);
}
}  // namespace

TEST(EscapeScan, ThreadCountDoesNotChangeAByte) {
  const std::string grid = "escape-scan --quiet --Omega 1.1:1.2:3 --f 0.2:0.25:2 --T 60";
  const CommandResult one = run(grid + " --threads 1", false), two = run(grid + " --threads 2", false);
  EXPECT_EQ(one.exit_code, 0);
  EXPECT_EQ(one.output, two.output);
  EXPECT_EQ(std::count(one.output.begin(), one.output.end(), '\n'), 7);
}

TEST(EscapeScan, ShardsConcatenateToTheUnshardedFile) {
  const std::string grid = "escape-scan --quiet --Omega 1.1:1.2:3 --f 0.2:0.25:3 --T 40 --integrator taylor-double";
  const std::string whole = run(grid, false).output;
  std::string joined;
  for (int k = 1; k <= 4; ++k) {
    const std::string part = run(grid + " --shard " + std::to_string(k) + "/4", false).output;
    joined += k == 1 ? part : without_header(part);
  }
  EXPECT_EQ(joined, whole);
}

TEST(EscapeScan, UnusableInputExitsTwoNamingTheInput) {
  for (const char* args : {"escape-scan --Omega 1:1.2:0 --f 0.2:0.2:1", "escape-scan --Omega 1:1.2 --f 0.2:0.2:1",
                           "escape-scan --Omega 1.1:1.2:3 --f 0.2:0.2:1 --shard 3/2",
                           "escape-scan --Omega 1.1:1.2:3 --f 0.2:0.2:1 --threads 0",
                           "escape-scan --Omega 1.1:1.2:3 --f 0.2:0.2:1 --T 0", "escape --Omega 1.1 --f 0.2 --T -5",
                           "escape --Omega 1.1 --f x", "escape --Omega 1.1 --f 0.2 --integrator euler",
                           "simulate --Omega 1.1 --f 0.2 --samples 1"}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("--"), std::string::npos) << args << ": the message names the option\n" << r.output;
  }
}

// An early escape: every integrator finds it, at the reference time to its own accuracy.
TEST(Escape, EarlyEscapeAgreesAcrossIntegrators) {
  const nlohmann::json reference = escape_json("--Omega 1.1 --f 0.225 --T 100");
  ASSERT_TRUE(reference["escaped"].get<bool>());
  EXPECT_EQ(reference["class"], "converged");
  const double t = std::stod(reference["t_escape"].get<std::string>());
  EXPECT_GE(reference["t_escape_digits"].get<long>(), 10);
  for (const char* integrator : {"taylor-double", "dopri5", "rkf78"}) {
    const nlohmann::json peer = escape_json(std::string("--Omega 1.1 --f 0.225 --T 100 --integrator ") + integrator);
    ASSERT_TRUE(peer["escaped"].get<bool>()) << integrator;
    EXPECT_EQ(peer["class"], "estimate") << integrator;
    EXPECT_NEAR(std::stod(peer["t_escape"].get<std::string>()), t, 1e-5 * t) << integrator;
  }
}

// A late escape (T = 300 grid, tables/simulation): dopri5 at 1e-10 misses it,
// and the reference verdict does not move when the run starts at the digits
// the first reference run ended with.
TEST(Escape, LateEscapeDoublePrecisionMissesAndReferenceIsStable) {
  const std::string point = "--Omega 1.13 --f 0.21 --T 300";
  const nlohmann::json a = escape_json(point);
  ASSERT_EQ(a["class"], "converged");
  ASSERT_TRUE(a["escaped"].get<bool>());
  const long digits = a["digits_used"].get<long>();
  const nlohmann::json b = escape_json(point + " --precision " + std::to_string(digits));
  ASSERT_TRUE(b["escaped"].get<bool>());
  EXPECT_GT(b["digits_used"].get<long>(), digits);
  const double ta = std::stod(a["t_escape"].get<std::string>()), tb = std::stod(b["t_escape"].get<std::string>());
  EXPECT_NEAR(ta, tb, 1e-10 * tb);
  EXPECT_FALSE(escape_json(point + " --integrator dopri5")["escaped"].get<bool>());
}

TEST(Simulate, HistoryStopsAtTheEscape) {
  const CommandResult r = run("simulate --Omega 1.1 --f 0.225 --T 100 --samples 201", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(r.output);
  std::string line, last;
  long rows = 0;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#' && line[0] != 't') {
      ++rows;
      last = line;
    }
  // Escape near t = 28.4 (EarlyEscapeAgreesAcrossIntegrators): samples every 0.5 stop there.
  EXPECT_GT(rows, 50);
  EXPECT_LT(rows, 60);
  EXPECT_LT(std::abs(std::stod(last.substr(last.find(',') + 1, last.find(',', last.find(',') + 1)))), 1.0);
}

}  // namespace qwell::testing
