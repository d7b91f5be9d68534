// The certify loop: evaluate an enclosure, and if it does not decide the
// correctly rounded N-digit decimal, raise the working precision and retry.
// Past the bound it says so (certified == false) instead of printing digits it
// cannot vouch for.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "qwell/precision/types.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

// Thrown by an evaluation that cannot decide a comparison (which side of a
// threshold, which root) at the current precision; the certify loop retries
// at a higher precision. It means that and nothing else: a premise found
// false (a bracket without a sign change) is EnclosureOutcome::refuted, a
// broken invariant std::logic_error (exit 3).
struct PrecisionTooLow : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What one evaluation at one working precision established: an enclosure of
// the value; that this precision cannot decide it (more bits may); or that
// the computation's premise is false, with the reason (more bits cannot help).
class EnclosureOutcome {
 public:
  enum class Kind { enclosure, needs_more_bits, refuted };

  static EnclosureOutcome enclosed(Interval x) { return {Kind::enclosure, std::move(x), {}}; }
  static EnclosureOutcome needs_more_bits(std::string reason) { return {Kind::needs_more_bits, {}, std::move(reason)}; }
  static EnclosureOutcome refuted(std::string reason) { return {Kind::refuted, {}, std::move(reason)}; }

  Kind kind() const { return kind_; }
  bool has_enclosure() const { return kind_ == Kind::enclosure; }
  const Interval& enclosure() const;  // std::logic_error unless has_enclosure()
  const std::string& reason() const { return reason_; }

  // For callers whose premise is a theorem (a bracket they proved): the
  // enclosure; PrecisionTooLow when more bits are needed; std::logic_error
  // when refuted, since then the caller's proof is wrong (a bug in qwell).
  Interval value() const;

 private:
  EnclosureOutcome(Kind kind, Interval x, std::string reason)
      : kind_(kind), enclosure_(std::move(x)), reason_(std::move(reason)) {}
  Kind kind_;
  Interval enclosure_;
  std::string reason_;
};

struct CertifiedValue {
  std::string value;    // N significant digits; correctly rounded iff certified
  std::string radius;   // the true value lies in [value - radius, value + radius]
  bool certified = false;
  bool enclosed = false;  // an enclosure was obtained (value and radius are set)
  bool refuted = false;   // the evaluation refuted its premise (not retried)
  std::string reason;     // why not certified, when not
  long bits = 0;        // the bits the final attempt asked for (Precision::of_bits(bits))
  Interval enclosure;   // the final enclosure (it keeps its own precision), when enclosed
};

// The precision budget of one certified evaluation: the bits for the digits
// asked (bits_for_digits) plus kPrecisionBudgetExtraBits, tried in
// kPrecisionAttempts steps of growing size (64, 256, 1024, 4096, 16384 bits).
constexpr int kPrecisionAttempts = 6;
constexpr long kPrecisionBudgetExtraBits = 21824;

// `attempt` is handed the precision of each try (and runs inside a
// PrecisionScope of it, for the numbers it makes from literals); it must
// enclose the same true value at every precision. Only needs_more_bits is retried (and an enclosure
// that does not decide the rounding); a refuted premise ends the loop at once,
// not certified, with refuted set and the reason. Past the budget the result
// is not certified and `reason` says why.
CertifiedValue certify(const std::function<EnclosureOutcome(const Precision&)>& attempt, long digits);

// The same for an evaluation that returns its enclosure and throws
// PrecisionTooLow for needs_more_bits (as may `attempt` above: either way it
// is never propagated from here); anything else thrown (std::logic_error for
// a bug) propagates.
CertifiedValue certify(const std::function<Interval(const Precision&)>& evaluate, long digits);

// Rounds an enclosure already in hand (no retry).
CertifiedValue describe(const Interval& enclosure, long digits);

}  // namespace qwell
