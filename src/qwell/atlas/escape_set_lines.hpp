// The escape set along a line of fixed Omega (issue 14, the atlas's "lines"
// layer): where in f the particle escapes before T, at nested dyadic
// resolutions, and whether the boundary of that set looks fractal.
//
// Points: level 0 is {f_lo, f_hi}; level k >= 1 adds f_lo + i (f_hi - f_lo) / 2^k
// for odd i, so the points of levels 0..k are the 2^k + 1 equally spaced
// points of [f_lo, f_hi]. All are exact decimals (1 / 2^k = 5^k / 10^k), written
// without trailing zeros.
//
// The summary (line_summary_csv), one row per level k = 0..spec.levels, from the
// points of levels <= k among those given (unresolved runs excluded, counted):
//   points, expected (2^k + 1), escape, no_escape, unresolved;
//   alternations: verdict changes between f-consecutive resolved points;
//   escape_intervals: maximal runs of f-consecutive escaping points; an
//     interval's length runs from the midpoint to the no-escape neighbour below
//     (or f_lo) to the midpoint to the one above (or f_hi); min/median/max
//     lengths (median type 7), exact decimals, empty when there is none;
//   boxes = N(eps_k), eps_k = (f_hi - f_lo) / 2^k: the boxes of size eps_k that
//     meet a verdict change located by ALL the points given (the finest data):
//     a change between f-consecutive resolved points a < b lies in (a, b);
//   dimension, dimension_error, fit_levels: the box-counting fit
//     (box_counting.hpp) of the boxes of the complete levels among 0..k, i.e.
//     of this row and the rows above it; the last row is the estimate from
//     every level;
//   local_dimension, local_dimension_error: the same fit over the finest
//     three complete levels <= k only (empty below three, or with a level
//     without change among them), which settles where the set scales;
//   note: "fewer than 3 levels" and the like; "incomplete (not fitted)" when
//     points of level <= k are missing (a level is complete when all its
//     2^k + 1 points are given, unresolved ones included).
// Verdict: escaped with t_escape < T (T = spec.T). Numbers are estimates.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "qwell/dynamics/escape_run.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell::atlas {

struct LineSpec {
  ExactDecimal Omega = *ExactDecimal::parse("1");
  ExactDecimal f_lo = *ExactDecimal::parse("0");
  ExactDecimal f_hi = *ExactDecimal::parse("1");
  ExactDecimal T = *ExactDecimal::parse("300");
  int levels = 0;  // the finest level, at most kMaxLineLevel
};

constexpr int kMaxLineLevel = 40;

// The points level `level` adds, in increasing f. Throws std::invalid_argument
// when f_lo >= f_hi or level is outside [0, kMaxLineLevel].
std::vector<ExactDecimal> line_level_points(const LineSpec& spec, int level);

// The level at which f first appears (0..spec.levels), or -1 when f is not a
// point of the line up to spec.levels.
int line_point_level(const LineSpec& spec, const ExactDecimal& f);

// Column names of line_summary_csv.
std::vector<std::string> line_summary_fields();

// The summary CSV (header + one row per level). Points may come in any order;
// a point not on the line (up to spec.levels) or given twice throws
// std::invalid_argument.
std::string line_summary_csv(const LineSpec& spec,
                             const std::vector<std::pair<ExactDecimal, EscapeResult>>& points);

}  // namespace qwell::atlas
