// Taylor coefficients of the solution of Eq. (2),
//   q' = p,  p' = -4 q^3 + f g(Omega t + phi),  g = cos (Eq. (2)) or sin (Eq. (4)),
// and of its first variation (u, v)' = (v, -12 q^2 u), about one point, by the
// exact recurrences: q^2 and q^3 by Cauchy products, the forcing's Taylor
// coefficients in closed form, f Omega^k / k! g^(k)(theta0). One template over
// the scalar type: double, qwell::Real at the thread's working precision,
// qwell::Interval (outward rounding: enclosures of the exact coefficients), or
// qwell::DoubleInterval (widened outward: enclosures too, at 53 bits).
// Nothing here rounds beyond the scalar's own arithmetic.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "qwell/precision/double_interval.hpp"
#include "qwell/precision/interval_cauchy_sums.hpp"
#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

enum class ForcingPhase { cosine, sine };

template <class S>
struct Forcing {
  S Omega, f, phi;  // f g(Omega t + phi)
  ForcingPhase phase = ForcingPhase::cosine;
};

// acc += a * b, without temporaries for Real (the O(order^2) inner loops).
inline void add_product(double& acc, double a, double b, double& /*scratch*/) { acc += a * b; }
inline void add_product(Real& acc, const Real& a, const Real& b, Real& scratch) {
  mpfr_mul(scratch.backend().data(), a.backend().data(), b.backend().data(), MPFR_RNDN);
  mpfr_add(acc.backend().data(), acc.backend().data(), scratch.backend().data(), MPFR_RNDN);
}
// For DoubleInterval, each operation widened outward (the a priori remainder's coefficient,
// interval_taylor.hpp).
inline void add_product(DoubleInterval& acc, const DoubleInterval& a, const DoubleInterval& b, DoubleInterval&) {
  acc = acc + a * b;
}
// For Interval, rounded outward: the certified escape's coefficients enclose
// the exact ones (interval_taylor.hpp).
inline void add_product(Interval& acc, const Interval& a, const Interval& b, Interval& scratch) {
  mpfi_mul(scratch.backend().data(), a.backend().data(), b.backend().data());
  mpfi_add(acc.backend().data(), acc.backend().data(), scratch.backend().data());
}

// The recurrences' O(order) operations in place, without a temporary per coefficient: out = a b,
// out = a / d (d > 0) and out = a - 4 b (b overwritten with 4 b). Each is the operation, rounding and
// result precision of the et_off expression it replaces (the larger operand precision; every MPFR and
// MPFI operation is correctly rounded, so one operation has one result), hence the same bits; an `out`
// of another precision takes the expression's. multiply's a and b are distinct numbers (Boost squares
// a * a, which can be narrower than mpfi_mul's product).
inline void multiply(double& out, double a, double b) { out = a * b; }
inline void divide(double& out, double a, int d) { out = a / d; }
inline void subtract_quadruple(double& out, double a, double& b) { out = a - 4 * b; }

inline void multiply(DoubleInterval& out, const DoubleInterval& a, const DoubleInterval& b) { out = a * b; }
inline void divide(DoubleInterval& out, const DoubleInterval& a, int d) { out = a / d; }
inline void subtract_quadruple(DoubleInterval& out, const DoubleInterval& a, DoubleInterval& b) { out = a + b * -4.0; }

inline void multiply(Real& out, const Real& a, const Real& b) {
  if (out.precision() != std::max(a.precision(), b.precision())) {
    out = a * b;
    return;
  }
  mpfr_mul(out.backend().data(), a.backend().data(), b.backend().data(), MPFR_RNDN);
}
inline void divide(Real& out, const Real& a, int d) {
  if (out.precision() != a.precision()) {
    out = a / d;
    return;
  }
  mpfr_div_ui(out.backend().data(), a.backend().data(), static_cast<unsigned long>(d), MPFR_RNDN);
}
inline void subtract_quadruple(Real& out, const Real& a, Real& b) {
  if (out.precision() != std::max(a.precision(), b.precision())) {
    out = a - 4 * b;
    return;
  }
  mpfr_mul_ui(b.backend().data(), b.backend().data(), 4, MPFR_RNDN);  // exact
  mpfr_sub(out.backend().data(), a.backend().data(), b.backend().data(), MPFR_RNDN);
}

