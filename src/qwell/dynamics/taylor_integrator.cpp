#include "qwell/dynamics/taylor_integrator.hpp"

#include "qwell/precision/fixed_limb_float.hpp"
#include "qwell/precision/scaled_fixed_point.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>

namespace qwell {

namespace {

double as_double(double x) { return x; }
double as_double(const Real& x) { return x.convert_to<double>(); }
// log |x|, also where x is beyond double's range (-inf at 0).
double log_magnitude(double x) { return std::log(std::abs(x)); }
double log_magnitude(const Real& x) {
  if (mpfr_zero_p(x.backend().data())) return -std::numeric_limits<double>::infinity();
  long exponent = 0;
  const double mantissa = mpfr_get_d_2exp(&exponent, x.backend().data(), MPFR_RNDN);
  return std::log(std::abs(mantissa)) + static_cast<double>(exponent) * std::log(2.0);
}
// Horner's rule for Real in place (mpfr_mul, then mpfr_add, into one variable): the same roundings as
// evaluate_polynomial's value * s + c[k], without two multiprecision temporaries per coefficient.
Real evaluate_polynomial(const std::vector<Real>& c, const Real& s) {
  Real value = c.back();
  mpfr_ptr v = value.backend().data();
  for (std::size_t k = c.size() - 1; k-- > 0;) {
    mpfr_mul(v, v, s.backend().data(), MPFR_RNDN);
    mpfr_add(v, v, c[k].backend().data(), MPFR_RNDN);
  }
  return value;
}
using qwell::evaluate_polynomial;

int root_bits(double) { return std::numeric_limits<double>::digits - 3; }
int root_bits(const Real& x) { return static_cast<int>(mpfr_get_prec(x.backend().data())) - 4; }

template <class S>
S energy(const S& q, const S& p) {
  const S q2 = q * q;
  return p * p / 2 + q2 * q2;  // H0, Eq. (4)
}

// The root of c(s) = target on [lo, hi], where c - target changes sign:
// Newton's method kept inside the bracket (Boost falls back to bisection).
template <class S>
S bracketed_root(const std::vector<S>& c, const S& target, const S& lo, const S& hi) {
  auto fn = [&](const S& s) -> std::pair<S, S> {
    return {evaluate_polynomial(c, s) - target, evaluate_derivative(c, s)};
  };
  std::uintmax_t iterations = 200;
  const S guess = (lo + hi) / 2;
  return boost::math::tools::newton_raphson_iterate(fn, guess, lo, hi, root_bits(lo), iterations);
}

// The first variation (u, v)' = (v, -12 q^2 u), Eq. (2) linearised, in double
// precision beside a trajectory computed at a higher precision: q^2's
// coefficients are rounded to double and the two columns' recurrences run
// there. The variation only measures the run's sensitivity (the growth that
// sets the next run's digits, printed to one decimal); it never feeds back
// into q and p, so computing it in double leaves every bit of the trajectory
// as it was, at a fraction of the cost of two more Cauchy products at the
// trajectory's precision.
struct DoubleVariation {
  std::vector<double> square;
  std::array<std::vector<double>, 2> u, v;
  std::array<double, 4> state{1, 0, 0, 1};  // by columns (u0, v0, u1, v1)

