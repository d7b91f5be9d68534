#include "staged_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "common.hpp"
#include "qwell/io/output_file.hpp"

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
      throw io::WriteFailed("--out: cannot create '" + target.string() + "': " + std::strerror(errno));
    return;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw io::WriteFailed("--out: cannot replace '" + target.string() + "': " + std::strerror(errno));
  const fs::path old = staging.string() + "-old";
  if (std::rename(target.c_str(), old.c_str()) != 0)
    throw io::WriteFailed("--out: cannot replace '" + target.string() + "': " + std::strerror(errno));
  if (std::rename(staging.c_str(), target.c_str()) != 0) {
    const int error = errno;
    std::rename(old.c_str(), target.c_str());
    throw io::WriteFailed("--out: cannot replace '" + target.string() + "': " + std::strerror(error));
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

void require_usable_folder(const fs::path& target, const std::string& given) {
  std::error_code ec;
  const auto status = fs::status(target, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw UsageError("--out: '" + given + "' exists and is not a folder");
    if (::access(target.c_str(), W_OK | X_OK) != 0) throw UsageError("--out: folder '" + given + "' is not writable");
  }
  const fs::path parent = target.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent)) throw UsageError("--out: cannot create folder '" + parent.string() + "'");
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw UsageError("--out: folder '" + parent.string() + "' (where the new set is prepared) is not writable");
  struct statvfs space {};
  if (::statvfs(parent.c_str(), &space) == 0 && (::geteuid() == 0 ? space.f_bfree : space.f_bavail) == 0)
    throw UsageError("--out: the file system holding '" + parent.string() + "' is full (no space left on device)");
}

StagedFolder::StagedFolder(const fs::path& target, const std::string& tag) : target_(target) {
  remove_stale_staging(target, tag);
  std::string pattern =
      (target.parent_path() / (staging_prefix(target, tag) + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) {
    const std::string message = "--out: cannot create a folder beside '" + target.string() + "': " + std::strerror(errno);
    if (errno == EACCES || errno == EROFS || errno == ENOENT || errno == ENOTDIR) throw UsageError(message);
    throw io::WriteFailed(message);
  }
  path_ = pattern;
  // mkdtemp makes the folder 0700; the swapped-in set keeps the target's mode
  // (a new target: the mode a plain mkdir gives under the umask).
  struct stat existing {};
  mode_t mode = 0;
  if (::stat(target.c_str(), &existing) == 0 && S_ISDIR(existing.st_mode)) {
    mode = existing.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0777 & ~mask;
  }
  if (::chmod(path_.c_str(), mode) != 0) {
    const int error = errno;
    std::error_code ignored;
    fs::remove_all(path_, ignored);
    throw io::WriteFailed("--out: cannot set the mode of '" + path_.string() + "': " + std::strerror(error));
  }
}

StagedFolder::~StagedFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void StagedFolder::write(const std::string& name, const std::string& content) const {
  try {
    io::write_new_file(path_ / name, content);
  } catch (const io::WriteFailed& e) {
    // Named as the file of the target it is for, with the system's reason.
    const std::string what = e.what(), staged = "cannot write '" + (path_ / name).string() + "'";
    const std::string reason = what.rfind(staged, 0) == 0 ? what.substr(staged.size()) : ": " + what;
    throw io::WriteFailed("--out: cannot write '" + (target_ / name).string() + "'" + reason);
  }
}

void StagedFolder::publish(const std::function<bool(const fs::path&)>& carry_over) {
  std::error_code ec;
  if (fs::is_directory(target_)) {
    for (const auto& entry : fs::directory_iterator(target_, ec)) {
      if (!carry_over(entry.path())) continue;
      fs::copy(entry.path(), path_ / entry.path().filename(),
               fs::copy_options::recursive | fs::copy_options::copy_symlinks, ec);
      if (ec) throw io::WriteFailed("--out: cannot carry over '" + entry.path().string() + "': " + ec.message());
    }
  }
  swap_in(path_, target_);
}

}  // namespace qwell::cli
