// The certified escape verdict (certified_escape.hpp) against facts from
// outside it: Boost.Odeint's Bulirsch-Stoer integrator in 50-digit floating
// point (a route that shares no code with ours), the free period
// 2 K(1/sqrt2) xi^(-1/4) from the certified elliptic constants (Eq. (13)),
// exact conservation of H0 when f = 0, and the proof machinery broken on
// purpose (ProofMutation), which must make them fail. A 70-digit point Taylor
// run is used besides: the same recurrences (TaylorSeries) without intervals,
// a check of the interval machinery, not an independent route.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/numeric/odeint.hpp>

#include "qwell/dynamics/certified_escape.hpp"
#include "qwell/dynamics/escape_report.hpp"
#include "qwell/dynamics/reference_run.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/elliptic/complete_k.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace {

using qwell::CertifiedVerdict;
using qwell::ExactDecimal;
using qwell::Interval;
using qwell::Real;

qwell::EscapeProblem problem(const char* Omega, const char* f, const char* T) {
  qwell::EscapeProblem p;
  p.Omega = *ExactDecimal::parse(Omega);
  p.f = *ExactDecimal::parse(f);
  p.T = *ExactDecimal::parse(T);
  return p;
}

bool contains(const Interval& x, const Real& v) { return lower(x) <= v && v <= upper(x); }
double width(const Interval& x) { return Real(upper(x) - lower(x)).convert_to<double>(); }

// The point Taylor integrator at `digits`: the certified run's recurrences
// without intervals (not independent of them; see odeint_run for that).
qwell::Trajectory<Real> point_run(const qwell::EscapeProblem& p, long digits) {
  qwell::Forcing<Real> forcing{qwell::midpoint(p.Omega.to_interval()), qwell::midpoint(p.f.to_interval()), Real(0)};
  qwell::IntegrationOptions o;
  o.digits = digits;
  return qwell::integrate_taylor<Real>(forcing, Real(0), Real(0), qwell::midpoint(p.T.to_interval()), o);
}

constexpr long kHigh = 70;  // digits of the comparison runs, far beyond the certified runs'

// Eq. (2) from rest by Boost.Odeint's Bulirsch-Stoer method with dense output
// (interpolation error controlled too), in 50-digit binary floating point:
// to T, or to the first |q| = 1, located by bisection on the dense output.
// An estimate; its error is set by `tolerance` (absolute and relative).
using Float50 = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>, boost::multiprecision::et_off>;
}  // namespace
// Odeint cannot find a multiprecision number's norm type by itself
// (boostorg/odeint#75): it is the number.
template <>
struct boost::numeric::odeint::detail::extract_value_type<Float50, void> {
  using type = Float50;
};
namespace {
struct OdeintRun {
  bool escaped = false;
  Float50 t_end, q_end, p_end;
};
OdeintRun odeint_run(const char* Omega, const char* f, const char* T, double tolerance) {
  using State = std::array<Float50, 2>;
  const Float50 W(Omega), F(f), end(T);
  auto rhs = [&](const State& x, State& dxdt, const Float50& t) {
    dxdt[0] = x[1];
    dxdt[1] = -4 * x[0] * x[0] * x[0] + F * cos(W * t);
  };
  boost::numeric::odeint::bulirsch_stoer_dense_out<State, Float50> stepper{Float50(tolerance), Float50(tolerance), 1, 1, true};
  stepper.initialize(State{0, 0}, Float50(0), Float50("0.01"));
  State x;
  while (true) {
    stepper.do_step(rhs);
    const Float50 t = stepper.current_time();
    if (abs(stepper.current_state()[0]) >= 1 && stepper.previous_time() < end) {
      // |q| < 1 at the step's start, >= 1 at its end: bisect the dense output.
      Float50 lo = stepper.previous_time(), hi = t;
      for (int i = 0; i < 200 && hi - lo > Float50("1e-45"); ++i) {
        const Float50 mid = (lo + hi) / 2;
        stepper.calc_state(mid, x);
        (abs(x[0]) >= 1 ? hi : lo) = mid;
      }
      if (hi <= end) {
        stepper.calc_state(hi, x);
        return {true, hi, x[0], x[1]};
      }
    }
    if (t >= end) break;
  }
  stepper.calc_state(end, x);
  return {false, end, x[0], x[1]};
}

bool near(const Interval& x, const Float50& v, double tol) {
  const Real value(v.str(60));
  return Real(lower(x) - tol) <= value && value <= Real(upper(x) + tol);
}

}  // namespace

