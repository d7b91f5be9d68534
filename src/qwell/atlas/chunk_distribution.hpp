// Work distribution for sweeps whose cost per chunk varies by 1000x (an early
// escape against a converged T = 2000 run): a dynamic queue of chunk indices,
// handed out one at a time, never static blocks.
//
// Guarantee: a chunk's bytes come from `compute` alone, which must be pure (the
// same bytes on any thread, rank or run); `commit` is called on the manager
// process only, one call at a time, once per pending chunk, in completion order.
// So what the caller writes does not depend on the number of threads or ranks.
//
// Backends: threads (OpenMP) always; MPI ranks when the binary links the MPI
// backend (target qwell_atlas_mpi, -DQWELL_MPI=ON: build/mpi/qwell) and is started
// under mpirun with more than one rank (manager-worker, mpi_manager_worker.hpp).
// Without mpirun (or with one rank) such a binary uses the threads and never
// initialises MPI. The entry points below are defined by the backend target an
// executable links: qwell_atlas_threads (part of qwell::qwell) or qwell_atlas_mpi.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace qwell::atlas {

using ChunkCompute = std::function<std::string(std::size_t chunk)>;
using ChunkCommit = std::function<void(std::size_t chunk, const std::string& bytes)>;

struct DistributionOptions {
  unsigned threads = 0;  // per process; 0: all the cores OpenMP sees
};

struct DistributionReport {
  bool manager = true;   // this process commits and writes output
  int ranks = 1;         // MPI processes taking part (1 without MPI)
  unsigned threads = 1;  // computing threads per process
  std::size_t chunks_computed = 0;   // by the whole job
  double manager_overhead_seconds = 0;  // the manager's time spent dispatching, not computing or committing
                                        // (MPI: the manager thread's CPU seconds, idle polls included)
  // MPI manager only: the part of manager_overhead_seconds spent on messages (CPU
  // seconds; the rest is idle polling), and how many it handled.
  double manager_message_seconds = 0;
  std::size_t manager_messages = 0;
  // MPI workers only: this process's compute threads' wall time between handing in
  // a chunk and receiving the next (round trips to the manager; the first request,
  // which also waits for the manager to start, not counted), summed over threads.
  double wait_seconds = 0;
};

// How many processes a launcher (mpirun: OpenMPI's OMPI_COMM_WORLD_SIZE,
// MPICH's and Slurm's PMI_SIZE) started this one among; 1 outside a launcher.
// Read from the environment, so it needs no MPI: the threads backend uses it
// to refuse running as one of several ranks.
long launcher_ranks();
// True on the process that must write output: the only process, or MPI rank 0.
// Safe to call before distribute_chunks (workers use it to stay silent).
bool is_manager_process();

// "threads" or "mpi": the backend distribute_chunks uses in this process.
std::string distribution_backend();

// Computes every chunk in `pending` (read on the manager only; workers take
// indices from it) and commits each on the manager. Collective under MPI:
// every rank calls it, with the same compute. An exception from compute or
// commit ends the job with that exception on the manager.
// Every rank must call it the same number of times (one call per layer, say);
// a manager that exits early (bad input found on the manager only) releases the
// workers at exit, so they return with nothing computed.
DistributionReport distribute_chunks(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                     const ChunkCommit& commit, const DistributionOptions& options = {});

// The threaded backend alone (what distribute_chunks uses without MPI).
DistributionReport distribute_chunks_threaded(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                              const ChunkCommit& commit, const DistributionOptions& options = {});

}  // namespace qwell::atlas
