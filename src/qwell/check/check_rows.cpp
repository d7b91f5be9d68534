#include "qwell/check/check_rows.hpp"

#include "qwell/check/check_text.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "qwell/model/constants.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

ValidatedItem validate_item(const CheckItem& item, const std::string& file_name) {
  try {
    Call call = parse_call(item.expression);
    const FunctionSpec& spec = resolve(call);
    spec.validate(call.args);
    return {item, std::move(call)};
  } catch (const ExpressionError& e) {
    throw InputError(visible_text(file_name + ":" + std::to_string(item.line) + ": " + e.what()));
  }
}

namespace {

using boost::multiprecision::lower;
using boost::multiprecision::upper;

std::string uncertified_reason(const CertifiedValue& value, long digits) {
  std::string why = value.reason;
  if (value.enclosed) why += (why.empty() ? "" : "; ") + std::string("radius ") + value.radius;
  return "the reference could not be certified to " + std::to_string(digits) + " digits" +
         (why.empty() ? "" : ": " + why);
}

// The first pass of mechanism and escape cells: one enclosure at 64 bits.
std::optional<Verdict> first_pass_cell(const ValidatedItem& v) {
  const CheckItem& item = v.item;
  const std::optional<Evaluation> e = evaluate_once(resolve(v.call), v.call.args, Precision::of_bits(64));
  if (!e) return std::nullopt;
  if (item.kind == CheckItem::Kind::mechanism) return e->mechanism == item.text ? Verdict::pass : Verdict::fail;
  return (e->escaped ? "true" : "false") == item.text ? Verdict::pass : Verdict::fail;
}

// A value row's figures in ulps, and the enclosure they came from.
struct Figures {
  UlpFigures ulps;
  std::optional<Evaluation> once;  // the enclosure at the format's precision + 64 bits, if any
  mpfr_prec_t once_bits = 0;
};

bool settled(const UlpFigures& f) { return f.known && (!f.representable || (f.correctly_rounded && f.faithful)); }

// Deterministic per row (the same whatever path decides its verdict): one
// enclosure at the format's precision plus 64 bits (about 2^-64 of an ulp),
// refined at 40, 90 and 190 digits only while it does not settle whether the
// value is correctly rounded and faithful.
Figures figures_of(const ValidatedItem& v, const ExactDecimal& theirs, const BinaryFormat& format) {
  Figures out;
  out.once_bits = format.precision + 64;
  {
    const PrecisionScope scope(Precision::of_bits(out.once_bits));
    out.once = evaluate_once(resolve(v.call), v.call.args, scope.precision());
    if (out.once) out.ulps = ulp_figures(out.once->value, theirs, format);
  }
  if (settled(out.ulps)) return out;
  for (long digits : {40L, 90L, 190L}) {
    CallResult r;
    try {
      r = evaluate_call(v.call, digits);
    } catch (const std::exception&) {
      break;  // the verdict's path meets and reports it
    }
    if (!r.value.certified) break;
    PrecisionScope scope(std::max<long>(r.value.bits, out.once_bits) + 64);
    out.ulps = ulp_figures(r.value.enclosure, theirs, format);
    if (settled(out.ulps)) break;
  }
  return out;
}

// What a verdict under a binary tolerance proves about the figures (Harrison's
// ulp): a pass within N ulps bounds the error by N, and within 1/2 is correct
// rounding; a faithful value is within one ulp, so a failure beyond N >= 1
// is not faithful (but an error below one ulp need not be faithful: the
// number below a power of two, for a true value just above it).
void reconcile(UlpFigures& f, Verdict verdict, const Tolerance& t) {
  if (!f.known || verdict == Verdict::uncertified || !t.binary()) return;
  auto clamp = [&](const std::string& bound) {
    const auto shown = ExactDecimal::parse(f.ulps), limit = ExactDecimal::parse(bound);
    if (shown && limit && shown->compare_exact(*limit) > 0) f.ulps = bound;
  };
  if (t.kind == Tolerance::Kind::faithful_binary) {
    f.faithful = verdict == Verdict::pass;
    if (verdict == Verdict::pass) clamp("1");
    return;
  }
  const auto n = ExactDecimal::parse(t.bound);
  const ExactDecimal half = *ExactDecimal::parse("0.5"), one = *ExactDecimal::parse("1");
  if (verdict == Verdict::pass) {
    clamp(t.bound);
    if (n->compare_exact(half) <= 0) f.correctly_rounded = true;
  } else {
    if (n->compare_exact(half) >= 0) f.correctly_rounded = false;
    if (n->compare_exact(one) >= 0) f.faithful = false;
  }
}

// The full path of a value row: the reference raised until it decides.
void check_value(const ValidatedItem& v, const ExactDecimal& their_value, const Tolerance& tolerance, ItemVerdict& out) {
  const std::optional<ExactDecimal> theirs = their_value;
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
      return;
    } catch (const RoutesDisagree& e) {
      out.verdict = Verdict::uncertified;
      out.reason = e.what();
      return;
    }
    out.reference_digits = digits;
    if (!r.value.certified) {
      out.verdict = Verdict::uncertified;
      out.reference.clear();
      out.radius.clear();
      out.reason = uncertified_reason(r.value, digits);
      return;
    }
    out.reference = r.value.value;
    out.radius = r.value.radius;
    const PrecisionScope scope(Precision::of_bits(std::max(r.value.bits, bits_for_digits(supplied)) + 64));
    const Interval reference = r.value.enclosure;
    const Decision decision = decide(reference, *theirs, tolerance, scope.precision());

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
      return;
    }
    if (digits >= cap) {
      out.verdict = Verdict::uncertified;
      out.reason = "the reference enclosure at " + std::to_string(digits) +
                   " digits does not decide the row (the value lies on the tolerance's boundary)";
      return;
    }
  }
}

}  // namespace

ItemVerdict check_item(const ValidatedItem& v, const Tolerance& tolerance, const CheckDetail& detail) {
  ItemVerdict out;
  const CheckItem& item = v.item;
  const bool counted_only = !(detail.pass_fields && detail.fail_fields);

  if (item.kind == CheckItem::Kind::value) {
    const auto theirs = ExactDecimal::parse(item.text);  // the reader guarantees a decimal
    Figures figures = figures_of(v, *theirs, binary_format(tolerance.format_bits));
    out.ulps = figures.ulps;
    // The first pass: the figures' enclosure decides the verdict where it
    // can; a verdict it decides is the full path's (both certified facts).
    if (detail.first_pass && counted_only && figures.once) {
      if (const auto verdict = decide(figures.once->value, *theirs, tolerance, Precision::of_bits(figures.once_bits)).verdict) {
        const bool fields = *verdict == Verdict::pass ? detail.pass_fields : detail.fail_fields;
        if (!fields) {
          out.verdict = *verdict;
          out.supplied_digits = theirs->significant_digits();
          reconcile(out.ulps, out.verdict, tolerance);
          return out;
        }
      }
    }
    check_value(v, *theirs, tolerance, out);
    reconcile(out.ulps, out.verdict, tolerance);
    return out;
  }

  if (detail.first_pass && counted_only) {
    if (const auto verdict = first_pass_cell(v)) {
      const bool fields = *verdict == Verdict::pass ? detail.pass_fields : detail.fail_fields;
      if (!fields) {
        out.verdict = *verdict;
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

  return out;
}

}  // namespace qwell