inline void multiply(Interval& out, const Interval& a, const Interval& b) {
  if (out.precision() != std::max(a.precision(), b.precision())) {
    out = a * b;
    return;
  }
  mpfi_mul(out.backend().data(), a.backend().data(), b.backend().data());
}
inline void divide(Interval& out, const Interval& a, int d) {
  if (out.precision() != a.precision()) {
    out = a / d;
    return;
  }
  mpfi_div_ui(out.backend().data(), a.backend().data(), static_cast<unsigned long>(d));
}
inline void subtract_quadruple(Interval& out, const Interval& a, Interval& b) {
  if (out.precision() != std::max(a.precision(), b.precision())) {
    out = a - 4 * b;
    return;
  }
  mpfi_mul_ui(b.backend().data(), b.backend().data(), 4);  // exact
  mpfi_sub(out.backend().data(), a.backend().data(), b.backend().data());
}

// Whether x and y hold the same value at the same precision (so that the same operations on them give
// the same bits).
inline bool same_value(double x, double y) { return x == y; }
inline bool same_value(const DoubleInterval& x, const DoubleInterval& y) { return x.lo == y.lo && x.hi == y.hi; }
inline bool same_value(const Real& x, const Real& y) { return x.precision() == y.precision() && x == y; }
inline bool same_value(const Interval& x, const Interval& y) { return x.precision() == y.precision() && same_ends(x, y); }

// The forcing's Taylor coefficients about the phase theta0 = Omega t0 + phi, k < count:
// f Omega^k / k! g^(k)(theta0), g^(k) cycling with period 4 (cos -> c, -s, -c, s; sin -> s, c, -s, -c).
// The amplitudes f Omega^k / k! do not depend on theta0: they are kept while f and Omega hold the same
// values at the same precisions, and computed by the same operations as anew, so the same bits. Two
// series expanded at the same phase (a step's box and center) can share one (TaylorSeries::compute).
template <class S>
class ForcingTerms {
 public:
  void compute(const Forcing<S>& forcing, const S& theta0, int count) {
    using std::cos;
    using std::sin;
    compute_from(forcing, cos(theta0), sin(theta0), count);
  }
  // The same from c0 = cos(theta0) and s0 = sin(theta0) (enclosures of them, for intervals).
  void compute_from(const Forcing<S>& forcing, const S& c0, const S& s0, int count) {
    const std::array<S, 4> cycle = forcing.phase == ForcingPhase::cosine ? std::array<S, 4>{c0, -s0, -c0, s0}
                                                                          : std::array<S, 4>{s0, c0, -s0, -c0};
    const auto size = static_cast<std::size_t>(count);
    if (amplitudes_.empty() || !same_value(f_, forcing.f) || !same_value(Omega_, forcing.Omega)) {
      f_ = forcing.f;
      Omega_ = forcing.Omega;
      amplitudes_.assign(1, forcing.f);
    }
    for (std::size_t k = amplitudes_.size(); k < size; ++k) {  // f Omega^k / k! = (f Omega^(k-1) / (k-1)!) Omega / k
      S next = amplitudes_.back() * forcing.Omega;
      divide(next, next, static_cast<int>(k));
      amplitudes_.push_back(std::move(next));
    }
    if (terms_.size() < size) terms_.resize(size, S(0));
    for (std::size_t k = 0; k < size; ++k) multiply(terms_[k], amplitudes_[k], cycle[k % 4]);
    count_ = count;
  }
  int count() const { return count_; }
  const S& operator[](int k) const { return terms_[static_cast<std::size_t>(k)]; }

 private:
  S f_{}, Omega_{};
  std::vector<S> amplitudes_, terms_;
  int count_ = 0;
};

