// The atlas's statistics (phase_ensemble, box_counting, escape_set_lines):
// every expectation is computed here independently of the code under test
// (the generator from the standard's recurrence, 2 pi from MPFR, the Wilson
// ends from their quadratic, z from erfc, quantiles and lengths by hand).
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "qwell/atlas/box_counting.hpp"
#include "qwell/atlas/escape_set_lines.hpp"
#include "qwell/atlas/phase_ensemble.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::atlas {

namespace {

// std::mt19937_64 written out from its definition ([rand.eng.mers]), for an
// independent check of both the library and the phases.
class Mt64 {
 public:
  explicit Mt64(std::uint64_t seed) {
    x_[0] = seed;
    for (std::size_t i = 1; i < n; ++i) x_[i] = 6364136223846793005ULL * (x_[i - 1] ^ (x_[i - 1] >> 62)) + i;
  }
  explicit Mt64(std::seed_seq& seq) {
    std::vector<std::uint32_t> a(2 * n);
    seq.generate(a.begin(), a.end());
    for (std::size_t i = 0; i < n; ++i) x_[i] = a[2 * i] + (static_cast<std::uint64_t>(a[2 * i + 1]) << 32);
    bool zero = (x_[0] & kUpper) == 0;
    for (std::size_t i = 1; i < n && zero; ++i) zero = x_[i] == 0;
    if (zero) x_[0] = 1ULL << 63;
  }
  std::uint64_t operator()() {
    const std::uint64_t y = (x_[i_] & kUpper) | (x_[(i_ + 1) % n] & ~kUpper);
    x_[i_] = x_[(i_ + 156) % n] ^ (y >> 1) ^ ((y & 1) ? 0xB5026F5AA96619E9ULL : 0);
    std::uint64_t z = x_[i_];
    i_ = (i_ + 1) % n;
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71D67FFFEDA60000ULL;
    z ^= (z << 37) & 0xFFF7EEE000000000ULL;
    return z ^ (z >> 43);
  }

 private:
  static constexpr std::size_t n = 312;
  static constexpr std::uint64_t kUpper = ~0ULL << 31;  // the w - r = 33 high bits
  std::uint64_t x_[n];
  std::size_t i_ = 0;
};

// floor(2 pi 10^15) with MPFR alone (not the precision layer's pi_interval).
std::uint64_t grid_size_from_mpfr() {
  mpfr_t x;
  mpfr_init2(x, 256);
  mpfr_const_pi(x, MPFR_RNDD);
  mpfr_mul_ui(x, x, 2000000000000000UL, MPFR_RNDD);
  mpfr_floor(x, x);
  const auto n = static_cast<std::uint64_t>(mpfr_get_ui(x, MPFR_RNDD));
  mpfr_clear(x);
  return n;
}

std::string expected_phase(std::uint64_t seed, std::uint64_t point, std::size_t index) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(point), static_cast<std::uint32_t>(point >> 32)};
  Mt64 g(seq);
  const std::uint64_t n = grid_size_from_mpfr();
  // floor(2^64 / n) n, from 128-bit arithmetic
  __extension__ typedef unsigned __int128 u128;
  const auto limit = static_cast<std::uint64_t>(((static_cast<u128>(1) << 64) / n) * n);
  std::uint64_t value = 0;
  for (std::size_t accepted = 0; accepted <= index;) {
    const std::uint64_t x = g();
    if (x < limit) {
      value = x % n;
      ++accepted;
    }
  }
  char text[64];
  std::snprintf(text, sizeof text, "%llu.%015llu", static_cast<unsigned long long>(value / 1000000000000000ULL),
                static_cast<unsigned long long>(value % 1000000000000000ULL));
  return text;
}

ExactDecimal dec(const std::string& s) { return *ExactDecimal::parse(s); }

