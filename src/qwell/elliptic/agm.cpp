#include "qwell/elliptic/agm.hpp"

#include <stdexcept>

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {
bool strictly_positive(const Interval& x) { return mpfr_sgn(&x.backend().data()->left) > 0; }
}  // namespace

Interval agm(const Interval& a, const Interval& b) {
  if (!strictly_positive(a) || !strictly_positive(b)) throw std::domain_error("agm: arguments must be positive");
  Interval out;
  const mpfr_prec_t p = mpfi_get_prec(out.backend().data());
  const auto* av = a.backend().data();
  const auto* bv = b.backend().data();
  mpfr_t ma, mb, m, ra, rb, top, la, lb, rad, ulp, lo, hi;
  mpfr_inits2(p, ma, mb, m, lo, hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_inits2(64, ra, rb, top, la, lb, rad, ulp, static_cast<mpfr_ptr>(nullptr));
  mpfi_mid(ma, av);
  mpfi_mid(mb, bv);
  mpfr_agm(m, ma, mb, MPFR_RNDN);
  // Radii of the inputs around their midpoints.
  mpfr_t d;
  mpfr_init2(d, p);
  mpfr_sub(d, &av->right, ma, MPFR_RNDU);
  mpfr_set(ra, d, MPFR_RNDU);
  mpfr_sub(d, ma, &av->left, MPFR_RNDU);
  if (mpfr_cmp(d, ra) > 0) mpfr_set(ra, d, MPFR_RNDU);
  mpfr_sub(d, &bv->right, mb, MPFR_RNDU);
  mpfr_set(rb, d, MPFR_RNDU);
  mpfr_sub(d, mb, &bv->left, MPFR_RNDU);
  if (mpfr_cmp(d, rb) > 0) mpfr_set(rb, d, MPFR_RNDU);
  // Lipschitz constants max(a,b)/a and max(a,b)/b over the box, rounded up.
  mpfr_max(top, &av->right, &bv->right, MPFR_RNDU);
  mpfr_div(la, top, &av->left, MPFR_RNDU);
  mpfr_div(lb, top, &bv->left, MPFR_RNDU);
  mpfr_mul(rad, la, ra, MPFR_RNDU);
  mpfr_mul(lb, lb, rb, MPFR_RNDU);
  mpfr_add(rad, rad, lb, MPFR_RNDU);
  mpfr_set_ui_2exp(ulp, 1, mpfr_get_exp(m) - static_cast<mpfr_exp_t>(p), MPFR_RNDU);
  mpfr_add(rad, rad, ulp, MPFR_RNDU);
  mpfr_sub(lo, m, rad, MPFR_RNDD);
  mpfr_add(hi, m, rad, MPFR_RNDU);
  mpfi_interv_fr(out.backend().data(), lo, hi);
  mpfr_clears(ma, mb, m, lo, hi, ra, rb, top, la, lb, rad, ulp, d, static_cast<mpfr_ptr>(nullptr));
  return out;
}

Interval agm_bracket(const Interval& a, const Interval& b) {
  if (!strictly_positive(a) || !strictly_positive(b)) throw std::domain_error("agm: arguments must be positive");
  Interval x = a, y = b;
  Interval enclosure = boost::multiprecision::hull(x, y);
  Real previous_width = boost::multiprecision::width(enclosure);
  // Quadratic convergence: the width stops shrinking after about log2(bits)
  // steps; the cap only guards against a pathological input.
  for (int i = 0; i < 200; ++i) {
    Interval next_x = (x + y) / 2;
    Interval next_y = sqrt(x * y);
    x = next_x;
    y = next_y;
    Interval h = boost::multiprecision::hull(x, y);
    Real w = boost::multiprecision::width(h);
    enclosure = boost::multiprecision::intersect(enclosure, h);
    if (!(w < previous_width)) break;
    previous_width = w;
  }
  return enclosure;
}

}  // namespace qwell
