#include "qwell/precision/interval_ops.hpp"
#include "qwell/precision/interval_ends.hpp"

#include "qwell/precision/certify.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace qwell {

namespace {
mpfr_prec_t prec_of(const Interval& x) { return mpfi_get_prec(x.backend().data()); }
}  // namespace

Interval point(const Real& x) {
  Interval r;
  const mpfr_prec_t p = std::max(mpfi_get_prec(r.backend().data()), mpfr_get_prec(x.backend().data()));
  mpfi_set_prec(r.backend().data(), p);
  mpfi_set_fr(r.backend().data(), x.backend().data());
  return r;
}

Interval from_bounds(const Real& lo, const Real& hi) {
  Interval r;
  mpfi_interv_fr(r.backend().data(), lo.backend().data(), hi.backend().data());
  return r;
}

Interval ball(const Real& mid, const Real& rad) {
  Interval r;
  const mpfr_prec_t p = mpfi_get_prec(r.backend().data());
  mpfr_t lo, hi;
  mpfr_init2(lo, p);
  mpfr_init2(hi, p);
  mpfr_sub(lo, mid.backend().data(), rad.backend().data(), MPFR_RNDD);
  mpfr_add(hi, mid.backend().data(), rad.backend().data(), MPFR_RNDU);
  mpfi_interv_fr(r.backend().data(), lo, hi);
  mpfr_clear(lo);
  mpfr_clear(hi);
  return r;
}

Interval rational(long p, long q) {
  if (q == 0) throw std::invalid_argument("rational: zero denominator");
  Interval r(p);
  if (q != 1) r /= Interval(q);
  return r;
}

Interval pi_interval() {
  Interval r;
  mpfi_const_pi(r.backend().data());
  return r;
}

Interval cbrt(const Interval& x) {
  Interval r;
  mpfi_cbrt(r.backend().data(), x.backend().data());
  return r;
}

