// Binary floating point in a fixed number of limbs, rounded exactly as MPFR rounds.
//
// Every operation takes its rounding as a template argument: to nearest (MPFR_RNDN, the default, the
// reference runs'), down (MPFR_RNDD) or up (MPFR_RNDU), the two an interval's ends are rounded with
// (fixed_limb_interval.hpp). A directed rounding moves the magnitude away from zero exactly when the
// result is inexact and its sign is the direction's (up and positive, down and negative); an exact
// cancellation is -0 rounding down and +0 otherwise, and so is the sum of two zeros of opposite sign.
//
// A FixedLimbFloat<N> holds an MPFR number of precision p, 64 (N - 1) < p <= 64 N, in MPFR's own layout
// (N limbs, the most significant bit of the top limb set, the 64 N - p lowest bits zero, value 0.m 2^exp)
// so that reading and writing an mpfr_t of that precision copies limbs. Its multiplication and addition
// are those of mpfr_mul and mpfr_add in MPFR_RNDN: the exact product (schoolbook on 128-bit limb products)
// or the exact sum (the smaller operand aligned into one extra limb, the bits beyond jammed into its lowest
// bit, which decides every rounding as the exact tail would) rounded once to p bits, to nearest, ties to
// even; zeros signed as IEEE 754 and MPFR sign them (a product's sign is the operands' xor; an exact
// cancellation and the sum of two zeros of opposite sign are +0). Same inputs, same bits as MPFR: what the
// Taylor integrator's lower run records (its agreements and agreeing digits) does not change, it only
// costs less -- no precision field, allocation or exponent-range check per operation, the loop over
// limbs unrolled at compile time.
//
// Guaranteed for exponents in [-kExponentLimit, kExponentLimit] (far inside MPFR's default range):
// an operation whose result would leave it sets `out_of_range` (sticky), and its result is not MPFR's;
// the caller then recomputes with MPFR. NaN and infinities are not represented (the caller's series
// never has them; from_mpfr reports them as out of range).
#pragma once

#include <gmp.h>
#include <mpfr.h>

#if defined(__x86_64__)
#include <x86intrin.h>  // _addcarry_u64, _subborrow_u64: the limb sums as adc/sbb chains
#endif

#include <bit>
#include <cstdint>
#include <memory>

namespace qwell {

namespace fixed_limb_detail {
__extension__ typedef unsigned __int128 Wide;  // a 64 x 64-bit limb product (GCC and Clang on 64-bit targets)

// *out = a + b + carry, returning the carry out (a - b - borrow, the borrow out).
inline unsigned char add_with_carry(unsigned char carry, mp_limb_t a, mp_limb_t b, mp_limb_t* out) {
#if defined(__x86_64__)
  unsigned long long sum;
  carry = _addcarry_u64(carry, a, b, &sum);
  *out = sum;
  return carry;
#else
  const Wide sum = static_cast<Wide>(a) + b + carry;
  *out = static_cast<mp_limb_t>(sum);
  return static_cast<unsigned char>(sum >> 64);
#endif
}
inline unsigned char subtract_with_borrow(unsigned char borrow, mp_limb_t a, mp_limb_t b, mp_limb_t* out) {
#if defined(__x86_64__)
  unsigned long long difference;
  borrow = _subborrow_u64(borrow, a, b, &difference);
  *out = difference;
  return borrow;
#else
  const Wide difference = static_cast<Wide>(a) - b - borrow;
  *out = static_cast<mp_limb_t>(difference);
  return static_cast<unsigned char>((difference >> 64) != 0);
#endif
}
}  // namespace fixed_limb_detail

enum class Rounding { nearest, down, up };

template <int N>
struct FixedLimbFloat {
  static_assert(N >= 1);
  mp_limb_t m[N];  // m[N - 1] the most significant; all zero for a zero
  long exp = 0;
  bool negative = false;
  bool zero = true;
};

template <int N>
class FixedLimbArithmetic {
 public:
  static constexpr long kExponentLimit = 1L << 40;
  using Number = FixedLimbFloat<N>;

  explicit FixedLimbArithmetic(mpfr_prec_t precision)
      : precision_(precision), unused_(static_cast<int>(64 * N - precision)) {}

  bool out_of_range = false;

  static void set_zero(Number& r, bool negative = false) {
    for (int j = 0; j < N; ++j) r.m[j] = 0;
    r.exp = 0;
    r.zero = true;
    r.negative = negative;
  }

