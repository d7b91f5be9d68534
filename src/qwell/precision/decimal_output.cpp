#include "qwell/precision/decimal_output.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace qwell {

namespace {

// MPFR's digit string for x at N digits: value = 0.DIGITS x 10^exp.
struct DigitString {
  bool negative = false;
  std::string digits;
  long exponent = 0;
  bool operator==(const DigitString& o) const {
    return negative == o.negative && digits == o.digits && exponent == o.exponent;
  }
};

DigitString digit_string(mpfr_srcptr x, long n, mpfr_rnd_t rnd) {
  mpfr_exp_t e = 0;
  char* s = mpfr_get_str(nullptr, &e, 10, static_cast<size_t>(n), x, rnd);
  DigitString d;
  std::string str(s);
  mpfr_free_str(s);
  if (!str.empty() && str[0] == '-') {
    d.negative = true;
    str.erase(0, 1);
  }
  d.digits = std::move(str);
  d.exponent = static_cast<long>(e);
  return d;
}

std::string format(const DigitString& d) {
  const long n = static_cast<long>(d.digits.size());
  const long lead = d.exponent - 1;  // value = d.ddd x 10^lead
  std::string out = d.negative ? "-" : "";
  if (lead >= -5 && lead < n) {
    if (lead < 0) {
      out += "0.";
      out.append(static_cast<std::size_t>(-lead - 1), '0');
      out += d.digits;
    } else {
      out += d.digits.substr(0, static_cast<std::size_t>(lead + 1));
      if (lead + 1 < n) out += "." + d.digits.substr(static_cast<std::size_t>(lead + 1));
    }
    return out;
  }
  out += d.digits.substr(0, 1);
  if (n > 1) out += "." + d.digits.substr(1);
  out += "e" + std::to_string(lead);
  return out;
}

mpfr_prec_t prec_of(const Interval& x) { return mpfi_get_prec(x.backend().data()); }

}  // namespace

namespace {
// The N-digit decimal both endpoints give under `rnd` (a monotone rounding),
// hence every point of x; nothing when they differ.
std::optional<std::string> decided_digits(const Interval& x, long digits, mpfr_rnd_t rnd) {
  const auto* v = x.backend().data();
  if (mpfr_zero_p(&v->left) && mpfr_zero_p(&v->right)) return std::string("0");
  if (mpfi_has_zero(v) > 0) return std::nullopt;
  const DigitString lo = digit_string(&v->left, digits, rnd);
  const DigitString hi = digit_string(&v->right, digits, rnd);
  if (!(lo == hi)) return std::nullopt;
  return format(lo);
}
}  // namespace

std::optional<std::string> round_to_digits(const Interval& x, long digits) {
  return decided_digits(x, digits, MPFR_RNDN);
}

std::optional<std::string> truncate_to_digits(const Interval& x, long digits) {
  return decided_digits(x, digits, MPFR_RNDZ);
}

std::string radius_string(const Interval& x, const std::string& printed_value) {
  const mpfr_prec_t p = prec_of(x) + 64;
  mpfi_t v;
  mpfi_init2(v, p);
  mpfi_set_str(v, printed_value.c_str(), 10);
  const auto* xv = x.backend().data();
  mpfr_t a, b;
  mpfr_inits2(p, a, b, static_cast<mpfr_ptr>(nullptr));
  mpfr_sub(a, &xv->right, &v->left, MPFR_RNDU);
  mpfr_sub(b, &v->right, &xv->left, MPFR_RNDU);
  mpfr_max(a, a, b, MPFR_RNDU);
  std::string out;
  if (mpfr_sgn(a) <= 0) {
    out = "0";
  } else {
    out = format(digit_string(a, 2, MPFR_RNDU));
  }
  mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
  mpfi_clear(v);
  return out;
}

