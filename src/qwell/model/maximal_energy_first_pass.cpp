#include "qwell/model/maximal_energy_first_pass.hpp"

#include <boost/math/tools/cubic_roots.hpp>

#include <cmath>

namespace qwell {

namespace {

// The numbers one evaluation uses, at one precision, kept per thread.
struct Workspace {
  mpfr_prec_t precision = 0;
  mpfi_t bO, c, s_c, f_s, x, m, t, u, slope, n;
  mpfr_t mid;
  void reset(mpfr_prec_t p) {
    if (precision == p) return;
    if (precision != 0) clear();
    for (mpfi_ptr v : {bO, c, s_c, f_s, x, m, t, u, slope, n}) mpfi_init2(v, p);
    mpfr_init2(mid, p);
    precision = p;
  }
  void clear() {
    for (mpfi_ptr v : {bO, c, s_c, f_s, x, m, t, u, slope, n}) mpfi_clear(v);
    mpfr_clear(mid);
  }
  Workspace() = default;
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
  ~Workspace() {
    if (precision != 0) clear();
  }
};

bool contains_zero(mpfi_srcptr v) { return mpfr_sgn(&v->left) <= 0 && mpfr_sgn(&v->right) >= 0; }

// Eq. (28) in s with the sign folded into c: g(s) = s^2 (s - beta Omega) + c.
void g_of(Workspace& k, mpfi_ptr out, mpfi_srcptr s) {
  mpfi_sub(k.t, s, k.bO);
  mpfi_mul(k.t, k.t, s);
  mpfi_mul(k.t, k.t, s);
  mpfi_add(out, k.t, k.c);
}

// g'(s) = s (3 s - 2 beta Omega).
void dg_of(Workspace& k, mpfi_ptr out, mpfi_srcptr s) {
  mpfi_mul_ui(k.t, s, 3);
  mpfi_mul_ui(k.u, k.bO, 2);
  mpfi_sub(k.t, k.t, k.u);
  mpfi_mul(out, k.t, s);
}

// One Newton step on k.x: N = m - g(m) / g'(x) into k.n. False when g'(x)
// contains 0.
bool newton(Workspace& k) {
  dg_of(k, k.slope, k.x);
  if (contains_zero(k.slope)) return false;
  mpfi_mid(k.mid, k.x);
  mpfi_set_fr(k.m, k.mid);
  g_of(k, k.u, k.m);
  mpfi_div(k.u, k.u, k.slope);
  mpfi_sub(k.n, k.m, k.u);
  return true;
}

}  // namespace

std::optional<MaximalEnergy> maximal_transient_energy_from_seed(const Interval& Omega, const Interval& f,
                                                                const WellParameters& w) {
  MaximalEnergy out;
  const auto* fv = f.backend().data();
  if (mpfr_sgn(&fv->left) < 0 || !(mpfr_sgn(&Omega.backend().data()->left) > 0)) return std::nullopt;
  if (mpfr_zero_p(&fv->right)) {  // f = 0: s = 0, as maximal_transient_energy
    out.xi = Interval(0);
    return out;
  }
  thread_local Workspace k;
  const mpfr_prec_t p = mpfi_get_prec(w.beta.backend().data());
  k.reset(p);
  const auto* beta = w.beta.backend().data();
  const auto* alpha = w.alpha.backend().data();
  // Eq. (22): f_s = 8 (beta Omega)^3 / (27 alpha); the branch is the side of f_s.
  mpfi_mul(k.bO, beta, Omega.backend().data());
  mpfi_mul(k.f_s, k.bO, k.bO);
  mpfi_mul(k.f_s, k.f_s, k.bO);
  mpfi_mul_ui(k.f_s, k.f_s, 8);
  mpfi_mul_ui(k.t, alpha, 27);
  mpfi_div(k.f_s, k.f_s, k.t);
  bool pi_branch = false;
  if (mpfr_cmp(&fv->right, &k.f_s->left) < 0)
    pi_branch = true;
  else if (!(mpfr_cmp(&fv->left, &k.f_s->right) > 0))
    return std::nullopt;
  out.mechanism = pi_branch ? Mechanism::maximum_pi : Mechanism::maximum_zero;
  // c = +- (alpha/2) f; the saddle s_c = 2 beta Omega / 3.
  mpfi_mul(k.c, alpha, fv);
  mpfi_div_2ui(k.c, k.c, 1);
  if (!pi_branch) mpfi_neg(k.c, k.c);
  mpfi_mul_ui(k.s_c, k.bO, 2);
  mpfi_div_ui(k.s_c, k.s_c, 3);

  // The seed: MMpi the smallest positive root of the cubic, MM0 the largest.
  const auto roots = boost::math::tools::cubic_roots(1.0, -mpfi_get_d(k.bO), 0.0, mpfi_get_d(k.c));
  double seed = std::nan("");
  for (double r : roots) {
    if (!std::isfinite(r) || !(r > 0)) continue;
    if (std::isnan(seed) || (pi_branch ? r < seed : r > seed)) seed = r;
  }
  if (!std::isfinite(seed)) return std::nullopt;
  // Y = seed (1 +- 2^-40): far wider than the seed's error where the root is
  // simple and well separated, which is where this pass is meant to decide.
  mpfr_set_d(k.mid, seed, MPFR_RNDN);  // exact: p >= 53
  mpfi_set_fr(k.x, k.mid);
  mpfr_mul_2si(k.mid, k.mid, -40, MPFR_RNDU);
  mpfi_increase(k.x, k.mid);
  // Inside the branch's bracket, where g is monotone.
  if (pi_branch ? !(mpfr_sgn(&k.x->left) > 0 && mpfr_cmp(&k.x->right, &k.s_c->left) < 0)
                : !(mpfr_cmp(&k.x->left, &k.s_c->right) > 0))
    return std::nullopt;
  // The proof: N(Y) strictly inside Y.
  if (!newton(k) || !(mpfr_cmp(&k.n->left, &k.x->left) > 0 && mpfr_cmp(&k.n->right, &k.x->right) < 0))
    return std::nullopt;
  mpfi_swap(k.x, k.n);
  // Narrowing: N(X) ∩ X keeps the one root; stop when a step gains little.
  for (int step = 0; step < 8; ++step) {
    mpfi_diam_abs(k.mid, k.x);
    // Within 2^8 units of the last bit: at the working precision already.
    if (mpfr_zero_p(k.mid) || mpfr_get_exp(k.mid) < mpfr_get_exp(&k.x->right) + 8 - static_cast<long>(p)) break;
    const double before = mpfr_get_d(k.mid, MPFR_RNDU);
    if (!newton(k)) break;
    mpfi_intersect(k.n, k.n, k.x);
    if (mpfi_is_empty(k.n)) return std::nullopt;  // cannot happen: the root is in both
    mpfi_swap(k.x, k.n);
    mpfi_diam_abs(k.mid, k.x);
    if (!(mpfr_get_d(k.mid, MPFR_RNDU) < 0.5 * before)) break;
  }
  // The well's edge s = 1 (xi clipped to 1 beyond it).
  if (mpfr_cmp_ui(&k.x->left, 1) > 0) {
    out.escaped = true;
    out.xi = Interval(1);
    return out;
  }
  if (!(mpfr_cmp_ui(&k.x->right, 1) < 0)) return std::nullopt;
  Interval xi;
  mpfi_set_prec(xi.backend().data(), p);
  mpfi_sqr(xi.backend().data(), k.x);
  mpfi_sqr(xi.backend().data(), xi.backend().data());
  out.xi = xi;
  return out;
}

}  // namespace qwell
