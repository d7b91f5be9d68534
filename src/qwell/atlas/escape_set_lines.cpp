#include "qwell/atlas/escape_set_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>

#include <boost/multiprecision/cpp_int.hpp>

#include "qwell/atlas/box_counting.hpp"
#include "qwell/tables/csv.hpp"

namespace qwell::atlas {

namespace {

using boost::multiprecision::cpp_int;

cpp_int power(unsigned base, long e) {
  cpp_int r = 1;
  for (long i = 0; i < e; ++i) r *= base;
  return r;
}

// The exact value of d as p / q (q > 0).
std::pair<cpp_int, cpp_int> fraction(const ExactDecimal& d) {
  const std::string s = d.rational_string();
  const auto slash = s.find('/');
  if (slash == std::string::npos) return {cpp_int(s), cpp_int(1)};
  return {cpp_int(s.substr(0, slash)), cpp_int(s.substr(slash + 1))};
}

// The line's ends as integers over a common power of ten: f = m / 10^E.
struct ScaledLine {
  cpp_int lo, hi;
  long E = 0;
  int levels = 0;

  explicit ScaledLine(const LineSpec& spec) : levels(spec.levels) {
    if (spec.f_lo.compare_exact(spec.f_hi) >= 0) throw std::invalid_argument("line: need f_lo < f_hi");
    if (spec.levels < 0 || spec.levels > kMaxLineLevel)
      throw std::invalid_argument("line: levels outside [0, " + std::to_string(kMaxLineLevel) + "]");
    const auto [plo, qlo] = fraction(spec.f_lo);
    const auto [phi, qhi] = fraction(spec.f_hi);
    E = std::max(decimal_scale(qlo), decimal_scale(qhi));
    const cpp_int ten_e = power(10, E);
    lo = plo * ten_e / qlo;
    hi = phi * ten_e / qhi;
  }
  // q = 2^a 5^b (a decimal's denominator): the least E with q | 10^E, max(a, b).
  static long decimal_scale(cpp_int q) {
    long a = 0, b = 0;
    while (q % 2 == 0) { q /= 2; ++a; }
    while (q % 5 == 0) { q /= 5; ++b; }
    return std::max(a, b);
  }
  // (hi - lo) * u / 2^k as a decimal string.
  std::string span(const cpp_int& u, int k) const { return format((hi - lo) * u * power(5, k), E + k); }
  // The point i of the grid of level k: lo + i (hi - lo) / 2^k.
  std::string point(long long i, int k) const {
    return format((lo * power(2, k) + cpp_int(i) * (hi - lo)) * power(5, k), E + k);
  }
  // n / 10^s, without trailing zeros.
  static std::string format(cpp_int n, long s) {
    const bool negative = n < 0;
    if (negative) n = -n;
    std::string digits = n.str();
    if (static_cast<long>(digits.size()) <= s) digits.insert(0, static_cast<std::size_t>(s + 1) - digits.size(), '0');
    std::string integer = digits.substr(0, digits.size() - static_cast<std::size_t>(s));
    std::string fractional = digits.substr(digits.size() - static_cast<std::size_t>(s));
    while (!fractional.empty() && fractional.back() == '0') fractional.pop_back();
    std::string out = (negative && n != 0 ? "-" : "") + integer;
    if (!fractional.empty()) out += "." + fractional;
    return out;
  }
  // The index of f on the finest grid, or -1 when f is not on it.
  long long index(const ExactDecimal& f) const {
    const auto [p, q] = fraction(f);
    const cpp_int numerator = (p * power(10, E) - lo * q) * power(2, levels);
    const cpp_int denominator = q * (hi - lo);
    if (numerator < 0 || numerator % denominator != 0) return -1;
    const cpp_int j = numerator / denominator;
    if (j > power(2, levels)) return -1;
    return j.convert_to<long long>();
  }
  // The level at which finest-grid index j first appears.
  int level_of(long long j) const {
    if (j == 0 || j == (1LL << levels)) return 0;
    int trailing = 0;
    while ((j & 1) == 0) { j >>= 1; ++trailing; }
    return levels - trailing;
  }
};

std::string fixed6(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::fixed, 6);
  return std::string(buffer, r.ptr);
}

struct Sample {
  long long j = 0;  // finest-grid index
  int level = 0;
  int verdict = 0;  // 1 escape, 0 no escape, -1 unresolved
};

}  // namespace

std::vector<ExactDecimal> line_level_points(const LineSpec& spec, int level) {
  LineSpec probe = spec;
  probe.levels = level;
  const ScaledLine line(probe);
  std::vector<ExactDecimal> points;
  if (level == 0) {
    points.push_back(*ExactDecimal::parse(line.point(0, 0)));
    points.push_back(*ExactDecimal::parse(line.point(1, 0)));
    return points;
  }
  for (long long i = 1; i < (1LL << level); i += 2) points.push_back(*ExactDecimal::parse(line.point(i, level)));
  return points;
}

int line_point_level(const LineSpec& spec, const ExactDecimal& f) {
  const ScaledLine line(spec);
  const long long j = line.index(f);
  return j < 0 ? -1 : line.level_of(j);
}

