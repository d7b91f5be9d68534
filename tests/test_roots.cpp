// Certified roots at the edges of the domain (issue 8 §1): nearly double
// roots, tiny roots, huge arguments. Every root found by interval Newton is
// checked for overlap with the trigonometric / Cardano closed forms of
// Eq. (28), written here in forms that stay well conditioned at both ends of
// each branch, and evaluated at a higher precision than the root.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include <mpfr.h>

#include "qwell/model/function_catalogue.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {

Interval dec(const std::string& s) { return ExactDecimal::parse(s)->to_interval(); }

// s^3 - beta Omega s^2 + (alpha/2) f = 0 below f_s, with h = beta Omega / 3:
// the smaller positive root is s = h (1 + 2 cos(phi - 2 pi / 3)) with
// 3 phi = acos(1 - delta), delta = 2 f / f_s. For f < f_s / 2,
// acos(1 - delta) = 2 asin(sqrt(delta / 2)) and 1 + 2 cos(phi - 2 pi / 3) =
// 2 sin^2(phi / 2) + sqrt3 sin(phi): no cancellation for tiny roots. Near f_s,
// acos(1 - delta) = pi - 2 psi, psi = asin(sqrt(1 - f / f_s)).
Interval maximum_pi_root_closed_form(const Interval& Omega, const Interval& f, const WellParameters& w) {
  const Interval h = w.beta * Omega / 3;
  const Interval ratio = f / critical_amplitude_saddle(Omega, w.beta, w.alpha);  // f / f_s in (0, 1)
  const Interval pi = pi_interval();
  if (boost::multiprecision::upper(ratio) < Real(0.5)) {
    const Interval delta = 2 * ratio;  // alpha f / (4 h^3) = 2 f / f_s
    const Interval phi = 2 * asin(sqrt(delta / 2)) / 3;
    const Interval half = sin(phi / 2);
    return h * (2 * half * half + sqrt(Interval(3)) * sin(phi));
  }
  const Interval psi = asin(sqrt(1 - ratio));
  return h * (1 + 2 * cos(pi / 3 + 2 * psi / 3));
}

// Above f_s, one real root: s = h + u + h^2 / u, u = cbrt(A + sqrt(A^2 - h^6)),
// A = alpha f / 4 + h^3 (Cardano; no cancellation since A > h^3 > 0).
Interval maximum_zero_root_closed_form(const Interval& Omega, const Interval& f, const WellParameters& w) {
  const Interval h = w.beta * Omega / 3;
  const Interval h3 = h * h * h;
  const Interval a = w.alpha * f / 4 + h3;
  const Interval u = cbrt(a + sqrt((a - h3) * (a + h3)));
  return h + u + h * h / u;
}

// xi_tilde by the closed forms, clipped at 1, at 40 digits beyond both the
// digits asked and those of the input (which decide the side of f_s).
Interval xi_tilde_closed_form(const std::string& Omega_text, const std::string& f_text, long digits) {
  PrecisionScope scope(bits_for_digits(digits + 40 + ExactDecimal::parse(f_text)->significant_digits() +
                                       ExactDecimal::parse(Omega_text)->significant_digits()));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = dec(Omega_text), f = dec(f_text);
  const bool below = certified_compare(f, critical_amplitude_saddle(Omega, w.beta, w.alpha), "side of f_s") < 0;
  const Interval s = below ? maximum_pi_root_closed_form(Omega, f, w) : maximum_zero_root_closed_form(Omega, f, w);
  if (boost::multiprecision::lower(s) > 1) return Interval(1);
  const Interval s2 = s * s;
  return s2 * s2;
}

CertifiedValue evaluate(const std::string& expression, long digits) {
  return evaluate_call(parse_call(expression), digits).value;
}

