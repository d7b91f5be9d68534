#include "qwell/elliptic/theta3.hpp"

#include <algorithm>
#include <stdexcept>

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

Interval theta3(const Interval& q) {
  const auto* qv = q.backend().data();
  if (mpfr_sgn(&qv->left) <= 0 || mpfr_cmp_d(&qv->right, 0.5) > 0)
    throw std::domain_error("theta3: the nome must lie in (0, 1/2]");
  Interval result;
  const mpfr_prec_t full = mpfi_get_prec(result.backend().data());
  const long target_exp = -static_cast<long>(full) - 8;

  mpfi_t term, step, q2, sum, tmp;
  mpfi_init2(term, full);
  mpfi_init2(step, full);
  mpfi_init2(q2, full);
  mpfi_init2(sum, full);
  mpfi_init2(tmp, full);
  mpfi_set(term, qv);      // q^(n^2) for n = 1
  mpfi_mul(step, qv, qv);  // q^2
  mpfi_set(q2, step);
  mpfi_mul(step, step, qv);  // q^(2n+1) for n = 1, i.e. q^3
  mpfi_set_ui(sum, 0);
  for (;;) {
    mpfi_add(sum, sum, term);
    // Next term q^((n+1)^2) = q^(n^2) * q^(2n+1); its size sets its precision.
    mpfi_mul(term, term, step);
    mpfi_mul(step, step, q2);
    const long e = static_cast<long>(mpfr_get_exp(&term[0].right));
    if (e < target_exp) break;
    const mpfr_prec_t needed = std::max<mpfr_prec_t>(64, static_cast<mpfr_prec_t>(e - target_exp) + 32);
    if (needed < mpfi_get_prec(term)) {
      mpfi_round_prec(term, needed);
      mpfi_round_prec(step, needed);
      mpfi_round_prec(q2, needed);
    }
  }
  // `term` now encloses q^((N+1)^2), the first omitted term: tail <= 2 * term.
  mpfr_t tail;
  mpfr_init2(tail, 64);
  mpfr_mul_ui(tail, &term[0].right, 2, MPFR_RNDU);
  mpfi_set_ui(tmp, 0);
  mpfi_put_fr(tmp, tail);  // tmp = [0, tail]
  mpfi_add(sum, sum, tmp);
  mpfi_mul_ui(sum, sum, 2);
  mpfi_add_ui(sum, sum, 1);
  mpfi_set(result.backend().data(), sum);
  mpfr_clear(tail);
  mpfi_clear(term);
  mpfi_clear(step);
  mpfi_clear(q2);
  mpfi_clear(sum);
  mpfi_clear(tmp);
  return result;
}

}  // namespace qwell
