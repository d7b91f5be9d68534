// Writing a set of files into a folder so that a reader, or a run killed at
// any moment, sees the old set or the new one, never a mix: the set is
// written into a hidden folder beside the target and swapped in at once.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace qwell::cli {

// The folder --out names, with a file name ("tables/" -> "tables") and
// through symbolic links, so the swap replaces the folder, not a link to it.
// Throws UsageError for an empty path.
std::filesystem::path output_target(const std::string& out);

// Refuses (UsageError, before any work) a target the set cannot be swapped
// into: a path that exists and is not a folder, a folder that is not
// writable, a parent (where the set is prepared) that cannot be created or
// written, or a full file system.
void require_usable_folder(const std::filesystem::path& target, const std::string& given);

class StagedFolder {
 public:
  // Creates ".<target>.qwell-<tag>-<pid>-XXXXXX" beside the target, after
  // removing the staging folders of killed runs (their process is gone).
  StagedFolder(const std::filesystem::path& target, const std::string& tag);
  ~StagedFolder();  // removes the staging folder (after a swap: the old set)
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Writes one file of the new set, synced; throws io::WriteFailed naming it
  // and the system's reason (a full disk: exit 4).
  void write(const std::string& name, const std::string& content) const;
  // Copies the target's entries for which `carry_over` is true into the new
  // set, then puts the new set in place of the target in one step
  // (renameat2 RENAME_EXCHANGE; two renames where the file system lacks it,
  // the target then briefly absent but never mixed).
  void publish(const std::function<bool(const std::filesystem::path&)>& carry_over);

 private:
  std::filesystem::path target_, path_;
};

}  // namespace qwell::cli
