/* The comparison that bench/constants_vs_baseline.sh times `qwell constants`
 * against: the ten constants of `qwell constants` as Arb balls, each printed
 * correctly rounded to DIGITS significant digits (the rounding is decided
 * from the ball, else the whole table is recomputed at a higher precision),
 * with the radius around the printed value.
 *
 *   arb_constants DIGITS one   one route per constant (qwell's primary routes)
 *   arb_constants DIGITS all   every route qwell runs at DIGITS (same digit
 *                              limits), each extra route checked for overlap,
 *                              the value the intersection
 *
 * Built by the bench script only (Debian libflint-arb-dev); not part of qwell.
 * Exit 0 when every value is decided and every pair of routes overlaps. */
#include <arb.h>
#include <acb.h>
#include <acb_elliptic.h>
#include <acb_modular.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kGammaMaxDigits = 3000, kThetaMaxDigits = 200000, kComplexNomeMaxDigits = 10000 };

static long digits;
static int all_routes;
static int disagreements;

/* Folds route `r` into `value` (first route: copy), counting disagreements. */
static void fold(arb_t value, int* have, const arb_t r, const char* name) {
  if (!*have) {
    arb_set(value, r);
    *have = 1;
    return;
  }
  if (!arb_overlaps(value, r)) {
    fprintf(stderr, "%s: routes disagree\n", name);
    ++disagreements;
    return;
  }
  arb_intersection(value, value, r, 2 * (slong)arb_bits(value) + 64);
}

/* Interval Newton on g(x) = 0: point Newton at doubling precision from x0,
 * then one certified step over a ball around the iterate. */
typedef void (*newton_fn)(arb_t g, arb_t dg, const arb_t x, void* param, slong prec);

static int certified_root(arb_t root, newton_fn f, void* param, double x0, slong prec) {
  slong steps[64], n = 0;
  for (slong p = prec; p > 40 && n < 64; p = p / 2 + 8) steps[n++] = p;
  arb_t x, g, dg, ball;
  arb_init(x); arb_init(g); arb_init(dg); arb_init(ball);
  arb_set_d(x, x0);
  for (int i = 0; i < 6; ++i) { /* double-precision start */
    f(g, dg, x, param, 64);
    arb_div(g, g, dg, 64);
    arb_sub(x, x, g, 64);
    mag_zero(arb_radref(x));
  }
  for (slong i = n - 1; i >= 0; --i) {
    f(g, dg, x, param, steps[i]);
    arb_div(g, g, dg, steps[i]);
    arb_sub(x, x, g, steps[i]);
    mag_zero(arb_radref(x));
  }
  /* Certify: N(X) = m - g(m)/g'(X) strictly inside X proves one root in N(X). */
  int ok = 0;
  for (int attempt = 0; attempt < 4 && !ok; ++attempt) {
    f(g, dg, x, param, prec);
    mag_t r;
    mag_init(r);
    arb_get_mag(r, g);
    mag_mul_2exp_si(r, r, 2 + 4 * attempt);
    mag_t ulp;
    mag_init(ulp);
    mag_set_ui_2exp_si(ulp, 1, arf_abs_bound_lt_2exp_si(arb_midref(x)) - prec + 4 + 4 * attempt);
    mag_add(r, r, ulp);
    arb_set(ball, x);
    mag_set(arb_radref(ball), r);
    arb_t gm, dX;
    arb_init(gm); arb_init(dX);
    f(gm, dX, ball, param, prec);
    f(gm, dg, x, param, prec);
    arb_div(gm, gm, dX, prec);
    arb_sub(gm, x, gm, prec);
    if (arb_contains_interior(ball, gm)) {
      arb_set(root, gm);
      ok = 1;
    }
    arb_clear(gm); arb_clear(dX);
    mag_clear(r); mag_clear(ulp);
  }
  arb_clear(x); arb_clear(g); arb_clear(dg); arb_clear(ball);
  return ok;
}

struct coefficients { arb_t beta, alpha; };

