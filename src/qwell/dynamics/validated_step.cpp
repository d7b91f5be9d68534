#include "qwell/dynamics/validated_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "qwell/precision/interval_ends.hpp"
#include "qwell/precision/interval_ops.hpp"

namespace qwell {

Interval StepEnclosure::q(const Interval& s) const { return component(at_box->q, 0, s); }
Interval StepEnclosure::p(const Interval& s) const { return component(at_box->p, 1, s); }

const Interval* StepEnclosure::find_kept(int what, const Interval& argument) const {
  for (const Kept& k : kept_)
    if (k.what == what && same_ends(k.argument, argument)) return &k.value;
  return nullptr;
}

const Interval& StepEnclosure::keep(int what, const Interval& argument, Interval value) const {
  Kept& k = kept_[next_kept_];
  next_kept_ = (next_kept_ + 1) % kept_.size();
  k.what = what;
  k.argument = argument;
  k.value = std::move(value);
  return k.value;
}

Interval StepEnclosure::component(const std::vector<Interval>& c, std::size_t i, const Interval& s) const {
  const int what = static_cast<int>(i);
  if (const Interval* kept = find_kept(what, s)) return *kept;
  const int n = at_box->order;
  const Interval* kept_power = find_kept(3, s);  // s^n, the same for q(s) and p(s)
  const Interval& s_n = kept_power ? *kept_power : keep(3, s, at_box->power(s, n));
  Interval direct = at_box->polynomial(c, n - 1, s) + apriori.remainder_coefficient[i] * s_n;
  return keep(what, s, boost::multiprecision::intersect(direct, apriori.enclosure[i]));
}

Interval StepEnclosure::q_range(const Interval& S) const {
  const Interval m = point(midpoint(S));
  return boost::multiprecision::intersect(q(S), q(m) + p(S) * (S - m));
}

Interval StepEnclosure::energy_at(const Interval& s) const {
  const Interval qs = q(s), ps = p(s);
  const Interval q2 = qs * qs;
  return ps * ps / 2 + q2 * q2;  // H0, Eq. (4)
}

Interval StepEnclosure::energy_slope(const Interval& S) const {
  if (const Interval* kept = find_kept(2, S)) return *kept;
  const Interval theta = forcing->Omega * (t + S) + forcing->phi;
  const Interval g = forcing->phase == ForcingPhase::cosine ? Interval(cos(theta)) : Interval(sin(theta));
  return keep(2, S, p(S) * forcing->f * g);
}

Interval StepEnclosure::energy_range(const Interval& S) const {
  const Interval m = point(midpoint(S));
  return boost::multiprecision::intersect(energy_at(S), energy_at(m) + energy_slope(S) * (S - m));
}

TaylorStepMap::TaylorStepMap(const IntervalForcing& forcing, int order, const FlowSettings& settings)
    : forcing_(forcing), order_(order), safety_(std::exp(-2.0 - 0.7 / (order - 1))), settings_(settings) {
  at_box_.resize(order_, true);
  at_center_.resize(order_, false);
}

const StepEnclosure* TaylorStepMap::step(const LohnerSet& set, const Interval* end) {
  const int n = order_;
  const Interval& t = set.time;
  step_.reset();
  const IntervalVector2 box = set.box();
  at_box_.compute(forcing_, t, box[0], box[1]);

  // Step heuristic as in taylor_integrator.cpp (Jorba-Zou): only a trial value,
  // the a priori enclosure decides.
  double rho = std::numeric_limits<double>::infinity();
  for (int j = n - 1; j <= n; ++j) {
    const double m = std::max(std::abs(to_double(at_box_.q[static_cast<std::size_t>(j)])),
                              std::abs(to_double(at_box_.p[static_cast<std::size_t>(j)])));
    if (m > 0) rho = std::min(rho, std::pow(m, -1.0 / j));
  }
  // A double rounded to 24 bits: t stays exact while it is a sum of such steps.
  Real h_trial = std::ldexp(std::floor(std::ldexp(std::min(rho * safety_ * settings_.step_factor, 1.0), 24)), -24);
  if (h_trial <= 0) {
    reason_ = "the Taylor series' radius of convergence collapsed";
    return nullptr;
  }
  bool last = false;
  if (end && upper_end(t) + h_trial >= lower_end(*end)) {
    // Reach the end from every time in t: h >= sup end - inf t (exactly end when both are exact).
    mpfr_sub(h_trial.backend().data(), upper_end(*end).backend().data(), lower_end(t).backend().data(), MPFR_RNDU);
    last = true;
  }
  const auto apriori = a_priori_enclosure(forcing_, t, at_box_, h_trial, settings_.mutation, apriori_history_);
  if (!apriori) {
    reason_ = "no a priori enclosure (the high-order enclosure test failed down to tiny steps)";
    return nullptr;
  }
  StepEnclosure step;
  step.at_box = &at_box_;
  step.apriori = *apriori;
  step.forcing = &forcing_;
  step.t = t;
  step.h = midpoint(apriori->h);  // a point
  step.last = last && !(step.h < h_trial);
  // The image of the set's center, T(c) + R, and the Jacobian of the Taylor
  // polynomial over the hull (the first variation's series about the box).
  at_center_.compute(forcing_, t, set.center[0], set.center[1], &at_box_.forcing_terms());  // the same t0
  const Interval hn = at_box_.power(apriori->h, n);
  step.image.h = apriori->h;
  step.image.image_of_center = {
      at_center_.polynomial(at_center_.q, n - 1, apriori->h) + apriori->remainder_coefficient[0] * hn,
      at_center_.polynomial(at_center_.p, n - 1, apriori->h) + apriori->remainder_coefficient[1] * hn};
  step.image.jacobian = at_box_.polynomial_jacobian(apriori->h, n - 1);
  step_ = std::move(step);
  return &*step_;
}

namespace {

struct EscapeScan {
  const StepEnclosure& poly;
  Interval edge;
  int max_depth;
  Interval crossing;  // sub-interval of [0, h] holding the first crossing
  bool unique = false;
  Real abs_q_upper = 0;  // max of |q|'s bound over the pieces proved inside