Interval exp_ball(const Interval& x) {
  Interval r;
  const mpfr_prec_t p = prec_of(r);
  mpfr_t m, e, rad, sup_exp;
  mpfr_inits2(p, m, e, rad, sup_exp, static_cast<mpfr_ptr>(nullptr));
  mpfi_mid(m, x.backend().data());
  mpfr_exp(e, m, MPFR_RNDN);
  // rad = exp(sup x) * max(sup x - m, m - inf x), all rounded up.
  mpfr_t d1, d2;
  mpfr_inits2(p, d1, d2, static_cast<mpfr_ptr>(nullptr));
  mpfr_sub(d1, &x.backend().data()->right, m, MPFR_RNDU);
  mpfr_sub(d2, m, &x.backend().data()->left, MPFR_RNDU);
  mpfr_max(rad, d1, d2, MPFR_RNDU);
  mpfr_prec_round(sup_exp, 64, MPFR_RNDU);
  mpfr_exp(sup_exp, &x.backend().data()->right, MPFR_RNDU);
  mpfr_mul(rad, rad, sup_exp, MPFR_RNDU);
  // Half an ulp of the correctly rounded exp(m).
  mpfr_t ulp;
  mpfr_init2(ulp, 64);
  if (mpfr_zero_p(e) == 0) {
    mpfr_set_ui_2exp(ulp, 1, mpfr_get_exp(e) - static_cast<mpfr_exp_t>(p), MPFR_RNDU);
    mpfr_add(rad, rad, ulp, MPFR_RNDU);
  }
  mpfr_t lo, hi;
  mpfr_inits2(p, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_sub(lo, e, rad, MPFR_RNDD);
  mpfr_add(hi, e, rad, MPFR_RNDU);
  mpfi_interv_fr(r.backend().data(), lo, hi);
  mpfr_clears(m, e, rad, sup_exp, d1, d2, ulp, lo, hi, static_cast<mpfr_ptr>(nullptr));
  return r;
}

Interval gamma_of_rational(long p, long q) {
  if (p <= 0 || q <= 0 || p > q) throw std::invalid_argument("gamma_of_rational: need 0 < p/q <= 1");
  Interval r;
  const mpfr_prec_t prec = prec_of(r);
  // Gamma is decreasing on (0, 1]: bracket the argument, then round outward.
  Interval arg = rational(p, q);
  mpfr_t lo, hi;
  mpfr_inits2(prec, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_gamma(lo, &arg.backend().data()->right, MPFR_RNDD);
  mpfr_gamma(hi, &arg.backend().data()->left, MPFR_RNDU);
  mpfi_interv_fr(r.backend().data(), lo, hi);
  mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
  return r;
}

Interval cos_enclosure(const Interval& x) {
  mpfr_t w;
  mpfr_init2(w, 64);
  mpfi_diam_abs(w, x.backend().data());
  const bool undetermined = mpfr_cmp_ui(w, 3) > 0;
  mpfr_clear(w);
  if (undetermined)
    throw PrecisionTooLow("cos of an argument of binary exponent " +
                          std::to_string(mpfr_get_exp(&x.backend().data()->right)) +
                          " needs at least that many bits");
  return cos(x);
}

int certified_compare(const Interval& a, const Interval& b, const char* what) {
  if (boost::multiprecision::upper(a) < boost::multiprecision::lower(b)) return -1;
  if (boost::multiprecision::lower(a) > boost::multiprecision::upper(b)) return 1;
  throw PrecisionTooLow(std::string("cannot yet decide ") + what);
}

Interval hull(const Interval& a, const Interval& b) {
  Interval r;
  mpfi_union(r.backend().data(), a.backend().data(), b.backend().data());
  return r;
}

Interval interval_max(const Interval& x, const Interval& y) {
  using boost::multiprecision::lower;
  using boost::multiprecision::upper;
  Real lo = lower(x) > lower(y) ? lower(x) : lower(y);
  Real hi = upper(x) > upper(y) ? upper(x) : upper(y);
  return from_bounds(lo, hi);
}

bool overlaps(const Interval& a, const Interval& b) {
  return boost::multiprecision::overlap(a, b);
}

Real midpoint(const Interval& x) {
  Real m;
  mpfr_set_prec(m.backend().data(), prec_of(x));
  mpfi_mid(m.backend().data(), x.backend().data());
  return m;
}

double to_double(const Interval& x) { return midpoint(x).convert_to<double>(); }

namespace {
long clamp_digits(double d, long cap) {
  if (!(d > 0)) return 0;  // also catches NaN
  return std::min(cap, static_cast<long>(std::floor(d)));
}

// log10 of a positive MPFR number, as a double, without overflow.
double log10_of(const mpfr_t x) {
  long e = 0;
  const double m = mpfr_get_d_2exp(&e, x, MPFR_RNDN);
  return std::log10(std::fabs(m)) + static_cast<double>(e) * 0.30102999566398120;
}
}  // namespace

long accurate_digits(const Interval& x, long cap) {
  if (boost::multiprecision::zero_in(x)) return 0;
  Real w = boost::multiprecision::width(x);
  if (w == 0) return cap;
  Real m = abs(midpoint(x));
  return clamp_digits(log10_of(m.backend().data()) - log10_of(w.backend().data()), cap);
}

long agreement_digits(const Real& estimate, const Interval& x, long cap) {
  return agreement_digits(point(estimate), x, cap);
}

long agreement_digits(const Interval& a, const Interval& b, long cap) {
  if (overlaps(a, b)) {
    // Indistinguishable at the resolution of the two enclosures.
    return std::min(accurate_digits(a, cap), accurate_digits(b, cap));
  }
  Real gap = boost::multiprecision::lower(a) > boost::multiprecision::upper(b)
                 ? Real(boost::multiprecision::lower(a) - boost::multiprecision::upper(b))
                 : Real(boost::multiprecision::lower(b) - boost::multiprecision::upper(a));
  Real m = abs(midpoint(b));
  if (m == 0) return 0;
  return clamp_digits(log10_of(m.backend().data()) - log10_of(gap.backend().data()), cap);
}

Real lower_end(const Interval& x) {
  Real r;
  mpfi_get_left(r.backend().data(), x.backend().data());
  return r;
}
Real upper_end(const Interval& x) {
  Real r;
  mpfi_get_right(r.backend().data(), x.backend().data());
  return r;
}
bool is_empty(const Interval& x) { return mpfi_is_empty(x.backend().data()) != 0; }
bool strictly_inside(const Interval& inner, const Interval& outer) {
  return mpfi_is_strictly_inside(inner.backend().data(), outer.backend().data()) > 0;
}
bool same_ends(const Interval& a, const Interval& b) {
  return mpfr_equal_p(&a.backend().data()->left, &b.backend().data()->left) != 0 &&
         mpfr_equal_p(&a.backend().data()->right, &b.backend().data()->right) != 0;
}

int lower_end_sign(const Interval& x) { return mpfr_sgn(&x.backend().data()->left); }

bool upper_end_is_zero(const Interval& x) { return mpfr_zero_p(&x.backend().data()->right) != 0; }

bool upper_end_above(const Interval& x, unsigned long n) { return mpfr_cmp_ui(&x.backend().data()->right, n) > 0; }

}  // namespace qwell