  void resize(int order) {
    const auto size = static_cast<std::size_t>(order + 1);
    square.assign(size, 0);
    for (int c = 0; c < 2; ++c) {
      u[c].assign(size, 0);
      v[c].assign(size, 0);
    }
  }
  template <class S>
  void compute(const TaylorSeries<S>& series) {
    const int order = series.order;
    for (int k = 0; k < order; ++k) square[static_cast<std::size_t>(k)] = as_double(series.square[static_cast<std::size_t>(k)]);
    for (int c = 0; c < 2; ++c) {
      auto& uc = u[static_cast<std::size_t>(c)];
      auto& vc = v[static_cast<std::size_t>(c)];
      uc[0] = state[static_cast<std::size_t>(2 * c)];
      vc[0] = state[static_cast<std::size_t>(2 * c + 1)];
      for (int k = 0; k < order; ++k) {
        double acc = 0;
        for (int i = 0; i <= k; ++i) acc += square[static_cast<std::size_t>(i)] * uc[static_cast<std::size_t>(k - i)];
        uc[static_cast<std::size_t>(k + 1)] = vc[static_cast<std::size_t>(k)] / (k + 1);
        vc[static_cast<std::size_t>(k + 1)] = -12 * acc / (k + 1);
      }
    }
  }
  void advance(double s) {
    for (int c = 0; c < 2; ++c) {
      state[static_cast<std::size_t>(2 * c)] = evaluate_polynomial(u[static_cast<std::size_t>(c)], s);
      state[static_cast<std::size_t>(2 * c + 1)] = evaluate_polynomial(v[static_cast<std::size_t>(c)], s);
    }
  }
};

// Eq. (2)'s recurrences on the scaled series Q_k = q_k lambda^k, P_k = p_k lambda^k
// (lambda = 2^-sigma, a power of two below the radius of convergence), in
// fixed point (ScaledFixedPoint): every Cauchy sum unrounded (its products
// short by what cannot reach 2^(-F), tapered further by `taper`), one rounding
// per coefficient, absolute error ~2^(-F) with F >= the run's bits + 40.
//   S_k = sum Q_i Q_(k-i),  C_k = sum S_i Q_(k-i),
//   Q_(k+1) = lambda P_k / (k+1),  P_(k+1) = lambda (F_k lambda^k - 4 C_k) / (k+1).
// The unscaled coefficients q_k = Q_k 2^(sigma k) are then rounded to the
// run's precision. A coefficient's error contributes at most 2^(-F) (h /
// lambda)^k to the step's value, so the step must stay below lambda: the
// caller checks h <= lambda, and compute() reports an overflow (lambda above
// the radius); either way the caller recomputes the step by MPFR.
struct FixedPointSeries {
  ScaledFixedPoint x;  // Q_0..Q_N, P_0..P_N, S_0..S_(N-1), F (the forcing term)
  int order = 0;
  mpfr_t scratch, value;
  mpz_t integer;

  FixedPointSeries(int n, mpfr_prec_t bits) : order(n) {
    x.resize(3 * n + 3, static_cast<long>(bits) + 40);
    mpfr_init2(scratch, bits);
    mpfr_init2(value, bits);
    mpz_init2(integer, static_cast<mp_bitcnt_t>(bits + 256));
  }
  ~FixedPointSeries() {
    mpfr_clear(scratch);
    mpfr_clear(value);
    mpz_clear(integer);
  }
  FixedPointSeries(const FixedPointSeries&) = delete;
  FixedPointSeries& operator=(const FixedPointSeries&) = delete;

  int Q(int k) const { return k; }
  int P(int k) const { return order + 1 + k; }
  int S(int k) const { return 2 * order + 2 + k; }
  int F() const { return 3 * order + 2; }

