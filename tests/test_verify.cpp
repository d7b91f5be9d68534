// The checker is itself checked: true claims hold, corrupted ones are
// errata with the right correction, and nothing is decided in advance.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "catalogue.hpp"
#include "check_support.hpp"
#include "checker.hpp"
#include "mutations.hpp"
#include "printed_numbers.hpp"
#include "qwell/model/function_catalogue.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/working_precision.hpp"
#include "report.hpp"

namespace qwell::verify {

namespace {
Claim claim(const std::string& id) {
  const auto& all = claims();
  auto it = std::find_if(all.begin(), all.end(), [&](const Claim& c) { return c.id == id; });
  EXPECT_NE(it, all.end()) << id;
  return *it;
}
const CheckContext kContext{50, ""};
}  // namespace

TEST(Checker, TrueClaimsHold) {
  for (const char* id : {"eq22-saddle-amplitude", "eq31-cardano", "eq21-Omega-hat-printed", "eq16-alpha",
                         "eq11-first-integral", "A5-nome-series"}) {
    ClaimResult r = check_claim(claim(id), kContext);
    EXPECT_EQ(r.verdict, Verdict::holds) << id << ": " << r.evidence;
  }
}

TEST(Checker, AWrongClosedFormIsAnErratumWithTheDerivedForm) {
  Claim c = claim("eq22-saddle-amplitude");
  c.closed_form = "8*beta^3/(9*alpha)*Omega^3";
  ClaimResult r = check_claim(c, kContext);
  ASSERT_EQ(r.verdict, Verdict::erratum) << r.evidence;
  EXPECT_NE(r.correction.find("8/27"), std::string::npos) << r.correction;

  Claim d = claim("eq29-mm0-escape");
  d.closed_form = "2/alpha*(1 + beta*Omega)";
  ClaimResult s = check_claim(d, kContext);
  ASSERT_EQ(s.verdict, Verdict::erratum);
  EXPECT_NE(s.correction.find("-2*Omega*alpha^(-1)*beta"), std::string::npos) << s.correction;
}

TEST(Checker, AMalformedClosedFormIsUnverifiedNotAPass) {
  Claim c = claim("eq20-saddle-energy");
  c.closed_form = "(2*beta/3)^4*Omegaa^4";
  EXPECT_EQ(check_claim(c, kContext).verdict, Verdict::unverified);
}

namespace {
// Decimal string arithmetic for the test, independent of MPFR: the
// significand digits of a 20-digit value, and helpers on 4-digit prefixes.
struct FourDigits {
  std::string prefix;  // "0.dddd" for a value in [0.1, 1)
  int next_digit;      // the fifth significant digit
};
FourDigits four_digits(const std::string& value) {
  EXPECT_EQ(value.substr(0, 2), "0.") << value;
  EXPECT_NE(value[2], '0') << value;
  return {value.substr(0, 6), value[6] - '0'};
}
// prefix + k units in its last place, for a prefix 0.dddd.
std::string add_units(const std::string& prefix, int k) {
  int n = std::stoi(prefix.substr(2)) + k;
  std::string digits = std::to_string(n);
  return "0." + std::string(4 - digits.size(), '0') + digits;
}
}  // namespace

TEST(Checker, PrintedDecimalsAreClassified) {
  // The certified f* to 20 digits; its 4-digit rounding and truncation by
  // string arithmetic here, then the classifier must agree.
  const CallResult fstar = evaluate_call(parse_call("f_star"), 20);
  const FourDigits d = four_digits(fstar.value.value);
  const std::string truncated = d.prefix;
  const std::string rounded = d.next_digit >= 5 ? add_units(d.prefix, 1) : d.prefix;
  struct Case {
    std::string printed;
    Verdict verdict;
    std::string cls;
  };
  std::vector<Case> cases = {{rounded, Verdict::holds, ""},
                             {add_units(rounded, 1), Verdict::erratum, "off by 1 unit in the last printed place"},
                             {add_units(rounded, -3), Verdict::erratum, "off by -3 units in the last printed place"},
                             {add_units(rounded, 5), Verdict::erratum, "wrong"}};
  if (truncated != rounded) cases.push_back({truncated, Verdict::erratum, "truncated rather than rounded"});
  for (const Case& k : cases) {
    Claim c = claim("eq32-f-star-printed");
    c.printed = k.printed;
    ClaimResult r = check_claim(c, kContext);
    EXPECT_EQ(r.verdict, k.verdict) << k.printed << ": " << r.evidence;
    EXPECT_EQ(r.detail, k.cls) << k.printed;
    if (k.verdict == Verdict::erratum) {
      EXPECT_EQ(r.erratum_class, k.cls == "wrong" ? "typo" : "wrong rounding") << k.printed;
    }
    if (k.verdict == Verdict::erratum) {
      EXPECT_EQ(r.correction, "f_star ~ " + rounded);
    }
  }
}

TEST(Checker, ParameterSetsAreJudgedAgainstTheThreshold) {
  // The MM0 threshold at the Fig. 6 frequency, to 6 digits.
  const std::string threshold = evaluate_call(parse_call("f_m0(1.115)"), 6).value.value;
  Claim beyond = claim("fig6-parameters");
  beyond.f = "0.26";  // above the threshold
  EXPECT_EQ(check_claim(beyond, kContext).verdict, Verdict::holds);
  Claim wrong_mechanism = beyond;
  wrong_mechanism.mechanism = "SM";
  ClaimResult r = check_claim(wrong_mechanism, kContext);
  EXPECT_EQ(r.verdict, Verdict::erratum);
  EXPECT_NE(r.correction.find("MM0"), std::string::npos) << r.correction;
  // As printed, f = 0.255 lies below the MM0 threshold.
  ASSERT_LT(std::stod(threshold), 0.26);
  ASSERT_GT(std::stod(threshold), 0.255);
  ClaimResult printed = check_claim(claim("fig6-parameters"), kContext);
  EXPECT_EQ(printed.verdict, Verdict::erratum);
  EXPECT_NE(printed.correction.find("needs f >= " + threshold), std::string::npos) << printed.correction;
}

TEST(Checker, WholeCatalogueIsDecidedAndStableAcrossPrecisions) {
  const auto low = run_checks(claims(), {50, ""});
  const auto high = run_checks(claims(), {150, ""});
  ASSERT_EQ(low.size(), claims().size());
  for (std::size_t i = 0; i < low.size(); ++i) {
    EXPECT_NE(low[i].verdict, Verdict::unverified) << low[i].claim->id << ": " << low[i].evidence;
    EXPECT_EQ(low[i].verdict, high[i].verdict) << low[i].claim->id;
  }
  const auto counts = count_verdicts(low);
  EXPECT_GT(counts.at(Verdict::holds), 0);
  EXPECT_GT(counts.at(Verdict::erratum), 0);
  EXPECT_NE(summary_line(low).find(std::to_string(low.size()) + " claims"), std::string::npos);
}

// Decided from the committed reference runs (tables/simulation) over their robustness sets (issue 24): a final
// verdict, undecided where the set flips it, never left awaiting.
TEST(Checker, SimulationClaimsAreDecidedFromTheCommittedRuns) {
  for (const char* id : {"fig13-simulation", "fig14-simulation", "fig15-simulation"}) {
    const ClaimResult r = check_claim(claim(id), kContext);
    EXPECT_TRUE(r.verdict == Verdict::holds || r.verdict == Verdict::erratum || r.verdict == Verdict::undecided)
        << id << ": " << verdict_name(r.verdict);
    EXPECT_FALSE(r.perturbations.empty()) << id;
  }
}

// The abstract's "complete" and Sec. 8's "good" agreement (separate records, not one slip) hold exactly when
// every Sec. 7 prediction holds, are errata when one is, and are undecided otherwise; the chaotic-saddle
// sentence gets a final verdict.
TEST(Checker, SummaryAgreementFollowsTheSec7Verdicts) {
  bool any_fails = false, all_hold = true;
  for (const char* id : {"fig13-simulation", "fig14-simulation", "fig15-simulation", "sec7-response-agreement"}) {
    const Verdict v = check_claim(claim(id), kContext).verdict;
    any_fails = any_fails || v == Verdict::erratum;
    all_hold = all_hold && v == Verdict::holds;
  }
  const Verdict expected = all_hold ? Verdict::holds : any_fails ? Verdict::erratum : Verdict::undecided;
  for (const char* id : {"abstract-agreement", "sec8-agreement"})
    EXPECT_EQ(check_claim(claim(id), kContext).verdict, expected) << id;
  EXPECT_TRUE(claim("sec8-agreement").same_as.empty());
  const Verdict chaotic = check_claim(claim("sec8-chaotic-saddle"), kContext).verdict;
  EXPECT_TRUE(chaotic == Verdict::holds || chaotic == Verdict::erratum || chaotic == Verdict::undecided);
}

namespace {
Verdict verdict_of(const Claim& c) {
  const ClaimResult r = check_claim(c, kContext);
  EXPECT_NE(r.verdict, Verdict::unverified) << c.id << ": " << r.evidence;
  return r.verdict;
}
}  // namespace

// Each new kind of check, fed a mutated record, must change its verdict.
TEST(ProseChecks, StationaryPointCountsAreCounted) {
  // On nu = pi at f = f_s the stationary condition is, in t = xi^(1/4)/(beta
  // Omega), t^3 - (3/4) t^2 + 1/27 = (t - 2/3)(t^2 - t/12 - 1/18): two
  // positive roots: one centre plus one saddle. "The single stationary point"
  // of system (19), the saddle the LPT passes, is unique: wording, not wrong.
  Claim c = claim("sec41-single-stationary-point");
  const ClaimResult single = check_claim(c, kContext);
  EXPECT_EQ(single.verdict, Verdict::wording) << single.evidence;
  EXPECT_EQ(single.erratum_class, "wording");
  EXPECT_FALSE(single.correction.empty());
  c.centres = 1;
  EXPECT_EQ(verdict_of(c), Verdict::holds);
  c.saddles = 2;  // a wrong count
  EXPECT_EQ(verdict_of(c), Verdict::erratum);
  // Sec. 4.2's sentence: the LPT reaches nu = 0 without passing the saddle.
  Claim zero = claim("sec42-no-saddle-on-nu0");
  EXPECT_EQ(verdict_of(zero), Verdict::holds);
  CheckContext below = kContext;
  below.rule = "amplitudes below f_s (0.99 f_s)";
  EXPECT_EQ(check_claim(zero, below).verdict, Verdict::erratum);
}

TEST(ProseChecks, RootStatementsOfEq28) {
  EXPECT_EQ(verdict_of(claim("eq28-plus-two-roots")), Verdict::holds);
  EXPECT_EQ(verdict_of(claim("eq28-minus-one-root")), Verdict::holds);
  Claim c = claim("eq28-plus-two-roots");
  c.count = 1;
  EXPECT_EQ(verdict_of(c), Verdict::erratum);
  Claim larger = claim("eq28-larger-root");
  EXPECT_EQ(verdict_of(larger), Verdict::erratum);
  larger.region = "f<f_s";  // where both roots exist
  EXPECT_EQ(verdict_of(larger), Verdict::holds);
}

TEST(ProseChecks, CitationsAreRederivedFromExactlyTheCitedEquations) {
  EXPECT_EQ(verdict_of(claim("sec41-eq22-citation")), Verdict::holds);
  EXPECT_EQ(verdict_of(claim("sec53-eq32-citation")), Verdict::holds);
  EXPECT_EQ(verdict_of(claim("sec53-eq31-citation")), Verdict::holds);
  // f_hat = f_s(Omega_hat): Eq. (21) into Eq. (22), not Eq. (22) into Eq. (20).
  const ClaimResult wrong = check_claim(claim("sec41-eq23-citation"), kContext);
  ASSERT_EQ(wrong.verdict, Verdict::erratum) << wrong.evidence;
  EXPECT_EQ(wrong.erratum_class, "wrong citation");
  EXPECT_NE(wrong.correction.find("Eq. (21) into Eq. (22)"), std::string::npos) << wrong.correction;
  Claim fixed = claim("sec41-eq23-citation");
  fixed.cites = {"eq21-Omega-hat", "eq22-saddle-amplitude"};
  EXPECT_EQ(verdict_of(fixed), Verdict::holds);
  Claim miscited = claim("sec41-eq22-citation");
  miscited.cites = {"eq21-Omega-hat", "eq19-saddle-system"};  // a wrong citation
  EXPECT_EQ(verdict_of(miscited), Verdict::erratum);
  // Both printed lines of Eq. (24) fix a point (the saddle energy), not
  // Eq. (25): the citation holds only after eq24's correction, one slip with it.
  const ClaimResult eq25 = check_claim(claim("sec42-eq25-citation"), kContext);
  EXPECT_EQ(eq25.verdict, Verdict::erratum) << eq25.evidence;
  EXPECT_NE(eq25.evidence.find("only after the correction of eq24-mm0-conditions"), std::string::npos) << eq25.evidence;
  EXPECT_EQ(claim("sec42-eq25-citation").same_as, "eq24-mm0-conditions");
  // Eq. (27) comes from the first line of Eq. (26), not from Eq. (24).
  Claim eq27 = claim("sec43-eq27-citation");
  EXPECT_EQ(verdict_of(eq27), Verdict::erratum);
  eq27.cites = {"eq26-mmpi-conditions"};
  const ClaimResult from26 = check_claim(eq27, kContext);
  EXPECT_NE(from26.evidence.find("only after the correction of eq26-mmpi-conditions"), std::string::npos) << from26.evidence;
  Claim signs = claim("eq28-inversion-citation");
  EXPECT_EQ(verdict_of(signs), Verdict::holds);
  signs.signs = {"+", "-"};
  EXPECT_EQ(verdict_of(signs), Verdict::erratum);
}

TEST(ProseChecks, MonotonicityAndRegions) {
  Claim hardening = claim("fig2-hardening");
  EXPECT_EQ(verdict_of(hardening), Verdict::holds);
  hardening.direction = "decreasing";
  EXPECT_EQ(verdict_of(hardening), Verdict::erratum);
  Claim descending = claim("sec43-fig8-descending");
  EXPECT_EQ(verdict_of(descending), Verdict::holds);
  descending.of = "eq27-mmpi-amplitude";
  EXPECT_EQ(verdict_of(descending), Verdict::erratum);
  // Yellow is the escape region in Sec. 4.3; Sec. 5 gives it to the safe
  // basin. Judged symmetrically: neither sentence wins by catalogue order.
  Claim yellow = claim("sec43-fig8-yellow");
  EXPECT_EQ(verdict_of(yellow), Verdict::undecided);
  yellow.region = "safe";  // a swapped region
  EXPECT_EQ(verdict_of(yellow), Verdict::erratum);
  Claim safe = claim("sec5-safe-basin-yellow");
  EXPECT_EQ(verdict_of(safe), Verdict::undecided);
  safe.colour = "blue";
  EXPECT_EQ(verdict_of(safe), Verdict::holds);
  safe.energy = "1";
  EXPECT_EQ(verdict_of(safe), Verdict::erratum);
}

TEST(ProseChecks, ResponseCurveIntersections) {
  // f* = 0.2217...: for f above it the jump at Omega_jump leaves the well
  // (type I through the SM), below it the jump stays inside (type II).
  EXPECT_EQ(verdict_of(claim("sec6-left-horizontal")), Verdict::holds);
  // An escape labelled type II: Secs. 1 and 4 define type I as its
  // particular case xi_tilde = 1, so the label is terminology, not an erratum.
  Claim jump = claim("sec6-vertical-jump");
  const ClaimResult label = check_claim(jump, kContext);
  EXPECT_EQ(label.verdict, Verdict::wording) << label.evidence;
  EXPECT_EQ(label.erratum_class, "terminology");
  jump.amplitudes = {"0.1"};
  EXPECT_EQ(verdict_of(jump), Verdict::holds);
  jump.amplitudes = {"0.25", "0.5"};
  jump.bifurcation = "I";
  EXPECT_EQ(verdict_of(jump), Verdict::holds);
  Claim right = claim("sec6-right-vertical");
  EXPECT_EQ(verdict_of(right), Verdict::erratum);
  right.mechanism = "SM";
  right.amplitudes = {"0.25", "0.5"};
  EXPECT_EQ(verdict_of(right), Verdict::holds);
}

TEST(ProseChecks, EnvelopeSegmentsAndEqualities) {
  Claim segments = claim("fig11-segments");
  EXPECT_EQ(verdict_of(segments), Verdict::holds);
  std::swap(segments.segments[0], segments.segments[2]);  // SM first, then MM0
  EXPECT_EQ(verdict_of(segments), Verdict::erratum);
  Claim first_term = claim("A6-first-term");
  EXPECT_EQ(verdict_of(first_term), Verdict::holds);
  first_term.relation = "=";
  const ClaimResult r = check_claim(first_term, kContext);
  EXPECT_EQ(r.verdict, Verdict::erratum);
  EXPECT_EQ(r.erratum_class, "approximation stated as equality");
  Claim injective = claim("eq28-injective");
  EXPECT_EQ(verdict_of(injective), Verdict::erratum);
}

TEST(ProseChecks, ATypoInAPrintedFormDoesNotPassSilently) {
  // The derivations read these printed forms from their records.
  struct Typo {
    const char* id;
    std::string Claim::*field;
    const char* text;
  };
  for (const Typo& t : std::vector<Typo>{
           {"eq17-resonance-manifold", &Claim::closed_form, "xi - f/2*alpha*xi^(1/4)*cos(nu) - Omega*beta*xi^(1/4)"},
           {"eq19-saddle-system", &Claim::condition, "xi - f/2*alpha*xi^(1/4) - Omega*beta*xi^(3/4)"},
           {"eq24-mm0-conditions", &Claim::condition, "xi - f/2*alpha*xi^(1/4) + Omega*beta*xi^(3/4)"},
           {"eq31-cardano", &Claim::closed_form, "3/beta*((1+sqrt(2))^(1/3)/2 + 1/(2*(1+sqrt(2))^(1/3)))"}}) {
    Claim c = claim(t.id);
    const Verdict before = verdict_of(c);
    c.*t.field = t.text;
    const ClaimResult r = check_claim(c, kContext);
    EXPECT_EQ(r.verdict, Verdict::erratum) << t.id << ": " << r.evidence;
    EXPECT_TRUE(before == Verdict::holds || r.evidence != check_claim(claim(t.id), kContext).evidence) << t.id;
  }
}

TEST(ProseChecks, SameAsLinksOnlyErrata) {
  const auto& all = claims();
  // The two records of one slip, run together: both errata, counted once.
  std::vector<Claim> pair = {claim("eq24-mm0-conditions"), claim("eq26-mmpi-conditions")};
  const auto results = run_checks(pair, kContext);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[1].verdict, Verdict::erratum);
  EXPECT_EQ(distinct_errata(results), 1);
  // Linking an erratum to a record that holds is a catalogue error, surfaced.
  std::vector<Claim> bad = {claim("eq22-saddle-amplitude"), claim("eq26-mmpi-conditions")};
  bad[1].same_as = "eq22-saddle-amplitude";
  EXPECT_EQ(run_checks(bad, kContext)[1].verdict, Verdict::unverified);
  EXPECT_FALSE(all.empty());
}

