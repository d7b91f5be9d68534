// The Taylor integrator of Eq. (2), against facts established without it:
// energy conservation, the free period from the certified K (Eq. (13)), the
// recurrence against a symbolic series (GiNaC), a closed form for a grazing
// escape, finite differences for the first variation, and a higher precision.
#include <gtest/gtest.h>

#include <ginac/ginac.h>

#include <cmath>
#include <sstream>

#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/dynamics/taylor_series.hpp"
#include "qwell/elliptic/complete_k.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

namespace {

Real decimal(const char* s) { return midpoint(ExactDecimal::parse(s)->to_interval()); }

Forcing<Real> forcing(const char* Omega, const char* f, ForcingPhase phase = ForcingPhase::cosine) {
  return {decimal(Omega), decimal(f), Real(0), phase};
}

Real energy(const Real& q, const Real& p) { return p * p / 2 + q * q * q * q; }

}  // namespace

TEST(TaylorIntegrator, ConservesEnergyToWorkingPrecisionWithoutForcing) {
  PrecisionScope scope(bits_for_digits(40));
  IntegrationOptions options;
  options.digits = 40;
  const Real q0 = decimal("0.3"), p0 = decimal("0.8");
  const auto run = integrate_taylor(forcing("1", "0"), q0, p0, Real(60), options);
  ASSERT_FALSE(run.escaped);
  EXPECT_LT(abs(energy(run.q_end, run.p_end) - energy(q0, p0)), Real("1e-36"));

  IntegrationOptions fast;
  const auto d = integrate_taylor(Forcing<double>{1.0, 0.0, 0.0}, 0.3, 0.8, 60.0, fast);
  EXPECT_LT(std::abs(d.p_end * d.p_end / 2 + std::pow(d.q_end, 4) - (0.32 + std::pow(0.3, 4))), 1e-13);
}

// Eq. (13): omega(xi) = (pi / K(1/sqrt2)) xi^(1/4), so the free orbit of energy
// xi returns to its start after 2 K(1/sqrt2) xi^(-1/4), and is at the mirror
// point after half of it.
TEST(TaylorIntegrator, FreePeriodIsTwoKTimesEnergyToMinusOneQuarter) {
  PrecisionScope scope(bits_for_digits(45));
  const Real K = midpoint(complete_k_agm(rational(1, 2)));
  IntegrationOptions options;
  options.digits = 45;
  for (const char* xi_text : {"0.5", "0.05"}) {
    const Real xi = decimal(xi_text);
    const Real p0 = sqrt(2 * xi);
    const Real period = 2 * K / sqrt(sqrt(xi));
    const auto full = integrate_taylor(forcing("1", "0"), Real(0), p0, period, options);
    EXPECT_LT(abs(full.q_end), Real("1e-38")) << xi_text;
    EXPECT_LT(abs(full.p_end - p0), Real("1e-38")) << xi_text;
    const auto half = integrate_taylor(forcing("1", "0"), Real(0), p0, Real(period / 2), options);
    EXPECT_LT(abs(half.q_end), Real("1e-38")) << xi_text;
    EXPECT_LT(abs(half.p_end + p0), Real("1e-38")) << xi_text;
    // The maximal displacement is xi^(1/4), reached at the turning points.
    EXPECT_LT(abs(full.max_abs_q - sqrt(sqrt(xi))), Real("1e-38")) << xi_text;
    EXPECT_LT(abs(full.max_energy - xi), Real("1e-38")) << xi_text;
  }
}

