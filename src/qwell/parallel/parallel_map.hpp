// The one parallel loop of the commands that run independent points
// (escape-scan, response): OpenMP threads take the indices one at a time
// (a dynamic schedule: points cost very different times), and each result is
// kept at its own index, so the output is in the input's order whatever the
// thread count. The atlas distributes chunks by its own queue
// (atlas/chunk_distribution.hpp: threads or MPI ranks, resumable).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace qwell {

// Calls work(i) for every i in [0, n) on `threads` threads (at least one).
// After each call, on_done(calls finished so far) runs under a lock (for
// progress). Every index is run even when some throw; afterwards the
// exception of the lowest index that threw is rethrown (the same whatever the
// thread count).
void parallel_for_index(long n, int threads, const std::function<void(long)>& work,
                        const std::function<void(long)>& on_done = {});

// out[i] = f(i) for i in [0, n), by parallel_for_index. T default-constructible.
template <class T, class F>
std::vector<T> parallel_map(long n, int threads, const F& f, const std::function<void(long)>& on_done = {}) {
  std::vector<T> out(static_cast<std::size_t>(n));
  parallel_for_index(
      n, threads, [&](long i) { out[static_cast<std::size_t>(i)] = f(i); }, on_done);
  return out;
}

}  // namespace qwell
