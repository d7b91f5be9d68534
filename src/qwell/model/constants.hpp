// The paper's constants, each certified by intersecting the enclosures of
// independent routes, with every route's agreement reported.
//
// A route is either certified (an enclosure of the true value) or an estimate
// (a point value from an uncertified method: quadrature, ODE integration,
// Boost.Math at fixed precision). Routes whose cost grows too fast run only up
// to their stated digit limit; the report says which ran.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "qwell/precision/certify.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

class ConstantEngine;

enum class RouteKind { certified, estimate };

struct RouteSpec {
  std::string id;       // stable short name, e.g. "agm"
  std::string formula;  // what the route computes, for people
  RouteKind kind = RouteKind::certified;
  long max_digits = 0;  // 0: no limit
  std::function<Interval(ConstantEngine&)> enclose;  // certified routes
  std::function<Real(long digits)> estimate;         // estimates, asked for `digits`
  long estimate_digits = 0;                          // digits an estimate is good to, about
};

struct ConstantSpec {
  std::string name;      // stable key: K_inv_sqrt2, beta, ...
  std::string symbol;    // K(1/sqrt2), beta, ...
  std::string equation;  // where the paper defines it: "Eq. (12)"
  std::string description;
  std::vector<RouteSpec> routes;
};

// All constants, in the paper's order.
const std::vector<ConstantSpec>& constant_specs();
const ConstantSpec* find_constant(std::string_view name);

struct RouteReport {
  const RouteSpec* spec = nullptr;
  bool ran = false;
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

// Evaluates certified constants at `digits` digits. Shares intermediate
// results between constants (K feeds beta feeds Omega_hat ...).
class ConstantEngine {
 public:
  explicit ConstantEngine(long digits);
  ~ConstantEngine();
  ConstantEngine(const ConstantEngine&) = delete;
  ConstantEngine& operator=(const ConstantEngine&) = delete;

  ConstantReport evaluate(const ConstantSpec& spec);

  // For routes and the model layer: the certified enclosure of a constant
  // (intersection of its certified routes) at the current working precision.
  Interval value(std::string_view name);
  // One route's enclosure at the current working precision (memoized).
  Interval route(std::string_view name, std::string_view route_id);
  // An intermediate several routes share (the real nome), memoized by key.
  Interval shared(const std::string& key, const std::function<Interval()>& compute);
  long digits() const { return digits_; }

 private:
  struct Level;
  Level& level();
  long digits_;
  std::vector<std::pair<long, std::unique_ptr<Level>>> levels_;
};

// One engine per requested digits for the whole process, so that callers
// checking many claims at the same digits compute each route once.
ConstantEngine& shared_engine(long digits);

// The certified value of a constant at the current working precision, for
// callers outside the constants command (model functions, tables, verify).
// Cached per precision.
Interval constant_value(std::string_view name);

}  // namespace qwell
