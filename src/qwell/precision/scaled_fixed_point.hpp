// Fixed-point numbers for the Cauchy products of scaled Taylor series.
//
// A number is m 2^(-F), F = 64 n - 6, in n limbs (|m| < 2^(64 n - 2): values
// below 16 in size), sign and magnitude, on GMP's mpn layer. A sum of products sum a_i b_j is accumulated
// without rounding, each product short by the limbs that cannot reach 2^(-F) (add_product), and rounded
// once, to the nearest multiple of 2^(-F), when it is stored. Meant for series scaled
// so that their coefficients are at most of order one (c_k lambda^k with
// lambda below the radius of convergence): there an absolute error of
// 2^(-F) per coefficient is worth a relative one of the same size in
// floating point, and no product needs its exponent aligned -- the whole
// saving over MPFR, whose additions align and round every term.
//
// Guaranteed: set and store_sum report an overflow (|value| >= 16) instead of
// wrapping; every stored value is the accumulated sum rounded to nearest (ties
// away), with the divisions and shifts applied to it; the accumulated sum is
// within (terms) 2^(64 drop - F + kHeadroom + 2) of the exact one (add_product).
#pragma once

#include <gmp.h>
#include <mpfr.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace qwell {

class ScaledFixedPoint {
 public:
  // `count` numbers with at least `fraction_bits` fraction bits each, all zero.
  void resize(int count, long fraction_bits) {
    n_ = static_cast<int>((fraction_bits + kHeadroom + 63) / 64);
    F_ = 64L * n_ - kHeadroom;
    magnitude_.assign(static_cast<std::size_t>(count) * static_cast<std::size_t>(n_), 0);
    negative_.assign(static_cast<std::size_t>(count), false);
    size_.assign(static_cast<std::size_t>(count), 0);
    const auto width = static_cast<std::size_t>(2 * n_ + 1);
    positive_sum_.assign(width, 0);
    negative_sum_.assign(width, 0);
    product_.assign(width, 0);
    result_.assign(width, 0);
    shifted_.assign(static_cast<std::size_t>(n_ + 2), 0);
  }

  // x[i] = v 2^exponent rounded to the fixed point; false when it does not fit.
  // `scratch` has at least v's precision (the scaling is then exact).
  bool set(int i, mpfr_srcptr v, long exponent, mpfr_ptr scratch, mpz_ptr integer) {
    mpfr_mul_2si(scratch, v, exponent + F_, MPFR_RNDN);  // exact
    mpfr_get_z(integer, scratch, MPFR_RNDN);
    const std::size_t size = mpz_size(integer);
    if (mpz_sgn(integer) != 0 && mpz_sizeinbase(integer, 2) > static_cast<std::size_t>(64 * n_ - 2)) return false;
    mp_limb_t* x = limbs(i);
    for (int j = 0; j < n_; ++j) x[j] = static_cast<std::size_t>(j) < size ? mpz_getlimbn(integer, j) : 0;
    negative_[static_cast<std::size_t>(i)] = mpz_sgn(integer) < 0;
    size_[static_cast<std::size_t>(i)] = static_cast<int>(size);
    return true;
  }

  // out = x[i] 2^exponent, rounded to out's precision.
  void get(int i, mpfr_ptr out, long exponent) const {
    mpz_t view;
    mpz_roinit_n(view, limbs(i), n_);
    mpfr_set_z_2exp(out, view, exponent - F_, MPFR_RNDN);
    if (negative_[static_cast<std::size_t>(i)]) mpfr_neg(out, out, MPFR_RNDN);
  }

