// Every constant: certified, by at least two certified routes that overlap,
// each route tight, estimates agreeing to the digits they can reach.
#include <gtest/gtest.h>

#include "qwell/elliptic/complete_k.hpp"
#include "qwell/model/constants.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "random_precision.hpp"

namespace qwell {

TEST(Constants, EveryConstantIsCertifiedByConsistentRoutesAtRandomPrecisions) {
  for (long digits : testing::random_digits(50, 2000, 4, 314159)) {
    SCOPED_TRACE("digits = " + std::to_string(digits));
    ConstantEngine engine(digits);
    for (const auto& spec : constant_specs()) {
      SCOPED_TRACE(spec.name);
      ConstantReport r = engine.evaluate(spec);
      EXPECT_TRUE(r.value.certified);
      EXPECT_TRUE(r.consistent);
      EXPECT_GE(r.certified_routes_run, 2);
      for (const auto& route : r.routes) {
        if (!route.ran) continue;
        if (route.spec->kind == RouteKind::certified) {
          EXPECT_GE(route.digits, digits - 3) << route.spec->id;
        } else {
          EXPECT_GE(route.digits, std::min(digits, route.spec->estimate_digits) - 5) << route.spec->id;
        }
      }
    }
  }
}

TEST(Constants, ValuesAreStableAcrossPrecisions) {
  // The 50-digit value must be the 50-digit prefix rounding of the 300-digit
  // one (both correctly rounded, so this holds unless one is wrong).
  ConstantEngine low(50), high(300);
  for (const auto& spec : constant_specs()) {
    ConstantReport a = low.evaluate(spec), b = high.evaluate(spec);
    PrecisionScope scope(bits_for_digits(400));
    Interval va = point(Real(a.value.value)), vb = point(Real(b.value.value));
    Interval gap = abs(va - vb);
    Interval ulp50 = abs(va) * point(Real("1e-49"));
    EXPECT_LT(boost::multiprecision::upper(gap), boost::multiprecision::lower(ulp50)) << spec.name;
  }
}

TEST(Constants, CatalogueHasTheStableNames) {
  for (const char* name : {"K_inv_sqrt2", "K_i", "eta", "beta", "omega_coef", "alpha", "Omega_hat", "f_hat",
                           "Omega_star", "f_star"})
    EXPECT_NE(find_constant(name), nullptr) << name;
  EXPECT_EQ(find_constant("Kinv"), nullptr);
}

TEST(Constants, EveryRouteHandleHasExactlyOneSpec) {
  for (int r = 0; r <= static_cast<int>(Route::f_star_f_s_at_Omega_star); ++r) {
    int found = 0;
    for (const auto& spec : constant_specs())
      for (const auto& route : spec.routes)
        if (route.kind == RouteKind::certified && route.handle == static_cast<Route>(r)) ++found;
    EXPECT_EQ(found, 1) << "route " << r;
  }
}

// Routes computed on two threads first (ConstantEngine::precompute) give the
// report a single thread gives, value, radius and route digits alike.
TEST(Constants, TwoThreadsGiveTheSingleThreadReport) {
  for (long digits : {30L, 3000L}) {
    SCOPED_TRACE("digits = " + std::to_string(digits));
    ConstantEngine alone(digits), pair(digits);
    std::vector<const ConstantSpec*> all;
    for (const auto& s : constant_specs()) all.push_back(&s);
    pair.precompute(all, 2);
    for (const ConstantSpec* s : all) {
      const ConstantReport a = alone.evaluate(*s, false), b = pair.evaluate(*s, false);
      EXPECT_EQ(a.value.value, b.value.value) << s->name;
      EXPECT_EQ(a.value.radius, b.value.radius) << s->name;
      ASSERT_EQ(a.routes.size(), b.routes.size());
      for (std::size_t i = 0; i < a.routes.size(); ++i) EXPECT_EQ(a.routes[i].digits, b.routes[i].digits) << s->name;
    }
  }
}

TEST(Constants, ThetaAfterGaussTransformationsMatchesTheDirectSeries) {
  // From 10^4 digits the theta route sums theta_3 at e^-32pi after five Gauss
  // transformations (below, the plain series);
  // the direct series at e^-pi (six times the terms) must overlap it, and
  // both must pin K(1/sqrt2) to the working precision.
  for (const long digits : {60L, 12000L}) {
    PrecisionScope scope(bits_for_digits(digits));
    const Interval direct = complete_k_inv_sqrt2_theta();
    const Interval transformed = complete_k_inv_sqrt2_theta_from_exp_half_pi(exp_ball(-pi_interval() / 2));
    EXPECT_TRUE(overlaps(direct, transformed)) << digits;
    EXPECT_GE(accurate_digits(transformed, digits), digits) << digits;
    EXPECT_GE(accurate_digits(direct, digits), digits) << digits;
  }
}

}  // namespace qwell