  bool inside(const Interval& value) const { return upper_end(value) < lower_end(edge) && lower_end(value) > -lower_end(edge); }

  ScanOutcome run(const Real& a, const Real& b, int depth) {
    const Interval S = from_bounds(a, b);
    const Interval range = poly.q_range(S);
    if (inside(range)) {
      abs_q_upper = std::max(abs_q_upper, std::max(Real(upper_end(range)), Real(-lower_end(range))));
      return ScanOutcome::inside;
    }
    // |q| < edge holds on [0, a]; if |q(b)| > edge for every solution, the
    // first crossing lies in (a, b].
    const Interval qb = poly.q(point(b));
    const int side = lower_end(qb) > upper_end(edge) ? 1 : (upper_end(qb) < -upper_end(edge) ? -1 : 0);
    // Newton needs q monotone on S (p without zero); otherwise subdivide further.
    if (side != 0 && !boost::multiprecision::zero_in(poly.p(S))) {
      newton(S, side);
      return ScanOutcome::escaped;
    }
    if (depth >= max_depth) return ScanOutcome::unresolved;
    const Real m = (a + b) / 2;
    const ScanOutcome left = run(a, m, depth + 1);
    if (left != ScanOutcome::inside) return left;
    return run(m, b, depth + 1);
  }

  // Interval Newton for q(s) = side * edge on X: N = m - (q(m) - side edge) / p(X).
  // Every solution's crossing in X lies in N; N inside X proves it unique.
  void newton(Interval X, int side) {
    const Interval target = side > 0 ? edge : Interval(-edge);
    for (int iteration = 0; iteration < 60; ++iteration) {
      const Interval slope = poly.p(X);
      if (boost::multiprecision::zero_in(slope)) break;
      const Interval m = point(midpoint(X));
      const Interval N = m - (poly.q(m) - target) / slope;
      if (strictly_inside(N, X)) unique = true;  // N in the interior of X
      const Interval next = boost::multiprecision::intersect(N, X);
      // Every solution's crossing in X lies in N too (q monotone on X, a crossing in X proved).
      if (is_empty(next)) throw std::logic_error("scan_for_escape: empty Newton intersection at a proved crossing");
      const bool shrinking = (upper_end(next) - lower_end(next)) < (upper_end(X) - lower_end(X)) * 0.75;
      X = next;
      if (!shrinking) break;
    }
    crossing = X;
  }
};

}  // namespace

EscapeScanResult scan_for_escape(const StepEnclosure& step, const Interval& edge, int max_depth) {
  EscapeScan scan{step, edge, max_depth, Interval(0)};
  EscapeScanResult out;
  out.outcome = scan.run(Real(0), step.h, 0);
  out.crossing = scan.crossing;
  out.unique = scan.unique;
  out.abs_q_upper = scan.abs_q_upper;
  return out;
}

}  // namespace qwell