  // The accumulator, 2 n + 1 limbs in units of 2^(-2 F).
  void clear_sum() {
    for (auto& l : positive_sum_) l = 0;
    for (auto& l : negative_sum_) l = 0;
  }
  // Products to an absolute accuracy, skipping the numbers' high zero limbs: of x_i (s_i limbs up to
  // its highest nonzero one) only the limbs from n + drop - s_j up enter x_i x_j, and likewise for x_j,
  // so that each left-out part times the other factor is below 2^(64 (n + drop) - 2 F) = 2^(64 drop - F + kHeadroom): an error below
  // 2^(64 drop - F + kHeadroom + 2) per product (drop = 0 included: the sums are no longer exact, their
  // error lies 40 - kHeadroom - 2 - log2(terms) bits below the run's precision). A scaled series'
  // coefficients fall like (lambda / rho)^k: at high order most of their limbs are left out.
  void drop_low_limbs(int drop_limbs) { drop_ = drop_limbs < n_ ? drop_limbs : n_; }
  void add_product(int i, int j) {  // sum += x_i x_j
    const int si = size_[static_cast<std::size_t>(i)], sj = size_[static_cast<std::size_t>(j)];
    const int di = std::max(0, n_ + drop_ - sj), dj = std::max(0, n_ + drop_ - si);
    int na = si - di, nb = sj - dj;
    if (na <= 0 || nb <= 0) return;
    const mp_limb_t* a = limbs(i) + di;
    const mp_limb_t* b = limbs(j) + dj;
    if (na < nb) {
      std::swap(a, b);
      std::swap(na, nb);
    }
    mpn_mul(product_.data(), a, na, b, nb);
    std::vector<mp_limb_t>& sum = negative_[static_cast<std::size_t>(i)] != negative_[static_cast<std::size_t>(j)] ? negative_sum_ : positive_sum_;
    const int offset = di + dj;
    mpn_add(sum.data() + offset, sum.data() + offset, 2 * n_ + 1 - offset, product_.data(), na + nb);
  }
  void add_square(int i) {  // sum += x_i^2
    const int si = size_[static_cast<std::size_t>(i)];
    const int di = std::max(0, n_ + drop_ - si);
    const int na = si - di;
    if (na <= 0) return;
    mpn_sqr(product_.data(), limbs(i) + di, na);
    mpn_add(positive_sum_.data() + 2 * di, positive_sum_.data() + 2 * di, 2 * n_ + 1 - 2 * di, product_.data(), 2 * na);
  }
  void add_value(int i) {  // sum += x_i: m 2^F, F = 64 (n - 1) + (64 - kHeadroom)
    std::vector<mp_limb_t>& sum = negative_[static_cast<std::size_t>(i)] ? negative_sum_ : positive_sum_;
    shifted_[static_cast<std::size_t>(n_)] = mpn_lshift(shifted_.data(), limbs(i), n_, 64 - kHeadroom);
    mpn_add(sum.data() + n_ - 1, sum.data() + n_ - 1, n_ + 2, shifted_.data(), n_ + 1);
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
    // Round to the fixed point: bits F and up, nearest by bit F - 1.
    mpn_rshift(shifted_.data(), result_.data() + n_ - 1, n_ + 2, 64 - kHeadroom);
    if (shifted_[static_cast<std::size_t>(n_)] != 0 || shifted_[static_cast<std::size_t>(n_ + 1)] != 0) return false;
    mp_limb_t* x = limbs(target);
    for (int j = 0; j < n_; ++j) x[j] = shifted_[static_cast<std::size_t>(j)];
    if ((result_[static_cast<std::size_t>(n_ - 1)] >> (63 - kHeadroom)) & 1) mpn_add_1(x, x, n_, 1);
    if (x[n_ - 1] >> 62) return false;
    negative_[static_cast<std::size_t>(target)] = negative;
    size_[static_cast<std::size_t>(target)] = static_cast<int>(significant_limbs(x, n_));
    return true;
  }

 private:
  mp_limb_t* limbs(int i) { return magnitude_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(n_); }
  const mp_limb_t* limbs(int i) const {
    return magnitude_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(n_);
  }

  static mp_size_t significant_limbs(const mp_limb_t* x, int n) {  // limbs below the highest nonzero one
    while (n > 0 && x[n - 1] == 0) --n;
    return n;
  }

  static constexpr int kHeadroom = 6;  // bits above the unit in the top limb
  int n_ = 1;
  long F_ = 64 - kHeadroom;
  std::vector<mp_limb_t> magnitude_;
  std::vector<bool> negative_;
  std::vector<int> size_;  // limbs up to the highest nonzero one (0 for zero)
  int drop_ = 0;
  std::vector<mp_limb_t> positive_sum_, negative_sum_, product_, result_, shifted_;
};

}  // namespace qwell
