#include "qwell/check/check_rows.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <optional>

#include "qwell/model/constants.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

std::string Tolerance::describe() const {
  switch (kind) {
    case Kind::faithful: return "faithful rounding (within one unit of the last digit supplied)";
    case Kind::digits: return std::to_string(digits) + " significant digits";
    case Kind::relative: return "relative error <= " + bound;
    case Kind::absolute: return "absolute error <= " + bound;
  }
  return "";
}

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::pass: return "PASS";
    case Verdict::fail: return "FAIL";
    case Verdict::uncertified: return "UNCERTIFIED";
  }
  return "UNCERTIFIED";
}

ValidatedItem validate_item(const CheckItem& item, const std::string& file_name) {
  try {
    Call call = parse_call(item.expression);
    const FunctionSpec& spec = resolve(call);
    spec.validate(call.args);
    return {item, std::move(call)};
  } catch (const ExpressionError& e) {
    throw InputError(file_name + ":" + std::to_string(item.line) + ": " + e.what());
  }
}

namespace {

using boost::multiprecision::lower;
using boost::multiprecision::upper;

// 10^k rounded in the direction `rnd` (MPFR_RNDD or MPFR_RNDU). Rows ask for
// the same few powers again and again: they are kept per thread (a bounded
// number). The reference is valid until the next call.
const Real& power_of_ten(long k, mpfr_prec_t bits, mpfr_rnd_t rnd) {
  thread_local std::map<std::tuple<long, mpfr_prec_t, int>, Real> cache;
  const auto key = std::make_tuple(k, bits, static_cast<int>(rnd));
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  if (cache.size() >= 4096) cache.clear();
  Real r;
  mpfr_set_prec(r.backend().data(), bits);
  mpfr_t ten;
  mpfr_init2(ten, 8);
  mpfr_set_ui(ten, 10, MPFR_RNDN);
  mpfr_pow_si(r.backend().data(), ten, k, rnd);
  mpfr_clear(ten);
  return cache.emplace(key, std::move(r)).first->second;
}

// log10 of m > 0 in double, from its binary exponent and mantissa (no MPFR
// logarithm: this runs several times a row). Only a starting guess: callers
// prove the decade with directed powers of ten.
double log10_estimate(const Real& m) {
  long e = 0;
  const double mantissa = mpfr_get_d_2exp(&e, m.backend().data(), MPFR_RNDN);
  return std::log10(std::fabs(mantissa)) + static_cast<double>(e) * 0.30102999566398120;
}

long decade_estimate(const Real& m) { return static_cast<long>(std::floor(log10_estimate(m))); }

// For m > 0: a k proved to satisfy k <= floor(log10 m) (10^k <= m), the
// largest one the precision shows.
long decade_at_least(const Real& m, mpfr_prec_t bits) {
  long k = decade_estimate(m);
  while (!(power_of_ten(k, bits, MPFR_RNDU) <= m)) --k;
  while (power_of_ten(k + 1, bits, MPFR_RNDU) <= m) ++k;
  return k;
}

// For m > 0: a k proved to satisfy floor(log10 m) <= k (m < 10^(k+1)), the
// smallest one the precision shows.
long decade_at_most(const Real& m, mpfr_prec_t bits) {
  long k = decade_estimate(m);
  while (!(power_of_ten(k + 1, bits, MPFR_RNDD) > m)) ++k;
  while (power_of_ten(k, bits, MPFR_RNDD) > m) --k;
  return k;
}

// The number of correct significant digits (Higham): the largest d with
// |error| <= 0.5 * 10^(E - d + 1), E the decimal exponent of the reference's
// leading digit, clamped to [0, cap]. Taken from the error's upper bound and
// the reference's lower bound, so it never overstates.
long correct_significant_digits(const Interval& reference, const Real& error_bound, long cap) {
  if (error_bound == 0) return cap;
  const Real magnitude = lower(abs(reference));
  const mpfr_prec_t bits = mpfr_get_prec(magnitude.backend().data());
  const long exponent = decade_at_least(magnitude, bits);
  auto correct_to = [&](long d) {
    Real half = power_of_ten(exponent - d + 1, bits, MPFR_RNDD);
    mpfr_div_2ui(half.backend().data(), half.backend().data(), 1, MPFR_RNDD);
    return error_bound <= half;
  };
  long d = static_cast<long>(std::floor(static_cast<double>(exponent) + 1 + std::log10(0.5) -
                                        log10_estimate(error_bound)));
  d = std::clamp(d, 0L, cap);
  while (d > 0 && !correct_to(d)) --d;
  while (d < cap && correct_to(d + 1)) ++d;
  return d;
}

std::string power_string(long k) { return "1e" + std::to_string(k); }

struct Decision {
  std::optional<Verdict> verdict;  // nothing: the enclosure does not decide
  std::string reason;
};

// The row's verdict from the reference enclosure `x` and the supplied exact
// decimal `v`, both as enclosures at the current precision: pass only when
// every point of `x` passes, fail only when every point fails.
Decision decide(const Interval& x, const ExactDecimal& theirs, const Tolerance& tolerance) {
  const mpfr_prec_t bits = static_cast<mpfr_prec_t>(current_bits());
  const Decision undecided{};
  if (!mpfr_number_p(lower(x).backend().data()) || !mpfr_number_p(upper(x).backend().data())) return undecided;
  const Interval v = theirs.to_interval();
  const Interval error = abs(v - x);
  const Real error_low = lower(error), error_high = upper(error);
  if (error_high == 0) return {Verdict::pass, ""};  // exactly the true value
  const bool x_is_zero = upper(abs(x)) == 0;
  const bool zero_in_x = boost::multiprecision::zero_in(x);
  // Decades of |x| over the enclosure (when 0 is not in it).
  long decade_low = 0, decade_high = 0;
  if (!zero_in_x) decade_low = decade_at_least(lower(abs(x)), bits);
  if (!x_is_zero) decade_high = decade_at_most(upper(abs(x)), bits);

  switch (tolerance.kind) {
    case Tolerance::Kind::faithful: {
      if (theirs.is_zero()) {
        if (!zero_in_x) return {Verdict::fail, "wrong sign: 0 supplied, the reference is not 0"};
        return undecided;
      }
      if (x_is_zero) return {Verdict::fail, "wrong sign: the reference is 0"};
      if (!zero_in_x && (lower(x) > 0) != !theirs.negative()) return {Verdict::fail, "wrong sign"};
      // The unit of the value's last digit, and the unit of the same digit
      // position at the true value's magnitude: both must exceed the error
      // (faithful rounding to the supplied number of significant digits).
      const long p = theirs.significant_digits();
      const long last_digit = theirs.leading_exponent() - p + 1;
      const long unit_high = std::min(last_digit, decade_high - p + 1);
      if (error_low >= power_of_ten(unit_high, bits, MPFR_RNDU))
        return {Verdict::fail, "not within one unit of the last digit supplied (" + power_string(unit_high) + ")"};
      if (zero_in_x) return undecided;
      const long unit_low = std::min(last_digit, decade_low - p + 1);
      if (error_high < power_of_ten(unit_low, bits, MPFR_RNDD)) return {Verdict::pass, ""};
      return undecided;
    }
    case Tolerance::Kind::digits: {
      const long d = tolerance.digits;
      if (x_is_zero) return {Verdict::fail, "the reference is 0: no significant digits; use --abs-tol"};
      Real allowed_high = power_of_ten(decade_high - d + 1, bits, MPFR_RNDU);
      mpfr_div_2ui(allowed_high.backend().data(), allowed_high.backend().data(), 1, MPFR_RNDU);
      if (error_low > allowed_high) return {Verdict::fail, "fewer than " + std::to_string(d) + " correct digits"};
      if (zero_in_x) return undecided;
      Real allowed_low = power_of_ten(decade_low - d + 1, bits, MPFR_RNDD);
      mpfr_div_2ui(allowed_low.backend().data(), allowed_low.backend().data(), 1, MPFR_RNDD);
      if (error_high <= allowed_low) return {Verdict::pass, ""};
      return undecided;
    }
    case Tolerance::Kind::relative: {
      if (x_is_zero) return {Verdict::fail, "the reference is 0: no relative error; use --abs-tol"};
      if (zero_in_x) return undecided;
      const Interval bound = ExactDecimal::parse(tolerance.bound)->to_interval();
      const Interval relative = error / abs(x);
      if (upper(relative) <= lower(bound)) return {Verdict::pass, ""};
      if (lower(relative) > upper(bound)) return {Verdict::fail, "relative error > " + tolerance.bound};
      return undecided;
    }
    case Tolerance::Kind::absolute: {
      const Interval bound = ExactDecimal::parse(tolerance.bound)->to_interval();
      if (error_high <= lower(bound)) return {Verdict::pass, ""};
      if (error_low > upper(bound)) return {Verdict::fail, "absolute error > " + tolerance.bound};
      return undecided;
    }
  }
  return undecided;
}

// The digit count at which the tolerance's threshold lies.
long threshold_digits(const Tolerance& tolerance, long supplied) {
  switch (tolerance.kind) {
    case Tolerance::Kind::faithful:
    case Tolerance::Kind::absolute: return supplied;
    case Tolerance::Kind::digits: return tolerance.digits;
    case Tolerance::Kind::relative: {
      const auto bound = ExactDecimal::parse(tolerance.bound);
      if (!bound || bound->is_zero()) return supplied;
      return std::max(1L, 1 - bound->leading_exponent());
    }
  }
  return supplied;
}

std::string uncertified_reason(const CertifiedValue& value, long digits) {
  std::string why = value.reason;
  if (value.enclosed) why += (why.empty() ? "" : "; ") + std::string("radius ") + value.radius;
  return "the reference could not be certified to " + std::to_string(digits) + " digits" +
         (why.empty() ? "" : ": " + why);
}

// The first pass: the verdict from one enclosure at about 64 bits, or
// nothing where it does not decide (the full path then decides, or says
// uncertified).
constexpr long kFirstPassDigits = 18;

std::optional<Verdict> first_pass_verdict(const ValidatedItem& v, const Tolerance& tolerance) {
  const CheckItem& item = v.item;
  std::optional<ExactDecimal> theirs;
  if (item.kind == CheckItem::Kind::value) {
    theirs = ExactDecimal::parse(item.text);
    // Past about 18 digits 64 bits cannot show a correct value correct: not worth trying.
    if (std::min(theirs->significant_digits(), threshold_digits(tolerance, theirs->significant_digits())) > kFirstPassDigits)
      return std::nullopt;
  }
  const FunctionSpec& spec = resolve(v.call);
  PrecisionScope scope(64);
  const std::optional<Evaluation> e = evaluate_once(spec, v.call.args);
  if (!e) return std::nullopt;
  if (item.kind == CheckItem::Kind::mechanism) return e->mechanism == item.text ? Verdict::pass : Verdict::fail;
  if (item.kind == CheckItem::Kind::escaped)
    return (e->escaped ? "true" : "false") == item.text ? Verdict::pass : Verdict::fail;
  // Decided at the same 64 bits: coarser than the full path's decision
  // precision, so it decides fewer rows, never another verdict.
  return decide(e->value, *theirs, tolerance).verdict;
}

}  // namespace

