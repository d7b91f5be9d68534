// The commands' one parallel loop (parallel/parallel_map.hpp): each result at
// its own index whatever the thread count, every index run once, the work
// really spread over threads, and the same exception (the lowest index's)
// whatever the thread count. Expectations are computed here serially.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "qwell/parallel/parallel_map.hpp"

namespace {
// A value of i with uneven cost (so that a dynamic schedule finishes indices out of order).
long work_value(long i) {
  long x = i;
  for (long k = 0; k < (i % 7) * 20000; ++k) x = (x * 1103515245 + 12345) % 2147483648L;
  return x;
}
}  // namespace

TEST(ParallelMap, ResultsKeepTheInputOrderWhateverTheThreadCount) {
  const long n = 200;
  std::vector<long> expected(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) expected[static_cast<std::size_t>(i)] = work_value(i);
  for (int threads : {1, 2, 3, 8})
    EXPECT_EQ(qwell::parallel_map<long>(n, threads, work_value), expected) << threads << " threads";
}

TEST(ParallelMap, EveryIndexRunsOnceAndProgressCountsEachCall) {
  const long n = 97;
  std::vector<std::atomic<int>> calls(static_cast<std::size_t>(n));
  std::vector<long> progress;  // on_done runs under a lock
  qwell::parallel_for_index(
      n, 4, [&](long i) { ++calls[static_cast<std::size_t>(i)]; }, [&](long done) { progress.push_back(done); });
  for (long i = 0; i < n; ++i) EXPECT_EQ(calls[static_cast<std::size_t>(i)].load(), 1) << i;
  std::vector<long> one_to_n(static_cast<std::size_t>(n));
  std::iota(one_to_n.begin(), one_to_n.end(), 1L);
  std::sort(progress.begin(), progress.end());
  EXPECT_EQ(progress, one_to_n);
  qwell::parallel_for_index(0, 4, [](long) { FAIL() << "no index to run"; });
}

TEST(ParallelMap, TwoThreadsRunTwoIndicesAtOnce) {
  // Indices 0 and 1 each wait for the other to have started: only a loop
  // that runs them at the same time sees both (the wait is bounded, so a
  // serial loop fails instead of hanging).
  std::atomic<int> started{0};
  std::atomic<bool> met{true};
  qwell::parallel_for_index(2, 2, [&](long) {
    ++started;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (started.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    if (started.load() < 2) met = false;
  });
  EXPECT_TRUE(met.load());
}

TEST(ParallelMap, TheLowestFailingIndexIsRethrownAfterEveryIndexRan) {
  for (int threads : {1, 2, 5}) {
    std::atomic<long> ran{0};
    try {
      qwell::parallel_for_index(60, threads, [&](long i) {
        ++ran;
        if (i == 41 || i == 17 || i == 55) throw std::runtime_error("index " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "index 17") << threads << " threads";
    }
    EXPECT_EQ(ran.load(), 60) << threads << " threads";
  }
}
