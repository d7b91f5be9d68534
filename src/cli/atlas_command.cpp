#include "atlas_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <filesystem>
#include <optional>
#include <tuple>

#include "common.hpp"
#include "escape_command.hpp"
#include "escape_scan_command.hpp"
#include "qwell/atlas/atlas_assembly.hpp"
#include "qwell/atlas/atlas_layers.hpp"
#include "qwell/atlas/atlas_manifest.hpp"
#include "qwell/atlas/chunk_distribution.hpp"
#include "qwell/atlas/chunk_store.hpp"
#include "qwell/tables/escape_report_text.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::cli {

namespace {

// "C:D": two positive decimals, C < D.
std::pair<ExactDecimal, ExactDecimal> parse_range(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  const std::string expected = option + ": expected C:D with 0 < C < D, e.g. 0.15:0.3, got '" + text + "'";
  if (colon == std::string::npos) throw UsageError(expected);
  const auto a = ExactDecimal::parse(text.substr(0, colon)), b = ExactDecimal::parse(text.substr(colon + 1));
  if (!a || !b || a->negative() || a->is_zero() || a->compare_exact(*b) >= 0) throw UsageError(expected);
  return {*a, *b};
}

atlas::AtlasSpec parse_spec(const AtlasOptions& o) {
  atlas::AtlasSpec s;
  s.Omega_text = o.Omega;
  s.f_text = o.f;
  s.Omegas = parse_grid(o.Omega, "--Omega");
  s.fs = parse_grid(o.f, "--f");
  if (o.T.empty()) throw UsageError("--T: expected the horizons, e.g. --T 100,300");
  std::string error;
  s.horizons = atlas::parse_horizons(o.T, error);
  if (s.horizons.empty()) throw UsageError("--T: " + error);
  for (const ExactDecimal& T : s.horizons) parse_horizon(T.text(), "--T");
  s.max_digits = parse_max_digits(o.max_digits, "--max-digits");
  s.ensemble = parse_whole_number(o.ensemble, "--ensemble", 0, 1000000);
  // Options of a layer that is not asked for would be ignored: refused instead.
  for (const auto& [given, option] : {std::pair{&o.seed, "--seed"}, std::pair{&o.ensemble_T, "--ensemble-T"}})
    if (s.ensemble == 0 && !given->empty())
      throw UsageError(std::string(option) + ": an option of the ensemble layer, which needs --ensemble N (N >= 1)");
  for (const auto& [given, option] :
       {std::pair{&o.line_f, "--line-f"}, std::pair{&o.line_levels, "--line-levels"}, std::pair{&o.line_T, "--line-T"}})
    if (o.lines.empty() && !given->empty())
      throw UsageError(std::string(option) + ": an option of the lines layer, which needs --lines Omega1[,Omega2,...]");
  s.seed = o.seed.empty() ? 1 : static_cast<std::uint64_t>(parse_whole_number(o.seed, "--seed", 0, 999999999999999999L));
  s.ensemble_T = o.ensemble_T.empty() ? s.horizons.front() : parse_horizon(o.ensemble_T, "--ensemble-T");
  if (!o.lines.empty()) {
    std::string lines_error;
    s.lines.Omegas = atlas::parse_horizons(o.lines, lines_error);
    if (s.lines.Omegas.empty()) throw UsageError("--lines: expected increasing Omega values such as 1.1,1.15, got '" + o.lines + "'");
    if (o.line_f.empty()) {
      s.lines.f_lo = s.fs.front();
      s.lines.f_hi = s.fs.back();
      if (s.lines.f_lo.compare_exact(s.lines.f_hi) == 0) throw UsageError("--line-f: needed when --f is a single value");
    } else {
      std::tie(s.lines.f_lo, s.lines.f_hi) = parse_range(o.line_f, "--line-f");
    }
    s.lines.levels = o.line_levels.empty() ? 6 : static_cast<int>(parse_whole_number(o.line_levels, "--line-levels", 0, 20));
    s.lines.T = o.line_T.empty() ? s.largest_horizon() : parse_horizon(o.line_T, "--line-T");
  }
  return s;
}

}  // namespace

void setup_atlas(CLI::App& app, AtlasOptions& o) {
  refuse_empty(app.add_option("--Omega", o.Omega, "frequencies A:B:N (default 0.8:1.6:9)"));
  refuse_empty(app.add_option("--f", o.f, "amplitudes C:D:M (default 0.05:0.4:8)"));
  refuse_empty(app.add_option("--T", o.T, "horizons T1[,T2,...], increasing (one run per point to the largest)")->required());
  refuse_empty(app.add_option("--ensemble", o.ensemble, "phase-ensemble samples per grid point (default 0: no ensemble layer)"));
  refuse_empty(app.add_option("--seed", o.seed, "seed of the ensemble phases (default 1)"));
  refuse_empty(app.add_option("--ensemble-T", o.ensemble_T, "horizon of the ensemble runs (default: the smallest --T)"));
  refuse_empty(app.add_option("--lines", o.lines, "Omega1[,Omega2,...]: lines of fixed Omega refined in f"));
  refuse_empty(app.add_option("--line-f", o.line_f, "C:D: the f range of the lines (default: the --f range)"));
  refuse_empty(app.add_option("--line-levels", o.line_levels, "finest refinement level of each line: 2^K + 1 points (default 6)"));
  refuse_empty(app.add_option("--line-T", o.line_T, "horizon of the line runs (default: the largest --T)"));
  refuse_empty(app.add_option("--out", o.out, "the atlas folder (manifest, chunks, layer CSVs)")->required());
  app.add_flag("--resume", o.resume, "continue the run in --out (its manifest must match)");
  app.add_flag("--quiet", o.quiet, "no progress on stderr");
  refuse_empty(app.add_option("--threads", o.threads, "computing threads per process (default: OpenMP's default)"));
  refuse_empty(app.add_option("--max-digits", o.max_digits, "reference mode: digit budget of the higher run (default 400)"));
}

