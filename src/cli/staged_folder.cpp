#include "staged_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "common.hpp"

namespace qwell::cli {

namespace fs = std::filesystem;

namespace {

std::string staging_prefix(const fs::path& target, const std::string& tag) {
  return "." + target.filename().string() + ".qwell-" + tag + "-";
}

void remove_stale_staging(const fs::path& target, const std::string& tag) {
  const std::string prefix = staging_prefix(target, tag);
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

void swap_in(const fs::path& staging, const fs::path& target) {
  if (!fs::exists(target)) {
    if (std::rename(staging.c_str(), target.c_str()) != 0)
      throw UsageError("--out: cannot create '" + target.string() + "': " + std::strerror(errno));
    return;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw UsageError("--out: cannot replace '" + target.string() + "': " + std::strerror(errno));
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

fs::path output_target(const std::string& out) {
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

StagedFolder::StagedFolder(const fs::path& target, const std::string& tag) : target_(target) {
  remove_stale_staging(target, tag);
  std::string pattern =
      (target.parent_path() / (staging_prefix(target, tag) + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw UsageError("--out: cannot create a folder beside '" + target.string() + "': " + std::strerror(errno));
  path_ = pattern;
}

StagedFolder::~StagedFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void StagedFolder::write(const std::string& name, const std::string& content) const {
  const fs::path file = path_ / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << content;
  out.flush();
  if (!out) throw UsageError("--out: cannot write '" + file.string() + "'");
}

void StagedFolder::publish(const std::function<bool(const fs::path&)>& carry_over) {
  std::error_code ec;
  if (fs::is_directory(target_)) {
    for (const auto& entry : fs::directory_iterator(target_, ec)) {
      if (!carry_over(entry.path())) continue;
      fs::copy(entry.path(), path_ / entry.path().filename(),
               fs::copy_options::recursive | fs::copy_options::copy_symlinks, ec);
      if (ec) throw UsageError("--out: cannot carry over '" + entry.path().string() + "': " + ec.message());
    }
  }
  swap_in(path_, target_);
}

}  // namespace qwell::cli