// The right-hand side of Eq. (2) as a policy of the recurrences below:
// the k-th Taylor coefficient of p' = -4 q^3 + f g(Omega t + phi) from
// q_0..q_k, and of the first variation's (dp'/dq) u = -12 q^2 u. Its
// workspace (the coefficients of q^2, which the variation reuses) becomes
// part of the series that uses it.
struct NoFasterSums {};

template <class S>
struct QuarticWellRightHandSide {
  using Parameters = Forcing<S>;
  std::vector<S> square;  // coefficients of q^2
  // For Interval, the Cauchy sums below by IntervalCauchySums: the same bits, less time. Off only to
  // show that (tests).
  bool fixed_limb_sums = true;

  // At the thread's working precision: the sums' scratch values too, so that a series made at one
  // precision and resized at another rounds every sum at the new one.
  void resize_right_hand_side(std::size_t size) {
    square.assign(size, S(0));
    scratch_ = S(0);
    cube_ = S(0);
    acc_ = S(0);
  }

  // Once per expansion about the phase theta0 = Omega t0 + phi, for coefficients k < order; `shared`,
  // when given, holds the forcing's coefficients about theta0 already (a series at the same phase).
  void start(const Forcing<S>& forcing, const S& theta0, int order, const ForcingTerms<S>* shared = nullptr) {
    if (shared && shared->count() < order) shared = nullptr;  // too few terms: this series' own
    shared_forcing_terms_ = shared == &own_forcing_terms_ ? nullptr : shared;
    if (!shared) own_forcing_terms_.compute(forcing, theta0, order);
    if constexpr (std::is_same_v<S, Interval>) faster_sums_.restart();
    scratch_ = 0;
    cube_ = 0;
    acc_ = 0;
  }
  const ForcingTerms<S>& forcing_terms() const {
    return shared_forcing_terms_ ? *shared_forcing_terms_ : own_forcing_terms_;
  }

  // out = (k+1) p_(k+1): the k-th coefficient of -4 q^3 + f g(Omega t + phi).
  void acceleration(int k, const std::vector<S>& q, S& out) {
    // square[k] = sum_{i=0}^{k} q_i q_(k-i), using the symmetry of the sum.
    if (!faster_square(k, q)) {
      acc_ = 0;
      for (int i = 0; 2 * i < k; ++i) add_product(acc_, q[i], q[k - i], scratch_);
      acc_ *= 2;
      if (k % 2 == 0) add_product(acc_, q[k / 2], q[k / 2], scratch_);
    }
    square[k] = acc_;
    convolve(cube_, k, square, q);
    subtract_quadruple(out, forcing_terms()[k], cube_);
  }

  // For Interval: sum_{j<=degree} c[j] s^j by Horner in the fixed limbs, the bits of
  // evaluate_interval_polynomial, into out (a copy of c[degree]); false when they do not reach.
  // c is one of this series' vectors, which stay as they are until the next expansion.
  bool faster_horner([[maybe_unused]] const std::vector<S>& c, [[maybe_unused]] int degree,
                     [[maybe_unused]] const S& s, [[maybe_unused]] S& out) const {
    if constexpr (std::is_same_v<S, Interval>) return fixed_limb_sums && faster_sums_.horner(c, degree, s, out);
    return false;
  }

  // For Interval: x^n in the fixed limbs, the bits of n products into out (holding 1); false when
  // they do not reach.
  bool faster_power([[maybe_unused]] const S& x, [[maybe_unused]] int n, [[maybe_unused]] S& out) const {
    if constexpr (std::is_same_v<S, Interval>) return fixed_limb_sums && faster_sums_.power(x, n, out);
    return false;
  }

  // (k+1) v_(k+1): the k-th coefficient of -12 q^2 u (after acceleration(k)).
  S variation(int k, const std::vector<S>& u) {
    convolve(acc_, k, square, u);
    return -12 * acc_;
  }

