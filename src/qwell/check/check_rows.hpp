// Checking one value of another implementation against qwell's certified
// reference. Every verdict is decided with certified bounds: the reference's
// enclosure against the supplied value taken as an exact decimal. A row the
// enclosure cannot decide (the reference not certified within the precision
// budget, or its certified routes disagreeing) is `uncertified`, never passed
// or failed.
#pragma once

#include <optional>
#include <string>

#include "qwell/check/check_input.hpp"
#include "qwell/check/check_tolerance.hpp"
#include "qwell/model/function_catalogue.hpp"

namespace qwell {

struct ValidatedItem {
  CheckItem item;
  Call call;
};

// Names, argument counts and domains (the same FunctionSpec::validate that
// evaluation applies), with the item's file:line; throws InputError.
ValidatedItem validate_item(const CheckItem& item, const std::string& file_name);

struct ItemVerdict {
  Verdict verdict = Verdict::uncertified;
  std::string reference;       // certified value (more digits than supplied) or mechanism / escape flag
  std::string radius;          // of the reference
  long reference_digits = 0;   // significant digits the reference was certified to
  std::string absolute_error;  // upper bounds, 3 significant digits
  std::string relative_error;
  long correct_digits = 0;     // a lower bound
  long supplied_digits = 0;
  std::string reason;          // why it failed, or why it could not be decided
  // Value rows: the error in ulps of the tolerance's binary format (64 bits
  // unless it says 32), in every mode, from an enclosure the row alone
  // determines (so the same with the first pass on or off), never weaker
  // than the verdict beside it.
  UlpFigures ulps;
};

// Which rows the report prints with their fields (reference, radius, errors,
// reason). A row whose verdict the report only counts may be decided by the
// first pass: one certified enclosure at the format's precision plus 64 bits
// (117 for binary64, 88 for binary32; evaluate_once), the one its ulp
// figures come from. A
// verdict it decides is the full path's verdict (both are certified facts
// about the true value); rows it cannot decide, and rows whose fields are
// printed, take the full path, so every printed field is the same whether
// the first pass is on or off.
struct CheckDetail {
  bool pass_fields = true;  // a passing row is printed with its fields
  bool fail_fields = true;  // a failing or uncertified row is
  bool first_pass = true;   // off: every row takes the full path
};

// Evaluates the reference only as accurately as deciding the row needs:
// from the supplied digits (or the tolerance's, whichever is fewer) plus a
// margin, raised while the enclosure does not decide, up to a bound. A row
// decided by the first pass without its fields has only `verdict` (and
// `supplied_digits`) set.
ItemVerdict check_item(const ValidatedItem& item, const Tolerance& tolerance, const CheckDetail& detail = {});

}  // namespace qwell
