#include "catalogue.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "qwell/precision/exact_decimal.hpp"

namespace qwell::verify {

extern const char* const kClaimsJson;

namespace {

using nlohmann::json;

enum class Type { text, decimal, boolean, count, texts, decimals, pair, colours, circles };

struct Field {
  const char* name;
  Type type;
  bool required;
  std::vector<std::string> allowed = {};  // for text fields: the only values accepted
};

const std::vector<Field>& common_fields() {
  static const std::vector<Field> f = {{"id", Type::text, true},        {"source", Type::text, true},
                                       {"section", Type::text, true},   {"kind", Type::text, true},
                                       {"statement", Type::text, true}, {"same_as", Type::text, false},
                                       {"context", Type::text, false},  {"role", Type::text, false, {"definition"}}};
  return f;
}

const std::vector<std::string> kMechanisms = {"MM0", "SM", "MMpi"};

// The typed record of each kind: its own fields, beyond the common ones.
const std::map<std::string, std::vector<Field>>& kinds() {
  static const std::map<std::string, std::vector<Field>> k = {
      {"derivation",
       {{"check", Type::text, true},
        {"closed_form", Type::text, false},
        {"condition", Type::text, false},
        {"defines", Type::text, false, {"f", "xi", "Omega"}},
        {"Omega", Type::decimal, false},
        {"f", Type::decimal, false},
        {"amplitudes", Type::decimals, false},
        // What the statement says, as data the check reads (so qwell verify --mutations can move it).
        {"forms", Type::texts, false},
        {"printed", Type::decimal, false},
        {"mechanism", Type::text, false, kMechanisms},
        {"coexistence", Type::text, false, {"Omega_star", "Omega_hat"}},
        {"direction", Type::text, false, {"increasing", "decreasing"}},
        {"region", Type::text, false, {"f<f_s", "f>f_s"}},
        {"line", Type::text, false, {"0", "pi"}},
        {"amplitude", Type::text, false, {"f_s", "any"}},
        {"saddles", Type::count, false},
        {"centres", Type::count, false},
        {"variable", Type::text, false, {"theta", "nu"}},
        {"mapping", Type::text, false, {"injective", "single-valued"}}}},
      {"constant",
       {{"constant", Type::text, true}, {"paper_route", Type::text, false}, {"reduces_to_paper", Type::texts, false}}},
      {"printed", {{"quantity", Type::text, true}, {"printed", Type::decimal, true}}},
      {"parameter_set",
       {{"Omega", Type::decimal, true},
        {"f", Type::decimal, true},
        {"mechanism", Type::text, false, kMechanisms},
        {"escape", Type::boolean, false},
        {"coexistence", Type::text, false, {"Omega_star", "Omega_hat"}}}},
      {"simulation",
       {{"Omega", Type::decimal, false},
        {"f", Type::decimal, false},
        {"mechanism", Type::text, false, kMechanisms},
        {"check", Type::text, false},
        {"escape", Type::boolean, false},
        {"robustness", Type::texts, false},
        {"amplitudes", Type::decimals, false}}},
      {"citation",
       {{"operation", Type::text, true, {"substitute", "solve", "equate", "invert"}},
        {"cites", Type::texts, true},
        {"yields", Type::text, true},
        {"signs", Type::texts, false}}},
      {"stationary_points",
       {{"line", Type::text, true, {"0", "pi"}},
        {"amplitude", Type::text, true, {"f_s", "any"}},
        {"saddles", Type::count, false},
        {"centres", Type::count, false},
        {"Omega_range", Type::pair, true},
        {"f_range", Type::pair, false}}},
      {"roots",
       {{"sign", Type::text, true, {"+", "-"}},
        {"region", Type::text, true, {"f<f_s", "f>f_s"}},
        {"count", Type::count, false},
        {"root", Type::text, false, {"lower", "larger"}},
        {"Omega_range", Type::pair, true},
        {"f_range", Type::pair, true}}},
      {"monotonicity",
       {{"of", Type::text, true},
        {"variable", Type::text, true, {"xi", "Omega"}},
        {"direction", Type::text, true, {"increasing", "decreasing"}},
        {"range", Type::pair, true}}},
      {"region",
       {{"figure", Type::text, true},
        {"colour", Type::text, true},
        {"region", Type::text, true, {"escape", "safe"}},
        {"energy", Type::text, true, {"1", "<1"}},
        {"Omega_range", Type::pair, true},
        {"f_range", Type::pair, true}}},
      {"response_curve",
       {{"branch", Type::text, false, {"left", "right"}},
        {"line", Type::text, true, {"horizontal", "vertical"}},
        {"bifurcation", Type::text, true, {"I", "II"}},
        {"mechanism", Type::text, true, kMechanisms},
        {"amplitudes", Type::decimals, true}}},
      {"envelope_segments",
       {{"segments", Type::texts, true}, {"colours", Type::colours, true}, {"circles", Type::circles, true}}},
      {"equality",
       {{"relation", Type::text, true, {"=", "~"}},
        {"terms", Type::count, true},
        {"equates", Type::text, false, {"displacement", "series"}}}},
  };
  return k;
}

[[noreturn]] void fail(const std::string& id, const std::string& what) {
  throw CatalogueError("claims catalogue: record '" + id + "': " + what);
}

bool is_decimal(const json& v) { return v.is_string() && ExactDecimal::parse(v.get<std::string>()).has_value(); }

void check_type(const std::string& id, const Field& field, const json& v) {
  const std::string name = field.name;
  auto all_strings = [&](bool decimals) {
    if (!v.is_array()) return false;
    return std::all_of(v.begin(), v.end(), [&](const json& x) { return decimals ? is_decimal(x) : x.is_string(); });
  };
  bool ok = false;
  const char* expected = "";
  switch (field.type) {
    case Type::text: ok = v.is_string() && !v.get<std::string>().empty(); expected = "a non-empty string"; break;
    case Type::decimal: ok = is_decimal(v); expected = "a decimal as a string (\"1.184\")"; break;
    case Type::boolean: ok = v.is_boolean(); expected = "true or false"; break;
    case Type::count: ok = v.is_number_integer() && v.get<long>() >= 0; expected = "a non-negative integer"; break;
    case Type::texts: ok = all_strings(false) && !v.empty(); expected = "a non-empty array of strings"; break;
    case Type::decimals: ok = all_strings(true) && !v.empty(); expected = "a non-empty array of decimal strings"; break;
    case Type::pair:
      ok = all_strings(true) && v.size() == 2 &&
           ExactDecimal::parse(v[0].get<std::string>())->compare_exact(*ExactDecimal::parse(v[1].get<std::string>())) < 0;
      expected = "[lo, hi], two decimal strings with lo < hi";
      break;
    case Type::colours:
      ok = v.is_object() && std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_string(); });
      expected = "an object of mechanism: colour strings";
      break;
    case Type::circles:
      ok = v.is_array() && std::all_of(v.begin(), v.end(), [](const json& x) {
             return x.is_object() && x.size() == 2 && x.contains("colour") && x["colour"].is_string() &&
                    x.contains("joins") && x["joins"].is_array() && x["joins"].size() == 2 &&
                    x["joins"][0].is_string() && x["joins"][1].is_string();
           });
      expected = "an array of {\"colour\": ..., \"joins\": [m1, m2]}";
      break;
  }
  if (!ok) fail(id, "field '" + name + "' must be " + expected);
  if (!field.allowed.empty() &&
      std::find(field.allowed.begin(), field.allowed.end(), v.get<std::string>()) == field.allowed.end()) {
    std::string list;
    for (const auto& a : field.allowed) list += (list.empty() ? "" : ", ") + a;
    fail(id, "field '" + name + "' is '" + v.get<std::string>() + "', expected one of " + list);
  }
}

