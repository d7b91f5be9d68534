#include "qwell/atlas/atlas_manifest.hpp"
#include "qwell/atlas/phase_ensemble.hpp"

#include <map>
#include <nlohmann/json.hpp>

namespace qwell::atlas {

namespace {
nlohmann::ordered_json texts(const std::vector<ExactDecimal>& v) {
  auto a = nlohmann::ordered_json::array();
  for (const auto& d : v) a.push_back(d.text());
  return a;
}
}  // namespace

std::string atlas_manifest(const AtlasSpec& s, const std::string& qwell_version) {
  nlohmann::ordered_json j;
  j["format"] = "qwell-atlas-1";
  j["qwell_version"] = qwell_version;
  j["grid"] = {{"Omega", s.Omega_text}, {"f", s.f_text}, {"Omega_values", texts(s.Omegas)}, {"f_values", texts(s.fs)},
               {"order", "Omega outer, f inner"}};
  j["horizons"] = texts(s.horizons);
  j["reference"] = {{"tolerance", s.tolerance_text}, {"max_digits", s.max_digits}, {"start", "rest, phase cos, phi 0"}};
  if (s.ensemble > 0)
    j["ensemble"] = {{"samples", s.ensemble}, {"seed", std::to_string(s.seed)}, {"T", s.ensemble_T.text()},
                     {"phases", kPhaseScheme}};
  else
    j["ensemble"] = nullptr;
  if (!s.lines.Omegas.empty())
    j["lines"] = {{"Omega", texts(s.lines.Omegas)}, {"f_lo", s.lines.f_lo.text()}, {"f_hi", s.lines.f_hi.text()},
                  {"finest_level", s.lines.levels}, {"T", s.lines.T.text()}};
  else
    j["lines"] = nullptr;
  auto layers = nlohmann::ordered_json::array();
  std::map<std::string, long> counts;
  for (const ChunkId& c : atlas_chunks(s)) ++counts[layer_name(c.layer)];
  nlohmann::ordered_json chunks;
  for (Layer l : atlas_layers(s)) {
    layers.push_back(layer_name(l));
    chunks[layer_name(l)] = counts[layer_name(l)];
  }
  j["layers"] = layers;
  j["chunks"] = chunks;
  j["chunk_count"] = atlas_chunks(s).size();
  return j.dump(2) + "\n";
}

std::string manifest_difference(const std::string& existing, const std::string& wanted) {
  const auto a = nlohmann::ordered_json::parse(existing, nullptr, false);
  const auto b = nlohmann::ordered_json::parse(wanted);
  if (a.is_discarded() || !a.is_object() || !a.contains("format")) return "it is not an atlas manifest";
  for (const auto& [key, value] : b.items()) {
    if (!a.contains(key)) return "'" + key + "' is missing";
    if (a[key] != value) return "'" + key + "' differs (the folder has " + a[key].dump() + ", this command " + value.dump() + ")";
  }
  for (const auto& [key, value] : a.items())
    if (!b.contains(key)) return "'" + key + "' is not expected";
  return "";
}

}  // namespace qwell::atlas