std::vector<std::string> line_summary_fields() {
  return {"Omega",        "T",
          "f_lo",         "f_hi",
          "level",        "eps",
          "points",       "expected",
          "escape",       "no_escape",
          "unresolved",   "alternations",
          "escape_intervals", "min_interval",
          "median_interval",  "max_interval",
          "boxes",        "dimension",
          "dimension_error",  "fit_levels",
          "local_dimension",  "local_dimension_error",
          "note"};
}

std::string line_summary_csv(const LineSpec& spec,
                             const std::vector<std::pair<ExactDecimal, EscapeResult>>& points) {
  const ScaledLine line(spec);
  const int L = spec.levels;
  const long long last = 1LL << L;
  // T as a double: only to compare with t_escape, itself a double.
  double T = 0;
  {
    std::string text = spec.T.text();
    if (!text.empty() && text.front() == '+') text.erase(0, 1);
    std::from_chars(text.data(), text.data() + text.size(), T);  // locale-free
  }

  std::vector<Sample> samples;
  samples.reserve(points.size());
  for (const auto& [f, r] : points) {
    const long long j = line.index(f);
    if (j < 0) throw std::invalid_argument("line_summary_csv: f = " + f.text() + " is not a point of the line");
    const int verdict = r.result_class == ResultClass::unresolved ? -1 : (r.escaped && r.t_escape < T ? 1 : 0);
    samples.push_back({j, line.level_of(j), verdict});
  }
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.j < b.j; });
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (samples[i].j == samples[i - 1].j)
      throw std::invalid_argument("line_summary_csv: a point of the line given twice");

  // Verdict changes located by all the points: (a, b) between f-consecutive resolved points.
  std::vector<GridInterval> changes;
  {
    const Sample* previous = nullptr;
    for (const Sample& s : samples) {
      if (s.verdict < 0) continue;
      if (previous && previous->verdict != s.verdict) changes.push_back({previous->j, s.j});
      previous = &s;
    }
  }

  std::string csv = csv_line(line_summary_fields());
  std::vector<BoxCount> counts;
  for (int k = 0; k <= L; ++k) {
    long present = 0, escape = 0, no_escape = 0, unresolved = 0, alternations = 0;
    std::vector<const Sample*> resolved;
    for (const Sample& s : samples) {
      if (s.level > k) continue;
      ++present;
      if (s.verdict < 0) { ++unresolved; continue; }
      (s.verdict ? escape : no_escape) += 1;
      if (!resolved.empty() && resolved.back()->verdict != s.verdict) ++alternations;
      resolved.push_back(&s);
    }
    // Escape intervals, lengths in units of (f_hi - f_lo) / 2^(L + 2): the
    // boundaries are midpoints (half units of the finest grid), the median of
    // two lengths a quarter unit.
    std::vector<long long> lengths;
    for (std::size_t i = 0; i < resolved.size(); ++i) {
      if (resolved[i]->verdict != 1 || (i > 0 && resolved[i - 1]->verdict == 1)) continue;
      std::size_t e = i;
      while (e + 1 < resolved.size() && resolved[e + 1]->verdict == 1) ++e;
      const long long left2 = i == 0 ? 0 : resolved[i - 1]->j + resolved[i]->j;
      const long long right2 = e + 1 == resolved.size() ? 2 * last : resolved[e]->j + resolved[e + 1]->j;
      lengths.push_back(2 * (right2 - left2));
    }
    std::sort(lengths.begin(), lengths.end());
    std::string min_length, median_length, max_length;
    if (!lengths.empty()) {
      min_length = line.span(lengths.front(), L + 2);
      max_length = line.span(lengths.back(), L + 2);
      const std::size_t n = lengths.size();
      const long long median = n % 2 ? lengths[n / 2] : (lengths[n / 2 - 1] + lengths[n / 2]) / 2;  // exact: even units
      median_length = line.span(median, L + 2);
    }
    const long boxes = count_boxes(changes, L, k);
    const long expected = (1L << k) + 1;
    // A level with missing points covers the changes it cannot locate by
    // wide boxes: it is shown, never fitted.
    const bool complete = present == expected;
    if (complete) counts.push_back({k, boxes});
    const DimensionFit fit = fit_box_dimension(counts);
    // The slope over the finest three complete levels: a scaling regime shows
    // as a local slope that settles; the all-level fit carries the coarse levels.
    const DimensionFit local = fit_box_dimension(
        std::vector<BoxCount>(counts.end() - std::min<std::ptrdiff_t>(3, std::ssize(counts)), counts.end()));
    std::string note = fit.note;
    if (!complete) note += std::string(note.empty() ? "" : "; ") + "incomplete (not fitted)";
    csv += csv_line({spec.Omega.text(), spec.T.text(), spec.f_lo.text(), spec.f_hi.text(), std::to_string(k),
                     line.span(1, k), std::to_string(present), std::to_string(expected), std::to_string(escape),
                     std::to_string(no_escape), std::to_string(unresolved), std::to_string(alternations),
                     std::to_string(lengths.size()), min_length, median_length, max_length, std::to_string(boxes),
                     fixed6(fit.slope), fixed6(fit.slope_error), std::to_string(fit.levels_used),
                     fixed6(local.slope), fixed6(local.slope_error), note});
  }
  return csv;
}

}  // namespace qwell::atlas
