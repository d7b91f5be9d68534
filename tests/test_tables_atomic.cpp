// `qwell tables` replaces a set as a whole (issue 8 §5): an unusable --out is
// refused before anything is computed, foreign files are carried over, and a
// run killed at any moment leaves the old set or the new one, never a mix.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include "run_command.hpp"

namespace fs = std::filesystem;
using qwell::testing::CommandResult;
using qwell::testing::run;

namespace {

// Every file below `root` with its content, by relative path.
std::map<std::string, std::string> contents(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    out[fs::relative(e.path(), root).string()] = s.str();
  }
  return out;
}

// Entries of `dir` other than `keep`, hidden staging folders of `set` apart.
std::vector<std::string> visible_others(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
    out.push_back(name);
  }
  return out;
}

// Regular files below `dir`, counted while another process may be changing it.
std::size_t regular_files(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) ++n;
  return n;
}

std::size_t staging_folders(const fs::path& dir, const std::string& set) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("." + set + ".qwell-tables-", 0) == 0) ++n;
  return n;
}

class TablesFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("qwell-tables-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Small sets, so the test takes seconds.
constexpr const char* kOldDigits = "4";
constexpr const char* kNewDigits = "5";

}  // namespace

TEST_F(TablesFolder, AnUnusableOutIsRefusedBeforeComputing) {
  const fs::path file = dir_ / "a-file";
  std::ofstream(file) << "not a folder\n";
  CommandResult r = run("tables --digits 4 --out " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
  EXPECT_EQ(contents(dir_).at("a-file"), "not a folder\n");

  // A folder of something else is not replaced.
  const fs::path other = dir_ / "notes";
  fs::create_directories(other);
  std::ofstream(other / "mine.csv") << "1,2\n";
  r = run("tables --digits 4 --out " + other.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds no tables.json"), std::string::npos) << r.output;
  EXPECT_EQ(contents(other).size(), 1U);

  // A folder that cannot be created (/proc takes no new entries).
  r = run("tables --digits 4 --out /proc/qwell-no-such/tables");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(run("tables --digits '' --out " + (dir_ / "t").string()).exit_code, 2);
  EXPECT_EQ(run("tables --out ''").exit_code, 2);
  // Nothing was left beside the targets.
  EXPECT_EQ(visible_others(dir_, {"a-file", "notes"}), std::vector<std::string>{});
}

TEST_F(TablesFolder, ASetIsReplacedWholeAndForeignFilesAreCarriedOver) {
  const fs::path set = dir_ / "set";
  ASSERT_EQ(run("tables --digits " + std::string(kOldDigits) + " --out " + set.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(set / "tables.json"));
  std::ofstream(set / "verification-report.md") << "kept\n";
  std::ofstream(set / "stale.csv") << "from an older set\n";
  fs::remove(set / "saddle.csv");
  fs::create_directories(set / "saddle.csv" / "inside");  // a folder in the way of a table
  ASSERT_EQ(run("tables --digits " + std::string(kNewDigits) + " --out " + set.string() + "/").exit_code, 0);
  const auto now = contents(set);
  EXPECT_EQ(now.at("verification-report.md"), "kept\n");
  EXPECT_EQ(now.count("stale.csv"), 0U);
  EXPECT_TRUE(fs::is_regular_file(set / "saddle.csv"));
  // The same as a fresh set plus the carried-over file.
  const fs::path fresh = dir_ / "fresh";
  ASSERT_EQ(run("tables --digits " + std::string(kNewDigits) + " --out " + fresh.string()).exit_code, 0);
  auto expected = contents(fresh);
  expected["verification-report.md"] = "kept\n";
  EXPECT_EQ(now, expected);
  EXPECT_EQ(visible_others(dir_, {"set", "fresh"}), std::vector<std::string>{});
}

TEST_F(TablesFolder, AKilledRunLeavesTheOldSetOrTheNewOne) {
  const fs::path set = dir_ / "set", fresh = dir_ / "fresh";
  ASSERT_EQ(run("tables --digits " + std::string(kOldDigits) + " --out " + set.string()).exit_code, 0);
  ASSERT_EQ(run("tables --digits " + std::string(kNewDigits) + " --out " + fresh.string()).exit_code, 0);
  const auto old_set = contents(set), new_set = contents(fresh);
  ASSERT_NE(old_set, new_set);
  // Time one run, then kill runs at points spread over it.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run("tables --digits " + std::string(kNewDigits) + " --out " + (dir_ / "timed").string()).exit_code, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::remove_all(dir_ / "timed");
  int killed = 0;
  for (double fraction : {0.05, 0.3, 0.6, 0.85, 0.95, 0.99}) {
    fs::remove_all(set);
    fs::create_directories(set);
    for (const auto& [name, text] : old_set) std::ofstream(set / name, std::ios::binary) << text;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl(QWELL_CLI, QWELL_CLI, "tables", "--digits", kNewDigits, "--out", set.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds * fraction));
    if (::kill(pid, SIGKILL) == 0) ++killed;
    int status = 0;
    ::waitpid(pid, &status, 0);
    const auto now = contents(set);
    EXPECT_TRUE(now == old_set || now == new_set) << "killed at " << fraction << " of " << seconds << " s";
    EXPECT_EQ(visible_others(dir_, {"set", "fresh"}).size(), staging_folders(dir_, "set"))
        << "only hidden staging folders may be left beside the set";
  }
  EXPECT_GT(killed, 0);
  // Killed the moment the first file of the new set appears anywhere: the
  // middle of writing the set.
  for (const auto& e : fs::directory_iterator(dir_))
    if (e.path().filename().string().rfind(".set.qwell-tables-", 0) == 0) fs::remove_all(e.path());
  fs::remove_all(set);
  fs::create_directories(set);
  for (const auto& [name, text] : old_set) std::ofstream(set / name, std::ios::binary) << text;
  const std::size_t files_before = regular_files(dir_);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl(QWELL_CLI, QWELL_CLI, "tables", "--digits", kNewDigits, "--out", set.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    bool seen = false;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      if (regular_files(dir_) > files_before) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        seen = true;
        break;
      }
    }
    const auto now = contents(set);
    EXPECT_TRUE(now == old_set || now == new_set) << "killed mid-write (seen " << seen << ")";
    EXPECT_EQ(visible_others(dir_, {"set", "fresh"}).size(), staging_folders(dir_, "set"));
    if (now == new_set) {  // it finished before the kill: start again from the old set
      fs::remove_all(set);
      fs::create_directories(set);
      for (const auto& [name, text] : old_set) std::ofstream(set / name, std::ios::binary) << text;
    }
  }
  // The next run removes what killed runs left.
  ASSERT_EQ(run("tables --digits " + std::string(kNewDigits) + " --out " + set.string()).exit_code, 0);
  EXPECT_EQ(staging_folders(dir_, "set"), 0U);
  EXPECT_EQ(contents(set), new_set);
}
