// `qwell check-trajectory`: another implementation's trajectory of Eq. (2)
// against the certified run. The trajectories checked here come from
// qwell's non-interval Taylor integrator (taylor_integrator.hpp: Real or
// double, its own step control), not from the certified run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/working_precision.hpp"
#include "run_command.hpp"
#include "scratch_folder.hpp"

using qwell::testing::CommandResult;

namespace {

// Eq. (2) from rest sampled at t = k dt (k = 0..n), each stretch integrated
// from the previous sample's state with the forcing's phase moved on by
// Omega t_k, at `digits`, printed to `shown` significant digits; t,q,p.
std::vector<std::string> reference_rows(const std::string& Omega, const std::string& f, const std::string& dt, int n,
                                        long digits, long shown) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(digits));
  const qwell::Real W(Omega), F(f), h(dt);
  qwell::Real q = 0, p = 0;
  qwell::IntegrationOptions o;
  o.digits = digits;
  std::vector<std::string> rows;
  auto text = [&](const qwell::Real& x) { return x == 0 ? std::string("0") : qwell::format_real(x, shown); };
  rows.push_back("0," + text(q) + "," + text(p));
  for (int k = 1; k <= n; ++k) {
    const qwell::Real t0 = h * (k - 1);
    const qwell::Forcing<qwell::Real> forcing{W, F, qwell::Real(W * t0), qwell::ForcingPhase::cosine};
    const auto run = qwell::integrate_taylor<qwell::Real>(forcing, q, p, h, o);
    q = run.q_end;
    p = run.p_end;
    // t = k dt exactly, as a decimal: dt has few digits.
    char t[32];
    std::snprintf(t, sizeof t, "%.10g", std::stod(dt) * k);
    rows.push_back(std::string(t) + "," + text(q) + "," + text(p));
  }
  return rows;
}

// The same with qwell's double-precision Taylor integrator (an estimate), q and p printed to 17 digits.
std::vector<std::string> double_rows(double Omega, double f, double dt, int n) {
  double q = 0, p = 0;
  qwell::IntegrationOptions o;
  std::vector<std::string> rows{"0,0,0"};
  for (int k = 1; k <= n; ++k) {
    const qwell::Forcing<double> forcing{Omega, f, Omega * dt * (k - 1), qwell::ForcingPhase::cosine};
    const auto run = qwell::integrate_taylor<double>(forcing, q, p, dt, o);
    q = run.q_end;
    p = run.p_end;
    char row[96];
    std::snprintf(row, sizeof row, "%.10g,%.17g,%.17g", dt * k, q, p);
    rows.push_back(row);
  }
  return rows;
}

std::string csv(const std::vector<std::string>& rows, const std::string& tail = "") {
  std::string out = "t,q,p\n";
  for (const auto& r : rows) out += r + "\n";
  return out + tail;
}

// One unit more (or less, at a 9) in the d-th significant digit of the q cell.
std::string perturb_q(const std::string& row, int d) {
  std::string out = row;
  const auto start = row.find(',') + 1;
  int seen = 0;
  bool leading = true;
  for (std::size_t i = start; i < out.size() && out[i] != ','; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(out[i]))) continue;
    if (leading && out[i] == '0') continue;
    leading = false;
    if (++seen == d) {
      out[i] = out[i] == '9' ? '8' : static_cast<char>(out[i] + 1);
      return out;
    }
  }
  return "";
}

class CheckTrajectory : public ::testing::Test {
 protected:
  qwell::testing::ScratchFolder dir_{"qwell-check-trajectory"};
  std::string write(const std::string& name, const std::string& content) { return dir_.write(name, content); }
  CommandResult run(const std::string& args) {
    const std::string err = (dir_ / "stderr.txt").string();
    CommandResult r = qwell::testing::run_shell(std::string(QWELL_CLI) + " check-trajectory " + args + " 2>" + err);
    stderr_ = qwell::testing::read_text(err);
    return r;
  }
  std::string stderr_;
};

const char* kFig13 = "--Omega 1.115 --f 0.219";