namespace {
// RAII for the few GMP/MPFR temporaries of round_with_radius.
struct Scaled {
  mpfi_t y;
  mpz_t lo, hi, power;
  explicit Scaled(mpfr_prec_t p) {
    mpfi_init2(y, p);
    mpz_inits(lo, hi, power, nullptr);
  }
  ~Scaled() {
    mpfi_clear(y);
    mpz_clears(lo, hi, power, nullptr);
  }
  Scaled(const Scaled&) = delete;
  Scaled& operator=(const Scaled&) = delete;
};
}  // namespace

std::optional<RoundedDecimal> round_with_radius(const Interval& x, long digits) {
  const auto* v = x.backend().data();
  if (mpfi_has_zero(v) > 0) return std::nullopt;
  const bool negative = mpfr_sgn(&v->left) < 0;
  // Decimal exponent of |x| to within one: corrected below by the digit count.
  long lead = static_cast<long>(std::floor(static_cast<double>(mpfr_get_exp(&v->right) - 1) * 0.30102999566398120));
  Scaled s(mpfi_get_prec(v) + 64);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const long k = digits - 1 - lead;  // |x| 10^k has `digits` digits before the point
    mpz_ui_pow_ui(s.power, 10, static_cast<unsigned long>(k >= 0 ? k : -k));
    if (k >= 0)
      mpfi_mul_z(s.y, v, s.power);
    else
      mpfi_div_z(s.y, v, s.power);
    if (negative) mpfi_neg(s.y, s.y);
    mpfr_get_z(s.lo, &s.y->left, MPFR_RNDN);  // ties to even, as mpfr_get_str
    mpfr_get_z(s.hi, &s.y->right, MPFR_RNDN);
    if (mpz_cmp(s.lo, s.hi) != 0) return std::nullopt;
    const long n = static_cast<long>(mpz_sizeinbase(s.lo, 10));  // exact or one too many
    std::string text(static_cast<std::size_t>(n + 2), '\0');
    mpz_get_str(text.data(), 10, s.lo);
    text.resize(std::char_traits<char>::length(text.c_str()));
    const long got = static_cast<long>(text.size());
    if (got == digits + 1 && text.find_first_not_of('0', 1) == std::string::npos) {
      // Rounded up to 10^digits: mpfr_get_str gives 1000...0 one exponent up.
      text.resize(static_cast<std::size_t>(digits));
      ++lead;
    } else if (got != digits) {
      lead += got - digits;
      continue;
    }
    DigitString d;
    d.negative = negative;
    d.digits = text;
    d.exponent = lead + 1;
    // Radius in units of the last digit: max(sup y - M, M - inf y), rounded up.
    mpfr_t a, b;
    mpfr_inits2(64, a, b, static_cast<mpfr_ptr>(nullptr));
    mpfr_sub_z(a, &s.y->right, s.lo, MPFR_RNDU);
    mpfr_z_sub(b, s.lo, &s.y->left, MPFR_RNDU);
    mpfr_max(a, a, b, MPFR_RNDU);
    std::string radius = "0";
    if (mpfr_sgn(a) > 0) {
      DigitString r = digit_string(a, 2, MPFR_RNDU);
      r.exponent -= k;  // back from units of 10^-k
      radius = format(r);
    }
    mpfr_clears(a, b, static_cast<mpfr_ptr>(nullptr));
    return RoundedDecimal{format(d), radius};
  }
  return std::nullopt;
}

std::string format_real(const Real& x, long digits) {
  if (x == 0) return "0";
  return format(digit_string(x.backend().data(), digits, MPFR_RNDN));
}

std::string lower_string(const Interval& x, long digits) {
  const auto* v = x.backend().data();
  if (mpfr_zero_p(&v->left)) return "0";
  return format(digit_string(&v->left, digits, MPFR_RNDD));
}

std::string upper_string(const Interval& x, long digits) {
  const auto* v = x.backend().data();
  if (mpfr_zero_p(&v->right)) return "0";
  return format(digit_string(&v->right, digits, MPFR_RNDU));
}

}  // namespace qwell
