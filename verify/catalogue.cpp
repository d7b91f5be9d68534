#include "catalogue.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <stdexcept>

namespace qwell::verify {

extern const char* const kClaimsJson;

namespace {
std::string text(const nlohmann::json& j, const char* key) {
  auto it = j.find(key);
  return it == j.end() ? std::string() : it->get<std::string>();
}

std::vector<Claim> load() {
  const nlohmann::json doc = nlohmann::json::parse(kClaimsJson);
  std::vector<Claim> out;
  std::set<std::string> ids;
  for (const auto& j : doc.at("claims")) {
    Claim c;
    c.id = text(j, "id");
    c.source = text(j, "source");
    c.section = text(j, "section");
    c.kind = text(j, "kind");
    c.statement = text(j, "statement");
    c.check = text(j, "check");
    c.closed_form = text(j, "closed_form");
    c.constant = text(j, "constant");
    c.quantity = text(j, "quantity");
    c.printed = text(j, "printed");
    c.Omega = text(j, "Omega");
    c.f = text(j, "f");
    c.mechanism = text(j, "mechanism");
    c.coexistence = text(j, "coexistence");
    if (auto it = j.find("escape"); it != j.end()) c.escape = it->get<bool>();
    if (c.id.empty() || !ids.insert(c.id).second) throw std::runtime_error("claims catalogue: missing or repeated id " + c.id);
    out.push_back(std::move(c));
  }
  return out;
}
}  // namespace

const std::vector<Claim>& claims() {
  static const std::vector<Claim> all = load();
  return all;
}

std::vector<ParameterSet> figure_parameter_sets() {
  std::vector<ParameterSet> out;
  for (const auto& c : claims())
    if (!c.Omega.empty() && !c.f.empty()) out.push_back({c.id, c.source, c.Omega, c.f, c.statement});
  return out;
}

}  // namespace qwell::verify