TEST_F(CheckTrajectory, AFortyDigitReferenceTrajectoryPassesAtThirtyDigits) {
  const auto rows = reference_rows("1.115", "0.219", "0.5", 40, 60, 40);
  const std::string file = write("ref.csv", csv(rows, "escape,none\n"));
  const CommandResult r = run(file + " " + kFig13 + " --digits 30 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.output << stderr_;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["summary"]["samples"], 41);
  EXPECT_EQ(j["summary"]["passed"], 41);
  EXPECT_EQ(j["escape"]["verdict"], "pass") << j["escape"].dump();
  for (const auto& s : j["samples"]) {
    EXPECT_GE(s["correct_digits"].get<long>(), 30) << s.dump();
    EXPECT_LE(s["correct_digits"].get<long>(), 40) << s.dump();  // a 40-digit value shows at most its own digits
  }
  // The reference it printed is the certified value to 30 digits: it agrees with the supplied value there.
  const std::string q20 = j["samples"][20]["q"]["reference"];
  const std::string supplied = j["samples"][20]["q"]["value"];
  EXPECT_EQ(q20.substr(0, 12), supplied.substr(0, 12)) << q20 << " " << supplied;
}

TEST_F(CheckTrajectory, OneUnitInTheTwelfthDigitFailsAtThatSampleOnly) {
  auto rows = reference_rows("1.115", "0.219", "0.5", 40, 60, 40);
  const std::size_t bad = 17;  // t = 8.5, file line 19
  rows[bad] = perturb_q(rows[bad], 12);
  ASSERT_FALSE(rows[bad].empty());
  const std::string file = write("bad.csv", csv(rows));
  const CommandResult r = run(file + " " + kFig13 + " --digits 30 --format json");
  EXPECT_EQ(r.exit_code, 1) << r.output << stderr_;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["summary"]["passed"], 40);
  for (const auto& s : j["samples"]) {
    if (s["line"] == static_cast<long>(bad) + 2) {
      EXPECT_EQ(s["verdict"], "fail") << s.dump();
      EXPECT_EQ(s["q"]["verdict"], "fail");
      EXPECT_EQ(s["p"]["verdict"], "pass");
      EXPECT_EQ(s["q"]["correct_digits"], 11) << s.dump();
    } else {
      EXPECT_EQ(s["verdict"], "pass") << s.dump();
    }
  }
  EXPECT_EQ(j["summary"]["first_not_passed"], file + ":19 t = 8.5 (FAIL)");
}

TEST_F(CheckTrajectory, StandardInputGivesTheFileReportByteForByte) {
  const auto rows = reference_rows("1.115", "0.219", "0.5", 8, 40, 20);
  const std::string file = write("short.csv", csv(rows));
  for (const char* format : {"text", "json", "junit"}) {
    const CommandResult direct = run(file + " " + kFig13 + " --format " + format);
    const std::string err = (dir_ / "stderr.txt").string();
    const CommandResult piped = qwell::testing::run_shell("cat " + file + " | " + QWELL_CLI + " check-trajectory - " +
                                                          kFig13 + " --format " + format + " 2>" + err);
    EXPECT_EQ(direct.exit_code, piped.exit_code) << format;
    std::string renamed = direct.output;
    for (std::size_t at; (at = renamed.find(file)) != std::string::npos;) renamed.replace(at, file.size(), "stdin");
    EXPECT_EQ(renamed, piped.output) << format;
  }
  // JSON input: the same verdicts.
  std::string json = "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto c1 = rows[i].find(','), c2 = rows[i].rfind(',');
    json += "{\"t\": " + rows[i].substr(0, c1) + ", \"q\": \"" + rows[i].substr(c1 + 1, c2 - c1 - 1) + "\", \"p\": \"" +
            rows[i].substr(c2 + 1) + "\"}" + (i + 1 < rows.size() ? ",\n" : "\n");
  }
  const std::string jfile = write("short.json", json + "]\n");
  const auto from_csv = nlohmann::json::parse(run(file + " " + kFig13 + " --format json").output);
  const auto from_json = nlohmann::json::parse(run(jfile + " " + kFig13 + " --format json").output);
  EXPECT_EQ(from_csv["summary"]["passed"], from_json["summary"]["passed"]);
  EXPECT_EQ(from_csv["samples"][5]["q"], from_json["samples"][5]["q"]);
}

// A double-precision trajectory: its digits decay with time, and a
// wrongly stated escape is caught.
TEST_F(CheckTrajectory, ADoublePrecisionRunLosesDigitsAndAWrongEscapeIsWrong) {
  const auto rows = double_rows(1.115, 0.219, 2, 50);
  const std::string file = write("double.csv", csv(rows, "escape,60\n"));
  const CommandResult r = run(file + " " + kFig13 + " --format json");
  EXPECT_EQ(r.exit_code, 1) << r.output << stderr_;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["escape"]["verdict"], "fail") << j["escape"].dump();
  EXPECT_NE(j["escape"]["message"].get<std::string>().find("your escape at t = 60 is wrong: the true orbit stays in the well"),
            std::string::npos)
      << j["escape"].dump();
  const long early = j["samples"][1]["correct_digits"], late = j["samples"][50]["correct_digits"];
  EXPECT_GE(early, 12);
  EXPECT_LT(late, early);
}

