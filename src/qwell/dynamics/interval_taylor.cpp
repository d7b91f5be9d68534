#include "qwell/dynamics/interval_taylor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {

Interval unit_interval_times(const Interval& h) {  // [0, h] for h >= 0
  Interval out = h;
  mpfi_put_si(out.backend().data(), 0);
  return out;
}

double magnitude(const Interval& x) {  // an estimate of max |x|, for step sizes only
  Real m;
  mpfi_mag(m.backend().data(), x.backend().data());
  return m.convert_to<double>();
}


// x_n(W, t) in doubles when they hold it, else by the MPFI series `scratch`.
IntervalVector2 remainder_coefficient(const IntervalForcing& forcing, const Interval& t, const IntervalVector2& W,
                                      IntervalSeries& scratch) {
  const int n = scratch.order;
  if (auto in_doubles = remainder_coefficient_in_doubles(forcing, t, W, n)) return *in_doubles;
  scratch.compute(forcing, t, W[0], W[1]);
  return {scratch.q[static_cast<std::size_t>(n)], scratch.p[static_cast<std::size_t>(n)]};
}

// log of the series' envelope at the step h: n log(h / rho), rho = min over
// j = n-1, n and both components of |x_j|^(-1/j); -inf when all vanish.
double log_envelope(const IntervalSeries& at_box, const Real& h) {
  const int n = at_box.order;
  double most = -std::numeric_limits<double>::infinity();
  for (const std::vector<Interval>* c : {&at_box.q, &at_box.p})
    for (int j = n - 1; j <= n; ++j) {
      const double m = magnitude((*c)[static_cast<std::size_t>(j)]);
      if (m > 0 && std::isfinite(m)) most = std::max(most, static_cast<double>(n) / j * std::log(m));
    }
  return n * std::log(h.convert_to<double>()) + most;
}

// The first allowance over the remainder the history predicts, as a power of
// two (an ulp of libm's log and exp stays out of W): at least 2^4 times it,
// and up to 2^24 times it while that stays 2^-32 below the width of W's
// polynomial part, where x_n(W) cannot feel it. Along the bench's runs the
// remainder over the envelope jumps from step to step by factors up to ~2^4
// at order 36-39 and up to ~2^22 at order 98 (Fig. 13); these margins pass
// 99-100 % of first attempts there.
constexpr long kFirstAllowanceMarginLog2 = 4;
constexpr long kWideAllowanceMarginLog2 = 24;
constexpr long kAllowanceBelowWidthLog2 = 32;

// e with 2^(e-1) <= diam(x) < 2^e (exact, from MPFR's exponent); a very
// negative number for a point.
long diameter_exponent(const Interval& x) {
  Real d;
  mpfi_diam_abs(d.backend().data(), x.backend().data());
  return mpfr_zero_p(d.backend().data()) || !mpfr_number_p(d.backend().data()) ? -100000
                                                                               : static_cast<long>(mpfr_get_exp(d.backend().data()));
}

}  // namespace

// TaylorSeries<DoubleInterval>: the recurrences of taylor_series.hpp with every operation widened
// outward, the forcing's g(theta), g'(theta) enclosed by MPFI at 64 bits from the exact inputs'
// enclosures (enough for doubles). Nothing when a value is not finite: products and sums of finite ends
// are finite or infinite, never NaN, and the first infinite end lands in a kept coefficient (a square,
// q_k, p_k or a forcing term), so a scan of them all catches every overflow. The remainder x_n(W)
// [0,h]^n is ~10^-digits of the step's range and as wide as itself (W spans the whole step), so 53 bits
// hold it as tightly as the working precision does.
std::optional<IntervalVector2> remainder_coefficient_in_doubles(const IntervalForcing& forcing, const Interval& t,
                                                                const IntervalVector2& W, int n) {
  mpfi_t theta, g;
  mpfi_init2(theta, 64);
  mpfi_init2(g, 64);
  mpfi_mul(theta, forcing.Omega.backend().data(), t.backend().data());
  mpfi_add(theta, theta, forcing.phi.backend().data());
  mpfi_cos(g, theta);
  const DoubleInterval c = DoubleInterval::enclosing(g);
  mpfi_sin(g, theta);
  const DoubleInterval s = DoubleInterval::enclosing(g);
  mpfi_clear(theta);
  mpfi_clear(g);
  const Forcing<DoubleInterval> in_doubles{DoubleInterval::enclosing(forcing.Omega), DoubleInterval::enclosing(forcing.f),
                                           DoubleInterval::enclosing(forcing.phi), forcing.phase};
  ForcingTerms<DoubleInterval> terms;
  terms.compute_from(in_doubles, c, s, n);
  TaylorSeries<DoubleInterval> series;
  series.resize(n, false);
  series.compute(in_doubles, DoubleInterval{}, DoubleInterval::enclosing(W[0]), DoubleInterval::enclosing(W[1]), nullptr,
                 &terms);
  for (int k = 0; k <= n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!series.q[i].finite() || !series.p[i].finite() || (k < n && (!series.square[i].finite() || !terms[k].finite())))
      return std::nullopt;
  }
  const auto last = static_cast<std::size_t>(n);
  return IntervalVector2{series.q[last].to_interval(W[0]), series.p[last].to_interval(W[1])};
}

