// The escape atlas's specification (issue 14) and its chunk layout.
//
// A grid over (Omega, f) (Omega outer, f inner: point index = i_Omega * |f| + i_f),
// a set of horizons T_1 < ... < T_n, an optional phase ensemble per grid point
// and optional lines of fixed Omega refined level by level. The work is cut
// into chunks, each computed by a pure function of the spec (atlas_layers.hpp)
// and committed as one file (chunk_store.hpp):
//   escape   - one chunk per Omega column: one reference run per point to T_n
//              (it gives the verdict before every T_i, and the first-beat
//              maximal energy: the first_beat layer shares these runs);
//   ensemble - one chunk per grid point: its phase ensemble;
//   lines    - one chunk per (line, level), levels 0 .. finest.
// The chunk list is a function of the spec alone, in a fixed order, so every
// MPI rank builds the same list.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "qwell/precision/exact_decimal.hpp"

namespace qwell::atlas {

struct AtlasLines {
  std::vector<ExactDecimal> Omegas;  // empty: no lines layer
  ExactDecimal f_lo = *ExactDecimal::parse("0.05"), f_hi = *ExactDecimal::parse("0.4");
  int levels = 0;                    // the finest level: levels 0 .. levels of line_level_points
  ExactDecimal T = *ExactDecimal::parse("100");
};

struct AtlasSpec {
  std::string Omega_text, f_text;       // as typed (A:B:N), for the manifest
  std::vector<ExactDecimal> Omegas, fs;  // the grid
  std::vector<ExactDecimal> horizons;    // strictly increasing
  long ensemble = 0;                     // samples per grid point (0: no ensemble layer)
  std::uint64_t seed = 1;
  ExactDecimal ensemble_T = *ExactDecimal::parse("100");
  AtlasLines lines;
  double tolerance = 1e-10;              // reference mode (reference_run.hpp)
  std::string tolerance_text = "1e-10";
  long max_digits = 400;

  std::size_t points() const { return Omegas.size() * fs.size(); }
  const ExactDecimal& largest_horizon() const { return horizons.back(); }
};

enum class Layer { escape, ensemble, lines };
std::string layer_name(Layer layer);  // "escape", "ensemble", "lines"

struct ChunkId {
  Layer layer = Layer::escape;
  std::size_t index = 0;  // within its layer
};

// Every chunk of the spec: escape chunks (one per Omega), then ensemble chunks
// (one per grid point, when ensemble > 0), then lines chunks (line-major,
// level inner, when lines are requested).
std::vector<ChunkId> atlas_chunks(const AtlasSpec& spec);

// The layers present, in the order of atlas_chunks.
std::vector<Layer> atlas_layers(const AtlasSpec& spec);

// "escape-00003": the chunk's file stem; the same on every run and machine.
std::string chunk_name(const ChunkId& chunk);

// Parses "1e-10"-style horizon lists "100,300": strictly increasing positive
// decimals. Returns an empty vector with `error` set when malformed.
std::vector<ExactDecimal> parse_horizons(const std::string& text, std::string& error);

}  // namespace qwell::atlas
