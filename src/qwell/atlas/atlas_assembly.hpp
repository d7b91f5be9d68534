// The atlas's output files, assembled from its chunk files in chunk order (so
// the bytes do not depend on the order chunks finished in):
//   escape.csv      per grid point and horizon T_i: escape before T_i from rest.
//                   One reference run to the largest horizon T_n decides every
//                   T_i: escaped before T_i iff the run escaped at t_escape < T_i.
//                   A run that is unresolved at T_n is unresolved at every T_i,
//                   and a verdict whose T_i lies within t_escape's agreed digits
//                   is unresolved too (never guessed);
//   first_beat.csv  per grid point: the first-beat maximal energy of the same
//                   run, xi_tilde(Omega, f) of Eq. (28), their ratio and its
//                   distance from 1;
//   ensemble.csv    per grid point: P(escape before the ensemble T) over the
//                   phase samples with its Wilson 95 % interval, escape-time
//                   quantiles, counts by class (phase_ensemble.hpp);
//   ensemble_samples.csv  the samples themselves (phi, verdict, t_escape, class);
//   lines.csv       every run of the lines layer (Omega, level, f, verdict);
//   lines_summary.csv  per line and level: alternations, escape intervals and
//                   the box-counting dimension fit (escape_set_lines.hpp).
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "qwell/atlas/atlas_grid.hpp"

namespace qwell::atlas {

using ChunkReader = std::function<std::string(const ChunkId&)>;

// The rows chunk `c` holds: a grid column, one point's samples, one line level.
std::size_t chunk_rows(const AtlasSpec& spec, const ChunkId& c);
// Why the bytes of a chunk file are not a complete chunk `c` ("" when they
// are): empty, cut off mid-line, a wrong header, a malformed row or missing
// rows. A resumed run recomputes such a chunk (a killed run never leaves one;
// a disk or a person can).
std::string chunk_problem(const AtlasSpec& spec, const ChunkId& c, const std::string& bytes);

// (file name, content) for every output file of the spec, in a fixed order.
std::vector<std::pair<std::string, std::string>> assemble_atlas(const AtlasSpec& spec, const ChunkReader& read);

// Counts over every run of every chunk, for the command's exit code.
struct AtlasTally {
  long runs = 0, unresolved_runs = 0;
};
AtlasTally tally_atlas(const AtlasSpec& spec, const ChunkReader& read);

}  // namespace qwell::atlas