TEST(CertifiedEscape, EarlyEscapeEnclosesTheHigherPrecisionRunAndTightensWithDigits) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.1", "0.225", "40");  // escapes at t ~ 28.4 (issue 9)
  const auto reference = point_run(p, kHigh);
  ASSERT_TRUE(reference.escaped);
  qwell::CertifiedEscapeOptions o;
  o.digits = 20;
  const auto low = qwell::certified_escape(p, o);
  o.digits = 35;
  const auto high = qwell::certified_escape(p, o);
  // Odeint's run, at a tolerance of 1e-32: its escape time agrees to 1e-24
  // (measured: inside the 35-digit enclosure, width 3e-26).
  const OdeintRun odeint = odeint_run("1.1", "0.225", "40", 1e-32);
  ASSERT_TRUE(odeint.escaped);
  for (const auto* r : {&low, &high}) {
    ASSERT_EQ(r->verdict, CertifiedVerdict::escape) << r->reason;
    EXPECT_TRUE(r->escape_unique);
    EXPECT_TRUE(contains(r->t_escape, reference.t_end));
    EXPECT_TRUE(near(r->t_escape, odeint.t_end, 1e-24)) << odeint.t_end.str(30);
  }
  EXPECT_LT(width(high.t_escape), width(low.t_escape) * 1e-10);
  EXPECT_LT(width(high.t_escape), 1e-25);
}

TEST(CertifiedEscape, NoEscapeEnclosesTheStateAndMaximaOfTheHigherPrecisionRun) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.184", "0.19", "30");
  const auto reference = point_run(p, kHigh);
  ASSERT_FALSE(reference.escaped);
  qwell::CertifiedEscapeOptions o;
  o.digits = 30;
  const auto r = qwell::certified_escape(p, o);
  ASSERT_EQ(r.verdict, CertifiedVerdict::no_escape) << r.reason;
  EXPECT_EQ(upper(r.enclosed_until), 30);
  EXPECT_EQ(lower(r.enclosed_until), 30);
  EXPECT_TRUE(contains(r.q_end, reference.q_end));
  EXPECT_TRUE(contains(r.p_end, reference.p_end));
  // Odeint's state at T agrees to 1e-24 (measured: inside the enclosure).
  const OdeintRun odeint = odeint_run("1.184", "0.19", "30", 1e-32);
  ASSERT_FALSE(odeint.escaped);
  EXPECT_TRUE(near(r.q_end, odeint.q_end, 1e-24)) << odeint.q_end.str(30);
  EXPECT_TRUE(near(r.p_end, odeint.p_end, 1e-24)) << odeint.p_end.str(30);
  EXPECT_LT(width(r.q_end), 1e-20);
  // The reference's maxima are taken at turning points and forcing zeros only: attained values.
  EXPECT_GE(upper(r.max_abs_q), reference.max_abs_q);
  EXPECT_GE(upper(r.max_energy), reference.max_energy);
  EXPECT_LT(width(r.max_abs_q), 1e-12);
  EXPECT_LT(width(r.max_energy), 1e-12);
  EXPECT_LT(upper(r.max_abs_q), 1);
}

TEST(CertifiedEscape, FreeMotionConservesEnergyExactly) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  qwell::CertifiedEscapeOptions o;
  o.digits = 30;
  o.p0 = *ExactDecimal::parse("1");  // H0 = 1/2 for ever
  const auto r = qwell::certified_escape(problem("1", "0", "60"), o);
  ASSERT_EQ(r.verdict, CertifiedVerdict::no_escape) << r.reason;
  const Real half = Real(1) / 2;
  EXPECT_TRUE(contains(r.max_energy, half));
  const Interval q2 = r.q_end * r.q_end;
  const Interval energy_end = r.p_end * r.p_end / 2 + q2 * q2;
  EXPECT_TRUE(contains(energy_end, half));
  EXPECT_LT(width(energy_end), 1e-20);
  // max |q| = xi^(1/4) = 2^(-1/4), attained twice a period.
  EXPECT_TRUE(contains(r.max_abs_q, Real(pow(half, Real(1) / 4))));
}