 private:
  // out = sum_{i=0}^{k} a_i b_(k-i).
  void convolve(S& out, int k, const std::vector<S>& a, const std::vector<S>& b) {
    if constexpr (std::is_same_v<S, Interval>)
      if (fixed_limb_sums && faster_sums_.convolve(k, a, b, out, scratch_)) return;
    out = 0;
    for (int i = 0; i <= k; ++i) add_product(out, a[i], b[k - i], scratch_);
  }
  bool faster_square([[maybe_unused]] int k, [[maybe_unused]] const std::vector<S>& q) {
    if constexpr (std::is_same_v<S, Interval>) return fixed_limb_sums && faster_sums_.symmetric_square(k, q, acc_, scratch_);
    return false;
  }
  // Mutable: its mirrors are a cache of the series' own coefficients (one flow, one thread).
  [[no_unique_address]] mutable std::conditional_t<std::is_same_v<S, Interval>, IntervalCauchySums, NoFasterSums> faster_sums_;

  ForcingTerms<S> own_forcing_terms_;
  const ForcingTerms<S>* shared_forcing_terms_ = nullptr;  // another series' (start), for this expansion
  S scratch_{}, cube_{}, acc_{};
};

// The recurrences of a second-order system q' = p, p' = F(t, q) and of its
// first variation (u, v)' = (v, dF/dq u), the right-hand side F a policy
// (RightHandSide::acceleration and ::variation give the k-th coefficients).
template <class S, class RightHandSide = QuarticWellRightHandSide<S>>
struct TaylorSeries : RightHandSide {
  int order = 0;
  std::vector<S> q, p;                  // q(t0 + s) = sum q[k] s^k
  std::array<std::vector<S>, 2> u, v;   // the two columns of the first variation
  bool variational = false;

  void resize(int n, bool with_variation) {
    order = n;
    variational = with_variation;
    const auto size = static_cast<std::size_t>(n + 1);
    q.assign(size, S(0));
    p.assign(size, S(0));
    this->resize_right_hand_side(size);
    for (int c = 0; c < 2; ++c) {
      u[c].assign(with_variation ? size : 0, S(0));
      v[c].assign(with_variation ? size : 0, S(0));
    }
  }

  // Coefficients about the point where the forcing's phase is theta0 =
  // Omega t0 + phi and the state is (q0, p0); `variation` holds the 2x2
  // first variation there, by columns (u0, v0, u1, v1). `forcing_terms`, when
  // given, are the forcing's coefficients about theta0 (another series'
  // forcing_terms() at the same phase): not computed again.
  void compute(const typename RightHandSide::Parameters& parameters, const S& theta0, const S& q0, const S& p0,
               const std::array<S, 4>* variation = nullptr, const ForcingTerms<S>* forcing_terms = nullptr) {
    q[0] = q0;
    p[0] = p0;
    this->start(parameters, theta0, order, forcing_terms);
    if (variational && variation) {
      u[0][0] = (*variation)[0];
      v[0][0] = (*variation)[1];
      u[1][0] = (*variation)[2];
      v[1][0] = (*variation)[3];
    }
    for (int k = 0; k < order; ++k) {
      this->acceleration(k, q, p[k + 1]);
      divide(p[k + 1], p[k + 1], k + 1);
      divide(q[k + 1], p[k], k + 1);
      if (variational) {
        for (int c = 0; c < 2; ++c) {
          v[c][k + 1] = this->variation(k, u[c]) / (k + 1);
          u[c][k + 1] = v[c][k] / (k + 1);
        }
      }
    }
  }
};

// sum c[k] s^k and its derivative, by Horner's rule.
template <class S>
S evaluate_polynomial(const std::vector<S>& c, const S& s) {
  S value = c.back();
  for (std::size_t k = c.size() - 1; k-- > 0;) value = value * s + c[k];
  return value;
}
template <class S>
S evaluate_derivative(const std::vector<S>& c, const S& s) {
  S value = c.back() * static_cast<int>(c.size() - 1);
  for (std::size_t k = c.size() - 1; k-- > 1;) value = value * s + c[k] * static_cast<int>(k);
  return value;
}

}  // namespace qwell
