// The dynamics commands as a user runs them: determinism across threads and
// shards, exit codes for unusable input, and verdicts that agree across
// integrators where they must and differ where double precision cannot decide.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include <unistd.h>

#include "run_command.hpp"

namespace qwell::testing {

namespace {
std::string without_header(const std::string& csv) { return csv.substr(csv.find('\n') + 1); }

// RFC 4180 fields of one CSV line (the certified enclosures "[a, b]" are quoted).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += line[++i];
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// A CSV file as rows of name -> value.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto fields = csv_fields(line);
    if (header.empty()) {
      header = fields;
      continue;
    }
    EXPECT_EQ(fields.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

// --certify: the header is a fixed list, the same for a shard with no points
// as for one with points, and every row has as many fields as it names.
TEST(EscapeScan, CertifiedHeaderDoesNotDependOnTheData) {
  const std::string grid = "escape-scan --quiet --Omega 1.1:1.1:1 --f 0.225:0.225:1 --T 40 --certify";
  const CommandResult empty = run(grid + " --shard 1/2", false), full = run(grid + " --shard 2/2", false);
  EXPECT_EQ(empty.exit_code, 0);
  EXPECT_EQ(full.exit_code, 0) << full.output;
  ASSERT_EQ(std::count(empty.output.begin(), empty.output.end(), '\n'), 1) << empty.output;
  EXPECT_EQ(empty.output, full.output.substr(0, full.output.find('\n') + 1));
  const auto header = csv_fields(empty.output.substr(0, empty.output.size() - 1));
  for (const char* name : {"certified", "certified_verdict", "t_escape_enclosure", "undecided_reason"})
    EXPECT_NE(std::find(header.begin(), header.end(), name), header.end()) << name;
  const auto rows = csv_rows(full.output);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("certified_verdict"), "escape");
  EXPECT_EQ(rows[0].at("t_escape_enclosure").front(), '[');
}

// --summary with --certify: the proved alternations are those between adjacent
// f points with proved, differing verdicts, recounted here from the rows; at
// too few digits nothing is proved and every reference alternation is unproved.
TEST(EscapeScan, CertifiedSummaryCountsProvedAlternationsFromTheRows) {
  const auto dir = std::filesystem::temp_directory_path() / ("qwell_certified_summary_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string rows_file = (dir / "rows.csv").string(), summary_file = (dir / "summary.csv").string();
  const std::string grid = "escape-scan --quiet --Omega 1.1:1.184:2 --f 0.215:0.225:3 --T 40 --threads 2 --out " +
                           rows_file + " --summary " + summary_file;
  for (const std::string digits : {"auto", "4"}) {
    const CommandResult r = run(grid + " --certify --certify-digits " + digits);
    EXPECT_EQ(r.exit_code, digits == "auto" ? 0 : 1) << r.output;
    const auto rows = csv_rows(read_text(rows_file));
    const auto summary = csv_rows(read_text(summary_file));
    ASSERT_EQ(rows.size(), 6u);
    ASSERT_EQ(summary.size(), 2u);
    long proved_total = 0;
    for (std::size_t line = 0; line < 2; ++line) {
      long proved = 0, reference = 0;
      std::string lowest, highest;
      for (std::size_t i = 3 * line; i < 3 * line + 3; ++i) {
        const std::string v = rows[i].at("certified_verdict");
        if (v == "escape" && lowest.empty()) lowest = rows[i].at("f");
        if (v == "no-escape") highest = rows[i].at("f");
        if (i == 3 * line) continue;
        const std::string u = rows[i - 1].at("certified_verdict");
        proved += u != "undecided" && v != "undecided" && u != v;
        reference += rows[i - 1].at("escaped") != rows[i].at("escaped");
      }
      const auto& s = summary[line];
      EXPECT_EQ(s.at("Omega"), rows[3 * line].at("Omega"));
      EXPECT_EQ(std::stol(s.at("proved_alternations")), proved);
      EXPECT_EQ(std::stol(s.at("proved_alternations")) + std::stol(s.at("unproved_alternations")), reference);
      EXPECT_EQ(s.at("lowest_proved_escaping_f"), lowest);
      EXPECT_EQ(s.at("highest_proved_non_escaping_f"), highest);
      if (digits == "4") {
        EXPECT_EQ(s.at("certified_counts"), "undecided:3");
      }
      proved_total += proved;
    }
    if (digits == "auto") {
      EXPECT_GT(proved_total, 0) << "the grid must hold a proved alternation";
    }
  }
  // Without --certify the summary keeps its columns.
  ASSERT_EQ(run(grid).exit_code, 0);
  const std::string plain = read_text(summary_file);
  EXPECT_EQ(plain.substr(0, plain.find('\n')),
            "Omega,lowest_escaping_f,highest_non_escaping_f,alternations,f_esc,points,unresolved,class_counts");
  std::filesystem::remove_all(dir);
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

// Issue 18, items 2-4: at f = 1e-400 the slow-flow quadrature underflows in
// double precision, so the first beat is not estimated (the smallest input
// the limits allow that gives one). response must not run with a bogus
// horizon (the row says so, exit 1); simulate leaves xi_slow_flow empty and
// says why, never "nan"; atlas applies escape's --max-digits limit.
TEST(FirstBeatNotEstimated, ResponseSaysSoAndRunsNothing) {
  const CommandResult r = run("response --Omega 1.1:1.1:1 --f 1e-400", false);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto rows = csv_rows(r.output);
  ASSERT_EQ(rows.size(), 1u) << r.output;
  EXPECT_EQ(rows[0].at("first_beat_end").rfind("not estimated", 0), 0u) << r.output;
  EXPECT_EQ(rows[0].at("class"), "not estimated");
  EXPECT_EQ(rows[0].at("digits_used"), "");
}

TEST(FirstBeatNotEstimated, SimulateLeavesTheSlowFlowColumnEmpty) {
  const CommandResult csv = run("simulate --Omega 1.1 --f 1e-400 --T 1 --samples 3", false);
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_EQ(csv.output.find("nan"), std::string::npos) << csv.output;
  EXPECT_NE(csv.output.find("# xi_slow_flow not estimated"), std::string::npos) << csv.output;
  const CommandResult json = run("simulate --Omega 1.1 --f 1e-400 --T 1 --samples 3 --format json", false);
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto j = nlohmann::json::parse(json.output);
  EXPECT_TRUE(j["rows"][1][5].is_null()) << json.output;
  EXPECT_NE(j["note"].get<std::string>().find("not estimated"), std::string::npos);
}

TEST(Atlas, MaxDigitsHasEscapesLimitAndMessage) {
  const std::string tail = " --Omega 1.1:1.2:2 --f 0.2:0.3:2 --T 1 --max-digits 100000";
  const CommandResult escape = run("escape --Omega 1.1 --f 0.2 --T 1 --max-digits 100000");
  const CommandResult atlas = run("atlas --out " + std::string(::testing::TempDir()) + "qwell-atlas-max-digits" + tail);
  EXPECT_EQ(escape.exit_code, 2) << escape.output;
  EXPECT_EQ(atlas.exit_code, 2) << atlas.output;
  const auto message = [](const std::string& s) { return s.substr(s.find("--max-digits")); };
  EXPECT_EQ(message(atlas.output), message(escape.output));
}

TEST(Atlas, ABinaryWithoutMpiRefusesToRunAsSeveralRanks) {
  // Under mpirun every rank of a threads-only binary would compute the whole atlas and write the same folder.
  const std::string out = std::string(::testing::TempDir()) + "qwell-atlas-ranks";
  std::filesystem::remove_all(out);
  const CommandResult r = run_shell("OMPI_COMM_WORLD_SIZE=2 " + std::string(QWELL_CLI) + " atlas --out " + out +
                                    " --Omega 1.1:1.2:2 --f 0.2:0.3:2 --T 1 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no MPI backend"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "the folder was created before the refusal";
}

}  // namespace qwell::testing
