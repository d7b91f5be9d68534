// The threaded backend (target qwell_atlas). The entry points distribute_chunks,
// is_manager_process and distribution_backend are in chunk_distribution_threads.cpp
// (qwell_atlas_threads, in qwell::qwell) or chunk_distribution_mpi.cpp (qwell_atlas_mpi):
// an executable links one of the two.
#include "qwell/atlas/chunk_distribution.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <mutex>

namespace qwell::atlas {

long launcher_ranks() {
  long ranks = 1;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) ranks = std::max(ranks, std::strtol(value, nullptr, 10));
  return ranks;
}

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

}  // namespace qwell::atlas
