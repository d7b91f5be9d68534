// Ensembles over the forcing phase phi (issue 14, the atlas's "ensemble" layer):
// the phases themselves, and what an ensemble of escape runs says about
// P(escape before T), with its sampling uncertainty.
//
// The phase scheme (recorded in the atlas manifest as kPhaseScheme):
//   N = floor(2 pi 10^D), D = kPhaseDecimals, computed from an MPFI enclosure
//       of pi (pi_interval) whose floor is proved unambiguous, so that
//       (N - 1) / 10^D < 2 pi is certified, not assumed;
//   the generator for grid point p under seed s is std::mt19937_64 seeded with
//       std::seed_seq{s_lo, s_hi, p_lo, p_hi} (the 32-bit halves of s and p,
//       low half first); both are specified bit for bit by the C++ standard;
//   sample i is the i-th accepted draw n of that generator, where a 64-bit
//       output x is accepted when x < floor(2^64 / N) * N and then n = x mod N
//       (rejection: exactly uniform on {0, ..., N-1}, no floating point);
//   phi_i = n / 10^D exactly, written with D decimals ("0.000123000000000").
// So phi is uniform on the grid {0, 10^-D, ..., (N-1) 10^-D} subset of [0, 2 pi),
// the same on every platform, thread and rank, and a prefix of a longer
// ensemble is the shorter one. With D = 15 two of 10^4 draws coincide with
// probability about 10^-8.
// Ensembles over perturbed initial states (q0 = eps u) are not offered:
// EscapeProblem starts from rest and has no start state to perturb.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "qwell/dynamics/escape_run.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell::atlas {

constexpr int kPhaseDecimals = 15;
extern const char* const kPhaseScheme;  // a one-line description of the scheme above, for manifests

// N = floor(2 pi 10^kPhaseDecimals), certified (see above).
std::uint64_t phase_grid_size();

// The first `count` phases of grid point `point_index` under `seed`.
std::vector<ExactDecimal> ensemble_phases(std::uint64_t seed, std::size_t point_index, std::size_t count);

// The Wilson score interval at 95 % for `escapes` successes in `trials`, with
// z = quantile(N(0,1), 0.975) from Boost.Math: the two roots p of
// (phat - p)^2 = z^2 p (1 - p) / n. trials == 0 gives [0, 1].
struct WilsonInterval {
  double lower = 0, upper = 1;
};
WilsonInterval wilson_interval(long escapes, long trials);

// Sample quantile, Hyndman-Fan type 7 (R's default, linear interpolation):
// sorted x_1..x_n, h = (n - 1) q, x_floor(h)+1 + (h - floor h)(x_floor(h)+2 - x_floor(h)+1).
// Requires a non-empty sample and 0 <= q <= 1.
double quantile_type7(std::vector<double> sample, double q);

// What an ensemble of runs says, at horizon T (runs may go further: a run
// counts as "escape before T" when it escaped with t_escape < T).
//   resolved = converged + estimate; unresolved runs are excluded from P and counted;
//   P = escapes / resolved with its Wilson interval; the quantiles (type 7) are
//   of the escape times of the runs that escaped before T (NaN when none).
struct EnsembleSummary {
  double T = 0;
  long runs = 0, converged = 0, unresolved = 0, estimate = 0;
  long escapes = 0, no_escapes = 0;  // among the resolved, before T
  double probability = 0;            // NaN when nothing resolved
  WilsonInterval interval;
  static constexpr double kQuantileLevels[5] = {0.10, 0.25, 0.50, 0.75, 0.90};
  double t_quantiles[5] = {0, 0, 0, 0, 0};
};
EnsembleSummary summarize_ensemble(const std::vector<EscapeResult>& results, double T);

// CSV columns and values, fixed formatting (probabilities and interval ends
// to 6 decimals, times to 6 decimals, NaN as an empty field): deterministic.
std::vector<std::string> ensemble_fields();
std::vector<std::string> ensemble_values(const EnsembleSummary& summary);

}  // namespace qwell::atlas
