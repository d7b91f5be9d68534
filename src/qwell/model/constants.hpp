// The paper's constants, each certified by intersecting the enclosures of
// independent routes, with every route's agreement reported.
//
// A route is either certified (an enclosure of the true value) or an estimate
// (a point value from an uncertified method: quadrature, ODE integration,
// Boost.Math at fixed precision). Routes whose cost grows too fast run only up
// to their stated digit limit; the report says which ran.
#pragma once

#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "qwell/precision/certify.hpp"
#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

class ConstantEngine;

// Typed handles: a misspelt constant or route does not compile. The stable
// text names (ConstantSpec::name, RouteSpec::id) are for output and input.
enum class Constant { K_inv_sqrt2, K_i, eta, beta, omega_coef, alpha, Omega_hat, f_hat, Omega_star, f_star };

// Every certified route, named constant_route.
enum class Route {
  K_inv_sqrt2_agm, K_inv_sqrt2_agm_sqrt2, K_inv_sqrt2_gamma, K_inv_sqrt2_theta,
  K_i_agm, K_i_imaginary_modulus,
  eta_complex_nome, eta_real_nome, eta_exp,
  beta_eq12, beta_eq12_k_i,
  omega_coef_eq13, omega_coef_dJ_dxi,
  alpha_complex_nome, alpha_sd_series, alpha_eq16,
  Omega_hat_eq21, Omega_hat_root,
  f_hat_eq23, f_hat_f_s_at_Omega_hat,
  Omega_star_cardano, Omega_star_root,
  f_star_eq32, f_star_f_s_at_Omega_star,
};

// Certified routes of one constant whose enclosures do not overlap: a check
// failure (exit 1), never an internal error.
struct RoutesDisagree : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class RouteKind { certified, estimate };

struct RouteSpec {
  Route handle{};       // certified routes only
  std::string id;       // stable short name, e.g. "agm"
  std::string formula;  // what the route computes, for people
  RouteKind kind = RouteKind::certified;
  long max_digits = 0;  // 0: no limit
  bool primary = false;  // the one certified route RouteSelection::primary runs
  std::function<Interval(ConstantEngine&, const Precision&)> enclose;  // certified routes, at the precision given
  std::function<Real(long digits)> estimate;         // estimates, asked for `digits`
  long estimate_digits = 0;                          // digits an estimate is good to, about
};

struct ConstantSpec {
  Constant handle{};
  std::string name;      // stable key: K_inv_sqrt2, beta, ...
  std::string symbol;    // K(1/sqrt2), beta, ...
  std::string equation;  // where the paper defines it: "Eq. (12)"
  std::string description;
  std::vector<RouteSpec> routes;
};

// All constants, in the paper's order.
const std::vector<ConstantSpec>& constant_specs();
const ConstantSpec& constant_spec(Constant c);
// By stable name, for names that come from input (nullptr if unknown).
const ConstantSpec* find_constant(std::string_view name);

struct RouteReport {
  const RouteSpec* spec = nullptr;
  bool ran = false;
  std::string not_run;      // why not, when not: "runs up to N digits", "--estimates", "--routes primary"
  long digits = 0;          // certified: digits its enclosure pins down; estimate: digits of agreement
  bool consistent = true;   // certified: overlaps every other certified route
  std::string value;        // estimate: its value, to the digits it agrees
};

struct ConstantReport {
  const ConstantSpec* spec = nullptr;
  CertifiedValue value;
  std::vector<RouteReport> routes;
  long certified_routes_run = 0;
  bool consistent = true;
};

// Which certified routes an engine runs. all: every route that runs at the
// digits (each value is the intersection, each pair is checked for overlap).
// primary: one certified route per constant (RouteSpec::primary), the
// cheapest; still certified and correctly rounded, with no cross-check.
enum class RouteSelection { all, primary };

// Seconds spent computing one route or intermediate the first time, at one
// precision; inclusive of the routes it calls.
struct RouteTiming {
  std::string name;  // "beta/eq12", or "shared/agm_1_sqrt2"
  long bits = 0;
  double seconds = 0;
};

// Evaluates certified constants at `digits` digits. Shares intermediate
// results between constants (K feeds beta feeds Omega_hat ...), memoized per
// working precision, which every call names. Thread-safe: a route computes
// under a PrecisionScope of the precision it was asked for, on its own
// thread; each memo entry is a future, so independent routes
// compute concurrently on different threads, and a thread asking for an entry
// another thread is computing waits for that entry only.
class ConstantEngine {
 public:
  explicit ConstantEngine(long digits, RouteSelection selection = RouteSelection::all);
  ~ConstantEngine();
  ConstantEngine(const ConstantEngine&) = delete;
  ConstantEngine& operator=(const ConstantEngine&) = delete;

  // The certified value and a report of every route; estimate routes run
  // only when `estimates` is true (they integrate or sum at fixed precision
  // and dominate start-up at small digits).
  ConstantReport evaluate(const ConstantSpec& spec, bool estimates = true);

  // For routes and the model layer: the certified enclosure of a constant
  // (intersection of its certified routes) at `precision`. Throws
  // RoutesDisagree if two of them do not overlap.
  Interval value(Constant c, const Precision& precision);
  // One route's enclosure at `precision` (memoized).
  Interval route(Route r, const Precision& precision);
  // An intermediate several routes share (AGM(1, sqrt2), the real nome),
  // memoized by the intermediate's index; `compute` runs under a
  // PrecisionScope of `precision`.
  Interval shared(int intermediate, const Precision& precision, const std::function<Interval()>& compute);
  long digits() const { return digits_; }
  RouteSelection selection() const { return selection_; }
  // Every first computation so far, in order of completion.
  std::vector<RouteTiming> timings();
  // Computes every certified route the selection runs at `digits` (and the
  // values they feed), at the first precision the certify loop tries, on
  // `threads` threads; evaluate() then finds them memoized. Output does not
  // depend on the thread count: each entry has one value per precision.
  void precompute(const std::vector<const ConstantSpec*>& constants, int threads);

 private:
  struct Level;
  Level& level(const Precision& precision);  // mutex_ held
  template <class Map, class Key>
  Interval memoized(Map Level::*memo, const Key& key, const Precision& precision, const std::string& name,
                    const std::function<Interval()>& compute);
  long digits_;
  RouteSelection selection_;
  std::vector<RouteTiming> timings_;
  std::mutex mutex_;  // guards levels_ and timings_ only, never held while computing
  std::vector<std::pair<long, std::unique_ptr<Level>>> levels_;
};

// One engine per requested digits for the whole process, so that callers
// checking many claims at the same digits compute each route once.
ConstantEngine& shared_engine(long digits);

// The certified value of a constant at `precision`, for callers outside the
// constants command (model functions, tables, verify). Cached per precision;
// thread-safe.
Interval constant_value(Constant c, const Precision& precision);

}  // namespace qwell