// The certified N-digit value must be the correct rounding of the closed
// form's (much tighter) enclosure: the enclosures overlap, and the printed
// value lies within its radius of the closed form.
void expect_xi_tilde_matches(const std::string& Omega, const std::string& f, long digits) {
  SCOPED_TRACE("xi_tilde(" + Omega + ", " + f + ") at " + std::to_string(digits) + " digits");
  const CertifiedValue v = evaluate("xi_tilde(" + Omega + ", " + f + ")", digits);
  ASSERT_TRUE(v.certified) << v.reason;
  const Interval reference = xi_tilde_closed_form(Omega, f, digits);
  PrecisionScope scope(bits_for_digits(digits + 40));
  EXPECT_TRUE(overlaps(v.enclosure, reference)) << v.value;
  const Interval printed = ball(Real(v.value), Real(v.radius));
  EXPECT_TRUE(overlaps(printed, reference)) << v.value << " radius " << v.radius;
  // And tight: the radius (enclosure plus rounding) within one unit of the
  // last printed digit, so overlapping the reference says something.
  EXPECT_LE(Real(v.radius), abs(Real(v.value)) * pow(Real(10), Real(1 - digits))) << v.value << " radius " << v.radius;
}

// The first `n` significant digits of a certified value, as a decimal.
std::string digits_of(const std::string& expression, long n) {
  const CertifiedValue v = evaluate(expression, n);
  EXPECT_TRUE(v.certified) << expression;
  return v.value;
}

// x (a decimal string) scaled by (1 + sign 10^-k), written exactly.
std::string perturbed(const std::string& x, int sign, int k, long digits) {
  PrecisionScope scope(bits_for_digits(digits + k + 20));
  const Interval v = dec(x) * (1 + sign * dec("1e-" + std::to_string(k)));
  return format_real(midpoint(v), digits + k + 10);
}

}  // namespace

TEST(CertifiedRoots, ReproductionsFromTheIssueAreCertified) {
  // Each of these raised "could not certify a sign change" before interval Newton.
  for (const auto& [Omega, f] : std::vector<std::pair<std::string, std::string>>{
           {"1.5", "1e-88"}, {"1", "1e-300"}, {"1e30", "1"}, {"1", "1e100000"}, {"1", "1e-2000"}})
    expect_xi_tilde_matches(Omega, f, 30);
}

TEST(CertifiedRoots, JumpEnergyAtTinyAmplitude) {
  // xi_jump_mm0(f): the MM0 root at Omega_jump(f), where f = f_s: the same
  // Cardano form at that frequency.
  for (const std::string f : {"1e-78", "1e-5", "0.3"}) {
    SCOPED_TRACE(f);
    const CertifiedValue v = evaluate("xi_jump_mm0(" + f + ")", 25);
    ASSERT_TRUE(v.certified) << v.reason;
    PrecisionScope scope(bits_for_digits(80));
    const WellParameters w = well_parameters(scope.precision());
    const Interval Omega = cbrt(27 * w.alpha * dec(f) / 8) / w.beta;
    Interval s = maximum_zero_root_closed_form(Omega, dec(f), w);
    Interval xi = s * s * s * s;
    if (boost::multiprecision::lower(s) > 1) xi = Interval(1);
    EXPECT_TRUE(overlaps(ball(Real(v.value), Real(v.radius)), xi)) << v.value;
  }
}

TEST(CertifiedRoots, AtTheCertifiedDigitsOfTheSpecialPoints) {
  // f typed as the certified digits of f_s(Omega*) itself: within 1e-50 of
  // the double root, on one side or the other.
  const std::string Omega = digits_of("Omega_star", 50), f = digits_of("f_s(" + Omega + ")", 50);
  expect_xi_tilde_matches(Omega, f, 30);
  expect_xi_tilde_matches(digits_of("Omega_star", 50), digits_of("f_star", 50), 30);
  expect_xi_tilde_matches(digits_of("Omega_hat", 40), digits_of("f_hat", 40), 20);
}

TEST(CertifiedRoots, RandomPointsNearTheSaddleAmplitude) {
  // f = f_s(Omega) (1 +- 10^-k), k from 10 to 60: a nearly double root below,
  // a simple one above.
  std::mt19937_64 rng(20261214);
  std::uniform_int_distribution<int> mantissa(50, 199), exponent(10, 60), side(0, 1), digits(15, 40);
  int below = 0, above = 0;  // the branch each point is on, by its certified mechanism
  for (int i = 0; i < 40; ++i) {
    const std::string Omega = std::to_string(mantissa(rng)) + "e-2";
    const int k = exponent(rng);
    const std::string f_s = digits_of("f_s(" + Omega + ")", k + 30);
    const std::string f = perturbed(f_s, side(rng) ? 1 : -1, k, k + 30);
    expect_xi_tilde_matches(Omega, f, digits(rng));
    const std::string mechanism = evaluate_call(parse_call("xi_tilde(" + Omega + ", " + f + ")"), 15).mechanism;
    (mechanism == "MMpi" ? below : above) += 1;
  }
  // Both sides of the nearly double root were reached (the nearly double
  // one, MMpi, and the simple one beyond f_s).
  EXPECT_GE(below, 10);
  EXPECT_GE(above, 10);
}

