#include "check_support.hpp"

#include <algorithm>
#include <sstream>
#include <vector>
#include <stdexcept>

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"


namespace qwell::verify {

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::erratum: return "erratum";
    case Verdict::wording: return "wording";
    case Verdict::definition: return "definition";
    case Verdict::undecided: return "undecided";
    case Verdict::vacuous: return "vacuous";
    case Verdict::awaiting: return "awaiting";
    case Verdict::unverified: return "unverified";
  }
  return "unverified";
}

RulePerturbations& rule_perturbations() {
  static RulePerturbations table;
  return table;
}

ClaimResult holds(std::string evidence, long digits) {
  ClaimResult r;
  r.verdict = Verdict::holds;
  r.evidence = std::move(evidence);
  r.digits = digits;
  return r;
}

ClaimResult erratum(std::string evidence, std::string correction, std::string erratum_class, long digits) {
  if (std::find(kErratumClasses.begin(), kErratumClasses.end(), erratum_class) == kErratumClasses.end())
    throw std::logic_error("erratum class '" + erratum_class + "' is not one of kErratumClasses");
  ClaimResult r;
  r.verdict = Verdict::erratum;
  r.evidence = std::move(evidence);
  r.correction = std::move(correction);
  r.erratum_class = std::move(erratum_class);
  r.digits = digits;
  return r;
}

ClaimResult wording(std::string evidence, std::string replacement, std::string wording_class, long digits) {
  if (std::find(kWordingClasses.begin(), kWordingClasses.end(), wording_class) == kWordingClasses.end())
    throw std::logic_error("wording class '" + wording_class + "' is not one of kWordingClasses");
  ClaimResult r;
  r.verdict = Verdict::wording;
  r.evidence = std::move(evidence);
  r.correction = std::move(replacement);
  r.erratum_class = std::move(wording_class);
  r.digits = digits;
  return r;
}

ClaimResult definition(std::string evidence) {
  ClaimResult r;
  r.verdict = Verdict::definition;
  r.evidence = std::move(evidence);
  return r;
}

ClaimResult undecided(std::string evidence, long digits) {
  ClaimResult r;
  r.verdict = Verdict::undecided;
  r.evidence = std::move(evidence);
  r.digits = digits;
  return r;
}

ClaimResult awaiting(std::string evidence) {
  ClaimResult r;
  r.verdict = Verdict::awaiting;
  r.evidence = std::move(evidence);
  return r;
}

bool symbolically_zero(const GiNaC::ex& e) { return GiNaC::normal(GiNaC::expand(e)).is_zero(); }

namespace {
bool atomic(const GiNaC::ex& e) {
  return GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::constant>(e) ||
         (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_nonneg_integer());
}
std::string join_sorted(std::vector<std::string> parts, const char* separator) {
  std::sort(parts.begin(), parts.end());
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? separator : "") + parts[i];
  return out;
}
}  // namespace

namespace {
// GiNaC orders the terms of sums and products by hash values that can change
// from run to run, so its own printing is not reproducible; this printer
// sorts the operands' texts instead.
std::string sorted_text(const GiNaC::ex& e) {
  using namespace GiNaC;
  auto to_string = [](const ex& x) { return sorted_text(x); };
  if (is_a<symbol>(e)) return ex_to<symbol>(e).get_name();
  if (is_a<add>(e) || is_a<mul>(e)) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const std::string part = to_string(e.op(i));
      parts.push_back(is_a<mul>(e) && is_a<add>(e.op(i)) ? "(" + part + ")" : part);
    }
    return join_sorted(parts, is_a<add>(e) ? " + " : "*");
  }
  if (is_a<power>(e)) {
    const std::string base = to_string(e.op(0)), exponent = to_string(e.op(1));
    return (atomic(e.op(0)) ? base : "(" + base + ")") + "^" + (atomic(e.op(1)) ? exponent : "(" + exponent + ")");
  }
  if (is_a<function>(e)) {
    std::vector<std::string> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(to_string(e.op(i)));
    std::string out = ex_to<function>(e).get_name() + "(";
    for (std::size_t i = 0; i < args.size(); ++i) out += (i ? ", " : "") + args[i];
    return out + ")";
  }
  std::ostringstream out;
  out << e;
  return out.str();
}
}  // namespace

// Expanded first: normal() and factor() may choose either sign for a
// numerator, but the expanded monomials are unique.
std::string to_string(const GiNaC::ex& e) { return sorted_text(GiNaC::expand(e)); }

GiNaC::ex parse_printed(const Claim& claim, const std::string& printed, const char* field, const Symbols& y,
                        const GiNaC::symtab& extra) {
  if (printed.empty()) throw std::runtime_error("record " + claim.id + " has no " + field);
  GiNaC::symtab table;
  table["beta"] = y.beta;
  table["alpha"] = y.alpha;
  table["Omega"] = y.Omega;
  table["f"] = y.f;
  table["K"] = y.K;
  table["s"] = y.s;
  table["nu"] = y.nu;
  table["sigma"] = y.sigma;
  table["Pi"] = GiNaC::Pi;
  table["i"] = GiNaC::I;
  table["q"] = y.q;
  table["p"] = y.p;
  table["tau"] = y.tau;
  table["theta"] = y.theta;
  for (const auto& [name, value] : extra) table[name] = value;
  GiNaC::parser reader(table, true);  // strict: an unknown name is an error
  try {
    // xi enters through xi = s^4, so that xi^(3/4) = s^3 simplifies exactly.
    std::string text = printed;
    for (std::size_t at = text.find("xi"); at != std::string::npos; at = text.find("xi", at + 6))
      text.replace(at, 2, "(s^4)");
    return reader(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(field) + " of " + claim.id + " does not parse: " + e.what());
  }
}

