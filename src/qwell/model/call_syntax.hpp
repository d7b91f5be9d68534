// The syntax of a call such as "f_s(1.184)" or "xi_tilde(1.184, 0.25)": a
// name and exact decimal arguments. Kept apart from the catalogue so that the
// input parsers (and their fuzz target) need nothing of the mathematics.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "qwell/precision/exact_decimal.hpp"

namespace qwell {

// An expression that cannot be evaluated: malformed, unknown name, wrong
// number of arguments, argument outside the domain. The message says which.
struct ExpressionError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Call {
  std::string name;
  std::vector<ExactDecimal> args;
  std::string text;  // as written
};

// "f_s(1.184)", "xi_tilde(1.184, 0.25)", "beta". Throws ExpressionError.
Call parse_call(std::string_view text);

}  // namespace qwell
