// Checking another implementation's simulation of Eq. (2) against one
// certified run (`qwell check-trajectory`).
//
// One validated interval Taylor run (validated_step.hpp) from the stated
// start over [0, horizon]; at each sample time the enclosures of q, p (and
// H0 = p^2/2 + q^4, Eq. (4)) come from the Taylor polynomial enclosure of
// the step holding that time, evaluated there: the run is never repeated per
// sample. Each cell is decided as `qwell check` decides a row
// (check_tolerance.hpp's decide: a cell passes only when every point of the
// enclosure passes); a sample passes when all its cells pass, fails when one
// fails, and is uncertified otherwise. The escape observer of the same run
// proves the escape time (|q| = 1, Eq. (3)) or its absence, against which
// the implementation's own verdict is judged.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "qwell/check/check_tolerance.hpp"
#include "qwell/check/trajectory_input.hpp"
#include "qwell/dynamics/escape_run.hpp"

namespace qwell {

struct TrajectoryCheckSetup {
  EscapeProblem problem;  // Omega, f, phi, phase; T = the horizon of the certified run
  ExactDecimal q0 = *ExactDecimal::parse("0"), p0 = *ExactDecimal::parse("0");
  long digits = 40;  // of the certified run
  Tolerance tolerance;
  double max_hull_width = 1e-6;  // the run stops (later samples uncertified) once the set is wider
  int max_bisections = 48;
};

struct CellVerdict {
  std::string column;  // q, p or H
  std::string value;   // as supplied
  Verdict verdict = Verdict::uncertified;
  std::string reference;  // correctly rounded (to the digits asked where the enclosure allows)
  std::string absolute_error;  // a certified upper bound, 3 digits
  long correct_digits = 0;     // a certified lower bound
  long supplied_digits = 0;
  std::string reason;
};

struct SampleVerdict {
  long line = 0;
  std::string t;
  Verdict verdict = Verdict::uncertified;
  std::vector<CellVerdict> cells;
  long correct_digits = 0;  // the fewest over the cells
  std::string absolute_error;  // the largest over the cells
  std::string reason;          // of the first cell not passing, or why nothing was decided
};

struct EscapeVerdict {
  bool stated = false;  // the implementation stated its verdict
  Verdict verdict = Verdict::uncertified;
  std::string theirs;   // "escape at T" or "no escape up to T"
  std::string proved;   // "escape at t in [a, b]", "no escape up to T", or "undecided: why"
  std::string t_escape;         // the proved escape time, correctly rounded (empty if none)
  long correct_digits = 0;      // of their escape time, when both escape
  std::string message;
};

class TrajectoryChecker {
 public:
  explicit TrajectoryChecker(const TrajectoryCheckSetup& setup);
  ~TrajectoryChecker();
  TrajectoryChecker(const TrajectoryChecker&) = delete;
  TrajectoryChecker& operator=(const TrajectoryChecker&) = delete;

  // Samples in increasing time order. Throws InputError ("file:line: ...") for
  // a sample past the proved escape (the truncated well has no dynamics there).
  SampleVerdict check(const TrajectoryRow& row, const std::string& file_name);
  // After the last sample: the escape verdict over [0, horizon].
  EscapeVerdict finish(const std::optional<EscapeClaim>& claim, const std::string& last_sample_time);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace qwell
