#include "qwell/atlas/mpi_manager_worker.hpp"

#include <omp.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "qwell/atlas/mpi_session.hpp"

namespace qwell::atlas {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU time of the calling thread: what the manager thread takes from rank 0's
// compute threads, whatever the machine's load (wall time would count waiting
// for a core).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The manager's idle poll: at most 2 ms between looks, so a worker's request waits
// at most that long (an atlas chunk is seconds of work). Each look costs a wake-up:
// ~25 us of CPU measured in this project's VM, so ~1% of a core while idle. (MPI
// has no blocking receive that does not spin a core.) Workers do not ask ahead:
// with costs 1000x apart, a thread holding a second heavy chunk while the others
// go idle at the end costs a heavy chunk's time, far more than the round trips it
// hides (tried once, under load: with one chunk of look-ahead, 2 ranks took longer
// than 1 on the probe's 100 chunks, two of whose three heavy ones, 72 and 75, are
// near neighbours).
constexpr long kMaxIdleMicroseconds = 2000;

unsigned compute_threads(const DistributionOptions& options) {
  return options.threads > 0 ? options.threads : static_cast<unsigned>(omp_get_max_threads());
}

// The shared queue of one round on the manager: local threads and the manager
// thread (for remote workers) take indices from it.
class Queue {
 public:
  explicit Queue(const std::vector<std::size_t>& pending) : pending_(pending) {}
  // The next chunk, or nothing when the queue is empty or the round failed.
  bool take(std::size_t& chunk) {
    std::lock_guard<std::mutex> lock(lock_);
    if (failure_ || next_ >= pending_.size()) return false;
    chunk = pending_[next_++];
    return true;
  }
  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(lock_);
    if (!failure_) failure_ = e;
  }
  std::exception_ptr failure() {
    std::lock_guard<std::mutex> lock(lock_);
    return failure_;
  }

 private:
  const std::vector<std::size_t>& pending_;
  std::size_t next_ = 0;
  std::exception_ptr failure_;
  std::mutex lock_;
};