TEST(CertifiedRoots, RandomPointsAcrossTheDomain) {
  // Omega from 1e-3 to 1e3 and f from 1e-300 to 1e300, log-uniform.
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> mantissa(100, 999), omega_exponent(-5, 3), f_exponent(-300, 300);
  for (int i = 0; i < 60; ++i) {
    const std::string Omega = std::to_string(mantissa(rng)) + "e" + std::to_string(omega_exponent(rng));
    const std::string f = std::to_string(mantissa(rng)) + "e" + std::to_string(f_exponent(rng));
    expect_xi_tilde_matches(Omega, f, 25);
  }
}

TEST(CertifiedRoots, IntervalNewtonProvesUniqueness) {
  // g(s) = s^2 - 2 on [1, 2]: the enclosure must contain sqrt(2) and be tight.
  PrecisionScope scope(bits_for_digits(100));
  auto g = [](const Interval& s, long) -> Interval { return s * s - 2; };
  auto dg = [](const Interval& s, long) -> Interval { return 2 * s; };
  const Interval root = certified_root(g, dg, hull(Interval(1), Interval(2)), "sqrt 2", scope.precision());
  EXPECT_TRUE(overlaps(root, sqrt(Interval(2))));
  EXPECT_GE(accurate_digits(root, 100), 95);
}

TEST(CertifiedRoots, OutcomesSeparateMoreBitsFromRefutedAndFromBugs) {
  PrecisionScope scope(bits_for_digits(30));
  auto g = [](const Interval& s, long) -> Interval { return s * s - 2; };
  auto dg = [](const Interval& s, long) -> Interval { return 2 * s; };
  // No sign change: refuted (more bits cannot help), and for a caller whose
  // bracket is supposed to be proved, a bug (std::logic_error, exit 3).
  const EnclosureOutcome none = certified_root_outcome(g, dg, hull(Interval(2), Interval(3)), "no root", scope.precision());
  EXPECT_EQ(none.kind(), EnclosureOutcome::Kind::refuted);
  EXPECT_NE(none.reason().find("no sign change"), std::string::npos) << none.reason();
  EXPECT_THROW(certified_root(g, dg, hull(Interval(2), Interval(3)), "no root", scope.precision()), std::logic_error);
  // A root exactly at an end: its sign is 0 at every precision, needs more bits.
  auto h = [](const Interval& s, long) -> Interval { return s - 1; };
  auto dh = [](const Interval&, long) -> Interval { return Interval(1); };
  const EnclosureOutcome at_end = certified_root_outcome(h, dh, hull(Interval(1), Interval(2)), "root at an end", scope.precision());
  EXPECT_EQ(at_end.kind(), EnclosureOutcome::Kind::needs_more_bits);
  EXPECT_THROW(certified_root(h, dh, hull(Interval(1), Interval(2)), "root at an end", scope.precision()), PrecisionTooLow);
  // A derivative that is not an enclosure of g' (wrong sign): Newton steps
  // leave the root and an intersection comes out empty, a broken invariant.
  auto wrong = [](const Interval& s, long) -> Interval { return -2 * s; };
  EXPECT_THROW(certified_root_outcome(g, wrong, hull(Interval(1), Interval(2)), "sqrt 2", scope.precision()), std::logic_error);
}