  // From an mpfr_t of this precision (exact; another precision is reported as out of range).
  void from_mpfr(Number& r, mpfr_srcptr x) {
    if (mpfr_get_prec(x) != precision_) {
      out_of_range = true;
      set_zero(r);
      return;
    }
    if (mpfr_zero_p(x)) {
      set_zero(r, mpfr_signbit(x) != 0);
      return;
    }
    if (!mpfr_number_p(x)) {
      out_of_range = true;
      set_zero(r);
      return;
    }
    const auto* s = static_cast<const mp_limb_t*>(mpfr_custom_get_significand(x));
    for (int j = 0; j < N; ++j) r.m[j] = s[j];
    r.exp = mpfr_get_exp(x);
    r.negative = mpfr_signbit(x) != 0;
    r.zero = false;
    check(r);
  }

  // Into an mpfr_t of this precision (exact); false, x unchanged, for another precision.
  bool to_mpfr(mpfr_ptr x, const Number& a) const {
    if (mpfr_get_prec(x) != precision_) return false;
    if (a.zero) {
      mpfr_set_zero(x, a.negative ? -1 : 1);
      return true;
    }
    if (!mpfr_regular_p(x)) mpfr_set_ui(x, 1, MPFR_RNDN);  // a regular number whose significand we may write
    auto* s = static_cast<mp_limb_t*>(mpfr_custom_get_significand(x));
    for (int j = 0; j < N; ++j) s[j] = a.m[j];
    mpfr_set_exp(x, static_cast<mpfr_exp_t>(a.exp));
    mpfr_setsign(x, x, a.negative, MPFR_RNDN);
    return true;
  }

  // r = a 2 (exact, as mpfr_mul_ui by 2).
  void twice(Number& r) {
    if (r.zero) return;
    ++r.exp;
    check(r);
  }

  // r = a b rounded (mpfr_mul in MPFR_RNDN, RNDD or RNDU). r may alias a or b.
  template <Rounding R = Rounding::nearest>
  [[gnu::always_inline]] void multiply(Number& r, const Number& a, const Number& b) {
    const bool negative = a.negative != b.negative;
    if (a.zero || b.zero) {
      set_zero(r, negative);
      return;
    }
    mp_limb_t t[2 * N];
    product(t, a.m, b.m);
    long e = a.exp + b.exp;
    if (!(t[2 * N - 1] >> 63)) {  // the product of two mantissas in [1/2, 1) is in [1/4, 1)
      for (int j = 2 * N - 1; j > 0; --j) t[j] = (t[j] << 1) | (t[j - 1] >> 63);
      t[0] <<= 1;
      --e;
    }
    // Keep t[N .. 2N - 1]; the round bit and the sticky bits lie below.
    bool sticky = false;
    for (int j = 0; j < N - 1; ++j) sticky |= t[j] != 0;
    round_into<R>(r, t + N, t[N - 1], sticky, e, negative);
  }