EscapeResult run(bool escaped, double t, ResultClass c = ResultClass::converged) {
  EscapeResult r;
  r.result_class = c;
  r.escaped = escaped;
  r.t_escape = t;
  return r;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::string column(const std::vector<std::vector<std::string>>& rows, std::size_t row, const std::string& name) {
  for (std::size_t c = 0; c < rows[0].size(); ++c)
    if (rows[0][c] == name) return c < rows[row].size() ? rows[row][c] : std::string();
  ADD_FAILURE() << "no column " << name;
  return "";
}

// A line on [0, 1] at `levels`, every grid point given, verdict from v(j).
// Only the levels up to `given` are supplied (default: all).
template <class Verdict>
std::string synthetic_line(int levels, Verdict v, int given = -1) {
  LineSpec spec{dec("1.1"), dec("0"), dec("1"), dec("300"), levels};
  std::vector<std::pair<ExactDecimal, EscapeResult>> points;
  for (int k = 0; k <= (given < 0 ? levels : given); ++k)
    for (const ExactDecimal& f : line_level_points(spec, k)) {
      const long long j = std::llround(std::stod(f.text()) * std::ldexp(1.0, levels));
      points.emplace_back(f, run(v(j), 10));
    }
  return line_summary_csv(spec, points);
}

}  // namespace

TEST(PhaseEnsemble, LibraryGeneratorIsTheStandardOne) {
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ULL);  // [rand.predef]
  Mt64 mine(5489u);
  for (int i = 0; i < 9999; ++i) mine();
  EXPECT_EQ(mine(), 9981545732273789042ULL);
}

TEST(PhaseEnsemble, GridSizeIsFloorOfTwoPiScaled) { EXPECT_EQ(phase_grid_size(), grid_size_from_mpfr()); }

TEST(PhaseEnsemble, PhasesFollowTheDocumentedScheme) {
  for (std::uint64_t seed : {0ULL, 1ULL, 20261216ULL, 0xFFFFFFFFFFFFFFFFULL})
    for (std::size_t point : {0UL, 7UL, 123456789UL}) {
      const auto phases = ensemble_phases(seed, point, 40);
      ASSERT_EQ(phases.size(), 40u);
      for (std::size_t i : {0UL, 1UL, 17UL, 39UL})
        EXPECT_EQ(phases[i].text(), expected_phase(seed, point, i)) << "seed " << seed << " point " << point;
    }
}

TEST(PhaseEnsemble, PhasesAreInRangeDistinctAndPrefixStable) {
  const PrecisionScope scope(128);
  const Interval two_pi = pi_interval() * Interval(2);
  const auto phases = ensemble_phases(42, 3, 10000);
  std::set<std::string> seen;
  double mean = 0;
  for (const ExactDecimal& phi : phases) {
    ASSERT_FALSE(phi.negative()) << phi.text();
    ASSERT_LT(upper(phi.to_interval()), lower(two_pi)) << phi.text();
    seen.insert(phi.text());
    mean += std::stod(phi.text());
  }
  EXPECT_EQ(seen.size(), phases.size());
  // Uniform on [0, 2 pi): mean pi, standard error 2 pi / sqrt(12 * 10^4) ~ 0.018.
  EXPECT_NEAR(mean / 10000, M_PI, 0.1);
  const auto prefix = ensemble_phases(42, 3, 25);
  for (std::size_t i = 0; i < prefix.size(); ++i) EXPECT_EQ(prefix[i].text(), phases[i].text());
  EXPECT_NE(ensemble_phases(42, 4, 1)[0].text(), phases[0].text());
  EXPECT_NE(ensemble_phases(43, 3, 1)[0].text(), phases[0].text());
}

