// The Cauchy sums of the interval Taylor recurrences (dynamics/taylor_series.hpp: the coefficients of
// q^2, q^3 and of the first variation's q^2 u), and the Horner sums and powers of the step's
// polynomials, in fixed limbs, with the bits of the loops they replace.
//
// Guarantee: out holds exactly the interval the loop `out = 0; for each term: scratch = a_i b_j
// (mpfi_mul), out = out + scratch (mpfi_add)` leaves in it, both ends bit for bit. MPFI's ends are
// correctly rounded outward (the lower end rounded down from the least of the four end products or sums,
// the upper end rounded up from the greatest), and it keeps no -0 as a lower end and no +0 as an upper
// one, so those ends are unique; FixedLimbFloat's directed roundings are MPFR's (fixed_limb_float.hpp).
// An enclosure computed this way is the enclosure MPFI computes: nothing about what is certified changes,
// only the cost -- no allocation, precision field or exponent-range check per operation.
//
// Reach: precisions up to 512 bits (8 limbs), every operand, `out` and `scratch` at one precision,
// exponents within +-2^40, no NaN or infinity. Outside it a sum returns false and leaves `out` as it was;
// the caller then runs the MPFI loop, which gives the same bits.
#pragma once

#include <memory>
#include <vector>

#include "qwell/precision/types.hpp"

namespace qwell {

class IntervalCauchySums {
 public:
  IntervalCauchySums();
  ~IntervalCauchySums();
  // A copy starts with an empty workspace of its own (the workspace mirrors its owner's vectors).
  IntervalCauchySums(const IntervalCauchySums&);
  IntervalCauchySums& operator=(const IntervalCauchySums&);

  // out = sum_{i=0}^{k} a[i] b[k-i], the terms in rising i. The operands are mirrored in fixed limbs as k
  // rises: between a call with k = 0 (which starts over) and the next, a[0..k] and b[0..k] of the vectors
  // passed must not change. `out` must be at the precision the loop would round it to (its value is not
  // read: the loop's starts at 0).
  bool convolve(int k, const std::vector<Interval>& a, const std::vector<Interval>& b, Interval& out,
                const Interval& scratch);
  // out = 2 sum_{2i<k} q[i] q[k-i], then + q[k/2] q[k/2] for even k (the symmetric sum of q^2).
  bool symmetric_square(int k, const std::vector<Interval>& q, Interval& out, const Interval& scratch);

  // out = the polynomial sum_{j<=degree} c[j] s^j by Horner's rule, value = c[degree], then value =
  // value s (mpfi_mul) + c[j] (mpfi_add) for j = degree - 1 .. 0: the bits of that MPFI loop, with
  // out and c at one precision. c[0..degree] is mirrored as for the sums, so it must not change until
  // restart().
  bool horner(const std::vector<Interval>& c, int degree, const Interval& s, Interval& out);
  // out = x^n as the loop `out = 1; n times: out = out x (mpfi_mul)` leaves it, with out (holding 1) and
  // x at one precision.
  bool power(const Interval& x, int n, Interval& out);
  // The vectors mirrored have changed (a new expansion): forget every mirror.
  void restart();

  struct Workspace;

 private:
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace qwell
