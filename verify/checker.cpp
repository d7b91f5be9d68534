#include "checker.hpp"

#include <algorithm>
#include <stdexcept>

#include "check_support.hpp"
#include "printed_numbers.hpp"
#include "simulation_claims.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::verify {

namespace {

// The rule perturbation of a constant record: the paper's formula (or, with
// no paper route, the first route) shifted by 10^-kShiftDigits relative. A
// route that agrees with the true value to d digits agrees with the shifted
// one to min(d, kShiftDigits): the comparison below sees the shift exactly
// when its tolerance is finer than it.
constexpr long kShiftDigits = 20;
const char* const kShiftedFormula = "the compared formula shifted by 1e-20 (relative)";

const CheckTable& derivation_checks() {
  static const CheckTable table = [] {
    CheckTable t;
    add_model_equation_checks(t);
    add_action_angle_checks(t);
    add_saddle_mechanism_checks(t);
    add_maximum_mechanism_checks(t);
    add_coexistence_checks(t);
    add_envelope_checks(t);
    add_appendix_checks(t);
    add_stationary_point_checks(t);
    add_root_statement_checks(t);
    add_citation_checks(t);
    add_monotonicity_checks(t);
    add_figure_region_checks(t);
    add_response_curve_checks(t);
    add_abstract_conclusion_checks(t);
    rule_perturbations()["kind:constant"] = {kShiftedFormula};
    add_simulation_rule_perturbations();
    return t;
  }();
  return table;
}

std::string brief(const Interval& x, long shown = 10) {
  CertifiedValue v = describe(x, shown);
  return v.certified ? v.value : format_real(midpoint(x), shown) + " (not certified to " + std::to_string(shown) + " digits)";
}

// Truncation and last-place slips are rounding errors; a number off by
// more than that is a typo.
std::string printed_erratum_class(const PrintedClass& cls) {
  return cls.kind == PrintedClass::Kind::wrong ? "typo" : "wrong rounding";
}

// A printed decimal against the certified value of `quantity`.
struct PrintedCheck {
  PrintedClass cls;
  std::string value;  // certified, to more digits than printed
};
PrintedCheck check_printed(const std::string& quantity, const std::string& printed, long digits) {
  CallResult r = evaluate_call(parse_call(quantity), digits);
  if (!r.value.certified) throw std::runtime_error("could not certify " + quantity);
  const long shown = ExactDecimal::parse(printed)->significant_digits() + 6;
  return {classify_printed(printed, r.value.enclosure), brief(r.value.enclosure, shown)};
}

ClaimResult printed_claim(const Claim& c, const CheckContext& context) {
  const PrintedCheck p = check_printed(c.quantity, c.printed, context.digits);
  const std::string evidence =
      c.source + " prints " + c.printed + "; certified " + c.quantity + " = " + p.value + "...";
  if (p.cls.kind == PrintedClass::Kind::correctly_rounded)
    return holds(evidence + ", correctly rounded", context.digits);
  ClaimResult r = erratum(evidence + "; correctly rounded: " + p.cls.correct + " (" + p.cls.erratum_class() + ")",
                          c.quantity + " ~ " + p.cls.correct, printed_erratum_class(p.cls), context.digits);
  r.detail = p.cls.erratum_class();
  return r;
}

// A route is independent of the paper's formula unless the record names it
// among the routes that reduce to it through identities the engine's code
// uses (`reduces_to_paper`: 4 sqrt2 K(i)/(3 pi) is beta_from_k of sqrt2 K(i)
// = K(1/sqrt2); 4/(3 beta) = pi/K); those agree by construction and decide
// nothing.
bool independent_of_paper(const RouteSpec& r, const Claim& c) {
  if (r.id == c.paper_route) return false;
  return std::find(c.reduces_to_paper.begin(), c.reduces_to_paper.end(), r.id) == c.reduces_to_paper.end();
}

ClaimResult constant_claim(const Claim& c, const CheckContext& context) {
  const ConstantSpec* spec = find_constant(c.constant);
  if (!spec) throw std::runtime_error("unknown constant " + c.constant);
  ConstantEngine& engine = shared_engine(context.digits);
  ConstantReport report = engine.evaluate(*spec);
  for (const std::string& id : c.reduces_to_paper)
    if (std::none_of(spec->routes.begin(), spec->routes.end(), [&](const RouteSpec& r) { return r.id == id; }))
      throw std::runtime_error("record " + c.id + ": " + c.constant + " has no route '" + id + "'");
  if (!c.paper_route.empty() &&
      std::none_of(spec->routes.begin(), spec->routes.end(), [&](const RouteSpec& r) { return r.id == c.paper_route; }))
    throw std::runtime_error("record " + c.id + ": " + c.constant + " has no route '" + c.paper_route + "'");
  const bool shifted = context.rule == kShiftedFormula;
  const std::string compared = c.paper_route.empty() ? report.routes.front().spec->id : c.paper_route;
  // Each route: what it computes, whether it is independent of the paper's
  // formula (computed), and its agreement with the compared formula against
  // a stated tolerance.
  std::string routes;
  long deciding = 0, agreeing = 0;
  for (const auto& r : report.routes) {
    if (!r.ran) continue;
    const bool paper = r.spec->id == c.paper_route;
    const bool independent = !paper && r.spec->id != compared && independent_of_paper(*r.spec, c);
    const bool estimate = r.spec->kind == RouteKind::estimate;
    const long tolerance = estimate ? std::min(context.digits, r.spec->estimate_digits) - 3 : context.digits - 2;
    const long agree = shifted && r.spec->id != compared ? std::min(r.digits, kShiftDigits) : r.digits;
    std::string label = paper ? " [the paper's formula]" : independent ? " [independent of it]" : c.paper_route.empty() ? "" : " [reduces to it]";
    routes += (routes.empty() ? "" : "; ") + r.spec->formula + label + (estimate ? " (estimate)" : "") + ": " +
              std::to_string(agree) + " digits (tolerance " + std::to_string(tolerance) + ")";
    if (independent) {
      ++deciding;
      agreeing += agree >= tolerance;
    }
  }
  const std::string evidence = c.constant + " = " + brief(report.value.enclosure, 20) + "... certified to " +
                               std::to_string(context.digits) + " digits by " +
                               std::to_string(report.certified_routes_run) + " certified routes; " +
                               std::to_string(deciding) + " route(s) independent of " +
                               (c.paper_route.empty() ? "the first" : "the paper's formula") + " decide: " + routes;
  if (!report.value.certified || report.certified_routes_run < 2) {
    ClaimResult r;
    r.verdict = Verdict::unverified;
    r.evidence = evidence;
    return r;
  }
  if (!report.consistent || agreeing < deciding)
    return erratum("routes disagree: " + evidence, "", "wrong claim", context.digits);
  if (deciding == 0)
    return undecided("no route independent of the paper's formula ran, so its agreements decide nothing: " + evidence +
                         "; an independent route (a quadrature, an integrated orbit, a root of the defining equation) "
                         "would decide it",
                     context.digits);
  return holds(evidence, context.digits);
}

Mechanism mechanism_from_name(const std::string& name) {
  for (Mechanism m : {Mechanism::maximum_zero, Mechanism::saddle, Mechanism::maximum_pi})
    if (mechanism_name(m) == name) return m;
  return Mechanism::none;
}

// "Escape through <mechanism> at (Omega, f)": on or beyond the analytic
// threshold, through that mechanism? "On" allows the printed f to be the
// threshold rounded to the digits printed.
ClaimResult escape_parameter_claim(const Claim& c, const CheckContext& context) {
  PrecisionScope scope(bits_for_digits(context.digits));
  const WellParameters w = well_parameters(scope.precision());
  const auto Omega_d = *ExactDecimal::parse(c.Omega), f_d = *ExactDecimal::parse(c.f);
  const Interval Omega = Omega_d.to_interval(), f = f_d.to_interval();
  const EscapeThreshold t = escape_amplitude(Omega, w);
  const MaximalEnergy m = maximal_transient_energy(Omega, f, w);
  const std::string at = "(Omega, f) = (" + c.Omega + ", " + c.f + ")";
  const std::string threshold = "the escape threshold at Omega = " + c.Omega + " is f_esc = " + brief(t.f) + " (" +
                                mechanism_name(t.mechanism) + ")";
  const bool mechanism_right = mechanism_from_name(c.mechanism) == t.mechanism;
  const bool beyond = m.escaped;
  const auto rounded_threshold = round_to_digits(t.f, f_d.significant_digits());
  const bool on_threshold = rounded_threshold && ExactDecimal::parse(*rounded_threshold)->compare_exact(f_d) == 0;
  if (mechanism_right && (beyond || on_threshold))
    return holds(threshold + (beyond ? ", and f lies beyond it (xi_tilde = 1)"
                                     : ", which rounds to the printed f = " + c.f +
                                           " at its digits (the printed f itself is just below it: xi_tilde = " +
                                           brief(m.xi, 6) + ")"),
                 context.digits);
  std::string evidence = threshold + "; at " + at + " the LPT reaches xi_tilde = " + brief(m.xi) + " on the " +
                         mechanism_name(m.mechanism) + " branch" + (m.escaped ? " (escape)" : ", inside the well");
  std::string correction;
  if (!mechanism_right)
    correction = "at Omega = " + c.Omega + " escape is through the " + mechanism_name(t.mechanism) + ", at f >= " +
                 brief(t.f, 6) + "; at f = " + c.f + " the maximal energy is xi_tilde = " + brief(m.xi, 4) +
                 (m.escaped ? "" : " (a type II bifurcation, not escape)");
  else
    correction = "escape through the " + c.mechanism + " at Omega = " + c.Omega + " needs f >= " + brief(t.f, 6) +
                 "; at f = " + c.f + ", xi_tilde = " + brief(m.xi, 6);
  return erratum(evidence, correction, "wrong claim", context.digits);
}

// A coexistence point printed as (Omega, f): both decimals classified.
ClaimResult coexistence_parameter_claim(const Claim& c, const CheckContext& context) {
  const std::string amplitude = c.coexistence == "Omega_star" ? "f_star" : "f_hat";
  const PrintedCheck w = check_printed(c.coexistence, c.Omega, context.digits);
  const PrintedCheck f = check_printed(amplitude, c.f, context.digits);
  const std::string evidence = c.coexistence + " = " + w.value + "... (printed " + c.Omega + "), " + amplitude +
                               " = " + f.value + "... (printed " + c.f + ")";
  if (w.cls.kind == PrintedClass::Kind::correctly_rounded && f.cls.kind == PrintedClass::Kind::correctly_rounded)
    return holds(evidence + ": both correctly rounded", context.digits);
  std::string classes;
  if (w.cls.kind != PrintedClass::Kind::correctly_rounded) classes += c.coexistence + ": " + w.cls.erratum_class();
  if (f.cls.kind != PrintedClass::Kind::correctly_rounded)
    classes += std::string(classes.empty() ? "" : "; ") + amplitude + ": " + f.cls.erratum_class();
  const bool typo = w.cls.kind == PrintedClass::Kind::wrong || f.cls.kind == PrintedClass::Kind::wrong;
  ClaimResult r = erratum(evidence + "; " + classes,
                          "(Omega, f) = (" + w.cls.correct + ", " + f.cls.correct + ") to the printed digits",
                          typo ? "typo" : "wrong rounding", context.digits);
  r.detail = classes;
  return r;
}

}  // namespace

