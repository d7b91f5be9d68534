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

Interval power(const Interval& x, int n) {
  Interval out;
  mpfi_set_si(out.backend().data(), 1);
  for (int i = 0; i < n; ++i) out *= x;
  return out;
}

double magnitude(const Interval& x) {  // an estimate of max |x|, for step sizes only
  Real m;
  mpfi_mag(m.backend().data(), x.backend().data());
  return m.convert_to<double>();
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

void IntervalSeries::compute(const IntervalForcing& forcing, const Interval& t0, const Interval& q0,
                             const Interval& p0) {
  static const std::array<Interval, 4> identity{Interval(1), Interval(0), Interval(0), Interval(1)};
  TaylorSeries<Interval>::compute(forcing, forcing.Omega * t0 + forcing.phi, q0, p0, variational ? &identity : nullptr);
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
    const Interval range_n = power(range, n);
    const double envelope = log_envelope(at_box, h_value);
    IntervalVector2 polynomial, allowance;
    const std::array<const std::vector<Interval>*, 2> coefficients{&at_box.q, &at_box.p};
    for (std::size_t i = 0; i < 2; ++i) {
      polynomial[i] = evaluate_interval_polynomial(*coefficients[i], n - 1, range);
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
      at_enclosure.compute(forcing, t + range, out.enclosure[0], out.enclosure[1]);
      ++history.series_computed;
      bool inside = true;
      IntervalVector2 actual;
      const std::array<const std::vector<Interval>*, 2> remainder{&at_enclosure.q, &at_enclosure.p};
      for (std::size_t i = 0; i < 2; ++i) {
        out.remainder_coefficient[i] = (*remainder[i])[static_cast<std::size_t>(n)];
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
