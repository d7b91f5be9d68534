#include "tables_command.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "catalogue.hpp"
#include "common.hpp"
#include "qwell/tables/reference_tables.hpp"

namespace qwell::cli {

namespace fs = std::filesystem;

void setup_tables(CLI::App& app, TablesOptions& options) {
  app.add_option("--out", options.out, "folder to write into (default tables)");
  app.add_option("--digits", options.digits, "significant digits of every cell (default 25)");
}

namespace {

// The files a set consists of; anything else in the folder (a verification
// report, notes) is carried over into the new set unchanged.
bool part_of_the_set(const fs::path& entry) {
  const std::string name = entry.filename().string();
  return name == "tables.json" || name == "README.md" || entry.extension() == ".csv";
}

// Temporary folders beside the target are named ".<target>.qwell-tables-<pid>-XXXXXX".
std::string staging_prefix(const fs::path& target) { return "." + target.filename().string() + ".qwell-tables-"; }

// Removes the staging folders of runs that were killed (their process is gone).
void remove_stale_staging(const fs::path& target) {
  const std::string prefix = staging_prefix(target);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

// A folder beside the target that the new set is written into; removed on
// every path that does not swap it in.
class StagingFolder {
 public:
  explicit StagingFolder(const fs::path& target) {
    std::string pattern =
        (target.parent_path() / (staging_prefix(target) + std::to_string(::getpid()) + "-XXXXXX")).string();
    if (!::mkdtemp(pattern.data()))
      throw UsageError("--out: cannot create a folder beside '" + target.string() + "': " + std::strerror(errno));
    path_ = pattern;
  }
  ~StagingFolder() {
    if (path_.empty()) return;
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  const fs::path& path() const { return path_; }
  // After a swap the staging path holds the old set (or nothing): still ours to remove.

 private:
  fs::path path_;
};

void write_file(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  out.flush();
  if (!out) throw UsageError("--out: cannot write '" + path.string() + "'");
}

// The target, as a path with a file name ("tables/" -> "tables"), through
// symbolic links, so the swap replaces the folder and not a link to it.
fs::path target_of(const std::string& out) {
  if (out.empty()) throw UsageError("--out: expected a folder, got ''");
  fs::path p = fs::absolute(out).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(p, ec))) {
    p = fs::canonical(p, ec);
    if (ec) throw UsageError("--out: cannot resolve '" + out + "': " + ec.message());
  }
  return p;
}

// Refuses an unusable --out before anything is computed.
void require_usable(const fs::path& target, const std::string& given) {
  std::error_code ec;
  const auto status = fs::status(target, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw UsageError("--out: '" + given + "' exists and is not a folder");
    if (::access(target.c_str(), W_OK | X_OK) != 0)
      throw UsageError("--out: folder '" + given + "' is not writable");
    bool empty = true, has_set = false;
    for (const auto& entry : fs::directory_iterator(target, ec)) {
      empty = false;
      if (entry.path().filename() == "tables.json") has_set = true;
    }
    if (ec) throw UsageError("--out: cannot read folder '" + given + "': " + ec.message());
    if (!empty && !has_set)
      throw UsageError("--out: folder '" + given +
                       "' is not empty and holds no tables.json: not a set of qwell tables, so it is not replaced");
  }
  const fs::path parent = target.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) throw UsageError("--out: cannot create folder '" + parent.string() + "'");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw UsageError("--out: folder '" + parent.string() + "' (where the new set is prepared) is not writable");
}

// Puts `staging` in place of `target` in one step: afterwards `target` is the
// new set and `staging` holds the old one (or does not exist).
void swap_in(const fs::path& staging, const fs::path& target) {
  if (!fs::exists(target)) {
    if (std::rename(staging.c_str(), target.c_str()) != 0)
      throw UsageError("--out: cannot create '" + target.string() + "': " + std::strerror(errno));
    return;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw UsageError("--out: cannot replace '" + target.string() + "': " + std::strerror(errno));
  // A file system without an atomic exchange: two renames. In between the
  // target is briefly absent, never a mix of two sets.
  const fs::path old = staging.string() + "-old";
  if (std::rename(target.c_str(), old.c_str()) != 0)
    throw UsageError("--out: cannot replace '" + target.string() + "': " + std::strerror(errno));
  if (std::rename(staging.c_str(), target.c_str()) != 0) {
    const int error = errno;
    std::rename(old.c_str(), target.c_str());
    throw UsageError("--out: cannot replace '" + target.string() + "': " + std::strerror(error));
  }
  std::rename(old.c_str(), staging.c_str());  // the old set, removed with the staging folder
}

}  // namespace

int run_tables(const TablesOptions& options) {
  const long digits = parse_digits(options.digits);
  const fs::path target = target_of(options.out);
  require_usable(target, options.out);
  remove_stale_staging(target);
  // The whole set is written into a staging folder beside the target and
  // swapped in at once: a reader, or a run killed at any moment, sees the old
  // set or the new one, never a mix. A killed run's staging folder is hidden
  // (".<target>.qwell-tables-<pid>-...") and removed by the next run.
  StagingFolder staging(target);

  // Compute everything first: nothing is written unless every cell certified.
  const auto tables = reference_tables(digits, verify::figure_parameter_sets());
  for (const auto& t : tables) write_file(staging.path() / (t.name + ".csv"), table_csv(t));
  write_file(staging.path() / "tables.json", tables_json(tables, digits));
  write_file(staging.path() / "README.md", tables_markdown(tables, digits));
  std::error_code ec;
  if (fs::is_directory(target)) {
    for (const auto& entry : fs::directory_iterator(target, ec)) {
      if (part_of_the_set(entry.path())) continue;
      fs::copy(entry.path(), staging.path() / entry.path().filename(),
               fs::copy_options::recursive | fs::copy_options::copy_symlinks, ec);
      if (ec) throw UsageError("--out: cannot carry over '" + entry.path().string() + "': " + ec.message());
    }
  }
  swap_in(staging.path(), target);

  std::size_t rows = 0;
  for (const auto& t : tables) rows += t.rows.size();
  std::cerr << "qwell tables: wrote " << tables.size() << " tables (" << rows << " rows) to " << options.out << "\n";
  return kExitOk;
}

}  // namespace qwell::cli
