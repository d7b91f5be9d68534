// Fixed-point numbers for the Cauchy products of scaled Taylor series.
//
// A number is m 2^(-64 L): L fraction limbs and one integer limb, sign and
// magnitude, on GMP's mpn layer. A sum of products sum a_i b_j is accumulated
// exactly (every product in full, no rounding) and rounded once, to the
// nearest multiple of 2^(-64 L), when it is stored. Meant for series scaled
// so that their coefficients are at most of order one (c_k lambda^k with
// lambda below the radius of convergence): there an absolute error of
// 2^(-64 L) per coefficient is worth a relative one of the same size in
// floating point, and no product needs its exponent aligned -- the whole
// saving over MPFR, whose additions align and round every term.
//
// Guaranteed: store_* reports an overflow (|value| >= 2^62) instead of
// wrapping; every stored value is the exact result rounded to nearest (ties
// away), with the divisions and shifts applied to the exact sum.
#pragma once

#include <gmp.h>
#include <mpfr.h>

#include <cstddef>
#include <vector>

namespace qwell {

class ScaledFixedPoint {
 public:
  // `count` numbers with `fraction_limbs` fraction limbs each, all zero.
  void resize(int count, int fraction_limbs) {
    L_ = fraction_limbs;
    n_ = L_ + 1;
    magnitude_.assign(static_cast<std::size_t>(count) * static_cast<std::size_t>(n_), 0);
    negative_.assign(static_cast<std::size_t>(count), false);
    const auto width = static_cast<std::size_t>(2 * n_ + 1);
    positive_sum_.assign(width, 0);
    negative_sum_.assign(width, 0);
    product_.assign(width, 0);
    result_.assign(width, 0);
  }

  // x[i] = v 2^exponent rounded to the fixed point; false when it does not fit.
  // `scratch` has at least v's precision (the scaling is then exact).
  bool set(int i, mpfr_srcptr v, long exponent, mpfr_ptr scratch, mpz_ptr integer) {
    mpfr_mul_2si(scratch, v, exponent + 64L * L_, MPFR_RNDN);  // exact
    mpfr_get_z(integer, scratch, MPFR_RNDN);
    const std::size_t size = mpz_size(integer);
    if (size > static_cast<std::size_t>(n_) || (size == static_cast<std::size_t>(n_) && mpz_getlimbn(integer, n_ - 1) >> 62))
      return false;
    mp_limb_t* x = limbs(i);
    for (int j = 0; j < n_; ++j) x[j] = static_cast<std::size_t>(j) < size ? mpz_getlimbn(integer, j) : 0;
    negative_[static_cast<std::size_t>(i)] = mpz_sgn(integer) < 0;
    return true;
  }

  // out = x[i] 2^exponent, rounded to out's precision.
  void get(int i, mpfr_ptr out, long exponent) const {
    mpz_t view;
    mpz_roinit_n(view, limbs(i), n_);
    mpfr_set_z_2exp(out, view, exponent - 64L * L_, MPFR_RNDN);
    if (negative_[static_cast<std::size_t>(i)]) mpfr_neg(out, out, MPFR_RNDN);
  }

  // The exact accumulator, in units of 2^(-128 L).
  void clear_sum() {
    for (auto& l : positive_sum_) l = 0;
    for (auto& l : negative_sum_) l = 0;
  }
  void add_product(int i, int j) {  // sum += x_i x_j
    mpn_mul_n(product_.data(), limbs(i), limbs(j), n_);
    std::vector<mp_limb_t>& sum = negative_[static_cast<std::size_t>(i)] != negative_[static_cast<std::size_t>(j)] ? negative_sum_ : positive_sum_;
    sum[static_cast<std::size_t>(2 * n_)] += mpn_add_n(sum.data(), sum.data(), product_.data(), 2 * n_);
  }
  void add_square(int i) {  // sum += x_i^2
    mpn_sqr(product_.data(), limbs(i), n_);
    positive_sum_[static_cast<std::size_t>(2 * n_)] +=
        mpn_add_n(positive_sum_.data(), positive_sum_.data(), product_.data(), 2 * n_);
  }
  void add_value(int i) {  // sum += x_i
    std::vector<mp_limb_t>& sum = negative_[static_cast<std::size_t>(i)] ? negative_sum_ : positive_sum_;
    mpn_add(sum.data() + L_, sum.data() + L_, 2 * n_ + 1 - L_, limbs(i), n_);
  }
  void shift_sum(unsigned bits) {  // sum *= 2^bits, bits in [1, 63]
    mpn_lshift(positive_sum_.data(), positive_sum_.data(), 2 * n_ + 1, bits);
    mpn_lshift(negative_sum_.data(), negative_sum_.data(), 2 * n_ + 1, bits);
  }
  void negate_sum() { positive_sum_.swap(negative_sum_); }

  // x[target] = (sum 2^-shift) / divisor, rounded once; false on overflow.
  // shift in [0, 63], divisor >= 1.
  bool store_sum(int target, unsigned shift = 0, mp_limb_t divisor = 1) {
    const auto width = static_cast<mp_size_t>(2 * n_ + 1);
    bool negative = false;
    if (mpn_cmp(positive_sum_.data(), negative_sum_.data(), width) >= 0) {
      mpn_sub_n(result_.data(), positive_sum_.data(), negative_sum_.data(), width);
    } else {
      mpn_sub_n(result_.data(), negative_sum_.data(), positive_sum_.data(), width);
      negative = true;
    }
    if (shift > 0) mpn_rshift(result_.data(), result_.data(), width, shift);
    if (divisor > 1) mpn_divrem_1(result_.data(), 0, result_.data(), width, divisor);
    // Round to the fixed point: keep limbs [L, L + n), nearest by the next bit.
    if (result_[static_cast<std::size_t>(L_ + n_)] != 0 || result_[static_cast<std::size_t>(2 * n_)] != 0) return false;
    mp_limb_t* x = limbs(target);
    for (int j = 0; j < n_; ++j) x[j] = result_[static_cast<std::size_t>(L_ + j)];
    if (result_[static_cast<std::size_t>(L_ - 1)] >> 63) mpn_add_1(x, x, n_, 1);
    if (x[n_ - 1] >> 62) return false;
    negative_[static_cast<std::size_t>(target)] = negative;
    return true;
  }

 private:
  mp_limb_t* limbs(int i) { return magnitude_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(n_); }
  const mp_limb_t* limbs(int i) const {
    return magnitude_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(n_);
  }

  int L_ = 0, n_ = 1;
  std::vector<mp_limb_t> magnitude_;
  std::vector<bool> negative_;
  std::vector<mp_limb_t> positive_sum_, negative_sum_, product_, result_;
};

}  // namespace qwell