/* xi_s(Omega) - 1 = (2 beta Omega / 3)^4 - 1, Eq. (20). */
static void saddle_energy_minus_one(arb_t g, arb_t dg, const arb_t w, void* param, slong prec) {
  struct coefficients* c = param;
  arb_t t;
  arb_init(t);
  arb_mul(t, c->beta, w, prec);
  arb_mul_ui(t, t, 2, prec);
  arb_div_ui(t, t, 3, prec);
  arb_pow_ui(g, t, 4, prec);
  arb_mul_ui(dg, g, 4, prec);
  arb_div(dg, dg, w, prec);
  arb_sub_ui(g, g, 1, prec);
  arb_clear(t);
}

/* f_m0(Omega) - f_s(Omega) = 2 (1 - beta Omega)/alpha - 8 beta^3 Omega^3/(27 alpha), Eqs. (29), (22). */
static void mm0_minus_saddle(arb_t g, arb_t dg, const arb_t w, void* param, slong prec) {
  struct coefficients* c = param;
  arb_t bw, fs, t;
  arb_init(bw); arb_init(fs); arb_init(t);
  arb_mul(bw, c->beta, w, prec);
  arb_pow_ui(fs, bw, 3, prec);
  arb_mul_ui(fs, fs, 8, prec);
  arb_div_ui(fs, fs, 27, prec);
  arb_div(fs, fs, c->alpha, prec);
  arb_sub_ui(t, bw, 1, prec);
  arb_neg(t, t);
  arb_mul_ui(t, t, 2, prec);
  arb_div(t, t, c->alpha, prec);
  arb_sub(g, t, fs, prec);
  arb_mul_ui(t, c->beta, 2, prec);
  arb_div(t, t, c->alpha, prec);
  arb_mul_ui(dg, fs, 3, prec);
  arb_div(dg, dg, w, prec);
  arb_add(dg, dg, t, prec);
  arb_neg(dg, dg);
  arb_clear(bw); arb_clear(fs); arb_clear(t);
}

/* f_s(Omega) = 8 beta^3 Omega^3 / (27 alpha), Eq. (22). */
static void saddle_amplitude(arb_t f, const arb_t w, const arb_t beta, const arb_t alpha, slong prec) {
  arb_mul(f, beta, w, prec);
  arb_pow_ui(f, f, 3, prec);
  arb_mul_ui(f, f, 8, prec);
  arb_div_ui(f, f, 27, prec);
  arb_div(f, f, alpha, prec);
}

/* Prints x correctly rounded to `digits` significant digits with the radius
 * around the printed value into `out`; 0 when the ball does not decide. */
static int round_correctly(char** out, const arb_t x, slong prec) {
  if (arb_contains_zero(x)) return 0;
  long e = (long)floor(log10(fabs(arf_get_d(arb_midref(x), ARF_RND_NEAR))));
  for (int tries = 0; tries < 3; ++tries) {
    const long k = digits - 1 - e;
    arb_t scale, t, printed;
    fmpz_t z;
    arb_init(scale); arb_init(t); arb_init(printed);
    fmpz_init(z);
    arb_ui_pow_ui(scale, 10, (ulong)labs(k), prec + 64);
    if (k >= 0) arb_mul(t, x, scale, prec + 64);
    else arb_div(t, x, scale, prec + 64);
    arb_abs(t, t);
    arb_set_d(printed, 0.5);
    arb_add(t, t, printed, prec + 64);
    arb_floor(t, t, prec + 64);
    int decided = arb_get_unique_fmpz(z, t);
    int ok = 0;
    if (decided) {
      char* s = fmpz_get_str(NULL, 10, z);
      const long len = (long)strlen(s);
      if (len == digits) {
        /* radius: |x - z 10^-k| */
        arb_set_fmpz(printed, z);
        if (k >= 0) arb_div(printed, printed, scale, prec + 64);
        else arb_mul(printed, printed, scale, prec + 64);
        if (arf_sgn(arb_midref(x)) < 0) arb_neg(printed, printed);
        arb_sub(printed, x, printed, prec + 64);
        arf_t bound;
        arf_init(bound);
        arb_get_abs_ubound_arf(bound, printed, 32);
        arb_set_arf(printed, bound);
        char* radius = arb_get_str(printed, 3, ARB_STR_NO_RADIUS);
        const size_t n = (size_t)len + strlen(radius) + 64;
        *out = malloc(n);
        snprintf(*out, n, "%s%c.%se%ld +- %s", arf_sgn(arb_midref(x)) < 0 ? "-" : "", s[0], s + 1, e, radius);
        flint_free(radius);
        arf_clear(bound);
        ok = 1;
      } else {
        e += len > digits ? 1 : -1;
      }
      flint_free(s);
    }
    arb_clear(scale); arb_clear(t); arb_clear(printed);
    fmpz_clear(z);
    if (ok) return 1;
    if (!decided) return 0;
  }
  return 0;
}