TEST(ProseChecks, EveryErratumHasAClassAndAReplacementAndEvidenceIsItsOwn) {
  const auto results = run_checks(claims(), kContext);
  std::map<std::string, std::string> seen;
  for (const auto& r : results) {
    if (r.verdict == Verdict::erratum) {
      EXPECT_NE(std::find(kErratumClasses.begin(), kErratumClasses.end(), r.erratum_class), kErratumClasses.end())
          << r.claim->id << ": '" << r.erratum_class << "'";
      EXPECT_FALSE(r.correction.empty()) << r.claim->id;
    }
    if (r.verdict == Verdict::awaiting) continue;  // the simulation owner's wording
    auto [it, fresh] = seen.emplace(r.evidence, r.claim->id);
    EXPECT_TRUE(fresh) << r.claim->id << " repeats the evidence of " << it->second;
  }
  const auto counts = count_verdicts(results);
  EXPECT_LT(distinct_errata(results), counts.at(Verdict::erratum));
  EXPECT_NE(summary_line(results).find(std::to_string(distinct_errata(results)) + " distinct errata"), std::string::npos);
}

TEST(ProseChecks, AnApproximationIntroducedAsSuchIsNotAnErratum) {
  // (A.7) is introduced as "the first order approximation of the displacement":
  // its '=' is read with that qualification.
  Claim harmonic = claim("A7-first-harmonic");
  EXPECT_EQ(verdict_of(harmonic), Verdict::holds);
  harmonic.context.clear();  // the same sentence out of its paragraph
  const ClaimResult bare = check_claim(harmonic, kContext);
  EXPECT_EQ(bare.verdict, Verdict::erratum);
  EXPECT_EQ(bare.erratum_class, "approximation stated as equality");
  // Equating the approximation with the full series is a notational slip.
  const ClaimResult series = check_claim(claim("A7-series-equality"), kContext);
  EXPECT_EQ(series.verdict, Verdict::wording) << series.evidence;
  // A '~' holds only if the neglected part is the O(eta^2) next term.
  CheckContext wrong_order = kContext;
  wrong_order.rule = "neglected term eta^4 instead of eta^2";
  EXPECT_EQ(check_claim(claim("A6-first-term"), wrong_order).verdict, Verdict::erratum);
}