void IntervalSeries::compute(const IntervalForcing& forcing, const Interval& t0, const Interval& q0,
                             const Interval& p0, const ForcingTerms<Interval>* forcing_terms) {
  static const std::array<Interval, 4> identity{Interval(1), Interval(0), Interval(0), Interval(1)};
  const Interval theta0 = forcing_terms ? Interval(0) : Interval(forcing.Omega * t0 + forcing.phi);
  variation_is_double_ = false;
  if (!variational || !variation_in_double_intervals) {
    TaylorSeries<Interval>::compute(forcing, theta0, q0, p0, variational ? &identity : nullptr, forcing_terms);
    return;
  }
  // q and p do not depend on the variation: their coefficients are the same bits either way.
  variational = false;
  TaylorSeries<Interval>::compute(forcing, theta0, q0, p0, nullptr, forcing_terms);
  variational = true;
  variation_is_double_ = double_variation();
  if (!variation_is_double_) TaylorSeries<Interval>::compute(forcing, theta0, q0, p0, &identity, &this->forcing_terms());
}

// (u, v)' = (v, -12 q^2 u), (k + 1) v_(k+1) = -12 sum_i (q^2)_i u_(k-i), (k + 1) u_(k+1) = v_k, as
// QuarticWellRightHandSide::variation, from enclosures of the box's (q^2)_i.
bool IntervalSeries::double_variation() {
  const auto size = static_cast<std::size_t>(order + 1);
  square_enclosure_.resize(size);
  for (int c = 0; c < 2; ++c) {
    double_u_[c].assign(size, DoubleInterval{});
    double_v_[c].assign(size, DoubleInterval{});
  }
  double_u_[0][0] = DoubleInterval::point(1);
  double_v_[1][0] = DoubleInterval::point(1);
  for (int k = 0; k < order; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    square_enclosure_[uk] = DoubleInterval::enclosing(square[uk]);
    if (!square_enclosure_[uk].finite()) return false;
    for (int c = 0; c < 2; ++c) {
      DoubleInterval acc;
      for (std::size_t i = 0; i <= uk; ++i) {
        const DoubleInterval term = square_enclosure_[i] * double_u_[c][uk - i];
        if (!term.finite()) return false;
        acc = acc + term;
      }
      double_v_[c][uk + 1] = acc * -12.0 / (k + 1);
      double_u_[c][uk + 1] = double_v_[c][uk] / (k + 1);
      if (!double_v_[c][uk + 1].finite() || !double_u_[c][uk + 1].finite()) return false;
    }
  }
  return true;
}

Interval IntervalSeries::polynomial(const std::vector<Interval>& c, int degree, const Interval& s) const {
  Interval out = c[static_cast<std::size_t>(degree)];
  if (faster_horner(c, degree, s, out)) return out;
  return evaluate_interval_polynomial(c, degree, s);
}

Interval IntervalSeries::power(const Interval& s, int n) const {
  Interval out(1);
  if (faster_power(s, n, out)) return out;
  for (int i = 0; i < n; ++i) out *= s;
  return out;
}

IntervalMatrix2 IntervalSeries::polynomial_jacobian(const Interval& h, int degree) const {
  if (!variation_is_double_)
    return {evaluate_interval_polynomial(u[0], degree, h), evaluate_interval_polynomial(u[1], degree, h),
            evaluate_interval_polynomial(v[0], degree, h), evaluate_interval_polynomial(v[1], degree, h)};
  const DoubleInterval s = DoubleInterval::enclosing(h);
  auto horner = [&](const std::vector<DoubleInterval>& c) {
    DoubleInterval value = c[static_cast<std::size_t>(degree)];
    for (int k = degree; k-- > 0;) value = value * s + c[static_cast<std::size_t>(k)];
    if (value.finite()) return value.to_interval(h);
    std::vector<Interval> exact;  // the same enclosures of the coefficients, summed in MPFI
    for (int k = 0; k <= degree; ++k) exact.push_back(c[static_cast<std::size_t>(k)].to_interval(h));
    return evaluate_interval_polynomial(exact, degree, h);
  };
  return {horner(double_u_[0]), horner(double_u_[1]), horner(double_v_[0]), horner(double_v_[1])};
}