TEST(CertifyLoop, RetriesOnlyWhenMoreBitsCanHelp) {
  auto g = [](const Interval& s, long) -> Interval { return s * s - 2; };
  auto dg = [](const Interval& s, long) -> Interval { return 2 * s; };
  auto h = [](const Interval& s, long) -> Interval { return s - 1; };
  auto dh = [](const Interval&, long) -> Interval { return Interval(1); };
  int calls = 0;
  const CertifiedValue refuted = certify(
      [&](const Precision& p) {
        ++calls;
        return certified_root_outcome(g, dg, hull(Interval(2), Interval(3)), "no root", p);
      },
      20);
  EXPECT_EQ(calls, 1);  // refuted at the first precision: not retried
  EXPECT_FALSE(refuted.certified);
  EXPECT_TRUE(refuted.refuted);
  EXPECT_EQ(refuted.reason.find("budget"), std::string::npos) << refuted.reason;
  calls = 0;
  std::vector<long> bits;
  const CertifiedValue undecided = certify(
      [&](const Precision& p) {
        ++calls;
        bits.push_back(p.bits());
        return certified_root_outcome(h, dh, hull(Interval(1), Interval(2)), "root at an end", p);
      },
      20);
  EXPECT_GT(calls, 1);  // retried, each time with more bits, until the budget ends
  for (std::size_t i = 1; i < bits.size(); ++i) EXPECT_GT(bits[i], bits[i - 1]);
  EXPECT_FALSE(undecided.certified);
  EXPECT_FALSE(undecided.refuted);
  EXPECT_NE(undecided.reason.find("budget"), std::string::npos) << undecided.reason;
  // And a root that is there is certified: sqrt 2 to 20 digits, as MPFR has it.
  const CertifiedValue root = certify([&](const Precision& p) { return certified_root_outcome(g, dg, hull(Interval(1), Interval(2)), "sqrt 2", p); }, 20);
  ASSERT_TRUE(root.certified) << root.reason;
  mpfr_t two;
  mpfr_init2(two, 200);
  mpfr_set_ui(two, 2, MPFR_RNDN);
  mpfr_sqrt(two, two, MPFR_RNDN);
  char* text = nullptr;
  mpfr_asprintf(&text, "%.19Re", two);  // 20 significant digits
  const std::string expected = std::string(text).substr(0, 21);  // the mantissa, 1.41...
  mpfr_free_str(text);
  mpfr_clear(two);
  EXPECT_EQ(root.value, expected);
}

TEST(CertifiedRoots, HalvingLadderWithLowPrecisionSlopesStaysTight) {
  // At 2 10^4 digits the slope and quotient run far below the working
  // precision and the last level proves from the previous one: the enclosure
  // must still hold cbrt(3) (computed by MPFR, not by Newton) to the working precision.
  constexpr long digits = 20000;
  PrecisionScope scope(bits_for_digits(digits));
  auto g = [](const Interval& s, long) -> Interval { return s * s * s - 3; };
  auto dg = [](const Interval& s, long) -> Interval { return 3 * s * s; };
  const Interval root = certified_root(g, dg, hull(Interval(1), Interval(2)), "cbrt 3", scope.precision());
  EXPECT_TRUE(overlaps(root, cbrt(Interval(3))));
  EXPECT_GE(accurate_digits(root, digits + 100), digits);
}

TEST(CertifyLoop, HugeCosineArgumentIsRefusedWithinBudget) {
  // cos(1e10000) needs ~33k bits: past the budget, NOT CERTIFIED with a
  // reason, and quickly (no argument reduction is attempted).
  const CertifiedValue v = evaluate("C(1e10000, 0.5, 1, 0.25)", 20);
  EXPECT_FALSE(v.certified);
  EXPECT_NE(v.reason.find("budget"), std::string::npos) << v.reason;
  const CertifiedValue w = evaluate("C(1e100000, 0.5, 1, 0.25)", 20);
  EXPECT_FALSE(w.certified);
  // A large argument within the budget is certified.
  EXPECT_TRUE(evaluate("C(1e300, 0.5, 1, 0.25)", 20).certified);
}

TEST(Validation, DomainErrorsNameFunctionArgumentAndValue) {
  try {
    evaluate("Omega_jump(0)", 10);
    FAIL() << "Omega_jump(0) must be refused";
  } catch (const ExpressionError& e) {
    EXPECT_EQ(std::string(e.what()), "Omega_jump(f): f must satisfy f > 0, got 0");
  }
  EXPECT_THROW(evaluate("xi_tilde(0, 1)", 10), ExpressionError);
  EXPECT_THROW(evaluate("b(2.5)", 10), ExpressionError);
  EXPECT_THROW(evaluate("J(1.5)", 10), ExpressionError);
}

}  // namespace qwell