namespace {
int run_atlas_refusing(const AtlasOptions& o);
}  // namespace

int run_atlas(const AtlasOptions& o) {
  try {
    return run_atlas_refusing(o);
  } catch (const atlas::StoreRefused& e) {  // the folder, or a file in it, is unusable input
    throw UsageError(e.what());
  }
}

namespace {

int run_atlas_refusing(const AtlasOptions& o) {
  // A binary without the MPI backend started as several ranks would have each rank compute the whole atlas
  // and write the same folder at once: refused before any work.
  if (atlas::distribution_backend() == "threads" && atlas::launcher_ranks() > 1)
    throw UsageError(fmt::format("atlas: started as one of {} MPI ranks, but this qwell has no MPI backend; run the "
                                 "program of a -DQWELL_MPI=ON build (build/mpi/qwell) under mpirun, or run this one "
                                 "alone (it uses threads)",
                                 atlas::launcher_ranks()));
  // Every process (MPI rank) parses the same command line and prepares the same inputs.
  atlas::AtlasInputs inputs;
  inputs.spec = parse_spec(o);
  const atlas::AtlasSpec& spec = inputs.spec;
  atlas::DistributionOptions distribution;
  distribution.threads = static_cast<unsigned>(parse_threads(o.threads, 0));  // 0: OpenMP's default
  // The folder is checked (and a fresh one created with its manifest) before any work.
  std::optional<atlas::ChunkStore> store;
  if (atlas::is_manager_process()) {
    if (o.out.empty()) throw UsageError("--out: expected a folder");
    store.emplace(std::filesystem::path(o.out), atlas::atlas_manifest(spec, kQwellVersion), o.resume);
  }
  {
    // Serially: which thread fills the constants cache must not depend on scheduling.
    for (const auto& Omega : spec.Omegas)
      for (const auto& f : spec.fs) {
        const EscapeAnalysis a = escape_analysis(Omega, f);
        const EscapeAnalysisText text = escape_analysis_text(a);
        inputs.analysis.push_back({text.xi_tilde, text.f_esc, text.mechanism, a.first_beat_end});
      }
  }
  const auto chunks = atlas::atlas_chunks(spec);
  const atlas::ChunkCompute compute = [&](std::size_t i) { return atlas::compute_chunk(inputs, chunks.at(i)); };

  if (!atlas::is_manager_process()) {  // a worker: compute what the manager hands out, silently
    atlas::distribute_chunks({}, compute, [](std::size_t, const std::string&) {}, distribution);
    return kExitOk;
  }

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const std::string name = atlas::chunk_name(chunks[i]);
    if (!store->has(name)) {
      pending.push_back(i);
      continue;
    }
    // A chunk a disk or a person damaged (a killed run never leaves one): recomputed, and said so;
    // something other than a file in its place is not ours to remove.
    const std::filesystem::path path = store->chunk_path(name);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(std::filesystem::status(path, ec)))
      throw UsageError("--resume: " + path.string() + " is not a chunk file (a folder or another entry is in its place); "
                       "remove it to have the chunk recomputed");
    const std::string problem = atlas::chunk_problem(spec, chunks[i], store->read(name));
    if (problem.empty()) continue;
    std::cerr << "atlas: chunk file " << path.string() << " is " << problem << "; recomputing the chunk\n";
    pending.push_back(i);
  }
  // Under MPI the workers wait in distribute_chunks: call it even with nothing to do, so they are released.

  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0;
  const atlas::ChunkCommit commit = [&](std::size_t i, const std::string& bytes) {
    store->commit(atlas::chunk_name(chunks[i]), bytes);
    ++done;
    if (progress) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cerr << fmt::format("\r{}/{} chunks ({} done before), {:.0f} s   ", done, pending.size(),
                               chunks.size() - pending.size(), seconds)
                << std::flush;
    }
  };
  atlas::distribute_chunks(pending, compute, commit, distribution);
  if (progress) std::cerr << "\n";

  const atlas::ChunkReader read = [&](const atlas::ChunkId& c) { return store->read(atlas::chunk_name(c)); };
  for (const auto& [name, content] : atlas::assemble_atlas(spec, read)) store->write_output(name, content);
  const atlas::AtlasTally tally = atlas::tally_atlas(spec, read);
  if (!o.quiet)
    std::cerr << fmt::format("atlas: {} runs, {} unresolved; {} chunks computed now, {} resumed; {}\n", tally.runs,
                             tally.unresolved_runs, pending.size(), chunks.size() - pending.size(), o.out);
  return tally.unresolved_runs == 0 ? kExitOk : kExitCheckFailed;
}

}  // namespace

}  // namespace qwell::cli
