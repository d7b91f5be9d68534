#include "qwell/atlas/chunk_store.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "qwell/atlas/atlas_manifest.hpp"
#include "qwell/io/output_file.hpp"

namespace qwell::atlas {

namespace fs = std::filesystem;

namespace {
const char* kTemporaryMark = ".qwell-partial-";

// A file of the folder, as input: one that cannot be read is refused, naming it.
std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StoreRefused("--resume: cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw StoreRefused("--resume: cannot read " + path.string());
  return s.str();
}

// Temporary files of killed runs: never results, removed on start.
void remove_partial_files(const fs::path& folder) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.path().filename().string().find(kTemporaryMark) != std::string::npos) fs::remove(entry.path(), ec);
}
}  // namespace

void write_atomically(const fs::path& path, const std::string& bytes) { io::write_output_file(path, bytes); }

ChunkStore::ChunkStore(fs::path dir, const std::string& manifest, bool resume) : dir_(std::move(dir)) {
  const fs::path manifest_path = dir_ / "manifest.json";
  std::error_code ec;
  const bool exists = fs::exists(dir_, ec);
  if (exists && !fs::is_directory(dir_, ec)) throw StoreRefused("--out: " + dir_.string() + " is not a folder");
  bool empty = true;  // ignoring the temporary files of a run killed before its manifest
  if (exists)
    for (const auto& entry : fs::directory_iterator(dir_, ec))
      if (entry.path().filename().string().find(kTemporaryMark) == std::string::npos) empty = false;
  if (!empty) {
    if (!resume)
      throw StoreRefused("--out: " + dir_.string() + " is not empty (add --resume to continue the run in it)");
    if (!fs::exists(manifest_path))
      throw StoreRefused("--resume: " + dir_.string() + " has no manifest.json: not an atlas folder");
    const std::string difference = manifest_difference(read_file(manifest_path), manifest);
    if (!difference.empty())
      throw StoreRefused("--resume: " + manifest_path.string() + " is another atlas: " + difference);
  }
  // An --out that cannot be created (no permission, a read-only or virtual file system) is the user's input.
  if (!fs::create_directories(dir_, ec) && ec)
    throw StoreRefused("--out: cannot create the folder " + dir_.string() + ": " + ec.message());
  remove_partial_files(dir_);
  if (empty) write_atomically(manifest_path, manifest);  // first: a folder with chunks always has its manifest
  fs::create_directories(dir_ / "chunks", ec);
  if (ec) throw io::WriteFailed("cannot create the folder " + (dir_ / "chunks").string() + ": " + ec.message());
  if (!fs::is_directory(dir_ / "chunks"))
    throw StoreRefused("--resume: " + (dir_ / "chunks").string() + " is not a folder");
  remove_partial_files(dir_ / "chunks");
}

fs::path ChunkStore::chunk_path(const std::string& chunk) const { return dir_ / "chunks" / (chunk + ".csv"); }

bool ChunkStore::has(const std::string& chunk) const {
  std::error_code ec;
  return fs::exists(fs::symlink_status(chunk_path(chunk), ec));
}

std::string ChunkStore::read(const std::string& chunk) const { return read_file(dir_ / "chunks" / (chunk + ".csv")); }

void ChunkStore::commit(const std::string& chunk, const std::string& bytes) const {
  write_atomically(dir_ / "chunks" / (chunk + ".csv"), bytes);
}

void ChunkStore::write_output(const std::string& file, const std::string& bytes) const {
  write_atomically(dir_ / file, bytes);
}

}  // namespace qwell::atlas
