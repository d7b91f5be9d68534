// Cross-references: "substituting Eq. (a) into Eq. (b) yields Eq. (c)",
// "solving Eq. (a) yields Eq. (c)", re-derived with GiNaC from exactly the
// printed forms of the cited records. A citation that does not derive its
// claim is a `wrong citation`; the catalogue is searched for the equations
// that do.
#include <ginac/ginac.h>

#include <algorithm>
#include <memory>

#include "check_support.hpp"

namespace qwell::verify {

using namespace GiNaC;

namespace {

bool has_form(const Claim& c) { return !c.closed_form.empty() || !c.condition.empty(); }

// What a record gives for the symbol it defines: its closed form, or its
// printed condition solved for that symbol (it is linear in f).
ex given_value(const Claim& c, const Symbols& y) {
  if (!c.closed_form.empty()) return printed_closed_form(c, y);
  return lsolve(printed_condition(c, y) == 0, GiNaC::ex_to<symbol>(defined_symbol(c, y)));
}

// Substituting record `a` (defines X = value) into record `b`: b's value with
// X replaced. xi enters the forms as s^4, so xi = v becomes s = v^(1/4).
ex substituted(const Claim& a, const Claim& b, const Symbols& y) {
  const ex value = given_value(a, y), into = given_value(b, y);
  if (a.defines == "xi") return normal(into.subs(y.s == simplify_positive_powers(pow(value, numeric(1, 4)))));
  return normal(into.subs(defined_symbol(a, y) == value));
}

bool same(const ex& a, const ex& b) { return symbolically_zero(simplify_positive_powers(a) - simplify_positive_powers(b)); }

std::string cite(const Claim& c) { return c.source; }

struct Found {
  std::vector<std::vector<std::string>> ids;  // each: the records that give the target, in citation order
  std::string text;                           // for the correction
};

// Which pairs of records, substituted, give `target`.
Found substitutions_giving(const Claim& target, const Symbols& y) {
  const ex want = given_value(target, y);
  Found found;
  for (const Claim& a : claims()) {
    if (a.defines.empty() || !has_form(a) || a.id == target.id) continue;
    for (const Claim& b : claims()) {
      if (b.defines.empty() || !has_form(b) || b.id == a.id || b.id == target.id) continue;
      try {
        const ex into = given_value(b, y);
        if (a.defines == "xi" ? !into.has(y.s) : !into.has(defined_symbol(a, y))) continue;
        if (same(substituted(a, b, y), want)) {
          found.text += (found.text.empty() ? "" : "; ") + cite(a) + " into " + cite(b) + " (" + a.id + " into " + b.id + ")";
          found.ids.push_back({a.id, b.id});
        }
      } catch (const std::exception&) {
        // A pair whose forms do not combine is not a candidate.
      }
    }
  }
  return found;
}

Found conditions_giving(const Claim& target, const Symbols& y) {
  const ex want = given_value(target, y);
  Found found;
  for (const Claim& a : claims()) {
    if (a.condition.empty() || a.defines.empty() || a.id == target.id) continue;
    try {
      if (same(given_value(a, y), want)) {
        found.text += (found.text.empty() ? "" : "; ") + cite(a) + " (" + a.id + ")";
        found.ids.push_back({a.id});
      }
    } catch (const std::exception&) {
      // A condition that does not solve for its symbol is not a candidate.
    }
  }
  return found;
}

// The citation as it would read citing what does give its result: of the
// candidates, the one that keeps most of the records it cites, then the one
// of its own section (the text's nearest equation).
std::shared_ptr<const Claim> recited(const Claim& c, const Found& found) {
  if (found.ids.empty()) return nullptr;
  auto score = [&](const std::vector<std::string>& ids) {
    long kept = 0, near = 0;
    for (const auto& id : ids) {
      kept += std::find(c.cites.begin(), c.cites.end(), id) != c.cites.end();
      if (const Claim* r = find_claim(id)) near += r->section == c.section;
    }
    return 10 * kept + near;
  };
  const auto best = std::max_element(found.ids.begin(), found.ids.end(),
                                     [&](const auto& x, const auto& y) { return score(x) < score(y); });
  auto corrected = std::make_shared<Claim>(c);
  corrected->cites = *best;
  return corrected;
}

ClaimResult citation_check(const Claim& c, const CheckContext&) {
  Symbols y;
  const Claim& yields = referenced(c, c.yields);
  std::vector<const Claim*> cited;
  for (const auto& id : c.cites) cited.push_back(&referenced(c, id));
  if (c.operation == "substitute") {
    const Claim &a = *cited[0], &b = *cited[1];
    const ex into = given_value(b, y);
    const bool contains = a.defines == "xi" ? into.has(y.s) : into.has(defined_symbol(a, y));
    const ex result = substituted(a, b, y);
    const std::string what = "GiNaC: substituting " + cite(a) + " (" + a.defines + " = " + to_string(given_value(a, y)) +
                             ") into " + cite(b) + " (" + to_string(into) + ")";
    if (contains && same(result, given_value(yields, y)))
      return holds(what + " gives " + to_string(result) + ", exactly " + cite(yields));
    const Found right = substitutions_giving(yields, y);
    ClaimResult r = erratum(what + (contains ? " gives " + to_string(result)
                                             : " changes nothing (" + cite(b) + " does not contain " + a.defines +
                                                   "): it stays " + to_string(result)) +
                                ", not " + cite(yields) + " = " + to_string(given_value(yields, y)),
                            right.text.empty() ? "no pair of the catalogue's printed equations gives " + cite(yields) + " by substitution"
                                               : cite(yields) + " follows by substituting " + right.text,
                            "wrong citation");
    r.corrected = recited(c, right);
    return r;
  }
  if (c.operation == "solve") {
    // The cited system is its printed condition and its later printed lines
    // (forms): solving it means every line.
    const Claim& a = *cited[0];
    const ex solved = given_value(a, y);
    ex tangency = 0;
    for (const auto& form : a.forms)
      if (tangency.is_zero()) tangency = normal(parse_printed(a, form, "form", y).subs(defined_symbol(a, y) == solved));
    const bool first_gives = same(solved, given_value(yields, y));
    std::string system = "the first line alone, " + a.condition + " = 0, solved for " + a.defines + " gives " +
                         to_string(solved);
    std::string pinned;
    if (!tangency.is_zero()) {
      // The second line on the first's solution: a condition on xi alone,
      // so the system fixes a point, not a function f(Omega | xi).
      const ex numerator = expand(numer(tangency));
      if (numerator.degree(y.s) == 1) {
        const ex s_point = lsolve(numerator == 0, y.s);
        pinned = "; with the second line, dC/dxi = " + to_string(tangency) + " on it, the system holds only at s = xi^(1/4) = " +
                 to_string(s_point) + ", where f = " + to_string(normal(solved.subs(y.s == s_point)));
      } else {
        pinned = "; with the second line, dC/dxi = " + to_string(tangency) + " on it: the system fixes isolated xi, not a function of xi";
      }
    }
    if (first_gives && tangency.is_zero())
      return holds("GiNaC: " + system + ", exactly " + cite(yields) + ", and the second line holds on it identically");
    if (first_gives) {
      // Holds once the cited system reads as its own correction (qwell verify --mutations checks that).
      ClaimResult r = erratum("GiNaC: solving the printed " + cite(a) + " (both lines) does not give " + cite(yields) + ": " + system +
                         ", which is " + cite(yields) + pinned + "; the citation holds only after the correction of " +
                         a.id + " (drop the second line)",
                     cite(yields) + " follows by solving the first line of " + cite(a) + ", C = 0, the condition that "
                     "remains after " + a.id + "'s correction", "wrong citation");
      r.corrected = std::make_shared<Claim>(c);
      return r;
    }
    const Found right = conditions_giving(yields, y);
    ClaimResult r = erratum("GiNaC: " + system + pinned + "; neither is " + cite(yields) + " = " + to_string(given_value(yields, y)),
                            right.text.empty() ? "no printed condition of the catalogue solves to " + cite(yields)
                                               : cite(yields) + " follows by solving " + right.text,
                            "wrong citation");
    r.corrected = recited(c, right);
    return r;
  }
  if (c.operation == "equate") {
    const ex difference = normal(given_value(*cited[0], y) - given_value(*cited[1], y));
    const ex ratio = normal(difference / printed_closed_form(yields, y));
    const std::string what = "GiNaC: " + cite(*cited[0]) + " - " + cite(*cited[1]) + " = " + to_string(difference);
    if (!ratio.is_zero() && !ratio.has(y.Omega) && !ratio.has(y.s) && !ratio.has(y.f))
      return holds(what + " = (" + to_string(ratio) + ") times the cubic of " + cite(yields) + ": they vanish together");
    return erratum(what + ", not a multiple of " + cite(yields), "", "wrong citation");
  }
  // invert: each cited f = F(xi) rearranged is Eq. (28) with one sign.
  const ex form = printed_closed_form(yields, y);
  std::string evidence = "GiNaC:", wrong;
  for (std::size_t i = 0; i < cited.size(); ++i) {
    const ex rearranged = y.alpha / 2 * (given_value(*cited[i], y) - y.f);
    std::string derived;
    for (int sigma : {+1, -1}) {
      const ex with_sign = form.subs(y.sigma == sigma);
      if (symbolically_zero(with_sign - rearranged) || symbolically_zero(with_sign + rearranged))
        derived = sigma > 0 ? "+" : "-";
    }
    if (derived.empty()) return erratum(cite(*cited[i]) + " rearranged is not Eq. (28) with either sign", "", "wrong citation");
    evidence += std::string(i ? ";" : "") + " (alpha/2)(f from " + cite(*cited[i]) + " - f) = " + to_string(rearranged) +
                ", Eq. (28) with the " + (derived == "+" ? "plus" : "minus") + " sign";
    if (derived != c.signs[i])
      wrong += (wrong.empty() ? "" : "; ") + cite(*cited[i]) + " gives the " + (derived == "+" ? "plus" : "minus") + " sign";
  }
  if (wrong.empty()) return holds(evidence);
  return erratum(evidence, wrong, "sign");
}

}  // namespace

void add_citation_checks(CheckTable& table) { table["kind:citation"] = citation_check; }

}  // namespace qwell::verify