// The recurrence against the series solution built symbolically by Picard
// iteration, q_(n+1) = q0 + p0 t + int int (-4 q_n^3 + f g(Omega t)), in exact
// rationals.
TEST(TaylorSeries, MatchesSymbolicPicardSeries) {
  constexpr int kTerms = 14;
  const GiNaC::symbol t("t");
  const GiNaC::numeric q0(3, 10), p0(-1, 4), Omega(11, 10), f(9, 40);
  for (ForcingPhase phase : {ForcingPhase::cosine, ForcingPhase::sine}) {
    const GiNaC::ex g = phase == ForcingPhase::cosine ? GiNaC::cos(Omega * t) : GiNaC::sin(Omega * t);
    const GiNaC::ex g_series = GiNaC::series_to_poly(GiNaC::series(g, t, kTerms + 1));
    auto truncate = [&](const GiNaC::ex& e) {
      GiNaC::ex out = 0;
      const GiNaC::ex expanded = GiNaC::expand(e);
      for (int k = 0; k <= kTerms; ++k) out += expanded.coeff(t, k) * GiNaC::pow(t, k);
      return out;
    };
    GiNaC::ex q = q0 + p0 * t;
    for (int n = 0; n < kTerms; ++n) {
      const GiNaC::ex acceleration = truncate(-4 * GiNaC::pow(q, 3) + f * g_series);
      GiNaC::ex twice = 0;
      for (int k = 0; k <= kTerms; ++k)
        twice += acceleration.coeff(t, k) * GiNaC::pow(t, k + 2) / ((k + 1) * (k + 2));
      q = truncate(q0 + p0 * t + twice);
    }
    PrecisionScope scope(bits_for_digits(50));
    TaylorSeries<Real> series;
    series.resize(kTerms, false);
    const Forcing<Real> fr{Real(11) / 10, Real(9) / 40, Real(0), phase};
    series.compute(fr, Real(0), Real(3) / 10, Real(-1) / 4);
    for (int k = 0; k <= kTerms; ++k) {
      const GiNaC::numeric c = GiNaC::ex_to<GiNaC::numeric>(q.coeff(t, k));
      std::ostringstream numerator, denominator;
      numerator << c.numer();
      denominator << c.denom();
      const Real exact = Real(numerator.str()) / Real(denominator.str());
      EXPECT_LT(abs(series.q[k] - exact), Real("1e-45") * (1 + abs(exact))) << "k = " << k;
    }
  }
}

// Near its turning point a free orbit of amplitude a = 1 + eps (energy a^4)
// satisfies q = a - 2 a^3 tau^2 + O(tau^4), tau measured from the turning
// point at a quarter period K / (2 a): the crossing |q| = 1 is at
// tau = sqrt(eps / (2 a^3)) (1 + O(eps)) before it. A step-end test misses
// such an excursion; the step's own polynomial does not.
TEST(TaylorIntegrator, FindsGrazingEscapesBetweenStepEnds) {
  double K = 0;
  {
    PrecisionScope scope(bits_for_digits(30));
    K = to_double(complete_k_agm(rational(1, 2)));
  }
  for (double eps : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const double a = 1 + eps;
    const double p0 = std::sqrt(2 * std::pow(a, 4));
    const auto run = integrate_taylor(Forcing<double>{1.0, 0.0, 0.0}, 0.0, p0, 10.0, IntegrationOptions{});
    ASSERT_TRUE(run.escaped) << eps;
    const double tau = std::sqrt(eps / (2 * a * a * a));
    EXPECT_NEAR(run.t_end, K / (2 * a) - tau, 1e-3 * tau + 1e-12) << eps;
    EXPECT_NEAR(run.q_end, 1.0, 1e-14) << eps;
    EXPECT_LE(run.overshoot, eps + 1e-14) << eps;
  }
}

// The first variation against central finite differences of a 60-digit run.
TEST(TaylorIntegrator, FirstVariationMatchesFiniteDifferences) {
  PrecisionScope scope(bits_for_digits(60));
  IntegrationOptions options;
  options.digits = 60;
  options.variational = true;
  const auto F = forcing("1.1", "0.2");
  const Real q0 = decimal("0.1"), p0 = decimal("0.2"), T(40), delta("1e-25");
  const auto run = integrate_taylor(F, q0, p0, T, options);
  options.variational = false;
  double largest = 0;
  for (int column = 0; column < 2; ++column) {
    const Real dq = column == 0 ? delta : Real(0), dp = column == 1 ? delta : Real(0);
    const auto plus = integrate_taylor(F, Real(q0 + dq), Real(p0 + dp), T, options);
    const auto minus = integrate_taylor(F, Real(q0 - dq), Real(p0 - dp), T, options);
    largest = std::max({largest, std::abs(Real((plus.q_end - minus.q_end) / (2 * delta)).convert_to<double>()),
                        std::abs(Real((plus.p_end - minus.p_end) / (2 * delta)).convert_to<double>())});
  }
  EXPECT_NEAR(run.log10_variational_growth, std::log10(largest), 1e-9);
  EXPECT_GT(run.log10_variational_growth, 0.5);
}

