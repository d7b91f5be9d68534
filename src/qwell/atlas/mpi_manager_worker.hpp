// distribute_chunks over MPI ranks (-DQWELL_MPI=ON, more than one rank):
// manager-worker with a dynamic queue of chunk indices.
//
// Rank 0 is the manager: its main thread hands out chunk indices one at a time
// to worker threads on request and commits the bytes they return (so only rank
// 0 writes output); it also runs `threads` compute threads of its own that take
// from the same queue (a pure manager would waste one of two cores). The
// manager thread sleeps while nothing arrives, so it costs a core only while
// dispatching. Every other rank runs `threads` compute threads that take turns
// at messaging (MPI_THREAD_SERIALIZED): each hands in its chunk's bytes and
// receives the next index in one round trip.
//
// One index at a time suffices: a chunk here is a block of grid points (seconds
// of work), the round trip tens of microseconds.
//
// Failure: an exception from compute (on any rank) or commit stops the handing
// out; chunks already being computed finish (as with the threads), every thread
// is told there is no more work, and the manager rethrows: "chunk C on rank R:
// <message>" for a worker's exception (its type is not carried). A rank that
// dies (SIGKILL, a lost node) makes mpirun end the whole job; chunks committed
// before stay, and `--resume` continues.
#pragma once

#include "qwell/atlas/chunk_distribution.hpp"

namespace qwell::atlas {

DistributionReport distribute_chunks_mpi(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                         const ChunkCommit& commit, const DistributionOptions& options);

}  // namespace qwell::atlas