  // taper: the step h is at most lambda 2^-taper (the caller checks it once h is known), so coefficient
  // k + 1's error weighs at most 2^(-taper (k + 1)) in the step's value: the sums giving it are taken
  // to an absolute 2^(-F + taper (k + 1) - kTaperGuard) (ScaledFixedPoint::drop_low_limbs), kTaperGuard
  // covering the sum of k + 1 products' truncation errors (each below 2^(64 drop - F + 8), k + 1 < 2^9
  // of them at the orders used: 2^(64 drop - F + 17)).
  static constexpr double kTaperGuard = 24;
  bool compute(TaylorSeries<Real>& series, const Forcing<Real>& forcing, const Real& theta0, const Real& q0,
               const Real& p0, unsigned sigma, double taper = 0) {
    using std::cos;
    using std::sin;
    if (!x.set(Q(0), q0.backend().data(), 0, scratch, integer)) return false;
    if (!x.set(P(0), p0.backend().data(), 0, scratch, integer)) return false;
    const Real c0 = cos(theta0), s0 = sin(theta0);
    const std::array<Real, 4> cycle = forcing.phase == ForcingPhase::cosine ? std::array<Real, 4>{c0, -s0, -c0, s0}
                                                                            : std::array<Real, 4>{s0, c0, -s0, -c0};
    Real amplitude = forcing.f;  // f Omega^k / k!
    for (int k = 0; k < order; ++k) {
      const auto divisor = static_cast<mp_limb_t>(k + 1);
      x.drop_low_limbs(static_cast<int>(std::max(0.0, std::floor((taper * (k + 1) - kTaperGuard) / 64))));
      x.clear_sum();  // S_k, by the symmetry of the sum
      for (int i = 0; 2 * i < k; ++i) x.add_product(Q(i), Q(k - i));
      x.shift_sum(1);
      if (k % 2 == 0) x.add_square(Q(k / 2));
      if (!x.store_sum(S(k))) return false;
      mpfr_mul(value, amplitude.backend().data(), cycle[static_cast<std::size_t>(k % 4)].backend().data(), MPFR_RNDN);
      if (!x.set(F(), value, -static_cast<long>(sigma) * k, scratch, integer)) return false;
      x.clear_sum();  // P_(k+1) from C_k, untapered
      for (int i = 0; i <= k; ++i) x.add_product(S(i), Q(k - i));
      x.drop_low_limbs(0);
      x.shift_sum(2);
      x.negate_sum();
      x.add_value(F());
      if (!x.store_sum(P(k + 1), sigma, divisor)) return false;
      x.clear_sum();
      x.add_value(P(k));
      if (!x.store_sum(Q(k + 1), sigma, divisor)) return false;
      mpfr_mul(amplitude.backend().data(), amplitude.backend().data(), forcing.Omega.backend().data(), MPFR_RNDN);
      mpfr_div_ui(amplitude.backend().data(), amplitude.backend().data(), static_cast<unsigned long>(k + 1), MPFR_RNDN);
    }
    for (int k = 0; k <= order; ++k) {
      x.get(Q(k), series.q[static_cast<std::size_t>(k)].backend().data(), static_cast<long>(sigma) * k);
      x.get(P(k), series.p[static_cast<std::size_t>(k)].backend().data(), static_cast<long>(sigma) * k);
    }
    return true;
  }
};

// The MPFR series of a run (TaylorSeries<Real>::compute, QuarticWellRightHandSide<Real>) with its two
// Cauchy sums, S_k = sum q_i q_(k-i) and C_k = sum S_i q_(k-i), in FixedLimbFloat: the same operations in
// the same order, each rounded as MPFR rounds it (fixed_limb_float.hpp), so every coefficient has the
// bits TaylorSeries<Real> gives it; the O(order) rest (the forcing's coefficients, -4 C_k, the divisions)
// stays in MPFR as it was. compute() returns false when an exponent leaves FixedLimbFloat's range; the
// caller then computes the step by TaylorSeries<Real>.
class LowerRunSeries {
 public:
  virtual ~LowerRunSeries() = default;
  virtual bool compute(TaylorSeries<Real>& series, const Forcing<Real>& forcing, const Real& theta0, const Real& q0,
                       const Real& p0) = 0;
};

template <int N>
class FixedLimbSeries final : public LowerRunSeries {
 public:
  FixedLimbSeries(int order, mpfr_prec_t bits)
      : arithmetic_(bits), q_(static_cast<std::size_t>(order + 1)), square_(static_cast<std::size_t>(order + 1)) {
    mpfr_inits2(bits, cube_, forcing_, amplitude_, scratch_, static_cast<mpfr_ptr>(nullptr));
  }
  ~FixedLimbSeries() override { mpfr_clears(cube_, forcing_, amplitude_, scratch_, static_cast<mpfr_ptr>(nullptr)); }
  FixedLimbSeries(const FixedLimbSeries&) = delete;
  FixedLimbSeries& operator=(const FixedLimbSeries&) = delete;

