// Box counting of a set on a line at dyadic resolutions, and the
// least-squares estimate of its dimension.
//
// The data are box counts N(eps_k) at eps_k = L / 2^k (L the line's length).
// The estimate is the slope of the least-squares line of log N(eps_k) against
// log(1 / eps_k) (Boost.Math's simple_ordinary_least_squares), with its
// standard error from the residuals, se = sqrt(SSR / (n - 2) / Sxx). Levels
// with N = 0 are left out (log 0). An estimate, never a certified number.
#pragma once

#include <string>
#include <vector>

namespace qwell::atlas {

struct BoxCount {
  int level = 0;    // eps = L / 2^level
  long boxes = 0;   // N(eps)
};

struct DimensionFit {
  int levels_used = 0;     // levels with N > 0
  double slope = 0;        // the dimension estimate (NaN when fewer than 2 levels)
  double intercept = 0;
  double slope_error = 0;  // standard error of the slope (NaN when fewer than 3 levels)
  std::string note;        // "" or why the fit is weak ("fewer than 3 levels", ...)
};

DimensionFit fit_box_dimension(const std::vector<BoxCount>& counts);

// Where a set is known to lie: open intervals (a, b) of the finest dyadic
// grid, a < b integers in units of L / 2^finest_level (a verdict change between
// the grid points a and b).
struct GridInterval {
  long long a = 0, b = 0;
};

// The number of boxes [m, m+1) * L / 2^level (level <= finest_level) that meet
// the union of the intervals: the cover of every set that has a point in
// each interval and lies in their union. A change between adjacent finest
// points lies in exactly one box at every level.
long count_boxes(const std::vector<GridInterval>& intervals, int finest_level, int level);

}  // namespace qwell::atlas
