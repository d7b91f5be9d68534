#include "qwell/atlas/box_counting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/statistics/linear_regression.hpp>

namespace qwell::atlas {

DimensionFit fit_box_dimension(const std::vector<BoxCount>& counts) {
  std::vector<double> x, y;
  for (const BoxCount& c : counts) {
    if (c.boxes <= 0) continue;
    x.push_back(static_cast<double>(c.level) * std::log(2.0));  // log(1 / eps) in units of L
    y.push_back(std::log(static_cast<double>(c.boxes)));
  }
  DimensionFit fit;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fit.levels_used = static_cast<int>(x.size());
  fit.slope = fit.intercept = fit.slope_error = nan;
  if (x.empty()) {
    fit.note = "no verdict change";
    return fit;
  }
  if (x.size() < 2) {
    fit.note = "fewer than 2 levels";
    return fit;
  }
  const auto [c0, c1] = boost::math::statistics::simple_ordinary_least_squares(x, y);
  fit.intercept = c0;
  fit.slope = c1;
  if (x.size() < 3) {
    fit.note = "fewer than 3 levels";
    return fit;
  }
  double mean_x = 0;
  for (double v : x) mean_x += v;
  mean_x /= static_cast<double>(x.size());
  double ssr = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (c0 + c1 * x[i]);
    ssr += r * r;
    sxx += (x[i] - mean_x) * (x[i] - mean_x);
  }
  fit.slope_error = std::sqrt(ssr / static_cast<double>(x.size() - 2) / sxx);
  return fit;
}

long count_boxes(const std::vector<GridInterval>& intervals, int finest_level, int level) {
  if (level < 0 || level > finest_level || finest_level > 62)
    throw std::invalid_argument("count_boxes: need 0 <= level <= finest_level <= 62");
  const long long size = 1LL << (finest_level - level);  // a box, in finest units
  // Interval (a, b) meets the boxes m with m size < b and (m + 1) size > a:
  // m from floor(a / size) to ceil(b / size) - 1.
  std::vector<std::pair<long long, long long>> ranges;
  for (const GridInterval& g : intervals) {
    if (!(g.a < g.b) || g.a < 0) throw std::invalid_argument("count_boxes: need 0 <= a < b");
    ranges.emplace_back(g.a / size, (g.b + size - 1) / size - 1);
  }
  std::sort(ranges.begin(), ranges.end());
  long count = 0;
  long long covered_to = -1;  // the last box counted
  for (const auto& [first, last] : ranges) {
    const long long from = std::max(first, covered_to + 1);
    if (last >= from) {
      count += static_cast<long>(last - from + 1);
      covered_to = last;
    }
  }
  return count;
}

}  // namespace qwell::atlas