TEST(PhaseEnsemble, WilsonIntervalSolvesItsQuadratic) {
  // z with Phi(z) = 0.975, by bisection on erfc (not the Boost quantile).
  double a = 1, b = 3;
  for (int i = 0; i < 200; ++i) {
    const double m = (a + b) / 2;
    (0.5 * std::erfc(-m / std::sqrt(2.0)) < 0.975 ? a : b) = m;
  }
  const double z = a, z2 = z * z;
  for (long n : {1L, 10L, 37L, 1000L}) {
    const WilsonInterval none = wilson_interval(0, n), all = wilson_interval(n, n);
    const double nn = static_cast<double>(n);
    EXPECT_EQ(none.lower, 0.0);
    EXPECT_NEAR(none.upper, z2 / (nn + z2), 1e-13);
    EXPECT_EQ(all.upper, 1.0);
    EXPECT_NEAR(all.lower, nn / (nn + z2), 1e-13);
    for (long k = 1; k < n; k += std::max(1L, n / 7)) {
      const WilsonInterval w = wilson_interval(k, n);
      const double phat = static_cast<double>(k) / nn;
      for (double p : {w.lower, w.upper})
        EXPECT_NEAR((phat - p) * (phat - p), z2 * p * (1 - p) / nn, 1e-13) << k << " of " << n;
      EXPECT_LT(w.lower, phat);
      EXPECT_GT(w.upper, phat);
    }
  }
  const WilsonInterval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 1.0);
}

TEST(PhaseEnsemble, QuantilesAreType7) {
  const std::vector<double> data = {7, 1, 10, 3, 5, 2, 9, 4, 8, 6};  // 1..10 shuffled
  EXPECT_DOUBLE_EQ(quantile_type7(data, 0.25), 3.25);  // h = 2.25: 3 + 0.25 (4 - 3)
  EXPECT_DOUBLE_EQ(quantile_type7(data, 0.5), 5.5);
  EXPECT_DOUBLE_EQ(quantile_type7(data, 0.9), 9.1);
  EXPECT_DOUBLE_EQ(quantile_type7(data, 0), 1);
  EXPECT_DOUBLE_EQ(quantile_type7(data, 1), 10);
  EXPECT_DOUBLE_EQ(quantile_type7({4.5}, 0.1), 4.5);
  EXPECT_THROW(quantile_type7({}, 0.5), std::invalid_argument);
}

TEST(PhaseEnsemble, SummaryCountsClassesAndExcludesUnresolved) {
  const std::vector<EscapeResult> runs = {
      run(true, 50), run(true, 150), run(true, 250), run(true, 350),  // the last escapes after T = 300
      run(false, 300), run(false, 300), run(true, 20, ResultClass::unresolved), run(false, 300, ResultClass::unresolved),
      run(true, 100, ResultClass::estimate)};
  const EnsembleSummary s = summarize_ensemble(runs, 300);
  EXPECT_EQ(s.runs, 9);
  EXPECT_EQ(s.converged, 6);
  EXPECT_EQ(s.unresolved, 2);
  EXPECT_EQ(s.estimate, 1);
  EXPECT_EQ(s.escapes, 4);     // 50, 150, 250, 100
  EXPECT_EQ(s.no_escapes, 3);  // 350 (after T) and the two from rest
  EXPECT_DOUBLE_EQ(s.probability, 4.0 / 7.0);
  EXPECT_EQ(s.interval.lower, wilson_interval(4, 7).lower);
  EXPECT_DOUBLE_EQ(s.t_quantiles[2], 125);        // median of 50, 100, 150, 250
  EXPECT_DOUBLE_EQ(s.t_quantiles[0], 50 + 0.3 * 50);  // h = 0.3
  const auto fields = ensemble_fields();
  const auto values = ensemble_values(s);
  ASSERT_EQ(fields.size(), values.size());
  EXPECT_EQ(values[7], "0.571429");
  EXPECT_EQ(values[12], "125.000000");
  const EnsembleSummary none = summarize_ensemble({run(false, 300)}, 300);
  EXPECT_EQ(ensemble_values(none)[12], "");  // no escape: no quantile
}

