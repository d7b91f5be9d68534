// Checking one value of another implementation against qwell's certified
// reference: errors, correct significant digits, pass or fail.
#pragma once

#include <string>

#include "qwell/check/check_input.hpp"
#include "qwell/model/function_catalogue.hpp"

namespace qwell {

struct Tolerance {
  // supplied_digits: agree to the digits they supplied, minus one (default);
  // digits: at least `digits` correct significant digits;
  // relative / absolute: the error's certified upper bound within `bound`.
  enum class Kind { supplied_digits, digits, relative, absolute };
  Kind kind = Kind::supplied_digits;
  long digits = 0;
  std::string bound;  // an exact decimal, for relative / absolute
  std::string describe() const;
};

struct ValidatedItem {
  CheckItem item;
  Call call;
};

// Names, argument counts and domains, with the item's file:line; throws
// InputError.
ValidatedItem validate_item(const CheckItem& item, const std::string& file_name);

struct ItemVerdict {
  bool pass = false;
  std::string reference;       // certified value (more digits than supplied) or mechanism / escape flag
  std::string radius;          // of the reference
  std::string absolute_error;  // upper bounds, 3 significant digits
  std::string relative_error;
  long correct_digits = 0;     // a lower bound
  long supplied_digits = 0;
  std::string reason;          // why it failed
};

ItemVerdict check_item(const ValidatedItem& item, const Tolerance& tolerance);

}  // namespace qwell