ClaimResult check_claim(const Claim& claim, const CheckContext& context) {
  ClaimResult r;
  try {
    if (claim.kind == "derivation") {
      auto it = derivation_checks().find(claim.check);
      if (it == derivation_checks().end()) throw std::runtime_error("no route named '" + claim.check + "'");
      r = it->second(claim, context);
    } else if (claim.kind == "printed") {
      r = printed_claim(claim, context);
    } else if (claim.kind == "constant") {
      r = constant_claim(claim, context);
    } else if (claim.kind == "parameter_set") {
      r = claim.coexistence.empty() ? escape_parameter_claim(claim, context) : coexistence_parameter_claim(claim, context);
    } else if (claim.kind == "simulation") {
      r = decide_simulation_claim(claim, context);
    } else if (auto it = derivation_checks().find("kind:" + claim.kind); it != derivation_checks().end()) {
      r = it->second(claim, context);
    } else {
      throw std::runtime_error("unknown claim kind '" + claim.kind + "'");
    }
  } catch (const std::exception& e) {
    r = ClaimResult{};
    r.verdict = Verdict::unverified;
    r.evidence = std::string("the checker failed: ") + e.what();
  }
  // A definition checked consistent is not a claim of the paper's: counted as neither holds nor erratum.
  if (claim.role == "definition" && r.verdict == Verdict::holds) {
    r.verdict = Verdict::definition;
    r.evidence = "a definition, consistent: " + r.evidence;
  }
  r.claim = &claim;
  return r;
}

