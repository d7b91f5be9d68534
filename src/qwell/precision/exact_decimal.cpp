#include "qwell/precision/exact_decimal.hpp"

#include "qwell/precision/working_precision.hpp"

#include <gmp.h>

#include <cctype>
#include <cstdlib>

namespace qwell {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// RAII for an mpq_t holding digits * 10^exponent.
struct Rational {
  mpq_t q;
  Rational(const std::string& digits, long exponent, bool negative) {
    mpq_init(q);
    mpz_t num, den, ten;
    mpz_init_set_str(num, digits.c_str(), 10);
    mpz_init_set_ui(den, 1);
    mpz_init_set_ui(ten, 10);
    if (exponent >= 0) {
      mpz_t p;
      mpz_init(p);
      mpz_pow_ui(p, ten, static_cast<unsigned long>(exponent));
      mpz_mul(num, num, p);
      mpz_clear(p);
    } else {
      mpz_pow_ui(den, ten, static_cast<unsigned long>(-exponent));
    }
    if (negative) mpz_neg(num, num);
    mpq_set_num(q, num);
    mpq_set_den(q, den);
    mpq_canonicalize(q);
    mpz_clears(num, den, ten, static_cast<mpz_ptr>(nullptr));
  }
  ~Rational() { mpq_clear(q); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
};
}  // namespace

std::optional<ExactDecimal> ExactDecimal::parse(std::string_view text) {
  ExactDecimal d;
  d.text_ = std::string(text);
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) {
    d.negative_ = text[i] == '-';
    ++i;
  }
  std::string mantissa;
  long fraction_digits = 0;
  bool seen_point = false;
  for (; i < n; ++i) {
    const char c = text[i];
    if (is_digit(c)) {
      mantissa.push_back(c);
      if (seen_point) ++fraction_digits;
    } else if (c == '.' && !seen_point) {
      seen_point = true;
    } else {
      break;
    }
  }
  if (mantissa.empty()) return std::nullopt;
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) {
      exp_negative = text[i] == '-';
      ++i;
    }
    if (i >= n) return std::nullopt;
    for (; i < n; ++i) {
      if (!is_digit(text[i])) return std::nullopt;
      exponent = exponent * 10 + (text[i] - '0');
      if (exponent > kMaxDecimalExponent) return std::nullopt;
    }
    if (exp_negative) exponent = -exponent;
  }
  if (i != n) return std::nullopt;

  const auto first = mantissa.find_first_not_of('0');
  if (first == std::string::npos) {
    d.digits_ = "0";
    d.significant_digits_ = static_cast<long>(mantissa.size());
  } else {
    d.digits_ = mantissa.substr(first);
    d.significant_digits_ = static_cast<long>(d.digits_.size());
  }
  d.exponent_ = exponent - fraction_digits;
  return d;
}

long ExactDecimal::leading_exponent() const {
  return exponent_ + static_cast<long>(digits_.size()) - 1;
}

std::string ExactDecimal::rational_string() const {
  Rational r(digits_, exponent_, negative_);
  char* s = mpq_get_str(nullptr, 10, r.q);
  std::string out(s);
  void (*free_fn)(void*, size_t) = nullptr;
  mp_get_memory_functions(nullptr, nullptr, &free_fn);
  free_fn(s, out.size() + 1);
  return out;
}

namespace {
__extension__ typedef __int128 Wide;  // holds m * 10^k for m, 10^k < 10^19

// 10^k for 0 <= k <= 19 (all below 2^64).
unsigned long power_of_ten(long k) {
  unsigned long p = 1;
  for (long i = 0; i < k; ++i) p *= 10;
  return p;
}

// The mantissa and exponent in machine words when both are small: then the
// exact operations below need no rational (this runs several times a row of
// `qwell check`). Nothing otherwise.
bool small(const std::string& digits, long exponent) {
  return digits.size() <= 19 && exponent >= -19 && exponent <= 19;
}
}  // namespace

int ExactDecimal::compare(long n) const {
  if (small(digits_, exponent_)) {
    // value * 10^-e against n * 10^-e, exactly (both below 2^127).
    Wide lhs = static_cast<Wide>(std::stoull(digits_)), rhs = n;
    if (negative_) lhs = -lhs;
    if (exponent_ >= 0)
      lhs *= static_cast<Wide>(power_of_ten(exponent_));
    else
      rhs *= static_cast<Wide>(power_of_ten(-exponent_));
    return (lhs > rhs) - (lhs < rhs);
  }
  Rational r(digits_, exponent_, negative_);
  const int c = mpq_cmp_si(r.q, n, 1);
  return (c > 0) - (c < 0);
}

int ExactDecimal::compare_exact(const ExactDecimal& other) const {
  Rational a(digits_, exponent_, negative_), b(other.digits_, other.exponent_, other.negative_);
  const int c = mpq_cmp(a.q, b.q);
  return (c > 0) - (c < 0);
}

Interval ExactDecimal::to_interval(const Precision& precision) const {
  const PrecisionScope scope(precision);
  return to_interval();
}

Interval ExactDecimal::to_interval() const {
  if (small(digits_, exponent_) && !is_zero()) {
    // m * 10^e with m and 10^|e| exact in 64 bits: one correctly rounded
    // operation per endpoint gives [RNDD(value), RNDU(value)], the same
    // interval as mpfi_set_q on the rational.
    Interval x;
    auto* v = x.backend().data();
    mpfr_t m;
    mpfr_init2(m, 64);
    mpfr_set_ui(m, std::stoul(digits_), MPFR_RNDN);  // exact
    const unsigned long p = power_of_ten(exponent_ >= 0 ? exponent_ : -exponent_);
    if (negative_) mpfr_neg(m, m, MPFR_RNDN);
    if (exponent_ >= 0) {
      mpfr_mul_ui(&v->left, m, p, MPFR_RNDD);
      mpfr_mul_ui(&v->right, m, p, MPFR_RNDU);
    } else {
      mpfr_div_ui(&v->left, m, p, MPFR_RNDD);
      mpfr_div_ui(&v->right, m, p, MPFR_RNDU);
    }
    mpfr_clear(m);
    return x;
  }
  Rational r(digits_, exponent_, negative_);
  Interval x;
  mpfi_set_q(x.backend().data(), r.q);
  return x;
}

}  // namespace qwell