TEST(CertifiedEscape, FreePeriodMatchesTheEllipticFormula) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  // From (q, p) = (0, 1), xi = 1/2; q next rises through 0 at the period P = 2 K(1/sqrt2) xi^(-1/4), Eq. (13).
  const Interval xi = qwell::rational(1, 2);
  const Interval period = 2 * qwell::complete_k_agm(qwell::rational(1, 2)) / pow(xi, Interval(qwell::rational(1, 4)));
  ASSERT_LT(width(period), 1e-50);
  auto decimal = [](const Real& x) {
    std::ostringstream s;
    s.precision(45);
    s << x;
    return *ExactDecimal::parse(s.str());
  };
  const Real gap("1e-22");
  qwell::CertifiedEscapeOptions o;
  o.digits = 40;
  o.p0 = *ExactDecimal::parse("1");
  auto state_at = [&](const Real& t) {
    auto p = problem("1", "0", "1");
    p.T = decimal(t);
    const auto r = qwell::certified_escape(p, o);
    EXPECT_EQ(r.verdict, CertifiedVerdict::no_escape) << r.reason;
    return r;
  };
  const auto before = state_at(Real(lower(period) - gap)), after = state_at(Real(upper(period) + gap));
  // q < 0 just before and > 0 just after, rising: its zero (the period) lies within 1e-22 of the formula.
  EXPECT_LT(upper(before.q_end), 0);
  EXPECT_GT(lower(after.q_end), 0);
  EXPECT_GT(lower(before.p_end), 0);
}

TEST(CertifiedEscape, GrazingEdgesAreNeverMisproved) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.184", "0.19", "30");
  qwell::CertifiedEscapeOptions o;
  o.digits = 30;
  const auto r = qwell::certified_escape(p, o);
  ASSERT_EQ(r.verdict, CertifiedVerdict::no_escape);
  // Put the well's edge 1e-7 above and below the trajectory's true maximum of |q|.
  auto edge_at = [](const Real& x) {
    std::ostringstream s;
    s.precision(30);
    s << x;
    return *ExactDecimal::parse(s.str());
  };
  o.edge = edge_at(Real(upper(r.max_abs_q) + Real("1e-7")));
  const auto above = qwell::certified_escape(p, o);
  EXPECT_NE(above.verdict, CertifiedVerdict::escape);
  o.edge = edge_at(Real(lower(r.max_abs_q) - Real("1e-7")));
  const auto below = qwell::certified_escape(p, o);
  EXPECT_NE(below.verdict, CertifiedVerdict::no_escape);
  // The excursion of 1e-7 past the edge is resolved at this precision, not left undecided.
  EXPECT_EQ(above.verdict, CertifiedVerdict::no_escape) << above.reason;
  EXPECT_EQ(below.verdict, CertifiedVerdict::escape) << below.reason;
}

// The proof machinery is what makes the enclosures contain the truth: at a low
// order (12 digits) the truncation error dwarfs rounding, so a dropped
// Lagrange remainder, or one taken at the step's start without a validated a
// priori enclosure of the whole step, leaves the true state outside.
TEST(CertifiedEscape, BrokenProofMachineryIsCaught) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.184", "0.19", "20");
  const auto reference = point_run(p, kHigh);
  auto encloses_reference = [&](const qwell::CertifiedEscapeOptions& o) {
    const auto r = qwell::certified_escape(p, o);
    EXPECT_EQ(r.verdict, CertifiedVerdict::no_escape) << r.reason;
    return contains(r.q_end, reference.q_end) && contains(r.p_end, reference.p_end);
  };
  qwell::CertifiedEscapeOptions sound;
  sound.digits = 12;
  EXPECT_TRUE(encloses_reference(sound));
  auto dropped = sound;
  dropped.mutation.remainder_scale = 0;
  EXPECT_FALSE(encloses_reference(dropped));
  auto unchecked = sound;
  unchecked.mutation.skip_a_priori_check = true;
  EXPECT_FALSE(encloses_reference(unchecked));
}