  bool compute(TaylorSeries<Real>& series, const Forcing<Real>& forcing, const Real& theta0, const Real& q0,
               const Real& p0) override {
    using std::cos;
    using std::sin;
    using Arithmetic = FixedLimbArithmetic<N>;
    arithmetic_.out_of_range = false;
    series.q[0] = q0;
    series.p[0] = p0;
    const Real c0 = cos(theta0), s0 = sin(theta0);  // as QuarticWellRightHandSide::start
    // g^(k)(theta0) cycles with period 4: cos -> (c, -s, -c, s), sin -> (s, c, -s, -c).
    const Real minus_c0 = -c0, minus_s0 = -s0;
    const std::array<mpfr_srcptr, 4> g =
        forcing.phase == ForcingPhase::cosine
            ? std::array<mpfr_srcptr, 4>{c0.backend().data(), minus_s0.backend().data(), minus_c0.backend().data(),
                                         s0.backend().data()}
            : std::array<mpfr_srcptr, 4>{s0.backend().data(), c0.backend().data(), minus_s0.backend().data(),
                                         minus_c0.backend().data()};
    mpfr_set(amplitude_, forcing.f.backend().data(), MPFR_RNDN);  // f Omega^k / k!
    typename Arithmetic::Number acc, product;
    for (int k = 0; k < series.order; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      arithmetic_.from_mpfr(q_[uk], series.q[uk].backend().data());
      Arithmetic::set_zero(acc);
      for (int i = 0; 2 * i < k; ++i) {
        arithmetic_.multiply(product, q_[static_cast<std::size_t>(i)], q_[static_cast<std::size_t>(k - i)]);
        arithmetic_.add(acc, acc, product);
      }
      arithmetic_.twice(acc);
      if (k % 2 == 0) {
        arithmetic_.multiply(product, q_[uk / 2], q_[uk / 2]);
        arithmetic_.add(acc, acc, product);
      }
      square_[uk] = acc;
      if (!arithmetic_.to_mpfr(series.square[uk].backend().data(), acc)) return false;
      Arithmetic::set_zero(acc);
      for (int i = 0; i <= k; ++i) {
        arithmetic_.multiply(product, square_[static_cast<std::size_t>(i)], q_[static_cast<std::size_t>(k - i)]);
        arithmetic_.add(acc, acc, product);
      }
      if (!arithmetic_.to_mpfr(cube_, acc)) return false;
      const auto divisor = static_cast<unsigned long>(k + 1);
      mpfr_mul(forcing_, amplitude_, g[uk % 4], MPFR_RNDN);
      mpfr_mul(amplitude_, amplitude_, forcing.Omega.backend().data(), MPFR_RNDN);
      mpfr_div_ui(amplitude_, amplitude_, divisor, MPFR_RNDN);
      mpfr_mul_2ui(cube_, cube_, 2, MPFR_RNDN);  // 4 C_k, exact
      mpfr_sub(scratch_, forcing_, cube_, MPFR_RNDN);
      mpfr_div_ui(series.p[uk + 1].backend().data(), scratch_, divisor, MPFR_RNDN);
      mpfr_div_ui(series.q[uk + 1].backend().data(), series.p[uk].backend().data(), divisor, MPFR_RNDN);
    }
    return !arithmetic_.out_of_range;
  }