TEST(Mutations, LastUnitArithmetic) {
  EXPECT_EQ(add_last_unit("0.2509", 1), "0.2510");
  EXPECT_EQ(add_last_unit("0.2509", -1), "0.2508");
  EXPECT_EQ(add_last_unit("1.000", -1), "0.999");
  EXPECT_EQ(add_last_unit("9.99", 1), "10.00");
  EXPECT_EQ(add_last_unit("1", 1), "2");
  EXPECT_EQ(add_last_unit("0", -1), "0");  // would change sign: not a perturbation
}

TEST(Mutations, PerturbationsFlipWhatTheyShould) {
  std::vector<Claim> records = {claim("eq21-Omega-hat-printed"), claim("eq22-saddle-amplitude"),
                                claim("sec43-fig8-dividing-curve"), claim("eq28-minus-one-root"),
                                claim("eq12-beta")};
  auto results = run_checks(records, kContext);
  const auto rows = run_mutations(results, kContext);
  ASSERT_EQ(rows.size(), records.size());
  for (const auto& row : rows) {
    EXPECT_GT(row.flips, 0) << row.claim->id;
    EXPECT_TRUE(row.vacuous.empty()) << row.claim->id << ": " << row.vacuous;
  }
  auto flipped = [&](std::size_t i, const std::string& what) {
    for (const auto& p : rows[i].perturbations)
      if (p.what.find(what) != std::string::npos) return p.verdict != rows[i].verdict && p.verdict != Verdict::unverified;
    ADD_FAILURE() << rows[i].claim->id << " has no perturbation '" << what << "'";
    return false;
  };
  EXPECT_TRUE(flipped(0, "printed "));                     // a printed digit
  EXPECT_TRUE(flipped(1, "closed form: 8 -> 9"));           // a coefficient
  EXPECT_TRUE(flipped(2, "rule: dividing curve 1.01 f_s")); // a moved boundary
  EXPECT_TRUE(flipped(2, "rule: MMpi above the curve"));    // a swapped branch rule
  EXPECT_TRUE(flipped(3, "count 1 -> 2"));                  // the other root count
  EXPECT_TRUE(flipped(4, "shifted by 1e-20"));              // the paper's formula moved
}

