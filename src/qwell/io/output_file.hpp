// Writing the files a command produces, the one way every command does it:
// every write, sync and close checked; a regular file (or a new one) replaced
// whole through a temporary file beside it and a rename, so a reader sees the
// old file or the complete new one; anything else at the path (a device such
// as /dev/null, a FIFO, a terminal) written through, never replaced; a
// symbolic link followed, so its target is written and the link kept.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace qwell::io {

// The system refused a write that the path's checks allowed (a full disk, an
// I/O error, a closed pipe): an external condition, not bad input nor a bug.
// The message names the file and the system's reason.
struct WriteFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The path a write goes to: `path` with every symbolic link resolved (the
// final component too, where it exists); a dangling link names its target.
std::filesystem::path resolved_output(const std::filesystem::path& path);

// Why `path` cannot take an output file ("" if it can): its folder is
// missing, not a folder or not writable, or the path is a folder. Checked
// before any work, so that an unusable path costs nothing.
std::string output_file_problem(const std::filesystem::path& path);

// Writes `bytes` to `path` as described above; throws WriteFailed.
void write_output_file(const std::filesystem::path& path, const std::string& bytes);

// Creates (or truncates) `path` and writes `bytes`, synced and closed, every
// step checked; for a file inside a staging folder. Throws WriteFailed.
void write_new_file(const std::filesystem::path& path, const std::string& bytes);

// Writes all of `bytes` to the open descriptor `fd` (retrying short writes
// and EINTR); throws WriteFailed naming `name`.
void write_all(int fd, const std::string& bytes, const std::string& name);

}  // namespace qwell::io
