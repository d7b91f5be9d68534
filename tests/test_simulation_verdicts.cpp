// The simulation records' verdicts over their robustness sets (issue 24), mutation style: a record whose verdict
// flips inside its set comes out undecided; threshold lines count only transitions beyond the first crossing.
#include <gtest/gtest.h>

#include "catalogue.hpp"
#include "simulation_claims.hpp"

namespace {

using qwell::verify::Claim;
using qwell::verify::Perturbation;
using qwell::verify::Verdict;

Claim caption(const std::string& Omega, const std::string& f, const std::string& mechanism) {
  Claim c;
  c.id = "test-caption";
  c.source = "Fig. 14";
  c.section = "Sec. 7";
  c.kind = "simulation";
  c.check = "caption_analysis";
  c.Omega = Omega;
  c.f = f;
  c.mechanism = mechanism;
  c.escape = true;
  c.robustness = {"box"};
  c.statement = "type I through the " + mechanism;
  return c;
}

TEST(SimulationVerdicts, RobustVerdictNeedsEveryPoint) {
  using qwell::verify::robust_verdict;
  EXPECT_EQ(robust_verdict({{"a", Verdict::holds}, {"b", Verdict::holds}}), Verdict::holds);
  EXPECT_EQ(robust_verdict({{"a", Verdict::erratum}, {"b", Verdict::erratum}}), Verdict::erratum);
  EXPECT_EQ(robust_verdict({{"a", Verdict::holds}, {"b", Verdict::erratum}}), Verdict::undecided);
  EXPECT_EQ(robust_verdict({{"a", Verdict::erratum}, {"b", Verdict::holds}}), Verdict::undecided);
  EXPECT_EQ(robust_verdict({{"a", Verdict::holds}, {"b", Verdict::unverified}}), Verdict::undecided);
  EXPECT_EQ(robust_verdict({{"a", Verdict::undecided}, {"b", Verdict::undecided}}), Verdict::undecided);
  EXPECT_EQ(robust_verdict({}), Verdict::unverified);
}

// At Omega = 1.184 the box of f = 0.25, [0.245, 0.255), holds the saddle threshold f_s = 0.2509: escape through
// the SM at its high end, none at its low end. The verdict flips inside the set, so it is undecided; printed
// with a box on one side it is decided, either way.
TEST(SimulationVerdicts, VerdictThatFlipsInsideItsBoxIsUndecided) {
  const qwell::verify::CheckContext context{30, ""};
  const auto straddling = qwell::verify::decide_simulation_claim(caption("1.184", "0.25", "SM"), context);
  EXPECT_EQ(straddling.verdict, Verdict::undecided) << straddling.evidence;
  ASSERT_EQ(straddling.perturbations.size(), 9u);
  bool some_holds = false, some_erratum = false;
  for (const Perturbation& p : straddling.perturbations) {
    some_holds |= p.verdict == Verdict::holds;
    some_erratum |= p.verdict == Verdict::erratum;
  }
  EXPECT_TRUE(some_holds && some_erratum);
  EXPECT_NE(straddling.evidence.find("flipped by"), std::string::npos);
  EXPECT_EQ(qwell::verify::decide_simulation_claim(caption("1.184", "0.26", "SM"), context).verdict, Verdict::holds);
  EXPECT_EQ(qwell::verify::decide_simulation_claim(caption("1.184", "0.2", "SM"), context).verdict, Verdict::erratum);
  // Fig. 13's caption: xi_tilde < 1 over the whole box of (1.115, 0.219).
  EXPECT_EQ(qwell::verify::decide_simulation_claim(caption("1.115", "0.219", "MM0"), context).verdict, Verdict::erratum);
}

TEST(SimulationVerdicts, CleanThresholdLineCountsNoAlternation) {
  using qwell::verify::threshold_line;
  // . . . . E E E E E (T = 2000, Omega = 1.12): one crossing, no alternation.
  auto t = threshold_line({false, false, false, false, true, true, true, true, true});
  EXPECT_EQ(t.transitions, 1);
  EXPECT_EQ(t.alternations, 0);
  EXPECT_TRUE(t.monotone);
  t = threshold_line({false, false, true, false, true});
  EXPECT_EQ(t.alternations, 2);
  EXPECT_FALSE(t.monotone);
  t = threshold_line({true, true, false, false});  // escape below, none above: one transition, not monotone
  EXPECT_EQ(t.alternations, 0);
  EXPECT_FALSE(t.monotone);
  EXPECT_TRUE(threshold_line({false, false}).monotone);
  EXPECT_TRUE(threshold_line({true, true}).monotone);
}

// Every committed simulation record carries its robustness set: at least two points, and the report's verdict
// is the robust one over them.
TEST(SimulationVerdicts, EverySimulationRecordReportsItsSet) {
  const qwell::verify::CheckContext context{50, ""};
  for (const Claim& c : qwell::verify::claims()) {
    if (c.kind != "simulation" || c.check == "mmpi_noise_near_saddle") continue;
    const auto r = qwell::verify::decide_simulation_claim(c, context);
    EXPECT_GE(r.perturbations.size(), 2u) << c.id;
    if (c.check != "agreement_summary") {
      EXPECT_EQ(r.verdict, qwell::verify::robust_verdict(r.perturbations)) << c.id;
    }
  }
}

}  // namespace
