#include "qwell/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace qwell::io {

namespace fs = std::filesystem;

namespace {

// The mark of a temporary file beside its target (atlas runs remove stale ones).
constexpr const char* kPartialMark = ".qwell-partial-";

WriteFailed failure(const fs::path& shown, int error) {
  return WriteFailed("cannot write '" + shown.string() + "': " + std::strerror(error));
}

// Syncs and closes `fd`; a failure of either is the write's failure.
void finish(int fd, const fs::path& shown, bool sync) {
  if (sync && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int error = errno;
    ::close(fd);
    throw failure(shown, error);
  }
  if (::close(fd) != 0 && errno != EINTR) throw failure(shown, errno);
}

}  // namespace

void write_all(int fd, const std::string& bytes, const std::string& name) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw WriteFailed("cannot write '" + name + "': " + std::strerror(errno));
    }
    if (n == 0) throw WriteFailed("cannot write '" + name + "': the device took no bytes");
    written += static_cast<std::size_t>(n);
  }
}

fs::path resolved_output(const fs::path& path) {
  fs::path p = fs::absolute(path).lexically_normal();
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = (target.is_absolute() ? target : p.parent_path() / target).lexically_normal();
  }
  if (!p.has_filename()) return p;  // "dir/": a folder, refused by output_file_problem
  const fs::path folder = fs::weakly_canonical(p.parent_path(), ec);
  return ec ? p : folder / p.filename();
}

std::string output_file_problem(const fs::path& path) {
  if (path.empty()) return "expected a file name, got ''";
  const fs::path target = resolved_output(path);
  const std::string shown = "'" + path.string() + "'";
  std::error_code ec;
  const auto status = fs::status(target, ec);
  if (fs::is_directory(status) || !target.has_filename()) return shown + " is a folder; expected a file name";
  if (fs::exists(status) && !fs::is_regular_file(status)) {  // written through: it must take writes itself
    if (::access(target.c_str(), W_OK) != 0) return shown + " is not writable: " + std::strerror(errno);
    return "";
  }
  const fs::path folder = target.parent_path();
  const auto folder_status = fs::status(folder, ec);
  if (!fs::exists(folder_status)) return "the folder '" + folder.string() + "' of " + shown + " does not exist";
  if (!fs::is_directory(folder_status)) return "'" + folder.string() + "' (the folder of " + shown + ") is not a folder";
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return "the folder '" + folder.string() + "' of " + shown + " is not writable (the file is written beside its " +
           "place and renamed into it): " + std::strerror(errno);
  struct statvfs space {};
  if (::statvfs(folder.c_str(), &space) == 0 && (::geteuid() == 0 ? space.f_bfree : space.f_bavail) == 0)
    return "the file system holding " + shown + " is full (no space left on device)";
  return "";
}

// Writes bytes to an open descriptor and closes it (synced when `sync`), naming `path` on failure.
void write_and_close(int fd, const fs::path& path, const std::string& bytes, bool sync) {
  try {
    write_all(fd, bytes, path.string());
  } catch (...) {
    ::close(fd);
    throw;
  }
  finish(fd, path, sync);
}

void write_new_file(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw failure(path, errno);
  write_and_close(fd, path, bytes, true);
}

void write_output_file(const fs::path& path, const std::string& bytes) {
  const fs::path target = resolved_output(path);
  struct stat existing {};
  const bool exists = ::stat(target.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode) && !S_ISDIR(existing.st_mode)) {
    // A device, FIFO or socket: written through, never replaced by a regular file.
    const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw failure(path, errno);
    write_and_close(fd, path, bytes, false);
    return;
  }
  if (exists && S_ISDIR(existing.st_mode)) throw failure(path, EISDIR);
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + kPartialMark + std::to_string(::getpid()));
  try {
    write_new_file(temporary, bytes);
    if (exists && ::chmod(temporary.c_str(), existing.st_mode & 07777) != 0) throw failure(path, errno);
    if (std::rename(temporary.c_str(), target.c_str()) != 0) throw failure(path, errno);
  } catch (const WriteFailed& e) {
    ::unlink(temporary.c_str());
    // Name the file the user gave, not the temporary one.
    const std::string what = e.what(), prefix = "cannot write '" + temporary.string() + "'";
    if (what.rfind(prefix, 0) == 0) throw WriteFailed("cannot write '" + path.string() + "'" + what.substr(prefix.size()));
    throw;
  }
}

}  // namespace qwell::io
