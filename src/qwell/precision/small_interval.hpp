// SmallInterval: an MPFI interval of at most 256 bits whose endpoints' limbs
// live inside the object (MPFR's custom interface), so that arithmetic on it,
// temporaries included, never touches the heap. For hot loops at a few
// machine words of precision (the first pass of `qwell check`), where
// Boost's Interval would allocate every intermediate.
//
// Every operation is the MPFI call on the same operands, rounded outward, so
// an expression computes exactly the bits the same sequence of MPFI calls on
// preallocated mpfi_t numbers would. The result of a binary operation carries
// the larger of the operands' precisions; the precision of a value is chosen
// when it is made and never changes.
#pragma once

#include <algorithm>
#include <stdexcept>

#include "qwell/precision/types.hpp"

namespace qwell {

class SmallInterval {
 public:
  static constexpr mpfr_prec_t max_precision = 256;

  // [0, 0] at p bits (p <= max_precision).
  explicit SmallInterval(mpfr_prec_t p) { init(p); }
  // x rounded outward to p bits.
  SmallInterval(const Interval& x, mpfr_prec_t p) {
    init(p);
    mpfi_set(v_, x.backend().data());
  }
  SmallInterval(const SmallInterval& o) {
    init(o.precision());
    mpfi_set(v_, o.v_);
  }
  SmallInterval& operator=(const SmallInterval& o) {
    if (this != &o) {
      if (o.precision() != precision()) init(o.precision());
      mpfi_set(v_, o.v_);
    }
    return *this;
  }
  ~SmallInterval() = default;  // nothing allocated

  // The point x, exactly (p >= 53).
  static SmallInterval point(double x, mpfr_prec_t p) {
    SmallInterval out(p);
    mpfi_set_d(out.v_, x);
    return out;
  }
  // The point mid(x) at x's precision.
  static SmallInterval midpoint_of(const SmallInterval& x) {
    SmallInterval out(x.precision());
    mpfi_mid(&out.v_->left, x.v_);
    mpfr_set(&out.v_->right, &out.v_->left, MPFR_RNDU);  // exact: same precision
    return out;
  }
  // [x (1 - 2^k), x (1 + 2^k)] for a point x > 0: the ends move by x 2^k
  // rounded up, and round outward.
  SmallInterval widened_relative(long k) const {
    SmallInterval out(*this);
    mpfr_t radius;
    mp_limb_t limbs[kLimbs];
    custom(radius, limbs, precision());
    mpfr_mul_2si(radius, &v_->left, k, MPFR_RNDU);
    mpfi_increase(out.v_, radius);
    return out;
  }

  mpfr_prec_t precision() const { return mpfr_get_prec(&v_->left); }
  // The same interval as an Interval, exactly, at this precision.
  Interval to_interval() const {
    Interval out;
    mpfi_set_prec(out.backend().data(), precision());
    mpfi_set(out.backend().data(), v_);
    return out;
  }
  double to_double() const { return mpfi_get_d(v_); }  // the midpoint, for seeds only

  // Signs and order of the ends, as the proofs use them.
  int lower_sign() const { return mpfr_sgn(&v_->left); }
  int upper_sign() const { return mpfr_sgn(&v_->right); }
  bool upper_is_zero() const { return mpfr_zero_p(&v_->right) != 0; }
  bool contains_zero() const { return lower_sign() <= 0 && upper_sign() >= 0; }
  bool is_empty() const { return mpfi_is_empty(v_) != 0; }
  // Every point of a below every point of b.
  friend bool certainly_below(const SmallInterval& a, const SmallInterval& b) {
    return mpfr_cmp(&a.v_->right, &b.v_->left) < 0;
  }
  friend bool certainly_below(const SmallInterval& a, unsigned long b) { return mpfr_cmp_ui(&a.v_->right, b) < 0; }
  friend bool certainly_above(const SmallInterval& a, unsigned long b) { return mpfr_cmp_ui(&a.v_->left, b) > 0; }
  // inner in the interior of outer.
  friend bool strictly_inside(const SmallInterval& inner, const SmallInterval& outer) {
    return mpfr_cmp(&inner.v_->left, &outer.v_->left) > 0 && mpfr_cmp(&inner.v_->right, &outer.v_->right) < 0;
  }
  // The width, rounded up at this precision, as a double (rounded up) and
  // whether it is within 2^ulps units of the last bit of the upper end.
  double width_upper() const {
    WidthEnd w(*this);
    return mpfr_get_d(w.value, MPFR_RNDU);
  }
  bool within_ulps_of_upper(long log2_ulps) const {
    WidthEnd w(*this);
    return mpfr_zero_p(w.value) ||
           mpfr_get_exp(w.value) < mpfr_get_exp(&v_->right) + log2_ulps - static_cast<long>(precision());
  }

  friend SmallInterval operator+(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()));
    mpfi_add(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator-(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()));
    mpfi_sub(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator*(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()));
    mpfi_mul(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator/(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()));
    mpfi_div(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator*(long k, const SmallInterval& a) {
    SmallInterval out(a.precision());
    mpfi_mul_si(out.v_, a.v_, k);
    return out;
  }
  friend SmallInterval operator/(const SmallInterval& a, long k) {
    SmallInterval out(a.precision());
    mpfi_div_si(out.v_, a.v_, k);
    return out;
  }
  friend SmallInterval operator-(const SmallInterval& a) {
    SmallInterval out(a.precision());
    mpfi_neg(out.v_, a.v_);
    return out;
  }
  friend SmallInterval sqr(const SmallInterval& a) {
    SmallInterval out(a.precision());
    mpfi_sqr(out.v_, a.v_);
    return out;
  }
  friend SmallInterval intersect(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()));
    mpfi_intersect(out.v_, a.v_, b.v_);
    return out;
  }

 private:
  static constexpr int kLimbs = static_cast<int>((max_precision + GMP_NUMB_BITS - 1) / GMP_NUMB_BITS);

  static void custom(mpfr_ptr x, mp_limb_t* limbs, mpfr_prec_t p) {
    mpfr_custom_init(limbs, p);
    mpfr_custom_init_set(x, MPFR_ZERO_KIND, 0, p, limbs);
  }
  void init(mpfr_prec_t p) {
    if (p < MPFR_PREC_MIN || p > max_precision) throw std::logic_error("SmallInterval: precision out of range");
    custom(&v_->left, limbs_[0], p);
    custom(&v_->right, limbs_[1], p);
  }
  struct WidthEnd {  // diam_abs of x, rounded up, at x's precision
    mpfr_t value;
    mp_limb_t limbs[kLimbs];
    explicit WidthEnd(const SmallInterval& x) {
      custom(value, limbs, x.precision());
      mpfi_diam_abs(value, x.v_);
    }
  };

  mpfi_t v_;
  mp_limb_t limbs_[2][kLimbs];
};

}  // namespace qwell
