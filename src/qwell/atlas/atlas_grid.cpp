#include "qwell/atlas/atlas_grid.hpp"

#include <cstdio>

namespace qwell::atlas {

std::string layer_name(Layer layer) {
  switch (layer) {
    case Layer::escape: return "escape";
    case Layer::ensemble: return "ensemble";
    case Layer::lines: return "lines";
  }
  return "?";
}

std::vector<Layer> atlas_layers(const AtlasSpec& spec) {
  std::vector<Layer> layers{Layer::escape};
  if (spec.ensemble > 0) layers.push_back(Layer::ensemble);
  if (!spec.lines.Omegas.empty()) layers.push_back(Layer::lines);
  return layers;
}

std::vector<ChunkId> atlas_chunks(const AtlasSpec& spec) {
  std::vector<ChunkId> chunks;
  for (std::size_t i = 0; i < spec.Omegas.size(); ++i) chunks.push_back({Layer::escape, i});
  if (spec.ensemble > 0)
    for (std::size_t i = 0; i < spec.points(); ++i) chunks.push_back({Layer::ensemble, i});
  const auto per_line = static_cast<std::size_t>(spec.lines.levels) + 1;  // levels 0 .. levels
  if (!spec.lines.Omegas.empty())
    for (std::size_t i = 0; i < spec.lines.Omegas.size() * per_line; ++i)
      chunks.push_back({Layer::lines, i});
  return chunks;
}

std::string chunk_name(const ChunkId& chunk) {
  char index[32];
  std::snprintf(index, sizeof index, "%05zu", chunk.index);
  return layer_name(chunk.layer) + "-" + index;
}

std::vector<ExactDecimal> parse_horizons(const std::string& text, std::string& error) {
  std::vector<ExactDecimal> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto d = ExactDecimal::parse(item);
    if (!d || d->negative() || d->is_zero()) {
      error = "expected positive decimals such as 100,300, got '" + text + "'";
      return {};
    }
    if (!out.empty() && out.back().compare_exact(*d) >= 0) {
      error = "expected strictly increasing horizons, got '" + text + "'";
      return {};
    }
    out.push_back(*d);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace qwell::atlas