TEST(EscapeSetLines, LevelsAreNestedDyadicExactDecimals) {
  const LineSpec spec{dec("1.1362"), dec("0.1"), dec("0.3"), dec("300"), 3};
  auto texts = [&](int k) {
    std::vector<std::string> t;
    for (const ExactDecimal& f : line_level_points(spec, k)) t.push_back(f.text());
    return t;
  };
  EXPECT_EQ(texts(0), (std::vector<std::string>{"0.1", "0.3"}));
  EXPECT_EQ(texts(1), (std::vector<std::string>{"0.2"}));
  EXPECT_EQ(texts(2), (std::vector<std::string>{"0.15", "0.25"}));
  EXPECT_EQ(texts(3), (std::vector<std::string>{"0.125", "0.175", "0.225", "0.275"}));
  EXPECT_EQ(line_level_points(spec, 10).size(), 512u);
  EXPECT_EQ(line_point_level(spec, dec("0.175")), 3);
  EXPECT_EQ(line_point_level(spec, dec("0.2000")), 1);
  EXPECT_EQ(line_point_level(spec, dec("0.3")), 0);
  EXPECT_EQ(line_point_level(spec, dec("0.1125")), -1);  // level 4 > spec.levels
  EXPECT_EQ(line_point_level(spec, dec("0.31")), -1);
  EXPECT_THROW(line_level_points(LineSpec{dec("1"), dec("0.3"), dec("0.1"), dec("300"), 2}, 1), std::invalid_argument);
}

TEST(EscapeSetLines, SummaryCountsIntervalsAndExcludesUnresolved) {
  // f = 0, 0.25, 0.5, 0.75, 1 with verdicts 0 1 1 0 U: one escape interval from
  // the midpoint 0.125 to 0.625 (length 0.5); the unresolved end is excluded.
  const LineSpec spec{dec("1"), dec("0"), dec("1"), dec("300"), 2};
  const std::vector<std::pair<ExactDecimal, EscapeResult>> points = {
      {dec("0.75"), run(false, 300)}, {dec("0"), run(false, 300)},  {dec("0.5"), run(true, 12)},
      {dec("0.25"), run(true, 40)},   {dec("1"), run(true, 5, ResultClass::unresolved)}};
  const auto rows = parse_csv(line_summary_csv(spec, points));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(column(rows, 3, "level"), "2");
  EXPECT_EQ(column(rows, 3, "points"), "5");
  EXPECT_EQ(column(rows, 3, "escape"), "2");
  EXPECT_EQ(column(rows, 3, "no_escape"), "2");
  EXPECT_EQ(column(rows, 3, "unresolved"), "1");
  EXPECT_EQ(column(rows, 3, "alternations"), "2");
  EXPECT_EQ(column(rows, 3, "escape_intervals"), "1");
  EXPECT_EQ(column(rows, 3, "min_interval"), "0.5");
  EXPECT_EQ(column(rows, 3, "max_interval"), "0.5");
  EXPECT_EQ(column(rows, 3, "eps"), "0.25");
  EXPECT_EQ(column(rows, 3, "boxes"), "2");
  // level 1 (0, 0.5, 1): 0 1 U -> one interval from 0.25 to the end of the line
  EXPECT_EQ(column(rows, 2, "max_interval"), "0.75");
  EXPECT_EQ(column(rows, 2, "alternations"), "1");
  EXPECT_EQ(column(rows, 1, "escape_intervals"), "0");
  EXPECT_EQ(column(rows, 1, "min_interval"), "");
  // any order, same bytes; a point twice or off the line is refused
  auto reversed = points;
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_EQ(line_summary_csv(spec, points), line_summary_csv(spec, reversed));
  auto twice = points;
  twice.push_back(points[0]);
  EXPECT_THROW(line_summary_csv(spec, twice), std::invalid_argument);
  EXPECT_THROW(line_summary_csv(spec, {{dec("0.3"), run(false, 300)}}), std::invalid_argument);
  // incomplete levels are marked
  const auto partial = parse_csv(line_summary_csv(spec, {points[0], points[1]}));
  EXPECT_NE(column(partial, 3, "note").find("incomplete"), std::string::npos);
}