DistributionReport run_manager(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                               const ChunkCommit& commit, unsigned threads, int size, int tag) {
  DistributionReport report;
  report.ranks = size;
  report.threads = threads;
  Queue queue(pending);
  std::mutex commit_lock;
  std::atomic<std::size_t> committed{0};
  std::atomic<unsigned> local_done{0};
  unsigned local_threads = 0;  // as OpenMP gave them

  auto commit_once = [&](std::size_t chunk, const std::string& bytes) {
    std::lock_guard<std::mutex> lock(commit_lock);
    if (queue.failure()) return;
    try {
      commit(chunk, bytes);
      ++committed;
    } catch (...) {
      queue.fail(std::current_exception());
    }
  };

#pragma omp parallel num_threads(static_cast<int>(threads) + 1)
  {
    if (omp_get_thread_num() != 0) {
      std::size_t chunk = 0;
      while (queue.take(chunk)) {
        try {
          std::string bytes = compute(chunk);
          commit_once(chunk, bytes);
        } catch (...) {
          queue.fail(std::current_exception());
        }
      }
      ++local_done;
    } else {
      // The manager thread (the process's main thread: MPI calls stay on it).
      local_threads = static_cast<unsigned>(omp_get_num_threads() - 1);
      std::vector<long> threads_of(static_cast<std::size_t>(size), -1), finished(static_cast<std::size_t>(size), 0);
      std::vector<std::size_t> outstanding(static_cast<std::size_t>(size), 0);
      double committing = 0;
      const double cpu_at_start = thread_cpu_seconds();
      auto rank_finished = [&](int r) {
        const auto i = static_cast<std::size_t>(r);
        return mpi::rank_gone(r) || (threads_of[i] >= 0 && finished[i] == threads_of[i]);
      };
      long delay = 2;
      for (;;) {
        const double poll_started = thread_cpu_seconds();
        if (auto arrived = mpi::try_receive(tag)) {
          const auto [source, message] = std::move(*arrived);
          const auto s = static_cast<std::size_t>(source);
          threads_of[s] = message.threads;
          if (message.kind == mpi::Kind::result) {
            --outstanding[s];
            const double before_commit = thread_cpu_seconds();
            commit_once(message.chunk, message.payload);
            committing += thread_cpu_seconds() - before_commit;
          } else if (message.kind == mpi::Kind::error) {
            --outstanding[s];
            queue.fail(std::make_exception_ptr(std::runtime_error(
                "chunk " + std::to_string(message.chunk) + " on rank " + std::to_string(source) + ": " + message.payload)));
          }
          std::size_t chunk = 0;
          if (queue.take(chunk)) {
            ++outstanding[s];
            mpi::send(source, tag, mpi::Message{mpi::Kind::assign, 0, chunk, {}});
          } else {
            ++finished[s];
            mpi::send(source, tag, mpi::Message{mpi::Kind::no_more, 0, 0, {}});
          }
          report.manager_message_seconds += thread_cpu_seconds() - poll_started;
          ++report.manager_messages;
          delay = 2;
          continue;
        }
        if (auto bye = mpi::try_receive(mpi::kByeTag)) {
          const int source = bye->first;
          mpi::mark_rank_gone(source);
          if (outstanding[static_cast<std::size_t>(source)] > 0)
            queue.fail(std::make_exception_ptr(std::runtime_error(
                "rank " + std::to_string(source) + " left the job with a chunk unfinished")));
          continue;
        }
        bool done = local_done.load() == local_threads;
        for (int r = 1; r < size && done; ++r) done = rank_finished(r);
        if (done) break;
        std::this_thread::sleep_for(std::chrono::microseconds(delay));
        delay = std::min(2 * delay, kMaxIdleMicroseconds);
      }
      // Everything the manager thread did but commit: messages, the queue, idle polls.
      report.manager_overhead_seconds = thread_cpu_seconds() - cpu_at_start - committing;
      report.manager_message_seconds -= committing;
    }
  }
  report.chunks_computed = committed.load();
  if (auto failure = queue.failure()) std::rethrow_exception(failure);
  return report;
}

DistributionReport run_worker(const ChunkCompute& compute, unsigned threads, int size, int tag) {
  DistributionReport report;
  report.manager = false;
  report.ranks = size;
  report.threads = threads;
  std::mutex transport;  // MPI_THREAD_SERIALIZED: one thread messages at a time
  std::atomic<std::size_t> computed{0};
  double waited = 0;
#pragma omp parallel num_threads(static_cast<int>(threads)) reduction(+ : waited)
  {
    mpi::Message out{mpi::Kind::request, static_cast<std::uint32_t>(omp_get_num_threads()), 0, {}};
    for (bool first = true;; first = false) {
      mpi::Message in;
      {
        std::lock_guard<std::mutex> lock(transport);
        const auto start = Clock::now();
        mpi::send(0, tag, out);
        in = mpi::receive(0, tag);
        if (!first) waited += seconds_since(start);  // the first also waits for the manager to start
      }
      if (in.kind != mpi::Kind::assign) break;
      try {
        out.payload = compute(static_cast<std::size_t>(in.chunk));
        out.kind = mpi::Kind::result;
        ++computed;
      } catch (const std::exception& e) {
        out.kind = mpi::Kind::error;
        out.payload = e.what();
      } catch (...) {
        out.kind = mpi::Kind::error;
        out.payload = "unknown exception";
      }
      out.chunk = in.chunk;
    }
  }
  report.chunks_computed = computed.load();
  report.wait_seconds = waited;
  return report;
}

}  // namespace

DistributionReport distribute_chunks_mpi(const std::vector<std::size_t>& pending, const ChunkCompute& compute,
                                         const ChunkCommit& commit, const DistributionOptions& options) {
  const mpi::Job& job = mpi::job();
  const int tag = mpi::round_tag(mpi::next_round());
  const unsigned threads = compute_threads(options);
  return job.rank == 0 ? run_manager(pending, compute, commit, threads, job.size, tag)
                       : run_worker(compute, threads, job.size, tag);
}

}  // namespace qwell::atlas