  // r = a + b rounded (mpfr_add in MPFR_RNDN, RNDD or RNDU). r may alias a or b.
  template <Rounding R = Rounding::nearest>
  [[gnu::always_inline]] void add(Number& r, const Number& a, const Number& b) {
    if (b.zero) {
      if (a.zero) {
        set_zero(r, R == Rounding::down ? a.negative || b.negative : a.negative && b.negative);
        return;
      }
      if (&r != &a) r = a;
      return;
    }
    if (a.zero) {
      if (&r != &b) r = b;
      return;
    }
    // x the larger in magnitude.
    const bool a_larger = a.exp != b.exp ? a.exp > b.exp : compare_mantissas(a.m, b.m) >= 0;
    const Number& x = a_larger ? a : b;
    const Number& y = a_larger ? b : a;
    const long d = x.exp - y.exp;
    // W = N + 1 limbs: w[0] the extra low limb, w[1..N] the mantissa.
    mp_limb_t X[N + 1], Y[N + 1];
    X[0] = 0;
    for (int j = 0; j < N; ++j) X[j + 1] = x.m[j];
    shifted_right(Y, y.m, d);
    const bool negative = x.negative;
    long e = x.exp;
    mp_limb_t S[N + 1];
    if (x.negative == y.negative) {
      unsigned char carry = 0;
      for (int j = 0; j <= N; ++j) carry = fixed_limb_detail::add_with_carry(carry, X[j], Y[j], &S[j]);
      if (carry) {  // one bit up: shift right, the bit shifted out jammed
        const mp_limb_t lost = S[0] & 1;
        for (int j = 0; j < N; ++j) S[j] = (S[j] >> 1) | (S[j + 1] << 63);
        S[N] = (S[N] >> 1) | (static_cast<mp_limb_t>(1) << 63);
        S[0] |= lost;
        ++e;
      }
    } else {
      unsigned char borrow = 0;
      bool any = false;
      for (int j = 0; j <= N; ++j) {
        borrow = fixed_limb_detail::subtract_with_borrow(borrow, X[j], Y[j], &S[j]);
        any |= S[j] != 0;
      }
      if (!any) {  // exact cancellation: -0 rounding down, +0 otherwise
        set_zero(r, R == Rounding::down);
        return;
      }
      int top = N;
      while (S[top] == 0) --top;
      const int limbs = N - top;
      const int bits = std::countl_zero(S[top]);
      if (limbs == 0 && bits > 0) {  // the common normalisation: a few bits within the limbs
        for (int j = N; j > 0; --j) S[j] = (S[j] << bits) | (S[j - 1] >> (64 - bits));
        S[0] <<= bits;
        e -= bits;
      } else if (limbs > 0) {  // normalise: shift left by 64 limbs + bits
        mp_limb_t padded[2 * N + 3];  // N + 2 zeros below S
        for (int j = 0; j < N + 2; ++j) padded[j] = 0;
        for (int j = 0; j <= N; ++j) padded[j + N + 2] = S[j];
        const mp_limb_t* from = padded + N + 2 - limbs;
        for (int j = 0; j <= N; ++j) S[j] = (from[j] << bits) | ((from[j - 1] >> 1) >> (63 - bits));
        e -= 64L * limbs + bits;
      }
    }
    round_into<R>(r, S + 1, S[0], false, e, negative);
  }

  // -1, 0 or 1 as |a| < |b|, |a| = |b| or |a| > |b|.
  static int compare_magnitudes(const Number& a, const Number& b) {
    if (a.zero || b.zero) return a.zero == b.zero ? 0 : (a.zero ? -1 : 1);
    if (a.exp != b.exp) return a.exp < b.exp ? -1 : 1;
    return compare_mantissas(a.m, b.m);
  }

  // acc = acc + a b, each operation rounded (mpfr_mul into a scratch, then mpfr_add).
  void add_product(Number& acc, const Number& a, const Number& b) {
    Number p;
    multiply(p, a, b);
    add(acc, acc, p);
  }

 private:
  void check(const Number& r) {
    if (r.exp > kExponentLimit || r.exp < -kExponentLimit) out_of_range = true;
  }

  static int compare_mantissas(const mp_limb_t* a, const mp_limb_t* b) {
    for (int j = N - 1; j >= 0; --j)
      if (a[j] != b[j]) return a[j] > b[j] ? 1 : -1;
    return 0;
  }

  // t[0 .. 2N - 1] = a b, exactly.
  [[gnu::always_inline]] static void product(mp_limb_t* t, const mp_limb_t* a, const mp_limb_t* b) {
    for (int j = 0; j < 2 * N; ++j) t[j] = 0;
    for (int i = 0; i < N; ++i) {
      mp_limb_t carry = 0;
      const fixed_limb_detail::Wide ai = a[i];
      for (int j = 0; j < N; ++j) {
        const fixed_limb_detail::Wide s = ai * b[j] + t[i + j] + carry;
        t[i + j] = static_cast<mp_limb_t>(s);
        carry = static_cast<mp_limb_t>(s >> 64);
      }
      t[i + N] = carry;
    }
  }

