#include "qwell/atlas/phase_ensemble.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>

#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::atlas {

const char* const kPhaseScheme =
    "phi = n / 10^15, n uniform on {0..N-1}, N = floor(2 pi 10^15) (certified); "
    "n = x mod N for the accepted outputs x < floor(2^64/N) N of std::mt19937_64 seeded with "
    "std::seed_seq{seed_lo32, seed_hi32, point_lo32, point_hi32}; sample i = i-th accepted draw";

namespace {

std::uint64_t pow10(int d) {
  std::uint64_t p = 1;
  for (int i = 0; i < d; ++i) p *= 10;
  return p;
}

std::uint64_t certified_grid_size() {
  // 2 pi 10^D < 2^63: its floor is decided at 128 bits unless 2 pi 10^D
  // were within 2^-60 of an integer, in which case the check below throws.
  const PrecisionScope scope(128);
  const Interval scaled = pi_interval() * Interval(2) * Interval(pow10(kPhaseDecimals));
  const Real lo = floor(Real(lower(scaled)));
  const Real hi = floor(Real(upper(scaled)));
  if (lo != hi) throw std::logic_error("phase_grid_size: floor(2 pi 10^D) not decided at 128 bits");
  return lo.convert_to<std::uint64_t>();
}

std::string format_phase(std::uint64_t n) {
  const std::uint64_t scale = pow10(kPhaseDecimals);
  std::string fraction = std::to_string(n % scale);
  fraction.insert(0, static_cast<std::size_t>(kPhaseDecimals) - fraction.size(), '0');
  return std::to_string(n / scale) + "." + fraction;
}

std::string fixed6(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, 6);
  return std::string(buffer, r.ptr);
}

}  // namespace

std::uint64_t phase_grid_size() {
  static const std::uint64_t n = certified_grid_size();
  return n;
}

std::vector<ExactDecimal> ensemble_phases(std::uint64_t seed, std::size_t point_index, std::size_t count) {
  const std::uint64_t n = phase_grid_size();
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  // floor(2^64 / N) N, the acceptance bound, without 2^64 itself.
  const std::uint64_t per = max / n + (max % n == n - 1 ? 1 : 0);
  const std::uint64_t limit = per * n;  // < 2^64: N is no power of two
  const auto p = static_cast<std::uint64_t>(point_index);
  std::seed_seq seq{static_cast<std::uint32_t>(seed & 0xffffffffu), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(p & 0xffffffffu), static_cast<std::uint32_t>(p >> 32)};
  std::mt19937_64 generator(seq);
  std::vector<ExactDecimal> phases;
  phases.reserve(count);
  while (phases.size() < count) {
    const std::uint64_t x = generator();
    if (x >= limit) continue;
    phases.push_back(*ExactDecimal::parse(format_phase(x % n)));
  }
  return phases;
}

WilsonInterval wilson_interval(long escapes, long trials) {
  if (trials <= 0) return {0, 1};
  if (escapes < 0 || escapes > trials) throw std::invalid_argument("wilson_interval: escapes outside [0, trials]");
  static const double z = boost::math::quantile(boost::math::normal_distribution<double>(), 0.975);
  const double n = static_cast<double>(trials);
  const double phat = static_cast<double>(escapes) / n;
  const double z2 = z * z;
  const double denominator = 1 + z2 / n;
  const double center = (phat + z2 / (2 * n)) / denominator;
  const double half = z * std::sqrt(phat * (1 - phat) / n + z2 / (4 * n * n)) / denominator;
  WilsonInterval w{std::max(0.0, center - half), std::min(1.0, center + half)};
  if (escapes == 0) w.lower = 0;      // the root p = 0 of the quadratic, exactly
  if (escapes == trials) w.upper = 1;  // the root p = 1
  return w;
}

double quantile_type7(std::vector<double> sample, double q) {
  if (sample.empty()) throw std::invalid_argument("quantile_type7: empty sample");
  if (!(q >= 0 && q <= 1)) throw std::invalid_argument("quantile_type7: q outside [0, 1]");
  std::sort(sample.begin(), sample.end());
  const double h = static_cast<double>(sample.size() - 1) * q;
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sample.size()) return sample.back();
  return sample[i] + (h - static_cast<double>(i)) * (sample[i + 1] - sample[i]);
}

EnsembleSummary summarize_ensemble(const std::vector<EscapeResult>& results, double T) {
  EnsembleSummary s;
  s.T = T;
  s.runs = static_cast<long>(results.size());
  std::vector<double> times;
  for (const EscapeResult& r : results) {
    switch (r.result_class) {
      case ResultClass::converged: ++s.converged; break;
      case ResultClass::unresolved: ++s.unresolved; continue;
      case ResultClass::estimate: ++s.estimate; break;
    }
    if (r.escaped && r.t_escape < T) {
      ++s.escapes;
      times.push_back(r.t_escape);
    } else {
      ++s.no_escapes;
    }
  }
  const long resolved = s.escapes + s.no_escapes;
  s.probability = resolved > 0 ? static_cast<double>(s.escapes) / static_cast<double>(resolved)
                               : std::numeric_limits<double>::quiet_NaN();
  s.interval = wilson_interval(s.escapes, resolved);
  for (int i = 0; i < 5; ++i)
    s.t_quantiles[i] = times.empty() ? std::numeric_limits<double>::quiet_NaN()
                                     : quantile_type7(times, EnsembleSummary::kQuantileLevels[i]);
  return s;
}

std::vector<std::string> ensemble_fields() {
  return {"T",          "runs",       "converged",  "unresolved", "estimate",   "escapes", "no_escapes",
          "p_escape",   "p_lower95",  "p_upper95",  "t_q10",      "t_q25",      "t_q50",   "t_q75",
          "t_q90"};
}

std::vector<std::string> ensemble_values(const EnsembleSummary& s) {
  std::vector<std::string> v = {fixed6(s.T),
                                std::to_string(s.runs),
                                std::to_string(s.converged),
                                std::to_string(s.unresolved),
                                std::to_string(s.estimate),
                                std::to_string(s.escapes),
                                std::to_string(s.no_escapes),
                                fixed6(s.probability),
                                fixed6(s.interval.lower),
                                fixed6(s.interval.upper)};
  for (double t : s.t_quantiles) v.push_back(fixed6(t));
  return v;
}

}  // namespace qwell::atlas
