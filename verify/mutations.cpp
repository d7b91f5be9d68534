#include "mutations.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "check_support.hpp"
#include "checker.hpp"

namespace qwell::verify {

std::string add_last_unit(const std::string& decimal, int units) {
  std::string s = decimal;
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) s.erase(0, 1);
  const auto point = s.find('.');
  std::string digits = s;
  if (point != std::string::npos) digits.erase(point, 1);
  // Integer arithmetic on the digit string, units in the last place.
  int carry = negative ? -units : units;
  for (std::size_t i = digits.size(); i-- > 0 && carry != 0;) {
    int d = digits[i] - '0' + carry;
    carry = 0;
    while (d > 9) d -= 10, ++carry;
    while (d < 0) d += 10, --carry;
    digits[i] = static_cast<char>('0' + d);
  }
  if (carry > 0) digits.insert(0, std::to_string(carry));
  if (carry < 0) return decimal;  // would change sign: not a perturbation of the printed digits
  std::string out = digits;
  if (point != std::string::npos) out.insert(out.size() - (s.size() - point - 1), ".");
  return (negative ? "-" : "") + out;
}

namespace {

void toggle(std::vector<std::pair<std::string, Claim>>& out, const Claim& c, const char* name, std::string Claim::*field,
            const std::vector<std::string>& values) {
  if ((c.*field).empty()) return;
  for (const auto& v : values) {
    if (v == c.*field) continue;
    Claim m = c;
    m.*field = v;
    out.emplace_back(std::string(name) + " " + c.*field + " -> " + v, std::move(m));
  }
}

void decimal_units(std::vector<std::pair<std::string, Claim>>& out, const Claim& c, const char* name,
                   std::string Claim::*field) {
  if ((c.*field).empty()) return;
  for (int u : {+1, -1}) {
    const std::string moved = add_last_unit(c.*field, u);
    if (moved == c.*field) continue;
    Claim m = c;
    m.*field = moved;
    out.emplace_back(std::string(name) + " " + c.*field + " -> " + moved, std::move(m));
  }
}

void count_units(std::vector<std::pair<std::string, Claim>>& out, const Claim& c, const char* name,
                 std::optional<long> Claim::*field) {
  if (!(c.*field)) return;
  for (long u : {+1L, -1L}) {
    if (*(c.*field) + u < 0) continue;
    Claim m = c;
    m.*field = *(c.*field) + u;
    out.emplace_back(fmt::format("{} {} -> {}", name, *(c.*field), *(c.*field) + u), std::move(m));
  }
}

// Each integer literal (coefficients and exponents) plus one, each binary or
// unary sign flipped, each sin and cos exchanged, in the printed form `text(m)`
// of a copy m of the record.
template <class Access>
void form_tokens(std::vector<std::pair<std::string, Claim>>& out, const Claim& c, const std::string& name, Access text_of) {
  Claim copy = c;
  const std::string text = text_of(copy);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool in_name = i > 0 && (std::isalpha(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (std::isdigit(static_cast<unsigned char>(text[i])) && !in_name && (i == 0 || !std::isdigit(static_cast<unsigned char>(text[i - 1])))) {
      std::size_t j = i;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      const std::string literal = text.substr(i, j - i);
      Claim m = c;
      text_of(m).replace(i, j - i, std::to_string(std::stol(literal) + 1));
      out.emplace_back(fmt::format("{}: {} -> {} at {}", name, literal, std::stol(literal) + 1, i), std::move(m));
    } else if (text[i] == '+' || text[i] == '-') {
      Claim m = c;
      text_of(m)[i] = text[i] == '+' ? '-' : '+';
      out.emplace_back(fmt::format("{}: sign {} -> {} at {}", name, text[i], text_of(m)[i], i), std::move(m));
    }
    // sin and cos exchanged (the forcing's phase, a harmonic's parity).
    const std::string function = text.substr(i, 4);
    if ((function == "sin(" || function == "cos(") && !in_name) {
      Claim m = c;
      text_of(m).replace(i, 3, function == "sin(" ? "cos" : "sin");
      out.emplace_back(fmt::format("{}: {} -> {} at {}", name, function.substr(0, 3), function == "sin(" ? "cos" : "sin", i),
                       std::move(m));
    }
  }
}

void form_tokens(std::vector<std::pair<std::string, Claim>>& out, const Claim& c, const char* name,
                 std::string Claim::*field) {
  form_tokens(out, c, name, [field](Claim& m) -> std::string& { return m.*field; });
}

// The other values of a categorical field, from the set its value belongs to
// (a field such as `region` or `line` means different things in different kinds).
std::vector<std::string> value_set(const std::string& value, const std::vector<std::vector<std::string>>& sets) {
  for (const auto& set : sets)
    if (std::find(set.begin(), set.end(), value) != set.end()) return set;
  return {};
}

}  // namespace

std::vector<std::pair<std::string, Claim>> field_perturbations(const Claim& c) {
  std::vector<std::pair<std::string, Claim>> out;
  decimal_units(out, c, "printed", &Claim::printed);
  decimal_units(out, c, "Omega", &Claim::Omega);
  decimal_units(out, c, "f", &Claim::f);
  for (std::size_t i = 0; i < c.amplitudes.size(); ++i)
    for (int u : {+1, -1}) {
      Claim m = c;
      m.amplitudes[i] = add_last_unit(c.amplitudes[i], u);
      if (m.amplitudes[i] != c.amplitudes[i])
        out.emplace_back("amplitude " + c.amplitudes[i] + " -> " + m.amplitudes[i], std::move(m));
    }
  form_tokens(out, c, "closed form", &Claim::closed_form);
  form_tokens(out, c, "condition", &Claim::condition);
  for (std::size_t i = 0; i < c.forms.size(); ++i)
    form_tokens(out, c, fmt::format("form {}", i + 1), [i](Claim& m) -> std::string& { return m.forms[i]; });
  toggle(out, c, "mechanism", &Claim::mechanism, {"MM0", "SM", "MMpi"});
  toggle(out, c, "coexistence", &Claim::coexistence, {"Omega_star", "Omega_hat"});
  toggle(out, c, "sign", &Claim::sign, {"+", "-"});
  toggle(out, c, "region", &Claim::region, value_set(c.region, {{"f<f_s", "f>f_s"}, {"escape", "safe"}}));
  toggle(out, c, "root", &Claim::root, {"lower", "larger"});
  toggle(out, c, "direction", &Claim::direction, {"increasing", "decreasing"});
  toggle(out, c, "energy", &Claim::energy, {"1", "<1"});
  toggle(out, c, "line", &Claim::line, value_set(c.line, {{"0", "pi"}, {"horizontal", "vertical"}}));
  toggle(out, c, "variable", &Claim::variable, value_set(c.variable, {{"theta", "nu"}}));
  toggle(out, c, "mapping", &Claim::mapping, {"injective", "single-valued"});
  toggle(out, c, "amplitude", &Claim::amplitude, {"f_s", "any"});
  toggle(out, c, "branch", &Claim::branch, {"left", "right"});
  toggle(out, c, "bifurcation", &Claim::bifurcation, {"I", "II"});
  toggle(out, c, "relation", &Claim::relation, {"=", "~"});
  count_units(out, c, "count", &Claim::count);
  count_units(out, c, "saddles", &Claim::saddles);
  count_units(out, c, "centres", &Claim::centres);
  count_units(out, c, "terms", &Claim::terms);
  if (c.escape) {
    Claim m = c;
    m.escape = !*c.escape;
    out.emplace_back(std::string("escape ") + (*c.escape ? "true -> false" : "false -> true"), std::move(m));
  }
  for (std::size_t i = 0; i < c.signs.size(); ++i) {
    Claim m = c;
    m.signs[i] = c.signs[i] == "+" ? "-" : "+";
    out.emplace_back(fmt::format("sign of {} {} -> {}", i < c.cites.size() ? c.cites[i] : "?", c.signs[i], m.signs[i]),
                     std::move(m));
  }
  // Two mechanisms of an envelope exchanged.
  for (std::size_t i = 0; i + 2 < c.segments.size(); i += 2) {
    Claim m = c;
    std::swap(m.segments[i], m.segments[i + 2]);
    out.emplace_back("segments " + c.segments[i] + " <-> " + c.segments[i + 2], std::move(m));
  }
  // A citation that cites another equation in place of each of its own: one
  // that defines the same symbol, or, for a cited system, another printed condition.
  if (c.kind == "citation")
    for (std::size_t i = 0; i < c.cites.size(); ++i) {
      const Claim* cited = find_claim(c.cites[i]);
      if (!cited) continue;
      for (const Claim& other : claims()) {
        if (other.id == c.yields || std::find(c.cites.begin(), c.cites.end(), other.id) != c.cites.end()) continue;
        const bool alike = !cited->defines.empty()
                               ? other.defines == cited->defines && (!other.closed_form.empty() || !other.condition.empty())
                               : !cited->condition.empty() && !other.condition.empty();
        if (!alike) continue;
        Claim m = c;
        m.cites[i] = other.id;
        out.emplace_back("cites " + c.cites[i] + " -> " + other.id, std::move(m));
      }
    }
  // A citation that names another equation of the same kind.
  if (c.kind == "citation" && !c.yields.empty()) {
    int named = 0;
    for (const Claim& other : claims()) {
      if (other.id == c.yields || other.defines.empty() || other.closed_form.empty()) continue;
      const Claim* target = find_claim(c.yields);
      if (!target || other.defines != target->defines) continue;
      Claim m = c;
      m.yields = other.id;
      out.emplace_back("yields " + c.yields + " -> " + other.id, std::move(m));
      if (++named == 3) break;
    }
  }
  return out;
}

std::vector<MutationRow> run_mutations(std::vector<ClaimResult>& results, const CheckContext& context) {
  // Each erratum's own correction, to re-check the records that cite it as corrected.
  std::map<std::string, const Claim*> corrections;
  for (const ClaimResult& r : results)
    if (r.verdict == Verdict::erratum && r.corrected) corrections[r.claim->id] = r.corrected.get();
  std::vector<MutationRow> rows;
  for (ClaimResult& r : results) {
    MutationRow row;
    row.claim = r.claim;
    row.verdict = r.verdict;
    const Claim& c = *r.claim;
    auto run = [&](std::string what, Claim mutated) {
      mutated.same_as.clear();
      row.perturbations.push_back({std::move(what), check_claim(mutated, context).verdict});
    };
    if (c.kind == "simulation") {
      // The robustness set, run by the record's own check (no verdict may change inside it), and what the record
      // states beyond its parameters: the outcome and mechanism it names.
      row.perturbations = r.perturbations;
      for (auto& [what, mutated] : field_perturbations(c))
        if (mutated.Omega == c.Omega && mutated.f == c.f && mutated.amplitudes == c.amplitudes) run(what, std::move(mutated));
    } else {
      for (auto& [what, mutated] : field_perturbations(c)) run(what, std::move(mutated));
    }
    const std::string key = c.kind == "derivation" || c.kind == "simulation" ? c.check : "kind:" + c.kind;
    if (auto it = rule_perturbations().find(key); it != rule_perturbations().end())
      for (const auto& rule : it->second) {
        CheckContext perturbed = context;
        perturbed.rule = rule;
        row.perturbations.push_back({"rule: " + rule, check_claim(c, perturbed).verdict});
      }
    if (r.verdict == Verdict::erratum && r.corrected) {
      // The check's own correction in place of the printed text, with every record it cites read as corrected
      // too: an erratum whose check cannot say holds on its own correction proves nothing.
      std::map<std::string, const Claim*> cited;
      for (const auto& id : r.corrected->cites)
        if (auto it = corrections.find(id); it != corrections.end()) cited[id] = it->second;
      const SubstitutedRecords substituted(cited);
      Claim corrected = *r.corrected;
      corrected.same_as.clear();
      std::string what = "the check's own correction in place of the printed text";
      for (const auto& [id, record] : cited) what += ", with " + id + " corrected";
      row.perturbations.push_back({what, check_claim(corrected, context).verdict});
    }
    for (const auto& p : row.perturbations)
      if (p.verdict != r.verdict && p.verdict != Verdict::unverified) ++row.flips;
    if ((r.verdict == Verdict::holds || r.verdict == Verdict::erratum) && row.flips == 0) {
      row.vacuous = row.perturbations.empty()
                        ? "nothing the record states enters its check (no printed number, form, category or rule to perturb)"
                        : fmt::format("none of its {} perturbations changes the verdict", row.perturbations.size());
      r.evidence = "vacuous (was " + verdict_name(r.verdict) + "): " + row.vacuous + "; " + r.evidence;
      r.verdict = Verdict::vacuous;
      r.correction.clear();
      r.erratum_class.clear();
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {
std::string flipped_by(const MutationRow& row) {
  std::string out;
  for (const auto& p : row.perturbations)
    if (p.verdict != row.verdict && p.verdict != Verdict::unverified)
      out += (out.empty() ? "" : "; ") + p.what + " (" + verdict_name(p.verdict) + ")";
  return out;
}
std::string cell(std::string s) {
  for (std::size_t at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2)) s.replace(at, 1, "\\|");
  return s;
}
}  // namespace

std::string mutations_text(const std::vector<MutationRow>& rows) {
  std::string out = fmt::format("{:<30} {:<10} {:>5} {:>5}  {}\n", "id", "verdict", "tried", "flips", "flipped by / why vacuous");
  long vacuous = 0;
  for (const auto& row : rows) {
    vacuous += !row.vacuous.empty();
    out += fmt::format("{:<30} {:<10} {:>5} {:>5}  {}\n", row.claim->id, verdict_name(row.verdict), row.perturbations.size(),
                       row.flips, row.vacuous.empty() ? flipped_by(row) : "VACUOUS: " + row.vacuous);
  }
  return out + fmt::format("{} records, {} vacuous (holds or erratum that no perturbation flips)\n", rows.size(), vacuous);
}

std::string mutations_markdown(const std::vector<MutationRow>& rows, long digits) {
  long vacuous = 0;
  for (const auto& row : rows) vacuous += !row.vacuous.empty();
  std::string md = "# Verification mutations\n\n";
  md += fmt::format(
      "Generated by `qwell verify --mutations --format markdown --digits {}`; do not edit by hand. Every record is "
      "re-decided under perturbations of what it decides from: a printed decimal by one unit in its last digit; each "
      "integer, sign and exponent of a printed form, each sin and cos in it exchanged; each categorical field to its other values; each equation a citation cites or yields replaced by another of its kind; the rule or boundary "
      "its check declares (`rule:`); for an erratum, the check's own correction in place of the printed text (with the "
      "records it cites read as their corrections); a simulation record's robustness set (run by its own check: no "
      "verdict may change inside it) and the outcome and mechanism it states. A `holds` or "
      "`erratum` that no perturbation flips is **vacuous**: counted as neither.\n\n**{} records, {} vacuous**\n\n",
      digits, rows.size(), vacuous);
  md += "| id | verdict | tried | flips | flipped by (verdict under it) / why vacuous |\n|---|---|---|---|---|\n";
  for (const auto& row : rows)
    md += fmt::format("| `{}` | {} | {} | {} | {} |\n", row.claim->id, verdict_name(row.verdict), row.perturbations.size(),
                      row.flips, cell(row.vacuous.empty() ? flipped_by(row) : "**vacuous**: " + row.vacuous));
  return md;
}

}  // namespace qwell::verify
