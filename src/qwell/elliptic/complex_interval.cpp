#include "qwell/elliptic/complex_interval.hpp"

#include "qwell/precision/interval_ops.hpp"

#include <cmath>
#include <utility>

namespace qwell {

ComplexInterval operator+(const ComplexInterval& a, const ComplexInterval& b) {
  return {a.re + b.re, a.im + b.im};
}
ComplexInterval operator-(const ComplexInterval& a, const ComplexInterval& b) {
  return {a.re - b.re, a.im - b.im};
}
ComplexInterval operator*(const ComplexInterval& a, const ComplexInterval& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
ComplexInterval operator*(const Interval& a, const ComplexInterval& b) { return {a * b.re, a * b.im}; }
ComplexInterval operator/(const ComplexInterval& a, const ComplexInterval& b) {
  Interval d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
ComplexInterval operator/(const ComplexInterval& a, const Interval& b) { return {a.re / b, a.im / b}; }

namespace {

// cos and sin over the interval y, as balls: one mpfr_sin_cos at the
// midpoint, widened by the radius (both are 1-Lipschitz) plus the half ulp of
// each correctly rounded result. Interval cos and sin evaluate both ends and
// locate the extrema, four evaluations instead of one.
std::pair<Interval, Interval> cos_sin_ball(const Interval& y) {
  Interval c, s;
  const mpfr_prec_t p = mpfi_get_prec(c.backend().data());
  mpfr_t m, cm, sm, rad, d, lo, hi;
  mpfr_inits2(p, m, cm, sm, d, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_init2(rad, 64);
  mpfi_mid(m, y.backend().data());
  mpfr_sin_cos(sm, cm, m, MPFR_RNDN);
  mpfr_sub(d, &y.backend().data()->right, m, MPFR_RNDU);
  mpfr_set(rad, d, MPFR_RNDU);
  mpfr_sub(d, m, &y.backend().data()->left, MPFR_RNDU);
  if (mpfr_cmp(d, rad) > 0) mpfr_set(rad, d, MPFR_RNDU);
  // |cos|, |sin| <= 1: half an ulp of either is at most 2^-p.
  mpfr_t ulp;
  mpfr_init2(ulp, 64);
  mpfr_set_ui_2exp(ulp, 1, -static_cast<mpfr_exp_t>(p), MPFR_RNDU);
  mpfr_add(rad, rad, ulp, MPFR_RNDU);
  for (auto [value, out] : {std::pair{cm, &c}, std::pair{sm, &s}}) {
    mpfr_sub(lo, value, rad, MPFR_RNDD);
    mpfr_add(hi, value, rad, MPFR_RNDU);
    mpfi_interv_fr(out->backend().data(), lo, hi);
  }
  mpfr_clears(m, cm, sm, d, lo, hi, rad, ulp, static_cast<mpfr_ptr>(nullptr));
  return {c, s};
}

// cos and sin over y, reduced first by the nearest multiple k of pi/2 (in
// interval arithmetic): the nomes here have y near a multiple of pi/2, where
// a correctly rounded sin or cos of y itself is tiny and MPFR would spend
// twice the precision on relative accuracy that no caller needs.
std::pair<Interval, Interval> cos_sin(const Interval& y) {
  const double approx = mpfr_get_d(&y.backend().data()->left, MPFR_RNDN);
  if (!(std::fabs(approx) < 1e15)) return cos_sin_ball(y);
  const long k = std::lround(approx / 1.5707963267948966);
  const auto [c, s] = cos_sin_ball(y - Interval(k) * (pi_interval() / 2));
  switch (((k % 4) + 4) % 4) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

}  // namespace

ComplexInterval exp(const ComplexInterval& z) {
  Interval m = exp_ball(z.re);
  const auto [c, s] = cos_sin(z.im);
  return {m * c, m * s};
}

Interval abs(const ComplexInterval& z) { return sqrt(z.re * z.re + z.im * z.im); }

}  // namespace qwell