namespace {

// A decimal k / 1000 as text (exact: the draws below are whole thousandths).
std::string thousandths(unsigned k) {
  std::string s = std::to_string(k / 1000) + ".";
  const std::string frac = std::to_string(1000 + k % 1000).substr(1);
  return s + frac;
}

// The certified run at the digits `qwell escape --certify` chooses from the reference run.
qwell::CertifiedEscapeResult certified_like_the_cli(const qwell::EscapeProblem& p, const qwell::EscapeResult& reference) {
  qwell::CertifiedEscapeOptions o;
  o.digits = qwell::certified_digits_for_reference(reference);  // the library's rule, the command's choice
  return qwell::certified_escape(p, o);
}

// |x - v| within tol of the interval x (the reference's numbers are doubles agreeing to `agreement`).
bool near(const Interval& x, double v, double tol) {
  return Real(lower(x) - tol) <= Real(v) && Real(v) <= Real(upper(x) + tol);
}

}  // namespace

// Points drawn from a fixed seed (std::mt19937's sequence is fixed by the
// standard): early escapes (t < 60) and no-escape runs to T = 100, each
// against the converged reference run (reference_run.hpp: point MPFR Taylor at
// P and 2P digits, the same recurrences without intervals) and a 70-digit point run. The
// tolerance is the reference's own agreement (at least a double's rounding).
TEST(CertifiedEscape, RandomPointsAgreeWithTheReferenceRun) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  std::mt19937 draw(20261216);
  int escapes = 0, stays = 0, draws = 0;
  while ((escapes < 4 || stays < 3) && draws < 40) {
    ++draws;
    const std::string Omega = thousandths(900 + static_cast<unsigned>(draw() % 401));  // [0.9, 1.3]
    const std::string f = thousandths(200 + static_cast<unsigned>(draw() % 201));      // [0.2, 0.4]
    const auto p = problem(Omega.c_str(), f.c_str(), "100");
    const qwell::EscapeResult reference = qwell::reference_escape(p);
    ASSERT_EQ(reference.result_class, qwell::ResultClass::converged) << Omega << ", " << f;
    const bool early = reference.escaped && reference.t_escape < 60;
    if (reference.escaped ? !early || escapes >= 4 : stays >= 3) continue;
    const auto c = certified_like_the_cli(p, reference);
    const auto high = point_run(p, kHigh);
    const std::string where = "(" + Omega + ", " + f + ")";
    ASSERT_EQ(high.escaped, reference.escaped) << where;
    const double rel = std::max(reference.agreement, 4e-16);
    if (early) {
      ++escapes;
      ASSERT_EQ(c.verdict, CertifiedVerdict::escape) << where << " " << c.reason;
      EXPECT_TRUE(c.escape_unique) << where;
      EXPECT_TRUE(near(c.t_escape, reference.t_escape, rel * reference.t_escape)) << where;
      EXPECT_TRUE(contains(c.t_escape, high.t_end)) << where;
      EXPECT_LT(width(c.t_escape), 1e-15) << where;
    } else {
      ++stays;
      ASSERT_EQ(c.verdict, CertifiedVerdict::no_escape) << where << " " << c.reason;
      EXPECT_TRUE(contains(c.q_end, high.q_end)) << where;
      EXPECT_TRUE(contains(c.p_end, high.p_end)) << where;
      EXPECT_TRUE(near(c.max_abs_q, reference.max_abs_q, rel * reference.max_abs_q)) << where;
      EXPECT_TRUE(near(c.max_energy, reference.max_energy, rel * reference.max_energy)) << where;
      EXPECT_LT(upper(c.max_abs_q), 1) << where;
    }
  }
  EXPECT_EQ(escapes, 4) << "draws: " << draws;
  EXPECT_EQ(stays, 3) << "draws: " << draws;
}