TEST(Mutations, DerivationsDecideFromTheirPrintedForms) {
  // Checks that read the record's printed form (GiNaC syntax in claims.json):
  // every one is flipped by a perturbation of that form.
  std::vector<Claim> records = {claim("eq2-equation-of-motion"), claim("sec2-eom-from-potential"),
                                claim("eq7-fourier-hamiltonian"), claim("eq10-slow-flow"),
                                claim("eq11-first-integral"),     claim("sec3-q1-of-a1"),
                                claim("sec3-lpt-level"),          claim("eq18-stationary-lines"),
                                claim("sec53-eq31-citation"),    claim("A2-angle-variable"),
                                claim("A3-angle-elliptic"),      claim("A4-inversion"),
                                claim("A8-projection")};
  auto results = run_checks(records, kContext);
  const auto rows = run_mutations(results, kContext);
  for (const auto& row : rows) EXPECT_TRUE(row.vacuous.empty()) << row.claim->id << ": " << row.vacuous;
  auto verdict_under = [&](std::size_t i, const std::string& what) {
    for (const auto& p : rows[i].perturbations)
      if (p.what.find(what) != std::string::npos) return p.verdict;
    return Verdict::unverified;
  };
  // Eq. (2) from the printed H of Eq. (4): cos in Eq. (2) read as sin, or sin in (4) as cos, and it holds.
  EXPECT_EQ(rows[0].verdict, Verdict::erratum);
  EXPECT_EQ(verdict_under(0, "closed form: cos -> sin"), Verdict::holds);
  EXPECT_EQ(verdict_under(0, "condition: sin -> cos"), Verdict::holds);
  // Eq. (7): e^{+i(n theta - Omega tau)} in the second term is the correction.
  EXPECT_EQ(rows[2].verdict, Verdict::erratum);
  EXPECT_EQ(verdict_under(2, "closed form: sign - -> + at 46"), Verdict::holds);
  // q_1 = +i a_1/2 and a level C = 1 are wrong.
  EXPECT_EQ(verdict_under(5, "closed form: sign - -> +"), Verdict::erratum);
  EXPECT_EQ(verdict_under(6, "closed form: 0 -> 1"), Verdict::erratum);
  // A citation that cites another equation than its own is wrong.
  EXPECT_EQ(verdict_under(8, "cites eq29-mm0-escape -> eq19-saddle-system"), Verdict::erratum);
  // (A.3) with E^(+1/4), (A.8) with a cosine: wrong.
  EXPECT_EQ(verdict_under(10, "closed form: sign - -> + at 17"), Verdict::erratum);
  EXPECT_EQ(verdict_under(12, "closed form: sin -> cos at 11"), Verdict::erratum);
}

