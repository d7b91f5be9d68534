// The checker is itself checked: true claims hold, corrupted ones are
// errata with the right correction, and nothing is decided in advance.
#include <gtest/gtest.h>

#include <algorithm>

#include "catalogue.hpp"
#include "checker.hpp"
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
const CheckContext kContext{50};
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
    EXPECT_EQ(r.erratum_class, k.cls) << k.printed;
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
  const auto low = run_checks(claims(), {50});
  const auto high = run_checks(claims(), {150});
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

// Decided from the committed reference runs (tables/simulation), never left awaiting.
TEST(Checker, SimulationClaimsAreDecidedFromTheCommittedRuns) {
  for (const char* id : {"fig13-simulation", "fig14-simulation", "fig15-simulation"}) {
    const Verdict v = check_claim(claim(id), kContext).verdict;
    EXPECT_TRUE(v == Verdict::holds || v == Verdict::erratum) << id << ": " << verdict_name(v);
  }
}

}  // namespace qwell::verify
