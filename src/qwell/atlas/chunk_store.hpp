// An atlas run's folder on disk, read and written by the manager process only:
//   DIR/manifest.json        written first (atlas_manifest.hpp);
//   DIR/chunks/<name>.csv    one per finished chunk, written to a temporary
//                            file and renamed into place, so a chunk file that
//                            exists is complete (a killed run leaves at most a
//                            temporary file, which is never read and is removed);
//   DIR/<layer>.csv ...      the assembled outputs, written the same way once
//                            every chunk exists.
// A fresh run needs DIR absent or empty; a resumed one needs DIR's manifest to
// be the wanted one. Either refusal throws StoreRefused (bad input, exit 2).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace qwell::atlas {

struct StoreRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ChunkStore {
 public:
  ChunkStore(std::filesystem::path dir, const std::string& manifest, bool resume);

  bool has(const std::string& chunk) const;  // DIR/chunks/<chunk>.csv exists (a file or anything else)
  std::filesystem::path chunk_path(const std::string& chunk) const;
  std::string read(const std::string& chunk) const;  // throws StoreRefused naming a file that cannot be read
  void commit(const std::string& chunk, const std::string& bytes) const;  // atomic
  void write_output(const std::string& file, const std::string& bytes) const;  // DIR/<file>, atomic
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// Writes `bytes` to `path` through a temporary file beside it (flushed and
// synced) and a rename: a reader sees the old file or the whole new one
// (io::write_output_file; a write the system refuses throws io::WriteFailed).
void write_atomically(const std::filesystem::path& path, const std::string& bytes);

}  // namespace qwell::atlas