// An early escape: double precision and 30 digits agree with 60 digits to
// their own accuracy.
TEST(TaylorIntegrator, EarlyEscapeAgreesAcrossPrecisions) {
  PrecisionScope scope(bits_for_digits(60));
  IntegrationOptions high;
  high.digits = 60;
  const auto reference = integrate_taylor(forcing("1.1", "0.225"), Real(0), Real(0), Real(200), high);
  ASSERT_TRUE(reference.escaped);
  Trajectory<Real> lower;
  {
    PrecisionScope thirty(bits_for_digits(30));
    IntegrationOptions options;
    options.digits = 30;
    lower = integrate_taylor(forcing("1.1", "0.225"), Real(0), Real(0), Real(200), options);
  }
  ASSERT_TRUE(lower.escaped);
  EXPECT_LT(abs(lower.t_end - reference.t_end), Real("1e-18"));
  const auto d = integrate_taylor(Forcing<double>{1.1, 0.225, 0.0}, 0.0, 0.0, 200.0, IntegrationOptions{});
  ASSERT_TRUE(d.escaped);
  EXPECT_NEAR(d.t_end, reference.t_end.convert_to<double>(), 1e-7);
  EXPECT_NEAR(d.max_energy, reference.max_energy.convert_to<double>(), 1e-9);
}

// The reference pair's higher run takes its Cauchy products in scaled fixed
// point: at the same digits it must agree with the MPFR run to about those
// digits (the sensitivity of this early escape is ~1e3), and escape alike.
TEST(TaylorIntegrator, ScaledFixedPointRunAgreesWithTheMpfrRunToItsDigits) {
  PrecisionScope scope(bits_for_digits(136));
  IntegrationOptions options;
  options.digits = 136;
  const auto mpfr = integrate_taylor(forcing("1.1", "0.225"), Real(0), Real(0), Real(200), options);
  options.scaled_fixed_point = true;
  const auto fixed = integrate_taylor(forcing("1.1", "0.225"), Real(0), Real(0), Real(200), options);
  ASSERT_TRUE(mpfr.escaped);
  ASSERT_TRUE(fixed.escaped);
  EXPECT_NE(mpfr.t_end, fixed.t_end);  // different arithmetic, not the same code path
  EXPECT_LT(abs(fixed.t_end - mpfr.t_end), Real("1e-125"));
  EXPECT_LT(abs(fixed.p_end - mpfr.p_end), Real("1e-125"));
  EXPECT_LT(abs(fixed.max_energy - mpfr.max_energy), Real("1e-125"));
  EXPECT_EQ(fixed.steps, mpfr.steps);
}

}  // namespace qwell

namespace qwell {
// The LPT's first beat two ways: Eq. (10) integrated as an ODE until the
// energy stops rising, and the quadrature of d tau / ds along C = 0; both
// reach the root of Eq. (28) and agree on the time.
TEST(SlowFlow, OdeAndQuadratureAgreeOnTheFirstBeat) {
  // beta, alpha to double: Eqs. (12), (16) from the certified constants.
  PrecisionScope scope(bits_for_digits(30));
  const Interval K = complete_k_agm(rational(1, 2));
  const double beta = to_double(4 * K / (3 * pi_interval()));
  const double eta = std::exp(-M_PI / 2), k_i = to_double(K) / std::sqrt(2.0);
  const double alpha = 2 * M_PI * eta / (k_i * (1 + eta * eta));
  for (double Omega : {1.0, 1.115, 1.184}) {
    const double f = 0.2;
    // The LPT's end: the first positive s with |2 s^2 (s - beta Omega)| = f alpha (Eq. (28)).
    auto gap = [&](double x) { return std::abs(2 * x * x * (x - beta * Omega)) - f * alpha; };
    double lo = 0, hi = 0;
    while (gap(hi) < 0) {
      lo = hi;
      hi += 1e-3;
    }
    for (int i = 0; i < 200; ++i) (gap((lo + hi) / 2) < 0 ? lo : hi) = (lo + hi) / 2;
    const double s = lo;
    const LptSlowFlow flow{Omega, f, beta, alpha, s};
    const SlowFlowRun run = integrate_lpt_slow_flow(flow);
    EXPECT_NEAR(run.xi_max, std::pow(s, 4), 1e-9) << Omega;
    EXPECT_NEAR(2 * run.tau_max, lpt_first_beat_duration(flow), 1e-5 * lpt_first_beat_duration(flow)) << Omega;
    EXPECT_LT(run.largest_C, 1e-10) << Omega;
  }
}
}  // namespace qwell
