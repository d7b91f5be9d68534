#include "qwell/check/check_tolerance.hpp"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include "qwell/precision/decimal_output.hpp"
#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/working_precision.hpp"

namespace qwell {

using boost::multiprecision::lower;
using boost::multiprecision::upper;

const BinaryFormat& binary_format(int bits) {
  static const BinaryFormat binary64{53, -1022, 1023, "binary64"};
  static const BinaryFormat binary32{24, -126, 127, "binary32"};
  if (bits == 64) return binary64;
  if (bits == 32) return binary32;
  throw std::invalid_argument("binary format bits must be 64 or 32, got " + std::to_string(bits));
}

std::string Tolerance::describe() const {
  switch (kind) {
    case Kind::faithful: return "faithful rounding (within one unit of the last digit supplied)";
    case Kind::digits: return std::to_string(digits) + " significant digits";
    case Kind::relative: return "relative error <= " + bound;
    case Kind::absolute: return "absolute error <= " + bound;
    case Kind::ulps:
      return std::string("error <= ") + bound + " ulps in " + binary_format(format_bits).name +
             " (the value read as the nearest " + binary_format(format_bits).name + " number)";
    case Kind::faithful_binary:
      return std::string("faithful rounding in ") + binary_format(format_bits).name + " (one of the two " +
             binary_format(format_bits).name + " numbers that bracket the true value)";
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

namespace {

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

std::string power_string(long k) { return "1e" + std::to_string(k); }

// Sets this thread's MPFR exponent range, restored on leaving the scope
// (nothing else runs in between: only the rounding into a format).
class ExponentRange {
 public:
  ExponentRange(mpfr_exp_t emin, mpfr_exp_t emax) : emin_(mpfr_get_emin()), emax_(mpfr_get_emax()) {
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
  }
  ~ExponentRange() {
    mpfr_set_emin(emin_);
    mpfr_set_emax(emax_);
  }
  ExponentRange(const ExponentRange&) = delete;
  ExponentRange& operator=(const ExponentRange&) = delete;

 private:
  mpfr_exp_t emin_, emax_;
};

// The supplied decimal read as the nearest number of the format (ties to
// even; infinite beyond its range), exactly as an IEEE 754 conversion does:
// MPFR at the format's precision, exponent range (MPFR's exponents are one
// more than IEEE's: m * 2^E with 1/2 <= m < 1) and subnormals.
Real read_in_format(const ExactDecimal& v, const BinaryFormat& f) {
  Real r;
  mpfr_set_prec(r.backend().data(), f.precision);
  ExponentRange range(f.emin - f.precision + 2, f.emax + 1);
  // mpfr_strtofr rounds the decimal text correctly; the exact rational
  // where it would not take the whole text.
  char* end = nullptr;
  int t = mpfr_strtofr(r.backend().data(), v.text().c_str(), &end, 10, MPFR_RNDN);
  if (end != v.text().c_str() + v.text().size()) {
    mpq_t q;
    mpq_init(q);
    mpq_set_str(q, v.rational_string().c_str(), 10);
    mpq_canonicalize(q);
    t = mpfr_set_q(r.backend().data(), q, MPFR_RNDN);
    mpq_clear(q);
  }
  mpfr_subnormalize(r.backend().data(), t, MPFR_RNDN);
  return r;
}

// 2^k exactly.
Real power_of_two(long k) {
  Real r;
  mpfr_set_prec(r.backend().data(), 2);
  mpfr_set_ui_2exp(r.backend().data(), 1, k, MPFR_RNDN);
  return r;
}

// |x| >= 2^(emax + 1): beyond the format's range.
bool beyond_range(const Real& magnitude, const BinaryFormat& f) {
  return !mpfr_zero_p(magnitude.backend().data()) && mpfr_get_exp(magnitude.backend().data()) - 1 > f.emax;
}

// k with 2^k = Goldberg's ulp of m = |x|: 2^(max(e, emin) - p + 1) for
// 2^e <= m < 2^(e+1). Monotone in m, never below Harrison's.
long goldberg_ulp_exponent(const Real& magnitude, const BinaryFormat& f) {
  if (mpfr_zero_p(magnitude.backend().data())) return f.emin - f.precision + 1;
  const long e = mpfr_get_exp(magnitude.backend().data()) - 1;  // 2^e <= m < 2^(e+1)
  return std::max(e, f.emin) - f.precision + 1;
}

// k with 2^k = Harrison's ulp of m = |x| (see the header): Goldberg's, but
// half of it at a power of two above the subnormals, where the closest
// straddling pair is the number itself and its lower neighbour. For
// m <= y, harrison(m) <= harrison(y)'s lower values: harrison(lo) bounds the
// ulp below over [lo, hi], goldberg(hi) above.
long ulp_exponent(const Real& magnitude, const BinaryFormat& f) {
  const long k = goldberg_ulp_exponent(magnitude, f);
  if (mpfr_zero_p(magnitude.backend().data())) return k;
  const long e = mpfr_get_exp(magnitude.backend().data()) - 1;
  const bool power = mpfr_cmp_ui_2exp(magnitude.backend().data(), 1, e) == 0;
  return power && e > f.emin ? k - 1 : k;
}

// The distances from a finite format number xhat to its neighbours below
// and above, as exponents of two (with the exponent unbounded above, so the
// largest finite number's upper neighbour is 2^(emax + 1)).
struct Spacing {
  long below, above;
};
Spacing spacing(const Real& xhat, const BinaryFormat& f) {
  const auto* p = xhat.backend().data();
  if (mpfr_zero_p(p)) return {f.emin - f.precision + 1, f.emin - f.precision + 1};
  const long e = mpfr_get_exp(p) - 1;
  const long away = std::max(e, f.emin) - f.precision + 1;
  // A power of two above the subnormals: the numbers below it are twice as dense.
  const bool power = mpfr_cmp_ui_2exp(p, 1, e) == 0 || mpfr_cmp_si_2exp(p, -1, e) == 0;
  const long toward = power && e > f.emin ? away - 1 : away;
  return mpfr_sgn(p) > 0 ? Spacing{toward, away} : Spacing{away, toward};
}

std::string format_limit(const BinaryFormat& f) { return "2^" + std::to_string(f.emax + 1); }

// ---- exact decisions for an enclosure that is a point ----

// A GMP rational, cleared on scope exit.
struct Rational {
  mpq_t q;
  Rational() { mpq_init(q); }
  ~Rational() { mpq_clear(q); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
};

void set_decimal(Rational& r, const ExactDecimal& d) {
  mpq_set_str(r.q, d.rational_string().c_str(), 10);
  mpq_canonicalize(r.q);
}
void set_power_of_ten(Rational& r, long k) {
  mpz_ui_pow_ui(mpq_numref(r.q), 10, static_cast<unsigned long>(std::labs(k)));
  mpz_set_ui(mpq_denref(r.q), 1);
  if (k < 0) mpq_inv(r.q, r.q);
}
void set_power_of_two(Rational& r, long k) {
  mpq_set_ui(r.q, 1, 1);
  if (k >= 0) mpq_mul_2exp(r.q, r.q, static_cast<mp_bitcnt_t>(k));
  else mpq_div_2exp(r.q, r.q, static_cast<mp_bitcnt_t>(-k));
}
// floor(log10 m) for a rational m > 0 (`estimate` a guess).
long decade_exact(const mpq_t m, long estimate) {
  Rational p;
  long k = estimate;
  for (;;) {
    set_power_of_ten(p, k);
    if (mpq_cmp(p.q, m) > 0) { --k; continue; }
    set_power_of_ten(p, k + 1);
    if (mpq_cmp(p.q, m) <= 0) { ++k; continue; }
    return k;
  }
}

Decision binary_point(const Real& x, const ExactDecimal& theirs, const Tolerance& t, const Real& xhat,
                      const BinaryFormat& f) {
  Rational X, H, D, E, bound;
  mpfr_get_q(X.q, x.backend().data());
  mpfr_get_q(H.q, xhat.backend().data());
  mpq_sub(D.q, X.q, H.q);  // x - xhat
  mpq_abs(E.q, D.q);
  if (t.kind == Tolerance::Kind::ulps) {
    Real magnitude = abs(x);
    set_decimal(bound, *ExactDecimal::parse(t.bound));
    Rational u;
    set_power_of_two(u, ulp_exponent(magnitude, f));
    mpq_mul(bound.q, bound.q, u.q);
    if (mpq_cmp(E.q, bound.q) <= 0) return {Verdict::pass, ""};
    return {Verdict::fail, "more than " + t.bound + " ulps of " + f.name + " from the true value"};
  }
  const Spacing s = spacing(xhat, f);
  Rational below, above;
  set_power_of_two(below, s.below);
  mpq_neg(below.q, below.q);
  set_power_of_two(above, s.above);
  (void)theirs;
  if (mpq_cmp(D.q, below.q) > 0 && mpq_cmp(D.q, above.q) < 0) return {Verdict::pass, ""};
  return {Verdict::fail, std::string("not one of the two ") + f.name + " numbers that bracket the true value"};
}

// The decimal tolerances at a point x, exactly.
Decision decimal_point(const Real& x, const ExactDecimal& theirs, const Tolerance& t) {
  Rational X, V, E;
  mpfr_get_q(X.q, x.backend().data());
  set_decimal(V, theirs);
  mpq_sub(E.q, V.q, X.q);
  mpq_abs(E.q, E.q);
  if (mpq_sgn(E.q) == 0) return {Verdict::pass, ""};  // exactly the true value
  const bool x_is_zero = mpq_sgn(X.q) == 0;
  Rational magnitude;
  mpq_abs(magnitude.q, X.q);
  const long decade = x_is_zero ? 0 : decade_exact(magnitude.q, decade_estimate(abs(x)));
  Rational limit;
  switch (t.kind) {
    case Tolerance::Kind::faithful: {
      if (theirs.is_zero()) return {Verdict::fail, "wrong sign: 0 supplied, the reference is not 0"};
      if (x_is_zero) return {Verdict::fail, "wrong sign: the reference is 0"};
      if ((mpq_sgn(X.q) > 0) != !theirs.negative()) return {Verdict::fail, "wrong sign"};
      const long p = theirs.significant_digits();
      const long unit = std::min(theirs.leading_exponent() - p + 1, decade - p + 1);
      set_power_of_ten(limit, unit);
      if (mpq_cmp(E.q, limit.q) < 0) return {Verdict::pass, ""};
      return {Verdict::fail, "not within one unit of the last digit supplied (" + power_string(unit) +
                                 "; the reference is exact and the error is " +
                                 (mpq_equal(E.q, limit.q) ? "exactly one unit)" : "more)")};
    }
    case Tolerance::Kind::digits: {
      if (x_is_zero) return {Verdict::fail, "the reference is 0: no significant digits; use --abs-tol"};
      set_power_of_ten(limit, decade - t.digits + 1);
      mpq_div_2exp(limit.q, limit.q, 1);
      if (mpq_cmp(E.q, limit.q) <= 0) return {Verdict::pass, ""};
      return {Verdict::fail, "fewer than " + std::to_string(t.digits) + " correct digits"};
    }
    case Tolerance::Kind::relative: {
      if (x_is_zero) return {Verdict::fail, "the reference is 0: no relative error; use --abs-tol"};
      set_decimal(limit, *ExactDecimal::parse(t.bound));
      mpq_mul(limit.q, limit.q, magnitude.q);
      if (mpq_cmp(E.q, limit.q) <= 0) return {Verdict::pass, ""};
      return {Verdict::fail, "relative error > " + t.bound};
    }
    case Tolerance::Kind::absolute: {
      set_decimal(limit, *ExactDecimal::parse(t.bound));
      if (mpq_cmp(E.q, limit.q) <= 0) return {Verdict::pass, ""};
      return {Verdict::fail, "absolute error > " + t.bound};
    }
    default: break;
  }
  return {};
}

// --ulps and the faithful binary modes over an enclosure.
Decision decide_binary(const Interval& x, const ExactDecimal& theirs, const Tolerance& t, const Real& xhat) {
  const BinaryFormat& f = binary_format(t.format_bits);
  if (mpfr_inf_p(xhat.backend().data()))
    return {Verdict::fail, std::string("the value is beyond the ") + f.name + " range: it reads as infinity"};
  const Interval magnitude = abs(x);
  if (beyond_range(lower(magnitude), f))
    return {Verdict::fail, std::string("the true value is beyond the ") + f.name + " range (at least " +
                               format_limit(f) + "): not representable"};
  if (beyond_range(upper(magnitude), f)) return {};
  if (lower(x) == upper(x)) return binary_point(lower(x), theirs, t, xhat, f);
  const Interval d = x - point(xhat);  // true value minus theirs
  if (t.kind == Tolerance::Kind::ulps) {
    const Interval error = abs(d);
    Real low = lower(error), high = upper(error);
    mpfr_mul_2si(low.backend().data(), low.backend().data(), -goldberg_ulp_exponent(upper(magnitude), f), MPFR_RNDD);
    mpfr_mul_2si(high.backend().data(), high.backend().data(), -ulp_exponent(lower(magnitude), f), MPFR_RNDU);
    const Interval bound = ExactDecimal::parse(t.bound)->to_interval();
    if (high <= lower(bound)) return {Verdict::pass, ""};
    if (low > upper(bound))
      return {Verdict::fail, "more than " + t.bound + " ulps of " + f.name + " from the true value"};
    return {};
  }
  const Spacing s = spacing(xhat, f);
  const Real below = -power_of_two(s.below), above = power_of_two(s.above);
  if (lower(d) > below && upper(d) < above) return {Verdict::pass, ""};
  if (upper(d) <= below || lower(d) >= above)
    return {Verdict::fail, std::string("not one of the two ") + f.name + " numbers that bracket the true value"};
  return {};
}

}  // namespace

Decision decide(const Interval& x, const ExactDecimal& theirs, const Tolerance& tolerance, const Precision& precision) {
  const PrecisionScope scope(precision);
  const mpfr_prec_t bits = static_cast<mpfr_prec_t>(precision.bits());
  const Decision undecided{};
  if (!mpfr_number_p(lower(x).backend().data()) || !mpfr_number_p(upper(x).backend().data())) return undecided;
  if (tolerance.binary())
    return decide_binary(x, theirs, tolerance, read_in_format(theirs, binary_format(tolerance.format_bits)));
  if (lower(x) == upper(x)) return decimal_point(lower(x), theirs, tolerance);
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
    default: break;
  }
  return undecided;
}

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
    case Tolerance::Kind::ulps:
    case Tolerance::Kind::faithful_binary: {
      // The format's digits, and those of a bound finer than one ulp.
      const long format_digits = binary_format(tolerance.format_bits).precision == 53 ? 17 : 9;
      const auto bound = tolerance.kind == Tolerance::Kind::ulps ? ExactDecimal::parse(tolerance.bound) : std::nullopt;
      const long finer = bound && !bound->is_zero() ? std::max(0L, -bound->leading_exponent()) : 0;
      return format_digits + finer + 1;
    }
  }
  return supplied;
}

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

std::string UlpFigures::text(const BinaryFormat& format) const {
  if (!known) return "-";
  if (!representable) return std::string("not representable in ") + format.name;
  if (value_overflows) return std::string("infinite (the value is beyond the ") + format.name + " range)";
  if (ulps.empty()) return "-";
  return ulps;
}

UlpFigures ulp_figures(const Interval& x, const ExactDecimal& theirs, const BinaryFormat& format) {
  UlpFigures out;
  if (!mpfr_number_p(lower(x).backend().data()) || !mpfr_number_p(upper(x).backend().data())) return out;
  out.known = true;
  const int bits = format.precision == 53 ? 64 : 32;
  Tolerance correctly{Tolerance::Kind::ulps, 0, "0.5", bits};
  Tolerance faithful{Tolerance::Kind::faithful_binary, 0, "", bits};
  const Interval magnitude = abs(x);
  const Real xhat = read_in_format(theirs, format);
  if (beyond_range(lower(magnitude), format)) {
    out.representable = false;
    out.correctly_rounded = out.faithful = false;
    return out;
  }
  if (mpfr_inf_p(xhat.backend().data())) {
    out.value_overflows = true;
    if (!beyond_range(upper(magnitude), format)) out.correctly_rounded = out.faithful = false;
    return out;
  }
  if (beyond_range(upper(magnitude), format)) return out;  // straddles the edge: nothing decided
  // |x - xhat| / ulp(x): the ulp bounded below at the lower end of |x|, above at the upper end.
  const Interval error = abs(x - point(xhat));
  Real low = lower(error), high = upper(error);
  mpfr_mul_2si(low.backend().data(), low.backend().data(), -goldberg_ulp_exponent(upper(magnitude), format), MPFR_RNDD);
  mpfr_mul_2si(high.backend().data(), high.backend().data(), -ulp_exponent(lower(magnitude), format), MPFR_RNDU);
  out.ulps = upper_string(from_bounds(low, high), 3);
  if (const auto d = decide_binary(x, theirs, correctly, xhat).verdict) out.correctly_rounded = *d == Verdict::pass;
  if (const auto d = decide_binary(x, theirs, faithful, xhat).verdict) out.faithful = *d == Verdict::pass;
  return out;
}

}  // namespace qwell