std::string text(const json& j, const char* key) {
  auto it = j.find(key);
  return it == j.end() ? std::string() : it->get<std::string>();
}
std::vector<std::string> texts(const json& j, const char* key) {
  auto it = j.find(key);
  return it == j.end() ? std::vector<std::string>{} : it->get<std::vector<std::string>>();
}
std::optional<long> number(const json& j, const char* key) {
  auto it = j.find(key);
  return it == j.end() ? std::nullopt : std::optional<long>(it->get<long>());
}

Claim validated(const json& j, std::size_t index) {
  if (!j.is_object()) fail("#" + std::to_string(index), "not an object");
  const std::string id = j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>() : "#" + std::to_string(index);
  const std::string kind = j.contains("kind") && j["kind"].is_string() ? j["kind"].get<std::string>() : "";
  auto k = kinds().find(kind);
  if (k == kinds().end()) {
    std::string list;
    for (const auto& [name, fields] : kinds()) list += (list.empty() ? "" : ", ") + name;
    fail(id, "kind '" + kind + "' is not one of " + list);
  }
  std::vector<Field> fields = common_fields();
  fields.insert(fields.end(), k->second.begin(), k->second.end());
  for (const auto& [key, value] : j.items()) {
    auto f = std::find_if(fields.begin(), fields.end(), [&](const Field& x) { return key == x.name; });
    if (f == fields.end()) fail(id, "field '" + key + "' does not belong to a " + kind + " record");
    check_type(id, *f, value);
  }
  for (const auto& f : fields)
    if (f.required && !j.contains(f.name)) fail(id, "a " + kind + " record needs the field '" + f.name + "'");

  Claim c;
  c.id = id;
  c.source = text(j, "source");
  c.section = text(j, "section");
  c.kind = kind;
  c.statement = text(j, "statement");
  c.same_as = text(j, "same_as");
  c.context = text(j, "context");
  c.role = text(j, "role");
  c.check = text(j, "check");
  c.closed_form = text(j, "closed_form");
  c.condition = text(j, "condition");
  c.defines = text(j, "defines");
  c.amplitudes = texts(j, "amplitudes");
  c.forms = texts(j, "forms");
  c.mapping = text(j, "mapping");
  c.constant = text(j, "constant");
  c.paper_route = text(j, "paper_route");
  c.reduces_to_paper = texts(j, "reduces_to_paper");
  c.quantity = text(j, "quantity");
  c.printed = text(j, "printed");
  c.Omega = text(j, "Omega");
  c.f = text(j, "f");
  c.mechanism = text(j, "mechanism");
  c.coexistence = text(j, "coexistence");
  if (auto it = j.find("escape"); it != j.end()) c.escape = it->get<bool>();
  c.operation = text(j, "operation");
  c.cites = texts(j, "cites");
  c.yields = text(j, "yields");
  c.signs = texts(j, "signs");
  c.robustness = texts(j, "robustness");
  c.line = text(j, "line");
  c.amplitude = text(j, "amplitude");
  c.saddles = number(j, "saddles");
  c.centres = number(j, "centres");
  c.Omega_range = texts(j, "Omega_range");
  c.f_range = texts(j, "f_range");
  c.sign = text(j, "sign");
  c.region = text(j, "region");
  c.count = number(j, "count");
  c.root = text(j, "root");
  c.of = text(j, "of");
  c.variable = text(j, "variable");
  c.direction = text(j, "direction");
  c.range = texts(j, "range");
  c.figure = text(j, "figure");
  c.colour = text(j, "colour");
  c.energy = text(j, "energy");
  c.branch = text(j, "branch");
  c.bifurcation = text(j, "bifurcation");
  c.segments = texts(j, "segments");
  if (auto it = j.find("colours"); it != j.end())
    for (const auto& [m, colour] : it->items()) c.colours.emplace_back(m, colour.get<std::string>());
  if (auto it = j.find("circles"); it != j.end())
    for (const auto& x : *it) c.circles.push_back({x["colour"].get<std::string>(), x["joins"].get<std::vector<std::string>>()});
  c.relation = text(j, "relation");
  c.equates = text(j, "equates");
  c.terms = number(j, "terms");

  // Rules across fields of one record.
  if (kind == "stationary_points" && !c.saddles && !c.centres) fail(id, "states neither 'saddles' nor 'centres'");
  if (kind == "stationary_points" && c.amplitude == "any" && c.f_range.empty())
    fail(id, "amplitude 'any' needs an 'f_range'");
  if (kind == "roots" && !c.count && c.root.empty()) fail(id, "states neither 'count' nor 'root'");
  if (kind == "citation" && c.operation == "substitute" && c.cites.size() != 2)
    fail(id, "'substitute' cites exactly two records (the one substituted, the one it goes into)");
  if (kind == "citation" && c.operation == "equate" && c.cites.size() != 2) fail(id, "'equate' cites exactly two records");
  if (kind == "citation" && c.operation == "invert" && c.signs.size() != c.cites.size())
    fail(id, "'invert' gives one sign per cited record");
  if (kind == "printed" && c.quantity.empty()) fail(id, "a printed number needs its quantity");
  if (kind == "envelope_segments" && c.segments.size() % 2 == 0)
    fail(id, "'segments' alternates mechanism, special frequency, mechanism: an odd number of entries");
  return c;
}

