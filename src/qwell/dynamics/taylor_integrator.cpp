#include "qwell/dynamics/taylor_integrator.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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
  TaylorSeries<S> series;
  series.resize(order, options.variational);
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

  while (t < t_end) {
    const S theta0 = forcing.Omega * t + forcing.phi;
    series.compute(forcing, theta0, q, p, options.variational ? &variation : nullptr);

    double rho = std::numeric_limits<double>::infinity();
    for (int j = order - 1; j <= order; ++j) {
      const double m = std::max(std::abs(as_double(series.q[j])), std::abs(as_double(series.p[j])));
      // A coefficient past double's range (high order, f or Omega large) would give rho = 0, a step that
      // never advances t: take its magnitude through its binary exponent instead.
      if (std::isinf(m)) rho = std::min(rho, std::exp(-std::max(log_magnitude(series.q[j]), log_magnitude(series.p[j])) / j));
      else if (m > 0) rho = std::min(rho, std::pow(m, -1.0 / j));
    }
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
    if (options.variational) {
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
