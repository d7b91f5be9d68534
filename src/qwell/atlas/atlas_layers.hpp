// The atlas's chunks computed (atlas_grid.hpp gives the layout): a pure
// function of the spec and the serially prepared analysis, so that the same
// chunk gives the same bytes on any thread, MPI rank or run.
//
// Chunk files are CSV with a header line. Escape chunks hold one reference
// run per grid point of their Omega column, to the largest horizon; the
// verdicts before the smaller horizons and the first-beat layer are derived
// from these rows at assembly (atlas_assembly.hpp). Ensemble chunks hold one
// reference run per phase sample (phase_ensemble.hpp) of one grid point, to
// the ensemble horizon; lines chunks one reference run per point that a level
// adds to a line (escape_set_lines.hpp), to the line horizon. All runs start
// from rest with the forcing f cos(Omega t + phi) of Eq. (2).
#pragma once

#include <string>
#include <vector>

#include "qwell/atlas/atlas_grid.hpp"
#include "qwell/atlas/escape_set_lines.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::atlas {

// The analysis of Secs. 4-5 at one grid point, prepared serially (it uses the
// constants cache, which is not for worker threads): xi_tilde of Eq. (28) and
// f_esc to 10 digits (certified, printed), the mechanism, and the LPT's
// first-beat duration (an estimate) where the first-beat maximal energy is read.
struct PointAnalysis {
  std::string xi_tilde, f_esc, mechanism;
  double first_beat_end = -1;
};

struct AtlasInputs {
  AtlasSpec spec;
  std::vector<PointAnalysis> analysis;  // one per grid point, in point order
};

// Line `line` of the spec's lines layer (finest level spec.lines.levels).
LineSpec line_spec(const AtlasSpec& spec, std::size_t line);

// The CSV header of a layer's chunk files.
std::vector<std::string> chunk_fields(Layer layer);

// One chunk's file content. Thread-safe (each run sets its own precision).
std::string compute_chunk(const AtlasInputs& inputs, const ChunkId& chunk);

// Splits a line of an atlas file (written with csv_line; no atlas cell holds a comma).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace qwell::atlas