TEST(Mutations, EachVacuityClassIsCaught) {
  // A check that reads nothing of its record (Eq. (1)'s, a definition, read as a claim): nothing to perturb.
  Claim reads_nothing = claim("eq1-potential");
  reads_nothing.role.clear();
  // A record with a field its check ignores: perturbed, never flipped.
  Claim ignores = reads_nothing;
  ignores.Omega = "1";
  std::vector<Claim> records = {reads_nothing, ignores};
  auto results = run_checks(records, kContext);
  ASSERT_EQ(results[0].verdict, Verdict::holds);
  const auto rows = run_mutations(results, kContext);
  EXPECT_NE(rows[0].vacuous.find("nothing the record states enters its check"), std::string::npos) << rows[0].vacuous;
  EXPECT_NE(rows[1].vacuous.find("none of its 2 perturbations"), std::string::npos) << rows[1].vacuous;
  EXPECT_EQ(results[0].verdict, Verdict::vacuous);
  EXPECT_EQ(results[1].verdict, Verdict::vacuous);
  EXPECT_EQ(count_verdicts(results).at(Verdict::holds), 0);
  // A "by every route" record whose certified routes reduce to the paper's
  // formula is decided by the independent route, and says which is which.
  const ClaimResult beta = check_claim(claim("eq12-beta"), kContext);
  EXPECT_NE(beta.evidence.find("4 sqrt2 K(i) / (3 pi) [reduces to it]"), std::string::npos) << beta.evidence;
  EXPECT_NE(beta.evidence.find("[independent of it] (estimate)"), std::string::npos) << beta.evidence;
}

