#include "qwell/elliptic/theta3.hpp"

#include <algorithm>
#include <stdexcept>

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {

// Relative-error bookkeeping at 64 bits, rounded up: e <- (1 + e)(1 + x) - 1
// = e + x + e x, without forming 1 + e (which would round e up to 2^-63).
void compose(mpfr_t e, const mpfr_t x, mpfr_t scratch) {
  mpfr_mul(scratch, e, x, MPFR_RNDU);
  mpfr_add(e, e, x, MPFR_RNDU);
  mpfr_add(e, e, scratch, MPFR_RNDU);
}

// 2^(1-p): bounds the relative error of one directed rounding to p bits.
void unit(mpfr_t u, mpfr_prec_t p) { mpfr_set_ui_2exp(u, 1, 1 - static_cast<mpfr_exp_t>(p), MPFR_RNDU); }

}  // namespace

// One chain of upward-rounded products from sup q gives every term's upper
// bound T_n >= q^(n^2); the lower bound follows from the chain's tracked
// relative error e_n (T_n <= sup q^(n^2) (1 + e_n)) and r = 1 - inf q / sup q:
//   q^(n^2) >= (inf q)^(n^2) >= T_n (1 - n^2 r)(1 - e_n) >= T_n - T_n (n^2 r + e_n)
// (Bernoulli, then 1/(1+e) >= 1-e), summed at 64 bits. Half the multiplications
// of interval arithmetic (which carries both chains at full precision).
Interval theta3(const Interval& q) {
  const auto* qv = q.backend().data();
  if (mpfr_sgn(&qv->left) <= 0 || mpfr_cmp_d(&qv->right, 0.5) > 0)
    throw std::domain_error("theta3: the nome must lie in (0, 1/2]");
  Interval result;
  const mpfr_prec_t full = mpfi_get_prec(result.backend().data());
  const long target_exp = -static_cast<long>(full) - 8;

  mpfr_t term, step, q2, sum;  // full precision, shrinking with the terms
  mpfr_inits2(full, term, step, q2, sum, static_cast<mpfr_ptr>(nullptr));
  mpfr_t e_term, e_step, e_q2, u, r, gap, scratch, bound;  // 64-bit error bounds, rounded up
  mpfr_inits2(64, e_term, e_step, e_q2, u, r, gap, scratch, bound, static_cast<mpfr_ptr>(nullptr));

  mpfr_sub(sum, &qv->right, &qv->left, MPFR_RNDU);  // r = (sup q - inf q) / sup q, rounded up
  mpfr_div(r, sum, &qv->right, MPFR_RNDU);
  unit(u, full);
  mpfr_set(term, &qv->right, MPFR_RNDU);  // T_1 = sup q, rounded up if q is more precise
  mpfr_set(e_term, u, MPFR_RNDU);
  mpfr_mul(q2, &qv->right, &qv->right, MPFR_RNDU);  // sup q^2
  mpfr_set(e_q2, u, MPFR_RNDU);
  mpfr_mul(step, q2, &qv->right, MPFR_RNDU);  // sup q^(2n+1) for n = 1
  mpfr_set(e_step, e_q2, MPFR_RNDU);
  compose(e_step, u, scratch);
  mpfr_set_zero(sum, 1);
  mpfr_set_zero(gap, 1);
  long n = 1, additions = 0;
  for (;;) {
    mpfr_add(sum, sum, term, MPFR_RNDU);
    ++additions;
    // gap += T_n (n^2 r + e_n)
    mpfr_mul_ui(bound, r, static_cast<unsigned long>(n), MPFR_RNDU);
    mpfr_mul_ui(bound, bound, static_cast<unsigned long>(n), MPFR_RNDU);
    mpfr_add(bound, bound, e_term, MPFR_RNDU);
    mpfr_mul(bound, bound, term, MPFR_RNDU);
    mpfr_add(gap, gap, bound, MPFR_RNDU);
    // T_(n+1) = T_n q^(2n+1); its size sets its precision.
    mpfr_mul(term, term, step, MPFR_RNDU);
    unit(u, mpfr_get_prec(term));
    compose(e_term, e_step, scratch);
    compose(e_term, u, scratch);
    mpfr_mul(step, step, q2, MPFR_RNDU);
    unit(u, mpfr_get_prec(step));
    compose(e_step, e_q2, scratch);
    compose(e_step, u, scratch);
    ++n;
    const long e = static_cast<long>(mpfr_get_exp(term));
    if (e < target_exp) break;
    const mpfr_prec_t needed = std::max<mpfr_prec_t>(64, static_cast<mpfr_prec_t>(e - target_exp) + 32);
    if (needed < mpfr_get_prec(term)) {
      unit(u, needed);
      mpfr_prec_round(term, needed, MPFR_RNDU);
      compose(e_term, u, scratch);
      mpfr_prec_round(step, needed, MPFR_RNDU);
      compose(e_step, u, scratch);
      mpfr_prec_round(q2, needed, MPFR_RNDU);
      compose(e_q2, u, scratch);
    }
  }
  // `term` now bounds q^((N+1)^2), the first omitted term: tail <= 2 * term.
  mpfr_t low, high;
  mpfr_inits2(full, low, high, static_cast<mpfr_ptr>(nullptr));
  mpfr_mul_ui(bound, term, 2, MPFR_RNDU);
  mpfr_add(high, sum, bound, MPFR_RNDU);
  // Upward additions overstate sum T_n by at most `additions` units of 2^(1-full) sum.
  unit(u, full);
  mpfr_mul(bound, sum, u, MPFR_RNDU);
  mpfr_mul_ui(bound, bound, static_cast<unsigned long>(additions), MPFR_RNDU);
  mpfr_add(bound, bound, gap, MPFR_RNDU);
  mpfr_sub(low, sum, bound, MPFR_RNDD);
  mpfi_interv_fr(result.backend().data(), low, high);
  mpfi_mul_ui(result.backend().data(), result.backend().data(), 2);
  mpfi_add_ui(result.backend().data(), result.backend().data(), 1);
  mpfr_clears(term, step, q2, sum, e_term, e_step, e_q2, u, r, gap, scratch, bound, low, high,
              static_cast<mpfr_ptr>(nullptr));
  return result;
}

}  // namespace qwell