TEST(BoxCounting, CountsTheCoverOfOpenIntervals) {
  // finest level 3 (units of 1/8): changes in (2, 3) and (5, 7)
  const std::vector<GridInterval> changes = {{5, 7}, {2, 3}};
  EXPECT_EQ(count_boxes(changes, 3, 3), 3);  // boxes 2, 5, 6
  EXPECT_EQ(count_boxes(changes, 3, 2), 3);  // [2,4), and [4,6), [6,8) both meet (5, 7)
  EXPECT_EQ(count_boxes(changes, 3, 1), 2);
  EXPECT_EQ(count_boxes(changes, 3, 0), 1);
  EXPECT_EQ(count_boxes({{0, 1}, {1, 2}, {2, 3}}, 3, 2), 2);  // overlapping covers counted once
}

TEST(BoxCounting, SingleThresholdHasDimensionZero) {
  const auto rows = parse_csv(synthetic_line(10, [](long long j) { return j > 377; }));
  EXPECT_EQ(column(rows, 11, "boxes"), "1");
  EXPECT_EQ(column(rows, 11, "dimension"), "0.000000");
  EXPECT_EQ(column(rows, 11, "dimension_error"), "0.000000");
  EXPECT_EQ(column(rows, 11, "fit_levels"), "11");
  EXPECT_EQ(column(rows, 11, "local_dimension"), "0.000000");
  EXPECT_EQ(column(rows, 1, "local_dimension"), "");        // level 0 alone: no slope
  EXPECT_EQ(column(rows, 2, "local_dimension_error"), "");  // levels 0, 1: no error
  // levels 7..10 missing: shown (their boxes cover the unlocated change widely), not fitted
  const auto partial = parse_csv(synthetic_line(10, [](long long j) { return j > 377; }, 6));
  EXPECT_EQ(column(partial, 11, "boxes"), "16");  // the change in (368, 384) (finest units): 16 boxes of level 10
  EXPECT_EQ(column(partial, 11, "fit_levels"), "7");
  EXPECT_EQ(column(partial, 11, "dimension"), "0.000000");
  EXPECT_NE(column(partial, 11, "note").find("incomplete"), std::string::npos);
}

TEST(BoxCounting, AlternationFillingTheLineHasDimensionOne) {
  const auto rows = parse_csv(synthetic_line(10, [](long long j) { return j % 2 == 1; }));
  EXPECT_EQ(column(rows, 11, "boxes"), "1024");
  EXPECT_NEAR(std::stod(column(rows, 11, "dimension")), 1.0, 1e-6);
  EXPECT_NEAR(std::stod(column(rows, 11, "local_dimension")), 1.0, 1e-6);
}

TEST(BoxCounting, CantorSetHasItsDimension) {
  // escape iff j / 2^L lies in the m-th stage of the middle-thirds Cantor set
  const int L = 14, m = 8;
  auto in_cantor = [&](long long j) {
    long long num = j;
    const long long den = 1LL << L;
    for (int d = 0; d < m; ++d) {
      num *= 3;
      const long long digit = num / den, rest = num % den;
      if (digit == 1 && rest != 0) return false;
      num = rest + (digit == 3 ? den : 0);
    }
    return true;
  };
  const auto rows = parse_csv(synthetic_line(L, in_cantor));
  const double d = std::stod(column(rows, L + 1, "dimension"));
  const double se = std::stod(column(rows, L + 1, "dimension_error"));
  std::printf("Cantor: dimension %.4f +- %.4f (log 2 / log 3 = %.4f)\n", d, se, std::log(2.0) / std::log(3.0));
  EXPECT_NEAR(d, std::log(2.0) / std::log(3.0), 2 * se);
  EXPECT_LT(se, 0.1);
}

}  // namespace qwell::atlas
