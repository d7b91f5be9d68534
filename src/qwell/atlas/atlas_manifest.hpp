// DIR/manifest.json of an atlas run: everything that determines its bytes
// (grid, horizons, ensemble size and seed, lines, reference-mode settings,
// qwell version, layers, chunk counts). Written first; `--resume` continues a
// DIR only when its manifest is this one. No timestamps: the same spec gives
// the same manifest on every machine.
#pragma once

#include <string>

#include "qwell/atlas/atlas_grid.hpp"

namespace qwell::atlas {

// The manifest's text (JSON, two-space indent, keys in a fixed order, a final newline).
std::string atlas_manifest(const AtlasSpec& spec, const std::string& qwell_version);

// "" when the two manifests are the same; otherwise which top-level key
// differs and its two values (or that `existing` is not a manifest).
std::string manifest_difference(const std::string& existing, const std::string& wanted);

}  // namespace qwell::atlas
