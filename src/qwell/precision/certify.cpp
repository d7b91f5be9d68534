#include "qwell/precision/certify.hpp"

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

CertifiedValue describe(const Interval& enclosure, long digits) {
  CertifiedValue out;
  out.enclosure = enclosure;
  out.bits = static_cast<long>(mpfi_get_prec(enclosure.backend().data()));
  out.enclosed = true;
  if (auto rounded = round_to_digits(enclosure, digits)) {
    out.value = *rounded;
    out.certified = true;
  } else {
    out.value = format_real(midpoint(enclosure), digits);
    out.certified = false;
  }
  out.radius = radius_string(enclosure, out.value);
  return out;
}

CertifiedValue certify(const std::function<Interval()>& evaluate, long digits) {
  long bits = bits_for_digits(digits);
  CertifiedValue last;
  for (int attempt = 0; attempt < kPrecisionAttempts; ++attempt) {
    PrecisionScope scope(bits);
    try {
      last = describe(evaluate(), digits);
      last.bits = bits;
      if (last.certified) return last;
      last.reason = "the enclosure at " + std::to_string(bits) + " bits does not decide the " +
                    std::to_string(digits) + "-digit rounding";
    } catch (const PrecisionTooLow& e) {
      if (!last.enclosed) {
        last = CertifiedValue{};
        last.bits = bits;
      }
      last.reason = std::string(e.what()) + " at " + std::to_string(bits) + " bits";
    }
    // Doubling the guard bits each time covers values close to a rounding
    // boundary; the bound keeps an exact tie (which never decides) finite.
    bits += 32L << (2 * attempt + 1);
  }
  last.reason += " (precision budget exhausted)";
  return last;
}

}  // namespace qwell