std::vector<ClaimResult> run_checks(const std::vector<Claim>& claims, const CheckContext& context,
                                    const std::vector<std::string>& only) {
  derivation_checks();  // registers the rule perturbations too
  std::vector<ClaimResult> out;
  for (const auto& c : claims) {
    if (!only.empty() && std::find(only.begin(), only.end(), c.id) == only.end()) continue;
    out.push_back(check_claim(c, context));
  }
  // A same_as link says two records are one slip counted twice: both must be
  // errata, or both the same wording slip.
  for (auto& r : out) {
    if (r.claim->same_as.empty()) continue;
    auto target = std::find_if(out.begin(), out.end(), [&](const ClaimResult& x) { return x.claim->id == r.claim->same_as; });
    const Verdict other = target != out.end() ? target->verdict : check_claim(referenced(*r.claim, r.claim->same_as), context).verdict;
    const bool slip = r.verdict == Verdict::erratum || r.verdict == Verdict::wording;
    if (!slip || other != r.verdict) {
      r.evidence = "the catalogue links this record to " + r.claim->same_as + " as one slip, but the verdicts are " +
                   verdict_name(r.verdict) + " and " + verdict_name(other) + "; " + r.evidence;
      r.verdict = Verdict::unverified;
    }
  }
  return out;
}

long distinct_errata(const std::vector<ClaimResult>& results) {
  return std::count_if(results.begin(), results.end(), [](const ClaimResult& r) {
    return r.verdict == Verdict::erratum && r.claim->same_as.empty();
  }) + std::count_if(results.begin(), results.end(), [&](const ClaimResult& r) {
    // A linked erratum whose first record was not run (--only) still counts once.
    return r.verdict == Verdict::erratum && !r.claim->same_as.empty() &&
           std::none_of(results.begin(), results.end(), [&](const ClaimResult& x) { return x.claim->id == r.claim->same_as; });
  });
}

std::map<Verdict, long> count_verdicts(const std::vector<ClaimResult>& results) {
  std::map<Verdict, long> counts;
  for (Verdict v : kVerdicts) counts[v] = 0;
  for (const auto& r : results) ++counts[r.verdict];
  return counts;
}

}  // namespace qwell::verify
