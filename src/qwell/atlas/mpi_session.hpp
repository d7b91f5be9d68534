// The MPI job this process belongs to, and the messages of the manager-worker
// protocol (mpi_manager_worker.cpp). Compiled only with -DQWELL_MPI=ON; this
// header does not include <mpi.h>, so nothing outside the two mpi_*.cpp files
// (and no installed header) depends on MPI.
//
// Lifecycle: MPI is initialised on the first call of job() (lazily: a binary
// that never distributes work never touches MPI) at MPI_THREAD_SERIALIZED, and
// finalised once at exit. At exit a worker tells the manager it leaves (bye);
// the manager answers every request still arriving with "no more work" until
// every worker has left, then finalises. So a manager that stops early (bad
// input it alone detected) releases the workers instead of hanging them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace qwell::atlas::mpi {

// True when a launcher (OpenMPI's mpirun, or a PMI launcher) started this process
// as one of more than one rank. Read from the environment; does not initialise MPI.
bool launched_with_ranks();

struct Job {
  int rank = 0;
  int size = 1;
};
// Initialises MPI on the first call (thread-safe). Throws if MPI cannot give
// MPI_THREAD_SERIALIZED (compute threads on a worker take turns at messaging).
const Job& job();

enum class Kind : std::uint8_t {
  request = 1,  // worker -> manager: give me a chunk (first message of a thread)
  result = 2,   // worker -> manager: chunk's bytes, and give me the next one
  error = 3,    // worker -> manager: compute threw (payload: the message)
  assign = 4,   // manager -> worker: compute `chunk`
  no_more = 5,  // manager -> worker: this thread is done for this round
  bye = 6,      // worker -> manager, at exit: this rank has left
};
struct Message {
  Kind kind = Kind::request;
  std::uint32_t threads = 0;  // the sender's compute threads (worker -> manager)
  std::uint64_t chunk = 0;
  std::string payload;
};

// Tags: one per distribute_chunks round, so that a worker already in the next
// round (a second layer) is not read as part of this one.
inline constexpr int kByeTag = 1;
int round_tag(std::uint64_t round);
// The calls of distribute_chunks made so far by this process, counting this one.
std::uint64_t next_round();

// Transport. Waiting sleeps between polls (OpenMPI's blocking calls spin a core,
// which on a machine with as many ranks as cores would take it from the compute).
void send(int destination, int tag, const Message& message);
// A message with this tag from any rank, if one has arrived: (source, message).
std::optional<std::pair<int, Message>> try_receive(int tag);
Message receive(int source, int tag);

// Manager side: ranks that have said bye (left the job).
bool rank_gone(int rank);
void mark_rank_gone(int rank);

}  // namespace qwell::atlas::mpi
