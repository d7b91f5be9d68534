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
#include <optional>
#include <stdexcept>

#include "qwell/precision/types.hpp"

namespace qwell {

class SmallInterval {
 public:
  static constexpr mpfr_prec_t max_precision = 256;

  // [0, 0] at p bits (MPFR_PREC_MIN <= p <= max_precision).
  explicit SmallInterval(mpfr_prec_t p) {
    if (p < MPFR_PREC_MIN || p > max_precision) throw std::logic_error("SmallInterval: precision out of range");
    init(p);
  }
  // x rounded outward to p bits.
  SmallInterval(const Interval& x, mpfr_prec_t p) : SmallInterval(p) {
    mpfi_set(v_, x.backend().data());
  }
  // Copies take the source's precision and its bits as they are (the limbs
  // copied, not re-rounded: the same value as mpfi_set at that precision).
  SmallInterval(const SmallInterval& o) { copy_from(o); }
  SmallInterval& operator=(const SmallInterval& o) {
    if (this != &o) copy_from(o);
    return *this;
  }
  ~SmallInterval() = default;  // nothing allocated

  // x itself where it has p bits (a read-only view of x's limbs, valid while
  // x is alive and unchanged; copies of it are copies), else x rounded
  // outward to p bits.
  static const SmallInterval operand(const Interval& x, mpfr_prec_t p) {
    if (mpfi_get_prec(x.backend().data()) != p) return SmallInterval(x, p);
    SmallInterval out(p);
    *out.v_ = *x.backend().data();  // the endpoints' structs, pointing at x's limbs
    return out;
  }

  // The point x, exactly (p >= 53).
  static SmallInterval point(double x, mpfr_prec_t p) {
    SmallInterval out(p);
    mpfr_set_d(&out.v_->left, x, MPFR_RNDD);  // exact
    copy_end(&out.v_->right, out.limbs_[1], &out.v_->left);
    return out;
  }
  // The point mid(x) at x's precision.
  static SmallInterval midpoint_of(const SmallInterval& x) {
    SmallInterval out(x.precision(), Unchecked{});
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
  // The width, rounded up at this precision, as a double (rounded up).
  double width_upper() const {
    WidthEnd w(*this);
    return mpfr_get_d(w.value, MPFR_RNDU);
  }
  // The same, or nothing when the width is within 2^log2_ulps units of the
  // last bit of the upper end (as narrow as this precision makes it).
  std::optional<double> width_above_ulps(long log2_ulps) const {
    WidthEnd w(*this);
    if (mpfr_zero_p(w.value) ||
        mpfr_get_exp(w.value) < mpfr_get_exp(&v_->right) + log2_ulps - static_cast<long>(precision()))
      return std::nullopt;
    return mpfr_get_d(w.value, MPFR_RNDU);
  }

  friend SmallInterval operator+(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()), Unchecked{});
    mpfi_add(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator-(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()), Unchecked{});
    mpfi_sub(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator*(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()), Unchecked{});
    mpfi_mul(out.v_, a.v_, b.v_);
    return out;
  }
  friend SmallInterval operator/(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()), Unchecked{});
    mpfi_div(out.v_, a.v_, b.v_);
    return out;
  }
  // By a small integer (the unsigned and power-of-two MPFI calls where they
  // apply: the same correctly rounded ends, for less work).
  friend SmallInterval operator*(long k, const SmallInterval& a) {
    SmallInterval out(a.precision(), Unchecked{});
    if (k >= 0)
      mpfi_mul_ui(out.v_, a.v_, static_cast<unsigned long>(k));
    else
      mpfi_mul_si(out.v_, a.v_, k);
    return out;
  }
  friend SmallInterval operator/(const SmallInterval& a, long k) {
    SmallInterval out(a.precision(), Unchecked{});
    if (k > 0 && (k & (k - 1)) == 0)
      mpfi_div_2ui(out.v_, a.v_, static_cast<unsigned long>(__builtin_ctzl(static_cast<unsigned long>(k))));
    else if (k > 0)
      mpfi_div_ui(out.v_, a.v_, static_cast<unsigned long>(k));
    else
      mpfi_div_si(out.v_, a.v_, k);
    return out;
  }
  friend SmallInterval operator-(const SmallInterval& a) {
    SmallInterval out(a.precision(), Unchecked{});
    mpfi_neg(out.v_, a.v_);
    return out;
  }
  friend SmallInterval sqr(const SmallInterval& a) {
    SmallInterval out(a.precision(), Unchecked{});
    mpfi_sqr(out.v_, a.v_);
    return out;
  }
  friend SmallInterval intersect(const SmallInterval& a, const SmallInterval& b) {
    SmallInterval out(std::max(a.precision(), b.precision()), Unchecked{});
    mpfi_intersect(out.v_, a.v_, b.v_);
    return out;
  }

 private:
  static constexpr int kLimbs = static_cast<int>((max_precision + GMP_NUMB_BITS - 1) / GMP_NUMB_BITS);

  static void custom(mpfr_ptr x, mp_limb_t* limbs, mpfr_prec_t p) {
    mpfr_custom_init(limbs, p);
    mpfr_custom_init_set(x, MPFR_ZERO_KIND, 0, p, limbs);
  }
  static void copy_end(mpfr_ptr to, mp_limb_t* limbs, mpfr_srcptr from) {
    const auto n = static_cast<int>((from->_mpfr_prec + GMP_NUMB_BITS - 1) / GMP_NUMB_BITS);
    to->_mpfr_prec = from->_mpfr_prec;
    to->_mpfr_sign = from->_mpfr_sign;
    to->_mpfr_exp = from->_mpfr_exp;
    for (int i = 0; i < n; ++i) limbs[i] = from->_mpfr_d[i];
    to->_mpfr_d = limbs;
  }
  void copy_from(const SmallInterval& o) {
    copy_end(&v_->left, limbs_[0], &o.v_->left);
    copy_end(&v_->right, limbs_[1], &o.v_->right);
  }
  struct Unchecked {};
  SmallInterval(mpfr_prec_t p, Unchecked) { init(p); }  // p from a value already made
  void init(mpfr_prec_t p) {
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
