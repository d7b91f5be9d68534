#include "certified_value.hpp"

#include <algorithm>

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell::python {

namespace {
// Round-to-nearest of both endpoints agree: every point of x has that nearest double.
double nearest_double(const Interval& x) {
  const auto* v = x.backend().data();
  if (mpfr_nan_p(&v->left) || mpfr_nan_p(&v->right)) return std::nan("");
  const double lo = mpfr_get_d(&v->left, MPFR_RNDN), hi = mpfr_get_d(&v->right, MPFR_RNDN);
  return lo == hi ? lo : std::nan("");
}
}  // namespace

std::string Certified::repr() const {
  if (value.empty()) return "Certified(NOT CERTIFIED: " + reason + ")";
  std::string s = "Certified('" + value + "', radius='" + radius + "', digits=" + std::to_string(digits);
  if (!mechanism.empty()) s += ", mechanism='" + mechanism + "'";
  if (!certified) s += ", NOT CERTIFIED: " + reason;
  return s + ")";
}

Certified certified_from(const CertifiedValue& v, long digits) {
  Certified c;
  c.digits = digits;
  c.certified = v.certified;
  c.reason = v.reason;
  if (v.enclosed) {
    c.value = v.value;
    c.radius = v.radius;
    PrecisionScope scope(std::max<long>(v.bits, 64));
    c.lower = lower_string(v.enclosure, 20);
    c.upper = upper_string(v.enclosure, 20);
    c.nearest = nearest_double(v.enclosure);
  }
  return c;
}

Certified certified_enclosure(const Interval& x) {
  PrecisionScope scope(std::max<long>(static_cast<long>(mpfi_get_prec(x.backend().data())), 64));
  long digits = std::max(1L, std::min(20L, accurate_digits(x, 20)));
  CertifiedValue v = describe(x, digits);
  // Fewer digits where the relative accuracy misleads (an enclosure at a rounding boundary).
  while (!v.certified && digits > 1) v = describe(x, --digits);
  Certified c = certified_from(v, digits);
  if (!v.certified) c.reason = "the enclosure does not decide even one digit";
  return c;
}

}  // namespace qwell::python
