#include "qwell/check/check_rows.hpp"

#include <algorithm>
#include <cmath>

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

std::string Tolerance::describe() const {
  switch (kind) {
    case Kind::supplied_digits: return "the digits supplied, minus one";
    case Kind::digits: return std::to_string(digits) + " significant digits";
    case Kind::relative: return "relative error <= " + bound;
    case Kind::absolute: return "absolute error <= " + bound;
  }
  return "";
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
// Half a unit in decimal place k, rounded down: 0.5 * 10^k.
Real half_unit(long k, mpfr_prec_t bits) {
  Real r;
  mpfr_set_prec(r.backend().data(), bits);
  mpfr_t ten;
  mpfr_init2(ten, 8);
  mpfr_set_ui(ten, 10, MPFR_RNDN);
  mpfr_pow_si(r.backend().data(), ten, k, MPFR_RNDD);
  mpfr_div_2ui(r.backend().data(), r.backend().data(), 1, MPFR_RNDD);
  mpfr_clear(ten);
  return r;
}

// The number of correct significant digits (Higham): the largest d with
// |error| <= 0.5 * 10^(E - d + 1), E the decimal exponent of the reference's
// leading digit, clamped to [0, cap]. Taken from the error's upper bound and
// the reference's lower bound, so it never overstates.
long correct_significant_digits(const Interval& reference, const Real& error_bound, long cap) {
  if (error_bound == 0) return cap;
  const Real magnitude = boost::multiprecision::lower(abs(reference));
  const mpfr_prec_t bits = mpfr_get_prec(magnitude.backend().data());
  long exponent = static_cast<long>(std::floor(log10(magnitude).convert_to<double>()));
  if (half_unit(exponent, bits) * 2 > magnitude) --exponent;  // log10 rounded up across a power of ten
  auto correct_to = [&](long d) { return error_bound <= half_unit(exponent - d + 1, bits); };
  long d = static_cast<long>(std::floor(static_cast<double>(exponent) + 1 + std::log10(0.5) -
                                        log10(error_bound).convert_to<double>()));
  d = std::clamp(d, 0L, cap);
  while (d > 0 && !correct_to(d)) --d;
  while (d < cap && correct_to(d + 1)) ++d;
  return d;
}
}  // namespace

ItemVerdict check_item(const ValidatedItem& v, const Tolerance& tolerance) {
  ItemVerdict out;
  const CheckItem& item = v.item;
  const auto theirs = ExactDecimal::parse(item.text);
  out.supplied_digits = theirs ? theirs->significant_digits() : 0;
  const long reference_digits = std::max({out.supplied_digits + 10, tolerance.digits + 10, 30L});
  const CallResult r = evaluate_call(v.call, reference_digits);
  if (item.kind == CheckItem::Kind::mechanism || item.kind == CheckItem::Kind::escaped) {
    out.reference = item.kind == CheckItem::Kind::mechanism ? r.mechanism : (r.escaped ? "true" : "false");
    out.pass = out.reference == item.text;
    if (!out.pass) out.reason = "expected " + out.reference + ", got " + item.text;
    return out;
  }
  out.reference = describe(r.value.enclosure, out.supplied_digits + 5).value;
  out.radius = r.value.radius;
  PrecisionScope scope(r.value.bits + 64);
  const Interval reference = r.value.enclosure;
  const Interval error = abs(theirs->to_interval() - reference);
  const Real error_bound = boost::multiprecision::upper(error);
  out.absolute_error = upper_string(error, 3);
  const bool zero_reference = boost::multiprecision::zero_in(reference);
  if (!zero_reference) out.relative_error = upper_string(error / abs(reference), 3);
  // Capped at what the question needs: the digits supplied, or more when
  // --digits asks for more (a short decimal can still be that close).
  const long cap = std::max(out.supplied_digits, tolerance.digits);
  out.correct_digits = zero_reference ? (error_bound == 0 ? cap : 0)
                                      : correct_significant_digits(reference, error_bound, cap);
  if (error_bound == 0) {
    // Their value is the true value exactly (e.g. a clipped 1 or an exact 0):
    // right to every digit, whatever the tolerance.
    out.pass = true;
    return out;
  }
  switch (tolerance.kind) {
    case Tolerance::Kind::supplied_digits: {
      const long needed = std::max(out.supplied_digits - 1, 0L);
      out.pass = out.correct_digits >= needed;
      if (!out.pass) out.reason = std::to_string(out.correct_digits) + " correct digits, needed " + std::to_string(needed);
      break;
    }
    case Tolerance::Kind::digits:
      out.pass = out.correct_digits >= tolerance.digits;
      if (!out.pass)
        out.reason = std::to_string(out.correct_digits) + " correct digits, needed " + std::to_string(tolerance.digits);
      break;
    case Tolerance::Kind::relative: {
      if (zero_reference) {
        out.pass = error_bound == 0;
        if (!out.pass) out.reason = "the reference is 0: no relative error; use --abs-tol";
        break;
      }
      const Interval bound = ExactDecimal::parse(tolerance.bound)->to_interval();
      out.pass = boost::multiprecision::upper(error / abs(reference)) <= boost::multiprecision::lower(bound);
      if (!out.pass) out.reason = "relative error " + out.relative_error + " > " + tolerance.bound;
      break;
    }
    case Tolerance::Kind::absolute: {
      const Interval bound = ExactDecimal::parse(tolerance.bound)->to_interval();
      out.pass = error_bound <= boost::multiprecision::lower(bound);
      if (!out.pass) out.reason = "absolute error " + out.absolute_error + " > " + tolerance.bound;
      break;
    }
  }
  return out;
}

}  // namespace qwell
