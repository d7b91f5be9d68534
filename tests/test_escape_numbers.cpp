// The numbers `qwell escape` prints against the verdict beside them (issue 18,
// items 2, 3, 19, 21): at grazing points, found here by bisection in f with a
// 50-digit run of the integrator, max |q| sits within 1e-5 ... 1e-30 of the
// well's edge, and every numeric field must agree with the printed verdict and
// with the accurate value to the digits it prints.
#include <gtest/gtest.h>

#include <gmp.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "qwell/dynamics/slow_flow.hpp"
#include "qwell/dynamics/taylor_integrator.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"
#include "run_command.hpp"

namespace qwell::testing {
namespace {

constexpr long kDigits = 50;        // the accurate runs
constexpr long kPlaces = 36;        // f = N * 10^-kPlaces
const char* const kOmega = "1.25";
const char* const kT = "20";

std::string f_text(const mpz_t n) {
  char* digits = mpz_get_str(nullptr, 10, n);
  std::string s = std::string(digits) + "e-" + std::to_string(kPlaces);
  free(digits);
  return s;
}

struct Accurate {
  bool escaped = false;
  Real max_abs_q;
};
Accurate accurate_run(const std::string& f) {
  PrecisionScope scope(bits_for_digits(kDigits));
  IntegrationOptions o;
  o.digits = kDigits;
  const Forcing<Real> forcing{Real(kOmega), Real(f), Real(0), ForcingPhase::cosine};
  const auto t = integrate_taylor(forcing, Real(0), Real(0), Real(kT), o);
  return {t.escaped, t.max_abs_q};
}

// Significant digits of a plain decimal "0.999..." or "1".
long significant_digits(const std::string& s) {
  long n = 0;
  bool leading = true;
  for (char c : s) {
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++n;
  }
  return n;
}

nlohmann::json escape_json(const std::string& f) {
  const CommandResult r = run(std::string("escape --Omega ") + kOmega + " --f " + f + " --T " + kT + " --format json", false);
  EXPECT_EQ(r.exit_code, 0) << f << "\n" << r.output;
  return nlohmann::json::parse(r.output);
}

// Grazing points on both sides of the first escape at (1.25, T = 20): the
// no-escape points of the bisection, keyed by the decade of their margin
// 1 - max |q|, and the escaping ones.
struct Grazing {
  std::map<int, std::string> inside;  // -log10(margin) rounded down -> f
  std::vector<std::string> escaping;
};
const Grazing& grazing_points() {
  static const Grazing g = [] {
    Grazing out;
    mpz_t lo, hi, mid;
    mpz_inits(lo, hi, mid, nullptr);
    mpz_ui_pow_ui(lo, 10, kPlaces);
    mpz_set(hi, lo);
    mpz_mul_ui(lo, lo, 1);  // f = 0.1 ... 0.35 scaled below
    mpz_tdiv_q_ui(lo, lo, 10);
    mpz_mul_ui(hi, hi, 35);
    mpz_tdiv_q_ui(hi, hi, 100);
    EXPECT_FALSE(accurate_run(f_text(lo)).escaped);
    EXPECT_TRUE(accurate_run(f_text(hi)).escaped);
    for (int i = 0; i < 120; ++i) {
      mpz_add(mid, lo, hi);
      mpz_tdiv_q_ui(mid, mid, 2);
      if (mpz_cmp(mid, lo) == 0) break;
      const std::string f = f_text(mid);
      const Accurate a = accurate_run(f);
      if (a.escaped) {
        mpz_set(hi, mid);
        if (out.escaping.size() < 40) out.escaping.push_back(f);
      } else {
        mpz_set(lo, mid);
        PrecisionScope scope(bits_for_digits(kDigits));
        const double margin = Real(1 - a.max_abs_q).convert_to<double>();
        if (margin > 0) out.inside[static_cast<int>(std::floor(-std::log10(margin)))] = f;
      }
    }
    mpz_clears(lo, hi, mid, nullptr);
    return out;
  }();
  return g;
}

TEST(EscapeNumbers, GrazingBelowTheEdgePrintsMaxAbsQBelowOneAndRight) {
  const Grazing& g = grazing_points();
  // Margins halve with each bisection step: most decades from 1e-4 to 1e-30 are met.
  long decades = 0;
  for (const auto& [decade, f] : g.inside) decades += decade >= 4;
  EXPECT_GE(decades, 20);
  ASSERT_FALSE(g.inside.empty());
  EXPECT_GE(g.inside.rbegin()->first, 30);
  for (int decade : {11, 30})
    if (g.inside.count(decade)) std::cout << "grazing point, margin ~1e-" << decade << ": f = " << g.inside.at(decade) << "\n";
  for (const auto& [decade, f] : g.inside) {
    if (decade < 4) continue;
    const nlohmann::json j = escape_json(f);
    ASSERT_FALSE(j.at("escaped").get<bool>()) << f;
    ASSERT_EQ(j.at("class"), "converged") << f;
    // Every number a decimal string, never a JSON double.
    for (const char* k : {"max_abs_q", "max_energy", "first_beat_max_energy", "first_beat_end", "agreement"})
      EXPECT_TRUE(j.at(k).is_string()) << k << " at f = " << f;
    const std::string q = j.at("max_abs_q").get<std::string>();
    EXPECT_EQ(q.rfind("0.", 0), 0u) << "max_abs_q " << q << " beside escaped false, margin 1e-" << decade;
    // Its digits are right: within one unit of its last digit of the accurate value.
    PrecisionScope scope(bits_for_digits(kDigits));
    const Accurate a = accurate_run(f);
    const long d = significant_digits(q);
    EXPECT_LE(Real(abs(Real(q) - a.max_abs_q)), Real(pow(Real(10), -d))) << q << " at f = " << f;
    // max H0 >= max |q|^4 (at the turning point of max |q|, H0 = q^4), to the digits printed.
    const Real energy(j.at("max_energy").get<std::string>());
    EXPECT_GE(Real(energy + pow(Real(10), 2 - d)), Real(pow(a.max_abs_q, 4))) << f;
    // The first beat's maximum is part of the whole run's.
    EXPECT_LE(Real(j.at("first_beat_max_energy").get<std::string>()), Real(energy + pow(Real(10), 2 - d))) << f;
    // The text output (the tables' 11 digits) agrees with the verdict too.
    const CommandResult text = run(std::string("escape --Omega ") + kOmega + " --f " + f + " --T " + kT, false);
    EXPECT_NE(text.output.find("max_abs_q              0."), std::string::npos) << text.output;
  }
}

TEST(EscapeNumbers, GrazingEscapesPrintMaxAbsQOneAndATimeBeforeT) {
  const Grazing& g = grazing_points();
  ASSERT_GE(g.escaping.size(), 5u);
  for (std::size_t i = g.escaping.size() - 5; i < g.escaping.size(); ++i) {
    const nlohmann::json j = escape_json(g.escaping[i]);
    ASSERT_TRUE(j.at("escaped").get<bool>());
    EXPECT_EQ(j.at("max_abs_q"), "1");
    EXPECT_LT(std::stod(j.at("t_escape").get<std::string>()), std::stod(kT));
  }
}

// Item 2: the first-beat quadrature at the points, which made Boost's
// tanh_sinh throw: a finite positive estimate, and the run answers.
TEST(EscapeNumbers, FirstBeatNearOmegaStarIsEstimated) {
  for (const char* point : {"--Omega 1.128 --f 0.222", "--Omega 1.1001 --f 0.20115", "--Omega 1.132 --f 0.225",
                            "--Omega 1.199 --f 0.2085"}) {
    const CommandResult r = run(std::string("escape ") + point + " --T 5 --integrator taylor-double --format json", false);
    ASSERT_EQ(r.exit_code, 0) << point << "\n" << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    EXPECT_GT(std::stod(j.at("first_beat_end").get<std::string>()), 0) << point;
  }
}

// Item 3: tiny f and huge Omega: the analysis certified or NOT CERTIFIED in its
// field (exit 1), never an internal error.
TEST(EscapeNumbers, TinyFAndHugeOmegaAnswer) {
  const CommandResult tiny = run("escape --Omega 1.1 --f 1e-80 --T 10 --format json", false);
  EXPECT_EQ(tiny.exit_code, 0) << tiny.output;
  EXPECT_EQ(nlohmann::json::parse(tiny.output).at("mechanism"), "MMpi");
  for (const char* point : {"--Omega 1.1 --f 1e-1000 --T 1", "--Omega 1e6 --f 0.2 --T 1e-3"}) {
    const CommandResult r = run(std::string("escape ") + point, true);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << point << "\n" << r.output;
  }
}

// Items 4, 5: limits checked before the work, exit 2 naming them.
TEST(EscapeNumbers, WorkLimitsAreCheckedFirst) {
  for (const char* args : {"--Omega 1e100 --f 0.2 --T 1e-3", "--Omega 1.1 --f 1e31 --T 1", "--Omega 1000 --f 0.2 --T 2000",
                           "--Omega 1.1 --f 0.2 --T 10 --phi 1e17",
                           "--Omega 1.1 --f 0.2 --T 10 --precision 100000",
                           "--Omega 1.1 --f 0.2 --T 10 --precision 500 --max-digits 400",
                           "--Omega 1.1 --f 0.2 --T 10 --max-digits 100000",
                           "--Omega 1.1 --f 0.2 --T 10 --certify --certify-digits 20000",
                           "--Omega 1.1 --f 0.2 --T 10 --certify-digits 40"}) {
    const CommandResult r = run(std::string("escape ") + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  }
}

TEST(EscapeNumbers, HugeFAnswers) {
  for (const char* f : {"1e22", "1e25", "1e30"}) {
    const CommandResult r = run(std::string("escape --Omega 1.1 --T 10 --format json --f ") + f, false);
    ASSERT_EQ(r.exit_code, 0) << f << "\n" << r.output;
    EXPECT_TRUE(nlohmann::json::parse(r.output).at("escaped").get<bool>()) << f;
  }
}

// The slow flow's first beat by quadrature against Eq. (10) integrated as an
// ODE to its turning point (two routes), across the grid of item 2.
TEST(EscapeNumbers, FirstBeatQuadratureAgreesWithTheOdeOnTheGrid) {
  PrecisionScope scope(bits_for_digits(30));
  const CommandResult beta = run("eval beta --digits 20 --format json", false);
  const CommandResult alpha = run("eval alpha --digits 20 --format json", false);
  const double b = std::stod(nlohmann::json::parse(beta.output).at("value").get<std::string>());
  const double a = std::stod(nlohmann::json::parse(alpha.output).at("value").get<std::string>());
  for (double Omega : {1.1, 1.128, 1.1362, 1.15, 1.2})
    for (double f : {0.2, 0.20115, 0.222, 0.225, 0.25}) {
      // The LPT's end: the first positive s with |2 s^2 (s - beta Omega)| = f alpha (Eq. (28)), by bisection.
      auto gap = [&](double x) { return std::abs(2 * x * x * (x - b * Omega)) - f * a; };
      double lo = 0, hi = 0;
      while (gap(hi) < 0) {
        lo = hi;
        hi += 1e-3;
      }
      for (int i = 0; i < 200; ++i) (gap((lo + hi) / 2) < 0 ? lo : hi) = (lo + hi) / 2;
      const LptSlowFlow flow{Omega, f, b, a, lo};
      const double beat = lpt_first_beat_duration(flow);
      ASSERT_TRUE(std::isfinite(beat)) << Omega << " " << f;
      const SlowFlowRun ode = integrate_lpt_slow_flow(flow);
      EXPECT_NEAR(2 * ode.tau_max, beat, 1e-4 * beat) << Omega << " " << f;
    }
}

}  // namespace
}  // namespace qwell::testing