 private:
  FixedLimbArithmetic<N> arithmetic_;
  std::vector<typename FixedLimbArithmetic<N>::Number> q_, square_;
  mpfr_t cube_, forcing_, amplitude_, scratch_;
};

// The fixed-limb series for a run at `bits` (up to eight limbs), else none (the run keeps TaylorSeries).
std::unique_ptr<LowerRunSeries> lower_run_series(int order, mpfr_prec_t bits) {
  return for_limb_count<LowerRunSeries, FixedLimbSeries>(bits, order, bits);
}

constexpr double kMaxStep = 1.0;        // the forcing's series is entire; keep steps bounded anyway
constexpr int kTurningPointProbes = 4;  // sign probes of p per step; p's zeros are ~1 time unit apart
constexpr double kRenormalise = 1e50;   // rescale the first variation past this size

}  // namespace

int taylor_order(long digits) {
  return static_cast<int>(std::ceil(static_cast<double>(digits) * std::log(10.0) / 2)) + 1;
}

template <class S>
Trajectory<S> integrate_taylor(const Forcing<S>& forcing, const S& q0, const S& p0, const S& t_end,
                               const IntegrationOptions& options) {
  using std::abs;
  using std::floor;
  const int order = taylor_order(options.digits);
  // double's own run keeps its variation in the series; a higher-precision
  // run keeps it in double beside the trajectory (DoubleVariation).
  constexpr bool variation_in_double = !std::is_same_v<S, double>;
  TaylorSeries<S> series;
  series.resize(order, options.variational && !variation_in_double);
  DoubleVariation double_variation;
  if (options.variational && variation_in_double) double_variation.resize(order);
  const S pi = boost::math::constants::pi<S>();
  // The forcing vanishes where theta - offset is a multiple of pi; there H0' = p g = 0.
  const S offset = forcing.phase == ForcingPhase::cosine ? S(pi / 2) : S(0);
  const double safety = std::exp(-2.0 - 0.7 / (order - 1));

  Trajectory<S> out;
  out.order = order;
  out.max_abs_q = abs(q0);
  out.max_energy = energy(q0, p0);
  out.t_max_energy = 0;
  out.max_energy_to_checkpoint = out.max_energy;
  const S checkpoint = options.energy_checkpoint;
  S t = 0, q = q0, p = p0;
  std::array<S, 4> variation{S(1), S(0), S(0), S(1)};
  double log10_scale = 0;
  long next_sample = 0;

  auto note_energy = [&](const S& e, const S& at) {
    if (options.energy_checkpoint >= 0 && at <= checkpoint && e > out.max_energy_to_checkpoint)
      out.max_energy_to_checkpoint = e;
    if (e > out.max_energy) {
      out.max_energy = e;
      out.t_max_energy = at;
    }
  };

  // The radius of convergence, estimated from the last two coefficients.
  auto radius = [&] {
    double rho = std::numeric_limits<double>::infinity();
    for (int j = order - 1; j <= order; ++j) {
      const double m = std::max(std::abs(as_double(series.q[j])), std::abs(as_double(series.p[j])));
      // A coefficient past double's range (high order, f or Omega large) would give rho = 0, a step that
      // never advances t: take its magnitude through its binary exponent instead.
      if (std::isinf(m)) rho = std::min(rho, std::exp(-std::max(log_magnitude(series.q[j]), log_magnitude(series.p[j])) / j));
      else if (m > 0) rho = std::min(rho, std::pow(m, -1.0 / j));
    }
    return rho;
  };
  std::unique_ptr<FixedPointSeries> fixed_point;
  std::unique_ptr<LowerRunSeries> fixed_limbs;  // MPFR's series, bit for bit, at a fraction of the cost
  if constexpr (!std::is_same_v<S, double>) {
    if (options.scaled_fixed_point && !options.variational)
      fixed_point = std::make_unique<FixedPointSeries>(order, mpfr_get_prec(series.q[0].backend().data()));
    if (options.fixed_limbs) fixed_limbs = lower_run_series(order, mpfr_get_prec(series.q[0].backend().data()));
  }
  // The series by MPFR's arithmetic: by fixed limbs where they reach, else TaylorSeries.
  auto mpfr_series = [&](const S& theta0, const std::array<S, 4>* variation_in_series) {
    if constexpr (!std::is_same_v<S, double>) {
      if (fixed_limbs && !variation_in_series && fixed_limbs->compute(series, forcing, theta0, q, p)) return;
    }
    series.compute(forcing, theta0, q, p, variation_in_series);
  };
  double previous_rho = std::numeric_limits<double>::infinity();

  while (t < t_end) {
    const S theta0 = forcing.Omega * t + forcing.phi;
    bool by_fixed_point = false;
    double lambda = 1;  // the fixed point's scale, 2^-sigma <= min(1, previous rho / 2)
    double taper = 0;   // bits per order the fixed point's sums may drop (h <= lambda 2^-taper)
    int sigma = 0;
    if constexpr (!std::is_same_v<S, double>) {
      // A scale far below one (a step of 2^-60) is left to MPFR.
      if (fixed_point && previous_rho > 0x1p-60) {
        sigma = previous_rho >= 2 ? 0 : -static_cast<int>(std::floor(std::log2(previous_rho / 2)));
        lambda = std::ldexp(1.0, -sigma);
        // The step this rho predicts, with room for the next rho to be 20% larger.
        const double predicted = std::min(previous_rho * safety, kMaxStep) * 1.2 / lambda;
        taper = predicted < 1 ? -std::log2(predicted) : 0;
        by_fixed_point = fixed_point->compute(series, forcing, theta0, q, p, static_cast<unsigned>(sigma), taper);
      }
    }
    if (!by_fixed_point) mpfr_series(theta0, options.variational && !variation_in_double ? &variation : nullptr);
    if (options.variational && variation_in_double) double_variation.compute(series);

    double rho = radius();
    bool redo_overflowed = false;
    if constexpr (!std::is_same_v<S, double>) {
      if (by_fixed_point && taper > 0 && std::min(rho * safety, kMaxStep) > lambda * std::exp2(-taper)) {
        // The step is longer than the taper allowed: redo untapered (the scale's check follows).
        by_fixed_point = fixed_point->compute(series, forcing, theta0, q, p, static_cast<unsigned>(sigma), 0);
        if (by_fixed_point) rho = radius();
        else redo_overflowed = true;
      }
    }
    if ((by_fixed_point && std::min(rho * safety, kMaxStep) > lambda) || redo_overflowed) {
      // The scale was above the step: redo by MPFR.
      mpfr_series(theta0, nullptr);
      rho = radius();
    }
    previous_rho = rho;
    S h = std::min(rho * safety, kMaxStep);
    if (t + h >= t_end) h = t_end - t;

    // Turning points of this step's polynomial, in order.
    std::vector<S> nodes;
    S a = 0, pa = p;
    for (int i = 1; i <= kTurningPointProbes; ++i) {
      const S b = h * i / kTurningPointProbes;
      const S pb = evaluate_polynomial(series.p, b);
      if (pb == 0 && b < h) {
        nodes.push_back(b);
      } else if ((pa < 0 && pb > 0) || (pa > 0 && pb < 0)) {
        nodes.push_back(bracketed_root(series.p, S(0), a, b));
      }
      a = b;
      pa = pb;
    }
    nodes.push_back(h);

    // The first node where |q| >= 1: the crossing lies between it and the
    // node before, where q is monotone (no turning point in between).
    S limit = h;  // the part of the step the trajectory actually covers
    S previous = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const S qn = evaluate_polynomial(series.q, nodes[i]);
      if (abs(qn) >= 1) {
        const S side = qn > 0 ? S(1) : S(-1);
        limit = bracketed_root(series.q, side, previous, nodes[i]);
        S beyond = abs(qn);
        for (std::size_t j = i + 1; j < nodes.size(); ++j)
          beyond = std::max(beyond, S(abs(evaluate_polynomial(series.q, nodes[j]))));
        out.escaped = true;
        out.overshoot = as_double(S(beyond - 1));
        break;
      }
      if (i + 1 < nodes.size()) {  // a turning point inside the step
        out.max_abs_q = std::max(out.max_abs_q, S(abs(qn)));
        note_energy(energy(qn, S(0)), S(t + nodes[i]));
      }
      previous = nodes[i];
    }
    if (out.escaped) {
      // Turning points at or after the crossing are not on the trajectory.
      out.max_abs_q = 1;
    }

    // Zeros of the forcing inside the covered part: local extrema of H0.
    {
      S k = floor((theta0 - offset) / pi) + 1;
      for (;;) {
        const S s = (offset + k * pi - theta0) / forcing.Omega;
        if (s > limit || forcing.f == 0) break;
        note_energy(energy(evaluate_polynomial(series.q, s), evaluate_polynomial(series.p, s)), S(t + s));
        k += 1;
      }
    }

    // The checkpoint is an end of the interval its maximum is taken over.
    if (options.energy_checkpoint >= 0 && checkpoint > t && checkpoint <= t + limit) {
      const S s = checkpoint - t;
      note_energy(energy(evaluate_polynomial(series.q, s), evaluate_polynomial(series.p, s)), checkpoint);
    }

    if (options.sample_interval > 0) {
      for (;;) {
        const S ts = S(options.sample_interval) * S(static_cast<double>(next_sample));
        if (ts > t + limit) break;
        const S s = ts - t;
        out.samples.push_back({as_double(ts), as_double(evaluate_polynomial(series.q, s)),
                               as_double(evaluate_polynomial(series.p, s))});
        ++next_sample;
      }
    }

    const S q_next = evaluate_polynomial(series.q, limit), p_next = evaluate_polynomial(series.p, limit);
    if (options.variational && variation_in_double) {
      double_variation.advance(as_double(limit));
      double largest = 0;
      for (const double x : double_variation.state) largest = std::max(largest, std::abs(x));
      if (largest > kRenormalise) {
        for (double& x : double_variation.state) x /= largest;
        log10_scale += std::log10(largest);
      }
    } else if (options.variational) {
      double largest = 0;
      for (int c = 0; c < 2; ++c) {
        variation[static_cast<std::size_t>(2 * c)] = evaluate_polynomial(series.u[c], limit);
        variation[static_cast<std::size_t>(2 * c + 1)] = evaluate_polynomial(series.v[c], limit);
      }
      for (const S& x : variation) largest = std::max(largest, std::abs(as_double(x)));
      if (largest > kRenormalise) {
        for (S& x : variation) x /= largest;
        log10_scale += std::log10(largest);
      }
    }
    q = q_next;
    p = p_next;
    t += limit;
    ++out.steps;
    if (!out.escaped) out.max_abs_q = std::max(out.max_abs_q, S(abs(q)));
    note_energy(energy(q, p), t);
    if (out.escaped) break;  // Eq. (3): the model ends at the well's edge
  }
  out.t_end = t;
  out.q_end = q;
  out.p_end = p;
  if (options.variational) {
    double largest = 0;
    if (variation_in_double)
      for (const double x : double_variation.state) largest = std::max(largest, std::abs(x));
    else
      for (const S& x : variation) largest = std::max(largest, std::abs(as_double(x)));
    out.log10_variational_growth = log10_scale + std::log10(largest);
  }
  return out;
}

template Trajectory<double> integrate_taylor<double>(const Forcing<double>&, const double&, const double&,
                                                     const double&, const IntegrationOptions&);
template Trajectory<Real> integrate_taylor<Real>(const Forcing<Real>&, const Real&, const Real&, const Real&,
                                                 const IntegrationOptions&);

}  // namespace qwell
