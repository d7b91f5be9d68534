// The entry points of the chunk queue without MPI (target qwell_atlas_threads, in
// qwell::qwell): every chunk on this process's threads.
#include "qwell/atlas/chunk_distribution.hpp"

namespace qwell::atlas {

bool is_manager_process() { return true; }
std::string distribution_backend() { return "threads"; }

DistributionReport distribute_chunks(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                     const ChunkCommit& commit, const DistributionOptions& options) {
  return distribute_chunks_threaded(pending, compute, commit, options);
}

}  // namespace qwell::atlas