Interval evaluate_interval_polynomial(const std::vector<Interval>& c, int degree, const Interval& s) {
  Interval value = c[static_cast<std::size_t>(degree)];
  for (int k = degree; k-- > 0;) {
    value *= s;
    value += c[static_cast<std::size_t>(k)];
  }
  return value;
}

std::optional<AprioriEnclosure> a_priori_enclosure(const IntervalForcing& forcing, const Interval& t,
                                                   const IntervalSeries& at_box, const Real& h_trial,
                                                   const ProofMutation& mutation, AprioriHistory& history) {
  const int n = at_box.order;
  IntervalSeries& at_enclosure = history.at_enclosure;
  if (at_enclosure.order != n) at_enclosure.resize(n, false);
  history.series_computed = 0;
  // A floor for the candidate remainder box: a few ulps at the working precision.
  Interval floor_width = 0;
  mpfi_set_si(floor_width.backend().data(), 1);
  mpfi_mul_2si(floor_width.backend().data(), floor_width.backend().data(),
               -static_cast<long>(mpfi_get_prec(floor_width.backend().data())) + 4);
  Interval symmetric2 = 0;
  mpfi_interv_si(symmetric2.backend().data(), -2, 2);

  Real h_value = h_trial;
  const Real h_min = h_trial / 1048576;
  while (h_value >= h_min) {
    AprioriEnclosure out;
    out.h = point(h_value);
    const Interval range = unit_interval_times(out.h);
    const Interval range_n = at_box.power(range, n);
    const double envelope = log_envelope(at_box, h_value);
    IntervalVector2 polynomial, allowance;
    const std::array<const std::vector<Interval>*, 2> coefficients{&at_box.q, &at_box.p};
    for (std::size_t i = 0; i < 2; ++i) {
      polynomial[i] = at_box.polynomial(*coefficients[i], n - 1, range);
      // The first candidate: the remainder the flow's last step predicts, with a
      // margin; without a history, the remainder's coefficient about the box.
      const double predicted_log2 = (history.log_remainder_over_envelope[i] + envelope) / std::log(2.0);
      double size = magnitude(range_n * (*coefficients[i])[static_cast<std::size_t>(n)]);
      if (std::isfinite(predicted_log2)) {
        const long predicted = static_cast<long>(std::clamp(std::ceil(predicted_log2), -1100.0, 1000.0));
        const long wide = std::min(predicted + kWideAllowanceMarginLog2,
                                   diameter_exponent(polynomial[i]) - kAllowanceBelowWidthLog2);
        size = std::ldexp(1.0, static_cast<int>(std::clamp(std::max(predicted + kFirstAllowanceMarginLog2, wide), -1100L, 1000L)));
      }
      allowance[i] = symmetric2 * (Interval(size) + floor_width);
    }
    // Candidate W, resized a few times before the step is halved.
    for (int attempt = 0; attempt < 4; ++attempt) {
      for (std::size_t i = 0; i < 2; ++i) out.enclosure[i] = polynomial[i] + allowance[i];
      out.remainder_coefficient = remainder_coefficient(forcing, t + range, out.enclosure, at_enclosure);
      ++history.series_computed;
      bool inside = true;
      IntervalVector2 actual;
      for (std::size_t i = 0; i < 2; ++i) {
        actual[i] = range_n * out.remainder_coefficient[i];
        if (!strictly_inside(actual[i], allowance[i])) inside = false;
      }
      if (mutation.skip_a_priori_check) {
        // The classic unsound shortcut: the remainder's coefficient taken at the
        // step's start instead of over an enclosure validated for the whole step.
        for (std::size_t i = 0; i < 2; ++i) out.remainder_coefficient[i] = (*coefficients[i])[static_cast<std::size_t>(n)];
        inside = true;
      }
      if (inside) {
        for (std::size_t i = 0; i < 2; ++i)
          history.log_remainder_over_envelope[i] = std::log(magnitude(actual[i])) - envelope;
        if (mutation.remainder_scale != 1)
          for (auto& c : out.remainder_coefficient) c *= Interval(mutation.remainder_scale);
        return out;
      }
      // The coefficient varies along the step: size the allowance on what W gave
      // (W barely moves, since the allowance is far below the polynomial's range).
      for (std::size_t i = 0; i < 2; ++i)
        allowance[i] = symmetric2 * (Interval(std::max(2 * magnitude(actual[i]), magnitude(allowance[i]))) + floor_width);
    }
    h_value /= 2;
  }
  return std::nullopt;
}

}  // namespace qwell
