#include "qwell/precision/exact_decimal.hpp"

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

int ExactDecimal::compare(long n) const {
  Rational r(digits_, exponent_, negative_);
  const int c = mpq_cmp_si(r.q, n, 1);
  return (c > 0) - (c < 0);
}

int ExactDecimal::compare_exact(const ExactDecimal& other) const {
  Rational a(digits_, exponent_, negative_), b(other.digits_, other.exponent_, other.negative_);
  const int c = mpq_cmp(a.q, b.q);
  return (c > 0) - (c < 0);
}

Interval ExactDecimal::to_interval() const {
  Rational r(digits_, exponent_, negative_);
  Interval x;
  mpfi_set_q(x.backend().data(), r.q);
  return x;
}

}  // namespace qwell
