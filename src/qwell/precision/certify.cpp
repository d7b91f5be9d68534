#include "qwell/precision/certify.hpp"

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

const Interval& EnclosureOutcome::enclosure() const {
  if (kind_ != Kind::enclosure) throw std::logic_error("EnclosureOutcome: no enclosure (" + reason_ + ")");
  return enclosure_;
}

Interval EnclosureOutcome::value() const {
  switch (kind_) {
    case Kind::enclosure: return enclosure_;
    case Kind::needs_more_bits: throw PrecisionTooLow(reason_);
    case Kind::refuted: break;
  }
  throw std::logic_error(reason_);
}

CertifiedValue describe(const Interval& enclosure, long digits) {
  CertifiedValue out;
  out.enclosure = enclosure;
  out.bits = static_cast<long>(mpfi_get_prec(enclosure.backend().data()));
  out.enclosed = true;
  // One decimal conversion decides the rounding and the radius (see bench/).
  if (auto rounded = round_with_radius(enclosure, digits)) {
    out.value = rounded->value;
    out.radius = rounded->radius;
    out.certified = true;
    return out;
  }
  // An exact 0 (round_with_radius scales, and 0 has no digits to scale), or
  // an enclosure that does not decide: then the midpoint, an estimate, with a
  // radius that holds the whole enclosure.
  if (auto decided = round_to_digits(enclosure, digits)) {
    out.value = *decided;
    out.certified = true;
  } else {
    out.value = format_real(midpoint(enclosure), digits);
  }
  out.radius = radius_string(enclosure, out.value);
  return out;
}

CertifiedValue certify(const std::function<EnclosureOutcome(const Precision&)>& attempt, long digits) {
  long bits = bits_for_digits(digits);
  CertifiedValue last;
  for (int n = 0; n < kPrecisionAttempts; ++n) {
    const Precision precision = Precision::of_bits(bits);
    PrecisionScope scope(precision);
    const EnclosureOutcome outcome = [&] {
      try {
        return attempt(precision);
      } catch (const PrecisionTooLow& e) {  // thrown from deep in an evaluation: the same outcome
        return EnclosureOutcome::needs_more_bits(e.what());
      }
    }();
    switch (outcome.kind()) {
      case EnclosureOutcome::Kind::enclosure:
        last = describe(outcome.enclosure(), digits);
        last.bits = bits;
        if (last.certified) return last;
        last.reason = "the enclosure at " + std::to_string(bits) + " bits does not decide the " +
                      std::to_string(digits) + "-digit rounding";
        break;
      case EnclosureOutcome::Kind::needs_more_bits:
        if (!last.enclosed) {
          last = CertifiedValue{};
          last.bits = bits;
        }
        last.reason = outcome.reason() + " at " + std::to_string(bits) + " bits";
        break;
      case EnclosureOutcome::Kind::refuted:
        last = CertifiedValue{};
        last.bits = bits;
        last.refuted = true;
        last.reason = outcome.reason() + " (refuted at " + std::to_string(bits) + " bits; more bits cannot help)";
        return last;
    }
    // Doubling the guard bits each time covers values close to a rounding
    // boundary; the bound keeps an exact tie (which never decides) finite.
    bits += 32L << (2 * n + 1);
  }
  last.reason += " (precision budget exhausted)";
  return last;
}

CertifiedValue certify(const std::function<Interval(const Precision&)>& evaluate, long digits) {
  return certify([&](const Precision& p) { return EnclosureOutcome::enclosed(evaluate(p)); }, digits);
}

}  // namespace qwell
