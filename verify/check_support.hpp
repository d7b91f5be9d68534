// Helpers every check uses: building results, exact symbolic zero tests with
// GiNaC, and certified numbers for evidence.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "qwell/precision/types.hpp"
#include "verdict.hpp"

namespace qwell::verify {

using Check = std::function<ClaimResult(const Claim&, const CheckContext&)>;
using CheckTable = std::map<std::string, Check>;
// Per check name, the rule perturbations it understands (CheckContext::rule):
// what the record tests, moved (swap a branch rule, move a cutoff, the other root count).
using RulePerturbations = std::map<std::string, std::vector<std::string>>;
RulePerturbations& rule_perturbations();

ClaimResult holds(std::string evidence, long digits = 0);
// `erratum_class` is one of kErratumClasses.
ClaimResult erratum(std::string evidence, std::string correction, std::string erratum_class, long digits = 0);
// Right in substance, inconsistent in wording or terminology: `replacement`
// is the text that would be consistent; `wording_class` one of kWordingClasses.
ClaimResult wording(std::string evidence, std::string replacement, std::string wording_class, long digits = 0);
// The paper defines something: checked only for consistency, not a claim.
ClaimResult definition(std::string evidence);
// The evidence names what flipped it and what would decide it.
ClaimResult undecided(std::string evidence, long digits = 0);
ClaimResult awaiting(std::string evidence);

// True when normal(expand(e)) is exactly 0.
bool symbolically_zero(const GiNaC::ex& e);
std::string to_string(const GiNaC::ex& e);

// The symbols of the paper, positive where the paper's quantities are.
struct Symbols {
  GiNaC::possymbol s{"s"};  // s = xi^(1/4)
  GiNaC::possymbol beta{"beta"}, alpha{"alpha"}, Omega{"Omega"}, f{"f"}, K{"K"};
  GiNaC::realsymbol nu{"nu"}, q{"q"}, p{"p"}, tau{"tau"}, theta{"theta"};
  GiNaC::possymbol E{"E"}, u{"u"};
  GiNaC::realsymbol sigma{"sigma"};  // the +- of Eq. (28)
  GiNaC::ex xi() const { return GiNaC::pow(s, 4); }
  // Eq. (12), (16): J(xi) = beta xi^(3/4), a_1(xi) = alpha xi^(1/4), in s.
  GiNaC::ex J() const { return beta * GiNaC::pow(s, 3); }
  GiNaC::ex a1() const { return alpha * s; }
  // Derivatives with respect to xi, via d/dxi = (1/(4 s^3)) d/ds.
  GiNaC::ex d_dxi(const GiNaC::ex& e) const { return GiNaC::diff(e, s) / (4 * GiNaC::pow(s, 3)); }
  // Eq. (17): C(nu, xi).
  GiNaC::ex C(const GiNaC::ex& angle, const GiNaC::ex& amplitude) const {
    return xi() - amplitude / 2 * a1() * GiNaC::cos(angle) - Omega * J();
  }
};

// A printed form of `claim` (its closed_form or condition), parsed with the
// paper's symbols (xi is s^4). Throws std::runtime_error naming the record if
// the text is empty or does not parse (an unknown name is an error).
// `extra` adds names a record's form uses beyond the paper's symbols (ddq for q'', a_1, q_n, ...); i is the
// imaginary unit, q, p, tau, theta the phase-space symbols.
GiNaC::ex parse_printed(const Claim& claim, const std::string& text, const char* field, const Symbols& y,
                        const GiNaC::symtab& extra = {});
GiNaC::ex printed_closed_form(const Claim& claim, const Symbols& y);
GiNaC::ex printed_condition(const Claim& claim, const Symbols& y);
// The symbol a record's `defines` names (f, xi as s^4, Omega).
GiNaC::ex defined_symbol(const Claim& claim, const Symbols& y);

// The stationary point of the RM on the line nu = angle (0 or Pi) with f > 0:
// C = 0 solved for f, then dC/dxi = 0 on it solved for s (System (19) at
// nu = pi), by GiNaC from Eq. (17) alone. nullopt when the system has no
// solution with s > 0 and f > 0 there. (s, f) in the paper's symbols.
std::optional<std::pair<GiNaC::ex, GiNaC::ex>> stationary_point_on_line(const Symbols& y, const GiNaC::ex& angle);

// A record the checked one refers to (cites, of, same_as); throws if absent.
const Claim& referenced(const Claim& from, const std::string& id);

// While one lives on this thread, referenced() returns these records in place
// of the catalogue's: qwell verify --mutations re-checks a citation with the
// records it cites read as their own corrections. Scoped, per thread; it does
// not own the records.
class SubstitutedRecords {
 public:
  explicit SubstitutedRecords(const std::map<std::string, const Claim*>& records);
  ~SubstitutedRecords();
  SubstitutedRecords(const SubstitutedRecords&) = delete;
  SubstitutedRecords& operator=(const SubstitutedRecords&) = delete;

 private:
  const std::map<std::string, const Claim*>* previous_;
};

// An exact decimal field as an interval at the current precision.
Interval decimal_interval(const Claim& claim, const std::string& text);

// n >= 2 points lo + (hi - lo) k / (n - 1) of a [lo, hi] range field, exactly
// enclosed; `open_low` drops k = 0 (for ranges that start at 0).
std::vector<Interval> range_grid(const Claim& claim, const std::vector<std::string>& range, int n, bool open_low = false);

// (x^a)^b = x^(a b) and (x y)^b = x^b y^b for the paper's positive symbols,
// which GiNaC leaves alone: needed to take xi^(1/4) of a printed xi.
GiNaC::ex simplify_positive_powers(const GiNaC::ex& e);

// An agreement quoted in evidence, asserted: "N digits (tolerance T)"; throws
// std::runtime_error naming `what` when N < T (the record is then unverified,
// never holds on an agreement that did not happen).
std::string asserted_agreement(long agree, long tolerance, const std::string& what);

// A short decimal of an enclosure's midpoint, for evidence.
std::string show(const Interval& x, long digits = 8);

// The printed closed form against the one the derivation produced: holds
// with `evidence` when they agree exactly, else an erratum whose correction
// is the derived form.
ClaimResult compare_closed_form(const Claim& claim, const Symbols& y, const GiNaC::ex& derived,
                                const std::string& evidence, long digits = 0);

// The checks, by the name claims.json gives in "check", one registrar per
// file under derivations/.
void add_model_equation_checks(CheckTable& table);
void add_action_angle_checks(CheckTable& table);
void add_saddle_mechanism_checks(CheckTable& table);
void add_maximum_mechanism_checks(CheckTable& table);
void add_coexistence_checks(CheckTable& table);
void add_envelope_checks(CheckTable& table);
void add_appendix_checks(CheckTable& table);
// Kinds beyond derivation register under their kind's name.
void add_stationary_point_checks(CheckTable& table);
void add_root_statement_checks(CheckTable& table);
void add_citation_checks(CheckTable& table);
void add_monotonicity_checks(CheckTable& table);
void add_figure_region_checks(CheckTable& table);
void add_response_curve_checks(CheckTable& table);
void add_abstract_conclusion_checks(CheckTable& table);

}  // namespace qwell::verify
