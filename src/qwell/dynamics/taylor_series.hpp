// Taylor coefficients of the solution of Eq. (2),
//   q' = p,  p' = -4 q^3 + f g(Omega t + phi),  g = cos (Eq. (2)) or sin (Eq. (4)),
// and of its first variation (u, v)' = (v, -12 q^2 u), about one point, by the
// exact recurrences: q^2 and q^3 by Cauchy products, the forcing's Taylor
// coefficients in closed form, f Omega^k / k! g^(k)(theta0). One template over
// the scalar type: double, qwell::Real at the thread's working precision, or
// qwell::Interval (outward rounding: enclosures of the exact coefficients).
// Nothing here rounds beyond the scalar's own arithmetic.
#pragma once

#include <array>
#include <cmath>
#include <vector>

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
// For Interval, rounded outward: the certified escape's coefficients enclose
// the exact ones (interval_taylor.hpp).
inline void add_product(Interval& acc, const Interval& a, const Interval& b, Interval& scratch) {
  mpfi_mul(scratch.backend().data(), a.backend().data(), b.backend().data());
  mpfi_add(acc.backend().data(), acc.backend().data(), scratch.backend().data());
}

template <class S>
struct TaylorSeries {
  int order = 0;
  std::vector<S> q, p;                  // q(t0 + s) = sum q[k] s^k
  std::vector<S> square;                // coefficients of q^2
  std::array<std::vector<S>, 2> u, v;   // the two columns of the first variation
  bool variational = false;

  void resize(int n, bool with_variation) {
    order = n;
    variational = with_variation;
    const auto size = static_cast<std::size_t>(n + 1);
    q.assign(size, S(0));
    p.assign(size, S(0));
    square.assign(size, S(0));
    for (int c = 0; c < 2; ++c) {
      u[c].assign(with_variation ? size : 0, S(0));
      v[c].assign(with_variation ? size : 0, S(0));
    }
  }

  // Coefficients about the point where the forcing's phase is theta0 =
  // Omega t0 + phi and the state is (q0, p0); `variation` holds the 2x2
  // first variation there, by columns (u0, v0, u1, v1).
  void compute(const Forcing<S>& forcing, const S& theta0, const S& q0, const S& p0,
               const std::array<S, 4>* variation = nullptr) {
    using std::cos;
    using std::sin;
    q[0] = q0;
    p[0] = p0;
    const S c0 = cos(theta0), s0 = sin(theta0);
    // g^(k)(theta0) cycles with period 4: cos -> (c, -s, -c, s), sin -> (s, c, -s, -c).
    const std::array<S, 4> cycle = forcing.phase == ForcingPhase::cosine ? std::array<S, 4>{c0, -s0, -c0, s0}
                                                                         : std::array<S, 4>{s0, c0, -s0, -c0};
    S amplitude = forcing.f;  // f Omega^k / k!
    if (variational && variation) {
      u[0][0] = (*variation)[0];
      v[0][0] = (*variation)[1];
      u[1][0] = (*variation)[2];
      v[1][0] = (*variation)[3];
    }
    S scratch(0), cube(0), acc(0);
    for (int k = 0; k < order; ++k) {
      // square[k] = sum_{i=0}^{k} q_i q_(k-i), using the symmetry of the sum.
      acc = 0;
      for (int i = 0; 2 * i < k; ++i) add_product(acc, q[i], q[k - i], scratch);
      acc *= 2;
      if (k % 2 == 0) add_product(acc, q[k / 2], q[k / 2], scratch);
      square[k] = acc;
      cube = 0;
      for (int i = 0; i <= k; ++i) add_product(cube, square[i], q[k - i], scratch);
      const S forcing_k = amplitude * cycle[static_cast<std::size_t>(k % 4)];
      q[k + 1] = p[k] / (k + 1);
      p[k + 1] = (forcing_k - 4 * cube) / (k + 1);
      amplitude = amplitude * forcing.Omega / (k + 1);
      if (variational) {
        for (int c = 0; c < 2; ++c) {
          acc = 0;
          for (int i = 0; i <= k; ++i) add_product(acc, square[i], u[c][k - i], scratch);
          u[c][k + 1] = v[c][k] / (k + 1);
          v[c][k + 1] = -12 * acc / (k + 1);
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