// A late-ish escape (t ~ 200, from the T = 300 grid's reference runs): the
// enclosure holds the reference time after ~10^11 growth of the first variation.
TEST(CertifiedEscape, LateishEscapeEnclosesTheReferenceTime) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.18", "0.25", "300");
  const qwell::EscapeResult reference = qwell::reference_escape(p);
  ASSERT_EQ(reference.result_class, qwell::ResultClass::converged);
  ASSERT_TRUE(reference.escaped);
  ASSERT_GT(reference.t_escape, 150);
  const auto c = certified_like_the_cli(p, reference);
  ASSERT_EQ(c.verdict, CertifiedVerdict::escape) << c.reason;
  EXPECT_TRUE(c.escape_unique);
  EXPECT_TRUE(near(c.t_escape, reference.t_escape, std::max(reference.agreement, 4e-16) * reference.t_escape));
  EXPECT_LT(width(c.t_escape), 1e-12);
}

// Issue 18, item 20: the printed maxima are as tight as the proof. At Fig. 14's
// point stopped just before its escape (t_escape ~ 109.20845933826953), |q|
// ends within ~1e-13 of the edge, rising: a grazing no-escape. The enclosure's
// upper end is the proof's own |q| < 1 bound; its lower end is the value at T
// (the maximum is at the end); it holds the 70-digit point run's maximum and is
// far narrower than the 1e-15 the maxima were refined to before.
TEST(CertifiedEscape, GrazingNoEscapeMaximumIsBelowTheEdgeAndTight) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.184", "0.25", "109.2084593382695");
  const auto reference = point_run(p, kHigh);
  ASSERT_FALSE(reference.escaped);
  ASSERT_GT(reference.max_abs_q, Real("0.9999999999999"));  // grazing indeed
  qwell::CertifiedEscapeOptions o;
  o.digits = 40;
  const auto r = qwell::certified_escape(p, o);
  ASSERT_EQ(r.verdict, CertifiedVerdict::no_escape) << r.reason;
  EXPECT_LT(upper(r.max_abs_q), 1);
  EXPECT_TRUE(contains(r.max_abs_q, reference.max_abs_q));
  EXPECT_GE(upper(r.max_energy), reference.max_energy);
  EXPECT_LT(width(r.max_abs_q), 1e-25);
  EXPECT_LT(width(r.max_energy), 1e-25);
}

// Escape proofs carry the maxima over [0, t_escape]: |q| is exactly the edge
// (at the crossing) and max H0 holds the point run's, which stops at the escape.
TEST(CertifiedEscape, EscapeProofEnclosesTheMaximaUpToTheCrossing) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.1", "0.225", "40");  // escapes at t ~ 28.4
  const auto reference = point_run(p, kHigh);
  ASSERT_TRUE(reference.escaped);
  qwell::CertifiedEscapeOptions o;
  o.digits = 35;
  const auto r = qwell::certified_escape(p, o);
  ASSERT_EQ(r.verdict, CertifiedVerdict::escape) << r.reason;
  EXPECT_EQ(lower(r.max_abs_q), 1);
  EXPECT_EQ(upper(r.max_abs_q), 1);
  EXPECT_TRUE(contains(r.max_energy, reference.max_energy));
  EXPECT_LT(width(r.max_energy), 1e-20);
}

// A margin far below the old refinement (1e-15): the edge put 1e-20 above the
// trajectory's maximum. The proof holds, and so must the printed upper end.
TEST(CertifiedEscape, MaximumStaysBelowAnEdgeGrazedBy1e20) {
  qwell::PrecisionScope scope(qwell::bits_for_digits(kHigh));
  const auto p = problem("1.184", "0.19", "30");
  qwell::CertifiedEscapeOptions o;
  o.digits = 40;
  const auto r = qwell::certified_escape(p, o);
  ASSERT_EQ(r.verdict, CertifiedVerdict::no_escape) << r.reason;
  std::ostringstream s;
  s.precision(40);
  s << Real(upper(r.max_abs_q) + Real("1e-20"));
  o.edge = *ExactDecimal::parse(s.str());
  const auto grazed = qwell::certified_escape(p, o);
  ASSERT_EQ(grazed.verdict, CertifiedVerdict::no_escape) << grazed.reason;
  EXPECT_LT(upper(grazed.max_abs_q), lower(o.edge.to_interval()));
  EXPECT_LT(width(grazed.max_abs_q), 1e-25);
}