TEST(Mutations, AnErratumHoldsOnItsOwnCorrection) {
  // Each erratum whose correction the catalogue's fields can express holds once it reads that way: the
  // second line of Eq. (24) dropped, (A.1) with its square root and coefficient, Eq. (14)'s argument.
  for (const char* id : {"eq24-mm0-conditions", "A1-action-integral", "eq14-orbit", "eq9-equations-of-motion",
                         "eq28-injective", "sec6-right-vertical", "sec41-eq23-citation"}) {
    const ClaimResult r = check_claim(claim(id), kContext);
    ASSERT_EQ(r.verdict, Verdict::erratum) << id;
    ASSERT_TRUE(r.corrected) << id;
    EXPECT_EQ(check_claim(*r.corrected, kContext).verdict, Verdict::holds) << id;
  }
  // A citation of an erratum holds once the cited record reads as its correction, and not before.
  const ClaimResult eq24 = check_claim(claim("eq24-mm0-conditions"), kContext);
  const Claim& cites_eq24 = claim("sec42-eq25-citation");
  EXPECT_EQ(check_claim(cites_eq24, kContext).verdict, Verdict::erratum);
  const std::map<std::string, const Claim*> corrected = {{"eq24-mm0-conditions", eq24.corrected.get()}};
  const SubstitutedRecords substituted(corrected);
  EXPECT_EQ(check_claim(cites_eq24, kContext).verdict, Verdict::holds);
}