ItemVerdict check_item(const ValidatedItem& v, const Tolerance& tolerance, const CheckDetail& detail) {
  ItemVerdict out;
  const CheckItem& item = v.item;

  if (detail.first_pass && !(detail.pass_fields && detail.fail_fields)) {
    if (const auto verdict = first_pass_verdict(v, tolerance)) {
      const bool fields = *verdict == Verdict::pass ? detail.pass_fields : detail.fail_fields;
      if (!fields) {
        out.verdict = *verdict;
        if (item.kind == CheckItem::Kind::value) out.supplied_digits = ExactDecimal::parse(item.text)->significant_digits();
        return out;
      }
    }
  }

  if (item.kind == CheckItem::Kind::mechanism || item.kind == CheckItem::Kind::escaped) {
    constexpr long kDigits = 20;
    CallResult r;
    try {
      r = evaluate_call(v.call, kDigits);
    } catch (const PrecisionTooLow& e) {
      out.reason = std::string("the reference could not be certified: ") + e.what();
      return out;
    } catch (const RoutesDisagree& e) {  // a reference that cannot be trusted decides nothing
      out.reason = e.what();
      return out;
    }
    out.reference_digits = kDigits;
    if (!r.value.certified) {
      out.reason = uncertified_reason(r.value, kDigits);
      return out;
    }
    out.reference = item.kind == CheckItem::Kind::mechanism ? r.mechanism : (r.escaped ? "true" : "false");
    out.verdict = out.reference == item.text ? Verdict::pass : Verdict::fail;
    if (out.verdict == Verdict::fail) out.reason = "expected " + out.reference + ", got " + item.text;
    return out;
  }

  const auto theirs = ExactDecimal::parse(item.text);  // the reader guarantees a decimal
  const long supplied = theirs->significant_digits();
  out.supplied_digits = supplied;
  const long needed = threshold_digits(tolerance, supplied);
  // Start from what the row can need: a value with few digits is decided (or
  // refuted) by a short reference whatever --digits asks; raise only while the
  // enclosure does not decide, up to twice the larger digit count.
  const long cap = 2 * std::max(supplied, needed) + 40;
  for (long digits = std::min(supplied, needed) + 5;; digits = std::min(2 * digits + 10, cap)) {
    CallResult r;
    try {
      r = evaluate_call(v.call, digits);
    } catch (const PrecisionTooLow& e) {
      out.verdict = Verdict::uncertified;
      out.reason = std::string("the reference could not be certified: ") + e.what();
      return out;
    } catch (const RoutesDisagree& e) {
      out.verdict = Verdict::uncertified;
      out.reason = e.what();
      return out;
    }
    out.reference_digits = digits;
    if (!r.value.certified) {
      out.verdict = Verdict::uncertified;
      out.reference.clear();
      out.radius.clear();
      out.reason = uncertified_reason(r.value, digits);
      return out;
    }
    out.reference = r.value.value;
    out.radius = r.value.radius;
    PrecisionScope scope(std::max(r.value.bits, bits_for_digits(supplied)) + 64);
    const Interval reference = r.value.enclosure;
    const Decision decision = decide(reference, *theirs, tolerance);

    const Interval error = abs(theirs->to_interval() - reference);
    const Real error_bound = upper(error);
    out.absolute_error = upper_string(error, 3);
    const bool zero_reference = boost::multiprecision::zero_in(reference);
    out.relative_error = zero_reference ? "" : upper_string(error / abs(reference), 3);
    const long shown_cap = std::max(supplied, tolerance.digits);
    out.correct_digits = zero_reference ? (error_bound == 0 ? shown_cap : 0)
                                        : correct_significant_digits(reference, error_bound, shown_cap);
    if (decision.verdict) {
      out.verdict = *decision.verdict;
      out.reason = decision.reason;
      return out;
    }
    if (digits >= cap) {
      out.verdict = Verdict::uncertified;
      out.reason = "the reference enclosure at " + std::to_string(digits) +
                   " digits does not decide the row (the value lies on the tolerance's boundary)";
      return out;
    }
  }
}

EnclosureDecision decide_against_enclosure(const Interval& reference, const ExactDecimal& theirs,
                                           const Tolerance& tolerance) {
  const Decision d = decide(reference, theirs, tolerance);
  return {d.verdict, d.reason};
}
long correct_digits_within(const Interval& reference, const Real& error_bound, long cap) {
  return correct_significant_digits(reference, error_bound, cap);
}
long tolerance_digits(const Tolerance& tolerance, long supplied) { return threshold_digits(tolerance, supplied); }

}  // namespace qwell