  // w[0 .. N] = the mantissa m (as w[1 .. N], w[0] = 0) shifted right by d bits, the bits shifted out of
  // w[0] jammed into its lowest bit.
  [[gnu::always_inline]] static void shifted_right(mp_limb_t* w, const mp_limb_t* m, long d) {
    if (d < 64) {  // the common case: nothing is shifted out of w[0]
      if (d == 0) {
        w[0] = 0;
        for (int j = 0; j < N; ++j) w[j + 1] = m[j];
        return;
      }
      const int left = 64 - static_cast<int>(d);
      w[0] = m[0] << left;
      for (int j = 1; j < N; ++j) w[j] = (m[j - 1] >> d) | (m[j] << left);
      w[N] = m[N - 1] >> d;
      return;
    }
    if (d >= 64L * (N + 1)) {
      for (int j = 0; j <= N; ++j) w[j] = 0;
      w[0] = 1;  // m is nonzero
      return;
    }
    // src[0] = 0, src[1 .. N] = m, zeros above: every index below reads inside.
    mp_limb_t src[2 * N + 3];
    src[0] = 0;
    for (int j = 0; j < N; ++j) src[j + 1] = m[j];
    for (int j = N + 1; j < 2 * N + 3; ++j) src[j] = 0;
    const int limbs = static_cast<int>(d >> 6), bits = static_cast<int>(d & 63);
    mp_limb_t lost = 0;
    for (int j = 0; j <= N; ++j) lost |= j < limbs ? src[j] : 0;
    lost |= (src[limbs] << 1) << (63 - bits);  // the low `bits` bits of src[limbs] (none when bits = 0)
    const mp_limb_t* from = src + limbs;
    for (int j = 0; j <= N; ++j) w[j] = (from[j] >> bits) | ((from[j + 1] << 1) << (63 - bits));
    w[0] |= lost != 0;
  }

  // r = the N limbs `kept` (top bit set), of sign `negative`, rounded to p bits, the round bit and sticky
  // bits being the kept limbs' unused low bits, then `below` (the next limb down), then `sticky_beyond`.
  template <Rounding R>
  [[gnu::always_inline]] void round_into(Number& r, const mp_limb_t* kept, mp_limb_t below, bool sticky_beyond, long e,
                                         bool negative) {
    mp_limb_t k[N];
    for (int j = 0; j < N; ++j) k[j] = kept[j];
    bool round_bit, sticky;
    if (unused_ == 0) {
      round_bit = below >> 63;
      sticky = (below << 1) != 0 || sticky_beyond;
    } else {
      round_bit = (k[0] >> (unused_ - 1)) & 1;
      const mp_limb_t below_round = unused_ == 1 ? 0 : k[0] & ((static_cast<mp_limb_t>(1) << (unused_ - 1)) - 1);
      sticky = below_round != 0 || below != 0 || sticky_beyond;
      k[0] &= ~((static_cast<mp_limb_t>(1) << unused_) - 1);
    }
    const mp_limb_t unit = static_cast<mp_limb_t>(1) << unused_;
    bool away;  // the magnitude moves up one unit
    if constexpr (R == Rounding::nearest) {
      away = round_bit && (sticky || (k[0] & unit) != 0);
    } else {
      away = (round_bit || sticky) && negative == (R == Rounding::down);
    }
    if (away) {
      mp_limb_t carry = unit;
      for (int j = 0; j < N && carry; ++j) {
        k[j] += carry;
        carry = k[j] == 0 ? 1 : 0;
      }
      if (carry) {  // 0.111..1 rounded up to 1.000..0
        for (int j = 0; j < N; ++j) k[j] = 0;
        k[N - 1] = static_cast<mp_limb_t>(1) << 63;
        ++e;
      }
    }
    for (int j = 0; j < N; ++j) r.m[j] = k[j];
    r.exp = e;
    r.zero = false;
    r.negative = negative;
    check(r);
  }

  mpfr_prec_t precision_;
  int unused_;  // 64 N - p, in [0, 63]
};

// A Derived<N> for the limb count N that holds `bits` (1 to 8 limbs), built from args, as a Base;
// nothing past eight limbs (the caller then keeps MPFR or MPFI).
template <class Base, template <int> class Derived, class... Args>
std::unique_ptr<Base> for_limb_count(mpfr_prec_t bits, const Args&... args) {
  switch ((bits + 63) / 64) {
    case 1: return std::make_unique<Derived<1>>(args...);
    case 2: return std::make_unique<Derived<2>>(args...);
    case 3: return std::make_unique<Derived<3>>(args...);
    case 4: return std::make_unique<Derived<4>>(args...);
    case 5: return std::make_unique<Derived<5>>(args...);
    case 6: return std::make_unique<Derived<6>>(args...);
    case 7: return std::make_unique<Derived<7>>(args...);
    case 8: return std::make_unique<Derived<8>>(args...);
    default: return nullptr;
  }
}

}  // namespace qwell
