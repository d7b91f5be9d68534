// The public names of qwell's functions and constants: what `qwell eval`,
// the tables and `qwell check` files key on. Each evaluates certified at a
// point given as exact decimals.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "qwell/model/call_syntax.hpp"
#include "qwell/precision/certify.hpp"
#include "qwell/precision/exact_decimal.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// Limits of the arguments (also in `qwell eval --list`): the largest
// harmonic index of a(k, xi) and b(k); decimal exponents of any argument are
// limited by ExactDecimal (kMaxDecimalExponent).
constexpr long kMaxHarmonic = 100000;

struct Evaluation {
  Interval value;
  std::string mechanism;  // empty where it does not apply
  bool escaped = false;
};

struct FunctionSpec {
  std::string name;                 // "f_s"
  std::vector<std::string> params;  // {"Omega"}
  std::string equation;             // "Eq. (22)"
  std::string domain;               // "Omega > 0"
  std::string description;
  // Checks exact arguments; throws ExpressionError naming the argument.
  std::function<void(const std::vector<ExactDecimal>&)> validate;
  // The same rules for arguments given as doubles (their exact binary values):
  // false where one is outside the domain (the Python module's evaluate).
  std::function<bool(const std::vector<double>&)> in_domain_binary;
  // Evaluates at the precision given.
  std::function<Evaluation(const std::vector<ExactDecimal>&, const Precision&)> evaluate;
  // Where set: a cheaper certified enclosure at the precision given, or
  // nothing where it cannot decide (see evaluate_once).
  std::function<std::optional<Evaluation>(const std::vector<ExactDecimal>&, const Precision&)> first_pass;
  std::string signature() const;    // "f_s(Omega)"
};

// Every function and constant (constants take no arguments), in a fixed order.
const std::vector<FunctionSpec>& function_specs();

// The spec for a call, by name and arity; throws ExpressionError with the
// closest known names, or the accepted signatures for a wrong arity.
const FunctionSpec& resolve(const Call& call);

struct CallResult {
  const FunctionSpec* spec = nullptr;
  CertifiedValue value;
  std::string mechanism;
  bool escaped = false;
};

// The closest of `known` to `name` by edit distance, for "did you mean".
std::vector<std::string> closest_names(const std::string& name, const std::vector<std::string>& known,
                                       std::size_t how_many = 3);

// One certified enclosure at `precision`, with no retry:
// the spec's first_pass where it has one, else its evaluate. Nothing where
// that precision does not decide (PrecisionTooLow), a constant's certified
// routes disagree, or anything else throws (the full evaluation reports it).
// The arguments must have been validated. For `qwell check`'s
// cheap first pass, which decides most rows at about 64 bits.
std::optional<Evaluation> evaluate_once(const FunctionSpec& spec, const std::vector<ExactDecimal>& args,
                                        const Precision& precision);

// Validates, then evaluates certified to `digits` significant digits.
CallResult evaluate_call(const Call& call, long digits);

}  // namespace qwell
