// Taylor coefficients of Eq. (2) in MPFI intervals (the first variation and the
// remainder's coefficient in outward-rounded doubles, below), and the a priori
// enclosure of one step with its Lagrange remainder. Certified: every
// coefficient encloses the exact Taylor coefficient of every solution through
// every point of the input box, about every time in the input time interval.
//
// The recurrences are those of taylor_series.hpp (Cauchy products for q^2 and
// q^3, the forcing's coefficients f Omega^k / k! g^(k)(theta0) in closed
// form), here with outward rounding; theta0 = Omega t0 + phi is an interval,
// so the expansion point may be a whole time interval (the remainder needs it).
//
// A priori enclosure: the high-order enclosure (HOE) test of Nedialkov and
// Jackson, in the form CAPD uses (capd/dynsys/highOrderEnclosure.h): with
// Y = sum_{k<n} x_k([x], t0) [0,h]^k and a candidate W = Y + E, if
// [0,h]^n x_n(W, t0 + [0,h]) lies inside E then every solution from [x]
// exists on [t0, t0 + h] and stays in W, and x(t0 + s) - sum_{k<n} x_k s^k
// lies in s^n x_n(W, t0 + [0,h]) (Lagrange's form of the remainder).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "qwell/dynamics/taylor_series.hpp"
#include "qwell/precision/double_interval.hpp"
#include "qwell/precision/interval_matrix2.hpp"
#include "qwell/precision/types.hpp"

namespace qwell {

// f g(Omega t + phi), with enclosures of the exact inputs.
using IntervalForcing = Forcing<Interval>;


// The reference integrator's recurrences (taylor_series.hpp) in interval
// arithmetic; the first variation's columns start at the identity.
//
// The first variation is wanted only for the Jacobian of the Taylor polynomial over the box, which
// Lohner's step multiplies into the set's radius r (lohner_enclosure.hpp): its width adds about
// width(J) |r| to r, i.e. 1e-16 of r per step when J is enclosed in doubles, while r holds the
// trajectory's own error at the working precision. So its series is computed in DoubleInterval (outward
// rounded, still an enclosure of every exact coefficient over the box; 2.6 % of a certified run's time,
// perf, where MPFI's took a fifth); in MPFI (u, v of TaylorSeries) only when a double end would overflow.
struct IntervalSeries : TaylorSeries<Interval> {
  // Coefficients 0..order about the time interval t0, for every state in (q0, p0); `forcing_terms`,
  // when given, are the forcing's coefficients about t0 (another series' forcing_terms() at t0).
  void compute(const IntervalForcing& forcing, const Interval& t0, const Interval& q0, const Interval& p0,
               const ForcingTerms<Interval>* forcing_terms = nullptr);
  // The Jacobian of the degree-`degree` Taylor polynomial with respect to the state, over the box, at
  // the step h: (sum u_k h^k, sum v_k h^k) for the two columns, as IntervalMatrix2 (row-major).
  IntervalMatrix2 polynomial_jacobian(const Interval& h, int degree) const;
  // sum_{k<=degree} c[k] s^k for c = q or p of this series: evaluate_interval_polynomial's bits.
  Interval polynomial(const std::vector<Interval>& c, int degree, const Interval& s) const;
  // s^n, the bits of n products (mpfi_mul) from 1.
  Interval power(const Interval& s, int n) const;

  bool variation_in_double_intervals = true;  // false: in MPFI (tests compare the two)

 private:
  bool double_variation();  // the first variation in doubles; false when an end is not finite
  std::vector<DoubleInterval> square_enclosure_;
  std::array<std::vector<DoubleInterval>, 2> double_u_, double_v_;
  bool variation_is_double_ = false;
};

// x_n, the n-th Taylor coefficient of the solutions of Eq. (2) from every state in the box W about
// every time in t, in DoubleInterval (outward rounded: an enclosure); nothing when an end would
// overflow. The a priori enclosure's remainder coefficient: it multiplies [0,h]^n, ~10^-digits of the
// step's range, and is as wide as itself (W spans the whole step), so 53 bits hold it as tightly as the
// working precision would, at a small part of the cost.
std::optional<IntervalVector2> remainder_coefficient_in_doubles(const IntervalForcing& forcing, const Interval& t,
                                                                const IntervalVector2& W, int n);

// sum_{k <= degree} c[k] s^k (Horner; encloses the range over the interval s).
Interval evaluate_interval_polynomial(const std::vector<Interval>& c, int degree, const Interval& s);

// Switches that break the proof on purpose, so tests can show they catch it.
struct ProofMutation {
  bool skip_a_priori_check = false;  // no validated W: the remainder's coefficient at the step's start
  double remainder_scale = 1;        // < 1 shrinks the Lagrange remainder (unsound)
};

// One validated step from the box (q, p) at time t: the step h (a point, at
// most h_trial; shrunk until the HOE test passes), W, and the remainder
// coefficient x_n(W, t + [0,h]) (n = series.order).
struct AprioriEnclosure {
  Interval h;
  IntervalVector2 enclosure;              // W: every solution from the box on [t, t + h]
  IntervalVector2 remainder_coefficient;  // x_n(W, t + [0,h]), scaled by the mutation
};

// What one flow's a priori enclosures learned from its last step, to size
// the next step's first candidate W so that the HOE test usually passes on
// its first series. The validated remainder [0,h]^n x_n(W, t + [0,h]) is
// measured against the series' envelope (h / rho)^n, rho = min over the two
// last orders j of |x_j(box, t)|^(-1/j) (Jorba-Zou; steadier along the
// trajectory, unlike x_n(box) alone, which passes through zeros). A guess
// only: the test decides. One per flow (TaylorStepMap), never shared: a
// trajectory's steps depend on its own history alone, at any thread count
// and shard split.
struct AprioriHistory {
  // log(|remainder| / envelope) of the last validated step, per component
  // (q, p); NaN before the first step (the first candidate is then x_n(box)'s).
  std::array<double, 2> log_remainder_over_envelope{std::nan(""), std::nan("")};
  int series_computed = 0;     // candidates W tried by the last call (one x_n(W) each)
  IntervalSeries at_enclosure;  // scratch: the series about W, when x_n(W) does not fit doubles
};

// `at_box` holds the coefficients about (t, box). Returns nullopt when no
// step down to h_trial * 2^-20 passes. h_trial is a point at the working
// precision (the last step of a run ends exactly at T). `history` sizes the
// first candidate W and is updated from the step that passes.
std::optional<AprioriEnclosure> a_priori_enclosure(const IntervalForcing& forcing, const Interval& t,
                                                   const IntervalSeries& at_box, const Real& h_trial,
                                                   const ProofMutation& mutation, AprioriHistory& history);

}  // namespace qwell