// The tolerances are `qwell check`'s (one parser for both commands): a
// trajectory printed as the nearest doubles of the certified values passes
// --faithful-binary64 and --ulps 0.5; two ulps off in one cell fails --ulps 1
// there only and passes --ulps 3; contradicting options are exit 2.
TEST_F(CheckTrajectory, TheBinaryTolerancesOfCheckJudgeEachCell) {
  const auto rows = reference_rows("1.115", "0.219", "0.5", 8, 40, 40);
  auto nearest_doubles = [](const std::string& row, int off_by_ulps) {
    const auto c1 = row.find(','), c2 = row.rfind(',');
    double q = std::strtod(row.substr(c1 + 1, c2 - c1 - 1).c_str(), nullptr);
    const double p = std::strtod(row.substr(c2 + 1).c_str(), nullptr);
    for (int i = 0; i < off_by_ulps; ++i) q = std::nextafter(q, 2.0);
    char out[96];
    std::snprintf(out, sizeof out, "%s,%.17g,%.17g", row.substr(0, c1).c_str(), q, p);
    return std::string(out);
  };
  std::vector<std::string> doubles;
  for (const auto& r : rows) doubles.push_back(nearest_doubles(r, 0));
  const std::string file = write("doubles.csv", csv(doubles));
  for (const char* tolerance : {"--faithful-binary64", "--ulps 0.5"}) {
    const CommandResult r = run(file + " " + kFig13 + " " + tolerance + " --format json");
    EXPECT_EQ(r.exit_code, 0) << tolerance << r.output << stderr_;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["summary"]["passed"], 9) << tolerance;
    EXPECT_NE(j["tolerance"].get<std::string>().find("binary64"), std::string::npos) << j["tolerance"];
  }
  doubles[5] = nearest_doubles(rows[5], 2);  // t = 2.5, file line 7
  const std::string off = write("off.csv", csv(doubles));
  const CommandResult strict = run(off + " " + kFig13 + " --ulps 1 --format json");
  EXPECT_EQ(strict.exit_code, 1) << strict.output << stderr_;
  const auto j = nlohmann::json::parse(strict.output);
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["summary"]["first_not_passed"], off + ":7 t = 2.5 (FAIL)");
  EXPECT_EQ(j["samples"][5]["q"]["verdict"], "fail") << j["samples"][5].dump();
  EXPECT_EQ(j["samples"][5]["p"]["verdict"], "pass") << j["samples"][5].dump();
  EXPECT_EQ(run(off + " " + kFig13 + " --ulps 3").exit_code, 0) << stderr_;
  EXPECT_EQ(run(off + " " + kFig13 + " --faithful-binary64").exit_code, 1) << stderr_;
  for (const char* bad : {"--ulps 1 --digits 3", "--faithful-binary64 --format-bits 32", "--ulps -1", "--format-bits 16"}) {
    const CommandResult r = run(file + " " + kFig13 + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << r.output;
    EXPECT_EQ(r.output, "") << bad;
  }
  EXPECT_NE(stderr_.find("--format-bits: expected 64 or 32"), std::string::npos) << stderr_;
}

TEST_F(CheckTrajectory, BadInputIsExitTwoWithFileAndLine) {
  struct Case {
    std::string content, where, message;
  };
  const std::vector<Case> cases{
      {"t,q,p\n0,0,0\n1,0.1,0.2\n0.5,0.1,0.1\n", ":4: ", "sample times must increase"},
      {"t,q,p\n0,0,0\n1,nan,0.2\n", ":3: ", "column q"},
      {"t,p\n0,0\n", ":1: ", "missing column q"},
      {"t,q,p,x\n0,0,0,1\n", ":1: ", "column 'x'"},
      {"t,q,p\n0,0,0\n1,0.1\n", ":3: ", "expected 3 fields"},
  };
  for (const auto& c : cases) {
    const std::string file = write("bad.csv", c.content);
    const CommandResult r = run(file + " " + kFig13);
    EXPECT_EQ(r.exit_code, 2) << c.content << r.output;
    EXPECT_NE(stderr_.find(file + c.where), std::string::npos) << stderr_;
    EXPECT_NE(stderr_.find(c.message), std::string::npos) << stderr_;
    EXPECT_EQ(r.output, "") << "validated whole before anything is printed";
  }
  // A strongly forced orbit leaves the well before t = 2: a sample after that is outside the model.
  const std::string file = write("past.csv", "t,q\n0,0\n0.5,0.1\n3,0.5\n");
  const CommandResult r = run(file + " --Omega 1 --f 4 --format json");
  EXPECT_EQ(r.exit_code, 2) << r.output << stderr_;
  EXPECT_NE(stderr_.find(file + ":4: the sample at t = 3 lies past the true escape"), std::string::npos) << stderr_;
  const auto j = nlohmann::json::parse(r.output);  // completed although cut short
  EXPECT_EQ(j["summary"]["complete"], false);
  EXPECT_EQ(j["samples"].size(), 2U);
}

}  // namespace
