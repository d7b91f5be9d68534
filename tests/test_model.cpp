// The model functions (Secs. 3-6), each against a route that does not use it.
#include <gtest/gtest.h>

#include "independent_routes.hpp"

#include "qwell/model/action_angle.hpp"
#include "qwell/model/envelope.hpp"
#include "qwell/model/maximal_energy.hpp"
#include "qwell/model/mechanisms.hpp"
#include "qwell/model/resonance_manifold.hpp"
#include "qwell/model/special_points.hpp"
#include "qwell/model/well_parameters.hpp"
#include "qwell/precision/certified_root.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {
constexpr long kDigits = 60;

Interval dec(const char* s) { return ExactDecimal::parse(s)->to_interval(); }

double width_of(const Interval& x) { return Real(boost::multiprecision::upper(x) - boost::multiprecision::lower(x)).convert_to<double>(); }

// x encloses 0, and tightly: zero_in alone passes for any wide enclosure.
void expect_zero(const Interval& x, double max_width, const std::string& what) {
  EXPECT_TRUE(boost::multiprecision::zero_in(x)) << what;
  EXPECT_LT(width_of(x), max_width) << what;
}

// A zero of xi -> C(nu, xi) within eps of xi: C has opposite proved signs at
// xi - eps and xi + eps (nu fixed). Needs C only, not the formula that gave xi.
void expect_zero_of_C_near(const Interval& nu, const Interval& xi, const Interval& Omega, const Interval& f,
                           const WellParameters& w, const std::string& what) {
  const Interval eps = xi * dec("1e-45");
  const Interval below = resonance_manifold(nu, xi - eps, Omega, f, w), above = resonance_manifold(nu, xi + eps, Omega, f, w);
  const bool below_negative = boost::multiprecision::upper(below) < 0, below_positive = boost::multiprecision::lower(below) > 0;
  const bool above_negative = boost::multiprecision::upper(above) < 0, above_positive = boost::multiprecision::lower(above) > 0;
  EXPECT_TRUE((below_negative && above_positive) || (below_positive && above_negative))
      << what << ": C(nu, xi -+ eps) = " << lower_string(below, 10) << ", " << lower_string(above, 10);
}

void expect_same(const Interval& a, const Interval& b, long digits, const std::string& what) {
  EXPECT_TRUE(overlaps(a, b)) << what << ": " << lower_string(a, 30) << " vs " << lower_string(b, 30);
  EXPECT_GE(agreement_digits(a, b, digits), digits - 8) << what;
}

// Eq. (28) solved by the trigonometric / Cardano formulas for the cubic
// s^3 - b s^2 + c = 0 (b = beta Omega, c = +-(alpha/2) f), with s = t + b/3.
Interval smaller_positive_root_three_real(const Interval& b, const Interval& c) {
  const Interval p = -b * b / 3, q = -2 * b * b * b / 27 + c;
  const Interval r = 2 * sqrt(-p / 3);
  const Interval phi = acos(3 * q / (2 * p) * sqrt(-3 / p)) / 3;
  const Interval pi = pi_interval();
  // Roots t_k = r cos(phi - 2 pi k / 3); for c > 0 the smaller positive root is k = 1.
  return r * cos(phi - 2 * pi / 3) + b / 3;
}
Interval single_real_root(const Interval& b, const Interval& c) {
  const Interval p = -b * b / 3, q = -2 * b * b * b / 27 + c;
  const Interval d = sqrt(q * q / 4 + p * p * p / 27);
  return cbrt(-q / 2 + d) + cbrt(-q / 2 - d) + b / 3;
}
}  // namespace

