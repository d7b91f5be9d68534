#include "printed_numbers.hpp"

#include <gmp.h>

#include <stdexcept>

#include "qwell/precision/certify.hpp"
#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/exact_decimal.hpp"

namespace qwell::verify {

namespace {
// (a - b) / 10^e exactly, when it is an integer of modest size; else nullopt.
std::optional<long> difference_in_units(const ExactDecimal& a, const ExactDecimal& b, long e) {
  mpq_t x, y;
  mpq_inits(x, y, static_cast<mpq_ptr>(nullptr));
  mpq_set_str(x, a.rational_string().c_str(), 10);
  mpq_set_str(y, b.rational_string().c_str(), 10);
  mpq_canonicalize(x);
  mpq_canonicalize(y);
  mpq_sub(x, x, y);
  mpz_t ten;
  mpz_init_set_ui(ten, 10);
  mpz_pow_ui(ten, ten, static_cast<unsigned long>(e < 0 ? -e : e));
  if (e < 0) {
    mpz_mul(mpq_numref(x), mpq_numref(x), ten);
  } else {
    mpz_mul(mpq_denref(x), mpq_denref(x), ten);
  }
  mpq_canonicalize(x);
  std::optional<long> out;
  if (mpz_cmp_ui(mpq_denref(x), 1) == 0 && mpz_fits_slong_p(mpq_numref(x))) out = mpz_get_si(mpq_numref(x));
  mpz_clear(ten);
  mpq_clears(x, y, static_cast<mpq_ptr>(nullptr));
  return out;
}
}  // namespace

std::string PrintedClass::erratum_class() const {
  switch (kind) {
    case Kind::correctly_rounded: return "";
    case Kind::truncated: return "truncated rather than rounded";
    case Kind::off_by_units:
      return "off by " + std::to_string(units) + " unit" + (units == 1 || units == -1 ? "" : "s") +
             " in the last printed place";
    case Kind::wrong: return "wrong";
  }
  return "wrong";
}

PrintedClass classify_printed(const std::string& printed, const Interval& value) {
  const auto p = ExactDecimal::parse(printed);
  if (!p) throw std::invalid_argument("printed value '" + printed + "' is not a decimal");
  const long n = p->significant_digits();
  const auto rounded = round_to_digits(value, n);
  const auto truncated = truncate_to_digits(value, n);
  if (!rounded || !truncated) throw PrecisionTooLow("rounding of " + printed + " undecided");
  PrintedClass c;
  c.correct = *rounded;
  const auto r = ExactDecimal::parse(*rounded), t = ExactDecimal::parse(*truncated);
  if (p->compare_exact(*r) == 0) {
    c.kind = PrintedClass::Kind::correctly_rounded;
  } else if (p->compare_exact(*t) == 0) {
    c.kind = PrintedClass::Kind::truncated;
  } else {
    const long last_place = r->leading_exponent() - n + 1;
    const auto units = difference_in_units(*p, *r, last_place);
    if (units && *units >= -3 && *units <= 3) {
      c.kind = PrintedClass::Kind::off_by_units;
      c.units = *units;
    } else {
      c.kind = PrintedClass::Kind::wrong;
    }
  }
  return c;
}

}  // namespace qwell::verify