TEST(Mutations, StatementsAsDataFlipTheirChecks) {
  // What a sentence states, moved, is caught by a computation that does not contain it.
  auto with = [](const char* id, auto change) {
    Claim c = claim(id);
    change(c);
    return verdict_of(c);
  };
  EXPECT_EQ(with("sec53-envelope-minimum", [](Claim& c) { c.coexistence = "Omega_hat"; }), Verdict::erratum);
  EXPECT_EQ(with("abstract-gradual-abrupt", [](Claim& c) { c.mechanism = "MM0"; }), Verdict::erratum);
  EXPECT_EQ(with("sec41-saddle-type", [](Claim& c) { c.line = "0"; }), Verdict::erratum);
  EXPECT_EQ(with("sec41-saddle-type", [](Claim& c) { c.centres = 1; }), Verdict::erratum);
  EXPECT_EQ(with("fig5-lpt-through-saddle", [](Claim& c) { c.amplitude = "any"; }), Verdict::erratum);
  EXPECT_EQ(with("sec43-sub-saddle", [](Claim& c) { c.region = "f>f_s"; }), Verdict::erratum);
  EXPECT_EQ(with("sec43-isolines-right-shift", [](Claim& c) { c.direction = "decreasing"; }), Verdict::erratum);
  EXPECT_EQ(with("fig8-escape-level-line", [](Claim& c) { c.printed = "0.5"; }), Verdict::erratum);
  EXPECT_EQ(with("eq15-fourier-form", [](Claim& c) { c.closed_form = "a_n*cos(n*theta)"; }), Verdict::erratum);
  EXPECT_EQ(with("eq3-escape-criterion", [](Claim& c) { c.closed_form = "q^5"; }), Verdict::erratum);
  EXPECT_EQ(with("sec8-cylindrical-manifold", [](Claim& c) { c.closed_form = "Pi"; }), Verdict::erratum);
  EXPECT_EQ(with("A5-nome-series", [](Claim& c) { c.closed_form = "2*Pi/(K*k)*Q^(n+1/2)/(1+Q^(2*n+1))"; }), Verdict::erratum);
  EXPECT_EQ(with("eq32-f-star", [](Claim& c) { c.closed_form = "8/alpha*((1+sqrt(2))^(1/3)/2 - 1/(2*(1+sqrt(2))^(1/3)))^2"; }),
            Verdict::erratum);
  EXPECT_EQ(with("fig13-caption-analysis", [](Claim& c) { c.escape = false; }), Verdict::holds);
  CheckContext other_root = kContext;
  other_root.rule = "compared with the minus-sign root of Eq. (28) (MM0 branch) at every point";
  EXPECT_EQ(check_claim(claim("sec3-slow-flow-lpt"), other_root).verdict, Verdict::erratum);
}

TEST(Mutations, ModelRulesAreDecidedByTheTracedLpt) {
  // positive_roots once returned 1 for the minus sign unconditionally; the
  // count now comes from certified isolation, so a wrong count is caught.
  Claim minus = claim("eq28-minus-one-root");
  minus.count = 2;
  EXPECT_EQ(verdict_of(minus), Verdict::erratum);
  CheckContext moved = kContext;
  moved.rule = "cutoff moved to 1.7";
  EXPECT_EQ(check_claim(claim("sec52-mmpi-beyond-Omega-hat"), moved).verdict, Verdict::erratum);
  moved.rule = "stated: one maximum mechanism and a saddle mechanism";
  EXPECT_EQ(check_claim(claim("abstract-three-mechanisms"), moved).verdict, Verdict::erratum);
  moved.rule = "jump frequency moved by +0.05";
  EXPECT_EQ(check_claim(claim("sec6-response-branches"), moved).verdict, Verdict::erratum);
}

}  // namespace qwell::verify