enum { kConstants = 10 };
static const char* const kNames[kConstants] = {"K_inv_sqrt2", "K_i", "eta", "beta", "omega_coef",
                                                "alpha", "Omega_hat", "f_hat", "Omega_star", "f_star"};

/* The ten constants at `prec` bits; 1 when every value is decided. */
static int table(slong prec, char** printed) {
  arb_t v[kConstants], r, pi, sqrt2, one, t, agm_sqrt2, k_alt, q, cardano;
  for (int i = 0; i < kConstants; ++i) arb_init(v[i]);
  arb_init(r); arb_init(pi); arb_init(sqrt2); arb_init(one); arb_init(t); arb_init(agm_sqrt2);
  arb_init(k_alt); arb_init(q); arb_init(cardano);
  int have[kConstants] = {0};
  const int all = all_routes;

  arb_const_pi(pi, prec);
  arb_sqrt_ui(sqrt2, 2, prec);
  arb_one(one);

  /* K(1/sqrt2) = pi / (2 AGM(1, 1/sqrt2)) */
  arb_rsqrt_ui(t, 2, prec);
  arb_agm(r, one, t, prec);
  arb_mul_2exp_si(r, r, 1);
  arb_div(r, pi, r, prec);
  fold(v[0], &have[0], r, kNames[0]);
  if (all) {
    arb_agm(agm_sqrt2, one, sqrt2, prec); /* shared with K(i) */
    arb_mul(r, sqrt2, pi, prec);
    arb_div(r, r, agm_sqrt2, prec);
    arb_mul_2exp_si(r, r, -1);
    arb_set(k_alt, r);
    fold(v[0], &have[0], r, kNames[0]);
    if (digits <= kGammaMaxDigits) { /* Gamma(1/4)^2 / (4 sqrt(pi)) */
      fmpq_t quarter;
      fmpq_init(quarter);
      fmpq_set_si(quarter, 1, 4);
      arb_gamma_fmpq(r, quarter, prec);
      arb_sqr(r, r, prec);
      arb_sqrt(t, pi, prec);
      arb_div(r, r, t, prec);
      arb_mul_2exp_si(r, r, -2);
      fold(v[0], &have[0], r, kNames[0]);
      fmpq_clear(quarter);
    }
    if (digits <= kThetaMaxDigits) { /* (pi/2) theta_3(0, tau = i)^2 */
      acb_t t1, t2, t3, t4, z, tau;
      acb_init(t1); acb_init(t2); acb_init(t3); acb_init(t4); acb_init(z); acb_init(tau);
      acb_onei(tau);
      acb_modular_theta(t1, t2, t3, t4, z, tau, prec);
      arb_sqr(r, acb_realref(t3), prec);
      arb_mul(r, r, pi, prec);
      arb_mul_2exp_si(r, r, -1);
      fold(v[0], &have[0], r, kNames[0]);
      acb_clear(t1); acb_clear(t2); acb_clear(t3); acb_clear(t4); acb_clear(z); acb_clear(tau);
    }
  }
  /* K(i) = pi / (2 AGM(1, sqrt2)); K(1/sqrt2)/sqrt2 */
  if (!all) arb_agm(agm_sqrt2, one, sqrt2, prec);
  arb_mul_2exp_si(r, agm_sqrt2, 1);
  arb_div(r, pi, r, prec);
  fold(v[1], &have[1], r, kNames[1]);
  if (all) {
    arb_div(r, v[0], sqrt2, prec);
    fold(v[1], &have[1], r, kNames[1]);
  }
  /* eta = exp(-pi/2); sqrt(q), q = exp(-pi K'/K); complex nome */
  arb_mul_2exp_si(r, pi, -1);
  arb_neg(r, r);
  arb_exp(r, r, prec);
  fold(v[2], &have[2], r, kNames[2]);
  if (all) {
    arb_div(q, k_alt, v[0], prec);
    arb_mul(q, q, pi, prec);
    arb_neg(q, q);
    arb_exp(q, q, prec);
    arb_sqrt(r, q, prec);
    fold(v[2], &have[2], r, kNames[2]);
  }
  /* beta = 4 K / (3 pi); 4 sqrt2 K(i) / (3 pi) */
  arb_mul_ui(r, v[0], 4, prec);
  arb_div(r, r, pi, prec);
  arb_div_ui(r, r, 3, prec);
  fold(v[3], &have[3], r, kNames[3]);
  if (all) {
    arb_mul(r, v[1], sqrt2, prec);
    arb_mul_ui(r, r, 4, prec);
    arb_div(r, r, pi, prec);
    arb_div_ui(r, r, 3, prec);
    fold(v[3], &have[3], r, kNames[3]);
  }
  /* omega_coef = pi / K; 4 / (3 beta) */
  arb_div(r, pi, v[0], prec);
  fold(v[4], &have[4], r, kNames[4]);
  if (all) {
    arb_mul_ui(r, v[3], 3, prec);
    arb_ui_div(r, 4, r, prec);
    fold(v[4], &have[4], r, kNames[4]);
  }
  /* alpha = 2 pi eta / (K(i) (1 + eta^2)); 2 sqrt2 pi q^(1/2) / (K (1 + q)) */
  arb_sqr(t, v[2], prec);
  arb_add_ui(t, t, 1, prec);
  arb_mul(t, t, v[1], prec);
  arb_mul(r, pi, v[2], prec);
  arb_mul_2exp_si(r, r, 1);
  arb_div(r, r, t, prec);
  fold(v[5], &have[5], r, kNames[5]);
  if (all) {
    arb_add_ui(t, q, 1, prec);
    arb_mul(t, t, v[0], prec);
    arb_sqrt(r, q, prec);
    arb_mul(r, r, pi, prec);
    arb_mul(r, r, sqrt2, prec);
    arb_mul_2exp_si(r, r, 1);
    arb_div(r, r, t, prec);
    fold(v[5], &have[5], r, kNames[5]);
  }
  if (all && digits <= kComplexNomeMaxDigits) {
    /* Q = exp(-pi K'(i)/K(i)), K'(i) = K(m = 2) complex: eta = sqrt|Q|,
       alpha = Re[2 pi/(K(i) i) Q^(1/2)/(1 - Q)]  (A.5) */
    acb_t m, kp, Q, s, d;
    acb_init(m); acb_init(kp); acb_init(Q); acb_init(s); acb_init(d);
    acb_set_ui(m, 2);
    acb_elliptic_k(kp, m, prec);
    acb_div_arb(Q, kp, v[1], prec);
    acb_mul_arb(Q, Q, pi, prec);
    acb_neg(Q, Q);
    acb_exp(Q, Q, prec);
    acb_abs(r, Q, prec);
    arb_sqrt(r, r, prec);
    fold(v[2], &have[2], r, kNames[2]);
    acb_sqrt(s, Q, prec);
    acb_sub_ui(d, Q, 1, prec);
    acb_neg(d, d);
    acb_div(s, s, d, prec);
    acb_div_onei(s, s);
    acb_mul_arb(s, s, pi, prec);
    acb_div_arb(s, s, v[1], prec);
    acb_mul_2exp_si(s, s, 1);
    fold(v[5], &have[5], acb_realref(s), kNames[5]);
    acb_clear(m); acb_clear(kp); acb_clear(Q); acb_clear(s); acb_clear(d);
  }
  struct coefficients c;
  arb_init(c.beta); arb_init(c.alpha);
  arb_set(c.beta, v[3]);
  arb_set(c.alpha, v[5]);
  /* Omega_hat = 3 / (2 beta); root of xi_s = 1 */
  arb_mul_2exp_si(r, v[3], 1);
  arb_ui_div(r, 3, r, prec);
  fold(v[6], &have[6], r, kNames[6]);
  arb_t omega_hat_root, omega_star_root;
  arb_init(omega_hat_root); arb_init(omega_star_root);
  int roots_ok = 1;
  if (all) {
    roots_ok &= certified_root(omega_hat_root, saddle_energy_minus_one, &c, 2.25, prec);
    fold(v[6], &have[6], omega_hat_root, kNames[6]);
  }
  /* f_hat = 1 / alpha; f_s(Omega_hat) */
  arb_ui_div(r, 1, v[5], prec);
  fold(v[7], &have[7], r, kNames[7]);
  if (all) {
    saddle_amplitude(r, omega_hat_root, v[3], v[5], prec);
    fold(v[7], &have[7], r, kNames[7]);
  }
  /* Omega* = (3/beta)(c/2 - 1/(2c)), c = cbrt(1 + sqrt2); root of f_m0 = f_s */
  arb_add_ui(t, sqrt2, 1, prec);
  arb_root_ui(t, t, 3, prec);
  arb_inv(cardano, t, prec);
  arb_sub(cardano, t, cardano, prec);
  arb_mul_2exp_si(cardano, cardano, -1);
  arb_ui_div(r, 3, v[3], prec);
  arb_mul(r, r, cardano, prec);
  fold(v[8], &have[8], r, kNames[8]);
  if (all) {
    roots_ok &= certified_root(omega_star_root, mm0_minus_saddle, &c, 1.25, prec);
    fold(v[8], &have[8], omega_star_root, kNames[8]);
  }
  /* f* = (8/alpha) y^3, y = c/2 - 1/(2c); f_s(Omega*) */
  arb_pow_ui(r, cardano, 3, prec);
  arb_mul_ui(r, r, 8, prec);
  arb_div(r, r, v[5], prec);
  fold(v[9], &have[9], r, kNames[9]);
  if (all) {
    saddle_amplitude(r, omega_star_root, v[3], v[5], prec);
    fold(v[9], &have[9], r, kNames[9]);
  }

  int decided = roots_ok;
  for (int i = 0; i < kConstants && decided; ++i) decided = round_correctly(&printed[i], v[i], prec);

  for (int i = 0; i < kConstants; ++i) arb_clear(v[i]);
  arb_clear(r); arb_clear(pi); arb_clear(sqrt2); arb_clear(one); arb_clear(t); arb_clear(agm_sqrt2);
  arb_clear(k_alt); arb_clear(q); arb_clear(cardano); arb_clear(c.beta); arb_clear(c.alpha);
  arb_clear(omega_hat_root); arb_clear(omega_star_root);
  return decided;
}

int main(int argc, char** argv) {
  if (argc != 3 || (strcmp(argv[2], "one") != 0 && strcmp(argv[2], "all") != 0)) {
    fprintf(stderr, "usage: arb_constants DIGITS one|all\n");
    return 2;
  }
  digits = atol(argv[1]);
  all_routes = strcmp(argv[2], "all") == 0;
  slong prec = (slong)((double)digits * 3.3219280948873623) + 32;
  char* printed[kConstants] = {0};
  for (int attempt = 0; attempt < 6; ++attempt) {
    if (table(prec, printed)) {
      for (int i = 0; i < kConstants; ++i) {
        printf("%s %s\n", kNames[i], printed[i]);
        free(printed[i]);
      }
      flint_cleanup();
      return disagreements ? 1 : 0;
    }
    for (int i = 0; i < kConstants; ++i) {
      free(printed[i]);
      printed[i] = NULL;
    }
    prec += 64L << (2 * attempt);
  }
  fprintf(stderr, "undecided\n");
  return 1;
}