TEST(Mechanisms, SaddleEnergyAndAmplitudeSolveSystem19) {
  PrecisionScope scope(bits_for_digits(kDigits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval pi = pi_interval();
  for (const char* omega : {"0.6", "1.184", "1.5", "1.9"}) {
    SCOPED_TRACE(omega);
    const Interval Omega = dec(omega);
    // System (19) solved by a certified root, f eliminated (verify/independent_routes).
    const auto [xi_s, f_s] = verify::saddle_by_root_of_system19(Omega, w);
    expect_same(xi_s, saddle_energy(Omega, w.beta), kDigits, "xi_s");
    expect_same(f_s, critical_amplitude_saddle(Omega, w.beta, w.alpha), kDigits, "f_s");
    // The LPT passes through it: C(pi, xi_s) = 0, to the working precision.
    expect_zero(resonance_manifold(pi, xi_s, Omega, f_s, w), 1e-50, "C(pi, xi_s)");
  }
}

TEST(MaximalEnergy, LiesOnTheLptAndMatchesTheCubicFormulas) {
  PrecisionScope scope(bits_for_digits(kDigits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval pi = pi_interval();
  struct Case {
    const char *omega, *f;
    Mechanism expected;
  };
  for (const Case& c : {Case{"1.184", "0.25", Mechanism::maximum_pi}, Case{"1.0", "0.2", Mechanism::maximum_zero},
                        Case{"2.2", "0.5", Mechanism::maximum_pi}, Case{"0.8", "0.3", Mechanism::maximum_zero},
                        Case{"1.4", "0.35", Mechanism::maximum_pi}}) {
    SCOPED_TRACE(std::string(c.omega) + ", " + c.f);
    const Interval Omega = dec(c.omega), f = dec(c.f);
    MaximalEnergy m = maximal_transient_energy(Omega, f, w);
    EXPECT_EQ(m.mechanism, c.expected);
    ASSERT_FALSE(m.escaped);
    const Interval nu = c.expected == Mechanism::maximum_pi ? pi : Interval(0);
    expect_zero(resonance_manifold(nu, m.xi, Omega, f, w), 1e-50, "C(nu, xi_tilde)");
    const Interval b = w.beta * Omega;
    const Interval s = c.expected == Mechanism::maximum_pi ? smaller_positive_root_three_real(b, w.alpha * f / 2)
                                                           : single_real_root(b, -w.alpha * f / 2);
    expect_same(m.xi, s * s * s * s, kDigits, "closed-form root");
  }
}

TEST(MaximalEnergy, EscapesExactlyBeyondTheEnvelope) {
  PrecisionScope scope(bits_for_digits(kDigits));
  const WellParameters w = well_parameters(scope.precision());
  for (const char* omega : {"0.7", "1.1", "1.3", "1.8", "2.3"}) {
    SCOPED_TRACE(omega);
    const Interval Omega = dec(omega);
    const EscapeThreshold t = escape_amplitude(Omega, w);
    const Interval margin = t.f / 1000;
    EXPECT_FALSE(maximal_transient_energy(Omega, t.f - margin, w).escaped);
    EXPECT_TRUE(maximal_transient_energy(Omega, t.f + margin, w).escaped);
  }
}

TEST(Envelope, MechanismsChangeAtTheSpecialPointsAndTheCurveIsContinuous) {
  PrecisionScope scope(bits_for_digits(kDigits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval star = coexistence_frequency(w.beta), hat = saddle_vanishing_frequency(w.beta);
  const Interval d = dec("0.001");
  EXPECT_EQ(escape_amplitude(star - d, w).mechanism, Mechanism::maximum_zero);
  EXPECT_EQ(escape_amplitude(star + d, w).mechanism, Mechanism::saddle);
  EXPECT_EQ(escape_amplitude(hat - d, w).mechanism, Mechanism::saddle);
  EXPECT_EQ(escape_amplitude(hat + d, w).mechanism, Mechanism::maximum_pi);
  const Interval one(1);
  expect_same(critical_amplitude_maximum_zero(star, one, w.beta, w.alpha), critical_amplitude_saddle(star, w.beta, w.alpha),
              kDigits, "continuity at Omega*");
  expect_same(critical_amplitude_saddle(hat, w.beta, w.alpha), critical_amplitude_maximum_pi(hat, one, w.beta, w.alpha),
              kDigits, "continuity at Omega_hat");
  // Tangency at Omega_hat: central differences of f_s and f_mpi agree.
  const Interval h = dec("1e-20");
  auto slope = [&](auto&& g) { return (g(hat + h) - g(hat - h)) / (2 * h); };
  const Interval fs_slope = slope([&](const Interval& x) { return critical_amplitude_saddle(x, w.beta, w.alpha); });
  const Interval fmpi_slope =
      slope([&](const Interval& x) { return critical_amplitude_maximum_pi(x, one, w.beta, w.alpha); });
  EXPECT_GE(agreement_digits(fs_slope, fmpi_slope, kDigits), 18);
}

TEST(ResonanceManifold, LptPointsAreOnTheZeroLevel) {
  // The LPT's points come from cos(nu) solved in terms of s = xi^(1/4); here
  // each is checked on C itself, in the other variable: at the point's nu,
  // C(nu, .) changes sign within 1e-45 (relative) of the point's xi.
  PrecisionScope scope(bits_for_digits(kDigits));
  const WellParameters w = well_parameters(scope.precision());
  for (auto [omega, f] : {std::pair{"1.184", "0.25"}, std::pair{"1.0", "0.1"}}) {
    const Interval Omega = dec(omega), F = dec(f);
    auto lpt = limiting_phase_trajectory(Omega, F, 40, w);
    ASSERT_EQ(lpt.size(), 41U);
    // From rest: the first point is xi = 0 exactly, where C = 0 for every nu.
    EXPECT_EQ(width_of(lpt.front().xi), 0.0);
    EXPECT_TRUE(boost::multiprecision::lower(lpt.front().xi) == 0);
    for (std::size_t j = 1; j < lpt.size(); ++j)
      expect_zero_of_C_near(lpt[j].nu, lpt[j].xi, Omega, F, w,
                            std::string(omega) + ", " + f + " at nu " + lower_string(lpt[j].nu, 20));
  }
}

TEST(ResonanceManifold, StationaryPointsOfFigure5IncludeTheSaddle) {
  PrecisionScope scope(bits_for_digits(kDigits));
  const WellParameters w = well_parameters(scope.precision());
  const Interval Omega = dec("1.184"), f = critical_amplitude_saddle(Omega, w.beta, w.alpha);
  auto points = stationary_points(Omega, f, w);
  bool found = false;
  for (const auto& p : points) {
    const Interval nu = p.at_pi ? pi_interval() : Interval(0);
    // dC/dxi = 0 there, by a central difference of C itself (not the
    // derivative formula the points are roots of): O(h^2) + O(10^-60 / h).
    const Interval h = dec("1e-20");
    const Interval slope =
        (resonance_manifold(nu, p.xi + h, Omega, f, w) - resonance_manifold(nu, p.xi - h, Omega, f, w)) / (2 * h);
    EXPECT_LT(boost::multiprecision::upper(abs(slope)), Real("1e-30")) << "at xi " << lower_string(p.xi, 20);
    if (p.at_pi && p.saddle && overlaps(p.xi, saddle_energy(Omega, w.beta))) found = true;
  }
  EXPECT_TRUE(found) << "no saddle at xi_s on nu = pi";
}

TEST(Model, DomainErrorsAreClear) {
  PrecisionScope scope(100);
  const WellParameters w = well_parameters(scope.precision());
  EXPECT_THROW(maximal_transient_energy(Interval(0), Interval(1), w), std::domain_error);
  EXPECT_THROW(maximal_transient_energy(Interval(1), Interval(-1), w), std::domain_error);
  EXPECT_THROW(resonance_manifold(Interval(0), dec("1.5"), Interval(1), Interval(1), w), std::domain_error);
  EXPECT_THROW(escape_amplitude(Interval(-1), w), std::domain_error);
}

}  // namespace qwell
