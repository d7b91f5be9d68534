#include "qwell/atlas/chunk_distribution.hpp"

#include <omp.h>

#include <exception>
#include <mutex>

#ifdef QWELL_WITH_MPI
#include "qwell/atlas/mpi_manager_worker.hpp"
#include "qwell/atlas/mpi_session.hpp"
#endif

namespace qwell::atlas {

#ifdef QWELL_WITH_MPI
namespace {
// MPI only under a launcher with more than one rank: otherwise MPI is never initialised.
bool mpi_job() { return mpi::launched_with_ranks() && mpi::job().size > 1; }
}  // namespace
bool is_manager_process() { return !mpi_job() || mpi::job().rank == 0; }
std::string distribution_backend() { return mpi_job() ? "mpi" : "threads"; }
#else
bool is_manager_process() { return true; }
std::string distribution_backend() { return "threads"; }
#endif

// The threaded backend: OpenMP's dynamic schedule is the work queue.
DistributionReport distribute_chunks_threaded(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                              const ChunkCommit& commit, const DistributionOptions& options) {
  DistributionReport report;
  const int threads = options.threads > 0 ? static_cast<int>(options.threads) : omp_get_max_threads();
  report.threads = static_cast<unsigned>(threads);
  std::mutex commit_lock;
  std::exception_ptr failure;
  const auto n = static_cast<long>(pending.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    {
      std::lock_guard<std::mutex> lock(commit_lock);
      if (failure) continue;
    }
    try {
      const std::size_t chunk = pending[static_cast<std::size_t>(i)];
      std::string bytes = compute(chunk);
      std::lock_guard<std::mutex> lock(commit_lock);
      if (!failure) {
        commit(chunk, bytes);
        ++report.chunks_computed;
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(commit_lock);
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return report;
}

DistributionReport distribute_chunks(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                     const ChunkCommit& commit, const DistributionOptions& options) {
#ifdef QWELL_WITH_MPI
  if (mpi_job()) return distribute_chunks_mpi(pending, compute, commit, options);
#endif
  return distribute_chunks_threaded(pending, compute, commit, options);
}

}  // namespace qwell::atlas
