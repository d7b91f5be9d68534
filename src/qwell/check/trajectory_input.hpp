// Reading another implementation's simulation of Eq. (2) for
// `qwell check-trajectory`.
//
// Two layouts, told apart by content:
//   CSV with the header t,q or t,q,p, optionally H (H0 = p^2/2 + q^4,
//     Eq. (4)), in any order; any other column is refused;
//   JSON: an array of objects with "t", "q" and optionally "p", "H"
//     (numbers or strings).
// Every cell is an exact decimal; sample times increase strictly from t >= 0.
// An optional last record states the implementation's own escape verdict:
// CSV `escape,T` or `escape,none` (t column first), JSON {"escape": "T"} or
// {"escape": "none"} (or null): it escaped at T, or saw none up to its last
// sample. The reader streams one record at a time to the callbacks (bounded
// memory); malformed input throws InputError ("file:line: ...").
#pragma once

#include <functional>
#include <istream>
#include <optional>
#include <string>

#include "qwell/check/check_input.hpp"  // InputError
#include "qwell/precision/exact_decimal.hpp"

namespace qwell {

struct TrajectoryRow {
  long line = 0;
  std::string t, q;
  std::optional<std::string> p, H;  // as written
};

struct EscapeClaim {
  long line = 0;                  // 0: given on the command line
  std::optional<std::string> at;  // escaped at this time; nothing: no escape up to the last sample
};

struct TrajectoryColumns {
  bool p = false, H = false;
};

void read_trajectory_input(std::istream& in, const std::string& file_name,
                           const std::function<void(const TrajectoryColumns&)>& on_columns,
                           const std::function<void(const TrajectoryRow&)>& on_row,
                           const std::function<void(const EscapeClaim&)>& on_escape);

}  // namespace qwell
