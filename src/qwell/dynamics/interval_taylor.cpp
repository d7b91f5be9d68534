#include "qwell/dynamics/interval_taylor.hpp"

#include <cmath>

#include "qwell/precision/interval_ops.hpp"

namespace qwell {

namespace {

// acc += a * b, rounded outward, without temporaries (the O(n^2) loops).
void add_product(Interval& acc, const Interval& a, const Interval& b, Interval& scratch) {
  mpfi_mul(scratch.backend().data(), a.backend().data(), b.backend().data());
  mpfi_add(acc.backend().data(), acc.backend().data(), scratch.backend().data());
}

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

bool strictly_inside(const Interval& inner, const Interval& outer) {
  return mpfi_is_strictly_inside(inner.backend().data(), outer.backend().data()) > 0;  // inner in the interior of outer
}

}  // namespace

void IntervalSeries::resize(int n, bool with_variation) {
  order = n;
  variational = with_variation;
  const auto size = static_cast<std::size_t>(n + 1);
  q.assign(size, Interval(0));
  p.assign(size, Interval(0));
  square.assign(size, Interval(0));
  for (int c = 0; c < 2; ++c) {
    u[c].assign(with_variation ? size : 0, Interval(0));
    v[c].assign(with_variation ? size : 0, Interval(0));
  }
}

void IntervalSeries::compute(const IntervalForcing& forcing, const Interval& t0, const Interval& q0,
                             const Interval& p0) {
  q[0] = q0;
  p[0] = p0;
  const Interval theta0 = forcing.Omega * t0 + forcing.phi;
  const Interval c0 = cos(theta0), s0 = sin(theta0);
  // g^(k)(theta0) cycles with period 4: cos -> (c, -s, -c, s), sin -> (s, c, -s, -c).
  const std::array<Interval, 4> cycle = forcing.phase == ForcingPhase::cosine
                                            ? std::array<Interval, 4>{c0, -s0, -c0, s0}
                                            : std::array<Interval, 4>{s0, c0, -s0, -c0};
  Interval amplitude = forcing.f;  // f Omega^k / k!
  if (variational) {
    u[0][0] = 1;
    v[0][0] = 0;
    u[1][0] = 0;
    v[1][0] = 1;
  }
  Interval scratch(0), cube(0), acc(0);
  for (int k = 0; k < order; ++k) {
    acc = 0;
    for (int i = 0; 2 * i < k; ++i) add_product(acc, q[i], q[k - i], scratch);
    acc *= 2;
    if (k % 2 == 0) add_product(acc, q[k / 2], q[k / 2], scratch);
    square[k] = acc;
    cube = 0;
    for (int i = 0; i <= k; ++i) add_product(cube, square[i], q[k - i], scratch);
    const Interval forcing_k = amplitude * cycle[static_cast<std::size_t>(k % 4)];
    q[k + 1] = p[k] / (k + 1);
    p[k + 1] = (forcing_k - 4 * cube) / (k + 1);
    amplitude = amplitude * forcing.Omega / (k + 1);
    if (variational) {
      for (int c = 0; c < 2; ++c) {
        acc = 0;
        for (int i = 0; i <= k; ++i) add_product(acc, square[i], u[c][k - i], scratch);
        u[c][k + 1] = v[c][k] / (k + 1);
        v[c][k + 1] = -12 * acc / (k + 1);
      }
    }
  }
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
                                                   const ProofMutation& mutation) {
  const int n = at_box.order;
  IntervalSeries at_enclosure;
  at_enclosure.resize(n, false);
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
    IntervalVector2 polynomial, allowance;
    const std::array<const std::vector<Interval>*, 2> coefficients{&at_box.q, &at_box.p};
    for (std::size_t i = 0; i < 2; ++i) {
      polynomial[i] = evaluate_interval_polynomial(*coefficients[i], n - 1, range);
      const Interval guess = range_n * (*coefficients[i])[static_cast<std::size_t>(n)];
      Interval mag(magnitude(guess));
      allowance[i] = symmetric2 * (mag + floor_width);
    }
    // Candidate W, resized a few times before the step is halved.
    for (int attempt = 0; attempt < 4; ++attempt) {
      for (std::size_t i = 0; i < 2; ++i) out.enclosure[i] = polynomial[i] + allowance[i];
      at_enclosure.compute(forcing, t + range, out.enclosure[0], out.enclosure[1]);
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
