// A pure compute over chunks of deliberately uneven cost (1 to ~1000 units),
// distributed by distribute_chunks and assembled in index order: the bytes must
// not depend on the backend, the thread count or the rank count. Run by
// tests/mpi_distribution.sh (under mpirun and without) and bench/atlas_scaling.sh.
//
// Every rank runs the same command line, as `qwell atlas` does; only the
// manager writes --out and prints the report (workers print theirs with --report).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "qwell/atlas/chunk_distribution.hpp"

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Cost in units: one chunk in 25 is 1000x a light one (an early escape against a
// converged T = 2000 run), the others 1 to 8 units.
std::uint64_t units_of(std::size_t chunk) {
  const std::uint64_t h = splitmix(chunk);
  return h % 25 == 0 ? 1000 : 1 + h % 8;
}

std::string compute_chunk(std::size_t chunk, std::uint64_t iterations_per_unit) {
  const std::uint64_t units = units_of(chunk);
  std::string bytes;
  std::uint64_t state = chunk;
  for (std::uint64_t u = 0; u < units; ++u) {
    for (std::uint64_t i = 0; i < iterations_per_unit; ++i) state = splitmix(state);
    if (u < 64) bytes += fmt::format("{},{},{:016x}\n", chunk, u, state);
  }
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"distribute_chunks probe"};
  std::size_t chunks = 200;
  std::uint64_t iterations = 2000;
  unsigned threads = 0;
  long fail_chunk = -1;
  bool fail_on_worker = false, report_workers = false, manager_exits_early = false;
  long kill_worker_at = -1;
  int rounds = 1;
  std::string out;
  app.add_option("--chunks", chunks, "number of chunks");
  app.add_option("--iterations", iterations, "hash iterations per cost unit (a light chunk is 1-8 units)");
  app.add_option("--threads", threads, "compute threads per process (0: OpenMP's default)");
  app.add_option("--rounds", rounds, "distribute_chunks calls (a second layer, say); each writes its section");
  app.add_option("--fail-chunk", fail_chunk, "compute throws on this chunk (any rank)");
  app.add_flag("--fail-on-worker", fail_on_worker, "compute throws on every chunk computed on a worker rank");
  app.add_option("--kill-worker-at", kill_worker_at, "a worker rank kills itself (SIGKILL) at its first chunk >= this");
  app.add_flag("--manager-exits-early", manager_exits_early, "the manager exits 2 before distributing (bad input)");
  app.add_flag("--report", report_workers, "workers print their report too");
  app.add_option("--out", out, "assembled bytes (manager only)")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    const bool manager = qwell::atlas::is_manager_process();
    if (manager && manager_exits_early) {
      std::cerr << "probe: --manager-exits-early: exiting 2 before distributing\n";
      return 2;
    }
    std::vector<std::string> slots;
    std::size_t commits = 0;
    std::string assembled;
    double manager_overhead = 0, message_seconds = 0;
    std::size_t messages = 0;
    const auto start = std::chrono::steady_clock::now();
    qwell::atlas::DistributionReport last;
    for (int round = 0; round < rounds; ++round) {
      std::vector<std::size_t> pending;
      for (std::size_t i = 0; i < chunks; ++i) pending.push_back(i);
      slots.assign(chunks, std::string());
      std::vector<int> seen(chunks, 0);
      const auto compute = [&](std::size_t chunk) {
        if (static_cast<long>(chunk) == fail_chunk) throw std::runtime_error(fmt::format("probe failure at chunk {}", chunk));
        if (!qwell::atlas::is_manager_process()) {
          if (fail_on_worker) throw std::runtime_error(fmt::format("probe failure on a worker at chunk {}", chunk));
          if (kill_worker_at >= 0 && static_cast<long>(chunk) >= kill_worker_at) std::raise(SIGKILL);
        }
        return compute_chunk(chunk, iterations + static_cast<std::uint64_t>(round));
      };
      const auto commit = [&](std::size_t chunk, const std::string& bytes) {
        ++seen.at(chunk);
        slots[chunk] = bytes;
        ++commits;
      };
      last = qwell::atlas::distribute_chunks(pending, compute, commit, {threads});
      manager_overhead += last.manager_overhead_seconds;
      message_seconds += last.manager_message_seconds;
      messages += last.manager_messages;
      if (manager) {
        for (std::size_t i = 0; i < chunks; ++i)
          if (seen[i] != 1) {
            std::cerr << fmt::format("probe: chunk {} committed {} times\n", i, seen[i]);
            return 1;
          }
        for (const auto& s : slots) assembled += s;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (manager) {
      std::ofstream file(out, std::ios::binary);
      file << assembled;
      if (!file) throw std::runtime_error("cannot write " + out);
    }
    if (manager || report_workers)
      std::cerr << fmt::format(
          "{{\"backend\":\"{}\",\"manager\":{},\"ranks\":{},\"threads\":{},\"chunks\":{},\"wall_seconds\":{:.6f},"
          "\"manager_overhead_seconds\":{:.6f},\"manager_message_seconds\":{:.6f},\"manager_messages\":{},"
          "\"wait_seconds\":{:.6f}}}\n",
          qwell::atlas::distribution_backend(), manager, last.ranks, last.threads, last.chunks_computed, wall,
          manager_overhead, message_seconds, messages, last.wait_seconds);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "probe: error: " << e.what() << "\n";
    return 3;
  }
}
