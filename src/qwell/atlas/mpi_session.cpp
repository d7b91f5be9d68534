#include "qwell/atlas/mpi_session.hpp"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "qwell/atlas/chunk_distribution.hpp"

namespace qwell::atlas::mpi {

namespace {

std::mutex state_lock;
std::vector<bool> gone;      // manager: ranks that have left
std::uint64_t rounds = 0;

// Sleeps a little longer each time nothing happened: microseconds, never a spin.
class Backoff {
 public:
  void pause() {
    std::this_thread::sleep_for(std::chrono::microseconds(delay_));
    delay_ = delay_ < 200 ? delay_ * 2 : 200;
  }

 private:
  long delay_ = 2;
};

constexpr std::size_t kHeader = 1 + 4 + 8;

std::string encode(const Message& m) {
  std::string bytes(kHeader, '\0');
  bytes[0] = static_cast<char>(m.kind);
  std::memcpy(bytes.data() + 1, &m.threads, 4);
  std::memcpy(bytes.data() + 5, &m.chunk, 8);
  bytes += m.payload;
  return bytes;
}

Message decode(const std::string& bytes) {
  if (bytes.size() < kHeader) throw std::runtime_error("MPI: malformed message (" + std::to_string(bytes.size()) + " bytes)");
  Message m;
  m.kind = static_cast<Kind>(bytes[0]);
  std::memcpy(&m.threads, bytes.data() + 1, 4);
  std::memcpy(&m.chunk, bytes.data() + 5, 8);
  m.payload = bytes.substr(kHeader);
  return m;
}

void wait_for(MPI_Request& request) {
  Backoff backoff;
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    backoff.pause();
  }
}

Message receive_probed(MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return decode(bytes);
}

// The exit protocol (see the header), run once by atexit after MPI_Init.
void finish_job() {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank != 0) {
    send(0, kByeTag, Message{Kind::bye, 0, 0, {}});
  } else {
    Backoff backoff;
    for (;;) {
      bool all_gone = true;
      for (int r = 1; r < size; ++r) all_gone = all_gone && rank_gone(r);
      if (all_gone) break;
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) {
        backoff.pause();
        continue;
      }
      backoff = Backoff{};
      const Message m = receive_probed(status);
      if (status.MPI_TAG == kByeTag)
        mark_rank_gone(status.MPI_SOURCE);
      else  // a worker in a round the manager never entered: nothing for it
        send(status.MPI_SOURCE, status.MPI_TAG, Message{Kind::no_more, 0, 0, {}});
    }
  }
  MPI_Finalize();
}

Job start_job() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  Job j;
  MPI_Comm_rank(MPI_COMM_WORLD, &j.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &j.size);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Abort(MPI_COMM_WORLD, 3);  // not reached with Debian's OpenMPI (it provides MULTIPLE)
  }
  {
    std::lock_guard<std::mutex> lock(state_lock);
    gone.assign(static_cast<std::size_t>(j.size), false);
  }
  std::atexit(finish_job);
  return j;
}

}  // namespace

bool launched_with_ranks() {
  return launcher_ranks() > 1;
}

const Job& job() {
  static const Job j = start_job();
  return j;
}

int round_tag(std::uint64_t round) { return 2 + static_cast<int>(round % 30000); }  // MPI_TAG_UB >= 32767

std::uint64_t next_round() {
  std::lock_guard<std::mutex> lock(state_lock);
  return ++rounds;
}

void send(int destination, int tag, const Message& message) {
  const std::string bytes = encode(message);
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("MPI: a chunk's bytes exceed 2 GiB (" + std::to_string(bytes.size()) + ")");
  MPI_Request request;
  MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag, MPI_COMM_WORLD, &request);
  wait_for(request);
}

std::optional<std::pair<int, Message>> try_receive(int tag) {
  int waiting = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &waiting, &status);
  if (!waiting) return std::nullopt;
  const int source = status.MPI_SOURCE;
  return std::make_pair(source, receive_probed(status));
}

Message receive(int source, int tag) {
  Backoff backoff;
  for (;;) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &waiting, &status);
    if (waiting) return receive_probed(status);
    backoff.pause();
  }
}

bool rank_gone(int rank) {
  std::lock_guard<std::mutex> lock(state_lock);
  return gone.at(static_cast<std::size_t>(rank));
}

void mark_rank_gone(int rank) {
  std::lock_guard<std::mutex> lock(state_lock);
  gone.at(static_cast<std::size_t>(rank)) = true;
}

}  // namespace qwell::atlas::mpi