void check_references(const std::vector<Claim>& all) {
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < all.size(); ++i) position[all[i].id] = i;
  auto must_exist = [&](const Claim& c, const std::string& target, const char* field) {
    if (!position.count(target)) fail(c.id, "field '" + std::string(field) + "' names no record: '" + target + "'");
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Claim& c = all[i];
    if (!c.same_as.empty()) {
      must_exist(c, c.same_as, "same_as");
      if (position[c.same_as] >= i) fail(c.id, "'same_as' must name an earlier record");
      if (!all[position[c.same_as]].same_as.empty()) fail(c.id, "'same_as' must name the first record of the slip");
    }
    for (const auto& t : c.cites) must_exist(c, t, "cites");
    if (!c.yields.empty()) must_exist(c, c.yields, "yields");
    if (!c.of.empty()) {
      must_exist(c, c.of, "of");
      if (all[position[c.of]].closed_form.empty()) fail(c.id, "'of' names '" + c.of + "', which has no closed_form");
    }
  }
}

}  // namespace

std::vector<Claim> parse_claims(std::string_view text_json) {
  json doc;
  try {
    doc = json::parse(text_json);
  } catch (const json::exception& e) {
    throw CatalogueError(std::string("claims catalogue: not JSON: ") + e.what());
  }
  if (!doc.contains("claims") || !doc["claims"].is_array()) throw CatalogueError("claims catalogue: no 'claims' array");
  std::vector<Claim> out;
  std::set<std::string> ids;
  std::size_t index = 0;
  for (const auto& j : doc["claims"]) {
    Claim c = validated(j, index++);
    if (!ids.insert(c.id).second) fail(c.id, "repeated id");
    out.push_back(std::move(c));
  }
  check_references(out);
  return out;
}

const std::vector<Claim>& claims() {
  static const std::vector<Claim> all = parse_claims(kClaimsJson);
  return all;
}

const Claim* find_claim(std::string_view id) {
  for (const auto& c : claims())
    if (c.id == id) return &c;
  return nullptr;
}

std::vector<ParameterSet> figure_parameter_sets() {
  std::vector<ParameterSet> out;
  // One row per figure and parameter pair: a figure's parameters can be the subject of several records
  // (the simulation and the caption's analysis); the first in the paper's order names the row.
  for (const auto& c : claims())
    if ((c.kind == "parameter_set" || c.kind == "simulation") && !c.Omega.empty() && !c.f.empty() &&
        std::none_of(out.begin(), out.end(), [&](const ParameterSet& p) {
          return p.source == c.source && p.Omega == c.Omega && p.f == c.f;
        }))
      out.push_back({c.id, c.source, c.Omega, c.f, c.statement});
  return out;
}

}  // namespace qwell::verify