GiNaC::ex printed_closed_form(const Claim& claim, const Symbols& y) {
  return parse_printed(claim, claim.closed_form, "closed form", y);
}
GiNaC::ex printed_condition(const Claim& claim, const Symbols& y) {
  return parse_printed(claim, claim.condition, "condition", y);
}

GiNaC::ex defined_symbol(const Claim& claim, const Symbols& y) {
  if (claim.defines == "f") return y.f;
  if (claim.defines == "xi") return y.xi();
  if (claim.defines == "Omega") return y.Omega;
  throw std::runtime_error("record " + claim.id + " defines no symbol");
}

std::optional<std::pair<GiNaC::ex, GiNaC::ex>> stationary_point_on_line(const Symbols& y, const GiNaC::ex& angle) {
  using namespace GiNaC;
  const ex C = y.C(angle, y.f);
  const ex f_on_level = lsolve(C == 0, y.f);
  const ex tangency = numer(normal(y.d_dxi(C).subs(y.f == f_on_level)));
  // The tangency is s^k times a polynomial in s; its positive root.
  ex reduced = expand(tangency);
  while (reduced.coeff(y.s, 0).is_zero() && reduced.degree(y.s) > 0) reduced = expand(normal(reduced / y.s));
  if (reduced.degree(y.s) != 1) return std::nullopt;
  const ex s_point = normal(-reduced.coeff(y.s, 0) / reduced.coeff(y.s, 1));
  const ex f_point = normal(f_on_level.subs(y.s == s_point));
  if (!s_point.info(info_flags::positive) || !f_point.info(info_flags::positive)) return std::nullopt;
  return std::make_pair(s_point, f_point);
}

namespace {
thread_local const std::map<std::string, const Claim*>* substituted_records = nullptr;
}

SubstitutedRecords::SubstitutedRecords(const std::map<std::string, const Claim*>& records)
    : previous_(substituted_records) {
  substituted_records = &records;
}
SubstitutedRecords::~SubstitutedRecords() { substituted_records = previous_; }

const Claim& referenced(const Claim& from, const std::string& id) {
  if (substituted_records)
    if (auto it = substituted_records->find(id); it != substituted_records->end()) return *it->second;
  const Claim* c = find_claim(id);
  if (!c) throw std::runtime_error("record " + from.id + " refers to the unknown record " + id);
  return *c;
}

std::vector<Interval> range_grid(const Claim& claim, const std::vector<std::string>& range, int n, bool open_low) {
  if (range.size() != 2 || n < 2) throw std::runtime_error("record " + claim.id + " has no [lo, hi] range");
  const Interval lo = decimal_interval(claim, range[0]), hi = decimal_interval(claim, range[1]);
  std::vector<Interval> out;
  for (int k = open_low ? 1 : 0; k < n; ++k) out.push_back(lo + (hi - lo) * k / (n - 1));
  return out;
}

GiNaC::ex simplify_positive_powers(const GiNaC::ex& e) {
  using namespace GiNaC;
  struct Walk : map_function {
    ex operator()(const ex& x) override {
      const ex y = x.map(*this);
      if (!is_a<power>(y)) return y;
      const ex base = y.op(0), exponent = y.op(1);
      if (is_a<mul>(base) && base.info(info_flags::positive)) {
        ex out = 1;
        for (std::size_t i = 0; i < base.nops(); ++i) out *= (*this)(pow(base.op(i), exponent));
        return out;
      }
      if (is_a<power>(base) && base.op(0).info(info_flags::positive)) return pow(base.op(0), base.op(1) * exponent);
      return y;
    }
  } walk;
  return walk(e);
}

std::string asserted_agreement(long agree, long tolerance, const std::string& what) {
  if (agree < tolerance)
    throw std::runtime_error(what + " agree to " + std::to_string(agree) + " digits, below the tolerance of " +
                             std::to_string(tolerance));
  return std::to_string(agree) + " digits (tolerance " + std::to_string(tolerance) + ")";
}

std::string show(const Interval& x, long digits) { return format_real(midpoint(x), digits); }

Interval decimal_interval(const Claim& claim, const std::string& text) {
  const auto d = ExactDecimal::parse(text);
  if (!d) throw std::runtime_error("record " + claim.id + ": '" + text + "' is not a decimal");
  return d->to_interval();
}

ClaimResult compare_closed_form(const Claim& claim, const Symbols& y, const GiNaC::ex& derived,
                                const std::string& evidence, long digits) {
  const GiNaC::ex printed = printed_closed_form(claim, y);
  if (symbolically_zero(printed - derived)) return holds(evidence, digits);
  const GiNaC::ex in_xi = GiNaC::normal(derived);
  return erratum("GiNaC: the printed " + claim.closed_form + " differs from the derived " + to_string(in_xi) +
                     " (in s = xi^(1/4)); difference " + to_string(GiNaC::normal(printed - derived)),
                 to_string(in_xi) + " (with s = xi^(1/4))", "typo", digits);
}


}  // namespace qwell::verify
