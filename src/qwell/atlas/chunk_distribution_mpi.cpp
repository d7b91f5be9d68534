// The entry points of the chunk queue with MPI (target qwell_atlas_mpi, -DQWELL_MPI=ON):
// over ranks when started by a launcher with more than one rank, else on this
// process's threads (MPI never initialised).
#include "qwell/atlas/chunk_distribution.hpp"
#include "qwell/atlas/mpi_manager_worker.hpp"
#include "qwell/atlas/mpi_session.hpp"

namespace qwell::atlas {

namespace {
// MPI only under a launcher with more than one rank: otherwise MPI is never initialised.
bool mpi_job() { return mpi::launched_with_ranks() && mpi::job().size > 1; }
}  // namespace
bool is_manager_process() { return !mpi_job() || mpi::job().rank == 0; }
std::string distribution_backend() { return mpi_job() ? "mpi" : "threads"; }

DistributionReport distribute_chunks(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                     const ChunkCommit& commit, const DistributionOptions& options) {
  if (mpi_job()) return distribute_chunks_mpi(pending, compute, commit, options);
  return distribute_chunks_threaded(pending, compute, commit, options);
}

}  // namespace qwell::atlas
